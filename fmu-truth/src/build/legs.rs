//! The phases of one leg of the simple kinds (cruise, turn, climb, speed, the aerobatic legs,
//! a great circle), from the state the flight is in when the leg starts.
//!
//! It must not know waypoints, `turn_to` or the fitting into segments.

use std::f64::consts::PI;

use schuler_nav::gravity::{GravityModel, gravity_magnitude};

use super::geometry::lat_lon;
use super::great_circle::great_circle;
use super::phases::{Motion, Phase, State, blended_phases, blended_phases_apart, ned, no_velocity};
use crate::mission::{self, Extent, Leg};
use crate::ranges::check_alt;

/// The phases of one leg of the simple kinds, from the state the flight is in when it
/// starts.
pub(super) fn phases(
    leg: &Leg,
    state: &State,
    gravity: GravityModel,
) -> Result<Vec<Phase>, String> {
    let (lat, _) = lat_lon(&state.n);
    if let Leg::GreatCircle {
        to_lat,
        to_lon,
        speed,
        to_alt,
        transition_time,
    } = *leg
    {
        return Ok(great_circle(state, (to_lat, to_lon), speed, to_alt, transition_time, 0.0)?.0);
    }
    let v = state.velocity.ok_or_else(no_velocity)?;
    let (speed, course, vd) = v;
    match *leg {
        Leg::Cruise { duration } => Ok(vec![ned(v, duration, 0.0, (0.0, 0.0), (vd, vd))]),
        Leg::Turn {
            turn,
            extent,
            roll_in,
            roll_out,
        } => {
            let g = gravity_magnitude(gravity, lat, state.h);
            let w = mission::turn_rate(turn, speed, g)?;
            let total = match extent {
                Extent::Duration(d) => d,
                Extent::Until(change) => {
                    if change * w < 0.0 {
                        return Err(format!(
                            "heading_change {:.3}° turns the other way than the rate or bank \
                             ({}): give them the same sign",
                            change.to_degrees(),
                            if w > 0.0 { "right" } else { "left" }
                        ));
                    }
                    // Each cosine blend turns as half its length at the full rate.
                    change.abs() / w.abs() + 0.5 * (roll_in + roll_out)
                }
            };
            blended_phases_apart(total, (roll_in, roll_out), w, "the turn", |d, w, _| {
                ned(v, d, 0.0, w, (vd, vd))
            })
        }
        Leg::Climb {
            rate,
            extent,
            transition_time: blend,
        } => {
            if rate == 0.0 || !rate.is_finite() {
                return Err(format!("rate must be non-zero, got {rate}"));
            }
            let total = match extent {
                Extent::Duration(d) => d,
                Extent::Until(target) => {
                    check_alt("to_alt", target)?;
                    let dh = target - state.h;
                    if dh * rate <= 0.0 {
                        return Err(format!(
                            "to_alt {target} m from {:.1} m needs a rate of the other sign than {rate} m/s",
                            state.h
                        ));
                    }
                    // Δh = c(D − T) − v_D0·T/2 for blends of length T in and out.
                    (dh + vd * blend / 2.0) / rate + blend
                }
            };
            let hold = -rate;
            let mut p = blended_phases(total, blend, 1.0, "the climb", |d, _, _| {
                ned(v, d, 0.0, (0.0, 0.0), (hold, hold))
            })?;
            for (ph, down) in p.iter_mut().zip([(vd, hold), (hold, hold), (hold, 0.0)]) {
                if let Motion::Ned { vd, .. } = &mut ph.motion {
                    *vd = down;
                }
            }
            Ok(p)
        }
        Leg::Speed {
            to_speed,
            acceleration,
        } => {
            let dv = to_speed - speed;
            Ok(vec![ned(
                v,
                dv.abs() / acceleration,
                dv.signum() * acceleration,
                (0.0, 0.0),
                (vd, vd),
            )])
        }
        Leg::AileronRoll { rate, roll_time } => {
            let mu0 = state.roll;
            blended_phases(
                2.0 * PI / rate.abs() + roll_time,
                roll_time,
                rate,
                "the roll",
                |duration, p, done| Phase {
                    duration,
                    motion: Motion::Roll {
                        v: speed,
                        course,
                        vd,
                        mu0: mu0 + done,
                        p,
                    },
                },
            )
        }
        Leg::Loop {
            pull,
            immelmann,
            transition_time,
            roll_rate,
            max_g,
            max_rate,
        } => {
            if vd != 0.0 || state.roll.abs() > 1e-9 {
                return Err(format!(
                    "a {} starts from level, wings-level flight: end the climb, turn or \
                     roll first",
                    if immelmann { "immelmann" } else { "loop" }
                ));
            }
            let g = gravity_magnitude(gravity, lat, state.h);
            let q = match pull {
                mission::Pull::LoadFactor(n) => g * (n - 1.0) / speed,
                mission::Pull::Rate(q) => q,
            };
            // At constant speed the load factor n = V q / g + cos γ peaks at the bottom.
            mission::limit(
                "the load factor at the bottom",
                1.0 + speed * q / g,
                max_g,
                "max_g",
                " g",
                |x| x,
            )?;
            mission::limit(
                "the pitch rate",
                q,
                max_rate,
                "max_rate",
                "°/s",
                f64::to_degrees,
            )?;
            let turn = if immelmann { PI } else { 2.0 * PI };
            let mut p = blended_phases(
                turn / q + transition_time,
                transition_time,
                q,
                "the loop",
                |duration, q, done| Phase {
                    duration,
                    motion: Motion::Vertical {
                        v: speed,
                        course,
                        gamma0: done,
                        q,
                        mu: 0.0,
                    },
                },
            )?;
            if immelmann {
                // Inverted at the top, heading back: half a roll about the velocity upright.
                let back = course + PI;
                p.extend(blended_phases(
                    PI / roll_rate + transition_time,
                    transition_time,
                    roll_rate,
                    "the half roll",
                    |duration, p, done| Phase {
                        duration,
                        motion: Motion::Roll {
                            v: speed,
                            course: back,
                            vd: 0.0,
                            mu0: PI + done,
                            p,
                        },
                    },
                )?);
            }
            Ok(p)
        }
        Leg::GreatCircle { .. } | Leg::TurnTo { .. } | Leg::Waypoint(_) => {
            unreachable!("flown by Builder::leg")
        }
    }
}
