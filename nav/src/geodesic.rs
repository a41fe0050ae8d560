//! Geodesics on the WGS-84 ellipsoid by Vincenty's formulae (Vincenty 1975, "Direct and inverse
//! solutions of geodesics on the ellipsoid with application of nested equations", Survey
//! Review 23(176)): accurate to about 0.1 mm for any pair of points that are not nearly
//! antipodal, where the inverse iteration is refused rather than left to wander.

use crate::wgs84::{A, B, F};

/// Vincenty's `A(u²)` and `B(u²)` (his eqs. 3, 4).
fn series(cos2_alpha: f64) -> (f64, f64) {
    let u2 = cos2_alpha * (A * A - B * B) / (B * B);
    let a = 1.0 + u2 / 16384.0 * (4096.0 + u2 * (-768.0 + u2 * (320.0 - 175.0 * u2)));
    let b = u2 / 1024.0 * (256.0 + u2 * (-128.0 + u2 * (74.0 - 47.0 * u2)));
    (a, b)
}

/// Vincenty's `Δσ` (his eq. 6).
fn delta_sigma(b: f64, sin_s: f64, cos_s: f64, cos_2sm: f64) -> f64 {
    b * sin_s
        * (cos_2sm
            + b / 4.0
                * (cos_s * (-1.0 + 2.0 * cos_2sm * cos_2sm)
                    - b / 6.0
                        * cos_2sm
                        * (-3.0 + 4.0 * sin_s * sin_s)
                        * (-3.0 + 4.0 * cos_2sm * cos_2sm)))
}

/// Reduced latitude `U` as (sin U, cos U), finite at the poles.
fn reduced(lat: f64) -> (f64, f64) {
    let u = ((1.0 - F) * lat.sin()).atan2(lat.cos());
    u.sin_cos()
}

/// The point `s` metres along the geodesic leaving (`lat1`, `lon1`) at azimuth `azi1`
/// (clockwise from north), and the forward azimuth there: `(lat2, lon2, azi2)`, rad.
/// Vincenty's direct solution (his eqs. 1–9); longitude not wrapped.
pub fn direct(lat1: f64, lon1: f64, azi1: f64, s: f64) -> (f64, f64, f64) {
    let (sin_u1, cos_u1) = reduced(lat1);
    let (sin_a1, cos_a1) = azi1.sin_cos();
    let sigma1 = sin_u1.atan2(cos_u1 * cos_a1);
    let sin_alpha = cos_u1 * sin_a1;
    let cos2_alpha = 1.0 - sin_alpha * sin_alpha;
    let (a, b) = series(cos2_alpha);
    let sigma0 = s / (B * a);
    let mut sigma = sigma0;
    let (mut sin_s, mut cos_s, mut cos_2sm);
    let mut iterations = 0;
    loop {
        cos_2sm = (2.0 * sigma1 + sigma).cos();
        (sin_s, cos_s) = sigma.sin_cos();
        let next = sigma0 + delta_sigma(b, sin_s, cos_s, cos_2sm);
        iterations += 1;
        if (next - sigma).abs() < 1e-15 || iterations > 50 {
            sigma = next;
            break;
        }
        sigma = next;
    }
    (sin_s, cos_s) = sigma.sin_cos();
    cos_2sm = (2.0 * sigma1 + sigma).cos();
    let tmp = sin_u1 * sin_s - cos_u1 * cos_s * cos_a1;
    let lat2 = (sin_u1 * cos_s + cos_u1 * sin_s * cos_a1)
        .atan2((1.0 - F) * (sin_alpha * sin_alpha + tmp * tmp).sqrt());
    let lambda = (sin_s * sin_a1).atan2(cos_u1 * cos_s - sin_u1 * sin_s * cos_a1);
    let c = F / 16.0 * cos2_alpha * (4.0 + F * (4.0 - 3.0 * cos2_alpha));
    let l = lambda
        - (1.0 - c)
            * F
            * sin_alpha
            * (sigma + c * sin_s * (cos_2sm + c * cos_s * (-1.0 + 2.0 * cos_2sm * cos_2sm)));
    let azi2 = sin_alpha.atan2(-tmp);
    (lat2, lon1 + l, azi2)
}

