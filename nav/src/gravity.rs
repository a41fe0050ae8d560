//! Gravity models, resolved in the local NED frame (down positive).
//!
//! **Gravity vs. gravitation.** *Gravitation* `γ` is the mass attraction of
//! the earth alone. *Gravity* `g` is what a plumb bob (or an accelerometer at
//! rest on the earth) feels: gravitation plus the centrifugal acceleration of
//! the rotating earth, `g = γ − ω_ie × (ω_ie × r)` (Groves §2.4). Normal
//! gravity models — Somigliana, the seed's eq. (2) — give *gravity*. An
//! earth-frame or local-navigation-frame mechanization (Groves §5.4, seed
//! eq. 18 after absorbing its centrifugal term) uses gravity; an inertial-frame
//! mechanization needs gravitation, [`gravitation_n`].
//!
//! Two models are selectable so users can compare with the seed report:
//! [`GravityModel::Wgs84`] (default) and [`GravityModel::Seed`].

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

use crate::radii::transverse_radius;
use crate::wgs84::{self, A, E2, F, GAMMA_E, K_SOMIGLIANA, M, OMEGA_IE};

/// Coefficient of the north component of normal gravity off the ellipsoid,
/// m/s² per metre of height (Groves eq. 2.140: `g_N ≈ −8.08e-9 h sin 2L`).
pub const NORTH_GRAVITY_COEFF: f64 = 8.08e-9;

/// Which gravity model to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GravityModel {
    /// WGS-84 normal gravity: Somigliana at the surface (Groves 2.134), the
    /// second-order height law (Groves 2.139) and the north component
    /// (Groves 2.140). The default.
    #[default]
    Wgs84,
    /// The seed report's model: international gravity formula, seed eq. (2)
    /// (with the `sin²(2λ)` correction, see [`wgs84::seed::BETA`]), and the
    /// inverse-square height law of seed eq. (1) with `r = a`. Down component
    /// only.
    Seed,
}

impl GravityModel {
    /// All models, in the order of [`GravityModel::name`]s listed in errors.
    pub const ALL: [GravityModel; 2] = [GravityModel::Wgs84, GravityModel::Seed];

    /// The model's name as accepted by [`FromStr`]: `"wgs84"` or `"seed"`.
    pub fn name(self) -> &'static str {
        match self {
            GravityModel::Wgs84 => "wgs84",
            GravityModel::Seed => "seed",
        }
    }
}

impl fmt::Display for GravityModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Error from parsing an unknown gravity-model name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseGravityModelError {
    /// The rejected input.
    pub input: String,
}

impl fmt::Display for ParseGravityModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "unknown gravity model {:?}; valid names: ", self.input)?;
        for (i, m) in GravityModel::ALL.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            f.write_str(m.name())?;
        }
        Ok(())
    }
}

impl std::error::Error for ParseGravityModelError {}

impl FromStr for GravityModel {
    type Err = ParseGravityModelError;

    /// Parses `"wgs84"` or `"seed"` (ASCII case-insensitive, surrounding
    /// whitespace ignored).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t = s.trim();
        GravityModel::ALL
            .into_iter()
            .find(|m| m.name().eq_ignore_ascii_case(t))
            .ok_or_else(|| ParseGravityModelError {
                input: s.to_string(),
            })
    }
}

/// Somigliana normal gravity on the ellipsoid surface,
/// `γ_0(L) = γ_e (1 + k sin²L) / √(1 − e² sin²L)`, m/s².
///
/// Groves eq. 2.134; TR8350.2 eq. 4-1.
pub fn somigliana(lat: f64) -> f64 {
    let s2 = lat.sin().powi(2);
    somigliana_from(s2, 1.0 / (1.0 - E2 * s2).sqrt())
}

/// [`somigliana`] from `sin²L` and `1/√(1 − e² sin²L)`.
fn somigliana_from(s2: f64, inv_w: f64) -> f64 {
    GAMMA_E * (1.0 + K_SOMIGLIANA * s2) * inv_w
}

