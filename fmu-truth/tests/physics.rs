//! The truth FMU on the seed's two constant-velocity missions against formulas typed here:
//! IMU signals (seed eqs. 13, 18 in Groves' ellipsoidal form), position (seed eqs. 16, 17, 19
//! with ellipsoidal radii) and gravity (seed eqs. 1–2 and WGS-84).

mod common;

use common::*;
use nalgebra::Vector3;
use schuler_nav::gravity::{GravityModel, gravity_n};

/// Gravity for the expected specific force. This is nav's `gravity_n`, the function the FMU
/// uses too: it is tested on its own against hand-typed Somigliana / seed formulas in
/// nav/src/gravity.rs, and test `gravity_*` below checks the FMU's use of it independently.
fn g_n(model: GravityModel, out: &Out) -> Vector3<f64> {
    gravity_n(model, out.lat(), out.alt())
}

#[test]
fn imu_signals_of_the_seed_missions_match_the_navigation_equations() {
    let mut worst = (0.0f64, 0.0f64);
    for (name, v_n, v_e) in SEED_MISSIONS {
        let mut sim = Sim::new(&[P::S("mission", name)]);
        for t in [0.0, 1234.5, 3600.0] {
            let out = if t == 0.0 { sim.read() } else { sim.step_to(t) };
            // Constant NED velocity: the table's numbers, exactly (a fitted constant is exact
            // to a few ulp).
            let v = out.v();
            assert!((v.x - v_n).abs() < 1e-12 && (v.y - v_e).abs() < 1e-12 && v.z.abs() < 1e-12);
            // Level flight along the track: roll = pitch = 0, yaw = atan2(v_E, v_N). The angles
            // are fitted constants: a few ulp of 1.3 rad.
            assert!(out.roll().abs() < 1e-15, "{name} t={t} roll {}", out.roll());
            assert!(
                out.pitch().abs() < 1e-15,
                "{name} t={t} pitch {}",
                out.pitch()
            );
            let yaw_err = (out.yaw() - v_e.atan2(v_n)).abs();
            assert!(yaw_err < 1e-14, "{name} t={t} yaw error {yaw_err}");
            // Attitude fixed in NED (ω_nb = 0), velocity constant in NED (v̇ = 0).
            let (w, f) = expected_imu(
                &out,
                &Vector3::zeros(),
                &Vector3::zeros(),
                &g_n(GravityModel::Wgs84, &out),
            );
            let ew = (out.w() - w).amax();
            let ef = (out.f() - f).amax();
            // The FMU differentiates Chebyshev series of C_eb (entries ~1) and v_e (~100 m/s):
            // differentiation weighs the rounding of the coefficients by up to 2k² ≈ 600 over
            // a 60 s segment, ~1e-15 rad/s and ~1e-13 m/s². 1e-12 rad/s and 1e-9 m/s² are
            // the brief's tolerances: 1e-8 of |ω| and 1e-10 of |f|.
            assert!(
                ew < 1e-12,
                "{name} t={t}: ω error {ew:e}, fmu {} expected {w}",
                out.w()
            );
            assert!(
                ef < 1e-9,
                "{name} t={t}: f error {ef:e}, fmu {} expected {f}",
                out.f()
            );
            // The frame rate and position rates the FMU reports, from the same formulas.
            let w_in = w_ie_n(out.lat()) + w_en_n(out.lat(), out.alt(), &v);
            assert!((out.w_in() - w_in).amax() < 1e-15, "{name} t={t} w_in");
            let (rn, re) = radii(out.lat());
            let lat_rate = v_n / (rn + out.alt());
            let lon_rate = v_e / ((re + out.alt()) * out.lat().cos());
            assert!((out.lat_rate() - lat_rate).abs() < 1e-17, "{name} lat_rate");
            assert!((out.lon_rate() - lon_rate).abs() < 1e-17, "{name} lon_rate");
            worst = (worst.0.max(ew), worst.1.max(ef));
        }
        // At t = 0 the position is seed Table 1's London at 10 000 m.
    }
    println!(
        "max |Δω| = {:e} rad/s, max |Δf| = {:e} m/s²",
        worst.0, worst.1
    );
}

