//! Results a user can trust blind (issue 24): a scenario's wiring cannot half-apply, GNSS
//! outage lists are checked where they are written, `fly` says how much it will write and
//! refuses the absurd, and the messages say what is true. Each case runs the built `schuler`
//! as a user would, in a temporary folder.

mod common;
use common::{fmu, schuler, stderr};

use std::path::Path;

use serde_json::Value;

fn write(dir: &Path, name: &str, text: &str) {
    std::fs::write(dir.join(name), text).unwrap();
}

fn summary(dir: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

/// Runs `schuler` in `d`, which must fail: its one-line message.
fn refused(args: &[&str], d: &Path) -> String {
    let p = schuler(args, d);
    assert_eq!(p.status.code(), Some(1), "{args:?}: {}", stderr(&p));
    let e = stderr(&p);
    assert_eq!(e.trim_end().lines().count(), 1, "{e}");
    e
}

fn ok(args: &[&str], d: &Path) -> String {
    let p = schuler(args, d);
    assert!(p.status.success(), "{args:?}: {}", stderr(&p));
    stderr(&p)
}

/// The row: a scenario with one `[[connection]]` (truth.alt → ins.alt_ref) dropped the whole
/// default wiring and the INS flew unfed (5873 m after 60 s against σ 0.83 m). Now the
/// connection adds to the default wiring: the flight is the default flight, to the byte; with
/// `wiring = "replace"` the unfed IMU inputs are refused before the first step, by name, by
/// `fly` and `batch` alike, and nothing is written.
#[test]
fn one_connection_adds_to_the_default_wiring_and_an_unfed_ins_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let fmus = format!(
        "[fmus]\ntruth = \"{}\"\nins = \"{}\"\n",
        fmu("truth"),
        fmu("ins")
    );
    let connection = "[[connection]]\nfrom = \"truth.alt\"\nto = \"ins.alt_ref\"\n";
    write(
        d,
        "one.toml",
        &format!("stop_time = 60\n{fmus}{connection}"),
    );
    write(
        d,
        "replace.toml",
        &format!("stop_time = 60\nwiring = \"replace\"\n{fmus}{connection}"),
    );
    ok(&["fly", "one.toml", "--out", "one", "-q"], d);
    ok(&["fly", "--stop-time", "60", "--out", "default", "-q"], d);
    let csv = |dir: &str| std::fs::read(d.join(dir).join("trajectory.csv")).unwrap();
    assert!(csv("one") == csv("default"), "the flights differ");
    let s = summary(&d.join("one"));
    assert_eq!(s["completed"], true);
    // The navigation-grade INS after 60 s: well under a metre of its σ, not kilometres.
    let h = s["final_horizontal_error_m"].as_f64().unwrap();
    assert!(h < 10.0, "{s}");

    for args in [
        &["fly", "replace.toml", "--out", "r"][..],
        &["batch", "replace.toml", "--runs", "2", "--out", "r"][..],
    ] {
        let e = refused(args, d);
        assert!(
            e.contains(
                "replace.toml: the navigation reads inputs that nothing feeds: ins.dtheta_x, \
                 ins.dtheta_y, ins.dtheta_z, ins.dvel_x, ins.dvel_y, ins.dvel_z"
            ),
            "{e}"
        );
        assert!(e.contains("drop wiring = \"replace\""), "{e}");
        assert!(!d.join("r").exists());
    }

    write(d, "bad.toml", "stop_time = 60\nwiring = \"merge\"\n");
    let e = refused(&["fly", "bad.toml"], d);
    assert!(
        e.contains("bad.toml:2:10: wiring \"merge\": valid are add, replace"),
        "{e}"
    );
    write(d, "empty.toml", "wiring = \"replace\"\n");
    let e = refused(&["fly", "empty.toml"], d);
    assert!(
        e.contains("empty.toml:1:10: wiring = \"replace\" needs the [[connection]]s"),
        "{e}"
    );
}