/// Seed surface gravity, seed eq. (2) in its standard form
/// `g(0) = g0 (1 + α sin²L + β sin²(2L))`, m/s².
///
/// The seed prints `β sin²λ` for the last term; see [`wgs84::seed::BETA`].
pub fn seed_surface_gravity(lat: f64) -> f64 {
    seed_surface_from(lat.sin().powi(2))
}

/// [`seed_surface_gravity`] from `sin²L`, with `sin²2L = 4 sin²L (1 − sin²L)`.
fn seed_surface_from(s2: f64) -> f64 {
    use wgs84::seed::{ALPHA, BETA, G0};
    G0 * (1.0 + ALPHA * s2 + BETA * 4.0 * s2 * (1.0 - s2))
}

/// Gravity vector in NED at geodetic latitude `lat` (rad) and ellipsoidal
/// height `h` (m), m/s², down positive: `[g_N, 0, g_D]`.
///
/// * [`GravityModel::Wgs84`]:
///   `g_D = γ_0(L) [1 − (2/a)(1 + f + m − 2 f sin²L) h + 3 h²/a²]`
///   (Groves eq. 2.139 on Somigliana's Groves eq. 2.134) and
///   `g_N = −8.08e-9 h sin 2L` (Groves eq. 2.140). Accurate to < 1e-6 m/s²
///   against the exact closed-form normal gravity up to 10 km.
/// * [`GravityModel::Seed`]: `g_D = g(0) / (1 + h/r)²` (seed eq. 1) with
///   `g(0)` from [`seed_surface_gravity`] (seed eq. 2) and `r = a`; `g_N = 0`.
pub fn gravity_n(model: GravityModel, lat: f64, h: f64) -> Vector3<f64> {
    let (s, c) = lat.sin_cos();
    let s2 = s * s;
    let g_d = gravity_down(model, s2, 1.0 / (1.0 - E2 * s2).sqrt(), h);
    let g_n = match model {
        GravityModel::Wgs84 => -NORTH_GRAVITY_COEFF * h * 2.0 * s * c,
        GravityModel::Seed => 0.0,
    };
    Vector3::new(g_n, 0.0, g_d)
}

/// `g_D` of [`gravity_n`] from `sin²L` and `1/√(1 − e² sin²L)`, the factor the radii of
/// curvature share (so a caller that has them pays no second square root).
#[inline]
pub fn gravity_down(model: GravityModel, s2: f64, inv_w: f64, h: f64) -> f64 {
    match model {
        GravityModel::Wgs84 => {
            somigliana_from(s2, inv_w)
                * (1.0 - 2.0 / A * (1.0 + F + M - 2.0 * F * s2) * h + 3.0 / (A * A) * h * h)
        }
        GravityModel::Seed => {
            let q = 1.0 + h * (1.0 / wgs84::seed::R);
            seed_surface_from(s2) / (q * q)
        }
    }
}

/// Magnitude `|g|` of [`gravity_n`], m/s² (Groves eqs. 2.139–2.140 or seed
/// eqs. 1–2).
pub fn gravity_magnitude(model: GravityModel, lat: f64, h: f64) -> f64 {
    gravity_n(model, lat, h).norm()
}

/// Centrifugal acceleration `−ω_ie × (ω_ie × r)` in NED, m/s²:
/// `ω_ie² (R_E + h) cos L · [−sin L, 0, −cos L]`.
///
/// Groves §2.4 (the `−Ω_ie Ω_ie r` term relating gravity and
/// gravitation), resolved in NED with the ECEF position of Groves eq. 2.112
/// (distance from the spin axis `(R_E + h) cos L`).
pub fn centrifugal_n(lat: f64, h: f64) -> Vector3<f64> {
    let (s, c) = lat.sin_cos();
    let rho = (transverse_radius(lat) + h) * c;
    let k = OMEGA_IE * OMEGA_IE * rho;
    Vector3::new(-k * s, 0.0, -k * c)
}

