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

/// A prepared built-in flight over the test's FMUs.
fn prepared(name: &str, o: runner::scenario::Overrides) -> runner::scenario::Flight {
    let mut s = runner::scenario::FlyScenario::built_in(name).unwrap();
    s.apply(&o);
    s.fmu_dir = Some(common::fmu_dir().to_path_buf());
    runner::scenario::Flight::prepare(&s).unwrap()
}

/// The row: `fly long-haul --output-interval 0.01` wrote 6.76 GB with no word. Now it is
/// refused before anything is written, with the estimate (14 h at 100 rows a second:
/// 5 040 001 rows) and the ways out; `--force` passes the same check.
#[test]
fn a_trajectory_over_a_gibibyte_is_refused_unless_forced() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let e = refused(
        &[
            "fly",
            "long-haul",
            "--output-interval",
            "0.01",
            "--out",
            "lh",
        ],
        d,
    );
    assert!(
        e.contains("trajectory.csv will be about ") && e.contains(" (5040001 rows of 82 columns"),
        "{e}"
    );
    assert!(
        e.contains("--output-variables") && e.contains("--force"),
        "{e}"
    );
    assert!(!d.join("lh").exists());
    // The estimate in the message: the 6.76 GB written then, within 10 %.
    let gb: f64 = e
        .split("about ")
        .nth(1)
        .and_then(|x| x.split(" GB").next())
        .unwrap()
        .parse()
        .unwrap();
    assert!((gb / 6.76 - 1.0).abs() < 0.1, "{gb} GB");

    use runner::fly::{Trajectory, output};
    let o = runner::scenario::Overrides {
        output_interval: Some(0.01),
        ..Default::default()
    };
    let flight = prepared("long-haul", o);
    let t = Trajectory::of(&flight, &[]).unwrap();
    assert!(output::check_size(&flight, &t, false).is_err());
    let note = output::check_size(&flight, &t, true).unwrap().unwrap();
    assert!(note.starts_with("trajectory.csv will be about"), "{note}");
}

/// The estimate against a file actually written: the default flight's first minute, within
/// 10 % (the widths of its numbers are what the estimate takes as typical).
#[test]
fn the_size_estimate_is_near_the_file_written() {
    let tmp = tempfile::tempdir().unwrap();
    let o = runner::scenario::Overrides {
        stop_time: Some(60.0),
        ..Default::default()
    };
    let flight = prepared("london-amsterdam", o);
    let t = runner::fly::Trajectory::of(&flight, &[]).unwrap();
    let (bytes, rows) = runner::fly::output::estimate_bytes(&flight, &t).unwrap();
    assert_eq!(rows, 61);
    let flown = runner::fly::fly(&flight, &tmp.path().join("o"), false).unwrap();
    let actual = std::fs::metadata(&flown.csv).unwrap().len() as f64;
    assert!(
        (bytes as f64 / actual - 1.0).abs() < 0.1,
        "{bytes} estimated, {actual} written"
    );
}

/// `fly --output-variables`, as `simulate` has: only those columns, in that order, the same
/// numbers as the full file's, and the summary's `columns` saying so; a name that is no column
/// is refused with suggestions before anything is written.
#[test]
fn fly_writes_the_output_variables_asked_for() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    ok(&["fly", "--stop-time", "60", "--out", "all", "-q"], d);
    ok(
        &[
            "fly",
            "--stop-time",
            "60",
            "--out",
            "some",
            "-q",
            "--output-variables",
            "ins.lat,err.horizontal",
            "--output-variables",
            "truth.alt",
        ],
        d,
    );
    let read = |dir: &str| std::fs::read_to_string(d.join(dir).join("trajectory.csv")).unwrap();
    let (all, some) = (read("all"), read("some"));
    let header: Vec<&str> = all.lines().next().unwrap().split(',').collect();
    let at = |n: &str| header.iter().position(|h| *h == n).unwrap();
    let want = [
        at("time"),
        at("ins.lat"),
        at("err.horizontal"),
        at("truth.alt"),
    ];
    let expected: Vec<String> = all
        .lines()
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            want.map(|i| f[i]).join(",")
        })
        .collect();
    assert_eq!(some.lines().collect::<Vec<_>>(), expected);
    let s = summary(&d.join("some"));
    let cols: Vec<&str> = s["columns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap())
        .collect();
    assert_eq!(cols, ["time", "ins.lat", "err.horizontal", "truth.alt"]);
    assert_eq!(s["columns"][2]["unit"], "m");
    // The summary is the full flight's.
    assert_eq!(
        s["final_horizontal_error_m"],
        summary(&d.join("all"))["final_horizontal_error_m"]
    );
    let e = refused(
        &[
            "fly",
            "--stop-time",
            "60",
            "--out",
            "bad",
            "--output-variables",
            "ins.lta",
        ],
        d,
    );
    assert!(e.contains("--output-variables ins.lta: not a column of trajectory.csv (did you mean"));
    assert!(!d.join("bad").exists());
}

