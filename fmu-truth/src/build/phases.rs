//! The flight's phases: how velocity and attitude evolve over a piece of a leg ([`Motion`],
//! evaluated by [`Phase::at`]), the blended manoeuvres made of them, and the [`State`] the
//! flight is in between phases.
//!
//! It must not know the fitting into segments, the mission's legs or waypoints.

use std::sync::Arc;

use nalgebra::Vector3;
use schuler_nav::geodesic;

use super::geometry::geodesic_velocity;
use crate::track::Track;

const MAX_SEGMENT: f64 = 60.0;
pub(super) const MIN_SEGMENT: f64 = 1e-3;

/// The blend `σ(τ) = (1 − cos πτ/T)/2` of a phase of length `t` and its integral from 0.
fn blend(tau: f64, t: f64) -> (f64, f64) {
    if t > 0.0 {
        let x = std::f64::consts::PI * tau / t;
        (
            0.5 * (1.0 - x.cos()),
            0.5 * tau - t / (2.0 * std::f64::consts::PI) * x.sin(),
        )
    } else {
        (0.0, 0.0)
    }
}

/// A quantity whose rate is blended from `rate.0` to `rate.1` over a phase: its value and rate.
fn blended(x0: f64, rate: (f64, f64), tau: f64, t: f64) -> (f64, f64) {
    let (sigma, integral) = blend(tau, t);
    (
        x0 + rate.0 * tau + (rate.1 - rate.0) * integral,
        rate.0 + (rate.1 - rate.0) * sigma,
    )
}

/// How the velocity evolves over a phase of a leg: speed `v0 + a·τ`, and turn rate and down
/// velocity blended from one value to another by `σ(τ) = (1 − cos πτ/T)/2`.
#[derive(Debug, Clone)]
pub(super) enum Motion {
    Ned {
        v0: f64,
        accel: f64,
        psi0: f64,
        w: (f64, f64),
        vd: (f64, f64),
        /// A course rate `r0 + r1·τ` on top of `w` that needs no bank: the course rate of the
        /// great circles the phase joins (their meridian convergence, v_E tan L / (R_E + h)),
        /// so that a turn between two great circles starts and ends with their course rate
        /// and wings level. Zero but in the turns that join great circles.
        great_circle: (f64, f64),
    },
    /// Along the surface geodesic at a surface speed blended from `speed.0` to `speed.1`
    /// (equal but where a timed waypoint leg changes speed), the height following the down
    /// velocity `vd` (blended) from `h`.
    Geodesic {
        lat1: f64,
        lon1: f64,
        azi1: f64,
        speed: (f64, f64),
        h: f64,
        vd: (f64, f64),
    },
    /// In the vertical plane of `course` at constant speed `v`: the flight-path angle γ from
    /// `gamma0` at the pitch rate `q` (blended), wings level in the wind axes (bank `mu`).
    Vertical {
        v: f64,
        course: f64,
        gamma0: f64,
        q: (f64, f64),
        mu: f64,
    },
    /// At the constant NED velocity (ground speed `v`, `course`, down `vd`), rolling about it:
    /// bank μ from `mu0` at the rate `p` (blended).
    Roll {
        v: f64,
        course: f64,
        vd: f64,
        mu0: f64,
        p: (f64, f64),
    },
    /// A recorded track's fitted path, from `start` s into it.
    Track { track: Arc<Track>, start: f64 },
}

#[derive(Debug, Clone)]
pub(super) struct Phase {
    pub(super) duration: f64,
    pub(super) motion: Motion,
}

/// The attitude of a phase: along the flight path with the bank of a coordinated turn, or the
/// wind-axis angles course χ, flight-path angle γ and bank μ, `c_nb = R_z(χ) R_y(γ) R_x(μ)`
/// (zero angle of attack and sideslip), which may pass through γ = ±90°.
#[derive(Debug, Clone, Copy)]
pub(super) enum Attitude {
    Path { turn_rate: f64 },
    Wind { chi: f64, gamma: f64, mu: f64 },
}

/// Velocity and attitude at `tau` seconds into a phase; the geodesic also gives position.
pub(super) struct Kinematics {
    pub(super) v_n: Vector3<f64>,
    pub(super) attitude: Attitude,
    pub(super) llh: Option<(f64, f64, f64)>,
}

