//! Turn, climb and speed legs from mission files: the flight path, attitude and IMU signals
//! against the kinematics the legs ask for.

mod common;

use std::f64::consts::FRAC_PI_2;

use common::*;
use nalgebra::Vector3;
use schuler_nav::gravity::{GravityModel, gravity_n};

/// Gravity vector for expected specific forces: nav's `gravity_n`, which the FMU uses too
/// (tested on its own against hand-typed formulas in nav/src/gravity.rs).
fn g_n(out: &Out) -> Vector3<f64> {
    gravity_n(GravityModel::Wgs84, out.lat(), out.alt())
}

fn speed(out: &Out) -> f64 {
    out.v().x.hypot(out.v().y)
}

/// Radius of the circle through three points.
fn circle_radius(p1: &Vector3<f64>, p2: &Vector3<f64>, p3: &Vector3<f64>) -> f64 {
    let (a, b, c) = (p2 - p1, p3 - p2, p3 - p1);
    a.norm() * b.norm() * c.norm() / (2.0 * a.cross(&b).norm())
}

/// Steps to `end` at 0.01 s, returning every sample (t = k/100 exactly).
fn run(sim: &mut Sim, end: f64) -> Vec<Out> {
    let n = (end * 100.0).round() as usize;
    let mut outs = vec![sim.read()];
    for k in 1..=n {
        outs.push(sim.step_to(k as f64 / 100.0));
    }
    outs
}

/// The mission ends at `end`: a step there is accepted and one 1e-5 s further is refused
/// (the FMU tolerates 1e-6 s of overshoot).
fn assert_ends_at(mut sim: Sim, end: f64) {
    sim.step_to(end - 0.5);
    sim.step_to(end);
    let err = sim.try_step_to(end + 1e-5).unwrap_err();
    assert!(err.message.contains("the mission ends"), "{}", err.message);
}

const V: f64 = 200.0;
const BANK: f64 = 25.0;
const COURSE0: f64 = 30.0;

fn turn_mission() -> String {
    let (s, c) = COURSE0.to_radians().sin_cos();
    format!(
        r#"
        [start]
        lat_deg = 51.5
        lon_deg = -0.12
        alt = 10000
        v_north = {vn}
        v_east = {ve}
        [[leg]]
        type = "cruise"
        duration = 10
        [[leg]]
        type = "turn"
        bank_deg = {BANK}
        heading_change_deg = 90
        [[leg]]
        type = "cruise"
        duration = 10
        "#,
        vn = V * c,
        ve = V * s
    )
}

