//! Great-circle legs: the phases along the WGS-84 geodesic to a destination, and the
//! coordinated turn onto a course or onto the great circle towards a point.
//!
//! It must not know waypoints or the fitting into segments.

use std::f64::consts::PI;

use schuler_nav::ecef::wrap_pi;
use schuler_nav::gravity::gravity_magnitude;

use super::fit::Builder;
use super::geometry::{geodesic_course, geodesic_course_rate, geodesic_velocity, lat_lon};
use super::phases::{Motion, Phase, State, blended_phases, no_velocity, turn_phases};
use crate::mission::{self, Direction, Target};

/// Continuity tolerance when a great-circle leg joins the flight: the course must already
/// point along the geodesic, since a jump in heading is a jump in attitude no IMU can follow.
/// A `turn_to` onto the great circle ends within [`TURN_TO_SETTLED`] of it.
const COURSE_TOLERANCE: f64 = 1e-6;
/// A `turn_to` towards a point iterates its heading change until the course at the turn's end
/// is this close to the great circle's from there.
pub(super) const TURN_TO_SETTLED: f64 = 1e-12;

/// The phases of a great circle to `to`, ending `short_of` metres before it, climbing to
/// `to_alt` over the way with blends of `blend`; and the climb rate (m/s, up).
pub(super) fn great_circle(
    state: &State,
    to: (f64, f64),
    wanted: Option<f64>,
    to_alt: Option<f64>,
    blend: f64,
    short_of: f64,
) -> Result<(Vec<Phase>, f64), String> {
    let (lat, lon) = lat_lon(&state.n);
    let (speed, course, vd) = state.velocity.unwrap_or((0.0, 0.0, 0.0));
    if vd != 0.0 {
        return Err("great_circle legs start level: end the climb first".into());
    }
    let (chi, s12, azi1) = geodesic_course(lat, lon, state.h, to)?;
    if s12 < 1.0 {
        return Err("the destination is where the flight already is".into());
    }
    let surface_speed = match state.velocity {
        None => wanted.ok_or("speed is required when the flight has no velocity yet")?,
        Some(_) => {
            let off = wrap_pi(course - chi);
            if off.abs() > COURSE_TOLERANCE {
                return Err(format!(
                    "the course {:.6}° does not point along the geodesic ({:.6}°): \
                     turn onto it first (a turn_to leg towards the destination)",
                    course.to_degrees(),
                    chi.to_degrees()
                ));
            }
            let v = geodesic_velocity(lat, state.h, azi1, 1.0);
            let current = speed / v.x.hypot(v.y);
            match wanted {
                Some(w) if (w - current).abs() > 1e-6 * current.max(1.0) => {
                    return Err(format!(
                        "speed {w} m/s differs from the current {current:.6} m/s: \
                         add a speed leg first"
                    ));
                }
                _ => current,
            }
        }
    };
    let duration = (s12 - short_of) / surface_speed;
    let geo = |duration: f64, vd: (f64, f64)| Phase {
        duration,
        motion: Motion::Geodesic {
            lat1: lat,
            lon1: lon,
            azi1,
            speed: (surface_speed, surface_speed),
            h: state.h,
            vd,
        },
    };
    let dh = to_alt.map_or(0.0, |h| h - state.h);
    if dh == 0.0 {
        return Ok((vec![geo(duration, (0.0, 0.0))], 0.0));
    }
    // Δh = c (D − T) for blends of T in and out.
    let climb = dh / (duration - blend);
    let p = blended_phases(duration, blend, -climb, "the great circle", |d, vd, _| {
        geo(d, vd)
    })
    .map_err(|e| format!("climbing {dh:.1} m: {e}"))?;
    Ok((p, climb))
}

impl Builder {
    /// A coordinated turn onto a course, or onto the great circle towards a point: the
    /// heading change is iterated until the course at the turn's end is the geodesic's from
    /// there. Returns the heading change.
    pub(super) fn turn_to(
        &mut self,
        turn: mission::Turn,
        target: Target,
        direction: Direction,
        roll_time: f64,
        state: &mut State,
    ) -> Result<f64, String> {
        let v = state.velocity.ok_or_else(no_velocity)?;
        let (lat, _) = lat_lon(&state.n);
        let g = gravity_magnitude(self.gravity, lat, state.h);
        let w = mission::turn_rate(turn, v.0, g)?.abs();
        let change_to = |course: f64| match direction {
            Direction::Shortest => wrap_pi(course - v.1),
            Direction::Right => (course - v.1).rem_euclid(2.0 * PI),
            Direction::Left => -(v.1 - course).rem_euclid(2.0 * PI),
        };
        // The course to end on and its rate there: the great circle's, from where the turn
        // ends.
        let aim = |end: &State| -> Result<(f64, f64), String> {
            match target {
                Target::Course(c) => Ok((c, 0.0)),
                Target::Towards { lat, lon } => {
                    let (l, n) = lat_lon(&end.n);
                    let (chi, _, azi1) = geodesic_course(l, n, end.h, (lat, lon))?;
                    let unit = geodesic_velocity(l, end.h, azi1, 1.0);
                    let speed = end.velocity.map_or(v.0, |x| x.0) / unit.x.hypot(unit.y);
                    Ok((chi, geodesic_course_rate(l, n, azi1, speed, end.h)))
                }
            }
        };
        let (course, mut end_rate) = aim(state)?;
        let mut change = change_to(course);
        for _ in 0..30 {
            let mut trial = *state;
            let mut scratch = Builder::new(self.gravity);
            let rates = (state.course_rate, end_rate);
            scratch.fly(turn_phases(v, change, w, roll_time, rates), &mut trial)?;
            let (course, rate) = aim(&trial)?;
            let off = wrap_pi(course - trial.yaw);
            if off.abs() <= TURN_TO_SETTLED && (rate - end_rate).abs() <= 1e-15 {
                self.segments.extend(scratch.segments);
                *state = trial;
                return Ok(change);
            }
            change += off;
            end_rate = rate;
            if change.abs() > 2.0 * PI {
                break;
            }
        }
        let to = match target {
            Target::Course(c) => (c, f64::NAN),
            Target::Towards { lat, lon } => (lat, lon),
        };
        Err(format!(
            "cannot settle on the great circle towards ({:.6}°, {:.6}°): is it inside the turn?",
            to.0.to_degrees(),
            to.1.to_degrees()
        ))
    }
}