impl Phase {
    pub(super) fn at(&self, tau: f64) -> Kinematics {
        let t = self.duration;
        match self.motion {
            Motion::Ned {
                v0,
                accel,
                psi0,
                w,
                vd,
                great_circle,
            } => {
                let (sigma, _) = blend(tau, t);
                let (psi, turn_rate) = blended(psi0, w, tau, t);
                let psi = psi + great_circle.0 * tau + 0.5 * great_circle.1 * tau * tau;
                let speed = v0 + accel * tau;
                Kinematics {
                    v_n: Vector3::new(
                        speed * psi.cos(),
                        speed * psi.sin(),
                        vd.0 + (vd.1 - vd.0) * sigma,
                    ),
                    attitude: Attitude::Path { turn_rate },
                    llh: None,
                }
            }
            Motion::Geodesic {
                lat1,
                lon1,
                azi1,
                speed,
                h,
                vd,
            } => {
                let (s, speed) = blended(0.0, speed, tau, t);
                let (lat, lon, azi) = geodesic::direct(lat1, lon1, azi1, s);
                let (depth, v_down) = blended(0.0, vd, tau, t);
                let h = h - depth;
                let mut v_n = geodesic_velocity(lat, h, azi, speed);
                v_n.z = v_down;
                Kinematics {
                    v_n,
                    attitude: Attitude::Path { turn_rate: 0.0 },
                    llh: Some((lat, lon, h)),
                }
            }
            Motion::Vertical {
                v,
                course,
                gamma0,
                q,
                mu,
            } => {
                let (gamma, _) = blended(gamma0, q, tau, t);
                let (sg, cg) = gamma.sin_cos();
                Kinematics {
                    v_n: Vector3::new(v * cg * course.cos(), v * cg * course.sin(), -v * sg),
                    attitude: Attitude::Wind {
                        chi: course,
                        gamma,
                        mu,
                    },
                    llh: None,
                }
            }
            Motion::Track { ref track, start } => {
                let p = track.at(start + tau);
                let v = p.v_n;
                let attitude = match p.euler {
                    Some([roll, pitch, yaw]) => Attitude::Wind {
                        chi: yaw,
                        gamma: pitch,
                        mu: roll,
                    },
                    // The course rate of the fitted path, d/dt atan2(v_E, v_N).
                    None => Attitude::Path {
                        turn_rate: (v.x * p.a_n.y - v.y * p.a_n.x) / (v.x * v.x + v.y * v.y),
                    },
                };
                Kinematics {
                    v_n: v,
                    attitude,
                    llh: Some(p.llh),
                }
            }
            Motion::Roll {
                v,
                course,
                vd,
                mu0,
                p,
            } => {
                let (mu, _) = blended(mu0, p, tau, t);
                Kinematics {
                    v_n: Vector3::new(v * course.cos(), v * course.sin(), vd),
                    attitude: Attitude::Wind {
                        chi: course,
                        gamma: (-vd).atan2(v),
                        mu,
                    },
                    llh: None,
                }
            }
        }
    }

    /// The longest segment: half a radian of the fastest rotation.
    pub(super) fn max_segment(&self) -> f64 {
        let rate = |r: (f64, f64)| r.0.abs().max(r.1.abs());
        let w = match self.motion {
            Motion::Ned { w, .. } => rate(w),
            Motion::Geodesic { .. } => 0.0,
            Motion::Vertical { q, .. } => rate(q),
            Motion::Roll { p, .. } => rate(p),
            // One phase per knot interval, as long as it is.
            Motion::Track { .. } => return self.duration.max(MIN_SEGMENT),
        };
        if w > 0.0 {
            MAX_SEGMENT.min(0.5 / w)
        } else {
            MAX_SEGMENT
        }
    }
}

