//! Waypoint legs: great circles joined by fly-by turns planned on a flat earth, flown at the
//! mission's speed or at the speed that passes each waypoint at its time.
//!
//! It must not know the fitting into segments but through the [`Builder`] it extends.

use std::f64::consts::PI;

use schuler_nav::ecef::{Llh, llh_to_ecef, wrap_pi};
use schuler_nav::geodesic;
use schuler_nav::gravity::gravity_magnitude;

use super::fit::Builder;
use super::geometry::{geodesic_velocity, lat_lon};
use super::great_circle::{TURN_TO_SETTLED, great_circle};
use super::phases::{Motion, Phase, State, rate_for, turn_phases};
use crate::mission::{self, Direction, Pace, Target};
use crate::trajectory::{Sample, Trajectory, group};

/// Fly-by turns up to this heading change; beyond it the corner is too far out.
const MAX_FLY_BY: f64 = 150.0 * PI / 180.0;

/// A fly-by turn on a flat earth: the lead distance from the turn's start to the corner
/// where the inbound and outbound tracks meet, and how far from the corner the turn passes
/// (at its middle, by symmetry). The ground track is the heading profile of
/// [`turn_phases`] integrated by Simpson's rule (2000 intervals per phase: the profile is
/// a trigonometric polynomial, the error is far below a millimetre).
fn fly_by(v: f64, w: f64, blend: f64, change: f64) -> (f64, f64) {
    if change == 0.0 {
        return (0.0, 0.0);
    }
    let phases = turn_phases((v, 0.0, 0.0), change, w, blend, (0.0, 0.0));
    let total: f64 = phases.iter().map(|p| p.duration).sum();
    let end = flat_track(&phases, total);
    let middle = flat_track(&phases, 0.5 * total);
    // The outbound track through `end` along `change` meets the inbound one (y = 0) there.
    let corner = end[0] - end[1] / change.tan();
    (corner, (corner - middle[0]).hypot(middle[1]))
}

/// The flat-earth ground track (north, east) at `until` of NED phases flown one after the
/// other from the origin.
fn flat_track(phases: &[Phase], until: f64) -> [f64; 2] {
    const M: usize = 2000;
    let mut p = [0.0f64; 2];
    let (mut t0, mut heading) = (0.0, 0.0);
    for ph in phases {
        let mut ph = ph.clone();
        if let Motion::Ned { psi0, .. } = &mut ph.motion {
            *psi0 = heading;
        }
        let len = ph.duration.min(until - t0);
        if len <= 0.0 {
            break;
        }
        let dt = len / M as f64;
        let f = |tau: f64| ph.at(tau).v_n;
        for i in 0..M {
            let t = i as f64 * dt;
            let (a, m, b) = (f(t), f(t + 0.5 * dt), f(t + dt));
            for k in 0..2 {
                p[k] += dt / 6.0 * (a[k] + 4.0 * m[k] + b[k]);
            }
        }
        let end = ph.at(ph.duration).v_n;
        heading = end.y.atan2(end.x);
        t0 += ph.duration;
    }
    p
}

/// How much more a waypoint's turn may turn than the corner between its great circles.
const MAX_TURN_SURPLUS: f64 = 30.0 * PI / 180.0;

/// Planned this far under the bank limit: along a turn gravity, and with it the bank of the
/// planned rate, changes by about 1e-6 rad.
const BANK_MARGIN: f64 = 1e-4;

/// A waypoint turn's rate at ground speed `v` and gravity `g`: the mission's rate, or less
/// where its bank (tan φ = V ψ̇ / g) would pass the bank limit.
fn waypoint_rate(w: &mission::Waypoint, v: f64, g: f64) -> f64 {
    w.turn_rate.min(g * (w.bank_limit - BANK_MARGIN).tan() / v)
}

impl Builder {
    /// A waypoint leg at its pace: at the mission's speed; or at the speed that passes the
    /// waypoint at its time, solved for on the leg's planned geometry
    /// ([`Builder::speed_for`]: the passage at the turn's middle), the leg flown, and the aim
    /// of the plan moved by how far the flown passage (the closest approach) missed the time,
    /// until it is within [`ARRIVAL_SETTLED`]: the plan's flat-earth turn differs from the
    /// flown one by hundredths of a second, and hardly with the speed.
    pub(super) fn waypoint(
        &mut self,
        w: &mission::Waypoint,
        state: &mut State,
    ) -> Result<(), String> {
        let (time, speeds, acceleration) = match w.pace {
            Pace::Speed(v) => return self.waypoint_leg(w, v, None, state).map(|_| ()),
            Pace::Arrive {
                time,
                speeds,
                acceleration,
            } => (time, speeds, acceleration),
        };
        let (start, kept) = (*state, self.segments.len());
        let mut aim = time;
        let mut off = f64::NAN;
        for _ in 0..ARRIVAL_ITERATIONS {
            let v = self.speed_for(w, aim, time, speeds, acceleration, state)?;
            let passed = self.waypoint_leg(w, v, Some(acceleration), state)?;
            off = passed - time;
            if off.abs() <= ARRIVAL_SETTLED {
                return Ok(());
            }
            aim -= off;
            *state = start;
            self.segments.truncate(kept);
        }
        Err(format!(
            "waypoint {}: the passage at t = {time} s does not settle (off by {off:.3} s)",
            w.index
        ))
    }

