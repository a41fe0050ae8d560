//! What a pilot's vestibular organs tell them, in the head frame (FRD; the head is taken at the
//! point whose specific force and rate are given, upright in the seat).
//!
//! * **Semicircular canals** with adaptation (Rader, Oman & Merfeld 2009, *Exp Brain Res*
//!   196: the canal time constant τ_c = 5.7 s and the adaptation time constant τ_a = 80 s), per
//!   axis: `ω_c = τ_c s/(τ_c s + 1) · τ_a s/(τ_a s + 1) · ω`. A rate whose canal signal stays
//!   below the perception threshold is not felt: `felt_w = ω_c` where `|ω_c| ≥ threshold`,
//!   else 0, per axis.
//! * **Otoliths** (Young & Meiry 1968, *Aerospace Medicine* 39: τ_a = 13.2 s, τ_L = 5.33 s,
//!   τ_s = 0.66 s), per axis, with unit static gain so that `felt_f` is in m/s²:
//!   `felt_f = (1 + τ_a s)/((1 + τ_L s)(1 + τ_s s)) · f`.
//! * **Perceived tilt**: a perceived down direction `γ` in the head frame (at rest
//!   `(−sin θ, sin φ cos θ, cos φ cos θ)`) turned by the felt rotation and drawn towards the
//!   otoliths' down, `−felt_f/g0`, with the time constant τ_tilt (the canal–otolith
//!   interaction of Mayne 1974): `γ' = γ × felt_w + (−felt_f/g0 − γ)/τ_tilt`. The perceived
//!   roll and pitch are `atan2(γ_y, γ_z)` and `atan2(−γ_x, √(γ_y² + γ_z²))`; only γ's direction
//!   counts, so a coordinated turn's 1/cos φ g is felt as upright.
//!
//! A roll made below the canals' threshold is therefore not perceived, and a coordinated turn
//! gives the otoliths nothing to correct; rolling back briskly to level is felt as a roll the
//! other way: the leans.

use nalgebra::{UnitQuaternion, Vector3, Vector6};
use serde::{Deserialize, Serialize};

use crate::lti::Bank;
use crate::washout::G0;

/// The Young–Meiry otolith time constants, s.
pub const OTOLITH_TAU_A: f64 = 13.2;
pub const OTOLITH_TAU_L: f64 = 5.33;
pub const OTOLITH_TAU_S: f64 = 0.66;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// s.
    pub canal_tau: f64,
    /// s.
    pub adaptation_tau: f64,
    /// rad/s.
    pub canal_threshold: f64,
    /// s.
    pub tilt_tau: f64,
}

/// Which pilot: the one in the aircraft or the one on the platform.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Seat {
    Aircraft = 0,
    Platform = 1,
}

/// What the pilots feel: (specific force, rate) in the head frame, per [`Seat`].
pub type Stimuli = [(Vector3<f64>, Vector3<f64>); 2];

/// Both pilots' vestibular states, with the same parameters: one filter bank per organ holds
/// the three axes of both (columns 0–2 the aircraft's, 3–5 the platform's).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Pilots {
    p: Params,
    /// (z, z') of s²/((s + 1/τ_c)(s + 1/τ_a)) per axis: the canal signal is z''.
    canals: Bank<2, 6>,
    /// (z, z') of 1/((s + 1/τ_L)(s + 1/τ_s)) per axis: the otolith signal is
    /// (z + τ_a z')/(τ_L τ_s).
    otoliths: Bank<2, 6>,
    /// The perceived down direction per seat (not normalized: only its direction is used).
    down: [Vector3<f64>; 2],
    /// e^{−h/τ_tilt} and the h it and the banks are for (NaN: none yet).
    decay: (f64, f64),
    felt_w: Vector6<f64>,
    felt_f: Vector6<f64>,
}

