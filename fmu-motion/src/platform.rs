//! Inverse kinematics of the six-legged Stewart platform, and what it can reach.
//!
//! **Frames.** The base frame B is fixed to the floor: origin at the centre of the circle of
//! the base joints, x forward, y right, z down (FRD, like the aircraft). The platform frame P
//! is fixed to the cockpit, FRD, origin at the centre of the circle of the platform joints. At
//! neutral P is B raised by `neutral_height`: its origin at `T0 = (0, 0, −neutral_height)`.
//!
//! **Pose.** `T = (surge, sway, heave)` is the displacement of P's origin from neutral in B
//! (heave positive down), and `R = Rz(yaw)·Ry(pitch)·Rx(roll)` (3-2-1, as the aircraft's
//! attitude) takes P-frame vectors into B.
//!
//! **Legs.** Joint i of the base is `b_i = r_b (cos α_i, sin α_i, 0)` in B, joint i of the
//! platform `p_i = r_p (cos β_i, sin β_i, 0)` in P (angles from x towards y), and leg i joins
//! them: `l_i = |T0 + T + R p_i − b_i|`, for i = 1…6 in the order of the parameters.
//!
//! **Default geometry.** A simulator-size hexapod of this project's choosing (no vendor's
//! drawing): base joints on a 1.6 m circle in pairs 30° apart centred on 0°, 120°, 240°,
//! platform joints on a 1.2 m circle in pairs 30° apart centred on 60°, 180°, 300°, each leg
//! going to the neighbouring pair; 1.3 m neutral height, which gives 1.5377 m neutral legs;
//! actuators from 1.2 m to 1.9 m (0.7 m stroke), the size of the six-axis bases that carry a
//! single-seat fighter cockpit.
//!
//! **Reach.** A pose beyond the workspace is clipped: first roll and pitch to the tilt limit,
//! then the whole pose is shrunk towards neutral, `k·(T, φ, θ, ψ)` with the largest k ≤ 1 at
//! which every leg is within its limits (bisection: the neutral pose, k = 0, is inside). The
//! legs reported are then exactly the legs of the pose reported.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Default base joint angles, rad (−15°, 15°, 105°, 135°, 225°, 255°).
pub const BASE_ANGLES_DEG: [f64; 6] = [-15.0, 15.0, 105.0, 135.0, 225.0, 255.0];
/// Default platform joint angles (−45°, 45°, 75°, 165°, 195°, 285°).
pub const PLATFORM_ANGLES_DEG: [f64; 6] = [-45.0, 45.0, 75.0, 165.0, 195.0, 285.0];

/// `(sin x, cos x)`: for |x| ≤ π/4, the range of a platform's angles, from their Taylor
/// series in Horner form, as few terms as the size of x needs (the platform computes these
/// three times a frame, and its angles are mostly a few degrees); beyond, the standard
/// library's. The first term left out, relative to the result, is at most:
///
/// | \|x\| up to | sin to | cos to | sin's next | cos's next |
/// | --- | --- | --- | --- | --- |
/// | 1/32 | x⁷ | x⁶ | x⁸/9! < 2.6e-18 | x⁸/8! < 2.3e-17 |
/// | 1/8 | x⁹ | x¹⁰ | x¹⁰/11! < 2.4e-17 | x¹²/12! < 3.1e-20 |
/// | π/4 | x¹⁵ | x¹⁶ | x¹⁶/17! < 7e-17 | x¹⁸/18! < 3e-18 |
///
/// all below half an ulp (1.1e-16), so the rounding of the sums is what is left. Inlined
/// always: a call costs more than the short series.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let a = x.abs();
    if a > std::f64::consts::FRAC_PI_4 {
        return x.sin_cos();
    }
    if x == 0.0 {
        // sin(−0) = −0.
        return (x, 1.0);
    }
    // 1/n! for n = 2 … 16.
    const F: [f64; 17] = {
        let mut f = [1.0; 17];
        let mut n = 2;
        while n < 17 {
            f[n] = f[n - 1] / n as f64;
            n += 1;
        }
        f
    };
    // The coefficients of x², x⁴, … after the first term: −1/3!, 1/5!, … and −1/2!, 1/4!, ….
    const SIN: [f64; 7] = [-F[3], F[5], -F[7], F[9], -F[11], F[13], -F[15]];
    const COS: [f64; 8] = [-F[2], F[4], -F[6], F[8], -F[10], F[12], -F[14], F[16]];
    let x2 = x * x;
    // c[0] + x2·(c[1] + x2·(… + x2·c[n−1])), innermost first.
    let horner = |c: &[f64]| {
        c.iter()
            .rev()
            .copied()
            .reduce(|acc, k| k + x2 * acc)
            .unwrap_or(0.0)
    };
    let (s, c) = if a <= 1.0 / 32.0 {
        (horner(&SIN[..3]), horner(&COS[..3]))
    } else if a <= 0.125 {
        (horner(&SIN[..4]), horner(&COS[..5]))
    } else {
        (horner(&SIN), horner(&COS))
    };
    (x + x * x2 * s, 1.0 + x2 * c)
}

