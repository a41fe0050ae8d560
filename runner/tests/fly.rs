//! `schuler fly` as a user runs it: the files it writes, the errors it reports for bad input
//! (one line, non-zero exit, nothing written), and a run an FMU stops (rows kept, summary
//! saying so).

mod common;
use common::{fmu, fmu3, schuler, stderr};

use std::path::{Path, PathBuf};

use runner::report::{AIDED_PLOT_FILES, MOTION_PLOT_FILES, PLOT_FILES};
use runner::scenario::{self, Flight, FlyScenario, FmuSource, Overrides};
use serde_json::Value;

/// A scenario file over the test's FMUs, with more TOML after the `[fmus]` table.
fn scenario(dir: &Path, name: &str, head: &str, tail: &str) -> PathBuf {
    let path = dir.join(name);
    let text = format!(
        "{head}\n[fmus]\ntruth = \"{}\"\nins = \"{}\"\n{tail}",
        fmu("truth"),
        fmu("ins")
    );
    std::fs::write(&path, text).unwrap();
    path
}

struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

fn read_csv(path: &Path) -> Csv {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    // Booleans (the motion platform's flags) as 0 and 1.
    let number = |x: &str| match x {
        "true" => 1.0,
        "false" => 0.0,
        x => x.parse().unwrap(),
    };
    let rows = lines.map(|l| l.split(',').map(number).collect()).collect();
    Csv { header, rows }
}

impl Csv {
    fn column(&self, name: &str) -> Vec<f64> {
        let i = self
            .header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name}"));
        self.rows.iter().map(|r| r[i]).collect()
    }
}

