//! The fitting of a phase into Chebyshev segments: the [`Builder`].
//!
//! Per segment:
//! 1. position: the n-vector and height from the leg's NED velocity by Picard iteration on the
//!    Chebyshev points (ṅ = v_N/(R_N+h)·u_N + v_E/(R_E+h)·u_E, ḣ = −v_D; no division by cos L),
//!    or, on a great-circle leg, Vincenty's direct solution of the WGS-84 geodesic;
//! 2. attitude from the flight path: yaw along the ground track, pitch the flight-path angle,
//!    roll from the turn rate (tan φ = V ψ̇ / g);
//! 3. the IMU signals from the series' derivatives, in the earth frame where nothing is
//!    singular: `[ω_eb^b ×] = C_be Ċ_eb`, `ω_ib^b = ω_eb^b + C_be ω_ie^e` and
//!    `f_b = C_be (v̇_e − g_e + 2 ω_ie^e × v_e)` (Groves eqs. 2.56, 5.36);
//! 4. the increments as the exact integrals of the fitted rates.
//!
//! A segment whose series have not converged to rounding is split in two.
//!
//! It must not know legs or waypoints: it fits the phases it is given.

use std::f64::consts::PI;

use nalgebra::{Matrix3, Vector3};
use schuler_nav::attitude::{Euler, c_nb_from_euler, euler_from_c_nb, q_from_dcm};
use schuler_nav::ecef::{c_en, wrap_pi};
use schuler_nav::gravity::{GravityModel, gravity_magnitude, gravity_n};
use schuler_nav::radii::radii;
use schuler_nav::rates::{lat_lon_rates, w_in_n};
use schuler_nav::wgs84::OMEGA_IE;

use super::geometry::{lat_lon, n_vector};
use super::phases::{Attitude, Kinematics, MIN_SEGMENT, Phase, State};
use crate::cheb::{self, Fitter, Series};
use crate::ranges::check_alt;
use crate::trajectory::{Segment, group, out};

/// A segment is split until the last two coefficients of its position, velocity and attitude
/// series are below this, relative to the series' size.
const CONVERGED: f64 = 1e-14;

/// cos L below which a diverging leg is said to have met a pole (within 0.5° of it).
const POLE_COS_LAT: f64 = 0.0087;
/// Below this |latitude| a segment stores latitude and longitude directly.
const GEOGRAPHIC_LAT: f64 = 89.0 * PI / 180.0;
/// Beyond this |pitch| a segment's Euler angles come from its quaternion.
const EULER_PITCH_LIMIT: f64 = 60.0 * PI / 180.0;

/// ṅ for an NED velocity. Finite everywhere but exactly at a pole, where a velocity given in
/// NED has no meaning; great-circle legs do not use it.
fn n_rate(n: &Vector3<f64>, h: f64, v_n: &Vector3<f64>) -> Vector3<f64> {
    let n = n.normalize();
    let rho = n.x.hypot(n.y);
    let (cos_lon, sin_lon) = if rho > 0.0 {
        (n.x / rho, n.y / rho)
    } else {
        (1.0, 0.0)
    };
    let sin_lat = n.z;
    let u_north = Vector3::new(-sin_lat * cos_lon, -sin_lat * sin_lon, rho);
    let u_east = Vector3::new(-sin_lon, cos_lon, 0.0);
    let (r_n, r_e) = radii(sin_lat.atan2(rho));
    u_north * (v_n.x / (r_n + h)) + u_east * (v_n.y / (r_e + h))
}

pub(super) struct Builder {
    pub(super) fitter: Fitter,
    pub(super) nodes: [f64; cheb::N + 1],
    pub(super) gravity: GravityModel,
    pub(super) segments: Vec<Segment>,
}

const NP: usize = cheb::N + 1;

/// Values at the nodes of one segment, from τ = +1 down to −1.
struct NodeValues {
    n: [Vector3<f64>; NP],
    h: [f64; NP],
    v_n: [Vector3<f64>; NP],
    attitude: [Attitude; NP],
}

impl Builder {
    fn fit(&self, f: impl Fn(usize) -> f64) -> Series {
        self.fitter.fit(&std::array::from_fn(f))
    }

    /// Whether the series are resolved to rounding. Near a pole the NED-based values carry
    /// rounding noise growing as 1/cos L (`rho_min` is the smallest cos L of the nodes), which
    /// no split can remove: the bar is raised to that noise there.
    /// The series come in groups, the components of one vector or matrix, whose rounding is
    /// that of the largest: a velocity component passing zero carries the noise of the
    /// speed.
    fn converged(groups: &[&[Series]], rho_min: f64) -> bool {
        let bar = CONVERGED.max(32.0 * f64::EPSILON / rho_min.max(f64::MIN_POSITIVE));
        groups.iter().all(|group| {
            let scale = group
                .iter()
                .flat_map(|s| s.0.iter())
                .fold(0.0f64, |m, c| m.max(c.abs()));
            group.iter().all(|s| {
                let tail = s.0[cheb::N - 1].abs() + s.0[cheb::N].abs();
                // Unit vectors, direction cosines and m/s: 1 is the floor of every scale.
                tail <= bar * scale.max(1.0)
            })
        })
    }