#[test]
fn a_coordinated_turn_flies_the_circle_of_its_bank_angle() {
    let dir = tempfile::tempdir().unwrap();
    let text = turn_mission();
    let mut sim = Sim::with_file(&dir, &text, &[]);
    let phi = BANK.to_radians();
    // The turn rate is set from gravity at the start of the turn: ψ̇ = g0 tan φ / V. g0 is the
    // FMU's gravity output at t = 10 s (checked against hand formulas in physics.rs).
    let g0 = sim.step_to(10.0).gravity();
    let psi_dot = g0 * phi.tan() / V;
    let roll_time = 5.0;
    // Heading change = ψ̇ (total − roll_time) for cosine blends of length roll_time in and out.
    let turn_end = 10.0 + FRAC_PI_2 / psi_dot + roll_time;
    let steady = (10.0 + roll_time, turn_end - roll_time);
    let mission_end = turn_end + 10.0;
    assert_ends_at(Sim::with_file(&dir, &text, &[]), mission_end);

    let mut sim = Sim::with_file(&dir, &text, &[]);
    let outs = run(&mut sim, (mission_end * 100.0).floor() / 100.0);
    let at = |t: f64| &outs[(t * 100.0).round() as usize];

    // 1. Ground-track radius from three ECEF points 5 s apart in the steady part.
    //    Nominal: R = V²/(g0 tan φ) = V/ψ̇ = 8.75 km. The 3-D circle through points at altitude
    //    measures the flight path itself, so (R + h)/R does not enter; what separates it from
    //    V/ψ̇ is that ψ̇ is the course rate w.r.t. NED, and NED turns about its down axis at
    //    ω_en,D = −v_E tan L/(R_E + h) (meridian convergence): the path's curvature in the
    //    horizontal is (ψ̇ + ω_en,D)/V, |ω_en,D|/ψ̇ ≤ 200·tan 51.6°/6.39e6/0.0228 = 1.7e-3; the
    //    earth's curvature adds 1/(R + h) in the vertical, a relative 1e-6 of the total.
    //    Hence 2e-3 against the nominal radius, and, with both effects put in,
    //    k = √((ψ̇ + ω_en,D)²/V² + (v_N²/(R_N+h) + v_E²/(R_E+h))²/V⁴), a tolerance of 1e-5
    //    for what is left: the variation of k over the 10 s chord (ω_en,D changes with v_E).
    let nominal = V * V / (g0 * phi.tan());
    let (mut worst_nominal, mut worst_corrected) = (0.0f64, 0.0f64);
    let mut t = steady.0 + 5.0;
    while t <= steady.1 - 5.0 {
        let (p1, p2, p3) = (at(t - 5.0).ecef(), at(t).ecef(), at(t + 5.0).ecef());
        let r = circle_radius(&p1, &p2, &p3);
        let o = at(t);
        let v = o.v();
        let (rn, re) = radii(o.lat());
        let w_en_d = -v.y * o.lat().tan() / (re + o.alt());
        let k_h = (psi_dot + w_en_d) / V;
        let k_v = (v.x * v.x / (rn + o.alt()) + v.y * v.y / (re + o.alt())) / (V * V);
        let corrected = 1.0 / k_h.hypot(k_v);
        worst_nominal = worst_nominal.max((r / nominal - 1.0).abs());
        worst_corrected = worst_corrected.max((r / corrected - 1.0).abs());
        t += 1.0;
    }
    println!(
        "turn radius {nominal:.3} m: max relative deviation {worst_nominal:e} (nominal), \
         {worst_corrected:e} (with transport rate and earth curvature)"
    );
    assert!(
        worst_nominal < 2e-3,
        "radius off nominal by {worst_nominal}"
    );
    assert!(
        worst_corrected < 1e-5,
        "radius off corrected by {worst_corrected}"
    );

    // 2. Roll. The bank is φ at g0; along the turn the FMU keeps ψ̇ and banks for the local
    //    gravity, tan φ(t) = V ψ̇ / g(t) = tan φ · g0/g(t): exactly that to 1e-12, and φ to
    //    1e-5 rad (g changes by |Δg|/g ≲ 1e-5 over the 12 km the turn moves north/south).
    let mut worst_roll = 0.0f64;
    for o in outs.iter().filter(|o| o.t >= steady.0 && o.t <= steady.1) {
        let expected = (phi.tan() * g0 / o.gravity()).atan();
        assert!(
            (o.roll() - expected).abs() < 1e-12,
            "t={} roll {} vs {expected}",
            o.t,
            o.roll()
        );
        assert!((o.roll() - phi).abs() < 1e-5, "t={} roll {}", o.t, o.roll());
        assert!(o.pitch().abs() < 1e-15, "t={} pitch {}", o.t, o.pitch());
        assert!((speed(o) - V).abs() < 1e-9, "t={} speed {}", o.t, speed(o));
        worst_roll = worst_roll.max((o.roll() - phi).abs());
    }
    println!("steady roll within {worst_roll:e} rad of {BANK}°");

    // 3. Heading change: exactly the requested 90°; course along the velocity throughout.
    let change = wrap_pi(at(turn_end).yaw() - at(10.0).yaw());
    assert!((change - FRAC_PI_2).abs() < 1e-9, "heading change {change}");
    assert!((at(10.0).yaw() - COURSE0.to_radians()).abs() < 1e-12);
    for o in &outs {
        let course = o.v().y.atan2(o.v().x);
        assert!(
            wrap_pi(o.yaw() - course).abs() < 1e-12,
            "t={} yaw vs course",
            o.t
        );
    }

    // 4. Roll back to 0 at the end of the turn, and 0 after.
    for o in outs.iter().filter(|o| o.t >= turn_end) {
        assert!(o.roll().abs() < 1e-12, "t={} roll {}", o.t, o.roll());
    }
    for o in outs.iter().filter(|o| o.t <= 10.0) {
        assert!(o.roll().abs() < 1e-12, "t={} roll {}", o.t, o.roll());
    }

    // 5. Body rates: finite and continuous. In the roll-in, φ ≈ atan(tan φ σ(t)) with the
    //    cosine blend σ, so |φ̇| ≤ tan φ π/(2T) = 0.146 rad/s and |φ̈| ≤ tan φ π²/(2T²) ≈ 0.092
    //    rad/s² (T = 5 s); the yaw-rate terms add ψ̈ ≤ ψ̇ π/(2T) = 0.007 and ψ̇ φ̇ ≤ 0.003.
    //    Between 0.01 s samples w can change by at most 0.01 × 0.102 ≈ 1e-3 rad/s: bound
    //    1.5e-3. Likewise f: |ḟ| ≤ V ψ̈ + g |d(1/cos φ)/dt| + … ≈ 1.4 + 1.4 m/s³: bound 0.04
    //    m/s² per sample.
    let mut worst_dw = 0.0f64;
    for p in outs.windows(2) {
        assert!(p[1].all.iter().all(|x| x.is_finite()), "t={}", p[1].t);
        let dw = (p[1].w() - p[0].w()).amax();
        let df = (p[1].f() - p[0].f()).amax();
        assert!(dw < 1.5e-3, "w jumps by {dw} at t={}", p[1].t);
        assert!(df < 0.04, "f jumps by {df} at t={}", p[1].t);
        worst_dw = worst_dw.max(dw);
    }
    println!("largest change of w between 0.01 s samples: {worst_dw:e} rad/s");
    // At the phase boundaries, where the blends start and stop, w and f have kinks (the
    // blends' second derivatives step) but no jumps. Each side is extrapolated linearly to
    // the boundary from samples 0.1 and 0.2 ms away: the extrapolation errs by ~|ẅ| δ²
    // ≈ 0.06 rad/s³ × 1e-8 s² (6e-10 rad/s), |f̈| δ² ≈ 4e-8 m/s²; the series' own jumps
    // are ~1e-13 rad/s and ~5e-11 m/s². Bounds: 1e-8 rad/s and 1e-7 m/s².
    for tb in [10.0, steady.0, steady.1, turn_end] {
        let d = 1e-4;
        let mut s = Sim::with_file(&dir, &text, &[]);
        let o = s.sample(&[tb - 2.0 * d, tb - d, tb + d, tb + 2.0 * d]);
        let w_left = 2.0 * o[1].w() - o[0].w();
        let w_right = 2.0 * o[2].w() - o[3].w();
        let f_left = 2.0 * o[1].f() - o[0].f();
        let f_right = 2.0 * o[2].f() - o[3].f();
        let (dw, df) = ((w_right - w_left).amax(), (f_right - f_left).amax());
        println!("phase boundary {tb:.3} s: w jumps by {dw:e}, f by {df:e}");
        assert!(dw < 1e-8, "w jumps by {dw} at the phase boundary {tb}");
        assert!(df < 1e-7, "f jumps by {df} at the phase boundary {tb}");
    }

    // 6. The IMU signals in the steady turn against the navigation equations: the velocity
    //    turns at ψ̇ in NED, v̇ = V ψ̇ [−sin ψ, cos ψ, 0]; the body turns w.r.t. NED at
    //    ω_nb^b = [φ̇, ψ̇ sin φ, ψ̇ cos φ] (seed eq. 14, θ = 0), φ̇ (~3e-8 rad/s: the bank
    //    follows g along the circle) from a central difference of the roll output over
    //    ±0.05 s: truncation φ⃛ δ²/6 ≈ 1.8e-11 × 4e-4 ≈ 8e-15, rounding 6e-16 rad/s.
    let (mut ew_max, mut ef_max) = (0.0f64, 0.0f64);
    let mut t = steady.0 + 1.0;
    while t <= steady.1 - 1.0 {
        let o = at(t);
        let phi_dot = (at(t + 0.05).roll() - at(t - 0.05).roll()) / 0.1;
        let (s, c) = o.yaw().sin_cos();
        let v_dot = Vector3::new(-s, c, 0.0) * (V * psi_dot);
        let (sr, cr) = o.roll().sin_cos();
        let w_nb = Vector3::new(phi_dot, psi_dot * sr, psi_dot * cr);
        let (w, f) = expected_imu(o, &v_dot, &w_nb, &g_n(o));
        ew_max = ew_max.max((o.w() - w).amax());
        ef_max = ef_max.max((o.f() - f).amax());
        t += 0.25;
    }
    println!("steady turn: max |Δω| {ew_max:e} rad/s, max |Δf| {ef_max:e} m/s²");
    // Derivatives of series on 15–22 s segments: ~1e-14 rad/s, ~1e-12 m/s² measured; the
    // brief's tolerances 1e-12 rad/s and 1e-9 m/s².
    assert!(ew_max < 1e-12, "ω off by {ew_max}");
    assert!(ef_max < 1e-9, "f off by {ef_max}");
}

