//! The construction of the true flight, once at initialization: a [`Mission`]'s legs flown
//! into the Chebyshev segments of a [`Trajectory`].
//!
//! The rooms, each below the next: [`geometry`] (n-vectors, geodesic course and velocity),
//! [`phases`] (how a phase moves, the blended manoeuvres, the flight's state between
//! phases), [`fit`] (the [`fit::Builder`]: a phase into segments), [`great_circle`] (great
//! circles and `turn_to`), [`legs`] (the simple legs into phases), [`waypoints`] (fly-by
//! waypoint legs and their timing); this module flies legs and phases in order.
//!
//! It must not know FMI; how a step reads the flight is [`crate::trajectory`]'s.

mod fit;
mod geometry;
mod great_circle;
mod legs;
mod phases;
mod waypoints;

use nalgebra::Vector3;
use schuler_nav::geodesic;
use schuler_nav::gravity::GravityModel;

pub use waypoints::ARRIVAL_SETTLED;

use crate::mission::{self, Leg, Mission};
use crate::trajectory::Trajectory;
use fit::Builder;
use geometry::{geodesic_course_rate, lat_lon, n_vector};
use legs::phases;
use phases::{Motion, Phase, State};

impl Builder {
    fn phase(&mut self, phase: Phase, state: &mut State) -> Result<(), String> {
        if phase.duration <= 0.0 {
            return Ok(());
        }
        let pieces = (phase.duration / phase.max_segment()).ceil().max(1.0);
        let len = phase.duration / pieces;
        for i in 0..pieces as usize {
            self.segment(&phase, state, i as f64 * len, len)?;
        }
        state.t += phase.duration;
        let end = phase.at(phase.duration);
        let v = end.v_n;
        let mut vd = v.z;
        if let Motion::Vertical { v: speed, .. } = phase.motion
            && vd.abs() < 1e-12 * speed
        {
            // A loop or half loop ends level: what is left is the rounding of sin(2π) or sin(π).
            vd = 0.0;
        }
        state.velocity = Some((v.x.hypot(v.y), state.yaw, vd));
        state.azi = match phase.motion {
            Motion::Geodesic {
                lat1,
                lon1,
                azi1,
                speed,
                ..
            } => Some(
                geodesic::direct(lat1, lon1, azi1, 0.5 * (speed.0 + speed.1) * phase.duration).2,
            ),
            _ => None,
        };
        state.course_rate = match phase.motion {
            Motion::Geodesic { speed, .. } => {
                let (lat, lon) = lat_lon(&state.n);
                geodesic_course_rate(lat, lon, state.azi.expect("set above"), speed.1, state.h)
            }
            Motion::Ned {
                w, great_circle, ..
            } => w.1 + great_circle.0 + great_circle.1 * phase.duration,
            _ => 0.0,
        };
        Ok(())
    }

    /// Flies `phases` in order, each continuing from where the one before ended.
    fn fly(&mut self, phases: Vec<Phase>, state: &mut State) -> Result<(), String> {
        for (i, mut p) in phases.into_iter().enumerate() {
            match &mut p.motion {
                Motion::Ned { v0, psi0, .. } => {
                    if let Some((speed, course, _)) = state.velocity {
                        *v0 = speed;
                        *psi0 = course;
                    }
                }
                Motion::Geodesic {
                    lat1,
                    lon1,
                    azi1,
                    h,
                    ..
                } if i > 0 => {
                    // The same geodesic on, from where the last phase ended.
                    (*lat1, *lon1) = lat_lon(&state.n);
                    *azi1 = state.azi.expect("a geodesic phase before");
                    *h = state.h;
                }
                _ => {}
            }
            self.phase(p, state)?;
        }
        Ok(())
    }

    fn leg(&mut self, leg: &Leg, state: &mut State) -> Result<(), String> {
        match *leg {
            Leg::TurnTo {
                turn,
                target,
                direction,
                roll_time,
            } => self
                .turn_to(turn, target, direction, roll_time, state)
                .map(|_| ()),
            Leg::Waypoint(w) => self.waypoint(&w, state),
            _ => {
                let p = phases(leg, state, self.gravity)?;
                self.fly(p, state)
            }
        }
    }
}

/// Flies the mission once, at initialization.
pub fn build(mission: &Mission, gravity: GravityModel) -> Result<Trajectory, String> {
    mission::check_start(&mission.start)?;
    let s = mission.start;
    let velocity = s.v_n.map(|v| (v[0].hypot(v[1]), v[1].atan2(v[0]), v[2]));
    let mut state = State {
        t: 0.0,
        n: n_vector(s.lat, s.lon),
        h: s.alt,
        velocity,
        yaw: velocity.map_or(0.0, |v| v.1),
        roll: 0.0,
        q: [1.0, 0.0, 0.0, 0.0],
        azi: None,
        course_rate: 0.0,
        dtheta: Vector3::zeros(),
        dvel: Vector3::zeros(),
    };
    let mut builder = Builder::new(gravity);
    let mut leg_ends = Vec::with_capacity(mission.legs.len());
    for (i, leg) in mission.legs.iter().enumerate() {
        builder.leg(leg, &mut state).map_err(|e| match leg {
            // Waypoint errors name the waypoint.
            Leg::Waypoint(_) => e,
            _ => format!("leg {}: {e}", i + 1),
        })?;
        leg_ends.push(state.t);
    }
    if let Some(track) = &mission.track {
        let phases = track
            .intervals()
            .map(|(start, duration)| Phase {
                duration,
                motion: Motion::Track {
                    track: track.clone(),
                    start,
                },
            })
            .collect();
        builder.fly(phases, &mut state)?;
        leg_ends.push(state.t);
    }
    if builder.segments.is_empty() {
        return Err("the mission has no duration".into());
    }
    Ok(Trajectory {
        segments: builder.segments,
        cursor: 0,
        leg_ends,
    })
}
