//! What the CLI tests share: FMUs exported once per test binary, and running `schuler`.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

use runner::package;

/// The folder the CLI takes its FMUs from by default (`target/fmu`, FMI 3.0 in `fmi3/`), made
/// fresh once per test binary, so that the CLI finds them up to date and no two tests export
/// at the same time.
pub fn fmu_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let exe = Path::new(env!("CARGO_BIN_EXE_schuler"));
        let dir = exe.parent().unwrap().parent().unwrap().join("fmu");
        for id in ["truth", "ins", "motion", "decay"] {
            package::shipped_fmu(id, &dir).unwrap();
            package::shipped_fmu_as(cosim::FmiVersion::V3, id, &dir).unwrap();
        }
        dir
    })
}

pub fn fmu(id: &str) -> String {
    fmu_dir().join(format!("{id}.fmu")).display().to_string()
}

/// The FMI 3.0 FMU of a shipped identifier.
pub fn fmu3(id: &str) -> String {
    fmu_dir()
        .join(format!("fmi3/{id}.fmu"))
        .display()
        .to_string()
}

pub fn schuler(args: &[&str], cwd: &Path) -> Output {
    fmu_dir();
    Command::new(env!("CARGO_BIN_EXE_schuler"))
        .args(args)
        .current_dir(cwd)
        .output()
        .unwrap()
}

pub fn stderr(p: &Output) -> String {
    String::from_utf8_lossy(&p.stderr).into_owned()
}
