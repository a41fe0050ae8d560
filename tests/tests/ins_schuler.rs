//! Schuler dynamics of the INS FMU (issue "IMU/INS FMU", must-show list): a stationary truth at
//! London, level and heading north (body x = north, y = east, z = down), driven through the C
//! ABI into the INS with an ideal IMU plus one deterministic error at a time; the position
//! error is compared with the textbook solutions of the error equations (Titterton & Weston
//! §12.3, Groves §14.2), computed here from R = √(R_N R_E) + h and the truth's own gravity g:
//! ω_s = √(g/R), T_s = 2π/ω_s ≈ 84.4 min.
//!
//! What the one-axis formulas leave out, and how large it is here (from the full linear ψ-model
//! with earth rate, [`linear_model`], which the test also integrates):
//! - Foucault: the vertical earth rate ω_ie sin L = 5.7e-5 rad/s turns the plane of the Schuler
//!   oscillation, so δN(t) is the real part of (b/ω_s²)[1 − e^{−iω_f t}(cos ωt + i(ω_f/ω) sin ωt)]
//!   with ω_f = ω_ie sin L and ω = √(ω_s² + ω_f²). For an accelerometer bias that is −0.17%
//!   at ¼ T_s, −0.52% at ½ T_s, and at one period δN(T_s) = 2.07% of the peak instead of 0
//!   (ω_f T_s = 0.29 rad), with δE(T_s) = 14% of the peak.
//! - The horizontal earth rate turns a tilt ψ into heading and back (ψ̇ = −ω_ie × ψ): −1.4% on
//!   the gyro-bias drift at 1 h, −0.34% / −1.45% on the pitch-error oscillation at ¼ / ½ T_s.
//! - The north channel oscillates at √(g/R_N), not √(g/R): R_N is 0.13% below √(R_N R_E), a
//!   further −0.03% / −0.13% on δN at ¼ / ½ T_s and a phase shift of 0.065% (1.6 m of the
//!   806 m velocity-error oscillation at ½ T_s).
//!
//! With these in, the nonlinear INS matches the linear model to ~1e-5 of the error; the tests
//! hold it to 0.2% of the error scale, and the closed forms to the tolerances.
//! Stationary increments are exact at any step, so the runs use h = 0.1 s; one test checks
//! that 0.01 s gives the same errors.

use schuler_tests::coupled::{Coupled, P};

const LAT: f64 = 0.899_016_741_506;
const LON: f64 = -0.002_061_094_220_3;
const OMEGA_IE: f64 = 7.292_115e-5;
const H: f64 = 0.1;

/// WGS-84 radii of curvature at `lat` (typed here, as in the harness, so that the expected
/// values do not lean on the FMUs' code): (R_N, R_E).
fn radii(lat: f64) -> (f64, f64) {
    let (a, e2) = (6_378_137.0, 0.006_694_379_990_141_317);
    let w = 1.0 - e2 * lat.sin().powi(2);
    let r_e = a / w.sqrt();
    (r_e * (1.0 - e2) / w, r_e)
}

/// The constants of the error formulas at the test location.
#[derive(Debug, Clone, Copy)]
struct Earth {
    g: f64,
    r: f64,
    ws: f64,
    /// Foucault rate ω_ie sin L.
    wf: f64,
    /// g/(R_N + h) and g/(R_E + h): the north and east Schuler frequencies squared, for the
    /// linear model (the one-axis formulas use ω_s² = g/R; R_N is 0.13% below R, which shifts
    /// the phase of δN by 0.065%).
    w2: [f64; 2],
}

impl Earth {
    fn period(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.ws
    }
}

#[derive(Debug, Clone, Copy)]
struct Sample {
    t: f64,
    /// INS − truth position, N/E/D, m.
    e: [f64; 3],
    /// INS − truth velocity, N/E/D, m/s.
    dv: [f64; 3],
}

/// A stationary truth at London, `alt` m, with `ins` parameters on top of an ideal IMU
/// (covariance off: not under test here and 23×23 products cost time).
fn stationary(alt: f64, ins: &[P]) -> (Coupled, Earth) {
    let mut params = vec![P::S("imu_grade", "ideal"), P::B("predict_errors", false)];
    params.extend_from_slice(ins);
    let c = Coupled::new(
        &[
            P::S("mission", "custom"),
            P::R("lat0", LAT),
            P::R("lon0", LON),
            P::R("alt0", alt),
            P::R("v_north0", 0.0),
            P::R("v_east0", 0.0),
            P::R("v_down0", 0.0),
            P::R("duration", 6000.0),
        ],
        &params,
    );
    let (r_n, r_e) = radii(LAT);
    let r = (r_n * r_e).sqrt() + alt;
    let g = c.truth_real("gravity");
    let earth = Earth {
        g,
        r,
        ws: (g / r).sqrt(),
        wf: OMEGA_IE * LAT.sin(),
        w2: [g / (r_n + alt), g / (r_e + alt)],
    };
    (c, earth)
}