    /// Position, velocity and turn rate at the nodes of [t0, t0 + len] of `phase`.
    fn node_values(
        &self,
        phase: &Phase,
        start: &State,
        tau0: f64,
        len: f64,
    ) -> Result<NodeValues, String> {
        let time = |j: usize| tau0 + (self.nodes[j] + 1.0) * 0.5 * len;
        let kin: [Kinematics; NP] = std::array::from_fn(|j| phase.at(time(j)));
        let v_n = std::array::from_fn(|j| kin[j].v_n);
        let attitude = std::array::from_fn(|j| kin[j].attitude);
        if kin[0].llh.is_some() {
            let llh = |j: usize| kin[j].llh.expect("geodesic phase");
            return Ok(NodeValues {
                n: std::array::from_fn(|j| n_vector(llh(j).0, llh(j).1)),
                h: std::array::from_fn(|j| llh(j).2),
                v_n,
                attitude,
            });
        }
        // Picard iteration: y(τ) = y(−1) + (len/2) ∫_{−1}^{τ} F(y) dτ, from y ≡ y(−1).
        let mut n = [start.n; NP];
        let mut h = [start.h; NP];
        for _ in 0..40 {
            let rates: [Vector3<f64>; NP] = std::array::from_fn(|j| n_rate(&n[j], h[j], &v_n[j]));
            let half = 0.5 * len;
            let ints: [Series; 4] = std::array::from_fn(|k| {
                let s = if k < 3 {
                    self.fit(|j| rates[j][k])
                } else {
                    self.fit(|j| -v_n[j].z)
                };
                s.integral().scaled(half)
            });
            let mut change = 0.0f64;
            for j in 0..NP {
                let tau = self.nodes[j];
                let n_new =
                    start.n + Vector3::new(ints[0].eval(tau), ints[1].eval(tau), ints[2].eval(tau));
                let h_new = start.h + ints[3].eval(tau);
                change = change
                    .max((n_new - n[j]).amax())
                    .max((h_new - h[j]).abs() * 1e-7);
                n[j] = n_new;
                h[j] = h_new;
            }
            // A few ulp of the unit vector's components: rounding can keep the last one
            // flickering.
            if change <= 4.0 * f64::EPSILON {
                return Ok(NodeValues {
                    n: n.map(|v| v.normalize()),
                    h,
                    v_n,
                    attitude,
                });
            }
        }
        // A leg that holds a north/east velocity has no direction at a pole: the iteration
        // diverges as cos L → 0 there. Say so, and what crosses a pole.
        let rho = n
            .iter()
            .chain([&start.n])
            .map(|v| v.x.hypot(v.y))
            .fold(f64::INFINITY, f64::min);
        if rho < POLE_COS_LAT {
            let (lat, _) = lat_lon(&start.n);
            return Err(format!(
                "reaches the {} pole near t = {} s (latitude {:.3}°): a leg that holds its \
                 north/east velocity (cruise, turn, climb, speed) has no direction at a pole; \
                 cross it with a `great_circle` leg",
                if lat > 0.0 { "north" } else { "south" },
                start.t + tau0,
                lat.to_degrees(),
            ));
        }
        Err(format!(
            "the trajectory does not converge near t = {} s",
            start.t + tau0
        ))
    }

