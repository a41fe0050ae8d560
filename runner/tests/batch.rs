//! `schuler batch` and `schuler merge` as a user runs them: the same bytes on one or two
//! threads, in one batch or four merged shards, in one go or killed and resumed; bad input
//! refused in one line; failed runs recorded while the batch goes on. And the physics: the
//! noise laws of the IMU and the INS's predicted σ against the Monte Carlo spread (run in
//! release builds, as `tests/run` does; skipped in debug builds, where they take minutes).

mod common;
use common::{fmu, fmu_dir, schuler};

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use cosim::{Master, Value, VarRef};
use runner::scenario::{self, Flight, FlyScenario};
use serde_json::Value as Json;

fn ok(args: &[&str], cwd: &Path) -> String {
    let p = schuler(args, cwd);
    assert!(
        p.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&p.stderr)
    );
    String::from_utf8_lossy(&p.stdout).into_owned()
}

fn read(dir: &Path, file: &str) -> String {
    std::fs::read_to_string(dir.join(file))
        .unwrap_or_else(|e| panic!("{}: {e}", dir.join(file).display()))
}

/// summary.json without what may differ between equal batches: the wall time and the rate.
fn summary(dir: &Path) -> Json {
    let mut j: Json = serde_json::from_str(&read(dir, "summary.json")).unwrap();
    let o = j.as_object_mut().unwrap();
    assert!(o.remove("wall_time_s").unwrap().as_f64().unwrap() > 0.0);
    assert!(o.remove("runs_per_second").is_some());
    j
}

/// stats.csv, runs.csv and summary.json of two folders are the same.
fn assert_same_results(a: &Path, b: &Path) {
    for file in ["stats.csv", "runs.csv"] {
        assert!(
            read(a, file) == read(b, file),
            "{file} differs between {} and {}",
            a.display(),
            b.display()
        );
    }
    assert_eq!(summary(a), summary(b));
}

/// A short flight: 60 s at 10 Hz, a row every 10 s.
const SHORT: &[&str] = &[
    "--stop-time",
    "60",
    "--step",
    "0.1",
    "--output-interval",
    "10",
    "--quiet",
];

fn args<'a>(head: &[&'a str], tail: &[&'a str]) -> Vec<&'a str> {
    head.iter().chain(tail).copied().collect()
}

fn csv_rows(text: &str) -> Vec<BTreeMap<String, String>> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    lines
        .map(|l| {
            // No quoted fields with commas in the tests that read them this way.
            header
                .iter()
                .zip(l.split(','))
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect()
        })
        .collect()
}

#[test]
fn one_and_two_threads_write_the_same_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    ok(
        &args(
            &["batch", "--runs", "6", "--threads", "1", "--out", "one"],
            SHORT,
        ),
        d,
    );
    ok(
        &args(
            &["batch", "--runs", "6", "--threads", "2", "--out", "two"],
            SHORT,
        ),
        d,
    );
    assert_same_results(&d.join("one"), &d.join("two"));

    let dir = d.join("one");
    let runs = csv_rows(&read(&dir, "runs.csv"));
    assert_eq!(runs.len(), 6);
    for (i, r) in runs.iter().enumerate() {
        assert_eq!(r["run"], i.to_string());
        assert_eq!(
            r["seed"],
            runner::batch::setup::run_seed(1, i as u64).to_string()
        );
        assert_eq!(r["status"], "ok");
        assert_eq!(r["end_time"], "60");
        let h: f64 = r["final_horizontal"].parse().unwrap();
        let n: f64 = r["final_north"].parse().unwrap();
        let e: f64 = r["final_east"].parse().unwrap();
        assert_eq!(h, n.hypot(e));
        assert!(h > 0.0 && h < 100.0, "{h}");
    }
    let stats = csv_rows(&read(&dir, "stats.csv"));
    let times: Vec<&str> = stats.iter().map(|r| r["time"].as_str()).collect();
    assert_eq!(times, ["0", "10", "20", "30", "40", "50", "60"]);
    // The last row's mean north error is the mean of the runs' final north errors.
    let last = stats.last().unwrap();
    assert_eq!(last["n"], "6");
    let mean: f64 = runs
        .iter()
        .map(|r| r["final_north"].parse::<f64>().unwrap())
        .sum::<f64>()
        / 6.0;
    let got: f64 = last["mean_north"].parse().unwrap();
    assert!((got - mean).abs() < 1e-6, "{got} vs {mean}");
    assert!(last["sigma_north"].parse::<f64>().unwrap() > 0.0);

    let s = summary(&dir);
    assert_eq!(s["runs"], 6);
    assert_eq!(s["ok"], 6);
    assert_eq!(s["failed"], 0);
    assert_eq!(s["grade"], "navigation");
    assert_eq!(s["seed"], 1);
    let mut finals: Vec<f64> = runs
        .iter()
        .map(|r| r["final_horizontal"].parse().unwrap())
        .collect();
    finals.sort_by(f64::total_cmp);
    let cep50 = s["cep50_m"].as_f64().unwrap();
    assert_eq!(cep50, 0.5 * (finals[2] + finals[3]));
    assert_eq!(s["cep50_nm"].as_f64().unwrap(), cep50 / 1852.0);
    // A minute is far less than a Schuler period: no drift rate.
    assert_eq!(s["drift_rate_nm_per_h"], serde_json::Value::Null);
    let report = read(&dir, "report.html");
    let aided_only = runner::report::batch::AIDED_PLOT_FILES;
    for file in runner::report::batch::PLOT_FILES
        .iter()
        .filter(|f| !aided_only.contains(f))
    {
        let svg = read(&dir.join("plots"), file);
        assert!(svg.starts_with("<svg ") && svg.trim_end().ends_with("</svg>"));
        assert!(report.contains(&format!("src=\"plots/{file}\"")), "{file}");
    }
    // The seed matters: another batch seed flies other runs.
    ok(
        &args(
            &["batch", "--runs", "2", "--seed", "2", "--out", "s2"],
            SHORT,
        ),
        d,
    );
    let other = csv_rows(&read(&d.join("s2"), "runs.csv"));
    assert_ne!(other[0]["final_north"], runs[0]["final_north"]);
}

