//! The SSP archive (a zip): [`load`] reads an `.ssp` file into a scenario; the FMUs it holds
//! are opened when the flight is prepared ([`crate::package::open_archived`]).
//!
//! Knows [`crate::ssp::read`] and the zip helpers of [`crate::package`]; not the scenario file
//! formats.

use std::collections::HashSet;
use std::path::Path;

use anyhow::{Result, anyhow};

use crate::package::{open_zip as open_archive, read_entry};
use crate::scenario::spec::FlyScenario;
use crate::ssp::read::parse_ssd;
use crate::ssp::ssd::SSD_FILE;

/// Reads `x.ssp` as a scenario for `fly`.
pub fn load(path: &Path) -> Result<FlyScenario> {
    let mut zip = open_archive(path)?;
    let text = read_entry(&mut zip, SSD_FILE).map_err(|_| {
        anyhow!(
            "{}: not an SSP: no {SSD_FILE} in the archive",
            path.display()
        )
    })?;
    let text = String::from_utf8(text)
        .map_err(|_| anyhow!("{}/{SSD_FILE} is not UTF-8", path.display()))?;
    let entries: HashSet<String> = zip.file_names().map(str::to_owned).collect();
    let mut resource = |entry: &str| -> Result<String> {
        String::from_utf8(read_entry(&mut zip, entry)?).map_err(|_| anyhow!("{entry} is not UTF-8"))
    };
    let ssd = parse_ssd(&text, &path.join(SSD_FILE), &mut resource)?;
    ssd.scenario(path, &entries)
}
