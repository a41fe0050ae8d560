//! The new mission kinds flown into series (`build::build`): turn_to, the aerobatic legs
//! through the vertical, the built-in great circles, a recorded track; their paths, attitude
//! and IMU signals against the kinematics they ask for (waypoint missions: `waypoints.rs`).

use std::f64::consts::PI;

use nalgebra::{Rotation3, Vector3};
use schuler_nav::attitude::Euler;
use schuler_nav::attitude::c_nb_from_euler;
use schuler_nav::gravity::GravityModel;
use truth::build::build;
use truth::mission::Mission;
use truth::trajectory::Sample;

mod flights;

use flights::*;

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