#[test]
fn the_start_is_london_at_10_km() {
    for (name, _, _) in SEED_MISSIONS {
        let out = Sim::new(&[P::S("mission", name)]).read();
        // Latitude and longitude go through the n-vector (cos/sin, a 17-point fit evaluated by
        // Clenshaw, then atan2): 2.2e-15 rad measured, 1e-14 rad is 6e-8 m.
        assert!(
            (out.lat() - LONDON.0).abs() < 1e-14,
            "{name} lat {:e}",
            out.lat() - LONDON.0
        );
        assert!(
            (out.lon() - LONDON.1).abs() < 1e-14,
            "{name} lon {:e}",
            out.lon() - LONDON.1
        );
        assert!((out.alt() - 10_000.0).abs() < 1e-9, "{name}");
        // The increments start at 0: the integral series is 0 at the segment start up to the
        // rounding of its 18 coefficients, each up to |ω| or |f| × 30 s (2e-3 rad, 300 m/s,
        // ulp 4e-19 and 6e-14): a few ulp of those.
        println!(
            "{name}: dtheta(0) {:e}, dvel(0) {:e}",
            out.dtheta().amax(),
            out.dvel().amax()
        );
        assert!(
            out.dtheta().amax() < 1e-17,
            "{name} dtheta(0) = {}",
            out.dtheta()
        );
        assert!(out.dvel().amax() < 1e-12, "{name} dvel(0) = {}", out.dvel());
    }
}

/// (L̇, λ̇) of seed eqs. (16), (17) with the spherical R replaced by the ellipsoidal R_N + h and
/// R_E + h; ḣ = −V_V = 0 (eq. 19).
fn rates(lat: f64, h: f64, v_n: f64, v_e: f64) -> (f64, f64) {
    let (rn, re) = radii(lat);
    (v_n / (rn + h), v_e / ((re + h) * lat.cos()))
}

/// Classical RK4 of (L, λ) from London at step `dt`, recording the state every `every` steps.
fn rk4(v_n: f64, v_e: f64, dt: f64, steps: usize, every: usize) -> Vec<(f64, f64)> {
    let h = 10_000.0;
    let (mut lat, mut lon) = LONDON;
    let mut out = vec![(lat, lon)];
    for i in 1..=steps {
        let k1 = rates(lat, h, v_n, v_e);
        let k2 = rates(lat + 0.5 * dt * k1.0, h, v_n, v_e);
        let k3 = rates(lat + 0.5 * dt * k2.0, h, v_n, v_e);
        let k4 = rates(lat + dt * k3.0, h, v_n, v_e);
        lat += dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        lon += dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        if i % every == 0 {
            out.push((lat, lon));
        }
    }
    out
}

