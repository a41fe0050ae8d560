//! The GNSS receiver FMU through its C ABI (issue 13): fix times and the fix counter whatever
//! the step, a step that misses a fix time refused by name, outages, the lever arm, the error
//! statistics (white σ, Gauss–Markov σ and correlation), seeds, and bad parameters.

use schuler_tests::Instance;
use schuler_tests::coupled::gnss;

fn vr(name: &str) -> u32 {
    gnss().vr(name)
}

const LAT: f64 = 0.9;
const ALT: f64 = 10_000.0;

/// WGS-84 meridian and prime-vertical radii, typed here.
fn radii(lat: f64) -> (f64, f64) {
    let (a, e2) = (6_378_137.0, 0.006_694_379_990_141_317);
    let w = 1.0 - e2 * lat.sin().powi(2);
    (a * (1.0 - e2) / w.powf(1.5), a / w.sqrt())
}

/// An initialized receiver at (LAT, 0, ALT), at rest, heading `yaw`, with Real parameters.
fn receiver(params: &[(&str, f64)], yaw: f64) -> Instance {
    let i = Instance::new(&gnss().fmu, "gnss");
    i.enter_init_at(0.0);
    for (n, v) in params {
        i.set_real_ok(vr(n), *v);
    }
    for (n, v) in [("lat_true", LAT), ("alt_true", ALT), ("yaw_true", yaw)] {
        i.set_real_ok(vr(n), v);
    }
    i.ok(i.exit_initialization_mode(), "fmi2ExitInitializationMode");
    i
}

/// Steps to `until` at `h`; at each step end whose fix count changed, the fix's NED error
/// (m) from the true position.
fn fixes(i: &Instance, h: f64, until: f64) -> Vec<(f64, [f64; 3], bool)> {
    let (r_n, r_e) = radii(LAT);
    let n = (until / h).round() as usize;
    let mut count = i.integer(vr("fix_count"));
    let mut out = Vec::new();
    for k in 0..n {
        let t = k as f64 * h;
        i.step(t, h);
        let c = i.integer(vr("fix_count"));
        let valid = i.boolean(vr("valid"));
        if c != count {
            assert_eq!(c, count + 1, "one fix per fix time");
            let [lat, lon, alt] = ["lat", "lon", "alt"].map(|n| i.real(vr(n)));
            let e = [
                (lat - LAT) * (r_n + ALT),
                lon * (r_e + ALT) * LAT.cos(),
                -(alt - ALT),
            ];
            out.push(((k + 1) as f64 * h, e, valid));
            count = c;
        } else if (((k + 1) as f64 * h) % 1.0).abs() < 1e-9 {
            out.push(((k + 1) as f64 * h, [f64::NAN; 3], valid));
        }
    }
    out
}

#[test]
fn fixes_fall_on_multiples_of_one_over_rate_whatever_the_step() {
    for (rate, h) in [(1.0, 0.01), (1.0, 0.25), (2.0, 0.1), (1.0, 1.0), (0.5, 0.5)] {
        let i = receiver(&[("rate", rate)], 0.0);
        let f: Vec<f64> = fixes(&i, h, 10.0)
            .into_iter()
            .filter(|(_, e, _)| e[0].is_finite())
            .map(|(t, _, _)| t)
            .collect();
        let want: Vec<f64> = (1..=(10.0 * rate) as usize)
            .map(|k| k as f64 / rate)
            .collect();
        assert_eq!(f.len(), want.len(), "rate {rate}, h {h}: {f:?}");
        for (a, b) in f.iter().zip(&want) {
            assert!((a - b).abs() < 1e-9, "rate {rate}, h {h}: {f:?}");
        }
        // The fix at t = 0 counts as the first.
        assert_eq!(i.integer(vr("fix_count")), want.len() as i32 + 1);
    }
}

#[test]
fn a_step_that_passes_a_fix_time_is_refused_naming_rate() {
    let i = receiver(&[("rate", 1.0)], 0.0);
    i.step(0.0, 0.3);
    i.step(0.3, 0.3);
    i.step(0.6, 0.3);
    let s = i.do_step(0.9, 0.3);
    i.expect_error(
        s,
        "fmi2DoStep past a fix time",
        &["\"rate\"", "1 Hz", "0.9 s"],
    );
}

