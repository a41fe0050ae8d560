//! Attitude representations: 3-2-1 Euler angles, direction-cosine matrices
//! (DCMs), Hamilton quaternions and rotation vectors, and their conversions.
//!
//! Conventions (see also the crate docs):
//!
//! * `c_ab` is the DCM that resolves a vector given in frame `b` in frame
//!   `a`: `x_a = c_ab · x_b` (Groves `C_b^a`). Products chain by adjacent
//!   indices, `c_ac = c_ab · c_bc`; `c_ba = c_abᵀ`.
//! * `q_ab` is the Hamilton unit quaternion, scalar first `[w, x, y, z]`,
//!   with `x_a = q_ab ⊗ [0, x_b] ⊗ q_ab*` (Groves `q_b^a`); it is stored as
//!   nalgebra's [`UnitQuaternion`], whose `*` is the Hamilton product and
//!   whose `q * v` applies exactly this rotation. `q_ac = q_ab ⊗ q_bc`.
//! * A rotation vector `ρ_ab` (axis × angle) is such that
//!   `c_ab = exp([ρ_ab ×])` and `q_ab = [cos(|ρ|/2), sin(|ρ|/2) ρ/|ρ|]`.
//! * Euler angles are the aerospace 3-2-1 (z-y-x) sequence from NED to body:
//!   yaw `ψ` about down, then pitch `θ` about the new `y`, then roll `φ` about
//!   the new `x`. `c_nb = R_z(ψ) R_y(θ) R_x(φ)` with right-handed active
//!   rotations `R_•`.

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

/// 3-2-1 Euler angles of the body (FRD) frame relative to NED, rad.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Euler {
    /// Roll `φ` about body `x` (forward), positive right wing down.
    pub roll: f64,
    /// Pitch `θ` about body `y` (right), positive nose up; in [−π/2, π/2].
    pub pitch: f64,
    /// Yaw (heading) `ψ` about down, positive clockwise seen from above,
    /// 0 = north.
    pub yaw: f64,
}

impl Euler {
    /// Euler angles from roll `φ`, pitch `θ`, yaw `ψ` (rad).
    pub const fn new(roll: f64, pitch: f64, yaw: f64) -> Self {
        Euler { roll, pitch, yaw }
    }
}

/// Skew-symmetric (cross-product) matrix `[v ×]`, with `[v ×] u = v × u`:
///
/// ```text
/// ⎡  0   −v3   v2 ⎤
/// ⎢  v3   0   −v1 ⎥
/// ⎣ −v2   v1   0  ⎦
/// ```
///
/// Groves writes it `[v ∧]`; the matrix in seed eq. (12) is `[ω_nb^b ×]`.
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Body → NED DCM `c_nb` (`C_b^n`) from 3-2-1 Euler angles:
///
/// ```text
/// ⎡ cθcψ   −cφsψ + sφsθcψ    sφsψ + cφsθcψ ⎤
/// ⎢ cθsψ    cφcψ + sφsθsψ   −sφcψ + cφsθsψ ⎥
/// ⎣ −sθ         sφcθ             cφcθ      ⎦
/// ```
///
/// Seed eq. (11) (`T_IB`), *corrected*: the seed prints element (2,2) as
/// `sψ sθ sφ − cψ cφ`; the correct (orthonormal) element is
/// `sψ sθ sφ + cψ cφ`. Equals the transpose of Groves eq. 2.22.
pub fn c_nb_from_euler(e: Euler) -> Matrix3<f64> {
    let (sf, cf) = e.roll.sin_cos();
    let (st, ct) = e.pitch.sin_cos();
    let (sp, cp) = e.yaw.sin_cos();
    Matrix3::new(
        ct * cp,
        -cf * sp + sf * st * cp,
        sf * sp + cf * st * cp,
        ct * sp,
        cf * cp + sf * st * sp,
        -sf * cp + cf * st * sp,
        -st,
        sf * ct,
        cf * ct,
    )
}