/// Heading 45°, 200 m/s, from 10 000 m: cruise 10 s, climb (or descend) at `rate` to `to_alt`
/// with 5 s transitions, cruise 20 s.
fn climb_mission(rate: f64, to_alt: f64) -> String {
    let c = V / 2f64.sqrt();
    format!(
        r#"
        [start]
        lat_deg = 45
        lon_deg = 7
        alt = 10000
        v_north = {c}
        v_east = {c}
        [[leg]]
        type = "cruise"
        duration = 10
        [[leg]]
        type = "climb"
        rate = {rate}
        to_alt = {to_alt}
        [[leg]]
        type = "cruise"
        duration = 20
        "#
    )
}

#[test]
fn a_climb_reaches_its_altitude_at_the_flight_path_angle_of_its_rate() {
    let dir = tempfile::tempdir().unwrap();
    for (rate, to_alt) in [(10.0, 11_000.0), (-20.0, 9_000.0)] {
        let text = climb_mission(rate, to_alt);
        let (h0, tt) = (10_000.0, 5.0);
        // v_D blends 0 → −rate → 0 by (1 − cos πτ/T)/2 over T = 5 s each way, so the height
        // gained is rate (D − T): D = Δh/rate + T.
        let d = (to_alt - h0) / rate + tt;
        let (c0, c1) = (10.0, 10.0 + d);
        let end = c1 + 20.0;
        assert_ends_at(Sim::with_file(&dir, &text, &[]), end);
        let mut sim = Sim::with_file(&dir, &text, &[]);
        let outs = run(&mut sim, (end * 100.0).floor() / 100.0);
        // h(t) integrated by hand: ∫σ = τ/2 − T/(2π) sin(πτ/T).
        let int_sigma = |tau: f64| {
            0.5 * tau - tt / (2.0 * std::f64::consts::PI) * (std::f64::consts::PI * tau / tt).sin()
        };
        let height = |t: f64| {
            if t <= c0 {
                h0
            } else if t <= c0 + tt {
                h0 + rate * int_sigma(t - c0)
            } else if t <= c1 - tt {
                h0 + rate * (0.5 * tt + (t - c0 - tt))
            } else if t <= c1 {
                let tau = t - (c1 - tt);
                h0 + rate * (0.5 * tt + (d - 2.0 * tt)) + rate * (tau - int_sigma(tau))
            } else {
                to_alt
            }
        };
        let gamma = (rate / V).atan();
        let mut worst_h = 0.0f64;
        for o in &outs {
            // Height: the FMU integrates ḣ = −v_D as a Chebyshev series; 1e-6 m is the brief's
            // tolerance (measured ~1e-11 m).
            let eh = (o.alt() - height(o.t)).abs();
            assert!(
                eh < 1e-6,
                "rate {rate} t={}: alt {} vs {}",
                o.t,
                o.alt(),
                height(o.t)
            );
            worst_h = worst_h.max(eh);
            assert!(
                (speed(o) - V).abs() < 1e-9,
                "t={} ground speed {}",
                o.t,
                speed(o)
            );
            assert!(o.roll().abs() < 1e-15, "t={} roll", o.t);
            if o.t >= c0 + tt && o.t <= c1 - tt {
                // Steady part: constants fitted exactly, a few ulp.
                assert!(
                    (o.pitch() - gamma).abs() < 1e-12,
                    "t={} pitch {} vs {gamma}",
                    o.t,
                    o.pitch()
                );
                assert!(
                    (o.v().z + rate).abs() < 1e-12,
                    "t={} v_down {}",
                    o.t,
                    o.v().z
                );
                // Constant NED velocity, attitude fixed in NED.
                let (w, f) = expected_imu(o, &Vector3::zeros(), &Vector3::zeros(), &g_n(o));
                assert!((o.w() - w).amax() < 1e-12, "t={} ω {} vs {w}", o.t, o.w());
                assert!((o.f() - f).amax() < 1e-9, "t={} f {} vs {f}", o.t, o.f());
            }
            if o.t >= c1 || o.t <= c0 {
                assert!(
                    o.pitch().abs() < 1e-12 && o.v().z.abs() < 1e-12,
                    "t={} level",
                    o.t
                );
                assert!((o.alt() - if o.t <= c0 { h0 } else { to_alt }).abs() < 1e-6);
            }
        }
        println!("climb at {rate} m/s to {to_alt} m: max height error {worst_h:e} m");
    }
}