    /// The planned geometry of the leg to `w` from `state` at surface speed `v`.
    fn plan(&self, w: &mission::Waypoint, v: f64, state: &State) -> Result<LegPlan, String> {
        let (lat, lon) = lat_lon(&state.n);
        let (s12, azi_start, azi_in) = geodesic::inverse(lat, lon, w.lat, w.lon)
            .map_err(|e| format!("waypoint {}: {e}", w.index))?;
        let Some(next) = w.next else {
            return Ok(LegPlan {
                s12,
                azi_start,
                turn: None,
            });
        };
        let (_, azi_out, _) = geodesic::inverse(w.lat, w.lon, next.0, next.1)
            .map_err(|e| format!("waypoint {}: {e}", w.index + 1))?;
        let change = wrap_pi(azi_out - azi_in);
        if change.abs() <= TURN_TO_SETTLED {
            // Straight on: the next leg's great circle follows this one.
            return Ok(LegPlan {
                s12,
                azi_start,
                turn: None,
            });
        }
        if change.abs() > MAX_FLY_BY {
            return Err(format!(
                "waypoint {}: the track turns by {:.1}°, more than a fly-by turn's {:.0}°",
                w.index,
                change.to_degrees(),
                MAX_FLY_BY.to_degrees()
            ));
        }
        let gv = geodesic_velocity(w.lat, w.alt, azi_in, v);
        let speed = gv.x.hypot(gv.y);
        let g = gravity_magnitude(self.gravity, w.lat, w.alt);
        let rate = waypoint_rate(w, speed, g);
        let (lead, miss) = fly_by(speed, rate, w.roll_time, change);
        let actual = rate_for(change, rate, w.roll_time).abs();
        Ok(LegPlan {
            s12,
            azi_start,
            turn: Some(FlyBy {
                next,
                change,
                lead,
                miss,
                rate: actual,
                bank: (speed * actual / g).atan(),
                duration: if change == 0.0 {
                    0.0
                } else {
                    change.abs() / actual + w.roll_time
                },
            }),
        })
    }

    /// The surface speed of the leg to `w` that passes it at `aim` by its plan (the
    /// passage falls as the speed rises), within `speeds`; `time` is the waypoint's own, for
    /// the error.
    fn speed_for(
        &self,
        w: &mission::Waypoint,
        aim: f64,
        time: f64,
        speeds: (f64, f64),
        acceleration: f64,
        state: &State,
    ) -> Result<f64, String> {
        let u = current_speed(state, self.plan(w, speeds.0, state)?.azi_start);
        let passage = |v: f64| -> Result<f64, String> {
            let plan = self.plan(w, v, state)?;
            let (t_s, d_s) = speed_change(u.unwrap_or(v), v, acceleration, w.transition_time);
            Ok(state.t
                + t_s
                + (plan.s12 - plan.lead() - d_s) / v
                + plan.turn.map_or(0.0, |t| 0.5 * t.duration))
        };
        // Where the speed change would not end before the turn, the leg cannot be flown at
        // that speed: the range shrinks to the speeds this leg can reach from `u`.
        let fits = |v: f64| -> Result<bool, String> {
            let plan = self.plan(w, v, state)?;
            let (_, d_s) = speed_change(u.unwrap_or(v), v, acceleration, w.transition_time);
            Ok(plan.s12 - plan.lead() - d_s >= 1.0)
        };
        let mut bounds = [
            (speeds.0, "min_speed", false),
            (speeds.1, "max_speed", false),
        ];
        if let Some(u) = u.map(|u| u.clamp(speeds.0, speeds.1))
            && fits(u)?
        {
            for (bound, _, reached) in &mut bounds {
                if !fits(*bound)? {
                    let (mut ok, mut bad) = (u, *bound);
                    while (bad - ok).abs() > 1e-9 * bad {
                        let mid = 0.5 * (ok + bad);
                        if fits(mid)? {
                            ok = mid;
                        } else {
                            bad = mid;
                        }
                    }
                    (*bound, *reached) = (ok, true);
                }
            }
        }
        let [(lo, ..), (hi, ..)] = bounds;
        let (f_lo, f_hi) = (passage(lo)? - aim, passage(hi)? - aim);
        if f_lo < 0.0 || f_hi > 0.0 {
            let ((bound, name, reached), f) = if f_lo < 0.0 {
                (bounds[0], f_lo)
            } else {
                (bounds[1], f_hi)
            };
            let at = if reached {
                format!(
                    "at {bound:.1} m/s, the {} it can change to on this leg from {:.1} m/s at \
                     up to {acceleration} m/s²,",
                    if name == "min_speed" {
                        "slowest"
                    } else {
                        "fastest"
                    },
                    u.unwrap_or(bound)
                )
            } else {
                format!("at {name} = {bound} m/s")
            };
            return Err(format!(
                "waypoint {} cannot be passed at its time {time} s at a ground speed within \
                 [{}, {}] m/s (min_speed, max_speed): {at} it is passed at t = {:.1} s",
                w.index,
                speeds.0,
                speeds.1,
                time + f
            ));
        }
        // False position, Illinois-style: the passage is smooth and monotonic in the speed.
        let (mut a, mut b, mut fa, mut fb) = (lo, hi, f_lo, f_hi);
        let mut side = 0;
        for _ in 0..100 {
            let c = (a * fb - b * fa) / (fb - fa);
            let fc = passage(c)? - aim;
            if fc.abs() <= 1e-9 || (b - a).abs() <= 1e-12 * b {
                return Ok(c);
            }
            if fc * fb > 0.0 {
                (b, fb) = (c, fc);
                if side == -1 {
                    fa *= 0.5;
                }
                side = -1;
            } else {
                (a, fa) = (c, fc);
                if side == 1 {
                    fb *= 0.5;
                }
                side = 1;
            }
        }
        Ok(0.5 * (a + b))
    }