fn summary(dir: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

#[test]
fn an_ideal_imu_flies_the_default_scenario_without_error_and_writes_every_file() {
    let tmp = tempfile::tempdir().unwrap();
    let p = schuler(
        &["fly", "--stop-time", "60", "--imu", "ideal", "--quiet"],
        tmp.path(),
    );
    assert!(p.status.success(), "{}", stderr(&p));
    // No terminal: no progress bar; --quiet: no closing lines.
    assert_eq!(stderr(&p), "");
    assert!(p.stdout.is_empty());
    let dir = tmp.path().join("out/london-amsterdam-ideal-seed1");
    let csv = read_csv(&dir.join("trajectory.csv"));
    let truth = cosim::Fmu::open(Path::new(&fmu("truth"))).unwrap();
    let ins = cosim::Fmu::open(Path::new(&fmu("ins"))).unwrap();
    let mut want = vec!["time".to_owned()];
    want.extend(truth.outputs().map(|v| format!("truth.{}", v.name)));
    // Every output but the filter's NEES against the INS's truth_* inputs, which nothing
    // connects here (a column of it would be of zeros).
    want.extend(
        ins.outputs()
            .filter(|v| v.name != "nees")
            .map(|v| format!("ins.{}", v.name)),
    );
    want.extend(["err.north", "err.east", "err.down", "err.horizontal"].map(String::from));
    assert_eq!(csv.header, want);
    assert_eq!(csv.rows.len(), 61);
    assert_eq!(
        csv.column("time"),
        (0..=60).map(f64::from).collect::<Vec<_>>()
    );
    for (t, e) in csv.column("time").iter().zip(csv.column("err.horizontal")) {
        assert!((0.0..=0.01).contains(&e), "err.horizontal {e} m at t = {t}");
    }
    // The truth really flew: about 60 s × 98.4 m/s.
    let lat = csv.column("truth.lat");
    let lon = csv.column("truth.lon");
    let moved =
        schuler_nav::error::position_error([lat[0], lon[0], 1e4], [lat[60], lon[60], 1e4])[3];
    assert!(
        (moved - 60.0 * 26.78f64.hypot(94.69)).abs() < 1.0,
        "{moved}"
    );

    let s = summary(&dir);
    assert_eq!(s["completed"], Value::Bool(true));
    assert!(s.get("error").is_none());
    assert_eq!(s["scenario"], "london-amsterdam");
    assert_eq!(s["grade"], "ideal");
    assert_eq!(s["seed"], 1);
    assert_eq!(s["step"], 0.01);
    assert_eq!(s["steps"], 6000);
    assert_eq!(s["stop_time"], 60.0);
    let final_m = s["final_horizontal_error_m"].as_f64().unwrap();
    assert!(final_m <= 0.01, "{final_m}");
    assert_eq!(
        s["final_horizontal_error_nm"].as_f64().unwrap(),
        final_m / 1852.0
    );
    assert!(s["max_horizontal_error_m"].as_f64().unwrap() >= final_m);
    // A minute is far less than a Schuler period: no drift rate, and why.
    assert_eq!(s["drift_rate_nm_per_h"], Value::Null);
    assert!(
        s["drift_rate_note"]
            .as_str()
            .unwrap()
            .contains("Schuler period")
    );
    for k in ["north", "east", "down"] {
        assert!(s["final_sigma_m"][k].is_number(), "{k}");
    }
    assert!(s["wall_time_s"].as_f64().unwrap() > 0.0);
    assert!(s["steps_per_second"].as_f64().unwrap() > 0.0);

    let report = std::fs::read_to_string(dir.join("report.html")).unwrap();
    let optional = |f: &&&str| MOTION_PLOT_FILES.contains(f) || AIDED_PLOT_FILES.contains(f);
    for file in PLOT_FILES.iter().filter(|f| !optional(f)) {
        let svg = std::fs::read_to_string(dir.join("plots").join(file)).unwrap();
        assert!(
            svg.starts_with("<svg ") && svg.trim_end().ends_with("</svg>"),
            "{file}"
        );
        assert!(svg.contains("<title>"), "{file}");
        assert!(report.contains(&format!("src=\"plots/{file}\"")), "{file}");
    }
    assert!(report.contains("Completed"));
    // Not a recorded track: no fit residual.
    assert!(s.get("track_fit_m").is_none());
    assert!(!report.contains("fit residual"));
}

/// A recorded track's fit residual, as the truth computes it, in the printed summary,
/// `summary.json` and the report. `recorded-track.csv` is a flight sampled at 1 Hz with 5 m
/// of noise per axis; the fit's residual is σ √(1 − p/N) per axis for p coefficients per
/// axis and N samples (p/N = 0.153: 91 on 504), 6.51 m horizontally and 4.60 m vertically,
/// within ±10 % (over four of the RMS's standard deviations, 2.2 % and 3.1 %;
/// `fmu-truth/tests/missions.rs` derives it).
#[test]
fn a_recorded_track_reports_its_fit_residual() {
    let tmp = tempfile::tempdir().unwrap();
    let track =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/missions/recorded-track.csv");
    let file = scenario(
        tmp.path(),
        "track.toml",
        &format!("mission = \"{}\"\nimu = \"ideal\"", track.display()),
        "",
    );
    let p = schuler(
        &[
            "fly",
            file.to_str().unwrap(),
            "--stop-time",
            "10",
            "--step",
            "0.5",
        ],
        tmp.path(),
    );
    assert!(p.status.success(), "{}", stderr(&p));
    let out = String::from_utf8_lossy(&p.stdout);
    let line = out
        .lines()
        .find(|l| l.starts_with("recorded track fit residual: RMS "))
        .unwrap_or_else(|| panic!("{out}"));
    let s = summary(&tmp.path().join("out/track-ideal-seed1"));
    let fit = &s["track_fit_m"];
    let get = |k: &str| fit[k].as_f64().unwrap_or_else(|| panic!("{k}: {s}"));
    eprintln!("{line}; summary.json {fit}");
    assert!((get("rms_horizontal") / 6.51 - 1.0).abs() < 0.1, "{fit}");
    assert!((get("rms_vertical") / 4.60 - 1.0).abs() < 0.1, "{fit}");
    assert!(get("max_horizontal") > get("rms_horizontal"));
    assert!(get("max_vertical") > get("rms_vertical"));
    let report =
        std::fs::read_to_string(tmp.path().join("out/track-ideal-seed1/report.html")).unwrap();
    assert!(report.contains("recorded track fit residual"));
}

#[test]
fn bad_input_is_one_line_a_non_zero_exit_and_no_output() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    std::fs::write(
        d.join("syntax.toml"),
        "name = \"x\"\nimu = \"ideal\"\nstep 0.01\n",
    )
    .unwrap();
    scenario(
        d,
        "variable.toml",
        "",
        "[[connection]]\nfrom = \"truth.latt\"\nto = \"ins.lat0\"\nkind = \"parameter\"\n",
    );
    std::fs::write(
        d.join("missing.toml"),
        format!(
            "[fmus]\ntruth = \"{}\"\nins = \"no/such/ins.fmu\"\n",
            fmu("truth")
        ),
    )
    .unwrap();
    scenario(d, "grade.toml", "", "[ins]\nimu_grade = \"tactcal\"\n");
    scenario(d, "type.toml", "", "[ins]\nseed = 2.5\n");
    scenario(d, "unknown.toml", "", "[ins]\nbaro_nose = 1.0\n");
    let cases: &[(&[&str], &str)] = &[
        (&["fly", "syntax.toml"], "syntax.toml:3:"),
        (
            &["fly", "variable.toml"],
            "unknown variable \"latt\" (did you mean lat",
        ),
        (&["fly", "missing.toml"], "no/such/ins.fmu not found"),
        (
            &["fly", "grade.toml"],
            "grade.toml:6:13: unknown IMU grade \"tactcal\"",
        ),
        (
            &["fly", "type.toml"],
            "type.toml:6:8: ins.seed is Integer, not a float",
        ),
        (
            &["fly", "unknown.toml"],
            "unknown variable \"baro_nose\" (did you mean baro_noise",
        ),
        (&["fly", "--step", "0"], "step must be > 0, got 0"),
        (
            &["fly", "--aiding", "gnss", "--set", "gnss.rate=3"],
            "gnss.rate = 3 Hz: the fixes every 0.3333333333333333 s do not fall on the steps of \
             0.01 s",
        ),
        (
            // Two steps a frame, but 2e-7 of a frame off each: 0.2 % of one by 233 s.
            &["fly", "leans", "--set", "motion.frame_rate=50.00001"],
            "motion.frame_rate = 50.00001 Hz: the frames every",
        ),
        (
            &["fly", "leans", "--set", "motion.frame_rate=30"],
            "motion.frame_rate = 30 Hz: the frames every 0.03333333333333333 s do not fall on \
             the steps of 0.01 s",
        ),
        (&["fly", "--step", "-0.01"], "step must be > 0, got -0.01"),
        (
            &["fly", "--imu", "perfect"],
            "unknown IMU grade \"perfect\" (",
        ),
        (&["fly", "--imu", "tactcal"], "did you mean tactical?"),
        (&["fly", "london-glasgo"], "did you mean london-glasgow?"),
        (
            &["fly", "nothere.toml"],
            "scenario file nothere.toml not found",
        ),
        (
            &["fly", "--step", "0.01", "--output-interval", "0.015"],
            "not an integer multiple of the step",
        ),
        (&["fly", "--stop-time", "0"], "stop_time must be > 0"),
    ];
    for (args, want) in cases {
        let mut args = args.to_vec();
        args.extend(["--out", "result"]);
        let p = schuler(&args, d);
        let err = stderr(&p);
        assert!(!p.status.success(), "{args:?} accepted");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("error: "), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err:?} lacks {want:?}");
        assert!(!d.join("result").exists(), "{args:?} wrote output");
    }
    // Every grade names a setting the INS knows.
    let ins = cosim::Fmu::open(Path::new(&fmu("ins"))).unwrap();
    let described = ins
        .variable("imu_grade")
        .unwrap()
        .description
        .clone()
        .unwrap();
    for g in schuler_nav::imu_grade::ImuGrade::ALL.map(|g| g.name()) {
        assert!(described.contains(g), "{g} not in \"{described}\"");
    }
}