/// A 3-2-1 attitude by the sines and cosines of its angles: its rotation, the rotation of one
/// vector, and what converts its Euler rates to body rates, from one set of them.
pub struct Attitude {
    /// sin φ, cos φ, sin θ, cos θ, sin ψ, cos ψ.
    sc: [f64; 6],
}

impl Attitude {
    #[inline]
    pub fn of(euler: &Vector3<f64>) -> Attitude {
        let (sr, cr) = sin_cos(euler.x);
        let (sp, cp) = sin_cos(euler.y);
        let (sy, cy) = sin_cos(euler.z);
        Attitude {
            sc: [sr, cr, sp, cp, sy, cy],
        }
    }

    /// `R = Rz(ψ)·Ry(θ)·Rx(φ)`: P (or body) into B (or NED).
    #[inline]
    pub fn r(&self) -> Matrix3<f64> {
        let [sr, cr, sp, cp, sy, cy] = self.sc;
        Matrix3::new(
            cy * cp,
            cy * sp * sr - sy * cr,
            cy * sp * cr + sy * sr,
            sy * cp,
            sy * sp * sr + cy * cr,
            sy * sp * cr - cy * sr,
            -sp,
            cp * sr,
            cp * cr,
        )
    }

    /// `Rᵀ·v`, B into P, as `Rx(φ)ᵀ·Ry(θ)ᵀ·Rz(ψ)ᵀ·v`: for one vector, cheaper than forming R.
    #[inline]
    pub fn to_moving(&self, v: &Vector3<f64>) -> Vector3<f64> {
        let [sr, cr, sp, cp, sy, cy] = self.sc;
        let (x1, y1) = (cy * v.x + sy * v.y, cy * v.y - sy * v.x);
        let (x2, z2) = (cp * x1 - sp * v.z, sp * x1 + cp * v.z);
        Vector3::new(x2, cr * y1 + sr * z2, cr * z2 - sr * y1)
    }

    /// Body rates from the Euler angle rates: `ω = E(φ, θ)·(φ', θ', ψ')`.
    #[inline]
    pub fn body_rate(&self, rate: &Vector3<f64>) -> Vector3<f64> {
        let [sr, cr, sp, cp, ..] = self.sc;
        Vector3::new(
            rate.x - rate.z * sp,
            rate.y * cr + rate.z * sr * cp,
            -rate.y * sr + rate.z * cr * cp,
        )
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Geometry {
    /// Base joints b_i in B, m.
    pub base: [Vector3<f64>; 6],
    /// Platform joints p_i in P, m.
    pub platform: [Vector3<f64>; 6],
    pub neutral_height: f64,
    pub leg_min: f64,
    pub leg_max: f64,
    /// Largest |roll| and |pitch|, rad.
    pub tilt_limit: f64,
}

/// A pose the platform can take, its legs and their rates.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Reached {
    pub pos: Vector3<f64>,
    pub euler: Vector3<f64>,
    pub legs: [f64; 6],
    pub leg_rates: [f64; 6],
    /// Whether the commanded pose had to be clipped.
    pub saturated: bool,
}

impl Geometry {
    /// Joints on circles of radii `r_b`, `r_p` at the angles `alpha`, `beta` (rad).
    pub fn from_circles(
        r_b: f64,
        alpha: [f64; 6],
        r_p: f64,
        beta: [f64; 6],
        neutral_height: f64,
        (leg_min, leg_max): (f64, f64),
        tilt_limit: f64,
    ) -> Geometry {
        let on = |r: f64, a: f64| Vector3::new(r * a.cos(), r * a.sin(), 0.0);
        Geometry {
            base: alpha.map(|a| on(r_b, a)),
            platform: beta.map(|b| on(r_p, b)),
            neutral_height,
            leg_min,
            leg_max,
            tilt_limit,
        }
    }

