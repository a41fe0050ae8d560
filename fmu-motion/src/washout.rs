//! The classical washout (Schmidt & Conrad 1970, NASA CR-1601; Reid & Nahon 1985, UTIAS
//! Report 296): the aircraft's specific force and angular rate at the pilot become a platform
//! motion that stays inside the workspace and returns to neutral.
//!
//! Per channel, in SI units, with `f_ref = (0, 0, −g0)` the specific force of level flight:
//!
//! * **Scaling and limiting**: the acceleration cue `u = clamp(scale_trans·(f_b − f_ref),
//!   ±limit_trans)` and the rate cue `ω_s = clamp(scale_rot·w_ib_b, ±limit_rot)`, per axis.
//!   Scaling the departure from 1 g rather than f itself keeps level flight at neutral.
//! * **Translation**: `a_p = s²/(s² + 2ζωn s + ωn²) · s/(s + ωb) · u` per base axis (third-order
//!   high-pass), integrated twice to the platform's displacement
//!   `T = s/((s² + 2ζωn s + ωn²)(s + ωb)) · u`: a sustained cue leaves no displacement (a
//!   second-order high-pass alone would leave `u/ωn²`). The cue is taken as given in the base
//!   frame: the platform's small tilt is not fed back (L_IS ≈ I), so the channels stay separate.
//! * **Tilt coordination**: the sustained part of the horizontal cue, `ωn²/(s² + 2ζωn s + ωn²)`
//!   of `u_x`, `u_y`, is held by tilting the platform so that gravity gives it:
//!   `θ = asin(lp_x/g0)`, `φ = −asin(lp_y/g0)` (a pitch-up θ gives `f_x = g0 sin θ`, a roll φ
//!   gives `f_y = −g0 sin φ cos θ`), reached at no more than `tilt_rate_limit` so that the
//!   tilting itself stays below the canals' threshold.
//! * **Rotation**: the platform's Euler angles are `s/(s² + 2ζωn s + ωn²) · ω_s` (the
//!   high-passed rate, integrated), plus the tilt. Body rates are taken as Euler rates: the
//!   platform's angles stay small.

//!
//! **Defaults** (the variable table; sources in `docs/motion.md`): scale 0.5 on both
//! channels; translational high-pass ωn = 2.5 rad/s, ζ = 1, ωb = 0.25 rad/s; tilt low-pass
//! ωn = 5 rad/s, ζ = 1, at most 3 °/s (the tilt-rate threshold of Groen & Bles 2004,
//! J. Vestibular Research 14(5)); rotational high-pass ωn = 1 rad/s, ζ = 1. Apart from the tilt
//! rate they are this project's choices, of the order a classical washout is tuned to: the
//! parameter tables of Reid & Nahon (1985) and the studies after it could not be consulted, and
//! none is transcribed. With them a 3-s roll-out is washed back above the canals' threshold,
//! so the pilot on the platform gets no leans (see the docs for why, and the ωn that does).

use nalgebra::{Vector2, Vector3};
use serde::{Deserialize, Serialize};

use crate::lti::Bank;

/// Standard gravity, m/s²: the specific force of the pilot sitting level on the platform.
pub const G0: f64 = 9.806_65;

/// The washout's parameters, SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub scale_trans: f64,
    pub scale_rot: f64,
    /// m/s², per axis, after scaling.
    pub limit_trans: f64,
    /// rad/s, per axis, after scaling.
    pub limit_rot: f64,
    pub hp_trans_wn: f64,
    pub hp_trans_zeta: f64,
    pub hp_trans_wb: f64,
    pub lp_tilt_wn: f64,
    pub lp_tilt_zeta: f64,
    /// rad/s.
    pub tilt_rate_limit: f64,
    pub hp_rot_wn: f64,
    pub hp_rot_zeta: f64,
}

impl Params {
    /// Denominator of the translational filters, (s² + 2ζωn s + ωn²)(s + ωb).
    pub fn trans_den(&self) -> [f64; 3] {
        let (w, z, b) = (self.hp_trans_wn, self.hp_trans_zeta, self.hp_trans_wb);
        [w * w * b, w * w + 2.0 * z * w * b, 2.0 * z * w + b]
    }
    fn second_order(wn: f64, zeta: f64) -> [f64; 2] {
        [wn * wn, 2.0 * zeta * wn]
    }
}

/// The platform motion the washout asks for, in the base frame (see the crate docs).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Command {
    /// Displacement of the platform's centroid from neutral, m.
    pub pos: Vector3<f64>,
    pub vel: Vector3<f64>,
    pub acc: Vector3<f64>,
    /// Roll, pitch, yaw, rad.
    pub euler: Vector3<f64>,
    /// Their rates, rad/s.
    pub euler_rate: Vector3<f64>,
}

