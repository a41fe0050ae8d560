//! The new mission kinds flown into series (`build::build`): turn_to, the aerobatic legs
//! through the vertical, waypoint missions; their paths, attitude and IMU signals against the
//! kinematics they ask for.

use std::f64::consts::PI;

use nalgebra::{Matrix3, Rotation3, Vector3};
use schuler_nav::attitude::c_nb_from_euler;
use schuler_nav::attitude::{Euler, dcm_from_q};
use schuler_nav::gravity::{GravityModel, gravity_n};
use truth::build::build;
use truth::mission::Mission;
use truth::trajectory::{Sample, Trajectory};

// WGS-84, typed here so the expected values do not share the crate's constants.
const A: f64 = 6_378_137.0;
const E2: f64 = 0.006_694_379_990_141_317;
const OMEGA: f64 = 7.292_115e-5;

fn mission_file(name: &str) -> Mission {
    let path = format!(
        "{}/../scenarios/missions/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    Mission::from_toml(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn fly(m: &Mission) -> Trajectory {
    build(m, GravityModel::Wgs84).unwrap_or_else(|e| panic!("{e}"))
}

fn radii(lat: f64) -> (f64, f64) {
    let w = 1.0 - E2 * lat.sin().powi(2);
    let r_e = A / w.sqrt();
    (r_e * (1.0 - E2) / w, r_e)
}

fn ecef(lat: f64, lon: f64, h: f64) -> Vector3<f64> {
    let (_, r_e) = radii(lat);
    Vector3::new(
        (r_e + h) * lat.cos() * lon.cos(),
        (r_e + h) * lat.cos() * lon.sin(),
        (r_e * (1.0 - E2) + h) * lat.sin(),
    )
}

fn c_nb_of(s: &Sample) -> Matrix3<f64> {
    let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        s.q[0], s.q[1], s.q[2], s.q[3],
    ));
    dcm_from_q(&q)
}

/// `ω_ie^n + ω_en^n` and `2 ω_ie^n + ω_en^n` at a sample (Groves eqs. 5.41, 5.44).
fn frame_rates(s: &Sample) -> (Vector3<f64>, Vector3<f64>) {
    let (r_n, r_e) = radii(s.lat);
    let w_ie = OMEGA * Vector3::new(s.lat.cos(), 0.0, -s.lat.sin());
    let v = s.v_n;
    let w_en = Vector3::new(
        v[1] / (r_e + s.alt),
        -v[0] / (r_n + s.alt),
        -v[1] * s.lat.tan() / (r_e + s.alt),
    );
    (w_ie + w_en, 2.0 * w_ie + w_en)
}

/// The flight's course: the NED velocity's direction.
fn course(s: &Sample) -> f64 {
    s.v_n[1].atan2(s.v_n[0])
}

fn wrap(x: f64) -> f64 {
    x.sin().atan2(x.cos())
}

const START: &str =
    "[start]\nlat_deg = 51.5\nlon_deg = -0.12\nalt = 10000\nv_north = 0\nv_east = 200\n";

