//! `schuler export`: one `.fmu` per FMU crate, each holding the model description that its own
//! binary generates from its variable table, its `documentation/index.html`, and that binary
//! under `binaries/<platform>/`. Finding, describing and packing a library is the engine's
//! ([`cosim::archive`]); which FMUs Schuler ships is the app's.
//!
//! The binaries are those cargo built next to this executable, or those of one folder
//! (`--lib-dir`): the portable ones of `cargo zigbuild --target x86_64-unknown-linux-gnu.2.17`.
//! A library with FMI 3.0 exports is packaged a second time as FMI 3.0, into `<out>/fmi3/`.
//!
//! The shipped FMUs a flight opens come from here too: found in the first of the places that
//! has them ([`crate::places`]), exported afresh into the build's folder when absent or stale
//! ([`find_shipped`], [`shipped_fmu_as`]); and an FMU stored in a zip archive (an SSP's
//! `resources/x.fmu`) is opened through a temporary copy ([`open_archived`]). Knows the engine's
//! archive side and the places; not scenarios.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use cosim::{FmiVersion, Fmu};

use crate::places::{self, Place};
use crate::platforms::{Platform, Toolchains};
use cosim::archive::{
    Archive, binary_entry, binary_entry_fmi3, built_library, generated_documentation,
    generated_model_description, generated_model_description_fmi3, write_fmu_archive,
};

/// The FMUs Schuler ships, by modelIdentifier.
pub const FMUS: &[&str] = &["truth", "ins", "motion", "gnss"];
/// FMUs that exist to test the export layer.
pub const TEST_FMUS: &[&str] = &["decay"];

/// Where cargo put the shared library of an FMU crate built alongside this executable.
pub fn find_library(identifier: &str) -> Result<PathBuf> {
    Ok(built_library(identifier)?)
}

/// The library of `identifier`: in `lib_dir` when given, else the one built alongside.
fn library(identifier: &str, lib_dir: Option<&Path>) -> Result<PathBuf> {
    let Some(dir) = lib_dir else {
        return find_library(identifier);
    };
    let path = dir.join(format!(
        "{}{identifier}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ));
    if !path.is_file() {
        bail!("{} not found", path.display());
    }
    Ok(path)
}

/// Writes `<out>/<identifier>.fmu` from the built library; `None` when the crate is no FMU yet.
pub fn export(identifier: &str, out: &Path) -> Result<Option<PathBuf>> {
    export_from(identifier, None, out)
}

/// [`export`] of the library in `lib_dir` (or the one built alongside when `None`).
pub fn export_from(
    identifier: &str,
    lib_dir: Option<&Path>,
    out: &Path,
) -> Result<Option<PathBuf>> {
    pack(identifier, lib_dir, out, Fmi::V2)
}

/// Writes `<out>/fmi3/<identifier>.fmu`, the FMI 3.0 FMU of the same library; `None` when the
/// library has no FMI 3.0 exports.
pub fn export_fmi3_from(
    identifier: &str,
    lib_dir: Option<&Path>,
    out: &Path,
) -> Result<Option<PathBuf>> {
    pack(identifier, lib_dir, &out.join("fmi3"), Fmi::V3)
}

#[derive(Clone, Copy)]
enum Fmi {
    V2,
    V3,
}

/// One binary an FMU carries: its path in the archive, the file, and what runs it.
struct Binary {
    entry: String,
    file: PathBuf,
    what: String,
}

/// The library built next to schuler (or in `lib_dir`) as the one binary of this platform.
fn pack(identifier: &str, lib_dir: Option<&Path>, out: &Path, fmi: Fmi) -> Result<Option<PathBuf>> {
    let library = library(identifier, lib_dir)?;
    let entry = match fmi {
        Fmi::V2 => binary_entry(identifier)?,
        Fmi::V3 => binary_entry_fmi3(identifier)?,
    };
    let what = format!(
        "{}, the library built on this machine: it needs a C library as new as this machine's \
         (schuler export --platforms builds portable ones)",
        cosim::archive::running_platform()
    );
    let binaries = [Binary {
        entry,
        file: library.clone(),
        what,
    }];
    pack_binaries(identifier, &library, &binaries, out, fmi)
}

/// Writes `<out>/<identifier>.fmu` holding `binaries`, with the model description and the
/// documentation that `described_by` (a library this machine can load) generates, the
/// documentation listing the binaries; `None` when that library exports no FMU of `fmi`.
fn pack_binaries(
    identifier: &str,
    described_by: &Path,
    binaries: &[Binary],
    out: &Path,
    fmi: Fmi,
) -> Result<Option<PathBuf>> {
    let xml = match fmi {
        Fmi::V2 => generated_model_description(described_by)?,
        Fmi::V3 => generated_model_description_fmi3(described_by)?,
    };
    let Some(xml) = xml else {
        return Ok(None);
    };
    let documentation =
        generated_documentation(described_by)?.map(|html| with_platforms(&html, binaries));
    let bytes = binaries
        .iter()
        .map(|b| {
            std::fs::read(&b.file).with_context(|| format!("cannot read {}", b.file.display()))
        })
        .collect::<Result<Vec<_>>>()?;
    let entries: Vec<(&str, &[u8])> = binaries
        .iter()
        .zip(&bytes)
        .map(|(b, bytes)| (b.entry.as_str(), bytes.as_slice()))
        .collect();
    let archive = Archive {
        xml: &xml,
        binaries: &entries,
        documentation: documentation.as_deref(),
    };
    Ok(Some(write_fmu_archive(out, identifier, &archive)?))
}

/// The documentation page with a list of the binaries the FMU holds, before `</body>`.
fn with_platforms(html: &str, binaries: &[Binary]) -> String {
    let mut section = String::from(
        "<h2>Platforms</h2>\n<p>The binaries this FMU holds, and what runs them:</p>\n<ul>\n",
    );
    for b in binaries {
        section.push_str(&format!(
            "<li><code>{}</code>: {}</li>\n",
            crate::markup::escape(&b.entry),
            crate::markup::escape(&b.what)
        ));
    }
    section.push_str("</ul>\n");
    match html.rfind("</body>") {
        Some(at) => format!("{}{section}{}", &html[..at], &html[at..]),
        None => format!("{html}{section}"),
    }
}

/// Exports every FMU (and the test FMUs when asked); returns the files written.
pub fn export_all(
    out: &Path,
    with_test_fmus: bool,
    lib_dir: Option<&Path>,
) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    for id in identifiers(with_test_fmus) {
        if let Some(p) = export_from(id, lib_dir, out)? {
            written.push(p);
        }
        if let Some(p) = export_fmi3_from(id, lib_dir, out)? {
            written.push(p);
        }
    }
    Ok(written)
}

/// The FMUs to export: the shipped ones, and the test FMUs when asked.
pub fn identifiers(with_test_fmus: bool) -> Vec<&'static str> {
    let mut ids: Vec<&str> = FMUS.to_vec();
    if with_test_fmus {
        ids.extend_from_slice(TEST_FMUS);
    }
    ids
}