/// 3-2-1 Euler angles from the body → NED DCM `c_nb` (inverse of seed
/// eq. 11 / Groves eq. 2.23 on the transposed matrix).
///
/// `θ = atan2(−c₃₁, √(c₁₁² + c₂₁²))`, `φ = atan2(c₃₂, c₃₃)`, and
/// `ψ = atan2(sφ c₁₃ − cφ c₁₂, cφ c₂₂ − sφ c₂₃)`. The atan2 form of pitch
/// needs no clamping and never yields NaN; yaw is taken from the elements
/// that stay well conditioned at gimbal lock, so at `θ = ±90°` (where only
/// `ψ ∓ φ` is defined) the returned pair is still consistent and
/// reproduces `c_nb`. Ranges: roll, yaw in [−π, π], pitch in [−π/2, π/2].
pub fn euler_from_c_nb(c_nb: &Matrix3<f64>) -> Euler {
    let c = c_nb;
    let pitch = (-c[(2, 0)]).atan2(c[(0, 0)].hypot(c[(1, 0)]));
    let roll = if c[(2, 1)] == 0.0 && c[(2, 2)] == 0.0 {
        0.0
    } else {
        c[(2, 1)].atan2(c[(2, 2)])
    };
    let (sf, cf) = roll.sin_cos();
    let yaw = (sf * c[(0, 2)] - cf * c[(0, 1)]).atan2(cf * c[(1, 1)] - sf * c[(1, 2)]);
    Euler { roll, pitch, yaw }
}

/// Quaternion from a DCM, `c_ab ↦ q_ab`, by Shepperd's method (Shepperd
/// 1978, J. Guidance Control 1(3); Groves §2.2.3): the largest of
/// `{1 + tr C, 1 + 2c₁₁ − tr C, 1 + 2c₂₂ − tr C, 1 + 2c₃₃ − tr C}` selects
/// the component obtained by a square root, the others follow from
/// off-diagonal sums/differences. Well conditioned for every rotation.
/// Returns the representative with `w ≥ 0`, normalized.
pub fn q_from_dcm(c: &Matrix3<f64>) -> UnitQuaternion<f64> {
    let tr = c[(0, 0)] + c[(1, 1)] + c[(2, 2)];
    let cands = [tr, c[(0, 0)], c[(1, 1)], c[(2, 2)]];
    let mut imax = 0;
    for i in 1..4 {
        if cands[i] > cands[imax] {
            imax = i;
        }
    }
    let (w, x, y, z) = match imax {
        0 => {
            let w = 0.5 * (1.0 + tr).sqrt();
            let f = 0.25 / w;
            (
                w,
                (c[(2, 1)] - c[(1, 2)]) * f,
                (c[(0, 2)] - c[(2, 0)]) * f,
                (c[(1, 0)] - c[(0, 1)]) * f,
            )
        }
        1 => {
            let x = 0.5 * (1.0 + 2.0 * c[(0, 0)] - tr).sqrt();
            let f = 0.25 / x;
            (
                (c[(2, 1)] - c[(1, 2)]) * f,
                x,
                (c[(0, 1)] + c[(1, 0)]) * f,
                (c[(0, 2)] + c[(2, 0)]) * f,
            )
        }
        2 => {
            let y = 0.5 * (1.0 + 2.0 * c[(1, 1)] - tr).sqrt();
            let f = 0.25 / y;
            (
                (c[(0, 2)] - c[(2, 0)]) * f,
                (c[(0, 1)] + c[(1, 0)]) * f,
                y,
                (c[(1, 2)] + c[(2, 1)]) * f,
            )
        }
        _ => {
            let z = 0.5 * (1.0 + 2.0 * c[(2, 2)] - tr).sqrt();
            let f = 0.25 / z;
            (
                (c[(1, 0)] - c[(0, 1)]) * f,
                (c[(0, 2)] + c[(2, 0)]) * f,
                (c[(1, 2)] + c[(2, 1)]) * f,
                z,
            )
        }
    };
    q_normalize(Quaternion::new(w, x, y, z))
}