#[test]
fn a_stop_time_past_the_mission_end_is_refused_before_anything_runs() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let file = scenario(d, "past.toml", "imu = \"navigation\"\nseed = 4", "");
    for stop in ["3700", "1e12"] {
        let p = schuler(
            &[
                "fly",
                file.to_str().unwrap(),
                "--stop-time",
                stop,
                "--out",
                "r",
            ],
            d,
        );
        assert!(!p.status.success());
        let err = stderr(&p);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.contains("past the end of the mission at 3600 s"),
            "{err}"
        );
        assert!(!d.join("r").exists(), "nothing written");
    }
}

#[test]
fn a_run_an_fmu_stops_keeps_its_rows_and_says_which_fmu_and_why() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    // A stale summary of an earlier, complete run must not survive.
    std::fs::create_dir_all(d.join("out/stopped-navigation-seed4")).unwrap();
    std::fs::write(
        d.join("out/stopped-navigation-seed4/summary.json"),
        "{\"completed\": true}",
    )
    .unwrap();
    let file = scenario(
        d,
        "stopped.toml",
        "imu = \"navigation\"\nseed = 4",
        &format!(
            "decay = \"{}\"\n[decay]\nfail_with = \"error\"\nfail_after = 1800\n",
            fmu("decay")
        ),
    );
    let p = schuler(&["fly", file.to_str().unwrap(), "--step", "0.5"], d);
    assert!(!p.status.success());
    let err = stderr(&p);
    let last = err.lines().last().unwrap();
    assert!(
        last.starts_with("error: decay: fmi2DoStep at t = 1800 (step 0.5) returned Error"),
        "{err}"
    );
    assert!(last.contains("\"completed\": false"), "{err}");
    let dir = d.join("out/stopped-navigation-seed4");
    let csv = read_csv(&dir.join("trajectory.csv"));
    assert_eq!(csv.rows.len(), 1801);
    assert_eq!(*csv.column("time").last().unwrap(), 1800.0);
    let s = summary(&dir);
    assert_eq!(s["completed"], Value::Bool(false));
    assert_eq!(s["end_time"], 1800.0);
    assert_eq!(s["stop_time"], 3600.0, "the mission's end, by default");
    assert_eq!(s["steps"], 3600);
    assert_eq!(s["rows"], 1801);
    assert_eq!(s["grade"], "navigation");
    assert_eq!(s["seed"], 4);
    let f = &s["failure"];
    assert_eq!(f["fmu"], "decay");
    assert_eq!(f["call"], "fmi2DoStep");
    assert_eq!(f["time"], 1800.0);
    assert_eq!(f["status"], "Error");
    // The FMU's own words, as it logged them.
    let message = f["message"].as_str().unwrap();
    assert!(
        message.starts_with("[decay]") && message.contains("fail_with = error after 1800 s"),
        "{f}"
    );
    let h = csv.column("err.horizontal");
    let final_m = s["final_horizontal_error_m"].as_f64().unwrap();
    assert!((final_m - h[1800]).abs() <= 1e-15 * h[1800]);
    let report = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(report.contains("Incomplete"));
    assert!(
        report.contains("decay returned Error from fmi2DoStep at t = 1800 s"),
        "report"
    );
    // The closing lines still tell what was flown.
    assert!(String::from_utf8_lossy(&p.stdout).contains("1800 s in 3600 steps"));
}

