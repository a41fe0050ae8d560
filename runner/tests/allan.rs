//! `schuler allan` as a user runs it (files, bytes that repeat, bad input refused), and the
//! physics: 6 h of stationary output of a `custom` IMU with one error process at a time
//! gives that process's closed-form Allan variance, and the fitted N and K are the values
//! set (run in release builds, as `tests/run` does; skipped in debug builds).

mod common;
use common::{fmu, schuler, stderr};

use cosim::Value;
use runner::allan::{Setup, analyse, record};
use runner::results::allan::Axis;
use runner::scenario::{Flight, FmuSource};
use schuler_nav::allan::{Point, Reading, theory};
use serde_json::Value as Json;

/// Six hours at 10 Hz: 216 000 samples a channel, cluster times 0.1 … 720 s with at least
/// 30 clusters.
const DURATION: f64 = 21_600.0;
const STEP: f64 = 0.1;
/// Records a process: with six channels each, 96 curves. The estimate of one curve at 30
/// clusters scatters by about 21 % (white noise; 27 % for a random walk) in variance, so the
/// mean of 96 by 2.1 % (2.8 %): 10 % is more than three and a half of those.
const SEEDS: i64 = 16;

/// The mean over seeds and the six channels of estimate / closed form at every cluster time
/// with at least 30 clusters, and every channel's fits; `sets` gives the custom IMU's one
/// process, `closed_form(channel, point)` its Allan variance.
fn mean_ratios(
    sets: &[&str],
    closed_form: impl Fn(usize, &Point) -> f64,
) -> (Vec<(f64, f64)>, Vec<[Axis; 6]>) {
    let setup = Setup {
        imu: "custom".into(),
        seed: 0,
        duration: DURATION,
        step: STEP,
        sets: sets.iter().map(|s| s.parse().unwrap()).collect(),
        ..Setup::default()
    };
    assert_eq!(setup.samples().unwrap(), 216_000);
    // The FMUs the CLI uses (this test binary would look for them under the current folder).
    let mut scenario = setup.scenario();
    scenario.fmus = ["truth", "ins"]
        .map(|id| (id.to_owned(), FmuSource::File(fmu(id).into()), None))
        .into();
    let mut flight = Flight::prepare(&scenario).unwrap();
    let at = flight
        .system
        .parameters
        .iter()
        .rposition(|(r, _)| r.to_string() == "ins.seed")
        .unwrap();
    let mut sum: Vec<(f64, f64)> = Vec::new();
    let mut all = Vec::new();
    for seed in 0..SEEDS {
        flight.system.parameters[at].1 = Value::Integer(seed as i32 + 1);
        let r = record(&mut flight, false).unwrap();
        assert_eq!(r.channels[0].len(), 216_000);
        let axes = analyse(&r, 10);
        for (k, axis) in axes.iter().enumerate() {
            let points: Vec<&Point> = axis.points.iter().filter(|p| p.clusters >= 30).collect();
            sum.resize(points.len(), (0.0, 0.0));
            for (s, p) in sum.iter_mut().zip(points) {
                *s = (p.tau, s.1 + p.avar / closed_form(k, p) / (6 * SEEDS) as f64);
            }
        }
        all.push(axes);
    }
    (sum, all)
}

fn assert_within_10_percent(name: &str, ratios: &[(f64, f64)]) {
    // τ from 0.1 s to 720 s, ten a decade.
    assert!(ratios.len() >= 35, "{name}: {} cluster times", ratios.len());
    assert!((ratios.last().unwrap().0 - 630.9).abs() < 1.0, "{ratios:?}");
    let worst = ratios
        .iter()
        .map(|(_, r)| (r - 1.0).abs())
        .fold(0.0, f64::max);
    println!(
        "{name}: estimate / closed form at {} cluster times 0.1 … 631 s, worst off by {:.1} %:",
        ratios.len(),
        100.0 * worst
    );
    for (tau, r) in ratios {
        print!(" {tau:.4}:{r:.3}");
        assert!((r - 1.0).abs() < 0.1, "{name}: τ = {tau} s, ratio {r}");
    }
    println!();
}

