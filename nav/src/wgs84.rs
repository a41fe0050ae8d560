//! WGS-84 defining and derived constants (NIMA TR8350.2, 3rd ed., tables 3.1,
//! 3.3 and 3.4), and the seed report's own constants in [`seed`].
//!
//! All values are SI (metres, seconds, radians).

/// Semi-major axis (equatorial radius) `a`, m. TR8350.2 table 3.1; seed eq. (3) `R_E`.
pub const A: f64 = 6_378_137.0;

/// Flattening `f = 1/298.257223563`. TR8350.2 table 3.1.
///
/// The seed report rounds this to 1/298.5 (text below eq. 3); the exact WGS-84
/// value is used everywhere in this crate.
pub const F: f64 = 1.0 / 298.257_223_563;

/// Semi-minor (polar) axis `b = a (1 − f)`, m (6 356 752.314 245 m).
/// Seed eq. (3) `R_p = R_E (1 − f)`; TR8350.2 table 3.3.
pub const B: f64 = A * (1.0 - F);

/// First eccentricity squared `e² = f (2 − f)` (6.694 379 990 14e-3).
/// Seed eq. (4); equivalently `e² = 1 − b²/a²` (Groves §2.4).
pub const E2: f64 = F * (2.0 - F);

/// First eccentricity `e = √(f (2 − f))` (≈ 0.081 819 190 842 62, seed eq. 4).
///
/// A literal because `f64::sqrt` is not `const`; the unit test checks it
/// equals `E2.sqrt()` to the last bit or two.
pub const E: f64 = 0.081_819_190_842_621_5;

/// Earth rotation rate `ω_ie`, rad/s. TR8350.2 table 3.1; seed eq. (7).
///
/// The seed's eq. (7) prints "7.921158 rads/day": a transposed-digit typo for
/// 7.292115e-5 rad/s (one sidereal turn per day is ≈ 6.30 rad/day).
pub const OMEGA_IE: f64 = 7.292_115e-5;

/// Earth's gravitational constant `GM` (including the atmosphere), m³/s².
/// TR8350.2 table 3.1.
pub const GM: f64 = 3.986_004_418e14;

/// Normal gravity at the equator `γ_e` (Somigliana), m/s². TR8350.2 table 3.4.
pub const GAMMA_E: f64 = 9.780_325_335_9;

/// Normal gravity at the poles `γ_p` (Somigliana), m/s². TR8350.2 table 3.4.
pub const GAMMA_P: f64 = 9.832_184_937_8;

/// Somigliana's constant `k = (b γ_p)/(a γ_e) − 1` (≈ 1.931 852 652 41e-3).
/// TR8350.2 eq. 4-2 / table 3.4; Groves eq. 2.134.
pub const K_SOMIGLIANA: f64 = (B * GAMMA_P) / (A * GAMMA_E) - 1.0;

/// Geodetic parameter `m = ω_ie² a² b / GM` (≈ 3.449 786 506 84e-3).
/// TR8350.2 table 3.3; used in Groves eq. 2.139.
pub const M: f64 = OMEGA_IE * OMEGA_IE * A * A * B / GM;

/// The seed report's own gravity constants, kept so that users can compare
/// against the paper (select them with [`crate::gravity::GravityModel::Seed`]).
pub mod seed {
    /// `g0` of seed eq. (2), m/s² (the rounded equatorial gravity, Allaby 2008).
    pub const G0: f64 = 9.78;

    /// `α` of seed eq. (2) (coefficient of `sin² λ`).
    pub const ALPHA: f64 = 0.005_302_4;

    /// `β` of seed eq. (2) (coefficient of `sin²(2λ)`, see below).
    ///
    /// Seed eq. (2) is printed as `g0 (1 + α sin²λ + β sin²λ)`. That is a typo:
    /// the coefficients 0.0053024 and −0.0000058 are those of the standard
    /// international gravity formula `g0 (1 + α sin²λ + β sin²(2λ))`, and the
    /// crate implements that standard `sin²(2λ)` form.
    pub const BETA: f64 = -0.000_005_8;

    /// Earth radius `r` used in the inverse-square height law of seed eq. (1),
    /// m.
    ///
    /// The seed leaves `r` unspecified ("the surface of the earth with radius
    /// r"); its only earth radius is `R_E ≈ 6378 km` (text under eq. 2), so
    /// the WGS-84 equatorial radius `a` is used: a constant, latitude
    /// independent, as in the paper's Simulink model. (The Groves geocentric
    /// radius, [`crate::radii::geocentric_radius`], would change the 10 km
    /// free-air term by only ≈ 0.2 %.)
    pub const R: f64 = super::A;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_constants_match_tr8350_2_tables() {
        // TR8350.2 tables 3.3/3.4 print these to 9–12 significant digits, so
        // compare at the last printed digit.
        assert!((B - 6_356_752.314_2).abs() < 1e-4, "b = {B}");
        assert!((E2 - 6.694_379_990_14e-3).abs() < 1e-14, "e2 = {E2}");
        // k is computed from γ_e, γ_p as printed (11 significant digits,
        // relative rounding ≤ 5e-12), so it matches the table's k only to
        // ≈ 1e-11 (observed 6e-12; effect on g ≤ 6e-11 m/s²).
        assert!((K_SOMIGLIANA - 1.931_852_652_41e-3).abs() < 1e-11);
        assert!((M - 3.449_786_506_84e-3).abs() < 1e-14, "m = {M}");
        // E is a literal; it must be √E2 to within 2 ulp.
        assert!((E - E2.sqrt()).abs() <= 2.0 * f64::EPSILON * E);
    }

    #[test]
    fn seed_radius_is_equatorial_radius() {
        assert_eq!(seed::R, 6_378_137.0);
    }
}