#[test]
fn turn_to_ends_on_its_course_and_on_the_great_circle_that_follows() {
    for (target, dir, want) in [
        ("course_deg = 200", "shortest", 200f64),
        ("course_deg = 80", "left", 80.0),
        ("course_deg = 95", "right", 95.0),
        ("course_deg = 89.9", "shortest", 89.9),
    ] {
        let m = Mission::from_toml(&format!(
            "{START}[[leg]]\ntype = \"turn_to\"\nbank_deg = 25\n{target}\ndirection = \"{dir}\"\n\
             [[leg]]\ntype = \"cruise\"\nduration = 10\n"
        ))
        .unwrap();
        let mut t = fly(&m);
        let end = t.leg_ends()[0];
        let s = t.sample(end);
        let off = wrap(course(&s) - want.to_radians());
        eprintln!("turn_to {target} ({dir}): {end:.3} s, course off by {off:.2e} rad");
        assert!(off.abs() <= 1e-9, "{target}: {off}");
        assert!((wrap(s.euler[2] - want.to_radians())).abs() <= 1e-9);
        assert!(s.euler[0].abs() < 1e-9, "rolled out: {}", s.euler[0]);
        // "left" to 80° from 90° is the short way; "right" to 95° is 5°; 89.9° is 0.1°, less
        // than the roll-in turns at 25° bank, so the rate is reduced.
        let expect = match dir {
            "left" => 10.0,
            "right" => 5.0,
            _ => (want - 90.0f64).abs(),
        };
        let g = 9.78;
        let w = g * 25f64.to_radians().tan() / 200.0;
        let t_expect = (expect.to_radians() / w).max(5.0) + 5.0;
        assert!(
            (end - t_expect).abs() < 0.01 * t_expect,
            "{end} vs {t_expect}"
        );
    }
    // Onto the great circle towards Amsterdam, then along it.
    let m = Mission::from_toml(&format!(
        "{START}[[leg]]\ntype = \"turn_to\"\nrate_deg = 3\nto_lat_deg = 52.3\nto_lon_deg = 4.9\n\
         [[leg]]\ntype = \"great_circle\"\nto_lat_deg = 52.3\nto_lon_deg = 4.9\n"
    ))
    .unwrap();
    let mut t = fly(&m);
    let s = t.sample(t.leg_ends()[0]);
    let (s12, azi1, _) =
        schuler_nav::geodesic::inverse(s.lat, s.lon, 52.3f64.to_radians(), 4.9f64.to_radians())
            .unwrap();
    // The NED course along the geodesic at height h: north and east scaled by (R + h)/R.
    let (r_n, r_e) = radii(s.lat);
    let chi = (azi1.sin() * (r_e + s.alt) / r_e).atan2(azi1.cos() * (r_n + s.alt) / r_n);
    let off = wrap(course(&s) - chi);
    eprintln!("turn_to Amsterdam: course off the geodesic by {off:.2e} rad, {s12:.0} m to go");
    assert!(off.abs() <= 1e-9, "{off}");
    let end = t.sample(t.end_time());
    let miss =
        (ecef(end.lat, end.lon, 0.0) - ecef(52.3f64.to_radians(), 4.9f64.to_radians(), 0.0)).norm();
    eprintln!("great circle after turn_to ends {miss:.2e} m from Amsterdam");
    assert!(miss < 1e-3, "{miss}");
}

#[test]
fn turn_to_refuses_a_point_it_cannot_settle_towards() {
    let m = Mission::from_toml(&format!(
        "{START}[[leg]]\ntype = \"turn_to\"\nbank_deg = 10\nto_lat_deg = 51.482\nto_lon_deg = -0.12\n"
    ))
    .unwrap();
    // 2 km to the right, inside the 23 km turn circle of 10° bank at 200 m/s: no tangent of
    // the circle points at it.
    let e = match build(&m, GravityModel::Wgs84) {
        Ok(t) => panic!("flown: legs end at {:?}", t.leg_ends()),
        Err(e) => e,
    };
    assert!(
        e.contains("leg 1") && e.contains("great circle towards"),
        "{e}"
    );
    let e = Mission::from_toml(&format!(
        "{START}[[leg]]\ntype = \"turn_to\"\nbank_deg = 10\ncourse_deg = 3\ndirection = \"up\"\n"
    ))
    .unwrap_err();
    assert!(e.contains("direction \"up\""), "{e}");
}

/// Samples every `dt` over [t0, t1].
fn samples(t: &mut Trajectory, t0: f64, t1: f64, dt: f64) -> Vec<(f64, Sample)> {
    let n = ((t1 - t0) / dt).round() as usize;
    (0..=n)
        .map(|k| {
            let time = t0 + k as f64 * dt;
            (time, t.sample(time))
        })
        .collect()
}

/// The specific force of a sample from its velocity's NED derivative:
/// `f_n = v̇_n − g_n + (2ω_ie + ω_en) × v_n` (Groves eq. 5.54), in the body by `c_nb`.
fn expected_f_b(s: &Sample, v_dot_n: Vector3<f64>, c_nb: &Matrix3<f64>) -> Vector3<f64> {
    let v = Vector3::from(s.v_n);
    let (_, coriolis) = frame_rates(s);
    c_nb.transpose() * (v_dot_n - gravity_n(GravityModel::Wgs84, s.lat, s.alt) + coriolis.cross(&v))
}