/// DCM from a quaternion, `q_ab ↦ c_ab` (Groves §2.2.3):
///
/// ```text
/// ⎡ w²+x²−y²−z²   2(xy − wz)    2(xz + wy)  ⎤
/// ⎢ 2(xy + wz)    w²−x²+y²−z²   2(yz − wx)  ⎥
/// ⎣ 2(xz − wy)    2(yz + wx)    w²−x²−y²+z² ⎦
/// ```
pub fn dcm_from_q(q: &UnitQuaternion<f64>) -> Matrix3<f64> {
    let (w, x, y, z) = (q.w, q.i, q.j, q.k);
    let (ww, xx, yy, zz) = (w * w, x * x, y * y, z * z);
    Matrix3::new(
        ww + xx - yy - zz,
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        ww - xx + yy - zz,
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        ww - xx - yy + zz,
    )
}

/// Hamilton quaternion product, `q_ac = q_ab ⊗ q_bc`
/// `= [a_w b_w − a·b, a_w b + b_w a + a × b]` (Groves §2.2.3), renormalized.
pub fn q_mul(q_ab: &UnitQuaternion<f64>, q_bc: &UnitQuaternion<f64>) -> UnitQuaternion<f64> {
    let (a, b) = (q_ab.as_ref(), q_bc.as_ref());
    let av = Vector3::new(a.i, a.j, a.k);
    let bv = Vector3::new(b.i, b.j, b.k);
    let w = a.w * b.w - av.dot(&bv);
    let v = b.w * av + a.w * bv + av.cross(&bv);
    UnitQuaternion::new_normalize(Quaternion::new(w, v.x, v.y, v.z))
}

/// Normalizes a quaternion to unit length and to the canonical sign
/// `w ≥ 0` (`q` and `−q` are the same rotation). Panics in debug builds if
/// `q` is zero.
pub fn q_normalize(q: Quaternion<f64>) -> UnitQuaternion<f64> {
    debug_assert!(q.norm() > 0.0, "cannot normalize a zero quaternion");
    let q = if q.w < 0.0 { -q } else { q };
    UnitQuaternion::new_normalize(q)
}

/// Body → NED quaternion `q_nb` from 3-2-1 Euler angles,
/// `q_nb = q_z(ψ) ⊗ q_y(θ) ⊗ q_x(φ)` (Groves §2.2.3), i.e. the quaternion of
/// [`c_nb_from_euler`]:
/// `w = cφ′cθ′cψ′ + sφ′sθ′sψ′`, `x = sφ′cθ′cψ′ − cφ′sθ′sψ′`,
/// `y = cφ′sθ′cψ′ + sφ′cθ′sψ′`, `z = cφ′cθ′sψ′ − sφ′sθ′cψ′` (half angles).
pub fn q_nb_from_euler(e: Euler) -> UnitQuaternion<f64> {
    let (sf, cf) = (0.5 * e.roll).sin_cos();
    let (st, ct) = (0.5 * e.pitch).sin_cos();
    let (sp, cp) = (0.5 * e.yaw).sin_cos();
    q_normalize(Quaternion::new(
        cf * ct * cp + sf * st * sp,
        sf * ct * cp - cf * st * sp,
        cf * st * cp + sf * ct * sp,
        cf * ct * sp - sf * st * cp,
    ))
}

/// 3-2-1 Euler angles from the body → NED quaternion `q_nb` (via
/// [`dcm_from_q`] and [`euler_from_c_nb`], hence gimbal-lock safe).
pub fn euler_from_q_nb(q_nb: &UnitQuaternion<f64>) -> Euler {
    euler_from_c_nb(&dcm_from_q(q_nb))
}

/// Below this angle (rad) the exponential/logarithm maps use Taylor series;
/// the first omitted term is ≤ θ⁶/5040 ≈ 2e-22, far below one ulp. Their coefficients are
/// multiplied as reciprocals: the maps run on every strapdown update.
const SMALL_ANGLE: f64 = 1e-3;

/// Quaternion from a rotation vector (exact exponential map),
/// `q = [cos(θ/2), (sin(θ/2)/θ) ρ]`, `θ = |ρ|`, with the series
/// `sin(θ/2)/θ = 1/2 − θ²/48 + θ⁴/3840` for small `θ` (Groves §2.2.4;
/// Savage, *Strapdown Analytics*).
pub fn q_from_rotvec(rho: &Vector3<f64>) -> UnitQuaternion<f64> {
    let t2 = rho.norm_squared();
    if t2 < SMALL_ANGLE * SMALL_ANGLE {
        // The series are unit to O(t⁸) ≈ 1e-24 here: no normalization needed.
        let w = 1.0 - t2 * (1.0 / 8.0) + t2 * t2 * (1.0 / 384.0);
        let k = 0.5 - t2 * (1.0 / 48.0) + t2 * t2 * (1.0 / 3840.0);
        return UnitQuaternion::new_unchecked(Quaternion::new(w, k * rho.x, k * rho.y, k * rho.z));
    }
    let t = t2.sqrt();
    let (w, k) = ((0.5 * t).cos(), (0.5 * t).sin() / t);
    UnitQuaternion::new_normalize(Quaternion::new(w, k * rho.x, k * rho.y, k * rho.z))
}