#[test]
fn fmi3_flies_the_bytes_of_fmi2() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let fly = |fmi: &str| {
        let out = format!("fmi{fmi}");
        let p = schuler(
            &[
                "fly",
                "london-glasgow",
                "--fmi",
                fmi,
                "--imu",
                "tactical",
                "--seed",
                "7",
                "--stop-time",
                "120",
                "--output-interval",
                "0.5",
                "--out",
                &out,
                "--quiet",
            ],
            d,
        );
        assert!(p.status.success(), "--fmi {fmi}: {}", stderr(&p));
        let dir = d.join(out);
        let mut s = summary(&dir);
        for wall in ["wall_time_s", "steps_per_second"] {
            s.as_object_mut().unwrap().remove(wall);
        }
        (std::fs::read(dir.join("trajectory.csv")).unwrap(), s)
    };
    let (two, s2) = fly("2");
    let (three, s3) = fly("3");
    assert!(two == three, "trajectory.csv differs between --fmi 2 and 3");
    assert_eq!(s2, s3, "summary.json, but for the wall time");
    // Not two empty flights: 241 rows, an INS that has drifted.
    let csv = read_csv(&d.join("fmi3/trajectory.csv"));
    assert_eq!(csv.rows.len(), 241);
    assert!(*csv.column("err.horizontal").last().unwrap() > 1.0);

    // The default is 2, and another version is refused by name before anything runs.
    let p = schuler(&["fly", "--fmi", "4", "--out", "r"], d);
    assert!(!p.status.success());
    assert!(
        stderr(&p).contains("unknown FMI version \"4\" (valid: 2, 3)"),
        "{}",
        stderr(&p)
    );
    assert!(!d.join("r").exists());
}