/// The fitted values of one coefficient over every channel of every record, against the
/// value set (SI) of each channel.
fn assert_fitted(
    name: &str,
    all: &[[Axis; 6]],
    pick: fn(&schuler_nav::allan::Fits) -> Reading,
    set: [f64; 2],
) {
    let mut ratios = Vec::new();
    for axes in all {
        for (k, axis) in axes.iter().enumerate() {
            let r = pick(axis.fits.as_ref().expect("a fit"));
            assert!(r.is_fitted(), "{name}: channel {k}: {r:?}");
            ratios.push(r.value() / set[k / 3]);
        }
    }
    let (lo, hi) = ratios
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), r| (a.min(*r), b.max(*r)));
    println!(
        "{name}: fitted / set over {} curves: {lo:.3} … {hi:.3}",
        ratios.len()
    );
    for r in ratios {
        assert!((r - 1.0).abs() < 0.1, "{name}: fitted / set = {r}");
    }
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "48 records of 6 h: seconds in release, minutes in debug"
)]
fn one_error_process_at_a_time_gives_its_closed_form_and_the_fitted_n_and_k_are_those_set() {
    // White noise: VRW 0.03 m/s/√h and ARW 0.02 rad/√h, that is N = 5e-4 m/s/√s and
    // 3.33e-4 rad/√s (the FMU's units): per sample N/√0.1 s.
    let (vrw, arw) = (0.03, 0.02);
    let n = [arw / 60.0, vrw / 60.0]; // gyro, accel; SI
    let (ratios, all) = mean_ratios(
        // In SI, densities per √s (the FMU's unit): 1/√s = 60/√h.
        &[
            &format!("ins.vrw={:?}", n[1]),
            &format!("ins.arw={:?}", n[0]),
        ],
        |k, p| theory::white_noise(n[k / 3], p.tau),
    );
    assert_within_10_percent("white noise", &ratios);
    assert_fitted("N", &all, |f| f.n, n);
    // No walk in white noise: K is only bounded.
    assert!(
        all.iter()
            .flatten()
            .all(|a| !a.fits.as_ref().unwrap().k.is_fitted())
    );

    // A Gauss–Markov bias instability of 100 µg and 10 deg/h, correlated over 300 s: the
    // FMU's exact AR(1) transition, held over each step, so the sampled form (which is the
    // continuous one within 6 % from 3 samples a cluster on, 1 % from 8).
    let (qa, qg, t) = (9.806_65e-4, 10f64.to_radians() / 3600.0, 300.0);
    let q = [qg, qa];
    let (ratios, _) = mean_ratios(
        &[
            &format!("ins.accel_instability={qa}"),
            &format!("ins.gyro_instability={qg}"),
            &format!("ins.accel_tau={t}"),
            &format!("ins.gyro_tau={t}"),
        ],
        |k, p| theory::sampled_gauss_markov(q[k / 3], t, STEP, p.m),
    );
    assert_within_10_percent("Gauss-Markov", &ratios);
    for &(tau, _) in ratios.iter().filter(|(tau, _)| *tau >= 0.3) {
        let m = (tau / STEP).round() as usize;
        let r = theory::sampled_gauss_markov(qa, t, STEP, m) / theory::gauss_markov(qa, t, tau);
        assert!(
            (r - 1.0).abs() < 0.06,
            "τ = {tau}: sampled / continuous {r}"
        );
    }

    // The IMU model has no rate random walk of its own; a Gauss–Markov bias with a correlation
    // time far beyond the record is one, of density K = q √(2/T): K = 1e-5 m/s²/√s (7.6 m/s/h/√h)
    // and 2e-7 rad/s/√s (2.5 deg/h/√h).
    let (ka, kg, t) = (1e-5, 2e-7, 1e9_f64);
    let k = [kg, ka];
    let q = |k: f64| k * (t / 2.0).sqrt();
    let (ratios, all) = mean_ratios(
        &[
            &format!("ins.accel_instability={}", q(ka)),
            &format!("ins.gyro_instability={}", q(kg)),
            &format!("ins.accel_tau={t}"),
            &format!("ins.gyro_tau={t}"),
        ],
        |c, p| theory::sampled_random_walk(k[c / 3], STEP, p.m),
    );
    assert_within_10_percent("rate random walk", &ratios);
    assert_fitted("K", &all, |f| f.k, k);
    assert!(
        all.iter()
            .flatten()
            .all(|a| !a.fits.as_ref().unwrap().n.is_fitted())
    );
}