#[test]
fn four_merged_shards_are_the_unsharded_batch_byte_for_byte() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    ok(
        &args(
            &["batch", "--runs", "10", "--threads", "2", "--out", "all"],
            SHORT,
        ),
        d,
    );
    let mut parts = Vec::new();
    for k in 0..4 {
        let (shard, out) = (format!("{k}/4"), format!("part{k}"));
        let out_text = ok(
            &args(
                &[
                    "batch",
                    "--runs",
                    "10",
                    "--threads",
                    "1",
                    "--shard",
                    &shard,
                    "--out",
                    &out,
                ],
                SHORT,
            ),
            d,
        );
        assert!(out_text.is_empty(), "--quiet: {out_text}");
        let dir = d.join(&out);
        assert!(dir.join("partial.json").is_file());
        assert!(!dir.join("stats.csv").exists());
        parts.push(out);
    }
    let mut merge = vec!["merge"];
    // Any order of the parts.
    merge.extend(parts.iter().rev().map(String::as_str));
    merge.extend(["--out", "merged"]);
    let said = ok(&merge, d);
    assert!(said.contains("10 runs (10 ok, 0 failed)"), "{said}");
    assert_same_results(&d.join("all"), &d.join("merged"));
    assert_eq!(
        std::fs::read_dir(d.join("merged/plots")).unwrap().count(),
        runner::report::batch::PLOT_FILES.len() - runner::report::batch::AIDED_PLOT_FILES.len()
    );

    // A shard missing or given twice is refused.
    let p = schuler(&["merge", "part0", "part1", "part2", "--out", "m2"], d);
    let err = String::from_utf8_lossy(&p.stderr);
    assert!(!p.status.success());
    assert!(err.contains("shard 3/4 is missing"), "{err}");
    let p = schuler(
        &["merge", "part0", "part1", "part2", "part2", "--out", "m3"],
        d,
    );
    let err = String::from_utf8_lossy(&p.stderr);
    assert!(err.contains("are both shard 2/4"), "{err}");
}

fn journaled(dir: &Path) -> usize {
    match runner::batch::journal::read_journal(dir) {
        Ok(Some(j)) => j.records.len(),
        _ => 0,
    }
}

