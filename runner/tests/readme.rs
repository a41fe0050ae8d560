//! The documentation's examples run as written: the `schuler run` command of docs/fmus.md, through a
//! shell, with `cargo run --release -p runner --` standing for the binary under test and
//! `target/fmu/` for the test's FMUs.

mod common;
use common::{fmu_dir, stderr};

use std::process::Command;

/// The shell command of docs/fmus.md's code block that starts with `start`, its continuation
/// lines joined.
fn readme_command(start: &str) -> String {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/fmus.md")).unwrap();
    let from = readme
        .find(start)
        .unwrap_or_else(|| panic!("docs/fmus.md has no `{start}`"));
    let block = &readme[from..from + readme[from..].find("\n```").unwrap()];
    block.replace("\\\n", " ")
}

#[test]
fn the_readme_run_example_runs_as_written_and_starts_the_ins_from_the_truth() {
    let command = readme_command("cargo run --release -p runner -- run ");
    assert!(!command.contains("..."), "{command}");
    let exe = env!("CARGO_BIN_EXE_schuler");
    let fmus = format!("{}/", fmu_dir().display());
    let command = command
        .replace("cargo run --release -p runner --", exe)
        .replace("target/fmu/", &fmus);
    let tmp = tempfile::tempdir().unwrap();
    let p = Command::new("sh")
        .args(["-c", &command])
        .current_dir(tmp.path())
        .output()
        .unwrap();
    let e = stderr(&p);
    assert!(p.status.success(), "{command}\n{e}");
    // The initial state is connected: no warning of it (that of the GNSS and NEES inputs
    // stays, as docs/fmus.md says).
    assert!(!e.contains("starts from its defaults"), "{e}");
    assert!(e.contains("gnss_lat"), "{e}");

    let csv = std::fs::read_to_string(tmp.path().join("run.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), 601, "0 … 600 s every second");
    let at = |row: usize, name: &str| rows[row][header.iter().position(|h| *h == name).unwrap()];
    // The INS starts where the truth is, flying as it flies (a tactical IMU's initial errors
    // are arc-minutes and decimetres per second, far inside these bounds), not at yaw = 0,
    // v = 0: the truth flies London → Amsterdam at 98.4 m/s, course 74.2°.
    for (name, tol) in [("yaw", 0.01), ("v_north", 0.5), ("v_east", 0.5)] {
        let (truth, ins) = (
            at(0, &format!("truth.{name}")),
            at(0, &format!("ins.{name}")),
        );
        assert!(
            (truth - ins).abs() < tol,
            "{name}: truth {truth}, ins {ins}"
        );
    }
    assert!((at(0, "truth.yaw").to_degrees() - 74.2).abs() < 0.1);
    assert!((at(0, "ins.v_east") - 94.69).abs() < 0.5);
}