fn stack(
    x: &Stimuli,
    pick: impl Fn(&(Vector3<f64>, Vector3<f64>)) -> Vector3<f64>,
) -> Vector6<f64> {
    let (a, b) = (pick(&x[0]), pick(&x[1]));
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

impl Pilots {
    fn canal_den(p: &Params) -> [f64; 2] {
        let (a, b) = (1.0 / p.canal_tau, 1.0 / p.adaptation_tau);
        [a * b, a + b]
    }
    const OTOLITH_DEN: [f64; 2] = [
        1.0 / (OTOLITH_TAU_L * OTOLITH_TAU_S),
        1.0 / OTOLITH_TAU_L + 1.0 / OTOLITH_TAU_S,
    ];

    /// Pilots who have felt the constant `stimuli` for long: adapted, their perceived
    /// vertical that of their specific force.
    pub fn new(p: Params, stimuli: &Stimuli) -> Pilots {
        let mut pilots = Pilots {
            canals: Bank::steady(Pilots::canal_den(&p), stack(stimuli, |s| s.1)),
            otoliths: Bank::steady(Pilots::OTOLITH_DEN, stack(stimuli, |s| s.0)),
            down: [Vector3::zeros(); 2],
            decay: (f64::NAN, f64::NAN),
            felt_w: Vector6::zeros(),
            felt_f: Vector6::zeros(),
            p,
        };
        pilots.sense();
        for seat in [Seat::Aircraft, Seat::Platform] {
            pilots.down[seat as usize] = pilots.felt_f(seat) * (-1.0 / G0);
        }
        pilots
    }

    fn sense(&mut self) {
        let th = self.p.canal_threshold;
        self.felt_w = self
            .canals
            .top()
            .map(|x| if x.abs() >= th { x } else { 0.0 });
        let o = &self.otoliths;
        self.felt_f = (o.state(0) + o.state(1) * OTOLITH_TAU_A) * Pilots::OTOLITH_DEN[0];
    }

    /// Advances by `h` to the `stimuli` at its end.
    #[inline]
    pub fn step(&mut self, stimuli: &Stimuli, h: f64) {
        if self.decay.1 != h {
            self.canals.retime(h);
            self.otoliths.retime(h);
            self.decay = ((-h / self.p.tilt_tau).exp(), h);
        }
        self.canals.advance(stack(stimuli, |s| s.1), h);
        self.otoliths.advance(stack(stimuli, |s| s.0), h);
        let felt_before = self.felt_w;
        self.sense();
        for seat in [Seat::Aircraft, Seat::Platform] {
            let k = 3 * seat as usize;
            // The perceived down turns by the felt rotation (its mean over the step, as a
            // rotation vector: a vector fixed in space seen from a head turning at ω turns
            // at −ω) and then relaxes towards the otoliths' down.
            let turn = (felt_before + self.felt_w).fixed_rows::<3>(k) * (-0.5 * h);
            let down = &mut self.down[seat as usize];
            if turn != Vector3::zeros() {
                *down = UnitQuaternion::from_scaled_axis(turn) * *down;
            }
            let target = self.felt_f.fixed_rows::<3>(k) * (-1.0 / G0);
            *down = target + (*down - target) * self.decay.0;
        }
    }

    /// The specific force the otoliths signal, m/s².
    pub fn felt_f(&self, seat: Seat) -> Vector3<f64> {
        self.felt_f.fixed_rows::<3>(3 * seat as usize).into()
    }

    /// The rate the canals signal above threshold (0 below), rad/s.
    pub fn felt_w(&self, seat: Seat) -> Vector3<f64> {
        self.felt_w.fixed_rows::<3>(3 * seat as usize).into()
    }

    /// Perceived (roll, pitch), rad.
    pub fn tilt(&self, seat: Seat) -> (f64, f64) {
        let d = &self.down[seat as usize];
        (d.y.atan2(d.z), (-d.x).atan2(d.y.hypot(d.z)))
    }

    /// Whether the canals signal no rotation on any axis.
    pub fn still(&self, seat: Seat) -> bool {
        self.felt_w(seat) == Vector3::zeros()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> Params {
        Params {
            canal_tau: 5.7,
            adaptation_tau: 80.0,
            canal_threshold: 2f64.to_radians(),
            tilt_tau: 30.0,
        }
    }

    /// The pilot in the aircraft feeling `f`, `w`; the one on the platform at rest, level.
    fn alone(f: Vector3<f64>, w: Vector3<f64>) -> Pilots {
        Pilots::new(
            params(),
            &[(f, w), (Vector3::new(0.0, 0.0, -G0), Vector3::zeros())],
        )
    }

    #[test]
    fn a_pilot_at_rest_feels_one_g_upright_and_a_static_tilt_as_a_tilt() {
        let level = alone(Vector3::new(0.0, 0.0, -G0), Vector3::zeros());
        assert_eq!(level.tilt(Seat::Aircraft), (0.0, 0.0));
        assert!((level.felt_f(Seat::Aircraft).z + G0).abs() < 1e-12);
        assert!(level.still(Seat::Aircraft));
        // Rolled 20°, pitched 10°, for long: f_b = g(sin θ, −sin φ cos θ, −cos φ cos θ).
        let (r, p) = (20f64.to_radians(), 10f64.to_radians());
        let f = Vector3::new(p.sin(), -r.sin() * p.cos(), -r.cos() * p.cos()) * G0;
        let (pr, pp) = alone(f, Vector3::zeros()).tilt(Seat::Aircraft);
        assert!((pr - r).abs() < 1e-12 && (pp - p).abs() < 1e-12);
    }

    #[test]
    fn a_supra_threshold_roll_is_perceived_and_a_sub_threshold_roll_is_not() {
        let f = Vector3::new(0.0, 0.0, -G0);
        // 30° at 1°/s: the canals' signal never reaches 2°/s.
        let mut slow = alone(f, Vector3::zeros());
        // 30° in 1 s: felt nearly in full (the canal loses 1 − (1 − e^{−1/5.7})·5.7 ≈ 8 %).
        let mut fast = slow.clone();
        let (h, deg) = (0.01, 1f64.to_radians());
        let rest = (f, Vector3::zeros());
        for _ in 0..3000 {
            slow.step(&[(f, Vector3::new(deg, 0.0, 0.0)), rest], h);
        }
        assert_eq!(slow.tilt(Seat::Aircraft).0, 0.0);
        for _ in 0..100 {
            fast.step(&[(f, Vector3::new(30.0 * deg, 0.0, 0.0)), rest], h);
        }
        let felt = fast.tilt(Seat::Aircraft).0.to_degrees();
        // The other seat, at rest throughout, felt nothing.
        assert_eq!(fast.tilt(Seat::Platform), (0.0, 0.0));
        // The canal's integral over the roll, 30°·5.7·(1 − e^{−1/5.7}), less the otoliths'
        // 1/30 s⁻¹ pull over one second: 27.5° to within a degree.
        let want = 30.0 * 5.7 * (1.0 - (-1.0f64 / 5.7).exp());
        assert!((felt - want).abs() < 1.0, "{felt} vs {want}");
    }
}