#[test]
fn a_killed_batch_resumes_to_the_uninterrupted_result() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    // Runs long enough for the kill to come in the middle (a debug build steps the FMUs some
    // hundred times slower): 12 runs of 36 000 steps, or of 600 in a debug build.
    let (stop, step) = if cfg!(debug_assertions) {
        ("600", "1")
    } else {
        ("3600", "0.1")
    };
    let flight = [
        "--runs",
        "12",
        "--stop-time",
        stop,
        "--step",
        step,
        "--output-interval",
        "60",
        "--quiet",
    ];
    ok(
        &args(&["batch", "--threads", "1", "--out", "whole"], &flight),
        d,
    );

    fmu_dir();
    let mut child = Command::new(env!("CARGO_BIN_EXE_schuler"))
        .args(args(&["batch", "--threads", "1", "--out", "cut"], &flight))
        .current_dir(d)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let began = Instant::now();
    let cut = d.join("cut");
    while journaled(&cut) < 3 {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the batch ended before it was killed"
        );
        assert!(began.elapsed() < Duration::from_secs(120));
        std::thread::sleep(Duration::from_millis(1));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let kept = journaled(&cut);
    assert!((3..12).contains(&kept), "{kept} runs journaled");
    assert!(!cut.join("stats.csv").exists());

    let said = ok(
        &args(
            &["batch", "--threads", "2", "--out", "cut", "--resume"],
            &flight,
        )
        .into_iter()
        .filter(|a| *a != "--quiet")
        .collect::<Vec<_>>(),
        d,
    );
    assert!(
        said.contains(&format!("resumed {kept} finished runs")),
        "{said}"
    );
    assert_same_results(&d.join("whole"), &cut);
    assert_eq!(journaled(&cut), 12);

    // A resume of another batch is refused, naming the difference.
    let p = schuler(
        &args(
            &["batch", "--seed", "9", "--out", "cut", "--resume"],
            &flight,
        ),
        d,
    );
    let err = String::from_utf8_lossy(&p.stderr);
    assert!(!p.status.success());
    assert!(err.contains("different seeds (1 and 9)"), "{err}");
}

#[test]
fn bad_input_is_one_line_a_non_zero_exit_and_no_output() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let cases: &[(&[&str], &str)] = &[
        (&["batch", "--runs", "0"], "--runs must be at least 1"),
        (
            &["batch", "--runs", "4", "--shard", "5/4"],
            "K must be in 0..4",
        ),
        (
            &["batch", "--runs", "4", "--shard", "a/b"],
            "not of the form K/M",
        ),
        (
            &["batch", "--runs", "4", "--shard", "2"],
            "not of the form K/M",
        ),
        (
            &["batch", "--runs", "4", "--shard", "0/0"],
            "M must be at least 1",
        ),
        (
            &["batch", "--runs", "4", "--threads", "0"],
            "--threads must be at least 1",
        ),
        (
            &["batch", "--runs", "4", "--imu", "tactcal"],
            "did you mean tactical?",
        ),
        (&["batch", "--runs", "4", "--step", "0"], "step must be > 0"),
        (
            &["batch", "--runs", "4", "--output-interval", "0.015"],
            "not an integer multiple of the step",
        ),
        (&["batch", "nowhere.toml", "--runs", "4"], "not found"),
        // No run can start: refused before any file, not four failed runs. Run 0's seed is
        // splitmix64(1·2³²) >> 33 (Steele, Lea & Flood's finalizer, computed outside Rust).
        (
            &["batch", "--runs", "4", "--imu", "custom"],
            "run 0 (seed 1645620493) cannot start",
        ),
    ];
    for (a, want) in cases {
        let mut a = a.to_vec();
        a.extend(["--out", "result"]);
        let p = schuler(&a, d);
        let err = String::from_utf8_lossy(&p.stderr);
        assert!(!p.status.success(), "{a:?} accepted");
        assert_eq!(err.lines().count(), 1, "{a:?}: {err}");
        assert!(err.starts_with("error: "), "{a:?}: {err}");
        assert!(err.contains(want), "{a:?}: {err:?} lacks {want:?}");
        assert!(!d.join("result").exists(), "{a:?} wrote output");
    }

    // Partial results of other batches are not merged.
    let shard = |extra: &[&str], k: &str, out: &str| {
        let mut a = vec!["batch", "--runs", "2", "--shard", k, "--out", out];
        a.extend(extra);
        a.extend(["--stop-time", "10", "--step", "0.5", "--quiet"]);
        ok(&a, d);
    };
    shard(&[], "0/2", "a0");
    shard(&[], "1/2", "a1");
    shard(&["--seed", "2"], "1/2", "seed2");
    shard(&["london-glasgow"], "1/2", "glasgow");
    shard(&["--imu", "tactical"], "1/2", "tactical");
    let merge_err = |other: &str| {
        let p = schuler(&["merge", "a0", other, "--out", "m"], d);
        assert!(!p.status.success(), "{other} merged");
        assert!(!d.join("m").exists());
        let e = String::from_utf8_lossy(&p.stderr).into_owned();
        assert_eq!(e.lines().count(), 1, "{e}");
        e
    };
    let e = merge_err("seed2");
    assert!(e.contains("they are of different seeds (1 and 2)"), "{e}");
    let e = merge_err("glasgow");
    assert!(
        e.contains("different scenarios (london-amsterdam and london-glasgow)"),
        "{e}"
    );
    let e = merge_err("tactical");
    assert!(
        e.contains("different IMU grades (navigation and tactical)"),
        "{e}"
    );
    let e = merge_err("nothing-here");
    assert!(e.contains("partial.json not found"), "{e}");
    ok(&["merge", "a0", "a1", "--out", "m", "--quiet"], d);
}