/// Rotation vector from a quaternion (logarithm map), angle in [0, π]:
/// `ρ = (2 atan2(|v|, w)/|v|) v` for the `w ≥ 0` representative, with
/// `atan(x)/x = 1 − x²/3 + x⁴/5` for small `|v|` (Groves §2.2.4).
pub fn rotvec_from_q(q: &UnitQuaternion<f64>) -> Vector3<f64> {
    let q = q.as_ref();
    let (w, v) = if q.w < 0.0 {
        (-q.w, -Vector3::new(q.i, q.j, q.k))
    } else {
        (q.w, Vector3::new(q.i, q.j, q.k))
    };
    let n = v.norm();
    let k = if n < 0.5 * SMALL_ANGLE {
        // Here w > 0.999999, so x = n/w is small too.
        let x2 = (n / w).powi(2);
        2.0 / w * (1.0 - x2 / 3.0 + x2 * x2 / 5.0)
    } else {
        2.0 * n.atan2(w) / n
    };
    k * v
}

/// DCM from a rotation vector (exact exponential map, Rodrigues' formula):
/// `C = I + (sin θ/θ) [ρ×] + ((1 − cos θ)/θ²) [ρ×]²`, evaluated as
/// `(1 − cos θ)/θ² = ½ (sin(θ/2)/(θ/2))²` to avoid cancellation, with Taylor
/// series for small `θ` (Groves §2.2.4; Savage, *Strapdown Analytics*;
/// Titterton & Weston).
pub fn dcm_from_rotvec(rho: &Vector3<f64>) -> Matrix3<f64> {
    let t2 = rho.norm_squared();
    let (a, b) = if t2 < SMALL_ANGLE * SMALL_ANGLE {
        (
            1.0 - t2 * (1.0 / 6.0) + t2 * t2 * (1.0 / 120.0),
            0.5 - t2 * (1.0 / 24.0) + t2 * t2 * (1.0 / 720.0),
        )
    } else {
        let t = t2.sqrt();
        let h = 0.5 * t;
        let sinc_h = h.sin() / h;
        (t.sin() / t, 0.5 * sinc_h * sinc_h)
    };
    // [ρ×]² = ρρᵀ − |ρ|² I.
    let k2 = rho * rho.transpose() - Matrix3::from_diagonal_element(t2);
    Matrix3::identity() + a * skew(rho) + b * k2
}

/// Rotation vector from a DCM (logarithm map), via Shepperd's quaternion
/// ([`q_from_dcm`]) so it stays accurate up to and including θ = π.
pub fn rotvec_from_dcm(c: &Matrix3<f64>) -> Vector3<f64> {
    rotvec_from_q(&q_from_dcm(c))
}

/// Body rate relative to NED, `ω_nb^b = [p, q, r]`, from Euler angles and
/// their rates `[φ̇, θ̇, ψ̇]`:
/// `ω_nb^b = [φ̇ − ψ̇ sθ, θ̇ cφ + ψ̇ sφ cθ, −θ̇ sφ + ψ̇ cφ cθ]`.
///
/// Seed eq. (14). (`ω_nb^b = ω_ib^b − c_nbᵀ ω_in^n`; see
/// [`crate::rates::w_in_n`] and seed eq. 22.)
pub fn body_rate_from_euler_rates(e: Euler, euler_dot: &Vector3<f64>) -> Vector3<f64> {
    let (sf, cf) = e.roll.sin_cos();
    let (st, ct) = e.pitch.sin_cos();
    let (fd, td, pd) = (euler_dot.x, euler_dot.y, euler_dot.z);
    Vector3::new(
        fd - pd * st,
        td * cf + pd * sf * ct,
        -td * sf + pd * cf * ct,
    )
}