/// `asin y`: for |y| ≤ 1/32 (a tilt below 1.8°, where a washout's platform mostly is) from
/// its series to y⁹, whose first term left out, 63/2816·y¹¹, is below 2.1e-17 of the result;
/// beyond, the standard library's.
#[inline]
fn asin(y: f64) -> f64 {
    if y.abs() > 1.0 / 32.0 {
        return y.asin();
    }
    let y2 = y * y;
    y + y * y2 * (1.0 / 6.0 + y2 * (3.0 / 40.0 + y2 * (5.0 / 112.0 + y2 * (35.0 / 1152.0))))
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Washout {
    p: Params,
    /// Translation: states (z, z', z'') of s/den per axis; the displacement is z'.
    trans: Bank<3, 3>,
    /// Tilt-coordination low-pass of u_x, u_y.
    tilt_lp: Bank<2, 2>,
    /// Rotation: states (z, z') of s/den per axis; the angle is z'.
    rot: Bank<2, 3>,
    /// The rate-limited tilt (roll, pitch), rad, and its rate over the last step.
    tilt: Vector2<f64>,
    tilt_rate: Vector2<f64>,
}

impl Washout {
    fn cues(p: &Params, f_b: Vector3<f64>, w_b: Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let f_ref = Vector3::new(0.0, 0.0, -G0);
        let lt = p.limit_trans;
        let lr = p.limit_rot;
        (
            ((f_b - f_ref) * p.scale_trans).map(|x| x.clamp(-lt, lt)),
            (w_b * p.scale_rot).map(|x| x.clamp(-lr, lr)),
        )
    }

    /// The tilt that holds the horizontal cue `lp` with gravity: (roll, pitch).
    fn tilt_target(lp: Vector2<f64>) -> Vector2<f64> {
        let s = |x: f64| asin((x / G0).clamp(-1.0, 1.0));
        Vector2::new(-s(lp.y), s(lp.x))
    }

    /// The washout in the steady state of the signals `f_b`, `w_b` (a flight already under way
    /// has no platform motion left to wash out; its tilt is already held).
    pub fn new(p: Params, f_b: Vector3<f64>, w_b: Vector3<f64>) -> Washout {
        let (u, w) = Washout::cues(&p, f_b, w_b);
        let uh = Vector2::new(u.x, u.y);
        let tilt_lp = Bank::steady(Params::second_order(p.lp_tilt_wn, p.lp_tilt_zeta), uh);
        let tilt = Washout::tilt_target(uh);
        Washout {
            trans: Bank::steady(p.trans_den(), u),
            tilt_lp,
            rot: Bank::steady(Params::second_order(p.hp_rot_wn, p.hp_rot_zeta), w),
            tilt,
            tilt_rate: Vector2::zeros(),
            p,
        }
    }

    /// Advances by `h` to the signals at its end.
    #[inline]
    pub fn step(&mut self, f_b: Vector3<f64>, w_b: Vector3<f64>, h: f64) {
        let (u, w) = Washout::cues(&self.p, f_b, w_b);
        // The three banks are always retimed together: the first one's step is theirs.
        if self.trans.step_size() != h {
            self.trans.retime(h);
            self.tilt_lp.retime(h);
            self.rot.retime(h);
        }
        self.trans.advance(u, h);
        self.tilt_lp.advance(Vector2::new(u.x, u.y), h);
        self.rot.advance(w, h);
        let lp = self.tilt_lp.state(0) * self.p.lp_tilt_wn.powi(2);
        let max = self.p.tilt_rate_limit * h;
        let d = (Washout::tilt_target(lp) - self.tilt).map(|x| x.clamp(-max, max));
        self.tilt += d;
        self.tilt_rate = d / h;
    }

    /// What the platform is asked to do now.
    pub fn command(&self) -> Command {
        let angle = self.rot.state(1);
        let rate = self.rot.top();
        Command {
            pos: self.trans.state(1),
            vel: self.trans.state(2),
            acc: self.trans.top(),
            euler: angle + Vector3::new(self.tilt.x, self.tilt.y, 0.0),
            euler_rate: rate + Vector3::new(self.tilt_rate.x, self.tilt_rate.y, 0.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn defaults() -> Params {
        Params {
            scale_trans: 1.0,
            scale_rot: 1.0,
            limit_trans: 100.0,
            limit_rot: 10.0,
            hp_trans_wn: 2.5,
            hp_trans_zeta: 1.0,
            hp_trans_wb: 0.25,
            lp_tilt_wn: 5.0,
            lp_tilt_zeta: 1.0,
            tilt_rate_limit: 3f64.to_radians(),
            hp_rot_wn: 1.0,
            hp_rot_zeta: 1.0,
        }
    }

    #[test]
    fn the_tilt_s_arcsine_is_the_standard_library_s_to_one_ulp() {
        let ulps = |a: f64, b: f64| (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs();
        let mut worst = 0;
        for k in -500_000..=500_000 {
            let y = k as f64 * (1.0 / 32.0 / 500_000.0);
            worst = worst.max(ulps(asin(y), y.asin()));
        }
        assert!(worst <= 1, "{worst} ulp");
        assert!(asin(-0.0).is_sign_negative());
        assert_eq!(asin(0.5), 0.5f64.asin());
        assert!(asin(f64::NAN).is_nan());
    }

    #[test]
    fn level_flight_is_neutral_and_a_constant_roll_rate_washes_out() {
        let level = Vector3::new(0.0, 0.0, -G0);
        let mut w = Washout::new(defaults(), level, Vector3::zeros());
        assert_eq!(w.command(), Command::default());
        // 5°/s of roll for 30 s: the angle s/(s+1)² · (5°/s)/s peaks at 5°/s · 1/(ωn e) and
        // decays; after 30 s it is e^{−30}·30 of that. The first step ramps the rate in over
        // 0.01 s (first-order hold), which moves the peak by O(h²): 1e-4 covers it.
        let p = 5f64.to_radians();
        let mut peak: f64 = 0.0;
        for _ in 0..3000 {
            w.step(level, Vector3::new(p, 0.0, 0.0), 0.01);
            peak = peak.max(w.command().euler.x);
        }
        let want = p / std::f64::consts::E;
        assert!((peak - want).abs() < 1e-4 * want, "{peak} vs {want}");
        assert!(w.command().euler.x.abs() < 1e-9);
    }
}