/// Gravitation (mass attraction only) in NED, m/s²:
/// `γ^n = g^n − centrifugal^n` (Groves §2.4), using the chosen gravity
/// model for `g`.
///
/// Note the seed's eq. (18) writes the centrifugal terms
/// (`ω_s² R² sin 2λ / 2`, `ω_s² R² cos² λ`) explicitly next to `g`, i.e. its
/// `g` there is gravitation.
pub fn gravitation_n(model: GravityModel, lat: f64, h: f64) -> Vector3<f64> {
    gravity_n(model, lat, h) - centrifugal_n(lat, h)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

    const LONDON_LAT: f64 = 0.899_016_741_506;

    // WGS-84 defining constants and Somigliana constants, typed fresh
    // (TR8350.2 tables 3.1 and 3.4) so expected values are independent.
    const A_T: f64 = 6_378_137.0;
    const F_T: f64 = 1.0 / 298.257_223_563;
    const GM_T: f64 = 3.986_004_418e14;
    const W_T: f64 = 7.292_115e-5;
    const GE_T: f64 = 9.780_325_335_9;
    const GP_T: f64 = 9.832_184_937_8;

    /// Closed-form Somigliana + Groves 2.139 typed fresh.
    fn expected_wgs84_down(lat: f64, h: f64) -> f64 {
        let b = A_T * (1.0 - F_T);
        let e2 = F_T * (2.0 - F_T);
        let k = b * GP_T / (A_T * GE_T) - 1.0;
        let m = W_T * W_T * A_T * A_T * b / GM_T;
        let s2 = lat.sin() * lat.sin();
        let g0 = GE_T * (1.0 + k * s2) / (1.0 - e2 * s2).sqrt();
        g0 * (1.0 - 2.0 * h / A_T * (1.0 + F_T + m - 2.0 * F_T * s2) + 3.0 * h * h / (A_T * A_T))
    }

    /// Exact closed-form normal gravity magnitude of the WGS-84 level
    /// ellipsoid at geodetic (lat, h ≥ 0), in ellipsoidal-harmonic
    /// coordinates (Hofmann-Wellenhof & Moritz 2006 §2.7–2.8, with the
    /// closed-form coordinate transformation of Li & Götze 2001). This uses
    /// only GM, ω, a, f: a fully independent check of the Somigliana
    /// constants and the height series.
    fn exact_normal_gravity(lat: f64, h: f64) -> f64 {
        let b = A_T * (1.0 - F_T);
        let big_e2 = A_T * A_T - b * b;
        let big_e = big_e2.sqrt();
        let (sl, cl) = lat.sin_cos();
        let beta = (b * sl).atan2(A_T * cl);
        let zp2 = (b * beta.sin() + h * sl).powi(2);
        let rp2 = (A_T * beta.cos() + h * cl).powi(2);
        let d = (rp2 - zp2) / big_e2;
        let r = (rp2 + zp2) / big_e2;
        let cb2 = 0.5 + r / 2.0 - (0.25 + r * r / 4.0 - d / 2.0).sqrt();
        let u = (rp2 + zp2 - big_e2 * cb2).sqrt();
        let sb2 = 1.0 - cb2;
        let q0 = 0.5 * ((1.0 + 3.0 * (b / big_e).powi(2)) * big_e.atan2(b) - 3.0 * b / big_e);
        let qp = 3.0 * (1.0 + (u / big_e).powi(2)) * (1.0 - u / big_e * big_e.atan2(u)) - 1.0;
        let aux = big_e * qp / q0;
        let w = ((u * u + big_e2 * sb2) / (u * u + big_e2)).sqrt();
        (GM_T / (u * u + big_e2)
            + (0.5 * sb2 - 1.0 / 6.0) * A_T * A_T * aux * W_T * W_T / (u * u + big_e2)
            - cb2 * u * W_T * W_T)
            / w
    }

    #[test]
    fn london_10km_wgs84() {
        let g = gravity_n(GravityModel::Wgs84, LONDON_LAT, 10_000.0);
        let mag = gravity_magnitude(GravityModel::Wgs84, LONDON_LAT, 10_000.0);
        // Same formula typed independently: only rounding differs (≈1e-15).
        assert!((g.z - expected_wgs84_down(LONDON_LAT, 10_000.0)).abs() < 1e-12);
        // Brief's reference value, given to 5 significant digits.
        assert!((mag - 9.7813).abs() < 1e-4, "|g| = {mag}");
        // Exact normal gravity: Groves 2.139 drops O(f h²/a²) terms
        // (≈ f·3h²/a²·g ≈ 2.4e-7 m/s² at 10 km); observed 3.6e-7. Allow 1e-6.
        let exact = exact_normal_gravity(LONDON_LAT, 10_000.0);
        assert!((mag - exact).abs() < 1e-6, "{mag} vs exact {exact}");
    }

    #[test]
    fn surface_values_at_equator_and_poles() {
        // At h = 0 the Somigliana formula reproduces γ_e and γ_p exactly
        // (up to a few ulp of 9.8 ≈ 2e-15); 1e-10 per the brief.
        let m = GravityModel::Wgs84;
        assert!((gravity_n(m, 0.0, 0.0).z - GE_T).abs() < 1e-10);
        assert!((gravity_n(m, FRAC_PI_2, 0.0).z - GP_T).abs() < 1e-10);
        assert!((gravity_n(m, -FRAC_PI_2, 0.0).z - GP_T).abs() < 1e-10);
        assert_eq!(gravity_n(m, 0.3, 0.0).x, 0.0);
        // γ_e, γ_p are printed to 10 digits in TR8350.2, so the exact
        // level-ellipsoid gravity agrees only to ≈1e-10.
        assert!((exact_normal_gravity(0.0, 0.0) - GE_T).abs() < 2e-10);
        assert!((exact_normal_gravity(FRAC_PI_2, 0.0) - GP_T).abs() < 2e-10);
    }

    #[test]
    fn wgs84_height_law_against_exact_normal_gravity() {
        // Truncation of Groves 2.139 grows like h²: < 1e-6 m/s² up to 10 km
        // at all latitudes (observed max ≈ 7e-7 near the equator).
        for lat in [0.0_f64, 0.3, 0.7, LONDON_LAT, 1.2, 1.5] {
            for h in [0.0, 1_000.0, 5_000.0, 10_000.0] {
                let g = gravity_magnitude(GravityModel::Wgs84, lat, h);
                let ex = exact_normal_gravity(lat, h);
                assert!((g - ex).abs() < 1e-6, "lat {lat} h {h}: {g} vs {ex}");
            }
        }
    }

    #[test]
    fn seed_model_london_10km_by_hand() {
        // g(0) = 9.78 (1 + 0.0053024 sin²L − 0.0000058 sin²2L),
        // g = g(0) / (1 + h/6378137)².
        let s = LONDON_LAT.sin();
        let s2l = (2.0 * LONDON_LAT).sin();
        let g0 = 9.78 * (1.0 + 0.005_302_4 * s * s - 0.000_005_8 * s2l * s2l);
        let expected = g0 / (1.0 + 10_000.0 / 6_378_137.0_f64).powi(2);
        let g = gravity_n(GravityModel::Seed, LONDON_LAT, 10_000.0);
        // Identical arithmetic up to ordering: a few ulp.
        assert!((g.z - expected).abs() < 1e-13, "{} vs {expected}", g.z);
        assert_eq!((g.x, g.y), (0.0, 0.0));
        // ≈ 9.781022 m/s²: within 3e-4 of the WGS-84 value, as it should be.
        assert!((g.z - 9.781_022).abs() < 1e-6);
        let w = gravity_magnitude(GravityModel::Wgs84, LONDON_LAT, 10_000.0);
        assert!((g.z - w).abs() < 3e-4);
    }

    #[test]
    fn north_component_sign_and_magnitude() {
        let m = GravityModel::Wgs84;
        // Groves 2.140 at 45°, 10 km: exactly −8.08e-5 m/s².
        let gn = gravity_n(m, FRAC_PI_4, 10_000.0).x;
        assert!((gn - -8.08e-5).abs() < 1e-15, "{gn}");
        // Negative (toward the equator) in the north, positive in the south,
        // zero at the equator, pole and surface.
        assert!(gravity_n(m, 0.5, 5_000.0).x < 0.0);
        assert!(gravity_n(m, -0.5, 5_000.0).x > 0.0);
        assert_eq!(gravity_n(m, 0.0, 5_000.0).x, 0.0);
        assert!(gravity_n(m, FRAC_PI_2, 5_000.0).x.abs() < 1e-20);
        assert_eq!(gravity_n(m, 0.5, 0.0).x, 0.0);
    }

    #[test]
    fn north_component_matches_j2_field() {
        // Independent physics: gravitation of a J2 earth plus
        // centrifugal, in ECEF, projected on north (Groves §2.4). The change of the north
        // component between h = 0 and h = 10 km must match Groves 2.140.
        // 2.140 is first order in f, and J2 alone omits J4: agreement is at
        // the ~2 % level (observed ≤ 1.7 %), so allow 3 %.
        const J2: f64 = 1.082_629_821_313e-3; // −√5 C̄20, TR8350.2 table 3.1
        let e2 = F_T * (2.0 - F_T);
        let g_north_j2 = |lat: f64, h: f64| {
            let lon = 0.3_f64;
            let (sl, cl) = lat.sin_cos();
            let n = A_T / (1.0 - e2 * sl * sl).sqrt();
            let r = [
                (n + h) * cl * lon.cos(),
                (n + h) * cl * lon.sin(),
                (n * (1.0 - e2) + h) * sl,
            ];
            let rr = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
            let zr2 = (r[2] / rr).powi(2);
            let c = -GM_T / rr.powi(3);
            let j = 1.5 * J2 * A_T * A_T / (rr * rr);
            let g = [
                c * (r[0] + j * (1.0 - 5.0 * zr2) * r[0]) + W_T * W_T * r[0],
                c * (r[1] + j * (1.0 - 5.0 * zr2) * r[1]) + W_T * W_T * r[1],
                c * (r[2] + j * (3.0 - 5.0 * zr2) * r[2]),
            ];
            -sl * lon.cos() * g[0] - sl * lon.sin() * g[1] + cl * g[2]
        };
        for lat in [0.2_f64, FRAC_PI_4, LONDON_LAT, 1.3, -0.6] {
            let dj2 = g_north_j2(lat, 10_000.0) - g_north_j2(lat, 0.0);
            let gn = gravity_n(GravityModel::Wgs84, lat, 10_000.0).x;
            assert!(
                (dj2 - gn).abs() < 0.03 * gn.abs(),
                "lat {lat}: {dj2} vs {gn}"
            );
        }
    }

    #[test]
    fn gravitation_plus_centrifugal_is_gravity() {
        let m = GravityModel::Wgs84;
        // Equator, surface: centrifugal is straight up, ω² a ≈ 0.0339 m/s².
        let c = centrifugal_n(0.0, 0.0);
        assert!((c.z - -(W_T * W_T * A_T)).abs() < 1e-15);
        assert_eq!(c.x, 0.0);
        // Pole: no centrifugal acceleration (cos(π/2) ≈ 6e-17 in f64 leaves
        // ω² · 4e-10 m ≈ 2e-18 m/s²).
        assert!(centrifugal_n(FRAC_PI_2, 0.0).norm() < 1e-17);
        // 45°: equal north and down parts, both negative (pointing up/south).
        let c45 = centrifugal_n(FRAC_PI_4, 0.0);
        assert!((c45.x - c45.z).abs() < 1e-16 && c45.x < 0.0);
        let g = gravity_n(m, 0.7, 3_000.0);
        let gam = gravitation_n(m, 0.7, 3_000.0);
        assert!((gam + centrifugal_n(0.7, 3_000.0) - g).norm() < 1e-15);
        // Gravitation is stronger than gravity (centrifugal opposes it).
        assert!(gam.z > g.z);
    }

    #[test]
    fn model_names_parse_and_display() {
        assert_eq!("wgs84".parse::<GravityModel>(), Ok(GravityModel::Wgs84));
        assert_eq!(" Seed ".parse::<GravityModel>(), Ok(GravityModel::Seed));
        assert_eq!(GravityModel::default(), GravityModel::Wgs84);
        for m in GravityModel::ALL {
            assert_eq!(m.to_string().parse::<GravityModel>(), Ok(m));
        }
        let err = "egm96".parse::<GravityModel>().unwrap_err();
        let msg = err.to_string();
        assert!(msg.contains("egm96") && msg.contains("wgs84") && msg.contains("seed"));
        assert_eq!(
            msg,
            "unknown gravity model \"egm96\"; valid names: wgs84, seed"
        );
    }
}