/// Euler-angle rates `[φ̇, θ̇, ψ̇]` from the body rate relative to NED
/// `ω_nb^b = [p, q, r]`:
/// `φ̇ = p + (q sφ + r cφ) tan θ`, `θ̇ = q cφ − r sφ`,
/// `ψ̇ = (q sφ + r cφ)/cos θ`.
///
/// Seed eq. (15), *corrected*: as printed, `I ω + M ω` with the printed `M`
/// counts `p` twice in `φ̇` and `r` once too often in `ψ̇`; the second matrix
/// must be `M − I`. Singular at `θ = ±90°` (division by `cos θ`, returns
/// non-finite values there): propagate attitude as a quaternion or DCM
/// instead when pitch can reach ±90°.
pub fn euler_rates_from_body_rate(e: Euler, w_nb_b: &Vector3<f64>) -> Vector3<f64> {
    let (sf, cf) = e.roll.sin_cos();
    let (st, ct) = e.pitch.sin_cos();
    let (p, q, r) = (w_nb_b.x, w_nb_b.y, w_nb_b.z);
    let qr = q * sf + r * cf;
    Vector3::new(p + qr * st / ct, q * cf - r * sf, qr / ct)
}

/// Re-orthonormalizes a nearly orthonormal DCM to the closest rotation
/// (polar decomposition) by Newton–Schulz iteration
/// `C ← ½ C (3I − CᵀC)` (the standard strapdown DCM normalization, e.g.
/// Savage, *Strapdown Analytics*; Titterton & Weston).
/// Converges quadratically for `‖CᵀC − I‖ < 1`; intended for drift of a
/// few ulp up to ~1e-3 after numerical integration.
pub fn orthonormalize(c: &Matrix3<f64>) -> Matrix3<f64> {
    let mut c = *c;
    for _ in 0..8 {
        let err = c.transpose() * c - Matrix3::identity();
        if err.amax() < 1e-15 {
            break;
        }
        c -= 0.5 * c * err;
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, FRAC_PI_6, PI};

    /// SplitMix64: a deterministic, seeded generator for test inputs.
    struct Rng(u64);
    impl Rng {
        fn next_u64(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }
        /// Uniform in [lo, hi).
        fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
        }
        fn euler(&mut self) -> Euler {
            Euler::new(
                self.uniform(-PI, PI),
                self.uniform(-1.5, 1.5),
                self.uniform(-PI, PI),
            )
        }
    }

    fn mat_close(a: &Matrix3<f64>, b: &Matrix3<f64>, tol: f64) -> bool {
        (a - b).amax() <= tol
    }

    fn ang_diff(a: f64, b: f64) -> f64 {
        crate::ecef::wrap_pi(a - b).abs()
    }

    #[test]
    fn skew_is_cross_product() {
        let a = Vector3::new(1.0, -2.0, 3.5);
        let b = Vector3::new(-0.5, 4.0, 2.0);
        assert_eq!(skew(&a) * b, a.cross(&b));
        assert_eq!(skew(&a).transpose(), -skew(&a));
    }

    #[test]
    fn known_rotations_by_hand() {
        let fwd = Vector3::x();
        let right = Vector3::y();
        // Yaw 90°: nose points east.
        let c = c_nb_from_euler(Euler::new(0.0, 0.0, FRAC_PI_2));
        assert!((c * fwd - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-15);
        // Pitch 90° nose up: nose points up (−D).
        let c = c_nb_from_euler(Euler::new(0.0, FRAC_PI_2, 0.0));
        assert!((c * fwd - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-15);
        // Roll 90° right wing down: right wing points down.
        let c = c_nb_from_euler(Euler::new(FRAC_PI_2, 0.0, 0.0));
        assert!((c * right - Vector3::new(0.0, 0.0, 1.0)).norm() < 1e-15);
        // Heading 90°, climbing 30°: nose = [0, cos 30°, −sin 30°].
        let c = c_nb_from_euler(Euler::new(0.0, FRAC_PI_6, FRAC_PI_2));
        let nose = Vector3::new(0.0, 3f64.sqrt() / 2.0, -0.5);
        assert!((c * fwd - nose).norm() < 1e-15);
        // Quaternion of a 90° yaw: [cos 45°, 0, 0, sin 45°].
        let q = q_nb_from_euler(Euler::new(0.0, 0.0, FRAC_PI_2));
        let h = FRAC_PI_4.cos();
        assert!((q.w - h).abs() < 1e-15 && (q.k - h).abs() < 1e-15);
        assert!(q.i.abs() < 1e-15 && q.j.abs() < 1e-15);
        // Rotation vector of a 90° yaw is [0, 0, π/2].
        assert!((rotvec_from_q(&q) - Vector3::new(0.0, 0.0, FRAC_PI_2)).norm() < 1e-15);
    }

    #[test]
    fn euler_dcm_matches_elementary_rotations() {
        // c_nb = Rz(ψ) Ry(θ) Rx(φ), elementary matrices typed by hand.
        let mut rng = Rng(1);
        for _ in 0..200 {
            let e = rng.euler();
            let (sf, cf) = e.roll.sin_cos();
            let (st, ct) = e.pitch.sin_cos();
            let (sp, cp) = e.yaw.sin_cos();
            let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cf, -sf, 0.0, sf, cf);
            let ry = Matrix3::new(ct, 0.0, st, 0.0, 1.0, 0.0, -st, 0.0, ct);
            let rz = Matrix3::new(cp, -sp, 0.0, sp, cp, 0.0, 0.0, 0.0, 1.0);
            // Products of O(1) terms: a few ulp.
            assert!(mat_close(&c_nb_from_euler(e), &(rz * ry * rx), 1e-15));
        }
    }

    #[test]
    fn seed_eq11_sign_error() {
        // Seed eq. (11) typed as printed; only element (2,2) (1-based) is
        // wrong, and as printed the matrix is not a rotation.
        let e = Euler::new(0.3, -0.2, 1.1);
        let (sf, cf) = e.roll.sin_cos();
        let (st, ct) = e.pitch.sin_cos();
        let (sp, cp) = e.yaw.sin_cos();
        let mut seed = Matrix3::new(
            cp * ct,
            cp * st * sf - sp * cf,
            cp * st * cf + sp * sf,
            sp * ct,
            sp * st * sf - cp * cf,
            sp * st * cf - cp * sf,
            -st,
            ct * sf,
            ct * cf,
        );
        assert!((seed.transpose() * seed - Matrix3::identity()).amax() > 0.1);
        let c = c_nb_from_euler(e);
        let diff = seed - c;
        for i in 0..3 {
            for j in 0..3 {
                if (i, j) != (1, 1) {
                    assert!(diff[(i, j)].abs() < 1e-15);
                }
            }
        }
        seed[(1, 1)] = sp * st * sf + cp * cf;
        assert!(mat_close(&seed, &c, 1e-15));
    }

    #[test]
    fn euler_round_trip_random() {
        // |pitch| ≤ 1.5 rad keeps cos θ ≥ 0.07, so angle recovery error is
        // ≲ ulp/cos θ ≈ 3e-15; allow 1e-13.
        let mut rng = Rng(42);
        for _ in 0..2000 {
            let e = rng.euler();
            let c = c_nb_from_euler(e);
            let back = euler_from_c_nb(&c);
            assert!(ang_diff(back.roll, e.roll) < 1e-13, "{e:?} {back:?}");
            assert!((back.pitch - e.pitch).abs() < 1e-13, "{e:?} {back:?}");
            assert!(ang_diff(back.yaw, e.yaw) < 1e-13, "{e:?} {back:?}");
            let bq = euler_from_q_nb(&q_nb_from_euler(e));
            assert!(ang_diff(bq.roll, e.roll) < 1e-13 && ang_diff(bq.yaw, e.yaw) < 1e-13);
            assert!((bq.pitch - e.pitch).abs() < 1e-13);
        }
    }

    #[test]
    fn gimbal_lock_is_finite_and_consistent() {
        for pitch in [FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2 - 1e-9, -FRAC_PI_2 + 1e-12] {
            for (roll, yaw) in [(0.3, 1.0), (-2.0, 2.5), (0.0, 0.0), (PI, -PI)] {
                let c = c_nb_from_euler(Euler::new(roll, pitch, yaw));
                let e = euler_from_c_nb(&c);
                assert!(e.roll.is_finite() && e.pitch.is_finite() && e.yaw.is_finite());
                assert!((e.pitch - pitch).abs() < 1e-8, "{e:?}");
                // Only ψ ∓ φ is observable; the DCM must be reproduced.
                // Elements of cos θ ≈ 1e-9 size plus ulp errors: 1e-14.
                assert!(mat_close(&c_nb_from_euler(e), &c, 1e-14), "{e:?}");
            }
        }
        // A matrix with |c31| slightly above 1 (rounding) must not give NaN.
        let mut c = c_nb_from_euler(Euler::new(0.0, FRAC_PI_2, 0.0));
        c[(2, 0)] = -1.0 - 1e-15;
        let e = euler_from_c_nb(&c);
        assert!(e.pitch.is_finite() && (e.pitch - FRAC_PI_2).abs() < 1e-7);
    }

    #[test]
    fn quaternion_dcm_round_trip_and_nalgebra_agreement() {
        let mut rng = Rng(7);
        for _ in 0..2000 {
            let e = rng.euler();
            let c = c_nb_from_euler(e);
            let q = q_from_dcm(&c);
            assert!(q.w >= 0.0);
            assert!(mat_close(&dcm_from_q(&q), &c, 1e-15));
            // Euler → quaternion directly agrees with the DCM route.
            let q2 = q_nb_from_euler(e);
            assert!((q2.coords - q.coords).amax() < 1e-15, "{q2:?} {q:?}");
            // nalgebra's independent implementation: same convention.
            assert!(mat_close(q.to_rotation_matrix().matrix(), &c, 1e-15));
            let v = Vector3::new(0.3, -1.2, 2.0);
            assert!((q * v - c * v).norm() < 1e-14);
        }
        // Shepperd branches: 180° rotations about each axis and a diagonal.
        for axis in [
            Vector3::x(),
            Vector3::y(),
            Vector3::z(),
            Vector3::new(1.0, -1.0, 1.0),
        ] {
            let rv = axis.normalize() * PI;
            let c = dcm_from_rotvec(&rv);
            let q = q_from_dcm(&c);
            assert!(q.w.abs() < 1e-15);
            assert!(mat_close(&dcm_from_q(&q), &c, 1e-15));
            let back = rotvec_from_dcm(&c);
            // ±axis·π are the same rotation.
            assert!((back - rv).norm() < 1e-14 || (back + rv).norm() < 1e-14);
        }
    }

    #[test]
    fn quaternion_product_composes_rotations() {
        let mut rng = Rng(99);
        for _ in 0..500 {
            let q_ab = q_nb_from_euler(rng.euler());
            let q_bc = q_nb_from_euler(rng.euler());
            let q_ac = q_mul(&q_ab, &q_bc);
            assert!(mat_close(
                &dcm_from_q(&q_ac),
                &(dcm_from_q(&q_ab) * dcm_from_q(&q_bc)),
                1e-15
            ));
            // Same as nalgebra's Hamilton product (up to sign).
            let n = q_ab * q_bc;
            assert!(
                (n.coords - q_ac.coords).amax() < 1e-15 || (n.coords + q_ac.coords).amax() < 1e-15
            );
        }
        let q = q_normalize(Quaternion::new(-2.0, 0.0, 0.0, 0.0));
        assert_eq!(q.coords, UnitQuaternion::identity().coords);
    }

    #[test]
    fn rotation_vector_maps() {
        let mut rng = Rng(2024);
        for i in 0..2000 {
            // Angles from 1e-12 to 3 rad, random axes.
            let axis = Vector3::new(
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            )
            .normalize();
            let ang = if i % 2 == 0 {
                10f64.powf(rng.uniform(-12.0, -2.0))
            } else {
                rng.uniform(0.0, 3.0)
            };
            let rv = axis * ang;
            // Matrix tolerance: intermediate terms b·[ρ×]² reach ≈ θ²/2 ≈ 4.5
            // (ulp 8.9e-16), so entries carry a few ulp of that: 4e-15.
            let tol = 4e-15;
            let c = dcm_from_rotvec(&rv);
            let q = q_from_rotvec(&rv);
            assert!(mat_close(&dcm_from_q(&q), &c, tol));
            // nalgebra's axis-angle constructor, independent code path.
            let na = UnitQuaternion::from_axis_angle(&nalgebra::Unit::new_normalize(axis), ang);
            assert!(mat_close(na.to_rotation_matrix().matrix(), &c, tol));
            // Log map: relative accuracy even for tiny angles.
            let back_q = rotvec_from_q(&q);
            let back_c = rotvec_from_dcm(&c);
            // Relative accuracy (a few ulp) at every angle, 1e-12 … 3 rad.
            assert!((back_q - rv).norm() <= 1e-15 * ang, "{ang}");
            // Via the DCM: entries are absolute-accurate (≈ 1e-16), so the
            // recovered vector is absolute-accurate.
            assert!((back_c - rv).norm() <= 1e-15, "{ang}");
            // Orthonormality of the exponential map (observed ≤ 1.5e-15).
            let ortho = (c.transpose() * c - Matrix3::identity()).amax();
            assert!(ortho < tol, "{ang} {ortho:e}");
        }
        // Exactly zero.
        assert_eq!(dcm_from_rotvec(&Vector3::zeros()), Matrix3::identity());
        assert_eq!(rotvec_from_q(&UnitQuaternion::identity()), Vector3::zeros());
        // Series accuracy at its worst point, just below the threshold, and
        // just above it: a z rotation is [[cos, −sin], [sin, cos]] (1 ulp).
        for t in [SMALL_ANGLE * (1.0 - 1e-12), SMALL_ANGLE * (1.0 + 1e-12)] {
            let c = dcm_from_rotvec(&Vector3::new(0.0, 0.0, t));
            assert!((c[(0, 0)] - t.cos()).abs() <= 2.3e-16);
            assert!((c[(1, 0)] - t.sin()).abs() <= 2e-19);
            assert!((c[(0, 1)] + t.sin()).abs() <= 2e-19);
            let q = q_from_rotvec(&Vector3::new(0.0, 0.0, t));
            // A few ulp of 5e-4 after the normalization.
            assert!((q.k - (0.5 * t).sin()).abs() <= 1e-18);
        }
        // Hand value: 90° about x maps y to z.
        let c = dcm_from_rotvec(&Vector3::new(FRAC_PI_2, 0.0, 0.0));
        assert!((c * Vector3::y() - Vector3::z()).norm() < 1e-15);
    }

    #[test]
    fn euler_rate_kinematics() {
        let mut rng = Rng(5);
        for _ in 0..500 {
            let e = rng.euler();
            let ed = Vector3::new(
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            );
            let w = body_rate_from_euler_rates(e, &ed);
            // Inverse map returns the Euler rates (cos θ ≥ 0.07: ≤ 1e-13).
            assert!((euler_rates_from_body_rate(e, &w) - ed).norm() < 1e-13);
            // Independent check: Ċ_nb = C_nb [ω_nb^b ×] (seed eq. 12), with
            // Ċ by a central difference of the Euler DCM (step 1e-6:
            // truncation ~1e-12, round-off ~1e-10).
            let dt = 1e-6;
            let shift = |s: f64| {
                c_nb_from_euler(Euler::new(
                    e.roll + s * ed.x,
                    e.pitch + s * ed.y,
                    e.yaw + s * ed.z,
                ))
            };
            let cdot = (shift(dt) - shift(-dt)) / (2.0 * dt);
            let c = c_nb_from_euler(e);
            assert!(mat_close(&cdot, &(c * skew(&w)), 1e-8));
        }
    }

    #[test]
    fn orthonormalize_removes_drift() {
        let c = c_nb_from_euler(Euler::new(0.4, 0.2, -1.0));
        let mut noisy = c;
        noisy[(0, 1)] += 1e-7;
        noisy[(2, 0)] -= 3e-8;
        let o = orthonormalize(&noisy);
        assert!((o.transpose() * o - Matrix3::identity()).amax() < 1e-15);
        // The correction is of the size of the perturbation.
        assert!(mat_close(&o, &c, 2e-7));
        assert!((o.determinant() - 1.0).abs() < 1e-15);
    }
}