#[test]
fn position_matches_an_integration_of_seed_eqs_16_17_19() {
    let mut worst = 0.0f64;
    for (name, v_n, v_e) in SEED_MISSIONS {
        // RK4 at 1 s and 0.5 s, recorded every 600 s. The right-hand side varies on the time
        // scale R/V ≈ 5e4 s, so the RK4 error is ~(1/5e4)^4 per unit time: both runs are exact
        // to rounding, and their agreement (< 1e-6 m) is the convergence check.
        let coarse = rk4(v_n, v_e, 1.0, 3600, 600);
        let fine = rk4(v_n, v_e, 0.5, 7200, 1200);
        for (c, f) in coarse.iter().zip(&fine) {
            let d = horizontal_m(c.0, c.1, f.0, f.1, 10_000.0);
            assert!(d < 1e-6, "{name}: RK4 not converged, {d} m");
        }
        let mut sim = Sim::new(&[P::S("mission", name)]);
        for (k, &(lat, lon)) in fine.iter().enumerate() {
            let t = 600.0 * k as f64;
            let out = if k == 0 { sim.read() } else { sim.step_to(t) };
            let d = horizontal_m(lat, lon, out.lat(), out.lon(), 10_000.0);
            // 1 mm over ~350 km: the FMU's Picard/Chebyshev solution is exact to rounding.
            assert!(d < 1e-3, "{name} t={t}: position off by {d} m");
            assert!(
                (out.alt() - 10_000.0).abs() < 1e-6,
                "{name} t={t} alt {}",
                out.alt()
            );
            worst = worst.max(d);
        }
        // Sanity check of the wiring to seed Tables 1–2: the hour at constant velocity ends
        // near the destination. The seed's table is not self-consistent beyond that: even on
        // its sphere, V_E = −71.76 m/s for an hour falls 0.004 rad (15 km) short of Glasgow's
        // longitude. Measured: 4.5 km (Amsterdam), 14.2 km (Glasgow).
        let (to_lat, to_lon) = match name {
            "london-amsterdam" => (0.914167787662, 0.0854699952),
            _ => (0.974956907378, -0.074201503778),
        };
        let end = fine.last().unwrap();
        let miss = horizontal_m(end.0, end.1, to_lat, to_lon, 0.0);
        assert!(
            miss < 20_000.0,
            "{name}: ends {miss} m from the destination"
        );
        println!("{name}: ends {miss:.0} m from the seed's destination");
    }
    println!("max position error vs RK4: {worst:e} m");
}

#[test]
fn gravity_at_london_10_km_in_both_models() {
    let (lat, h) = (LONDON.0, 10_000.0);
    let wgs = Sim::new(&[P::S("mission", "london-amsterdam")]).read();
    let seed = Sim::new(&[
        P::S("mission", "london-amsterdam"),
        P::S("gravity_model", "seed"),
    ])
    .read();
    // WGS-84 normal gravity at 51.5°N, 10 km: 9.78126 m/s² (Somigliana 9.81204 at the surface,
    // less the free-air gradient 3.08e-6 /s² · 10 km).
    assert!(
        (wgs.gravity() - 9.7813).abs() < 1e-4,
        "wgs84 |g| = {}",
        wgs.gravity()
    );
    // Seed eqs. (1)–(2) as nav/src/gravity.rs implements them (β with sin²2L, the
    // international gravity formula, r = a), typed fresh.
    let (g0, alpha, beta, r): (f64, f64, f64, f64) = (9.78, 0.0053024, -0.0000058, 6_378_137.0);
    let g_seed = g0 * (1.0 + alpha * lat.sin().powi(2) + beta * (2.0 * lat).sin().powi(2))
        / (1.0 + h / r).powi(2);
    assert!(
        (seed.gravity() - g_seed).abs() < 1e-12,
        "seed |g| = {} expected {g_seed}",
        seed.gravity()
    );
    // The two models differ by 2.4e-4 m/s² here; the outputs must show it.
    assert!((seed.gravity() - wgs.gravity()).abs() > 1e-4);
    // Level flight, body z = down: f_z = (Coriolis/centripetal)_D − g_D, so the models'
    // f_z differ by exactly g_D(wgs84) − g_D(seed); the rest of the Coriolis term is the same.
    let g_d_wgs = gravity_n(GravityModel::Wgs84, lat, h).z;
    let df = seed.f().z - wgs.f().z;
    assert!(
        (df - (g_d_wgs - g_seed)).abs() < 1e-9,
        "f_z differs by {df}, expected {}",
        g_d_wgs - g_seed
    );
    // And the seed-model specific force is that of the navigation equation with seed gravity.
    let (_, f) = expected_imu(
        &seed,
        &Vector3::zeros(),
        &Vector3::zeros(),
        &Vector3::new(0.0, 0.0, g_seed),
    );
    assert!(
        (seed.f() - f).amax() < 1e-9,
        "seed f {} expected {f}",
        seed.f()
    );
}