#[test]
fn a_run_an_fmi3_fmu_stops_names_its_fmi3_call_and_its_own_words() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let file = scenario(
        d,
        "stopped3.toml",
        "imu = \"navigation\"",
        &format!(
            "decay = \"{}\"\n[decay]\nfail_with = \"error\"\nfail_after = 10\n",
            fmu3("decay")
        ),
    );
    let p = schuler(
        &[
            "fly",
            file.to_str().unwrap(),
            "--stop-time",
            "20",
            "--step",
            "0.5",
            "--quiet",
        ],
        d,
    );
    assert!(!p.status.success());
    let err = stderr(&p);
    assert!(
        err.lines()
            .last()
            .unwrap()
            .starts_with("error: decay: fmi3DoStep at t = 10 (step 0.5) returned Error"),
        "{err}"
    );
    let f = &summary(&d.join("out/stopped3-navigation-seed1"))["failure"];
    assert_eq!(f["call"], "fmi3DoStep");
    let message = f["message"].as_str().unwrap();
    assert!(
        message.starts_with("[decay]") && message.contains("fail_with = error after 10 s"),
        "{f}"
    );
}

#[test]
fn a_setup_the_fmus_refuse_at_initialization_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    std::fs::write(
        d.join("bad-mission.toml"),
        "[start]\nlat = 0.1\nlon = = 2\n",
    )
    .unwrap();
    let file = scenario(d, "refused.toml", "mission = \"bad-mission.toml\"", "");
    let p = schuler(&["fly", file.to_str().unwrap(), "--out", "result"], d);
    assert!(!p.status.success());
    let err = stderr(&p);
    // The FMU's own message, then the error.
    assert!(err.contains("bad-mission.toml: line 3, column"), "{err}");
    assert!(
        err.lines()
            .last()
            .unwrap()
            .starts_with("error: truth: fmi2ExitInitializationMode at t = 0 returned Error"),
        "{err}"
    );
    assert!(!d.join("result").exists());
}

