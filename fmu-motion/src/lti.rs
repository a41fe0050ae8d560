//! Single-input single-output linear filters in controllable canonical form, and banks of them
//! (one per axis), discretized exactly for an input that is linear over each step.
//!
//! A filter of order N with denominator `s^N + d[N-1] s^(N-1) + … + d[0]` has the states
//! `x = (z, z', …, z^(N-1))` of `z^(N) = u − d·x`; every transfer function used here is a
//! polynomial in `s` over that denominator, so its output is a weighted sum of the states and
//! of `z^(N)` (the derivative-feedthrough term, see [`Bank::top`]).
//!
//! Discretization (first-order hold): with `u(τ) = u0 + (u1 − u0) τ/h` over a step,
//! `x(h) = Φ x0 + Γa u0 + Γb (u1 − u0)/h`, where `Φ`, `Γa`, `Γb` are the blocks of
//! `exp(M h)`, `M = [[A, B, 0], [0, 0, 1], [0, 0, 0]]` (Van Loan's augmented exponential). This is
//! exact for a piecewise-linear input, whatever the step, so the filters have no integration
//! error of their own; the matrices are recomputed only when the step size changes.
//!
//! **Layout.** The states are kept axis-contiguous (`x[i]` holds state `i` of every axis), so
//! that a step is the same few multiply-adds across the axes, which the compiler does two at a
//! time; every element is still summed in the order `Σ_k Φ_ik x_k` (k ascending), then
//! `+ g0 u0`, then `+ g1 u1`, the order of the matrix expression it replaces, to the bit.

use nalgebra::{DMatrix, SMatrix, SVector};
use serde::{Deserialize, Serialize};

/// The discrete form of one filter for one step size (`h` NaN: none yet).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Discrete<const N: usize> {
    h: f64,
    phi: SMatrix<f64, N, N>,
    g0: SVector<f64, N>,
    g1: SVector<f64, N>,
}

/// `M` filters of order `N` with the same coefficients, one per axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Bank<const N: usize, const M: usize> {
    /// Denominator coefficients d[0] … d[N-1].
    den: SVector<f64, N>,
    discrete: Discrete<N>,
    /// The states: column `i` holds state `i` (the i-th derivative of z) of every axis.
    x: SMatrix<f64, M, N>,
    /// The input at the end of the last step.
    pub u: SVector<f64, M>,
}

impl<const N: usize, const M: usize> Bank<N, M> {
    /// A bank at rest in the steady state of the constant input `u0`: every derivative zero,
    /// `z = u0/d[0]` (a filter with a pole at the origin, d[0] = 0, starts at z = 0).
    pub fn steady(den: [f64; N], u0: SVector<f64, M>) -> Self {
        let den = SVector::from(den);
        let mut x = SMatrix::<f64, M, N>::zeros();
        if den[0] != 0.0 {
            x.column_mut(0).copy_from(&(u0 / den[0]));
        }
        Bank {
            den,
            discrete: Discrete {
                h: f64::NAN,
                phi: SMatrix::zeros(),
                g0: SVector::zeros(),
                g1: SVector::zeros(),
            },
            x,
            u: u0,
        }
    }

    fn discretize(&self, h: f64) -> Discrete<N> {
        let n = N + 2;
        let mut m = DMatrix::<f64>::zeros(n, n);
        for i in 0..N - 1 {
            m[(i, i + 1)] = 1.0;
        }
        for j in 0..N {
            m[(N - 1, j)] = -self.den[j];
        }
        m[(N - 1, N)] = 1.0;
        m[(N, N + 1)] = 1.0;
        let e = (m * h).exp();
        let phi = SMatrix::<f64, N, N>::from_fn(|i, j| e[(i, j)]);
        let ga = SVector::<f64, N>::from_fn(|i, _| e[(i, N)]);
        let gb = SVector::<f64, N>::from_fn(|i, _| e[(i, N + 1)]) / h;
        Discrete {
            h,
            phi,
            g0: ga - gb,
            g1: gb,
        }
    }

    /// Advances every axis by `h` to the input `u1`, the input linear from the last one.
    #[inline(always)]
    pub fn step(&mut self, u1: SVector<f64, M>, h: f64) {
        self.retime(h);
        self.advance(u1, h);
    }

    /// The step the bank is discretized for (NaN: none yet).
    #[inline]
    pub fn step_size(&self) -> f64 {
        self.discrete.h
    }