#[test]
fn the_loop_flies_its_kinematics_through_the_vertical() {
    let m = mission_file("aerobatics.toml");
    let mut t = fly(&m);
    let ends = t.leg_ends().to_vec();
    let (t0, t1) = (ends[2], ends[3]);
    let s0 = t.sample(t0);
    let v = 200.0;
    let chi = course(&s0);
    let g0 = s0.gravity;
    let q = 3.0 * g0 / v;
    let blend = 1.0;
    assert!(
        ((t1 - t0) - (2.0 * PI / q + blend)).abs() < 1e-9,
        "{}",
        t1 - t0
    );
    let mut worst = [0.0f64; 4];
    for (time, s) in samples(&mut t, t0 + blend, t1 - blend, 0.01) {
        // Constant pitch rate q: γ = qT/2 + q (t − t0 − T); v_n = V (cγ cχ, cγ sχ, −sγ).
        let gamma = q * blend / 2.0 + q * (time - t0 - blend);
        let (sg, cg) = gamma.sin_cos();
        let c_nb = Rotation3::from_axis_angle(&Vector3::z_axis(), chi).into_inner()
            * Rotation3::from_axis_angle(&Vector3::y_axis(), gamma).into_inner();
        let v_dot = v * q * Vector3::new(-sg * chi.cos(), -sg * chi.sin(), -cg);
        let f = expected_f_b(&s, v_dot, &c_nb);
        worst[0] = worst[0].max((s.f_b[2] - f.z).abs());
        worst[1] = worst[1].max((Vector3::from(s.f_b) - f).amax());
        // The main terms: −(V²/r + g cos γ) with r = V/q.
        worst[2] = worst[2].max((s.f_b[2] + v * q + s.gravity * cg).abs());
        // The quaternion is unit, the Euler angles finite and the attitude the loop's.
        let norm = s.q.iter().map(|x| x * x).sum::<f64>().sqrt();
        worst[3] = worst[3].max((norm - 1.0).abs());
        assert!(
            s.euler.iter().all(|x| x.is_finite()),
            "{time}: {:?}",
            s.euler
        );
        assert!((c_nb_of(&s) - c_nb).amax() < 1e-9, "{time}");
        let e = Euler::new(s.euler[0], s.euler[1], s.euler[2]);
        assert!(
            (c_nb_from_euler(e) - c_nb).amax() < 1e-9,
            "Euler at {time}: {e:?}"
        );
    }
    eprintln!(
        "loop: f_z off the exact kinematics by {:.2e} m/s², f_b by {:.2e}; \
         off −(V²/r + g cos γ) by {:.2e} (Coriolis, transport); |q| − 1 ≤ {:.1e}",
        worst[0], worst[1], worst[2], worst[3]
    );
    assert!(worst[0] <= 1e-9 && worst[1] <= 1e-9, "{worst:?}");
    assert!(worst[2] <= 0.05, "{worst:?}");
    assert!(worst[3] <= 1e-12, "{worst:?}");
    // Pitch reaches ±90° (to the sampling's 0.01 s × 8.4°/s) and the Euler angles stay finite.
    let pitches: Vec<f64> = samples(&mut t, t0, t1, 0.01)
        .iter()
        .map(|(_, s)| s.euler[1])
        .collect();
    let top = pitches.iter().copied().fold(f64::MIN, f64::max);
    let bottom = pitches.iter().copied().fold(f64::MAX, f64::min);
    assert!(
        top > 89.9f64.to_radians() && bottom < -89.9f64.to_radians(),
        "{top} {bottom}"
    );
}