fn read_json(path: &std::path::Path) -> Json {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn allan_writes_its_files_the_same_bytes_each_time_and_prints_n_b_k() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let args = |out: &str| {
        vec![
            "allan",
            "--imu",
            "tactical",
            "--seed",
            "3",
            "--duration",
            "600",
            "--step",
            "0.1",
            "--out",
            out,
        ]
        .into_iter()
        .map(String::from)
        .collect::<Vec<_>>()
    };
    let run = |out: &str| {
        let a = args(out);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        let p = schuler(&a, d);
        assert!(p.status.success(), "{}", stderr(&p));
        String::from_utf8_lossy(&p.stdout).into_owned()
    };
    let printed = run("a");
    run("b");
    for f in ["allan.csv", "plots/allan.svg"] {
        let (a, b) = (d.join("a").join(f), d.join("b").join(f));
        assert_eq!(
            std::fs::read(&a).unwrap(),
            std::fs::read(&b).unwrap(),
            "{f}"
        );
    }
    assert!(
        printed.contains("tactical IMU, seed 3, 600 s standing still at 10 Hz (6000 samples)"),
        "{printed}"
    );
    assert!(
        printed.contains("N (deg/sqrt(h))") && printed.contains("K (m/s/h/sqrt(h))"),
        "{printed}"
    );

    // The CSV: a row per cluster time 0.1 … 251.2 s, the three numbers and six deviations.
    let csv = std::fs::read_to_string(d.join("a/allan.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "tau,m,clusters,gyro_x,gyro_y,gyro_z,accel_x,accel_y,accel_z"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows[0][..3], [0.1, 1.0, 6000.0]);
    assert_eq!(rows.last().unwrap()[1], 2512.0);
    assert!(
        rows.iter()
            .all(|r| r.len() == 9 && r[3..].iter().all(|x| *x > 0.0))
    );

    // The summary: the fits in datasheet units, and what the columns are. The tactical ARW
    // is 0.05 deg/√h: 600 s at 10 Hz reads it to a few percent.
    let j = read_json(&d.join("a/summary.json"));
    assert_eq!(j["imu"], "tactical");
    assert_eq!(j["samples"], 6000);
    assert_eq!(
        j["columns"]["gyro_x, gyro_y, gyro_z"],
        "rad/s (Allan deviation)"
    );
    for axis in ["x", "y", "z"] {
        let n = &j["fits"]["gyro"][axis]["N"];
        assert_eq!(n["unit"], "deg/sqrt(h)");
        assert_eq!(n["fitted"], true);
        let v = n["value"].as_f64().unwrap();
        assert!(
            (v / 0.05 - 1.0).abs() < 0.1,
            "gyro {axis} N = {v} deg/sqrt(h)"
        );
        assert_eq!(j["fits"]["accel"][axis]["B"]["unit"], "µg");
    }
    let svg = std::fs::read_to_string(d.join("a/plots/allan.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains("gyro σ (deg/h)") && svg.contains("accelerometer σ (µg)"));
}

#[test]
fn bad_numbers_are_refused_before_anything_is_written() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    for (args, says) in [
        (vec!["--duration", "-5"], "--duration -5 s: must be > 0"),
        (
            vec!["--duration", "60.05", "--step", "0.1"],
            "is not a whole number of steps of 0.1 s",
        ),
        (
            vec!["--duration", "60", "--step", "0.1"],
            "gives 600 samples; the Allan deviation needs at least 1000",
        ),
        (
            vec!["--duration", "1e6", "--step", "0.01"],
            "at most 20000000 are kept in memory",
        ),
        (vec!["--per-decade", "0"], "--per-decade 0: must be 1 … 100"),
        (
            vec!["--imu", "tactcal"],
            "unknown IMU grade \"tactcal\" (did you mean tactical?",
        ),
    ] {
        let mut a = vec!["allan", "--out", "x"];
        a.extend(args.iter().copied());
        let p = schuler(&a, d);
        assert!(!p.status.success(), "{args:?}");
        let e = stderr(&p);
        assert!(e.contains(says), "{args:?}: {e}");
        assert!(!d.join("x").exists(), "{args:?} left a folder");
    }
}