/// Exports the FMUs `ids`, FMI 2.0 and 3.0, each holding a binary for every one of
/// `platforms`, built first from the source tree with `tools` (found by
/// [`crate::platforms::check`] before anything is built; every library is found before
/// anything is written). The model description and the
/// documentation come from the Linux build when there is one (the portable library, which
/// this machine loads), else from the library built next to schuler.
pub fn export_platforms(
    out: &Path,
    ids: &[&str],
    platforms: &[&'static Platform],
    tools: &Toolchains,
) -> Result<Vec<PathBuf>> {
    let source = crate::platforms::source_tree()?;
    let packages: Vec<String> = ids.iter().map(|id| format!("fmu-{id}")).collect();
    let mut dirs = Vec::new();
    for p in platforms {
        dirs.push((*p, tools.build(p, &packages, &source)?));
    }
    let host_loads_linux = cosim::archive::platform_tuple() == Some("x86_64-linux");
    let mut plans = Vec::new();
    for id in ids {
        let libraries = dirs
            .iter()
            .map(|(p, dir)| {
                let file = dir.join(p.library_name(id));
                if !file.is_file() {
                    bail!("the build for {} left no {}", p.name, file.display());
                }
                Ok((*p, file))
            })
            .collect::<Result<Vec<_>>>()?;
        let described_by = match libraries.iter().find(|(p, _)| p.name == "linux64") {
            Some((_, file)) if host_loads_linux => file.clone(),
            _ => find_library(id)?,
        };
        plans.push((*id, described_by, libraries));
    }
    let mut written = Vec::new();
    for (id, described_by, libraries) in &plans {
        for (fmi, version, folder) in [
            (Fmi::V2, 2, out.to_path_buf()),
            (Fmi::V3, 3, out.join("fmi3")),
        ] {
            let binaries: Vec<Binary> = libraries
                .iter()
                .map(|(p, file)| Binary {
                    entry: p.entry(version, id),
                    file: file.clone(),
                    what: p.what.to_owned(),
                })
                .collect();
            if let Some(path) = pack_binaries(id, described_by, &binaries, &folder, fmi)? {
                written.push(path);
            }
        }
    }
    Ok(written)
}

/// The shipped FMU `id` of an FMI version (`<id>.fmu`, or `fmi3/<id>.fmu`) from the first of
/// `places` that has it ([`crate::places`]); in the cargo build's folder it is exported when
/// absent or stale ([`shipped_fmu_as`]).
pub fn find_shipped(fmi: FmiVersion, id: &str, places: &[Place]) -> Result<PathBuf> {
    let file = match fmi {
        FmiVersion::V2 => format!("{id}.fmu"),
        FmiVersion::V3 => format!("fmi3/{id}.fmu"),
    };
    places::find_fmu(&file, places, |dir| {
        let there = dir.join(&file).is_file();
        (there || find_library(id).is_ok()).then(|| shipped_fmu_as(fmi, id, dir))
    })
}

/// True when the FMU holds exactly this library as its binary.
fn holds_library(fmu: &Path, id: &str, library: &Path, fmi: FmiVersion) -> bool {
    let check = || -> Result<bool> {
        let lib_len = std::fs::metadata(library)?.len();
        let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu)?)?;
        let name = match fmi {
            FmiVersion::V2 => cosim::archive::binary_entry(id)?,
            FmiVersion::V3 => cosim::archive::binary_entry_fmi3(id)?,
        };
        let mut entry = zip.by_name(&name)?;
        if entry.size() != lib_len {
            return Ok(false);
        }
        let mut packed = Vec::with_capacity(lib_len as usize);
        std::io::Read::read_to_end(&mut entry, &mut packed)?;
        Ok(packed == std::fs::read(library)?)
    };
    check().unwrap_or(false)
}