/// A step that turns the body by more than 0.1 rad: the aerobatic mission (rolls at π rad/s)
/// at 0.2 s turns it by 0.63 rad a step, and its ideal-IMU error, all of it integration, is
/// metres (4.1 m), against 0.4 mm at the default 0.01 s; `fly` warns, and the summary says so;
/// at the default step neither.
#[test]
fn a_step_long_for_the_rates_flown_is_warned_about() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let mission =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/missions/aerobatics.toml");
    let set = format!("truth.mission={}", mission.display());
    let fly = |step: &str, out: &str| {
        ok(
            &[
                "fly", "--imu", "ideal", "--set", &set, "--step", step, "--out", out, "-q",
            ],
            d,
        )
    };
    let said = fly("0.2", "long");
    let s = summary(&d.join("long"));
    let w = s["step_warning"].as_str().unwrap();
    assert!(said.contains(&format!("warning: {w}")), "{said}");
    assert!(
        w.starts_with("the step of 0.2 s turns the body by up to 0.628 rad per step"),
        "{w}"
    );
    assert!(
        w.ends_with("a step of at most 0.031 s keeps it below"),
        "{w}"
    );
    assert!(s["final_horizontal_error_m"].as_f64().unwrap() > 1.0, "{s}");

    let said = fly("0.01", "short");
    let s = summary(&d.join("short"));
    assert!(
        s.get("step_warning").is_none() && !said.contains("warning"),
        "{said}"
    );
    assert!(
        s["final_horizontal_error_m"].as_f64().unwrap() < 0.01,
        "{s}"
    );
}

/// The message rows: a NaN or out-of-range scenario value carries its file:line:col (it was
/// refused only at the FMU's first call, without one); `step = 1e308` reads as 1e308, not 309
/// digits; an Integer too large says it is out of range, with the range; `[gnss]` without
/// aiding points to `aiding = "gnss"`.
#[test]
fn value_messages_say_where_and_what() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let cases: &[(&str, &str, &str)] = &[
        (
            "nan.toml",
            "stop_time = 10\n[ins]\nbaro_noise = nan\n",
            "nan.toml:3:14: ins.baro_noise = nan: not a finite number",
        ),
        (
            "range.toml",
            "stop_time = 10\n[ins]\nbaro_time_constant = \"0.5 s\"\n",
            "range.toml:3:22: ins.baro_time_constant = 0.5 s is outside its valid range \
             [1, 100000] s",
        ),
        (
            "step.toml",
            "stop_time = 10\nstep = 1e308\n",
            "step.toml:2:8: step 1e308 s is longer than the flight: the stop time is 10 s",
        ),
        (
            "seed.toml",
            "seed = 99999999999\n",
            "seed.toml:1:8: seed 99999999999 is outside the Integer range of the INS, \
             -2147483648 … 2147483647",
        ),
        (
            "gnss.toml",
            "stop_time = 10\n[gnss]\nrate = 2\n",
            "gnss.toml:2:2: [gnss]: the receiver flies only with aiding = \"gnss\"",
        ),
    ];
    for (file, text, want) in cases {
        write(d, file, text);
        let e = refused(&["fly", file, "--out", "x"], d);
        assert!(e.starts_with(&format!("error: {want}")), "{e}");
        assert!(!d.join("x").exists());
    }
    let e = refused(&["fly", "--set", "ins.seed=99999999999", "--out", "x"], d);
    assert!(
        e.contains("99999999999 is outside the Integer range -2147483648 … 2147483647"),
        "{e}"
    );
    assert!(!e.contains("is not an integer"), "{e}");
    let e = refused(&["fly", "--set", "ins.baro_noise=nan", "--out", "x"], d);
    assert!(
        e.starts_with("error: --set ins.baro_noise=nan: ins.baro_noise = nan: not a finite"),
        "{e}"
    );
}

/// The row: the velocity and attitude captions said the free-inertial INS gives no σ while
/// the ±1σ/±3σ bands were drawn. Now they say whose σ the bands are, and the bands are there.
#[test]
fn the_error_captions_say_what_is_drawn() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    ok(&["fly", "--stop-time", "60", "--out", "o", "-q"], d);
    let html = std::fs::read_to_string(d.join("o/report.html")).unwrap();
    assert!(!html.contains("gives no velocity σ") && !html.contains("gives no attitude σ"));
    for plot in ["velocity_error.svg", "attitude_error.svg"] {
        let svg = std::fs::read_to_string(d.join("o/plots").join(plot)).unwrap();
        assert!(
            svg.contains("±1σ predicted") && svg.contains("±3σ predicted"),
            "{plot}"
        );
    }
    let caption = "envelopes the INS's error covariance predicts (free-inertial, or the filter's \
                   when GNSS-aided";
    assert_eq!(html.matches(caption).count(), 2, "{html}");
}