/// A scenario file over the test's FMUs, with more TOML after the `[fmus]` table.
fn scenario(dir: &Path, name: &str, head: &str, extra_fmus: &str, tail: &str) -> PathBuf {
    let path = dir.join(name);
    let text = format!(
        "{head}\n[fmus]\ntruth = \"{}\"\nins = \"{}\"\n{extra_fmus}\n{tail}",
        fmu("truth"),
        fmu("ins")
    );
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn failed_runs_are_recorded_and_the_batch_goes_on() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    // The INS's initial roll (truth + a seed's initial error, either sign) sets a decay FMU's
    // rate k, whose range is [0, 1e6]: the runs with a negative initial roll error fail in
    // initialization, the others fly.
    let file = scenario(
        d,
        "roll.toml",
        "name = \"roll\"",
        &format!("decay = \"{}\"", fmu("decay")),
        "[[connection]]\nfrom = \"truth.alt\"\nto = \"ins.alt_ref\"\n\
         [[connection]]\nfrom = \"truth\"\nto = \"ins\"\n\
         [[connection]]\nfrom = \"truth\"\nto = \"ins\"\nkind = \"parameter\"\nsuffix = \"0\"\n\
         [[connection]]\nfrom = \"ins.roll\"\nto = \"decay.k\"\nkind = \"parameter\"\n",
    );
    let f = file.to_str().unwrap();
    let said = ok(
        &[
            "batch",
            f,
            "--runs",
            "8",
            "--stop-time",
            "10",
            "--step",
            "0.5",
            "--out",
            "r",
        ],
        d,
    );
    let dir = d.join("r");
    let runs = csv_rows(&read(&dir, "runs.csv"));
    let failed: Vec<_> = runs.iter().filter(|r| r["status"] == "failed").collect();
    let good: Vec<_> = runs.iter().filter(|r| r["status"] == "ok").collect();
    assert_eq!(failed.len() + good.len(), 8);
    assert!(!failed.is_empty() && !good.is_empty(), "{runs:?}");
    let text = read(&dir, "runs.csv");
    for line in text.lines().filter(|l| l.contains(",failed,")) {
        assert!(
            line.contains("cannot initialize ins.roll -> decay.k")
                && line.contains("outside the valid range [0, 1000000]"),
            "{line}"
        );
    }
    for r in &good {
        assert_eq!(r["end_time"], "10");
        assert_eq!(r["message"], "");
    }
    let s = summary(&dir);
    assert_eq!(s["runs"], 8);
    assert_eq!(s["failed"], failed.len());
    assert_eq!(s["ok"], good.len());
    let stats = csv_rows(&read(&dir, "stats.csv"));
    assert_eq!(stats[0]["n"], good.len().to_string());
    assert!(
        said.contains(&format!("{} runs failed", failed.len())),
        "{said}"
    );

    // A decay FMU that fails every step after 5 s: every run fails in its doStep, all are
    // recorded, and the batch says so with a non-zero exit. (A stop time past the mission's
    // end is refused before any run.)
    let short = scenario(
        d,
        "short.toml",
        "name = \"short\"",
        &format!("decay = \"{}\"", fmu("decay")),
        "[decay]\nfail_with = \"error\"\nfail_after = 5\n",
    );
    let p = schuler(
        &[
            "batch",
            short.to_str().unwrap(),
            "--runs",
            "3",
            "--stop-time",
            "8",
            "--step",
            "0.5",
            "--output-interval",
            "0.5",
            "--out",
            "past",
            "--quiet",
        ],
        d,
    );
    assert!(!p.status.success());
    let err = String::from_utf8_lossy(&p.stderr);
    assert!(err.contains("every run failed"), "{err}");
    let runs = csv_rows(&read(&d.join("past"), "runs.csv"));
    assert_eq!(runs.len(), 3);
    for r in &runs {
        assert_eq!(r["status"], "failed");
        assert_eq!(r["end_time"], "5");
        assert!(r["message"].contains("decay: fmi2DoStep at t = 5"), "{r:?}");
    }
    assert_eq!(summary(&d.join("past"))["failed"], 3);
}

