//! Strapdown inertial navigation on the rotating WGS-84 ellipsoid, in the free-azimuth
//! (wander) frame `w` of [`Position`] so that nothing is singular at the poles.
//!
//! One update per IMU interval, from the angle and velocity increments `Δθ`, `Δv` of that
//! interval (Savage, "Strapdown Analytics", ch. 7 and 19; Groves §5.5; Titterton & Weston
//! §11.2):
//! 1. coning: `α = Δθ + (Δθ_prev × Δθ)/12`; sculling and rotation:
//!    `Δv_b = Δv + (α × Δv)/2 + (Δθ_prev × Δv + Δv_prev × Δθ)/12`;
//! 2. the frame rotation over the interval, `ζ = ω_iw^w Δt` at mid-interval;
//! 3. velocity: `v_w += (I − [ζ×]/2) C_wb Δv_b + (g_w − (2ω_ie^w + ω_ew^w) × v_w) Δt`, the
//!    gravity and Coriolis terms at mid-interval (Groves eq. 5.54 in `w`);
//! 4. attitude: `q_wb ← q(−ζ) ⊗ q_wb ⊗ q(α)` (exact exponentials);
//! 5. position: `C_ew ← C_ew · exp([ω_ew^w(v̄) Δt ×])`, `h −= v̄_D Δt`, with the mean velocity.

use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::attitude::{Euler, euler_from_c_nb, q_from_rotvec};
use crate::ecef::Llh;
use crate::gravity::GravityModel;
use crate::position::Position;

/// The navigation state and the memory of the last interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Strapdown {
    /// Position (pole-safe).
    pub pos: Position,
    /// Velocity w.r.t. the earth, resolved in `w`.
    pub v_w: Vector3<f64>,
    /// Body (FRD) → `w`.
    pub q_wb: UnitQuaternion<f64>,
    /// The gravity model removed from the specific force.
    pub gravity: GravityModel,
    /// Apply the coning and sculling corrections (off only to show what they are worth).
    pub coning: bool,
    prev: Option<(Vector3<f64>, Vector3<f64>)>,
    /// Velocity change over the previous interval, to extrapolate to mid-interval.
    dv_w_prev: Vector3<f64>,
}

impl Strapdown {
    /// Aligned at a position with an NED velocity and a 3-2-1 attitude; `w` starts as NED.
    pub fn new(llh: Llh, v_n: Vector3<f64>, euler: Euler, gravity: GravityModel) -> Strapdown {
        Strapdown {
            pos: Position::from_llh(llh),
            v_w: v_n,
            q_wb: crate::attitude::q_nb_from_euler(euler),
            gravity,
            coning: true,
            prev: None,
            dv_w_prev: Vector3::zeros(),
        }
    }

    /// One IMU interval of `dt` seconds with increments `dtheta` (rad) and `dvel` (m/s).
    pub fn update(&mut self, dtheta: &Vector3<f64>, dvel: &Vector3<f64>, dt: f64) {
        let (alpha, dv_b) = match (self.coning, self.prev) {
            (true, Some((dth_p, dv_p))) => (
                dtheta + dth_p.cross(dtheta) / 12.0,
                dvel + 0.5 * dtheta.cross(dvel) + (dth_p.cross(dvel) + dv_p.cross(dtheta)) / 12.0,
            ),
            _ => (*dtheta, dvel + 0.5 * dtheta.cross(dvel)),
        };
        self.prev = Some((*dtheta, *dvel));

        // Mid-interval state: velocity extrapolated from the last change, height by v_D.
        let v_mid = self.v_w + 0.5 * self.dv_w_prev;
        let mut mid = self.pos;
        mid.step(
            &(0.5 * dt * self.pos.transport_rate_w(&v_mid)),
            -0.5 * dt * v_mid.z,
        );
        let w_ie = mid.earth_rate_w();
        let w_ew = mid.transport_rate_w(&v_mid);
        let zeta = (w_ie + w_ew) * dt;

        let f_w = self.q_wb * dv_b;
        let dv_w = f_w - 0.5 * zeta.cross(&f_w)
            + (mid.gravity_w(self.gravity) - (2.0 * w_ie + w_ew).cross(&v_mid)) * dt;
        let v_old = self.v_w;
        self.v_w += dv_w;
        self.dv_w_prev = dv_w;

        self.q_wb = q_from_rotvec(&-zeta) * self.q_wb * q_from_rotvec(&alpha);
        self.q_wb.renormalize_fast();

        let v_mean = 0.5 * (v_old + self.v_w);
        let theta = mid.transport_rate_w(&v_mean) * dt;
        self.pos.step(&theta, -v_mean.z * dt);
    }