#[test]
fn an_outage_gives_no_fixes_and_valid_false_and_the_counter_waits() {
    let i = receiver(&[("outage_start", 3.0), ("outage_duration", 2.0)], 0.0);
    let f = fixes(&i, 0.5, 8.0);
    let at = |t: f64| f.iter().find(|(x, _, _)| (x - t).abs() < 1e-9).unwrap();
    for t in [1.0, 2.0, 5.0, 6.0] {
        assert!(at(t).1[0].is_finite() && at(t).2, "t = {t}: {:?}", at(t));
    }
    for t in [3.0, 4.0] {
        assert!(at(t).1[0].is_nan() && !at(t).2, "t = {t}: {:?}", at(t));
    }
    // Fixes at 0, 1, 2, 5, 6, 7, 8.
    assert_eq!(i.integer(vr("fix_count")), 7);
}

#[test]
fn more_outages_come_from_the_outages_list_and_a_bad_list_is_refused_by_name() {
    let i = Instance::new(&gnss().fmu, "gnss");
    i.enter_init_at(0.0);
    i.set_string_ok(vr("outages"), "2:1, 5:2");
    i.ok(i.exit_initialization_mode(), "fmi2ExitInitializationMode");
    let invalid: Vec<f64> = fixes(&i, 0.5, 8.0)
        .into_iter()
        .filter(|(_, _, v)| !v)
        .map(|(t, _, _)| t)
        .collect();
    assert_eq!(invalid, vec![2.0, 5.0, 6.0]);

    let i = Instance::new(&gnss().fmu, "gnss");
    i.enter_init_at(0.0);
    i.set_string_ok(vr("outages"), "1800;60");
    let s = i.exit_initialization_mode();
    i.expect_error(
        s,
        "a bad outages list",
        &["\"outages\"", "1800;60", "start:duration"],
    );

    // Overlapping items, an empty item, and an item overlapping outage_start/duration: each
    // refused at initialization, naming the item and where it starts.
    for (list, start, words) in [
        (
            "10:5,12:5",
            0.0,
            &["item 2 \"12:5\" (at character 6) overlaps item 1"][..],
        ),
        ("10:5,,20:5", 0.0, &["item 2 (at character 6) is empty"][..]),
        (
            "12:5",
            10.0,
            &["item 1 \"12:5\" overlaps the outage of outage_start"][..],
        ),
    ] {
        let i = Instance::new(&gnss().fmu, "gnss");
        i.enter_init_at(0.0);
        i.set_string_ok(vr("outages"), list);
        i.ok(
            i.set_real(&[vr("outage_start"), vr("outage_duration")], &[start, 5.0]),
            "fmi2SetReal",
        );
        let s = i.exit_initialization_mode();
        i.expect_error(s, list, words);
    }
}

#[test]
fn a_rate_out_of_range_is_refused_at_set_and_the_old_value_stays() {
    let i = Instance::new(&gnss().fmu, "gnss");
    i.enter_init_at(0.0);
    let s = i.set_real(&[vr("rate")], &[0.0]);
    i.expect_error(s, "rate = 0", &["rate"]);
    assert_eq!(i.real(vr("rate")), 1.0);
    let s = i.set_real(&[vr("sigma_horizontal")], &[-1.0]);
    i.expect_error(s, "sigma_horizontal = -1", &["sigma_horizontal"]);
    assert_eq!(i.real(vr("sigma_horizontal")), 3.0);
}

/// No noise, heading east (yaw 90°), antenna 10 m forward and 2 m up: the fix is 10 m east of
/// the body and 2 m higher.
#[test]
fn the_lever_arm_puts_the_fix_at_the_antenna() {
    let quiet = [
        ("sigma_horizontal", 0.0),
        ("sigma_vertical", 0.0),
        ("sigma_velocity", 0.0),
        ("lever_arm_x", 10.0),
        ("lever_arm_z", -2.0),
    ];
    let i = receiver(&quiet, std::f64::consts::FRAC_PI_2);
    let f = fixes(&i, 0.5, 2.0);
    for (t, e, _) in f.iter().filter(|(_, e, _)| e[0].is_finite()) {
        assert!(e[0].abs() < 1e-6, "t {t}: {e:?}");
        assert!((e[1] - 10.0).abs() < 1e-6, "t {t}: {e:?}");
        assert!((e[2] + 2.0).abs() < 1e-6, "t {t}: {e:?}");
    }
}