    /// Makes the discrete form for steps of `h` the current one, if it is not. An owner of
    /// several banks stepped together checks the step once and then [`Bank::advance`]s them.
    #[inline]
    pub fn retime(&mut self, h: f64) {
        // `!=` also when none yet (NaN).
        if self.discrete.h != h {
            self.discrete = self.discretize(h);
        }
    }

    /// [`Bank::step`] by `h`, the step of the last [`Bank::retime`] (checked in debug builds
    /// only: a bank its owner forgot to retime).
    #[inline(always)]
    pub fn advance(&mut self, u1: SVector<f64, M>, h: f64) {
        debug_assert!(
            self.discrete.h == h,
            "advance by {h} s, retimed for {} s",
            self.discrete.h
        );
        let d = &self.discrete;
        let (phi, g0, g1) = (d.phi.data.0, d.g0.data.0[0], d.g1.data.0[0]);
        let (u0, u1a) = (self.u.data.0[0], u1.data.0[0]);
        let x = &mut self.x.data.0;
        // Axis by axis, in place: the axis's old states are read before its new ones are put.
        for j in 0..M {
            let old: [f64; N] = std::array::from_fn(|k| x[k][j]);
            for (i, xi) in x.iter_mut().enumerate() {
                // phi.data is column-major: phi[k][i] is Φ_ik.
                let mut s = phi[0][i] * old[0];
                for (k, &xk) in old.iter().enumerate().skip(1) {
                    s += phi[k][i] * xk;
                }
                xi[j] = s + g0[i] * u0[j] + g1[i] * u1a[j];
            }
        }
        self.u = u1;
    }

    /// State `i` (the i-th derivative of z) of every axis.
    #[inline]
    pub fn state(&self, i: usize) -> SVector<f64, M> {
        self.x.column(i).into()
    }

    /// `z^(N) = u − d·x` of every axis, at the end of the last step (`d·x` summed in `k`
    /// ascending).
    #[inline]
    pub fn top(&self) -> SVector<f64, M> {
        let (x, den) = (&self.x.data.0, &self.den.data.0[0]);
        SVector::from_fn(|j, _| {
            let mut s = den[0] * x[0][j];
            for (k, xk) in x.iter().enumerate().skip(1) {
                s += den[k] * xk[j];
            }
            self.u[j] - s
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector1;

    #[test]
    fn a_first_order_lag_follows_its_closed_form_for_a_ramp() {
        // z' = u − z with u = t: z(t) = t − 1 + e^{−t} from rest. First-order hold is exact
        // for a ramp at any step, so 1.3 s steps land on the closed form to rounding.
        let mut b = Bank::<1, 1>::steady([1.0], Vector1::new(0.0));
        let h = 1.3;
        for k in 1..=10 {
            let t = h * k as f64;
            b.step(Vector1::new(t), h);
            let want = t - 1.0 + (-t).exp();
            assert!(
                (b.state(0)[0] - want).abs() < 1e-12,
                "t = {t}: {} vs {want}",
                b.state(0)[0]
            );
        }
    }

    #[test]
    fn a_second_order_system_starts_in_its_steady_state_and_rings_as_the_closed_form() {
        // z'' + 2ζω z' + ω² z = u: steady at u0 = 2 means z = 2/ω²; a step to 0 then decays as
        // z(t) = z0 e^{−ζωt} (cos ω_d t + ζω/ω_d sin ω_d t).
        let (w, zeta) = (2.0f64, 0.3f64);
        let mut b = Bank::<2, 1>::steady([w * w, 2.0 * zeta * w], Vector1::new(2.0));
        let z0 = 2.0 / (w * w);
        let z = |b: &Bank<2, 1>| (b.state(0)[0], b.state(1)[0]);
        assert_eq!(z(&b).0, z0);
        b.step(Vector1::new(2.0), 0.01);
        assert!((z(&b).0 - z0).abs() < 1e-15 && z(&b).1.abs() < 1e-15);
        let wd = w * (1.0 - zeta * zeta).sqrt();
        // The input jumps: u = 0 from t = 0 on, a step held at 0 (u0 = 0 too).
        b.u = Vector1::new(0.0);
        let h = 0.05;
        for k in 1..=100 {
            let t = h * k as f64;
            b.step(Vector1::new(0.0), h);
            let want =
                z0 * (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin());
            assert!((z(&b).0 - want).abs() < 1e-12, "t = {t}");
        }
        // z'' from the dynamics.
        let (z0, z1) = z(&b);
        assert!((b.top()[0] - (-w * w * z0 - 2.0 * zeta * w * z1)).abs() < 1e-15);
    }
}