/// GNSS aiding set by hand without the receiver: the filter's inputs are unfed, refused with
/// the way to feed them.
#[test]
fn a_filter_without_its_fixes_is_refused_naming_them() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let e = refused(
        &[
            "fly",
            "--set",
            "ins.gnss_aiding=position-velocity",
            "--stop-time",
            "10",
            "--out",
            "g",
        ],
        d,
    );
    assert!(
        e.contains(
            "nothing feeds: ins.gnss_lat, ins.gnss_lon, ins.gnss_alt, ins.gnss_v_north, \
             ins.gnss_v_east, ins.gnss_v_down, ins.gnss_fix_count"
        ),
        "{e}"
    );
    assert!(e.contains("aiding = \"gnss\""), "{e}");
    assert!(!d.join("g").exists());
}

/// The rows: `gnss.outages = "10:5,12:5"` (overlapping) and `"10:5,,20:5"` (an empty item)
/// were accepted. Now both are refused before the flight, naming the item and the character it
/// starts at, and where the list was given (the `--set`, or the scenario's file:line:col); and
/// the receiver FMU itself refuses them, so any importer (here `simulate`) gets the same.
#[test]
fn overlapping_or_empty_outages_are_refused_where_they_are_written() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let fly = |list: &str| {
        let set = format!("gnss.outages={list}");
        refused(
            &[
                "fly",
                "--aiding",
                "gnss",
                "--set",
                &set,
                "--stop-time",
                "60",
                "--out",
                "o",
            ],
            d,
        )
    };
    let e = fly("10:5,12:5");
    assert!(
        e.contains(
            "--set gnss.outages=10:5,12:5: gnss: parameter \"outages\": item 2 \"12:5\" (at \
             character 6) overlaps item 1 \"10:5\""
        ),
        "{e}"
    );
    let e = fly("10:5,,20:5");
    assert!(
        e.contains("parameter \"outages\": item 2 (at character 6) is empty"),
        "{e}"
    );
    assert!(!d.join("o").exists());

    write(
        d,
        "g.toml",
        "aiding = \"gnss\"\nstop_time = 60\n[gnss]\noutages = \"10:5,12:5\"\n",
    );
    let e = refused(&["fly", "g.toml"], d);
    assert!(
        e.contains("g.toml:4:11: gnss: parameter \"outages\": item 2"),
        "{e}"
    );

    let gnss = common::fmu_dir().join("gnss.fmu");
    runner::package::shipped_fmu("gnss", common::fmu_dir()).unwrap();
    let p = schuler(
        &[
            "simulate",
            gnss.to_str().unwrap(),
            "--start-value",
            "outages=10:5,12:5",
            "--stop-time",
            "1",
            "--output",
            "s.csv",
        ],
        d,
    );
    assert_eq!(p.status.code(), Some(1));
    let e = stderr(&p);
    assert!(
        e.contains("ERROR: parameter \"outages\": item 2 \"12:5\" (at character 6) overlaps"),
        "{e}"
    );
}

/// The row: `"100:1000"` in a 600-s flight gave `outages: []`. Now the outage still open at
/// the end is reported as such, at the last row, with when it would have ended; the receiver
/// indeed gave no fix from 100 s to the end.
#[test]
fn an_outage_open_at_the_end_is_reported_as_open() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    ok(
        &[
            "fly",
            "--aiding",
            "gnss",
            "--set",
            "gnss.outages=100:1000",
            "--stop-time",
            "600",
            "--out",
            "o",
            "-q",
        ],
        d,
    );
    let s = summary(&d.join("o"));
    let o = s["gnss_aiding"]["outages"].as_array().unwrap();
    assert_eq!(o.len(), 1, "{s}");
    assert_eq!(o[0]["open_at_end"], true);
    assert_eq!(o[0]["start_s"], 100.0);
    assert_eq!(o[0]["end_s"], 600.0);
    assert_eq!(o[0]["planned_end_s"], 1100.0);
    let text = std::fs::read_to_string(d.join("o/trajectory.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let at = |n: &str| header.iter().position(|h| *h == n).unwrap();
    let (t, valid) = (at("time"), at("gnss.valid"));
    for l in lines {
        let f: Vec<&str> = l.split(',').collect();
        let time: f64 = f[t].parse().unwrap();
        assert_eq!(f[valid] == "true", time < 100.0, "t = {time}: {}", f[valid]);
    }
}