/// Where the flight is between phases.
#[derive(Debug, Clone, Copy)]
pub(super) struct State {
    pub(super) t: f64,
    pub(super) n: Vector3<f64>,
    pub(super) h: f64,
    /// Ground speed, course and down velocity; `None` before a leg has set them.
    pub(super) velocity: Option<(f64, f64, f64)>,
    pub(super) yaw: f64,
    /// Bank about the velocity (wind axes) at the end of the last phase.
    pub(super) roll: f64,
    /// The attitude quaternion at the end of the last segment, for its sign.
    pub(super) q: [f64; 4],
    /// The forward azimuth at the end of the last phase, if it was a geodesic.
    pub(super) azi: Option<f64>,
    /// The NED course rate at the end of the last phase, rad/s.
    pub(super) course_rate: f64,
    pub(super) dtheta: Vector3<f64>,
    pub(super) dvel: Vector3<f64>,
}

pub(super) fn no_velocity() -> String {
    "the start has no velocity: give start.v_north/v_east/v_down, or begin with a great_circle \
     leg"
    .into()
}

/// A phase of NED motion from the flight's velocity (patched again by [`Builder::fly`]).
pub(super) fn ned(
    v: (f64, f64, f64),
    duration: f64,
    accel: f64,
    w: (f64, f64),
    vd: (f64, f64),
) -> Phase {
    Phase {
        duration,
        motion: Motion::Ned {
            v0: v.0,
            accel,
            psi0: v.1,
            w,
            vd,
            great_circle: (0.0, 0.0),
        },
    }
}

/// The three phases of a blended manoeuvre of `total` seconds: a rate going from 0 to `rate`
/// over `blend`, held, and back to 0 over `blend`; `make(duration, (from, to), start)` builds
/// each, `start` being the angle reached so far (the blends each cover rate·blend/2).
pub(super) fn blended_phases(
    total: f64,
    blend: f64,
    rate: f64,
    what: &str,
    make: impl FnMut(f64, (f64, f64), f64) -> Phase,
) -> Result<Vec<Phase>, String> {
    if total < 2.0 * blend {
        return Err(format!(
            "{what} of {total:.3} s is shorter than its two {blend} s transitions"
        ));
    }
    blended_phases_apart(total, (blend, blend), rate, what, make)
}

/// [`blended_phases`] with a blend in of `b_in` and out of `b_out` (a turn rolled into slowly
/// and out of briskly, as the leans scenario does).
pub(super) fn blended_phases_apart(
    total: f64,
    (b_in, b_out): (f64, f64),
    rate: f64,
    what: &str,
    mut make: impl FnMut(f64, (f64, f64), f64) -> Phase,
) -> Result<Vec<Phase>, String> {
    if total < b_in + b_out {
        return Err(format!(
            "{what} of {total:.3} s is shorter than its {b_in} s and {b_out} s transitions"
        ));
    }
    let hold = total - b_in - b_out;
    Ok(vec![
        make(b_in, (0.0, rate), 0.0),
        make(hold, (rate, rate), 0.5 * rate * b_in),
        make(b_out, (rate, 0.0), 0.5 * rate * b_in + rate * hold),
    ])
}

/// The rate that turns by `change` with rate at most `w` (> 0) and roll-in and -out of
/// `blend`: `w`, or less when the change is smaller than the blends alone turn.
pub(super) fn rate_for(change: f64, w: f64, blend: f64) -> f64 {
    change.signum() * w.min(change.abs() / blend)
}

/// A level coordinated turn by `change` (rad, > 0 right) at rate at most `w`, on top of a
/// course rate going linearly from `rates.0` to `rates.1` (see `Motion::Ned::great_circle`).
pub(super) fn turn_phases(
    v: (f64, f64, f64),
    change: f64,
    w: f64,
    blend: f64,
    rates: (f64, f64),
) -> Vec<Phase> {
    if change == 0.0 {
        return Vec::new();
    }
    let w = rate_for(change, w, blend);
    let total = change.abs() / w.abs() + blend;
    let slope = (rates.1 - rates.0) / total;
    let mut start = 0.0;
    blended_phases(total, blend, w, "the turn", |d, w, _| {
        let mut p = ned(v, d, 0.0, w, (v.2, v.2));
        if let Motion::Ned { great_circle, .. } = &mut p.motion {
            *great_circle = (rates.0 + slope * start, slope);
        }
        start += d;
        p
    })
    .expect("a turn lasts at least its two blends")
}
