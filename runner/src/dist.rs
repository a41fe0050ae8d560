//! `schuler export --dist DIR`: the set of files to hand out. Every shipped FMU in FMI 2.0 and
//! 3.0 with binaries for every platform ([`crate::platforms`]), the SSP of the default flight,
//! a `README.txt` saying what each file is and what runs it, and a `SHA256SUMS` of them all
//! (`sha256sum -c SHA256SUMS`), written last: a folder without it is not a finished set.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use sha2::{Digest, Sha256};

use crate::platforms::{PLATFORMS, Platform, Toolchains};
use crate::{package, ssp};

/// The name of the checksum file.
pub const SUMS: &str = "SHA256SUMS";

/// Every platform: what a distribution holds.
pub fn platforms() -> Vec<&'static Platform> {
    PLATFORMS.iter().collect()
}

/// Writes the distribution into `dir` with `tools` (found for [`platforms`]); returns the files
/// written, `SHA256SUMS` last.
pub fn write(dir: &Path, tools: &Toolchains) -> Result<Vec<PathBuf>> {
    let platforms = platforms();
    let mut written = package::export_platforms(dir, package::FMUS, &platforms, tools)?;
    written.push(ssp::export(dir)?);
    let readme = dir.join("README.txt");
    write_atomically(&readme, readme_text(dir, &written, &platforms)?.as_bytes())?;
    written.push(readme);
    let sums = dir.join(SUMS);
    write_atomically(&sums, sums_text(dir, &written)?.as_bytes())?;
    written.push(sums);
    Ok(written)
}

/// `path` relative to `dir`, with `/` between folders (as `sha256sum` prints it).
fn relative(dir: &Path, path: &Path) -> String {
    let rel = path.strip_prefix(dir).unwrap_or(path);
    rel.components()
        .map(|c| c.as_os_str().to_string_lossy())
        .collect::<Vec<_>>()
        .join("/")
}

fn readme_text(dir: &Path, files: &[PathBuf], platforms: &[&Platform]) -> Result<String> {
    let mut t = String::new();
    let _ = writeln!(
        t,
        "Schuler {}: FMUs of an aircraft's true flight, inertial navigator, GNSS receiver and\n\
         motion platform, made by `schuler export --dist`.\n",
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(t, "Every FMU holds binaries for these platforms:");
    for p in platforms {
        let _ = writeln!(t, "  {:<15} (FMI 3.0: {}) {}", p.name, p.fmi3, p.what);
    }
    let _ = writeln!(
        t,
        "The macOS binaries were built on Linux and checked structurally (Mach-O headers, exports,\n\
         load commands); they have not been run on a Mac.\n\nFiles:"
    );
    for f in files {
        let rel = relative(dir, f);
        let what = if rel.ends_with(".ssp") {
            "SSP 1.0 system: the default flight (London to Amsterdam) over truth.fmu and ins.fmu"
                .to_owned()
        } else {
            let fmu =
                cosim::Fmu::open(f).with_context(|| format!("cannot reopen {}", f.display()))?;
            let md = fmu.description();
            format!(
                "FMI {} Co-Simulation, {}: {}",
                fmu.fmi_version(),
                md.model_name,
                md.description.as_deref().unwrap_or("")
            )
        };
        let _ = writeln!(t, "  {rel:<16} {what}");
    }
    let _ = writeln!(t, "  {:<16} this file", "README.txt");
    let _ = writeln!(
        t,
        "  {SUMS:<16} the SHA-256 of each file: sha256sum -c {SUMS}"
    );
    Ok(t)
}

fn sums_text(dir: &Path, files: &[PathBuf]) -> Result<String> {
    let mut t = String::new();
    for f in files {
        let bytes = std::fs::read(f).with_context(|| format!("cannot read {}", f.display()))?;
        let digest = Sha256::digest(&bytes);
        let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
        let _ = writeln!(t, "{hex}  {}", relative(dir, f));
    }
    Ok(t)
}

/// Writes `path` under a temporary name first, so that no reader sees half the file.
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    let partial = path.with_extension("partial");
    std::fs::write(&partial, bytes)
        .with_context(|| format!("cannot write {}", partial.display()))?;
    std::fs::rename(&partial, path)
        .with_context(|| format!("cannot move {} into place", path.display()))
}