/// The exported FMU of a shipped identifier in `dir`, exported first when it is absent or
/// does not hold the library built next to this executable (older, or another profile's).
/// The export goes to a private folder and is moved into place, so that concurrent runs never
/// see half a file.
pub fn shipped_fmu(id: &str, dir: &Path) -> Result<PathBuf> {
    shipped_fmu_as(FmiVersion::V2, id, dir)
}

/// [`shipped_fmu`] of an FMI version: FMI 2.0 `dir/<id>.fmu`, FMI 3.0 `dir/fmi3/<id>.fmu`
/// (where `schuler export` writes them).
pub fn shipped_fmu_as(fmi: FmiVersion, id: &str, dir: &Path) -> Result<PathBuf> {
    let path = match fmi {
        FmiVersion::V2 => dir.join(format!("{id}.fmu")),
        FmiVersion::V3 => dir.join("fmi3").join(format!("{id}.fmu")),
    };
    let library = match find_library(id) {
        Ok(l) => l,
        Err(_) if path.is_file() => return Ok(path),
        Err(e) => return Err(e),
    };
    if path.is_file() && holds_library(&path, id, &library, fmi) {
        return Ok(path);
    }
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let tmp = tempfile::Builder::new()
        .prefix(".export-")
        .tempdir_in(dir)
        .with_context(|| format!("cannot write in {}", dir.display()))?;
    let made = match fmi {
        FmiVersion::V2 => export(id, tmp.path())?,
        FmiVersion::V3 => export_fmi3_from(id, None, tmp.path())?,
    }
    .ok_or_else(|| anyhow!("{} exports no FMI {fmi} FMU", library.display()))?;
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent)
            .with_context(|| format!("cannot create {}", parent.display()))?;
    }
    std::fs::rename(&made, &path)
        .with_context(|| format!("cannot move {} into place", path.display()))?;
    Ok(path)
}

/// A zip archive (an SSP), opened for reading.
pub fn open_zip(path: &Path) -> Result<zip::ZipArchive<std::fs::File>> {
    let file =
        std::fs::File::open(path).with_context(|| format!("cannot open {}", path.display()))?;
    zip::ZipArchive::new(file)
        .map_err(|e| anyhow!("{}: not an SSP (not a zip archive: {e})", path.display()))
}

/// The bytes of `entry` of a zip archive.
pub fn read_entry(zip: &mut zip::ZipArchive<std::fs::File>, entry: &str) -> Result<Vec<u8>> {
    let mut e = zip
        .by_name(entry)
        .map_err(|_| anyhow!("the archive has no {entry}"))?;
    let mut bytes = Vec::new();
    e.read_to_end(&mut bytes)
        .with_context(|| format!("cannot read {entry}"))?;
    Ok(bytes)
}

/// Opens the FMU stored as `entry` of the SSP `archive` (through a temporary copy).
pub fn open_archived(archive: &Path, entry: &str) -> Result<Fmu> {
    let label = format!("{}/{entry}", archive.display());
    let bytes = read_entry(&mut open_zip(archive)?, entry)
        .with_context(|| archive.display().to_string())?;
    let mut tmp = tempfile::Builder::new()
        .prefix("schuler-ssp-")
        .suffix(".fmu")
        .tempfile()?;
    tmp.write_all(&bytes)?;
    tmp.flush()?;
    Fmu::open(tmp.path()).map_err(|e| match e.kind() {
        // Name the entry, not the temporary copy.
        cosim::ErrorKind::Archive { source, .. } => anyhow!("{label}: {source}"),
        _ => anyhow!("{label}: {e}"),
    })
}