    /// The leg to waypoint `w` at surface speed `v`: a change to it from the current speed
    /// when `acceleration` is given (timed waypoints), the great circle to the waypoint,
    /// climbing to its altitude, ending where the fly-by turn onto the next one begins; then
    /// that turn. Returns when the waypoint is passed: where the turn comes closest to it (near
    /// its middle, by symmetry), or the end of the last leg.
    fn waypoint_leg(
        &mut self,
        w: &mission::Waypoint,
        v: f64,
        acceleration: Option<f64>,
        state: &mut State,
    ) -> Result<f64, String> {
        let name = format!("waypoint {}", w.index);
        let plan = self.plan(w, v, state)?;
        if let Some(t) = plan.turn
            && t.miss > w.tolerance
        {
            return Err(format!(
                "{name} cannot be passed within its tolerance of {:.0} m: the {:.1}° fly-by \
                 turn at {:.2}°/s (bank {:.1}°, bank_limit {:.1}°) passes {:.0} m from it",
                w.tolerance,
                t.change.to_degrees(),
                t.rate.to_degrees(),
                t.bank.to_degrees(),
                w.bank_limit.to_degrees(),
                t.miss
            ));
        }
        let lead = plan.lead();
        if plan.s12 - lead < 1.0 {
            return Err(format!(
                "{name} cannot be reached within the bank limit: the turn onto the next leg \
                 starts {lead:.0} m before it, but the flight is only {:.0} m away",
                plan.s12
            ));
        }
        if let (Some(a), Some(u)) = (acceleration, current_speed(state, plan.azi_start)) {
            let (t_s, d_s) = speed_change(u, v, a, w.transition_time);
            if plan.s12 - lead - d_s < 1.0 {
                return Err(format!(
                    "{name}: changing speed from {u:.1} to {v:.1} m/s (at up to {a} m/s²) takes \
                     {d_s:.0} m, more than the {:.0} m of the leg before its turn",
                    plan.s12 - lead
                ));
            }
            if t_s > 0.0 {
                let (lat, lon) = lat_lon(&state.n);
                let phase = Phase {
                    duration: t_s,
                    motion: Motion::Geodesic {
                        lat1: lat,
                        lon1: lon,
                        azi1: plan.azi_start,
                        speed: (u, v),
                        h: state.h,
                        vd: (0.0, 0.0),
                    },
                };
                self.fly(vec![phase], state)
                    .map_err(|e| format!("{name}: {e}"))?;
            }
        }
        let wanted = state.velocity.is_none().then_some(v);
        let (phases, climb) = great_circle(
            state,
            (w.lat, w.lon),
            wanted,
            Some(w.alt),
            w.transition_time,
            lead,
        )
        .map_err(|e| format!("{name}: {e}"))?;
        mission::limit(
            &format!("{name}: the flight-path angle"),
            climb.abs().atan2(v),
            w.climb_limit,
            "climb_limit",
            "°",
            f64::to_degrees,
        )?;
        self.fly(phases, state)?;
        let Some(turn) = plan.turn else {
            return Ok(state.t);
        };
        let (begins, first) = (state.t, self.segments.len());
        // The rate again for where the turn really starts.
        let (lat, _) = lat_lon(&state.n);
        let speed = state.velocity.expect("flying").0;
        let rate = waypoint_rate(w, speed, gravity_magnitude(self.gravity, lat, state.h));
        let change = self
            .turn_to(
                mission::Turn::Rate(rate),
                Target::Towards {
                    lat: turn.next.0,
                    lon: turn.next.1,
                },
                Direction::Shortest,
                w.roll_time,
                state,
            )
            .map_err(|e| format!("{name}: {e}"))?;
        // A turn far from the corner's means the next waypoint is behind the turn.
        if (change - turn.change).abs() > MAX_TURN_SURPLUS {
            return Err(format!(
                "waypoint {} cannot be reached within the bank limit: the {:.1}° turn at \
                 waypoint {} ends past it (it would need {:.1}°)",
                w.index + 1,
                turn.change.to_degrees(),
                w.index,
                change.to_degrees()
            ));
        }
        Ok(self.closest_approach(first, (begins, state.t), w))
    }