    /// Builds the segment [tau0, tau0 + len] of `phase`, splitting it when needed.
    pub(super) fn segment(
        &mut self,
        phase: &Phase,
        state: &mut State,
        tau0: f64,
        len: f64,
    ) -> Result<(), String> {
        let nv = self.node_values(phase, state, tau0, len)?;
        // Attitude, the course unwrapped from the segment start (node N) on.
        let mut course = [0.0; NP];
        let mut bank = [0.0; NP];
        let mut prev = state.yaw;
        let mut euler = [[0.0; 3]; NP];
        let mut quat = [[0.0; 4]; NP];
        let mut prev_q = state.q;
        let mut c_eb = [Matrix3::zeros(); NP];
        let mut v_e = [Vector3::zeros(); NP];
        let mut llh = [(0.0, 0.0, 0.0); NP];
        for j in (0..NP).rev() {
            let v = nv.v_n[j];
            let (lat, lon) = lat_lon(&nv.n[j]);
            llh[j] = (lat, lon, nv.h[j]);
            let ground = v.x.hypot(v.y);
            let (chi, gamma, mu) = match nv.attitude[j] {
                Attitude::Path { turn_rate } => {
                    let chi = if ground > 0.0 {
                        prev + wrap_pi(v.y.atan2(v.x) - prev)
                    } else {
                        prev
                    };
                    let g = gravity_magnitude(self.gravity, lat, nv.h[j]);
                    (chi, (-v.z).atan2(ground), (ground * turn_rate / g).atan())
                }
                Attitude::Wind { chi, gamma, mu } => (chi, gamma, mu),
            };
            // Past the vertical the same attitude has course χ + π and bank μ + π.
            (course[j], bank[j]) = if gamma.cos() < 0.0 {
                (chi + PI, mu + PI)
            } else {
                (chi, mu)
            };
            prev = course[j];
            let c_nb = c_nb_from_euler(Euler::new(mu, gamma, chi));
            let e = euler_from_c_nb(&c_nb);
            euler[j] = [e.roll, e.pitch, e.yaw];
            let q = q_from_dcm(&c_nb).into_inner();
            let sign =
                if q.w * prev_q[0] + q.i * prev_q[1] + q.j * prev_q[2] + q.k * prev_q[3] < 0.0 {
                    -1.0
                } else {
                    1.0
                };
            quat[j] = [sign * q.w, sign * q.i, sign * q.j, sign * q.k];
            prev_q = quat[j];
            let c_en = c_en(lat, lon);
            c_eb[j] = c_en * c_nb;
            v_e[j] = c_en * v;
        }
        // Roll and yaw unwrapped along the segment; near the vertical they are read from the
        // quaternion instead (see [`Segment::euler_from_q`]).
        for j in (0..NP - 1).rev() {
            for k in [0, 2] {
                euler[j][k] = euler[j + 1][k] + wrap_pi(euler[j][k] - euler[j + 1][k]);
            }
        }
        let euler_from_q = euler.iter().any(|e| e[1].abs() > EULER_PITCH_LIMIT);
        let c_series: [Series; 9] = std::array::from_fn(|k| self.fit(|j| c_eb[j][(k / 3, k % 3)]));
        let v_e_series: [Series; 3] = std::array::from_fn(|k| self.fit(|j| v_e[j][k]));
        let n_series: [Series; 3] = std::array::from_fn(|k| self.fit(|j| nv.n[j][k]));
        let vn_series: [Series; 3] = std::array::from_fn(|k| self.fit(|j| nv.v_n[j][k]));
        let rho_min =
            nv.n.iter()
                .fold(f64::INFINITY, |m, n| m.min(n.x.hypot(n.y)));
        let splittable = len > 2.0 * MIN_SEGMENT;
        if splittable && !Self::converged(&[&c_series, &v_e_series, &n_series, &vn_series], rho_min)
        {
            self.segment(phase, state, tau0, 0.5 * len)?;
            return self.segment(phase, state, tau0 + 0.5 * len, 0.5 * len);
        }

        let d_dt = 2.0 / len;
        let c_dot: [Series; 9] = c_series.map(|s| s.derivative().scaled(d_dt));
        let v_dot: [Series; 3] = v_e_series.map(|s| s.derivative().scaled(d_dt));
        let w_ie_e = Vector3::new(0.0, 0.0, OMEGA_IE);
        let mut w_b = [Vector3::zeros(); NP];
        let mut f_b = [Vector3::zeros(); NP];
        let mut w_in = [Vector3::zeros(); NP];
        let mut rates = [(0.0, 0.0); NP];
        let mut g_mag = [0.0; NP];
        for j in 0..NP {
            let tau = self.nodes[j];
            let cd = Matrix3::from_fn(|r, c| c_dot[3 * r + c].eval(tau));
            let c_be = c_eb[j].transpose();
            let omega = c_be * cd;
            let w_eb_b = Vector3::new(
                0.5 * (omega[(2, 1)] - omega[(1, 2)]),
                0.5 * (omega[(0, 2)] - omega[(2, 0)]),
                0.5 * (omega[(1, 0)] - omega[(0, 1)]),
            );
            w_b[j] = w_eb_b + c_be * w_ie_e;
            let (lat, lon, h) = llh[j];
            let c_en = c_en(lat, lon);
            let g_e = c_en * gravity_n(self.gravity, lat, h);
            let a_e = Vector3::new(v_dot[0].eval(tau), v_dot[1].eval(tau), v_dot[2].eval(tau));
            f_b[j] = c_be * (a_e - g_e + 2.0 * w_ie_e.cross(&v_e[j]));
            let v = nv.v_n[j];
            w_in[j] = w_in_n(lat, h, &v);
            let (lat_rate, lon_rate, _) = lat_lon_rates(lat, h, &v);
            rates[j] = (lat_rate, lon_rate);
            g_mag[j] = gravity_magnitude(self.gravity, lat, h);
        }

        // Away from the poles latitude and (unwrapped) longitude are as smooth as the n-vector.
        let geographic = llh.iter().all(|p| p.0.abs() < GEOGRAPHIC_LAT);
        let mut series = Vec::with_capacity(out::COUNT);
        if geographic {
            let mut lon = [0.0; NP];
            let mut prev = llh[NP - 1].1;
            for j in (0..NP).rev() {
                lon[j] = prev + wrap_pi(llh[j].1 - prev);
                prev = lon[j];
            }
            series.push(self.fit(|j| llh[j].0));
            series.push(self.fit(|j| lon[j]));
            series.push(Series([0.0; cheb::LEN]));
        } else {
            series.extend(n_series);
        }
        series.push(self.fit(|j| nv.h[j]));
        series.extend(vn_series);
        if euler_from_q {
            series.extend([Series([0.0; cheb::LEN]); 3]);
        } else {
            series.extend((0..3).map(|k| self.fit(|j| euler[j][k])));
        }
        // The rates come from derivatives of fits, which lifts rounding noise into the high
        // coefficients (about 1e-13 of |f| and 1e-12 of |w|); cut it there, then integrate
        // what is kept, so that the increments are the exact integrals of the reported rates.
        let f_scale = f_b.iter().fold(0.0f64, |m, v| m.max(v.norm()));
        let w_scale = w_b.iter().fold(0.0f64, |m, v| m.max(v.norm()));
        let f_series: Vec<Series> = (0..3)
            .map(|k| self.fit(|j| f_b[j][k]).truncated(1e-13 * f_scale))
            .collect();
        let w_series: Vec<Series> = (0..3)
            .map(|k| self.fit(|j| w_b[j][k]).truncated(1e-11 * w_scale))
            .collect();
        series.extend(f_series.iter().copied());
        series.extend(w_series.iter().copied());
        let half = 0.5 * len;
        let dtheta: Vec<Series> = (0..3)
            .map(|k| {
                w_series[k]
                    .integral()
                    .scaled(half)
                    .plus_constant(state.dtheta[k])
            })
            .collect();
        let dvel: Vec<Series> = (0..3)
            .map(|k| {
                f_series[k]
                    .integral()
                    .scaled(half)
                    .plus_constant(state.dvel[k])
            })
            .collect();
        series.extend(dtheta.iter().copied());
        series.extend(dvel.iter().copied());
        series.push(self.fit(|j| rates[j].0));
        series.push(self.fit(|j| rates[j].1));
        series.extend((0..3).map(|k| self.fit(|j| w_in[j][k])));
        series.push(self.fit(|j| g_mag[j]));
        series.extend((0..4).map(|k| self.fit(|j| quat[j][k])));
        debug_assert_eq!(series.len(), out::COUNT);
        // Nodes run from the segment's end to its start: search from the start.
        if let Some(j) = (0..NP)
            .rev()
            .find(|&j| check_alt("altitude", nv.h[j]).is_err())
        {
            return Err(format!(
                "the flight leaves the valid altitude range: {:.1} m at t = {:.1} s",
                nv.h[j],
                state.t + tau0 + (self.nodes[j] + 1.0) * half
            ));
        }
        // Coefficients below 1e-15 of a series' size are rounding noise.
        for (i, s) in series.iter_mut().enumerate() {
            if !(out::F_B..out::DVEL + 3).contains(&i) {
                let scale = s.0.iter().fold(0.0f64, |m, c| m.max(c.abs()));
                *s = s.truncated(1e-15 * scale);
            }
        }
        let degrees: [usize; group::COUNT] = std::array::from_fn(|g| {
            series[group::START[g]..group::START[g + 1]]
                .iter()
                .map(Series::degree_count)
                .max()
                .unwrap_or(1)
        });
        let t0 = state.t + tau0;
        self.segments.push(Segment {
            t0,
            t1: t0 + len,
            d_tau: 2.0 / len,
            geographic,
            euler_from_q,
            coeffs: (0..degrees.iter().copied().max().unwrap_or(1))
                .map(|k| std::array::from_fn(|i| series[i].0[k]))
                .collect(),
            degrees,
        });
        state.n = nv.n[0];
        state.h = nv.h[0];
        state.yaw = course[0];
        state.roll = wrap_pi(bank[0]);
        state.q = quat[0];
        state.dtheta = Vector3::from_fn(|k, _| dtheta[k].eval(1.0));
        state.dvel = Vector3::from_fn(|k, _| dvel[k].eval(1.0));
        Ok(())
    }
}

impl Builder {
    pub(super) fn new(gravity: GravityModel) -> Builder {
        Builder {
            fitter: Fitter::default(),
            nodes: cheb::nodes(),
            gravity,
            segments: Vec::new(),
        }
    }
}