// ---------------------------------------------------------------------------------------------
// Physics.

/// Flies `runs` seeds of a scenario and gives, per seed, the recorded values at every output
/// time (`names` in order).
fn fly_seeds(file: &Path, runs: u64, names: &[&str]) -> (Vec<f64>, Vec<Vec<Vec<f64>>>) {
    fmu_dir();
    let text = std::fs::read_to_string(file).unwrap();
    let mut s = FlyScenario::parse(file, &text).unwrap();
    s.apply(&scenario::Overrides {
        seed: Some(0),
        ..Default::default()
    });
    let mut flight = Flight::prepare(&s).unwrap();
    flight.system.record = Some(names.iter().map(|n| VarRef::parse(n).unwrap()).collect());
    let at = flight
        .system
        .parameters
        .iter()
        .rposition(|(r, _)| r.to_string() == "ins.seed")
        .unwrap();
    let mut times = Vec::new();
    let mut all = Vec::new();
    for i in 0..runs {
        flight.system.parameters[at].1 = Value::Integer(runner::batch::setup::run_seed(1, i));
        let mut m = Master::new(&flight.system, flight.options.clone()).unwrap();
        let mut rows = Vec::new();
        times.clear();
        m.run(|t, o| {
            times.push(t);
            rows.push(
                o.values()
                    .iter()
                    .map(|v| match v {
                        Value::Real(x) => *x,
                        _ => f64::NAN,
                    })
                    .collect(),
            );
            Ok(())
        })
        .unwrap();
        all.push(rows);
    }
    (times, all)
}

fn sample_std(x: &[f64]) -> f64 {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
}

fn wrap(a: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    a - tau * (a / tau).round()
}

/// A stationary aircraft (custom mission, no speed) with a custom IMU of one noise only.
fn stationary(dir: &Path, name: &str, noise: &str) -> PathBuf {
    scenario(
        dir,
        name,
        "mission = \"custom\"\nimu = \"custom\"\nstep = 0.01\nstop_time = 60\noutput_interval = 10",
        "",
        &format!(
            "[truth]\nv_north0 = 0.0\nv_east0 = 0.0\nduration = 60\n[ins]\npredict_errors = false\n{noise}\n"
        ),
    )
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "400 runs: 2 s in release, minutes in a debug build"
)]
fn noise_laws_angle_and_velocity_random_walk_grow_as_the_square_root_of_time() {
    let tmp = tempfile::tempdir().unwrap();
    let runs = 200;
    let arw = 0.01 / 60.0; // rad/√s: 0.01 rad/√h
    let file = stationary(tmp.path(), "arw.toml", &format!("arw = {arw:?}"));
    let (t, all) = fly_seeds(&file, runs, &["truth.yaw", "ins.yaw"]);
    println!("gyro ARW {arw:e} rad/sqrt(s), {runs} runs, stationary:");
    for (k, &tk) in t.iter().enumerate().skip(1) {
        let e: Vec<f64> = all.iter().map(|r| wrap(r[k][1] - r[k][0])).collect();
        let (got, want) = (sample_std(&e), arw * tk.sqrt());
        println!(
            "  t = {tk:>3} s: heading error σ {got:.4e} rad, ARW·√t {want:.4e} rad, ratio {:.3}",
            got / want
        );
        assert!((got / want - 1.0).abs() < 0.15, "t = {tk}: {got} vs {want}");
    }

    let vrw = 0.1 / 60.0; // m/s/√s: 0.1 m/s/√h
    let file = stationary(tmp.path(), "vrw.toml", &format!("vrw = {vrw:?}"));
    let names = ["truth.v_north", "truth.v_east", "ins.v_north", "ins.v_east"];
    let (t, all) = fly_seeds(&file, runs, &names);
    println!("accelerometer VRW {vrw:e} m/s/sqrt(s), {runs} runs, stationary:");
    for (k, &tk) in t.iter().enumerate().skip(1) {
        let want = vrw * tk.sqrt();
        for (axis, (truth, ins)) in [("north", (0, 2)), ("east", (1, 3))] {
            let e: Vec<f64> = all.iter().map(|r| r[k][ins] - r[k][truth]).collect();
            let got = sample_std(&e);
            println!(
                "  t = {tk:>3} s: {axis:<5} velocity error σ {got:.4e} m/s, VRW·√t {want:.4e} \
                 m/s, ratio {:.3}",
                got / want
            );
            assert!(
                (got / want - 1.0).abs() < 0.15,
                "t = {tk} {axis}: {got} vs {want}"
            );
        }
    }
}

