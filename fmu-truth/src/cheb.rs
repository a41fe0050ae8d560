//! Chebyshev series on one segment of time: fitting at the Chebyshev–Gauss–Lobatto points,
//! evaluation (Clenshaw), differentiation and integration (Trefethen, "Approximation Theory and
//! Approximation Practice", ch. 3 and 19; Mason & Handscomb §2.4).
//!
//! The truth flight is smooth within a segment, so a series of modest degree represents it to
//! rounding error, and derivatives and integrals taken from the series are exact to the same
//! level: the IMU signals are *the* derivatives of the trajectory the FMU reports.

use serde::{Deserialize, Serialize};

/// Interpolation degree: `N + 1` points per segment.
pub const N: usize = 16;
/// Coefficients kept per series: one more than the degree, for integrals.
pub const LEN: usize = N + 2;

/// The Lobatto points `τ_j = cos(π j / N)`, from +1 down to −1.
pub fn nodes() -> [f64; N + 1] {
    std::array::from_fn(|j| (std::f64::consts::PI * j as f64 / N as f64).cos())
}

/// Precomputed `cos(π j k / N)`, the discrete cosine transform of type I.
pub struct Fitter {
    cos: [[f64; N + 1]; N + 1],
}

impl Default for Fitter {
    fn default() -> Self {
        Fitter {
            cos: std::array::from_fn(|k| {
                std::array::from_fn(|j| (std::f64::consts::PI * (j * k) as f64 / N as f64).cos())
            }),
        }
    }
}

impl Fitter {
    /// The interpolating series through values at [`nodes`]:
    /// `c_k = (2/N) Σ''_j f_j cos(π j k / N)`, with the end terms (and `c_0`, `c_N`) halved.
    pub fn fit(&self, values: &[f64; N + 1]) -> Series {
        let mut c = [0.0; LEN];
        for (k, ck) in c.iter_mut().take(N + 1).enumerate() {
            let mut s = 0.0;
            for (j, v) in values.iter().enumerate() {
                let w = if j == 0 || j == N { 0.5 } else { 1.0 };
                s += w * v * self.cos[k][j];
            }
            let w = if k == 0 || k == N { 0.5 } else { 1.0 };
            *ck = w * 2.0 / N as f64 * s;
        }
        Series(c)
    }
}

/// Coefficients of `Σ c_k T_k(τ)`, τ ∈ [−1, 1].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Series(pub [f64; LEN]);

impl Series {
    /// Clenshaw's recurrence.
    pub fn eval(&self, tau: f64) -> f64 {
        let c = &self.0;
        let (mut b1, mut b2) = (0.0, 0.0);
        let two_tau = 2.0 * tau;
        for &ck in c[1..].iter().rev() {
            let b0 = ck + two_tau * b1 - b2;
            b2 = b1;
            b1 = b0;
        }
        c[0] + tau * b1 - b2
    }

    /// d/dτ: `c'_{k−1} = c'_{k+1} + 2k c_k`, with `c'_0` halved.
    pub fn derivative(&self) -> Series {
        let c = &self.0;
        let mut d = [0.0; LEN + 2];
        for k in (1..LEN).rev() {
            d[k - 1] = d[k + 1] + 2.0 * k as f64 * c[k];
        }
        d[0] *= 0.5;
        Series(std::array::from_fn(|k| d[k]))
    }

    /// ∫ from −1 to τ: `C_k = (c_{k−1} − c_{k+1}) / 2k`, constant so that the value at −1 is 0.
    /// The degree grows by one, which `LEN` leaves room for.
    pub fn integral(&self) -> Series {
        let c = &self.0;
        let at = |k: usize| if k < LEN { c[k] } else { 0.0 };
        let mut i = [0.0; LEN];
        for (k, ik) in i.iter_mut().enumerate().skip(1) {
            let prev = if k == 1 { 2.0 * at(0) } else { at(k - 1) };
            *ik = (prev - at(k + 1)) / (2.0 * k as f64);
        }
        // T_k(−1) = (−1)^k
        let at_minus_one: f64 = i
            .iter()
            .enumerate()
            .skip(1)
            .map(|(k, v)| if k % 2 == 0 { *v } else { -*v })
            .sum();
        i[0] = -at_minus_one;
        Series(i)
    }

    pub fn scaled(mut self, s: f64) -> Series {
        for c in &mut self.0 {
            *c *= s;
        }
        self
    }

    pub fn plus_constant(mut self, x: f64) -> Series {
        self.0[0] += x;
        self
    }

    /// The series without its trailing coefficients of magnitude ≤ `tol`.
    pub fn truncated(mut self, tol: f64) -> Series {
        for c in self.0.iter_mut().rev() {
            if c.abs() > tol {
                break;
            }
            *c = 0.0;
        }
        self
    }

    /// Number of coefficients up to the last non-zero one (at least 1).
    pub fn degree_count(&self) -> usize {
        self.0.iter().rposition(|c| *c != 0.0).map_or(1, |k| k + 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fit_fn(f: impl Fn(f64) -> f64) -> Series {
        let v = nodes().map(f);
        Fitter::default().fit(&v)
    }

    #[test]
    fn fit_interpolates_and_converges_for_a_smooth_function() {
        let s = fit_fn(|t| (0.7 * t).exp());
        for tau in [-1.0, -0.3, 0.0, 0.55, 1.0] {
            // e^{0.7τ}: the degree-16 error is ~0.35^17/17! ≈ 1e-22, so only the rounding of
            // the 17-term sums is left: a few ulp of values up to 2.
            assert!((s.eval(tau) - (0.7 * tau).exp()).abs() < 1e-14, "{tau}");
        }
    }

    #[test]
    fn derivative_and_integral_are_exact_for_polynomials() {
        // p = 3τ^4 − τ + 2: p' = 12τ^3 − 1, ∫_{−1}^{τ} p = 3/5 (τ^5 + 1) − (τ² − 1)/2 + 2(τ + 1)
        let s = fit_fn(|t| 3.0 * t.powi(4) - t + 2.0);
        let d = s.derivative();
        let i = s.integral();
        // Differentiation weighs the rounding of c_k by up to 2k², about 500 for k = 16.
        for tau in [-1.0, -0.5, 0.1, 0.9, 1.0] {
            let err = (d.eval(tau) - (12.0 * tau.powi(3) - 1.0)).abs();
            assert!(err < 1e-11, "d {tau}: {err}");
            let exact = 0.6 * (tau.powi(5) + 1.0) - (tau * tau - 1.0) / 2.0 + 2.0 * (tau + 1.0);
            assert!((i.eval(tau) - exact).abs() < 1e-13, "i {tau}");
        }
    }

    #[test]
    fn the_derivative_of_the_integral_is_the_series() {
        let s = fit_fn(|t| (2.0 * t).sin() + t * t);
        let back = s.integral().derivative();
        for tau in [-1.0, -0.2, 0.4, 1.0] {
            assert!((back.eval(tau) - s.eval(tau)).abs() < 1e-13);
        }
    }
}