#[test]
fn the_example_scenarios_fly() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files: Vec<PathBuf> = std::fs::read_dir(root.join("scenarios"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 2, "{files:?}");
    let tmp = tempfile::tempdir().unwrap();
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap();
        let mut s = FlyScenario::parse(&file, &text).unwrap();
        assert!(s.description.is_some(), "{}", file.display());
        for (id, source, _) in &mut s.fmus {
            assert_eq!(*source, FmuSource::Shipped(id.clone()));
            *source = FmuSource::File(fmu(id).into());
        }
        // The whole mission at a coarse step: its stop time must be the mission's end.
        s.apply(&Overrides {
            step: Some(0.5),
            output_interval: Some(10.0),
            ..Overrides::default()
        });
        let flight = Flight::prepare(&s).unwrap();
        let flown = runner::fly::fly(&flight, &tmp.path().join(&flight.name), false).unwrap();
        let sum = &flown.summary;
        assert!(sum.completed, "{}: {:?}", file.display(), sum.error);
        assert_eq!(sum.end_time, flight.options.stop_time);
        assert!(sum.final_error[3].is_finite() && sum.final_sigma[0] > 0.0);
    }
}

#[test]
fn scenarios_lists_the_built_ins() {
    let tmp = tempfile::tempdir().unwrap();
    let p = schuler(&["scenarios"], tmp.path());
    assert!(p.status.success());
    let out = String::from_utf8_lossy(&p.stdout);
    for (name, _) in scenario::BUILT_IN {
        assert_eq!(
            out.lines().filter(|l| l.starts_with(name)).count(),
            1,
            "{out}"
        );
    }
}

#[test]
fn the_leans_scenario_flies_the_motion_platform_and_shows_the_leans_after_the_roll_out() {
    let tmp = tempfile::tempdir().unwrap();
    let p = schuler(&["fly", "leans", "--quiet"], tmp.path());
    assert!(p.status.success(), "{}", stderr(&p));
    let dir = tmp.path().join("out/leans-navigation-seed1");
    let csv = read_csv(&dir.join("trajectory.csv"));
    let (t, bank) = (csv.column("time"), csv.column("truth.roll"));
    let perceived = csv.column("motion.perceived_roll_aircraft");
    let leans = csv.column("motion.leans");
    assert_eq!(*t.last().unwrap(), 233.0);
    let (mut opposite, mut leans_after) = (0.0f64, 0);
    for i in 0..t.len() {
        if t[i] <= 110.0 {
            // Rolled into below the canals' threshold: the bank is not perceived.
            assert!(perceived[i].abs() < 1f64.to_radians(), "t = {}", t[i]);
        }
        if t[i] >= 113.5 {
            assert!(bank[i].abs() < 1e-3);
            opposite = opposite.min(perceived[i]);
            leans_after += usize::from(leans[i] == 1.0);
        }
        for k in 1..=6 {
            let l = csv.column(&format!("motion.leg_{k}"))[i];
            assert!((1.2..=1.9).contains(&l), "leg_{k} = {l} at {}", t[i]);
        }
    }
    // As the C-ABI test of the FMU alone finds: about −19° perceived, leans for over 5 s
    // (rows every 0.1 s).
    assert!(opposite < -10f64.to_radians(), "{opposite}");
    assert!(leans_after > 50, "{leans_after} rows");
    assert_eq!(*leans.last().unwrap(), 0.0);
    let report = std::fs::read_to_string(dir.join("report.html")).unwrap();
    for file in PLOT_FILES.iter().filter(|f| !AIDED_PLOT_FILES.contains(f)) {
        let svg = std::fs::read_to_string(dir.join("plots").join(file)).unwrap();
        assert!(svg.contains("<title>"), "{file}");
        assert!(report.contains(&format!("src=\"plots/{file}\"")), "{file}");
    }
    let bank_svg = std::fs::read_to_string(dir.join("plots/perceived_bank.svg")).unwrap();
    assert!(bank_svg.contains("<polygon"), "the leans are shaded");
    // Both pilots have the leans in the hold (the 30° bank is not perceived): both shaded.
    for label in ["leans in the aircraft", "leans on the platform"] {
        assert!(bank_svg.contains(label), "{label}");
    }
}
