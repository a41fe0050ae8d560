//! Radii of curvature of the WGS-84 ellipsoid and the geocentric radius.
//!
//! `lat` is geodetic latitude `L` in radians. The seed report writes the
//! latitude as `λ` and uses the symbol `R` for the equatorial radius `a`.
//!
//! Naming follows Groves: `R_N` is the *meridian* (north–south) radius, `R_E`
//! the *transverse* (prime-vertical, east–west) radius. (The seed's remark
//! after eq. (19) that `R_E = R_N cos λ` is wrong; `R_E ≥ R_N` everywhere and
//! they are equal only at the poles.)

use crate::wgs84::{A, E2};

/// `1 − e² sin²L`, the common denominator.
#[inline]
fn w2(lat: f64) -> f64 {
    let s = lat.sin();
    1.0 - E2 * s * s
}

/// Meridian radius of curvature `R_N(L) = a (1 − e²) / (1 − e² sin²L)^{3/2}`, m.
///
/// Seed eq. (5); Groves eq. 2.105.
pub fn meridian_radius(lat: f64) -> f64 {
    let w2 = w2(lat);
    A * (1.0 - E2) / (w2 * w2.sqrt())
}

/// Transverse (prime-vertical) radius of curvature
/// `R_E(L) = a / √(1 − e² sin²L)`, m.
///
/// Seed eq. (6); Groves eq. 2.106.
pub fn transverse_radius(lat: f64) -> f64 {
    A / w2(lat).sqrt()
}

/// Both radii `(R_N, R_E)` at once, m (seed eqs. 5–6; Groves eqs. 2.105–2.106).
pub fn radii(lat: f64) -> (f64, f64) {
    let w2 = w2(lat);
    let w = w2.sqrt();
    (A * (1.0 - E2) / (w2 * w), A / w)
}

/// `dR_N/dL = 3 a (1 − e²) e² sinL cosL / (1 − e² sin²L)^{5/2}`, m/rad.
///
/// Derivative of Groves eq. 2.105 (seed eq. 5); used in position-error
/// dynamics (seed eqs. 24–25 take the radii as constant).
pub fn meridian_radius_derivative(lat: f64) -> f64 {
    let (s, c) = lat.sin_cos();
    let w2 = w2(lat);
    3.0 * A * (1.0 - E2) * E2 * s * c / (w2 * w2 * w2.sqrt())
}

/// `dR_E/dL = a e² sinL cosL / (1 − e² sin²L)^{3/2}`, m/rad.
///
/// Derivative of Groves eq. 2.106 (seed eq. 6).
pub fn transverse_radius_derivative(lat: f64) -> f64 {
    let (s, c) = lat.sin_cos();
    let w2 = w2(lat);
    A * E2 * s * c / (w2 * w2.sqrt())
}