fn sample_sigma(x: &[f64]) -> f64 {
    let n = x.len() as f64;
    let m = x.iter().sum::<f64>() / n;
    (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
}

/// 3000 fixes of 3 m horizontal, 5 m vertical white error: sample σ within 6 % (the standard
/// error of a σ from n samples is σ/√(2n) = 1.3 %; 6 % is 4.6 of them), means within
/// 4σ/√n, and lag-1 correlation within 4/√n of zero.
#[test]
fn the_white_errors_have_the_sigmas_asked_for() {
    let i = receiver(&[("sigma_horizontal", 3.0), ("sigma_vertical", 5.0)], 0.0);
    let f: Vec<[f64; 3]> = fixes(&i, 1.0, 3000.0)
        .into_iter()
        .map(|(_, e, _)| e)
        .collect();
    let n = f.len() as f64;
    for (k, want) in [(0, 3.0), (1, 3.0), (2, 5.0)] {
        let x: Vec<f64> = f.iter().map(|e| e[k]).collect();
        let s = sample_sigma(&x);
        let mean = x.iter().sum::<f64>() / n;
        let lag1 = x.windows(2).map(|w| w[0] * w[1]).sum::<f64>() / (n * s * s);
        eprintln!("axis {k}: σ {s:.3} m (want {want}), mean {mean:.3}, lag-1 {lag1:.3}");
        assert!((s / want - 1.0).abs() < 0.06, "axis {k}: {s}");
        assert!(mean.abs() < 4.0 * want / n.sqrt());
        assert!(lag1.abs() < 4.0 / n.sqrt());
    }
}

/// Gauss–Markov alone, σ 2 m, τ 20 s, 1 Hz over 20 000 s: the lag-1 s correlation is
/// e^(−1/20) = 0.951 and the lag-20 s one e^(−1) = 0.368 (within 0.05: the standard error of
/// a correlation from 1000 correlation times is about √(2/1000) ≈ 0.045 at lag τ, less
/// at lag 1); σ within 10 % (about 1000 independent samples: standard error 2.2 %, with the
/// extra spread of a correlated series ~4 %).
#[test]
fn the_gauss_markov_error_has_its_sigma_and_correlation_time() {
    let params = [
        ("sigma_horizontal", 0.0),
        ("sigma_vertical", 0.0),
        ("gm_sigma", 2.0),
        ("gm_tau", 20.0),
    ];
    let i = receiver(&params, 0.0);
    let x: Vec<f64> = fixes(&i, 1.0, 20_000.0)
        .into_iter()
        .map(|(_, e, _)| e[0])
        .collect();
    let s = sample_sigma(&x);
    let n = x.len();
    let m = x.iter().sum::<f64>() / n as f64;
    let corr = |lag: usize| {
        (0..n - lag)
            .map(|k| (x[k] - m) * (x[k + lag] - m))
            .sum::<f64>()
            / ((n - lag) as f64 * s * s)
    };
    let (c1, c20) = (corr(1), corr(20));
    eprintln!(
        "GM: σ {s:.3} m (want 2), r(1 s) {c1:.3} (want 0.951), r(20 s) {c20:.3} (want 0.368)"
    );
    assert!((s / 2.0 - 1.0).abs() < 0.10, "{s}");
    assert!((c1 - (-1.0f64 / 20.0).exp()).abs() < 0.02, "{c1}");
    assert!((c20 - (-1.0f64).exp()).abs() < 0.05, "{c20}");
}

#[test]
fn the_same_seed_repeats_the_fixes_and_another_seed_does_not() {
    let run = |seed: i32| {
        let i = Instance::new(&gnss().fmu, "gnss");
        i.enter_init_at(0.0);
        i.set_integer_ok(vr("seed"), seed);
        i.set_real_ok(vr("lat_true"), LAT);
        i.ok(i.exit_initialization_mode(), "fmi2ExitInitializationMode");
        fixes(&i, 0.1, 5.0)
            .into_iter()
            .map(|(_, e, _)| e[0].to_bits())
            .collect::<Vec<u64>>()
    };
    assert_eq!(run(7), run(7));
    assert_ne!(run(7), run(8));
}
