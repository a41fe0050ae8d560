//! Frame rotation rates in the local NED frame: earth rate, transport rate,
//! their sum, curvilinear position rates and the Coriolis/transport term of
//! the velocity equation.
//!
//! These are the textbook latitude/longitude (Groves §5.4, seed eqs. 13–22)
//! forms. [`transport_rate_n`] and [`lat_lon_rates`] contain `tan L` and
//! `1/cos L` and are singular at the poles. Propagators that must fly over
//! or near a pole should carry position as a [`crate::position::Position`]
//! (ECEF ← wander-azimuth DCM plus height) and use its pole-safe
//! [`crate::position::Position::transport_rate_w`].

use nalgebra::Vector3;

use crate::radii::radii;
use crate::wgs84::OMEGA_IE;

/// Earth rotation rate resolved in NED, `ω_ie^n = ω_ie [cos L, 0, −sin L]`,
/// rad/s.
///
/// Groves eq. 2.123; the `ω_s` terms of seed eqs. (13) and (22).
pub fn earth_rate_n(lat: f64) -> Vector3<f64> {
    let (s, c) = lat.sin_cos();
    Vector3::new(OMEGA_IE * c, 0.0, -OMEGA_IE * s)
}

/// Transport rate (NED frame w.r.t. ECEF, resolved in NED), rad/s:
/// `ω_en^n = [v_E/(R_E + h), −v_N/(R_N + h), −v_E tan L/(R_E + h)]`.
///
/// Groves eq. 5.44; seed eq. (13) with `φ̇ = λ̇` (its `R_p + h` is the
/// spherical stand-in for `R_N + h`). Singular at the poles (`tan L`); see
/// [`crate::position::Position::transport_rate_w`] for the pole-safe form.
pub fn transport_rate_n(lat: f64, h: f64, v_n: &Vector3<f64>) -> Vector3<f64> {
    let (rn, re) = radii(lat);
    Vector3::new(
        v_n.y / (re + h),
        -v_n.x / (rn + h),
        -v_n.y * lat.tan() / (re + h),
    )
}

/// Rotation rate of NED w.r.t. inertial space, resolved in NED,
/// `ω_in^n = ω_ie^n + ω_en^n = [(λ̇ + ω_ie) cos L, −L̇, −(λ̇ + ω_ie) sin L]`,
/// rad/s.
///
/// Seed eq. (22) (its first vector); Groves §5.4. The body rate relative to
/// NED used by Euler/DCM kinematics (seed eqs. 12, 14) is
/// `ω_nb^b = ω_ib^b − c_nbᵀ ω_in^n`. Singular at the poles.
pub fn w_in_n(lat: f64, h: f64, v_n: &Vector3<f64>) -> Vector3<f64> {
    earth_rate_n(lat) + transport_rate_n(lat, h, v_n)
}

/// Curvilinear position rates `(L̇, λ̇, ḣ)`, rad/s, rad/s, m/s:
/// `L̇ = v_N/(R_N + h)`, `λ̇ = v_E/((R_E + h) cos L)`, `ḣ = −v_D`.
///
/// Seed eqs. (16), (17), (19) with the ellipsoidal radii of seed eqs. (5)–(6)
/// in place of the spherical `R`; Groves eq. 2.111. `λ̇` is singular at the
/// poles.
pub fn lat_lon_rates(lat: f64, h: f64, v_n: &Vector3<f64>) -> (f64, f64, f64) {
    let (rn, re) = radii(lat);
    (v_n.x / (rn + h), v_n.y / ((re + h) * lat.cos()), -v_n.z)
}