/// Heading 40°, 200 m/s: cruise 10 s, change speed to `to` at `accel`, cruise 10 s.
fn speed_mission(to: f64, accel: f64) -> String {
    let (s, c) = 40f64.to_radians().sin_cos();
    format!(
        r#"
        [start]
        lat_deg = -33.9
        lon_deg = 151.2
        alt = 3000
        v_north = {vn}
        v_east = {ve}
        [[leg]]
        type = "cruise"
        duration = 10
        [[leg]]
        type = "speed"
        to_speed = {to}
        acceleration = {accel}
        [[leg]]
        type = "cruise"
        duration = 10
        "#,
        vn = V * c,
        ve = V * s
    )
}

#[test]
fn a_speed_leg_accelerates_along_the_track_for_dv_over_a() {
    let dir = tempfile::tempdir().unwrap();
    for (to, accel) in [(240.0, 0.5), (170.0, 0.75)] {
        let text = speed_mission(to, accel);
        let a = (to - V).signum() * accel;
        let t1 = 10.0 + (to - V).abs() / accel;
        assert_ends_at(Sim::with_file(&dir, &text, &[]), t1 + 10.0);
        let mut sim = Sim::with_file(&dir, &text, &[]);
        let outs = run(&mut sim, t1 + 10.0);
        let psi = 40f64.to_radians();
        let mut worst_f = 0.0f64;
        for o in &outs {
            let expected = V + a * (o.t - 10.0).clamp(0.0, t1 - 10.0);
            // Ground speed: a fitted linear function, rounding of ~200: 1e-9 is the brief's.
            assert!(
                (speed(o) - expected).abs() < 1e-9,
                "t={} speed {} vs {expected}",
                o.t,
                speed(o)
            );
            assert!((o.yaw() - psi).abs() < 1e-12 && o.roll() == 0.0 && o.pitch().abs() < 1e-15);
            // Away from the leg's ends, where v̇ steps (by design: speed legs do not blend).
            if o.t > 10.0 + 0.005 && o.t < t1 - 0.005 {
                let v_dot = Vector3::new(psi.cos(), psi.sin(), 0.0) * a;
                let (w, f) = expected_imu(o, &v_dot, &Vector3::zeros(), &g_n(o));
                assert!((o.w() - w).amax() < 1e-12, "t={} ω {} vs {w}", o.t, o.w());
                assert!((o.f() - f).amax() < 1e-9, "t={} f {} vs {f}", o.t, o.f());
                worst_f = worst_f.max((o.f() - f).amax());
                // Along the track neither the Coriolis nor the transport term has a component
                // (both are ⟂ v in the horizontal), so f_x = a − g_N cos ψ: the north
                // component of gravity, 8.08e-9 h sin 2L ≈ 2.2e-5 m/s² at 3 km.
                assert!((o.f().x - a).abs() < 1e-4, "t={} f_x {}", o.t, o.f().x);
            }
        }
        let at_end = &outs[((t1) * 100.0).round() as usize];
        assert!(
            (speed(at_end) - to).abs() < 1e-9,
            "speed {} at t = {t1}",
            speed(at_end)
        );
        println!("speed {V} → {to} m/s at {accel} m/s²: ends at {t1} s, max |Δf| {worst_f:e}");
    }
}
