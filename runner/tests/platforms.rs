//! `schuler export --platforms` and `--dist` refuse what they cannot do before they build or
//! write anything: an unknown platform (naming the valid ones), `--dist` with the options it
//! sets itself, and a platform whose toolchain is missing (naming each piece and how to
//! install it). The builds themselves are tests/python/test_platforms.py's.

mod common;
use common::{schuler, stderr};

use std::process::Command;

#[test]
fn an_unknown_platform_is_refused_with_the_valid_ones_and_nothing_is_written() {
    let tmp = tempfile::tempdir().unwrap();
    let p = schuler(
        &["export", "--platforms", "linux64,win32", "--out", "x"],
        tmp.path(),
    );
    assert!(!p.status.success());
    assert!(
        stderr(&p).contains(
            "unknown platform \"win32\" in --platforms \"linux64,win32\": the platforms are \
             linux64, win64, darwin64, aarch64-darwin, or all"
        ),
        "{}",
        stderr(&p)
    );
    assert!(!tmp.path().join("x").exists());
}

#[test]
fn dist_refuses_the_options_it_sets_itself() {
    let tmp = tempfile::tempdir().unwrap();
    for other in [["--out", "x"], ["--platforms", "win64"]] {
        let mut args = vec!["export", "--dist", "d"];
        args.extend(other);
        let p = schuler(&args, tmp.path());
        assert!(!p.status.success());
        assert!(stderr(&p).contains("cannot be used with"), "{}", stderr(&p));
    }
    assert!(std::fs::read_dir(tmp.path()).unwrap().next().is_none());
}

#[test]
fn a_missing_toolchain_is_named_with_how_to_install_it_before_anything_is_built() {
    let tmp = tempfile::tempdir().unwrap();
    let empty = tmp.path().join("empty-path");
    std::fs::create_dir(&empty).unwrap();
    // No rustc, no MinGW-w64 on PATH.
    let p = Command::new(env!("CARGO_BIN_EXE_schuler"))
        .args(["export", "--platforms", "win64", "--out", "x"])
        .current_dir(tmp.path())
        .env("PATH", &empty)
        .output()
        .unwrap();
    assert!(!p.status.success());
    let e = stderr(&p);
    assert!(
        e.contains("cannot build for --platforms win64; missing:"),
        "{e}"
    );
    assert!(
        e.contains(
            "win64: the Rust target x86_64-pc-windows-gnu: rustup target add x86_64-pc-windows-gnu"
        ),
        "{e}"
    );
    assert!(
        e.contains("win64: the MinGW-w64 linker x86_64-w64-mingw32-gcc: apt-get install gcc-mingw-w64-x86-64"),
        "{e}"
    );
    assert!(!tmp.path().join("x").exists(), "the output folder was made");
}