/// Measured: 1.06 / 0.98 (north / east) at 30 min and 1.05 / 0.97 at 60 min, in about a
/// minute in release on two cores; the sampling error of a σ from 500 runs is about 3 %.
/// A navigation-grade batch of `runs` runs of a built-in scenario with a row every
/// `interval` s: its stats.csv rows.
fn monte_carlo(scenario: &str, runs: &str, interval: &str) -> Vec<BTreeMap<String, String>> {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let began = Instant::now();
    let a = [
        "batch",
        scenario,
        "--runs",
        runs,
        "--imu",
        "navigation",
        "--output-interval",
        interval,
        "--out",
        "mc",
        "--quiet",
    ];
    ok(&a, d);
    println!(
        "{runs} runs of {scenario}, navigation grade: {:.1} s",
        began.elapsed().as_secs_f64()
    );
    csv_rows(&read(&d.join("mc"), "stats.csv"))
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "500 one-hour flights: minutes in a debug build"
)]
fn the_predicted_sigma_matches_the_monte_carlo_spread() {
    let stats = monte_carlo("london-amsterdam", "500", "60");
    for t in ["1800", "3600"] {
        let row = stats.iter().find(|r| r["time"] == t).unwrap();
        for axis in ["north", "east"] {
            let mc: f64 = row[&format!("std_{axis}")].parse().unwrap();
            let predicted: f64 = row[&format!("sigma_{axis}")].parse().unwrap();
            println!(
                "  t = {t} s {axis:<5}: Monte Carlo σ {mc:.1} m, predicted σ {predicted:.1} m, \
                 ratio {:.3}",
                mc / predicted
            );
            assert!(
                (mc / predicted - 1.0).abs() < 0.10,
                "t = {t} {axis}: {mc} vs {predicted}"
            );
        }
    }
}

/// Issue 16: the `long-haul` flight (London → Singapore, 14 h, navigation grade) in 100 runs
/// against the INS's predicted σ at 7 h and 14 h.
///
/// The prediction is of the error's second moment about zero, so it is compared with the
/// root mean square over the runs (from stats.csv's mean and sample σ), not with the spread
/// about the sample mean. With 100 runs an RMS estimates σ to about 7 % (one standard error,
/// 1/√(2·100)), so:
/// - the horizontal RMS, √(RMS_N² + RMS_E²) against √(σ_N² + σ_E²), is held to the issue's
///   10 %;
/// - each axis is held to the two-sided 95 % band of √(χ²₁₀₀/100): [0.861, 1.138] (Wilson–
///   Hilferty); the issue's 10 % on one axis would be missed by one seed in five of a correct
///   prediction.
#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "100 fourteen-hour flights: minutes in a debug build"
)]
fn the_long_haul_predicted_sigma_matches_100_runs_at_7_and_14_hours() {
    let stats = monte_carlo("long-haul", "100", "25200");
    for t in ["25200", "50400"] {
        let row = stats.iter().find(|r| r["time"] == t).unwrap();
        let x = |k: String| -> f64 { row[&k].parse().unwrap() };
        let n = x("n".into());
        assert_eq!(n, 100.0);
        let (mut rms2, mut sig2) = (0.0, 0.0);
        for axis in ["north", "east"] {
            let (mean, std) = (x(format!("mean_{axis}")), x(format!("std_{axis}")));
            let rms = (mean * mean + std * std * (n - 1.0) / n).sqrt();
            let predicted = x(format!("sigma_{axis}"));
            println!(
                "  t = {t} s {axis:<5}: RMS {rms:.1} m (mean {mean:.1}, σ {std:.1}), predicted σ \
                 {predicted:.1} m, ratio {:.3}",
                rms / predicted
            );
            assert!(
                (0.861..=1.138).contains(&(rms / predicted)),
                "t = {t} {axis}: {rms} vs {predicted}"
            );
            rms2 += rms * rms;
            sig2 += predicted * predicted;
        }
        let ratio = (rms2 / sig2).sqrt();
        println!("  t = {t} s horizontal: ratio {ratio:.3}");
        assert!((ratio - 1.0).abs() <= 0.10, "t = {t}: horizontal {ratio}");
    }
}