/// Length (m) and the azimuths at both ends of the geodesic between two points:
/// `(s12, azi1, azi2)`. Vincenty's inverse solution (his eqs. 10–19); `Err` for nearly
/// antipodal points, where it does not converge.
pub fn inverse(lat1: f64, lon1: f64, lat2: f64, lon2: f64) -> Result<(f64, f64, f64), String> {
    let (sin_u1, cos_u1) = reduced(lat1);
    let (sin_u2, cos_u2) = reduced(lat2);
    let l = crate::ecef::wrap_pi(lon2 - lon1);
    let mut lambda = l;
    for _ in 0..200 {
        let (sin_l, cos_l) = lambda.sin_cos();
        let sin_s =
            ((cos_u2 * sin_l).powi(2) + (cos_u1 * sin_u2 - sin_u1 * cos_u2 * cos_l).powi(2)).sqrt();
        if sin_s == 0.0 {
            return Ok((0.0, 0.0, 0.0));
        }
        let cos_s = sin_u1 * sin_u2 + cos_u1 * cos_u2 * cos_l;
        let sigma = sin_s.atan2(cos_s);
        let sin_alpha = cos_u1 * cos_u2 * sin_l / sin_s;
        let cos2_alpha = 1.0 - sin_alpha * sin_alpha;
        let cos_2sm = if cos2_alpha == 0.0 {
            0.0
        } else {
            cos_s - 2.0 * sin_u1 * sin_u2 / cos2_alpha
        };
        let c = F / 16.0 * cos2_alpha * (4.0 + F * (4.0 - 3.0 * cos2_alpha));
        let next = l
            + (1.0 - c)
                * F
                * sin_alpha
                * (sigma + c * sin_s * (cos_2sm + c * cos_s * (-1.0 + 2.0 * cos_2sm * cos_2sm)));
        let converged = (next - lambda).abs() < 1e-14;
        lambda = next;
        if converged {
            let (a, b) = series(cos2_alpha);
            let s = B * a * (sigma - delta_sigma(b, sin_s, cos_s, cos_2sm));
            let (sin_l, cos_l) = lambda.sin_cos();
            let azi1 = (cos_u2 * sin_l).atan2(cos_u1 * sin_u2 - sin_u1 * cos_u2 * cos_l);
            let azi2 = (cos_u1 * sin_l).atan2(-sin_u1 * cos_u2 + cos_u1 * sin_u2 * cos_l);
            return Ok((s, azi1, azi2));
        }
        if lambda.abs() > std::f64::consts::PI {
            break;
        }
    }
    Err("the points are nearly antipodal: the geodesic between them is not unique".into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wgs84::E2;

    /// Length of the meridian arc from the equator to `lat` by Simpson's rule on R_N,
    /// an independent check of the meridional case.
    fn meridian_arc(lat: f64) -> f64 {
        let n = 20_000;
        let h = lat / n as f64;
        let r_n = |p: f64| A * (1.0 - E2) / (1.0 - E2 * p.sin().powi(2)).powf(1.5);
        let mut s = r_n(0.0) + r_n(lat);
        for i in 1..n {
            s += if i % 2 == 1 { 4.0 } else { 2.0 } * r_n(i as f64 * h);
        }
        s * h / 3.0
    }

    #[test]
    fn meridian_arcs_match_the_integral_of_the_meridian_radius() {
        for lat in [0.3, 0.9, 1.5, std::f64::consts::FRAC_PI_2] {
            let s = meridian_arc(lat);
            let (lat2, lon2, azi2) = direct(0.0, 0.1, 0.0, s);
            assert!((lat2 - lat).abs() * A < 1e-4, "{lat}: {lat2}");
            if lat < 1.5 {
                assert!((lon2 - 0.1).abs() < 1e-15 && azi2.abs() < 1e-15);
            }
            let (s12, azi1, _) = inverse(0.0, 0.1, lat, 0.1).unwrap();
            assert!(
                (s12 - s).abs() < 1e-4 && azi1.abs() < 1e-12,
                "{lat}: {s12} vs {s}"
            );
        }
    }

    #[test]
    fn equatorial_arcs_are_circular() {
        let (s, azi1, azi2) = inverse(0.0, 0.0, 0.0, 0.5).unwrap();
        assert!((s - A * 0.5).abs() < 1e-6);
        assert!((azi1 - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((azi2 - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn direct_and_inverse_agree_both_ways() {
        // London to Amsterdam (seed Table 1)
        let (lat1, lon1, lat2, lon2) = (
            0.899016741506,
            -0.0020610942203,
            0.914167787662,
            0.0854699952,
        );
        let (s, azi1, azi2) = inverse(lat1, lon1, lat2, lon2).unwrap();
        assert!((350e3..370e3).contains(&s), "{s}");
        let (la, lo, az) = direct(lat1, lon1, azi1, s);
        assert!((la - lat2).abs() * A < 1e-4 && (lo - lon2).abs() * A < 1e-4);
        assert!((az - azi2).abs() < 1e-10);
    }

    #[test]
    fn a_geodesic_over_the_pole_stays_finite() {
        let (lat, lon, azi) = direct(1.4, 0.0, 0.0, 2.0 * (std::f64::consts::FRAC_PI_2 - 1.4) * A);
        assert!(lat.is_finite() && lon.is_finite() && azi.is_finite());
        assert!((lat - 1.4).abs() < 2e-3, "{lat}");
        assert!(
            (crate::ecef::wrap_pi(lon) - std::f64::consts::PI).abs() < 1e-9,
            "{lon}"
        );
    }

    #[test]
    fn antipodal_points_are_refused() {
        assert!(inverse(0.0, 0.0, 0.0, std::f64::consts::PI).is_err());
    }
}