    /// Geodetic position.
    pub fn llh(&self) -> Llh {
        self.pos.to_llh()
    }

    /// Velocity in NED.
    pub fn v_n(&self) -> Vector3<f64> {
        self.pos.c_nw() * self.v_w
    }

    /// Attitude of the body w.r.t. NED.
    pub fn euler(&self) -> Euler {
        euler_from_c_nb(&(self.pos.c_nw() * self.q_wb.to_rotation_matrix().into_inner()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::attitude::c_nb_from_euler;
    use crate::gravity::gravity_n;
    use crate::rates::{earth_rate_n, transport_rate_n};

    /// At rest on the earth the IMU measures only earth rate and the reaction to gravity; a
    /// perfect mechanization must stay where it is.
    #[test]
    fn stationary_stays_put() {
        let llh = Llh::new(0.9, -0.002, 50.0);
        let e = Euler::new(0.0, 0.0, 0.3);
        let c_bn = c_nb_from_euler(e).transpose();
        let w_b = c_bn * earth_rate_n(llh.lat);
        let f_b = -(c_bn * gravity_n(GravityModel::Wgs84, llh.lat, llh.h));
        let mut s = Strapdown::new(llh, Vector3::zeros(), e, GravityModel::Wgs84);
        let dt = 0.01;
        for _ in 0..60_000 {
            s.update(&(w_b * dt), &(f_b * dt), dt);
        }
        let end = s.llh();
        // 10 minutes: rounding alone, which the vertical channel amplifies by cosh(√2 ω_s t) ≈ 1.2.
        assert!(
            (end.lat - llh.lat).abs() * 6.4e6 < 1e-6,
            "{}",
            end.lat - llh.lat
        );
        assert!((end.h - llh.h).abs() < 1e-6, "{}", end.h - llh.h);
        let yaw_err = s.euler().yaw - 0.3;
        // 60 000 updates of a few rounding errors each.
        assert!(yaw_err.abs() < 1e-10, "{yaw_err}");
    }

    /// Level flight east at constant velocity: the body turns with the NED frame.
    #[test]
    fn constant_velocity_flight_keeps_attitude() {
        let llh = Llh::new(0.9, 0.0, 10_000.0);
        let v_n = Vector3::new(0.0, 200.0, 0.0);
        let e = Euler::new(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        let c_bn = c_nb_from_euler(e).transpose();
        let w_in = earth_rate_n(llh.lat) + transport_rate_n(llh.lat, llh.h, &v_n);
        let w_ie = earth_rate_n(llh.lat);
        let w_en = transport_rate_n(llh.lat, llh.h, &v_n);
        let g = gravity_n(GravityModel::Wgs84, llh.lat, llh.h);
        let f_n = (2.0 * w_ie + w_en).cross(&v_n) - g;
        let mut s = Strapdown::new(llh, v_n, e, GravityModel::Wgs84);
        // One step only: the signals are those at the start; the velocity must not change.
        let dt = 0.01;
        s.update(&(c_bn * w_in * dt), &(c_bn * f_n * dt), dt);
        assert!((s.v_n() - v_n).norm() < 1e-9, "{}", s.v_n() - v_n);
        assert!((s.euler().yaw - e.yaw).abs() < 1e-12 && s.euler().pitch.abs() < 1e-12);
    }
}