#[test]
fn the_aileron_roll_turns_360_degrees_about_the_velocity() {
    let m = mission_file("aerobatics.toml");
    let mut t = fly(&m);
    let ends = t.leg_ends().to_vec();
    let (t0, t1) = (ends[0], ends[1]);
    let p = PI;
    assert!(((t1 - t0) - (2.0 * PI / p + 1.0)).abs() < 1e-9);
    let s0 = t.sample(t0);
    let chi = course(&s0);
    let mut worst = [0.0f64; 3];
    for (time, s) in samples(&mut t, t0 + 1.0, t1 - 1.0, 0.01) {
        // μ = pT/2 + p (t − t0 − T) about body x; ω_ib^b = (p, 0, 0) + C_bn ω_in^n.
        let mu = p * 0.5 + p * (time - t0 - 1.0);
        let c_nb = Rotation3::from_axis_angle(&Vector3::z_axis(), chi).into_inner()
            * Rotation3::from_axis_angle(&Vector3::x_axis(), mu).into_inner();
        let (w_in, _) = frame_rates(&s);
        let w = Vector3::new(p, 0.0, 0.0) + c_nb.transpose() * w_in;
        worst[0] = worst[0].max((Vector3::from(s.w_b) - w).amax());
        let f = expected_f_b(&s, Vector3::zeros(), &c_nb);
        worst[1] = worst[1].max((Vector3::from(s.f_b) - f).amax());
        worst[2] = worst[2].max(wrap(s.euler[0] - mu).abs());
    }
    eprintln!(
        "aileron roll: ω off by {:.2e} rad/s, f by {:.2e} m/s², roll by {:.2e} rad",
        worst[0], worst[1], worst[2]
    );
    assert!(
        worst[0] <= 1e-9 && worst[1] <= 1e-9 && worst[2] <= 1e-9,
        "{worst:?}"
    );
    // Back wings level, on the same velocity.
    let s1 = t.sample(t1);
    assert!(
        s1.euler[0].abs() < 1e-9 && (Vector3::from(s1.v_n) - Vector3::from(s0.v_n)).amax() < 1e-9
    );
}

#[test]
fn the_immelmann_ends_upright_heading_back_higher_by_the_loop_diameter() {
    let m = mission_file("aerobatics.toml");
    let mut t = fly(&m);
    let ends = t.leg_ends().to_vec();
    let (s0, s1) = (t.sample(ends[4]), t.sample(ends[5]));
    let r = 200.0 / (3.0 * s0.gravity / 200.0);
    let dh = s1.alt - s0.alt;
    eprintln!(
        "immelmann: climbed {dh:.3} m (2r = {:.3} m), course {:.9} → {:.9} rad",
        2.0 * r,
        course(&s0),
        course(&s1)
    );
    // Gravity falls by ~0.3 ‰ per km and r is from the start's: 2 m of slack.
    assert!((dh - 2.0 * r).abs() < 2.0, "{dh}");
    assert!(wrap(course(&s1) - course(&s0) - PI).abs() < 1e-9);
    assert!(s1.euler[0].abs() < 1e-9 && s1.euler[1].abs() < 1e-9 && s1.v_n[2].abs() < 1e-9);
    // And the whole sequence: unit quaternion, finite Euler angles, end on the great circle.
    let end = t.end_time();
    for (_, s) in samples(&mut t, 0.0, end, 0.05) {
        let norm = s.q.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((norm - 1.0).abs() < 1e-12 && s.euler.iter().all(|x| x.is_finite()));
    }
}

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

#[test]
fn aerobatic_limits_are_named_errors() {
    let e = Mission::from_toml(&format!(
        "{START}[[leg]]\ntype = \"aileron_roll\"\nrate_deg = 400\n"
    ))
    .unwrap_err();
    assert!(
        e.contains("rate 400.000°/s exceeds max_rate = 360.000°/s"),
        "{e}"
    );
    let m = Mission::from_toml(&format!(
        "{START}[[leg]]\ntype = \"loop\"\nload_factor = 8\nmax_g = 6\n"
    ))
    .unwrap();
    let e = build(&m, GravityModel::Wgs84).unwrap_err();
    assert!(
        e.contains("leg 1") && e.contains("exceeds max_g = 6.000 g"),
        "{e}"
    );
    let m = Mission::from_toml(&format!(
        "{START}[[leg]]\ntype = \"loop\"\nrate_deg = 40\nmax_g = 20\n"
    ))
    .unwrap();
    let e = build(&m, GravityModel::Wgs84).unwrap_err();
    assert!(
        e.contains("pitch rate 40.000°/s exceeds max_rate = 30.000°/s"),
        "{e}"
    );
}