fn sample(c: &Coupled) -> Sample {
    let v = ["v_north", "v_east", "v_down"];
    Sample {
        t: c.t,
        e: c.error_ned(),
        dv: std::array::from_fn(|k| c.ins_real(v[k]) - c.truth_real(v[k])),
    }
}

/// Runs to `until` (rounded up to a whole second) at step `h` (dividing 1 s), sampling every
/// second.
fn record(c: &mut Coupled, until: f64, h: f64) -> Vec<Sample> {
    let mut out = vec![sample(c)];
    for t in 1..=until.ceil() as usize {
        c.run(t as f64, h);
        out.push(sample(c));
    }
    out
}

/// The sample nearest to `t`.
fn at(samples: &[Sample], t: f64) -> Sample {
    *samples
        .iter()
        .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()))
        .unwrap()
}

/// Times where `f` crosses zero (linear interpolation between samples), after t > 1 s.
fn zero_crossings(samples: &[Sample], f: impl Fn(&Sample) -> f64) -> Vec<f64> {
    samples
        .windows(2)
        .filter(|w| w[0].t > 1.0 && f(&w[0]).signum() != f(&w[1]).signum())
        .map(|w| {
            let (a, b) = (f(&w[0]), f(&w[1]));
            w[0].t + (w[1].t - w[0].t) * a / (a - b)
        })
        .collect()
}