    /// The leg vectors `T0 + T + R p_i − b_i` in B.
    fn leg_vectors(&self, pos: &Vector3<f64>, r: &Matrix3<f64>) -> [Vector3<f64>; 6] {
        let t = pos - Vector3::new(0.0, 0.0, self.neutral_height);
        std::array::from_fn(|i| t + r * self.platform[i] - self.base[i])
    }

    /// The inverse kinematics: the six leg lengths of a pose.
    pub fn legs(&self, pos: &Vector3<f64>, euler: &Vector3<f64>) -> [f64; 6] {
        self.leg_vectors(pos, &Attitude::of(euler).r())
            .map(|v| v.norm())
    }

    fn inside(&self, legs: &[f64; 6]) -> bool {
        legs.iter()
            .all(|&l| (self.leg_min..=self.leg_max).contains(&l))
    }

    /// The pose the legs can reach of the commanded `pos`, `euler`, and the leg rates of the
    /// commanded velocity and Euler rates (scaled as the pose was, see the module docs):
    /// `l_i' = n_i·(v + ω × R p_i)`, n_i the unit leg vector, ω the platform's rate in B.
    pub fn reach(
        &self,
        pos: Vector3<f64>,
        euler: Vector3<f64>,
        vel: Vector3<f64>,
        euler_rate: Vector3<f64>,
    ) -> Reached {
        let lim = self.tilt_limit;
        let mut e = euler;
        let mut rate = euler_rate;
        let mut saturated = false;
        for k in 0..2 {
            if e[k].abs() > lim {
                e[k] = e[k].clamp(-lim, lim);
                rate[k] = 0.0;
                saturated = true;
            }
        }
        let mut scale = 1.0;
        if !self.inside(&self.legs(&pos, &e)) {
            saturated = true;
            let (mut lo, mut hi) = (0.0, 1.0);
            // 2^-40 of the pose: well below a micrometre.
            for _ in 0..40 {
                let mid = 0.5 * (lo + hi);
                if self.inside(&self.legs(&(pos * mid), &(e * mid))) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            scale = lo;
        }
        let (pos, euler) = (pos * scale, e * scale);
        let a = Attitude::of(&euler);
        let r = a.r();
        let w = r * a.body_rate(&(rate * scale));
        let v = vel * scale;
        let vectors = self.leg_vectors(&pos, &r);
        let legs = vectors.map(|l| l.norm());
        let leg_rates = std::array::from_fn(|i| {
            vectors[i].dot(&(v + w.cross(&(r * self.platform[i])))) / legs[i]
        });
        Reached {
            pos,
            euler,
            legs,
            leg_rates,
            saturated,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_platform_s_sines_and_cosines_are_the_standard_library_s_to_two_ulp() {
        // Three million angles over ±π/4 (the series) and some beyond (the library's own); the
        // distance in representable numbers (same signs throughout, so the bits' distance).
        let ulps = |a: f64, b: f64| (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs();
        let mut worst = 0;
        // Each tier of the series over its whole range, the small ones as densely as the
        // largest; the tiers' edges 1/32 and 1/8 fall on the grid.
        for top in [1.0 / 32.0, 0.125, std::f64::consts::FRAC_PI_4] {
            for k in -500_000..=500_000 {
                let x = k as f64 * (top / 500_000.0);
                let (s, c) = sin_cos(x);
                let (s0, c0) = x.sin_cos();
                worst = worst.max(ulps(s, s0)).max(ulps(c, c0));
            }
        }
        assert!(worst <= 2, "{worst} ulp");
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert!(sin_cos(-0.0).0.is_sign_negative());
        assert_eq!(sin_cos(1.0), 1f64.sin_cos());
        assert_eq!(sin_cos(-3.0), (-3f64).sin_cos());
    }

    pub(crate) fn default_geometry() -> Geometry {
        Geometry::from_circles(
            1.6,
            BASE_ANGLES_DEG.map(f64::to_radians),
            1.2,
            PLATFORM_ANGLES_DEG.map(f64::to_radians),
            1.3,
            (1.2, 1.9),
            25f64.to_radians(),
        )
    }

    #[test]
    fn a_vector_taken_into_the_moving_frame_is_the_rotation_s_transpose_applied() {
        // R from its elementary rotations (nalgebra's, independent of `r()`), and Rᵀ·v from
        // `to_moving` against it, over angles of every tier of the series and beyond.
        let v = Vector3::new(0.3, -9.7, 1.2);
        for (i, &x) in [-1.2, -0.5, -0.1, -0.02, 0.0, 0.01, 0.07, 0.6, 2.5]
            .iter()
            .enumerate()
        {
            let e = Vector3::new(x, -0.7 * x, 0.3 + x);
            let want = nalgebra::Rotation3::from_euler_angles(e.x, e.y, e.z);
            let a = Attitude::of(&e);
            assert!((a.r() - want.matrix()).abs().max() < 1e-15, "case {i}");
            let d = a.to_moving(&v) - want.inverse() * v;
            assert!(d.abs().max() < 1e-14, "case {i}: {d}");
        }
    }

    #[test]
    fn the_neutral_legs_are_the_documented_length() {
        // Horizontal span² = r_b² + r_p² − 2 r_b r_p cos 30°, plus the height².
        let span2 = 1.6f64.powi(2) + 1.2f64.powi(2) - 2.0 * 1.6 * 1.2 * 30f64.to_radians().cos();
        let want = (span2 + 1.3f64.powi(2)).sqrt();
        assert!((want - 1.5377).abs() < 5e-5, "{want}");
        for l in default_geometry().legs(&Vector3::zeros(), &Vector3::zeros()) {
            assert!((l - want).abs() < 1e-12);
        }
    }

    #[test]
    fn the_leg_rates_are_the_derivative_of_the_legs() {
        let g = default_geometry();
        let (p, e) = (
            Vector3::new(0.1, -0.05, 0.02),
            Vector3::new(0.05, -0.08, 0.1),
        );
        let (v, de) = (Vector3::new(0.3, 0.2, -0.1), Vector3::new(0.1, 0.2, -0.3));
        let r = g.reach(p, e, v, de);
        assert!(!r.saturated);
        let d = 1e-6;
        let plus = g.legs(&(p + v * d), &(e + de * d));
        let minus = g.legs(&(p - v * d), &(e - de * d));
        for i in 0..6 {
            let fd = (plus[i] - minus[i]) / (2.0 * d);
            assert!(
                (r.leg_rates[i] - fd).abs() < 1e-8,
                "leg {i}: {} vs {fd}",
                r.leg_rates[i]
            );
        }
    }

    #[test]
    fn a_pose_beyond_the_workspace_is_clipped_onto_its_edge() {
        let g = default_geometry();
        let r = g.reach(
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::zeros(),
            Vector3::zeros(),
            Vector3::zeros(),
        );
        assert!(r.saturated);
        assert!(r.legs.iter().all(|&l| (g.leg_min..=g.leg_max).contains(&l)));
        // On the edge: one leg at a limit to the bisection's resolution.
        let edge = r
            .legs
            .iter()
            .map(|&l| (l - g.leg_min).abs().min((l - g.leg_max).abs()));
        assert!(edge.fold(f64::MAX, f64::min) < 1e-9);
        assert_eq!(r.legs, g.legs(&r.pos, &r.euler));
        let r = g.reach(
            Vector3::zeros(),
            Vector3::new(0.6, 0.0, 0.0),
            Vector3::zeros(),
            Vector3::zeros(),
        );
        assert!(r.saturated && r.euler.x <= g.tilt_limit);
    }
}