#[test]
fn the_built_in_great_circles_fly_their_hours_to_their_destinations() {
    for (name, hours, to) in [
        ("long-haul", 14.0, (1.3644f64, 103.9915f64)),
        ("transpolar", 4.0, (71.29, 15.47 - 180.0)),
    ] {
        let m = Mission::built_in(name).unwrap();
        let started = std::time::Instant::now();
        let mut t = fly(&m);
        let built = started.elapsed().as_secs_f64();
        let end = t.end_time();
        assert!((end - hours * 3600.0).abs() < 1e-6, "{name}: {end}");
        let s = t.sample(end);
        let miss =
            (ecef(s.lat, s.lon, 0.0) - ecef(to.0.to_radians(), to.1.to_radians(), 0.0)).norm();
        // Every output finite, the quaternion unit, every 10 s (the pole is crossed between
        // samples of a 1-s grid near it, checked below).
        let mut top = f64::MIN;
        for (_, s) in samples(&mut t, 0.0, end, 10.0) {
            let all = [s.lat, s.lon, s.alt, s.lat_rate, s.lon_rate, s.gravity]
                .into_iter()
                .chain(s.v_n)
                .chain(s.euler)
                .chain(s.f_b)
                .chain(s.w_b)
                .chain(s.dtheta)
                .chain(s.dvel)
                .chain(s.w_in_n)
                .chain(s.q);
            assert!(all.into_iter().all(f64::is_finite), "{name}: {s:?}");
            let norm = s.q.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!((norm - 1.0).abs() < 1e-12);
            top = top.max(s.lat);
        }
        eprintln!(
            "{name}: {end} s, {} segments built in {built:.3} s (debug build), ends {miss:.2e} m \
             from its destination, highest latitude on a 10-s grid {:.6}°",
            t.segment_count(),
            top.to_degrees()
        );
        assert!(miss < 1e-3, "{name}: {miss}");
    }
    // Across the pole: on a 0.01-s grid the latitude comes within 0.01 s × 236 m/s of it.
    let mut t = fly(&Mission::built_in("transpolar").unwrap());
    let end = t.end_time();
    let near: Vec<(f64, Sample)> = samples(&mut t, 0.0, end, 1.0);
    let (t_pole, _) = near
        .iter()
        .max_by(|a, b| a.1.lat.total_cmp(&b.1.lat))
        .copied()
        .unwrap();
    let fine = samples(&mut t, t_pole - 1.0, t_pole + 1.0, 0.01);
    let top = fine.iter().map(|(_, s)| s.lat).fold(f64::MIN, f64::max);
    let (r_n, _) = radii(top);
    eprintln!(
        "transpolar: {:.3} m from the pole on a 0.01-s grid",
        (PI / 2.0 - top) * r_n
    );
    assert!((PI / 2.0 - top) * r_n < 2.0);
    assert!(
        fine.iter()
            .all(|(_, s)| s.euler.iter().chain(&s.w_b).all(|x| x.is_finite()))
    );
}

/// A seeded normal deviate: xorshift64* and Box–Muller (no dependency, same numbers on every
/// machine).
struct Normal(u64);

impl Normal {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn next(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (2.0 * PI * v).cos()
    }
}

/// The recorded mission sampled at 1 Hz with 5 m of white noise on north, east and down, as
/// a track CSV; and the true positions (ECEF).
fn noisy_track(sigma: f64) -> (String, Vec<Vector3<f64>>) {
    let mut t = fly(&mission_file("recorded-from.toml"));
    let mut noise = Normal(0x5EED_0016);
    let mut csv = String::from(
        "# recorded-from.toml at 1 Hz with 5 m of seeded white noise on north, east and down\n\
         time,lat_deg,lon_deg,alt\n",
    );
    let mut truth = Vec::new();
    for k in 0..=(t.end_time().floor() as usize) {
        let s = t.sample(k as f64);
        truth.push(ecef(s.lat, s.lon, s.alt));
        let (r_n, r_e) = radii(s.lat);
        let (n, e, d) = (
            sigma * noise.next(),
            sigma * noise.next(),
            sigma * noise.next(),
        );
        csv += &format!(
            "{k},{:.12},{:.12},{:.6}\n",
            (s.lat + n / (r_n + s.alt)).to_degrees(),
            (s.lon + e / ((r_e + s.alt) * s.lat.cos())).to_degrees(),
            s.alt - d
        );
    }
    (csv, truth)
}