/// The linear ψ-angle error model of a stationary INS with earth rate and Schuler feedback,
/// horizontal channels only (the baro loop holds δD ≈ 0), integrated with RK4 at 1 s:
/// δṙ = δv, δv̇ = f × ψ − 2ω_ie × δv − (g/(R_N, R_E)) δr_h + b_n, ψ̇ = −ω_ie × ψ − ε_n,
/// f = (0, 0, −g), ω_ie = Ω(cos L, 0, −sin L). Returns δN, δE at `t`.
fn linear_model(
    earth: &Earth,
    x0: [f64; 9],
    accel_n: [f64; 3],
    gyro_n: [f64; 3],
    t: f64,
) -> [f64; 2] {
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let w = [OMEGA_IE * LAT.cos(), 0.0, -OMEGA_IE * LAT.sin()];
    let f = [0.0, 0.0, -earth.g];
    let rhs = |x: &[f64; 9]| -> [f64; 9] {
        let (v, psi) = ([x[3], x[4], x[5]], [x[6], x[7], x[8]]);
        let fp = cross(f, psi);
        let cor = cross(w, v);
        let rot = cross(w, psi);
        let mut d = [0.0; 9];
        for k in 0..2 {
            d[k] = x[3 + k];
            d[3 + k] = fp[k] - 2.0 * cor[k] - earth.w2[k] * x[k] + accel_n[k];
        }
        for k in 0..3 {
            d[6 + k] = -rot[k] - gyro_n[k];
        }
        d
    };
    let mut x = x0;
    let n = t.ceil() as usize;
    let dt = t / n as f64;
    let add = |x: &[f64; 9], k: &[f64; 9], s: f64| -> [f64; 9] {
        std::array::from_fn(|i| x[i] + s * k[i])
    };
    for _ in 0..n {
        let k1 = rhs(&x);
        let k2 = rhs(&add(&x, &k1, dt / 2.0));
        let k3 = rhs(&add(&x, &k2, dt / 2.0));
        let k4 = rhs(&add(&x, &k3, dt));
        x = std::array::from_fn(|i| x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
    }
    [x[0], x[1]]
}

/// δN of a north accelerometer bias with the Foucault rotation (the exact solution of the
/// horizontal error equations with the vertical earth rate, zero initial errors).
fn accel_bias_foucault(earth: &Earth, b: f64, t: f64) -> f64 {
    let w = (earth.ws.powi(2) + earth.wf.powi(2)).sqrt();
    b / earth.ws.powi(2)
        * (1.0
            - (earth.wf * t).cos() * (w * t).cos()
            - earth.wf / w * (earth.wf * t).sin() * (w * t).sin())
}

/// x accelerometer bias b (north): δN = (b/ω_s²)(1 − cos ω_s t); δv_N = (b/ω_s) sin ω_s t
/// crosses zero every half period, which gives the Schuler period.
#[test]
fn a_north_accelerometer_bias_oscillates_at_the_schuler_period() {
    let b = 1e-4;
    let (mut c, earth) = stationary(0.0, &[P::R("accel_bias_x", b)]);
    let ts = earth.period();
    let s = record(&mut c, ts + 60.0, H);
    let peak = 2.0 * b / earth.ws.powi(2);
    eprintln!(
        "g = {:.6} m/s², R = {:.1} m, ω_s = {:.6e} rad/s, T_s = {:.2} s = {:.3} min, peak 2b/ω_s² = {peak:.3} m",
        earth.g,
        earth.r,
        earth.ws,
        ts,
        ts / 60.0
    );
    for frac in [0.25, 0.5] {
        let x = at(&s, frac * ts);
        let want = b / earth.ws.powi(2) * (1.0 - (earth.ws * x.t).cos());
        let lin = linear_model(&earth, [0.0; 9], [b, 0.0, 0.0], [0.0; 3], x.t)[0];
        eprintln!(
            "accel bias, t = {:.0} s ({frac} T_s): δN {:.4} m, formula {want:.4} m ({:+.3}%), \
             with Foucault {:.4} m, linear model {lin:.4} m ({:+.3}%), δE {:.3} m",
            x.t,
            x.e[0],
            100.0 * (x.e[0] / want - 1.0),
            accel_bias_foucault(&earth, b, x.t),
            100.0 * (x.e[0] / lin - 1.0),
            x.e[1]
        );
        assert!(
            (x.e[0] / want - 1.0).abs() <= 0.02,
            "{frac} T_s: {x:?} vs {want}"
        );
        assert!(
            (x.e[0] - lin).abs() <= 0.002 * peak,
            "{frac} T_s: {x:?} vs {lin}"
        );
    }
    // One period: the one-axis formula says 0; Foucault leaves 1 − cos(ω_f T_s) = 2.07% of
    // the peak, so the 2% is taken against the formula with Foucault.
    let x = at(&s, ts);
    let foucault = accel_bias_foucault(&earth, b, x.t);
    eprintln!(
        "accel bias, t = {:.0} s (1 T_s): δN {:.4} m = {:.2}% of the peak; with Foucault {foucault:.4} m; δE {:.3} m",
        x.t,
        x.e[0],
        100.0 * x.e[0] / peak,
        x.e[1]
    );
    assert!((x.e[0] - foucault).abs() <= 0.02 * peak, "{x:?}");
    // The period: zero crossings of δv_N at π/ω and 2π/ω (ω = √(ω_s² + ω_f²), 0.1% faster).
    let z = zero_crossings(&s, |x| x.dv[0]);
    assert!(z.len() >= 2, "{z:?}");
    let (p1, p2) = (2.0 * z[0], z[1]);
    eprintln!(
        "Schuler period from δv_N zero crossings: 2·{:.1} = {:.2} s, {:.2} s ({:.3} min); 2π/ω_s = {ts:.2} s",
        z[0],
        p1,
        p2,
        p2 / 60.0
    );
    for p in [p1, p2] {
        assert!((p / ts - 1.0).abs() <= 0.005, "{p} vs {ts}");
        assert!(
            (p / (84.4 * 60.0) - 1.0).abs() <= 0.005,
            "{p} s vs 84.4 min"
        );
    }
}

/// The runs use 0.1 s steps: a stationary IMU's increments are exact at any step, and the
/// result does not change at 0.01 s.
#[test]
fn the_step_size_does_not_change_the_stationary_errors() {
    let b = 1e-4;
    let run = |h: f64| {
        let (mut c, earth) = stationary(0.0, &[P::R("accel_bias_x", b), P::R("gyro_bias_y", 1e-8)]);
        c.run((0.25 * earth.period()).round(), h);
        c.error_ned()
    };
    let (coarse, fine) = (run(0.1), run(0.01));
    eprintln!("¼ T_s with an accel and a gyro bias: h = 0.1 s {coarse:?}, h = 0.01 s {fine:?}");
    for k in 0..2 {
        assert!(
            (coarse[k] - fine[k]).abs() <= 1e-4 * coarse[0].abs(),
            "{coarse:?} {fine:?}"
        );
    }
}

/// y gyro bias ε (east): the tilt grows as −ε t and δN = −Rε(t − sin(ω_s t)/ω_s).
#[test]
fn an_east_gyro_bias_gives_the_schuler_ramp() {
    let eps = 0.01f64.to_radians() / 3600.0;
    let (mut c, earth) = stationary(0.0, &[P::R("gyro_bias_y", eps)]);
    c.run(3600.0, H);
    let e = c.error_ned();
    let t = c.t;
    let want = earth.r * eps * (t - (earth.ws * t).sin() / earth.ws);
    let lin = linear_model(&earth, [0.0; 9], [0.0; 3], [0.0, eps, 0.0], t);
    eprintln!(
        "gyro bias 0.01°/h, 1 h: δN {:.3} m, |δN| vs Rε(t − sin ω_s t/ω_s) = {want:.3} m: {:+.3}%; \
         linear model {:.3} m ({:+.3}%), δE {:.3} m (linear {:.3} m)",
        e[0],
        100.0 * (e[0].abs() / want - 1.0),
        lin[0],
        100.0 * (e[0] / lin[0] - 1.0),
        e[1],
        lin[1]
    );
    assert!((e[0].abs() / want - 1.0).abs() <= 0.03, "{e:?} vs {want}");
    assert!((e[0] - lin[0]).abs() <= 0.003 * want, "{e:?} vs {lin:?}");
    assert!((e[1] - lin[1]).abs() <= 0.003 * want, "{e:?} vs {lin:?}");
}

/// Initial pitch error φ: the INS sees gravity tilted by φ, δN = −Rφ(1 − cos ω_s t).
#[test]
fn an_initial_pitch_error_gives_the_schuler_oscillation() {
    let phi = 1e-4;
    let (mut c, earth) = stationary(0.0, &[P::R("att_err_pitch", phi)]);
    let s = record(&mut c, 0.5 * earth.period() + 5.0, H);
    for frac in [0.25, 0.5] {
        let x = at(&s, frac * earth.period());
        let want = earth.r * phi * (1.0 - (earth.ws * x.t).cos());
        // ψ = −φ about east (the INS frame is pitched up by φ).
        let mut x0 = [0.0; 9];
        x0[7] = -phi;
        let lin = linear_model(&earth, x0, [0.0; 3], [0.0; 3], x.t);
        eprintln!(
            "pitch error 1e-4, t = {:.0} s ({frac} T_s): δN {:.3} m vs Rφ(1 − cos) = {want:.3} m: {:+.3}%; \
             linear model {:.3} m ({:+.3}%), δE {:.3} m (linear {:.3} m)",
            x.t,
            x.e[0],
            100.0 * (x.e[0].abs() / want - 1.0),
            lin[0],
            100.0 * (x.e[0] / lin[0] - 1.0),
            x.e[1],
            lin[1]
        );
        assert!((x.e[0].abs() / want - 1.0).abs() <= 0.02, "{x:?} vs {want}");
        assert!((x.e[0] - lin[0]).abs() <= 0.002 * want, "{x:?} vs {lin:?}");
    }
}

/// Initial north velocity error δv: δN = (δv/ω_s) sin ω_s t. At ½ T_s the formula is 0, so
/// the 2% is of the amplitude δv/ω_s.
#[test]
fn an_initial_velocity_error_gives_the_schuler_oscillation() {
    let dv = 1.0;
    let (mut c, earth) = stationary(0.0, &[P::R("vel_err_n", dv)]);
    let s = record(&mut c, 0.5 * earth.period() + 5.0, H);
    let amplitude = dv / earth.ws;
    for frac in [0.25, 0.5] {
        let x = at(&s, frac * earth.period());
        let want = amplitude * (earth.ws * x.t).sin();
        let mut x0 = [0.0; 9];
        x0[3] = dv;
        let lin = linear_model(&earth, x0, [0.0; 3], [0.0; 3], x.t);
        eprintln!(
            "velocity error 1 m/s, t = {:.0} s ({frac} T_s): δN {:.3} m vs sin(ω_s t)/ω_s = {want:.3} m: \
             {:+.3}% of {amplitude:.1} m; linear model {:.3} m, δE {:.3} m (linear {:.3} m)",
            x.t,
            x.e[0],
            100.0 * (x.e[0] - want) / amplitude,
            lin[0],
            x.e[1],
            lin[1]
        );
        assert!((x.e[0] - want).abs() <= 0.02 * amplitude, "{x:?} vs {want}");
        assert!(
            (x.e[0] - lin[0]).abs() <= 0.002 * amplitude,
            "{x:?} vs {lin:?}"
        );
    }
}

/// z accelerometer bias, no aiding: the height error diverges,
/// δḧ = (2g/R) δh − b ⇒ |δh| = (b/(2ω_s²))(cosh(√2 ω_s t) − 1).
///
/// What the formula leaves out: the INS's WGS-84 gravity falls off with height 0.35% faster
/// than 2g/R (the (1 + f + m − 2f sin²L)R/a factor of the normal-gravity height law: +0.25% on
/// |δh| at 1800 s), and the Coriolis loop δv_D → δv_E → δv_D through 2ω_ie cos L slows the
/// divergence by a comparable amount; the measured net is below +0.1% (printed), inside the
/// 1%.
#[test]
fn a_vertical_accelerometer_bias_diverges_without_aiding() {
    let b = 1e-4;
    let (mut c, earth) = stationary(
        0.0,
        &[P::R("accel_bias_z", b), P::S("altitude_aiding", "none")],
    );
    for t in [300.0, 600.0, 1200.0, 1800.0] {
        c.run(t, H);
        let dh = -c.error_ned()[2];
        let want = b / (2.0 * earth.ws.powi(2)) * ((2f64.sqrt() * earth.ws * t).cosh() - 1.0);
        eprintln!(
            "free vertical channel, z bias 1e-4: t = {t} s, δh {dh:.4} m, |δh| formula {want:.4} m ({:+.3}%)",
            100.0 * (dh.abs() / want - 1.0)
        );
        assert!(dh < 0.0, "a downward bias sinks the INS: {dh}");
        assert!(
            (dh.abs() / want - 1.0).abs() <= 0.01,
            "t = {t}: {dh} vs {want}"
        );
    }
}

/// The third-order baro loop, with all poles at −a = −1/τ: for a constant accelerometer
/// error b (down) and a baro bias β the height error is, from zero initial errors,
/// δh(t) = β [1 − e^{−at}(1 − 2at + a²t²/2)] + (γβ − b) t² e^{−at}/2, γ = 2g/R
/// (δh/β = 1 − s³/(s+a)³ through e = δh − β; the loop's gravity-cancelling 2g/R in k2 acts on
/// e, the INS's gravity error −γ δh on δh, so β also drives the loop like an accelerometer
/// error −γβ; δh/b = −1/(s+a)³). Steady state: the â state absorbs b and the gravity error
/// (â → γβ − b) and δh → β. Peaks: the first term overshoots to 1.206 β at t = (3 − √3)τ, the
/// second reaches 2e⁻²|γβ − b|τ² = 0.271 |γβ − b| τ² at t = 2τ.
fn baro_loop_height(earth: &Earth, beta: f64, b: f64, tau: f64, t: f64) -> f64 {
    let x = t / tau;
    let gamma = 2.0 * earth.g / earth.r;
    beta * (1.0 - (-x).exp() * (1.0 - 2.0 * x + 0.5 * x * x))
        + (gamma * beta - b) * t * t * (-x).exp() / 2.0
}

/// The loop's white-noise gain: a baro noise of σ per sample of Δt (density σ²Δt) gives the
/// height error a variance σ²Δt·(1/2π)∫|H(jω)|²dω with H = 1 − s³/(s+a)³; the integral is
/// done numerically here (log-spaced trapezoid).
fn baro_noise_std(sigma: f64, dt: f64, tau: f64) -> f64 {
    let a = 1.0 / tau;
    let h2 = |w: f64| {
        // H(jw) = (3a s² + 3a² s + a³)/(s + a)³, s = jw.
        let (re_n, im_n) = (a * a * a - 3.0 * a * w * w, 3.0 * a * a * w);
        let den = (a * a + w * w).powi(3);
        (re_n * re_n + im_n * im_n) / den
    };
    let (lo, hi, n) = ((1e-6 * a).ln(), (1e6 * a).ln(), 200_000);
    let step = (hi - lo) / n as f64;
    let integral: f64 = (0..=n)
        .map(|i| {
            let w = (lo + i as f64 * step).exp();
            let weight = if i == 0 || i == n { 0.5 } else { 1.0 };
            weight * h2(w) * w * step
        })
        .sum();
    sigma * (dt * integral / std::f64::consts::PI).sqrt()
}

/// z accelerometer bias with baro aiding (alt_ref = the truth's height), deterministic: the
/// height error follows the loop's closed-form response and settles on the baro bias.
#[test]
fn the_baro_loop_holds_the_height_at_the_baro_bias() {
    let (b, beta, tau) = (1e-4, 5.0, 100.0);
    let (mut c, earth) = stationary(
        0.0,
        &[
            P::R("accel_bias_z", b),
            P::S("altitude_aiding", "baro"),
            P::R("baro_bias", beta),
            P::R("baro_time_constant", tau),
        ],
    );
    let mut worst: f64 = 0.0;
    let gamma = 2.0 * earth.g / earth.r;
    let scale = 1.206 * beta.abs() + 0.271 * (gamma * beta - b).abs() * tau * tau;
    for k in 1..=180 {
        c.run(10.0 * k as f64, H);
        let dh = -c.error_ned()[2];
        worst = worst.max((dh - baro_loop_height(&earth, beta, b, tau, c.t)).abs());
        assert!(dh.abs() <= scale * 1.01, "t = {}: δh {dh}", c.t);
    }
    let dh = -c.error_ned()[2];
    eprintln!(
        "baro loop, β = {beta} m, z bias {b}, τ = {tau} s: δh(1800 s) = {dh:.6} m; largest \
         departure from the closed form {worst:.4} m ({:.3}% of the bound {scale:.3} m)",
        100.0 * worst / scale
    );
    // Euler steps of the loop at h/τ = 1e-3: 0.2% of the scale is loose.
    assert!(worst <= 0.002 * scale, "{worst}");
    assert!((dh - beta).abs() <= 1e-3, "{dh}");
}

/// With baro noise as well the height error stays within the deterministic envelope plus a few
/// σ of the loop-filtered noise.
#[test]
fn the_baro_loop_bounds_the_height_error_with_a_noisy_baro() {
    let (b, beta, sigma, tau) = (1e-4, 5.0, 2.0, 100.0);
    let (mut c, earth) = stationary(
        0.0,
        &[
            P::R("accel_bias_z", b),
            P::R("baro_bias", beta),
            P::R("baro_noise", sigma),
            P::R("baro_time_constant", tau),
            P::I("seed", 3),
        ],
    );
    let filtered = baro_noise_std(sigma, H, tau);
    let (mut worst, mut sum2, mut n): (f64, f64, usize) = (0.0, 0.0, 0);
    for k in 1..=3600 {
        c.run(k as f64, H);
        let dh = -c.error_ned()[2];
        let d = dh - baro_loop_height(&earth, beta, b, tau, c.t);
        worst = worst.max(d.abs());
        if c.t > 1000.0 {
            sum2 += d * d;
            n += 1;
        }
    }
    let rms = (sum2 / n as f64).sqrt();
    eprintln!(
        "noisy baro σ = {sigma} m per {H} s sample: loop-filtered σ_h {filtered:.4} m, measured rms \
         {rms:.4} m, largest departure from the noise-free response {worst:.4} m; final δh {:.4} m",
        -c.error_ned()[2]
    );
    assert!(worst <= 5.0 * filtered, "{worst} vs 5 × {filtered}");
    // ~26 loop correlation times after t = 1000 s: the rms is σ_h within ±50%.
    assert!((rms / filtered - 1.0).abs() <= 0.5, "{rms} vs {filtered}");
}

/// A misalignment coupling f_z into x by m (accel_misalign_xz) measures f_x + m f_z = −g m
/// at rest: the same error as a bias b = m f_z.
#[test]
fn an_accelerometer_misalignment_acts_as_a_bias_of_minus_g_m() {
    let m = 1e-4;
    let (mut mis, earth) = stationary(0.0, &[P::R("accel_misalign_xz", m)]);
    let f_z = mis.truth_real("f_z");
    assert!(
        (f_z + earth.g).abs() < 1e-9 * earth.g,
        "{f_z} vs −{}",
        earth.g
    );
    let (mut bias, _) = stationary(0.0, &[P::R("accel_bias_x", m * f_z)]);
    for frac in [0.25, 0.5] {
        let t = (frac * earth.period()).round();
        mis.run(t, H);
        bias.run(t, H);
        let (a, b) = (mis.error_ned(), bias.error_ned());
        eprintln!(
            "misalignment xz 1e-4 vs bias −g·1e-4 at {t} s: δN {:.6} vs {:.6} m",
            a[0], b[0]
        );
        assert!(a[0] < 0.0, "{a:?}");
        assert!((a[0] / b[0] - 1.0).abs() <= 0.01, "{a:?} vs {b:?}");
        assert!((a[1] - b[1]).abs() <= 0.01 * b[0].abs(), "{a:?} vs {b:?}");
    }
}