    /// When the flight comes closest to `w` during `span`, flown as the segments from
    /// `first` on: golden-section search on the distance (a fly-by turn's is unimodal: it
    /// falls towards the turn's middle and rises after), to 1e-6 s.
    fn closest_approach(&self, first: usize, span: (f64, f64), w: &mission::Waypoint) -> f64 {
        if first == self.segments.len() {
            // No turn: the waypoint is on the way, passed where the great circle ends.
            return span.0;
        }
        let mut flown = Trajectory {
            segments: self.segments[first..].to_vec(),
            cursor: 0,
            leg_ends: Vec::new(),
        };
        let point = |lat, lon, h| llh_to_ecef(Llh { lat, lon, h });
        let target = point(w.lat, w.lon, w.alt);
        let mut distance = |t: f64| {
            let mut s = Sample::default();
            flown.sample_groups(t, group::POSITION | group::ALTITUDE, &mut s);
            (point(s.lat, s.lon, s.alt) - target).norm()
        };
        let r = 0.5 * (5f64.sqrt() - 1.0);
        let (mut a, mut b) = span;
        let (mut c, mut d) = (b - r * (b - a), a + r * (b - a));
        let (mut fc, mut fd) = (distance(c), distance(d));
        while b - a > 1e-6 {
            if fc < fd {
                (b, d, fd) = (d, c, fc);
                c = b - r * (b - a);
                fc = distance(c);
            } else {
                (a, c, fc) = (c, d, fd);
                d = a + r * (b - a);
                fd = distance(d);
            }
        }
        0.5 * (a + b)
    }
}

/// A waypoint leg as planned at one speed: the great circle's length and azimuth from where
/// the leg starts, and the fly-by turn at its end (none at the last waypoint).
struct LegPlan {
    s12: f64,
    azi_start: f64,
    turn: Option<FlyBy>,
}

#[derive(Clone, Copy)]
struct FlyBy {
    next: (f64, f64),
    /// Heading change, rad.
    change: f64,
    /// From the turn's start to the corner, and how far the turn passes from it, m.
    lead: f64,
    miss: f64,
    /// The turn's rate (rad/s) and bank.
    rate: f64,
    bank: f64,
    /// s.
    duration: f64,
}

impl LegPlan {
    fn lead(&self) -> f64 {
        self.turn.map_or(0.0, |t| t.lead)
    }
}

/// The flight's surface speed along the geodesic leaving at `azi`, if it has a velocity.
fn current_speed(state: &State, azi: f64) -> Option<f64> {
    let (lat, _) = lat_lon(&state.n);
    let unit = geodesic_velocity(lat, state.h, azi, 1.0);
    state.velocity.map(|v| v.0 / unit.x.hypot(unit.y))
}

/// A blended speed change from `u` to `v` (m/s) at a peak acceleration of at most `a`: the
/// blend's peak is π|v − u|/(2T), so it lasts T = π|v − u|/(2a), or `floor` if longer. Its
/// duration and the distance it covers ((u + v)/2 · T: the blend is antisymmetric about its
/// middle).
fn speed_change(u: f64, v: f64, a: f64, floor: f64) -> (f64, f64) {
    if u == v {
        return (0.0, 0.0);
    }
    let t = floor.max(PI * (v - u).abs() / (2.0 * a));
    (t, 0.5 * (u + v) * t)
}

/// A timed waypoint is passed within this of its time, s.
pub const ARRIVAL_SETTLED: f64 = 1e-3;
/// Flights of a timed leg at most: the plan's error hardly changes with the speed, so each
/// flight takes it down by orders of magnitude.
const ARRIVAL_ITERATIONS: usize = 6;