#[test]
fn a_noisy_recorded_track_is_fitted_back_to_the_flight_it_was_recorded_from() {
    let (csv, truth) = noisy_track(5.0);
    // The example track is this one (to the rounding of its 12 decimals of a degree).
    let path = format!(
        "{}/../scenarios/missions/recorded-track.csv",
        env!("CARGO_MANIFEST_DIR")
    );
    if std::env::var_os("SCHULER_WRITE_TRACK").is_some() {
        std::fs::write(&path, &csv).unwrap();
    }
    let file = truth::track::parse_csv(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let made = truth::track::parse_csv(&csv).unwrap();
    assert_eq!(file.len(), made.len());
    for (a, b) in file.iter().zip(&made) {
        assert!(a.t == b.t && (a.lat - b.lat).abs() < 1e-13 && (a.lon - b.lon).abs() < 1e-13);
        assert!((a.alt - b.alt).abs() < 1e-6);
    }
    let m = Mission::from_track_csv(&csv).unwrap();
    let track = m.track.clone().unwrap();
    let mut t = fly(&m);
    let (mut sum, mut max) = (0.0f64, 0.0f64);
    for (k, p) in truth.iter().enumerate() {
        let s = t.sample(k as f64);
        let d = (ecef(s.lat, s.lon, s.alt) - p).norm();
        sum += d * d;
        max = max.max(d);
    }
    let rms = (sum / truth.len() as f64).sqrt();
    eprintln!(
        "track: {} samples, fit residual RMS {:.2} m, max {:.2} m; fitted vs the original \
         flight RMS {rms:.2} m, max {max:.2} m; {} segments",
        track.samples,
        track.rms,
        track.max,
        t.segment_count()
    );
    // 3-axis noise of 5 m leaves a residual of about 5√3 = 8.7 m RMS.
    assert!((7.5..9.5).contains(&track.rms), "{}", track.rms);
    // Split, as the FMU reports it. A least-squares fit with p parameters per axis to N
    // samples of white noise σ leaves E Σ r² = σ²(N − p) per axis (the flight itself is
    // fitted to far better than σ: see below), so the RMS residual is σ √(1 − p/N) per
    // axis, √2 times that horizontally. The quintic spline on 7-s knots over the track has
    // p = ⌈duration / 7⌉ + 5 coefficients per axis. The RMS of (N − p)·k squared normals
    // (k axes) has a relative standard deviation of 1/√(2(N − p)k): 2.2 % horizontally, 3.1 %
    // vertically here; the bounds are four of them.
    let n = truth.len() as f64;
    let p = (track.duration / truth::track::KNOT_SPACING).ceil() + 5.0;
    let per_axis = 5.0 * (1.0 - p / n).sqrt();
    let r = track.residual;
    let dof = n - p;
    eprintln!(
        "  residual horizontal RMS {:.3} m (expected {:.3} ± {:.3}), max {:.2} m; vertical RMS \
         {:.3} m (expected {per_axis:.3} ± {:.3}), max {:.2} m; p/N = {:.3}",
        r.rms_horizontal,
        per_axis * 2f64.sqrt(),
        4.0 * per_axis * 2f64.sqrt() / (4.0 * dof).sqrt(),
        r.max_horizontal,
        r.rms_vertical,
        4.0 * per_axis / (2.0 * dof).sqrt(),
        r.max_vertical,
        p / n
    );
    let within = |x: f64, want: f64, k: f64| (x / want - 1.0).abs() <= 4.0 / (2.0 * dof * k).sqrt();
    assert!(
        within(r.rms_horizontal, per_axis * 2f64.sqrt(), 2.0),
        "{r:?}"
    );
    assert!(within(r.rms_vertical, per_axis, 1.0), "{r:?}");
    // The parts add up to the 3-D residual.
    assert!((r.rms_horizontal.hypot(r.rms_vertical) - track.rms).abs() < 1e-9 * track.rms);
    // The largest of N: a Rayleigh (horizontal) or |normal| (vertical) of scale σ√(1 − p/N)
    // passes 5 of it with probability e^(−12.5) and 6e-7 per sample; and it is more than the
    // RMS.
    assert!(r.max_horizontal > r.rms_horizontal && r.max_horizontal < 5.0 * per_axis);
    assert!(r.max_vertical > r.rms_vertical && r.max_vertical < 5.0 * per_axis);
    // Stated tolerance: the fit halves the noise (raw samples are 8.7 m RMS from the flight)
    // and rounds the roll-ins off by less than 2σ of one sample's axis.
    assert!(rms < 4.0 && max < 10.0, "{rms} {max}");
    // The fitted flight's attitude is coordinated, unit, finite.
    let end = t.end_time();
    for (_, s) in samples(&mut t, 0.0, end, 0.1) {
        let norm = s.q.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((norm - 1.0).abs() < 1e-12 && s.euler.iter().all(|x| x.is_finite()));
    }
}