/// Geocentric radius of the ellipsoid surface at geodetic latitude `L`,
/// `r_eS = R_E(L) √(cos²L + (1 − e²)² sin²L)`, m.
///
/// Groves eq. 2.137 (distance from the earth's centre to the foot point on
/// the ellipsoid; *not* including the height).
pub fn geocentric_radius(lat: f64) -> f64 {
    let (s, c) = lat.sin_cos();
    let one_m_e2 = 1.0 - E2;
    transverse_radius(lat) * (c * c + one_m_e2 * one_m_e2 * s * s).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    // WGS-84 a, b typed fresh (TR8350.2) so the expected values do not reuse
    // crate constants or formulas.
    const A_T: f64 = 6_378_137.0;
    const B_T: f64 = 6_356_752.314_245_179;

    /// Relative tolerance for closed-form radii: each is a handful of flops
    /// on O(1) quantities, so a few ulp (≈1e-15) is expected; 1e-14 leaves room.
    const REL: f64 = 1e-14;

    fn close(x: f64, y: f64) -> bool {
        (x - y).abs() <= REL * y.abs()
    }

    #[test]
    fn radii_at_equator_and_pole() {
        // Equator: R_N = b²/a, R_E = a. Pole: R_N = R_E = a²/b.
        assert!(close(meridian_radius(0.0), B_T * B_T / A_T));
        assert!(close(transverse_radius(0.0), A_T));
        assert!(close(meridian_radius(FRAC_PI_2), A_T * A_T / B_T));
        assert!(close(transverse_radius(FRAC_PI_2), A_T * A_T / B_T));
        assert!(close(meridian_radius(-FRAC_PI_2), A_T * A_T / B_T));
        // Published values (m): 6 335 439.327, 6 399 593.626.
        assert!((meridian_radius(0.0) - 6_335_439.327).abs() < 1e-3);
        assert!((transverse_radius(FRAC_PI_2) - 6_399_593.626).abs() < 1e-3);
    }

    #[test]
    fn radii_pair_matches_individual_functions() {
        for lat in [-1.3, -0.4, 0.0, 0.899_016_741_506, 1.5] {
            let (rn, re) = radii(lat);
            assert!(close(rn, meridian_radius(lat)));
            assert!(close(re, transverse_radius(lat)));
        }
    }

    #[test]
    fn radii_from_parametric_form() {
        // Independent route: the ellipse x = a cos β, z = b sin β has curvature
        // radius (a² sin²β + b² cos²β)^{3/2}/(a b) (meridian), and the normal
        // from the point to the polar axis has length x / cos L (transverse).
        for lat in [0.1_f64, 0.5, 0.899_016_741_506, 1.2, -0.7] {
            let beta = (B_T / A_T * lat.tan()).atan();
            let (sb, cb) = beta.sin_cos();
            let rn = (A_T * A_T * sb * sb + B_T * B_T * cb * cb).powf(1.5) / (A_T * B_T);
            let re = A_T * cb / lat.cos();
            // tan/atan/powf chain: allow 1e-13 relative.
            assert!((meridian_radius(lat) - rn).abs() < 1e-13 * rn);
            assert!((transverse_radius(lat) - re).abs() < 1e-13 * re);
        }
    }

    #[test]
    fn derivatives_match_central_differences() {
        // Central difference on freshly typed formulas; step 1e-4 rad gives
        // truncation ≈ h² R'''/6 ≈ 1e-8·4e4/6 ≈ 1e-4 m/rad and round-off
        // ≈ 1e-9/1e-4 = 1e-5 m/rad; compare to 1e-3 m/rad (values are ~1e5).
        let e2 = 1.0 - (B_T / A_T).powi(2);
        let rn = |l: f64| A_T * (1.0 - e2) / (1.0 - e2 * l.sin().powi(2)).powf(1.5);
        let re = |l: f64| A_T / (1.0 - e2 * l.sin().powi(2)).sqrt();
        let h = 1e-4;
        for lat in [-1.2_f64, -0.3, 0.0, 0.6, 0.899_016_741_506, 1.4] {
            let d_rn = (rn(lat + h) - rn(lat - h)) / (2.0 * h);
            let d_re = (re(lat + h) - re(lat - h)) / (2.0 * h);
            assert!((meridian_radius_derivative(lat) - d_rn).abs() < 1e-3);
            assert!((transverse_radius_derivative(lat) - d_re).abs() < 1e-3);
        }
        assert_eq!(meridian_radius_derivative(0.0), 0.0);
    }

    #[test]
    fn geocentric_radius_matches_ellipse_formula() {
        // r² = ((a² cos L)² + (b² sin L)²) / ((a cos L)² + (b sin L)²)
        for lat in [0.0_f64, 0.3, 0.899_016_741_506, 1.2, FRAC_PI_2, -0.9] {
            let (s, c) = lat.sin_cos();
            let r = (((A_T * A_T * c).powi(2) + (B_T * B_T * s).powi(2))
                / ((A_T * c).powi(2) + (B_T * s).powi(2)))
            .sqrt();
            assert!(close(geocentric_radius(lat), r), "{lat}");
        }
        assert!(close(geocentric_radius(0.0), A_T));
        assert!(close(geocentric_radius(FRAC_PI_2), B_T));
    }
}
