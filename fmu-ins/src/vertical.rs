//! The vertical channel. Free inertial height diverges with time constant √(R/2g) (about
//! 9.5 min), since a height error changes the gravity the INS removes. A third-order
//! baro-inertial loop (Widnall & Sinha 1980; Titterton & Weston §15.2) damps it with the
//! error `e = h_INS − h_baro`:
//! `ḣ = −v_D − k1 e`, `v̇_D = a_D + k2 e + â`, `â̇ = k3 e`,
//! with gains placing all three poles at −1/τ: `k1 = 3/τ`, `k2 = 3/τ² + 2g/R` (the last
//! term cancels the gravity feedback), `k3 = 1/τ³`.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Gains {
    pub k1: f64,
    pub k2: f64,
    pub k3: f64,
}

impl Gains {
    pub fn new(tau: f64, g: f64, r: f64) -> Gains {
        Gains {
            k1: 3.0 / tau,
            k2: 3.0 / (tau * tau) + 2.0 * g / r,
            k3: 1.0 / (tau * tau * tau),
        }
    }
}

/// The loop's state: its estimate of the vertical acceleration error.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BaroLoop {
    pub gains: Gains,
    pub a_hat: f64,
}

impl BaroLoop {
    /// Corrections to height and down velocity over `dt` for the error `e` (m).
    pub fn correct(&mut self, e: f64, dt: f64) -> (f64, f64) {
        let dh = -self.gains.k1 * e * dt;
        let dv_down = (self.gains.k2 * e + self.a_hat) * dt;
        self.a_hat += self.gains.k3 * e * dt;
        (dh, dv_down)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed loop of e''' + k1 e'' + (k2 − 2g/R) e' + k3 e = 0 has a triple pole at −1/τ.
    #[test]
    fn the_gains_place_a_triple_pole() {
        let (tau, g, r) = (100.0, 9.8, 6.37e6);
        let k = Gains::new(tau, g, r);
        let s = -1.0 / tau;
        let p = |s: f64| s * s * s + k.k1 * s * s + (k.k2 - 2.0 * g / r) * s + k.k3;
        let dp = |s: f64| 3.0 * s * s + 2.0 * k.k1 * s + (k.k2 - 2.0 * g / r);
        assert!(p(s).abs() < 1e-18 && dp(s).abs() < 1e-15);
    }
}