/// Coriolis-plus-transport acceleration `(2 ω_ie + ω_en) × v`, m/s², in
/// whatever frame the three inputs share (NED or wander azimuth).
///
/// The earth-referenced velocity obeys
/// `v̇ = c_nb f_b + g − (2 ω_ie + ω_en) × v` (Groves §5.4; seed eq. 18,
/// whose bracket is exactly this term for a spherical earth plus the
/// centrifugal term, see [`crate::gravity::centrifugal_n`]).
pub fn coriolis_n(
    w_ie_n: &Vector3<f64>,
    w_en_n: &Vector3<f64>,
    v_n: &Vector3<f64>,
) -> Vector3<f64> {
    (2.0 * w_ie_n + w_en_n).cross(v_n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ecef::{c_en, c_ne};
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

    const W_T: f64 = 7.292_115e-5;
    const A_T: f64 = 6_378_137.0;
    const E2_T: f64 = 6.694_379_990_141_3e-3;

    fn rn_re(lat: f64) -> (f64, f64) {
        let w2 = 1.0 - E2_T * lat.sin().powi(2);
        (A_T * (1.0 - E2_T) / w2.powf(1.5), A_T / w2.sqrt())
    }

    #[test]
    fn earth_rate_values() {
        assert!((earth_rate_n(0.0) - Vector3::new(W_T, 0.0, 0.0)).norm() < 1e-20);
        assert!((earth_rate_n(FRAC_PI_2) - Vector3::new(0.0, 0.0, -W_T)).norm() < 1e-20);
        // Independent: the ECEF spin vector [0, 0, ω] rotated into NED.
        for lat in [-1.0, 0.3, 0.899_016_741_506] {
            let w = c_ne(lat, 0.7) * Vector3::new(0.0, 0.0, W_T);
            assert!((earth_rate_n(lat) - w).norm() < 1e-20);
        }
    }

    #[test]
    fn transport_rate_by_hand() {
        let (lat, h) = (FRAC_PI_4, 1_000.0);
        let v = Vector3::new(100.0, 200.0, -5.0);
        let (rn, re) = rn_re(lat);
        let expected = Vector3::new(200.0 / (re + h), -100.0 / (rn + h), -200.0 / (re + h));
        // Values ≈ 3e-5 rad/s; relative 1e-14.
        assert!((transport_rate_n(lat, h, &v) - expected).norm() < 1e-18);
        let (ld, od, hd) = lat_lon_rates(lat, h, &v);
        assert!((ld - 100.0 / (rn + h)).abs() < 1e-18);
        assert!((od - 200.0 / ((re + h) * FRAC_PI_4.cos())).abs() < 1e-18);
        assert_eq!(hd, 5.0);
    }

    #[test]
    fn transport_rate_is_rotation_rate_of_ned() {
        // Ċ_en = C_en [ω_en^n ×]: differentiate C_en along the lat/lon rates
        // (typed fresh) and extract ω from C_ne Ċ_en. Central differences
        // with steps 1 s and 2 s, Richardson-extrapolated: truncation
        // O(dt⁴ ω⁵) ≈ 1e-23, round-off ≈ 1e-16/dt ≈ 1e-16 on rates ≈ 2e-5.
        let (lat, lon, h) = (0.899_016_741_506, -0.002, 10_000.0);
        let v = Vector3::new(26.78, 94.69, 3.0);
        let (rn, re) = rn_re(lat);
        let ld = v.x / (rn + h);
        let od = v.y / ((re + h) * lat.cos());
        let cdot = |dt: f64| {
            (c_en(lat + ld * dt, lon + od * dt) - c_en(lat - ld * dt, lon - od * dt)) / (2.0 * dt)
        };
        let w = c_ne(lat, lon) * ((4.0 * cdot(1.0) - cdot(2.0)) / 3.0); // = [ω ×]
        let w_fd = Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
        let w_fn = transport_rate_n(lat, h, &v);
        assert!((w_fd - w_fn).norm() < 1e-15, "{w_fd} {w_fn}");
        assert!((w_in_n(lat, h, &v) - (w_fn + earth_rate_n(lat))).norm() < 1e-20);
    }

    #[test]
    fn seed_eq18_bracket_matches_coriolis_plus_centrifugal() {
        // Seed eq. (18), typed as printed, spherical radius R: the bracket
        // (divided by R) must equal (2ω_ie + ω_en) × v − centrifugal, with a
        // spherical ω_en = [v_E/R, −v_N/R, −v_E tan L/R].
        let (lat, r) = (0.9_f64, 6_388_137.0_f64);
        let (vn, ve, vv) = (134.3, -71.76, 2.5);
        let (s, c) = lat.sin_cos();
        let t = lat.tan();
        let seed = -Vector3::new(
            0.5 * W_T * W_T * r * r * (2.0 * lat).sin() + 2.0 * W_T * r * ve * s + ve * ve * t
                - vn * vv,
            -2.0 * W_T * r * (vv * c + vn * s) - vv * ve - ve * t * vn,
            W_T * W_T * r * r * c * c + 2.0 * ve * r * W_T * c + (vn * vn + ve * ve),
        ) / r;
        let v = Vector3::new(vn, ve, vv);
        let w_en = Vector3::new(ve / r, -vn / r, -ve * t / r);
        let centrifugal = W_T * W_T * r * c * Vector3::new(-s, 0.0, -c);
        let ours = -coriolis_n(&earth_rate_n(lat), &w_en, &v) + centrifugal;
        // Terms up to ≈ 0.03 m/s²; rounding ≈ 1e-17.
        assert!((ours - seed).norm() < 1e-15, "{ours} vs {seed}");
    }
}
