//! Waypoint missions flown into series (`build::build`): every waypoint passed within its
//! tolerance, at its time where it has one, within the mission's limits; and the waypoints
//! out of reach named as errors.

use std::f64::consts::PI;

use nalgebra::Vector3;
use schuler_nav::gravity::GravityModel;
use truth::build::build;
use truth::mission::Mission;
use truth::trajectory::Sample;

mod flights;

use flights::*;

/// A waypoint mission of `scenarios/missions/` flown into series and checked against its own
/// file, on a 0.01-s grid: every waypoint passed within its tolerance (and, where it has a
/// `time`, at that time), bank and flight-path angle within their limits, at least six turns,
/// specific force and angular rate continuous. Returns the samples and, per waypoint, the
/// time it is passed.
fn check_waypoint_mission(name: &str) -> (Vec<(f64, Sample)>, Vec<f64>) {
    let m = mission_file(name);
    let text = std::fs::read_to_string(format!(
        "{}/../scenarios/missions/{name}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let table: toml::Table = text.parse().unwrap();
    let settings = table["waypoints"].as_table().unwrap();
    let num = |v: &toml::Value| v.as_float().or(v.as_integer().map(|i| i as f64)).unwrap();
    let bank_limit = num(&settings["bank_limit_deg"]).to_radians();
    let climb_limit = num(&settings["climb_limit_deg"]).to_radians();
    let default_tol = num(&settings["tolerance"]);
    let points: Vec<(Vector3<f64>, f64, Option<f64>)> = table["waypoint"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| {
            let f = |k: &str| num(&w[k]);
            let tol = w.get("tolerance").map_or(default_tol, |_| f("tolerance"));
            (
                ecef(
                    f("lat_deg").to_radians(),
                    f("lon_deg").to_radians(),
                    f("alt"),
                ),
                tol,
                w.get("time").map(num),
            )
        })
        .collect();
    let mut t = fly(&m);
    let end = t.end_time();
    eprintln!(
        "{name}: {:.1} min, {} segments",
        end / 60.0,
        t.segment_count()
    );
    assert!(end > 3300.0, "{end}");
    let all = samples(&mut t, 0.0, end, 0.01);
    // Per waypoint: the sample closest to it, and its distance.
    let mut closest = vec![(f64::INFINITY, 0); points.len()];
    let (mut max_bank, mut max_gamma) = (0.0f64, 0.0f64);
    let mut turns = 0;
    let mut turning = false;
    for (i, (_, s)) in all.iter().enumerate() {
        let p = ecef(s.lat, s.lon, s.alt);
        for (c, (w, ..)) in closest.iter_mut().zip(&points) {
            let d = (p - w).norm();
            if d < c.0 {
                *c = (d, i);
            }
        }
        max_bank = max_bank.max(s.euler[0].abs());
        max_gamma = max_gamma.max(s.euler[1].abs());
        let now = s.euler[0].abs() > 1e-3;
        turns += (now && !turning) as usize;
        turning = now;
    }
    let mut passed = Vec::new();
    for (i, ((c, at), (w, tol, time))) in closest.iter().zip(&points).enumerate() {
        // The time of closest approach: the vertex of the parabola through the squared
        // distances of the closest sample and its neighbours (the distance is smooth, its
        // square quadratic about its minimum), unless it is the first or last.
        let d2 = |k: usize| {
            let s = &all[k].1;
            (ecef(s.lat, s.lon, s.alt) - w).norm_squared()
        };
        let when = if *at == 0 || *at + 1 == all.len() {
            all[*at].0
        } else {
            let (a, b, c2) = (d2(at - 1), d2(*at), d2(at + 1));
            all[*at].0 + 0.01 * 0.5 * (a - c2) / (a - 2.0 * b + c2)
        };
        eprintln!(
            "  waypoint {}: passed {c:.1} m from it (tolerance {tol} m) at t = {when:.4} s{}",
            i + 1,
            time.map_or(String::new(), |t| format!(" (its time {t} s)"))
        );
        assert!(*c <= *tol, "waypoint {}: {c} m", i + 1);
        passed.push(when);
    }
    eprintln!(
        "  {turns} turns, bank ≤ {:.4}° (limit {:.1}°), pitch ≤ {:.3}° (limit {:.1}°)",
        max_bank.to_degrees(),
        bank_limit.to_degrees(),
        max_gamma.to_degrees(),
        climb_limit.to_degrees()
    );
    assert!(turns >= 6, "{turns}");
    assert!(max_bank <= bank_limit + 1e-9 && max_gamma <= climb_limit + 1e-9);
    // Continuity: no change between two samples larger than twice its neighbours' (a jump
    // stands out; where the blends start the changes grow smoothly from zero), beyond a floor
    // of 1e-7 m/s² and 1e-10 rad/s: a great circle holds its surface speed, so its NED speed
    // drifts as (R + h)/R does along it, by about 4e-8 m/s² at 6 km, and a turn that follows
    // holds its NED speed; that step in f_x is 4e-9 g, 1e-5 of a navigation-grade
    // accelerometer's bias.
    let series =
        |f: &dyn Fn(&Sample) -> f64| -> Vec<f64> { all.iter().map(|(_, s)| f(s)).collect() };
    for k in 0..6 {
        let x = series(&|s: &Sample| if k < 3 { s.f_b[k] } else { s.w_b[k - 3] });
        let d: Vec<f64> = x.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
        let (mut worst, mut at) = (0.0f64, 0);
        for i in 1..d.len() - 1 {
            let around = d[i - 1].max(d[i + 1]);
            let floor = if k < 3 { 1e-7 } else { 1e-10 };
            let r = (d[i] - floor).max(0.0) / (around + 1e-30);
            if r > worst {
                (worst, at) = (r, i);
            }
        }
        eprintln!(
            "  {} jump ratio {worst:.2} at {:.2} s ({:.2e} between neighbours {:.2e}, {:.2e})",
            ["f_x", "f_y", "f_z", "w_x", "w_y", "w_z"][k],
            all[at].0,
            d[at],
            d[at - 1],
            d[at + 1]
        );
        assert!(worst < 2.0, "output {k}: {worst}");
    }
    (all, passed)
}

#[test]
fn a_waypoint_mission_passes_every_waypoint_within_its_limits() {
    check_waypoint_mission("waypoints.toml");
}

/// `waypoints-timed.toml`: each waypoint with a time instead of one speed. The builder flies
/// each leg until its closest approach to the waypoint is within 1 ms of the time (its plan,
/// the flat-earth turn's middle, is 6 to 18 ms early: the turn on the ellipsoid is not quite
/// symmetric); the parabola through the squared distances on the 0.01-s grid finds the
/// closest approach to far better than that (the square is quadratic to 1e-6 of its
/// curvature over ±0.01 s), so the tolerance is 2 ms. The ground speed stays within
/// [min_speed, max_speed] and changes at no more than `acceleration`.
#[test]
fn a_timed_waypoint_mission_passes_every_waypoint_at_its_time() {
    let name = "waypoints-timed.toml";
    let (all, passed) = check_waypoint_mission(name);
    let table: toml::Table = std::fs::read_to_string(format!(
        "{}/../scenarios/missions/{name}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
    .parse()
    .unwrap();
    let num = |v: &toml::Value| v.as_float().or(v.as_integer().map(|i| i as f64)).unwrap();
    let settings = table["waypoints"].as_table().unwrap();
    let (lo, hi, a_max) = (
        num(&settings["min_speed"]),
        num(&settings["max_speed"]),
        num(&settings["acceleration"]),
    );
    let times: Vec<f64> = table["waypoint"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| num(&w["time"]))
        .collect();
    let mut worst = 0.0f64;
    for (i, (p, t)) in passed.iter().zip(&times).enumerate() {
        worst = worst.max((p - t).abs());
        assert!(
            (p - t).abs() <= 2e-3,
            "waypoint {}: passed at {p} s, not {t} s",
            i + 1
        );
    }
    // The ground speed (horizontal NED) and its rate, by central differences over 1 s.
    let speed = |s: &Sample| s.v_n[0].hypot(s.v_n[1]);
    let (mut v_min, mut v_max, mut a_peak) = (f64::INFINITY, 0.0f64, 0.0f64);
    for k in (100..all.len() - 100).step_by(10) {
        let v = speed(&all[k].1);
        (v_min, v_max) = (v_min.min(v), v_max.max(v));
        let a = (speed(&all[k + 100].1) - speed(&all[k - 100].1)) / 2.0;
        a_peak = a_peak.max(a.abs());
    }
    eprintln!(
        "  passed within {worst:.1e} s of the times; ground speed {v_min:.2}..{v_max:.2} m/s \
         (range {lo}..{hi}), |dv/dt| ≤ {a_peak:.4} m/s² (limit {a_max})"
    );
    // The limits are on the speed over the surface, as `[waypoints] speed` is: at height h
    // the flight's ground speed is up to (R + h)/R of it, 1 + 1.3e-3 at 8 km (R ≥ 6.34e6 m),
    // and a central difference of the blend's sine never exceeds its peak.
    let at_height = 1.0 + 8000.0 / 6.34e6;
    assert!(v_min >= lo && v_max <= hi * at_height);
    // The speed differs from leg to leg (the mission is not flown at one speed) ...
    assert!(v_max - v_min > 30.0, "{v_min} {v_max}");
    // ... at a rate within the limit.
    assert!(a_peak <= a_max * at_height, "{a_peak}");
}

fn waypoint_error(settings: &str, points: &str) -> String {
    let m = Mission::from_toml(&format!("[waypoints]\nspeed = 200\n{settings}\n{points}"))
        .unwrap_or_else(|e| panic!("{e}"));
    match build(&m, GravityModel::Wgs84) {
        Ok(t) => panic!("flown, {} s, legs end at {:?}", t.end_time(), t.leg_ends()),
        Err(e) => e,
    }
}

#[test]
fn waypoints_out_of_reach_are_named_errors() {
    let wp = |lat: f64, lon: f64, alt: f64| {
        format!("[[waypoint]]\nlat_deg = {lat}\nlon_deg = {lon}\nalt = {alt}\n")
    };
    // A 90° corner at 200 m/s and 10° of bank passes ~4.7 km outside it.
    let corner = [
        wp(50.0, 0.0, 5000.0),
        wp(50.5, 0.0, 5000.0),
        wp(50.5, 1.0, 5000.0),
    ]
    .concat();
    let e = waypoint_error("bank_limit_deg = 10\ntolerance = 500", &corner);
    eprintln!("{e}");
    assert!(
        e.contains("waypoint 2")
            && e.contains("tolerance of 500 m")
            && e.contains("bank_limit 10.0°"),
        "{e}"
    );
    // 5 km up over 20 km is 14°.
    let steep = [wp(50.0, 0.0, 1000.0), wp(50.18, 0.0, 6000.0)].concat();
    let e = waypoint_error("climb_limit_deg = 5", &steep);
    eprintln!("{e}");
    assert!(
        e.contains("waypoint 2") && e.contains("climb_limit = 5.000°"),
        "{e}"
    );
    // Two turns whose lead distances overlap.
    let close = [
        wp(50.0, 0.0, 5000.0),
        wp(50.5, 0.0, 5000.0),
        wp(50.5, 0.05, 5000.0),
        wp(51.0, 0.05, 5000.0),
    ]
    .concat();
    let e = waypoint_error("bank_limit_deg = 20\ntolerance = 20000", &close);
    eprintln!("{e}");
    assert!(
        e.contains("waypoint 3") && e.contains("cannot be reached within the bank limit"),
        "{e}"
    );
    let e = Mission::from_toml(&format!(
        "[waypoints]\nspeed = 200\nbank_limit_deg = 85\n{corner}"
    ))
    .unwrap_err();
    assert!(e.contains("bank_limit") && e.contains("80.000°"), "{e}");
}

/// The length of the meridian arc between two latitudes (WGS-84, Simpson's rule on
/// ∫ R_N dL), independent of the crate's geodesics.
fn meridian_arc(lat1: f64, lat2: f64) -> f64 {
    let n = 1000;
    let h = (lat2 - lat1) / n as f64;
    (0..=n)
        .map(|k| {
            let w = if k == 0 || k == n {
                1.0
            } else {
                [2.0, 4.0][k % 2]
            };
            w * radii(lat1 + k as f64 * h).0
        })
        .sum::<f64>()
        * h
        / 3.0
}

#[test]
fn timed_waypoints_out_of_reach_are_named_errors() {
    let wp = |lat: f64, time: &str| {
        format!("[[waypoint]]\nlat_deg = {lat}\nlon_deg = 0\nalt = 5000\n{time}")
    };
    let fly_err = |text: &str| match build(
        &Mission::from_toml(text).unwrap_or_else(|e| panic!("{e}")),
        GravityModel::Wgs84,
    ) {
        Ok(t) => panic!("flown, {} s", t.end_time()),
        Err(e) => e,
    };
    // 0.5° north along the meridian; the one leg has no turn and no speed change, so at a
    // bound of the speed range it is passed after exactly arc / speed.
    let arc = meridian_arc(50f64.to_radians(), 50.5f64.to_radians());
    let one_leg = |time: f64| {
        format!(
            "[waypoints]\n{}{}",
            wp(50.0, "time = 0\n"),
            wp(50.5, &format!("time = {time}\n"))
        )
    };
    let e = fly_err(&one_leg(100.0));
    eprintln!("{e}");
    assert!(
        e.contains("waypoint 2 cannot be passed at its time 100 s")
            && e.contains("[50, 340] m/s")
            && e.contains(&format!(
                "at max_speed = 340 m/s it is passed at t = {:.1} s",
                arc / 340.0
            )),
        "{e}"
    );
    let e = fly_err(&one_leg(5000.0));
    assert!(
        e.contains(&format!(
            "at min_speed = 50 m/s it is passed at t = {:.1} s",
            arc / 50.0
        )),
        "{e}"
    );
    // In range, the one leg is flown at arc / time and ends at its time.
    let t = fly(&Mission::from_toml(&one_leg(300.0)).unwrap());
    assert!((t.end_time() - 300.0).abs() < 1e-9, "{}", t.end_time());
    // Bad times are refused when the file is read, naming the waypoint.
    let parse_err = |text: String| Mission::from_toml(&text).unwrap_err();
    let e = parse_err(format!(
        "[waypoints]\n{}{}{}",
        wp(50.0, ""),
        wp(50.5, "time = 500\n"),
        wp(51.0, "time = 400\n")
    ));
    assert!(
        e.contains("waypoint 3: time 400 s is not after waypoint 2's 500 s"),
        "{e}"
    );
    let e = parse_err(format!(
        "[waypoints]\n{}{}{}",
        wp(50.0, ""),
        wp(50.5, "time = 500\n"),
        wp(51.0, "")
    ));
    assert!(e.contains("waypoint 3: time is required"), "{e}");
    let e = parse_err(format!(
        "[waypoints]\nspeed = 200\n{}{}",
        wp(50.0, ""),
        wp(50.5, "time = 500\n")
    ));
    assert!(
        e.contains("waypoint 2: give [waypoints] speed or a time"),
        "{e}"
    );
    let e = parse_err(format!("[waypoints]\n{}{}", wp(50.0, ""), wp(50.5, "")));
    assert!(e.contains("give [waypoints] speed (m/s), or a time"), "{e}");
    let e = parse_err(format!(
        "[waypoints]\n{}{}",
        wp(50.0, "time = 10\n"),
        wp(50.5, "time = 500\n")
    ));
    assert!(e.contains("waypoint 1: time must be 0 s"), "{e}");
    let e = parse_err(format!(
        "[waypoints]\nmin_speed = 300\nmax_speed = 200\n{}{}",
        wp(50.0, ""),
        wp(50.5, "time = 500\n")
    ));
    assert!(
        e.contains("min_speed 300 m/s must be below max_speed 200 m/s"),
        "{e}"
    );
    // A speed change too big for its leg: 100 m/s on the first leg (straight on through
    // waypoint 2, passed at the leg's end), then 300 m/s wanted on the 55.6 km to waypoint 3
    // at 0.05 m/s², whose blend alone would take π·200/(2·0.05) s = 6283 s. The fastest it
    // can reach uses the whole leg: (v² − u²)·π/(4a) = D (the blend covers (u + v)/2 · T with
    // T = π(v − u)/(2a)), and it passes waypoint 3 when the blend ends.
    let arc2 = meridian_arc(50.5f64.to_radians(), 51.0f64.to_radians());
    let (u, a) = (100.0, 0.05);
    let v = (u * u + 4.0 * a * arc2 / PI).sqrt();
    let passed = arc / u + PI * (v - u) / (2.0 * a);
    let e = fly_err(&format!(
        "[waypoints]\nacceleration = {a}\nmin_speed = 90\n{}{}{}",
        wp(50.0, "time = 0\n"),
        wp(50.5, &format!("time = {}\n", arc / u)),
        wp(51.0, &format!("time = {}\n", arc / u + arc2 / 300.0))
    ));
    eprintln!("{e}\n  expected {v:.3} m/s, passed at t = {passed:.3} s");
    assert!(
        e.contains(&format!(
            "at {v:.1} m/s, the fastest it can change to on this leg from 100.0 m/s at up to \
             0.05 m/s², it is passed at t = {passed:.1} s"
        )),
        "{e}"
    );
}
