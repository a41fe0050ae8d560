//! Missions: a start state and a list of legs, built in (the seed's Tables 1–2) or read from a
//! TOML file. Angles are radians and speeds m/s; every angle field also has a `_deg` twin. The
//! user's reference, every key with its unit, default and range, is `docs/missions.md` (a test
//! of the reader, [`file`], checks that it names every key the reader takes).
//!
//! ```toml
//! [start]
//! lat_deg = 51.5
//! lon_deg = -0.12
//! alt = 10000
//! v_north = 200.0
//! v_east = 0.0
//!
//! [[leg]]
//! type = "cruise"          # hold the current velocity
//! duration = 600
//!
//! [[leg]]
//! type = "turn"            # coordinated turn; rate or bank, duration or heading_change
//! bank_deg = 25
//! heading_change_deg = 90
//!
//! [[leg]]
//! type = "climb"           # climb (rate > 0) or descend (rate < 0), to_alt or duration
//! rate = 10
//! to_alt = 11000
//!
//! [[leg]]
//! type = "speed"           # change ground speed at a constant acceleration
//! to_speed = 240
//! acceleration = 0.5
//!
//! [[leg]]
//! type = "turn_to"         # coordinated turn at up to this bank (or rate) onto a course ...
//! bank_deg = 30
//! course_deg = 200         # ... or onto the great circle towards to_lat/to_lon
//! direction = "shortest"   # left, right or shortest (default)
//!
//! [[leg]]
//! type = "great_circle"    # the WGS-84 geodesic to a destination (first leg, or on course:
//! to_lat_deg = 52.3        # after a turn_to towards it); to_alt climbs or descends on the way
//! to_lon_deg = 4.9
//!
//! [[leg]]
//! type = "aileron_roll"    # 360° about the velocity; rate > 0 rolls right; max_rate_deg 360
//! rate_deg = 180
//!
//! [[leg]]
//! type = "loop"            # or "immelmann": half a loop, then half a roll (roll_rate_deg,
//! load_factor = 4          # 90) upright; load_factor at the bottom or rate_deg; limits
//!                          # max_g (9) and max_rate_deg (30); from level, wings-level flight
//! ```
//!
//! The velocity is continuous from leg to leg, and turns and climbs blend in and out over
//! `roll_time` / `transition_time` (default 5 s; 1 s for the aerobatic legs) so that attitude,
//! and hence the IMU's angular rate, never jumps. A turn may roll in and out at different
//! paces: `roll_in_time` and `roll_out_time` (each defaults to `roll_time`).
//!
//! A waypoint mission has no `[start]` or legs:
//!
//! ```toml
//! [waypoints]
//! speed = 165              # ground speed, m/s; or a time on every waypoint (below)
//! turn_rate_deg = 3        # default 3; less where the bank would pass bank_limit
//! bank_limit_deg = 30      # default 30
//! climb_limit_deg = 5      # default 10: the steepest flight-path angle between waypoints
//! roll_time = 5            # s, default 5
//! transition_time = 20     # s, the blends into and out of each climb; default 10
//! tolerance = 5000         # m, how close each waypoint must be passed; default 1000
//!
//! [[waypoint]]             # the first is the start
//! lat_deg = 51.47
//! lon_deg = -0.45
//! alt = 3000
//! tolerance = 4000         # optional, this waypoint's own
//! ```
//!
//! Instead of `speed`, every waypoint may have a `time` (as MATLAB's `TimeOfArrival`):
//!
//! ```toml
//! [waypoints]
//! min_speed = 100          # m/s, default 50: the range of ground speeds a leg may take
//! max_speed = 250          # m/s, default 340
//! acceleration = 0.5       # m/s², default 0.5: the largest along-track acceleration
//!
//! [[waypoint]]
//! lat_deg = 51.47
//! lon_deg = -0.45
//! alt = 3000
//! time = 0                 # s from the start: 0 (or left out) at the first
//!
//! [[waypoint]]
//! lat_deg = 51.90
//! lon_deg = 0.25
//! alt = 6000
//! time = 455               # after the one before
//! ```
//!
//! Each leg is then flown at the ground speed that passes its waypoint at its time: a
//! fly-by waypoint where the turn comes closest to it, the last where the flight ends, each
//! within 1 ms. A leg's speed is changed to at its start, from the last leg's, with a blended
//! acceleration (`(1 − cos)/2` over max(transition_time, π|Δv|/(2·acceleration)), so the
//! specific force runs on continuously), then held through its climb and its turn. A time not
//! after the one before, or that needs a speed outside [min_speed, max_speed] (or faster or
//! slower than the leg's length lets the speed change reach), is an error naming the
//! waypoint. Speeds are over the surface, as `speed` is (the flight at height h moves
//! (R + h)/R as fast: 0.1 % more at 6 km).
//!
//! It is flown as great circles joined by fly-by coordinated turns: each turn starts where its
//! flat-earth geometry puts the corner between the two great circles at the waypoint, and
//! passes it at the turn's middle; a waypoint the turn would pass farther than its tolerance,
//! one too close to the last turn, or an altitude change steeper than the climb limit is an
//! error naming the waypoint. The turns between great circles carry the great circles' course
//! rate (their meridian convergence), so the specific force and angular rate run on smoothly
//! from great circle to turn to great circle.

mod file;

use crate::ranges::check_alt;

/// Seed Table 1: London.
pub const LONDON: (f64, f64) = (0.899016741506, -0.0020610942203);
/// Seed Table 2: cruise altitude and flight time.
pub const SEED_ALT: f64 = 10_000.0;
pub const SEED_DURATION: f64 = 3600.0;
/// Seed Table 2: constant velocities (V_N, V_E), m/s.
pub const LONDON_AMSTERDAM: (f64, f64) = (26.78, 94.69);
pub const LONDON_GLASGOW: (f64, f64) = (134.3, -71.76);

/// The `leans` mission: the seed's Type 1 disorientation case (its flight-simulator part).
/// From London at 10 km, north at 200 m/s: 20 s level, a right turn at 30° of bank rolled
/// into over 30 s (about 1°/s, below the canals' threshold), held 60 s, rolled out of in 3 s,
/// then 120 s level.
pub const LEANS: &str = r#"
[start]
lat = 0.899016741506
lon = -0.0020610942203
alt = 10000
v_north = 200.0
v_east = 0.0

[[leg]]
type = "cruise"
duration = 20

[[leg]]
type = "turn"
bank_deg = 30
duration = 93
roll_in_time = 30
roll_out_time = 3

[[leg]]
type = "cruise"
duration = 120
"#;

/// `long-haul`: London (seed Table 1) to Singapore Changi along the WGS-84 geodesic at 10 km,
/// at the ground speed that makes it 14 h.
pub const SINGAPORE: (f64, f64) = (1.3644, 103.9915);
pub const LONG_HAUL_DURATION: f64 = 14.0 * 3600.0;
/// `transpolar`: Longyearbyen (Svalbard) across the North Pole to the meridian opposite, over
/// the Chukchi Sea at Utqiaġvik's latitude, at 10 km in 4 h.
pub const SVALBARD: (f64, f64) = (78.25, 15.47);
pub const CHUKCHI_SEA: (f64, f64) = (71.29, 15.47 - 180.0);
pub const TRANSPOLAR_DURATION: f64 = 4.0 * 3600.0;

pub const BUILT_IN: &[&str] = &[
    "london-amsterdam",
    "london-glasgow",
    "leans",
    "long-haul",
    "transpolar",
    "custom",
];

const DEFAULT_BLEND: f64 = 5.0;
const DEG: f64 = std::f64::consts::PI / 180.0;
const MAX_BANK: f64 = 80.0 * DEG;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Start {
    pub lat: f64,
    pub lon: f64,
    pub alt: f64,
    /// NED velocity; `None` when the first leg sets it (a great circle).
    pub v_n: Option<[f64; 3]>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Turn {
    Rate(f64),
    Bank(f64),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Extent {
    Duration(f64),
    /// Heading change (turns, rad) or target altitude (climbs, m).
    Until(f64),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Leg {
    Cruise {
        duration: f64,
    },
    Turn {
        turn: Turn,
        extent: Extent,
        /// Rolling in and rolling out, s.
        roll_in: f64,
        roll_out: f64,
    },
    Climb {
        rate: f64,
        extent: Extent,
        transition_time: f64,
    },
    Speed {
        to_speed: f64,
        acceleration: f64,
    },
    GreatCircle {
        to_lat: f64,
        to_lon: f64,
        speed: Option<f64>,
        /// Climb or descend along the geodesic to this height, blended in and out over
        /// `transition_time`.
        to_alt: Option<f64>,
        transition_time: f64,
    },
    /// A coordinated turn (at most this rate or bank; less for a small change) onto a course
    /// or onto the great circle towards a point, ending exactly on it.
    TurnTo {
        turn: Turn,
        target: Target,
        direction: Direction,
        roll_time: f64,
    },
    /// 360° about the velocity at `rate` (rad/s, > 0 rolls right, within the leg's
    /// `max_rate`, checked when it is read), blended in and out over `roll_time`.
    AileronRoll {
        rate: f64,
        roll_time: f64,
    },
    /// A loop (pitch up through 360°) or an Immelmann (half a loop, then half a roll upright)
    /// in the vertical plane at constant speed.
    Loop {
        pull: Pull,
        immelmann: bool,
        transition_time: f64,
        /// The Immelmann's half roll, rad/s.
        roll_rate: f64,
        max_g: f64,
        max_rate: f64,
    },
    /// One leg of a waypoint mission: along the great circle to waypoint `index` (counted
    /// from 1), climbing to its altitude, and on through a fly-by turn onto the next one.
    Waypoint(Waypoint),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    Course(f64),
    Towards { lat: f64, lon: f64 },
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Direction {
    Left,
    Right,
    Shortest,
}

/// How hard a loop pulls: the load factor at its bottom (g), or its pitch rate (rad/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pull {
    LoadFactor(f64),
    Rate(f64),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Waypoint {
    /// 1-based, as the user counts them (the start is waypoint 1).
    pub index: usize,
    pub lat: f64,
    pub lon: f64,
    pub alt: f64,
    /// The waypoint after this one, if any.
    pub next: Option<(f64, f64)>,
    /// How fast the leg to it is flown.
    pub pace: Pace,
    pub turn_rate: f64,
    pub bank_limit: f64,
    pub climb_limit: f64,
    pub roll_time: f64,
    pub transition_time: f64,
    /// How far from the waypoint the flight may pass, m.
    pub tolerance: f64,
}

/// The pace of a waypoint leg: the mission's one ground speed, or the time the waypoint is to
/// be passed (MATLAB's `TimeOfArrival`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pace {
    /// Ground speed, m/s.
    Speed(f64),
    /// Pass the waypoint `time` s after the start, at the ground speed (within `speeds`, m/s)
    /// that gets there then; the speed changes at the leg's start with an along-track
    /// acceleration of at most `acceleration` (m/s²).
    Arrive {
        time: f64,
        speeds: (f64, f64),
        acceleration: f64,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Mission {
    pub start: Start,
    pub legs: Vec<Leg>,
    /// A recorded track, flown instead of legs (then `legs` is empty and `start` its first
    /// fitted point).
    pub track: Option<std::sync::Arc<crate::track::Track>>,
}

impl Mission {
    /// A single leg at constant NED velocity: the seed's missions and `custom`.
    pub fn constant_velocity(
        lat: f64,
        lon: f64,
        alt: f64,
        v_n: [f64; 3],
        duration: f64,
    ) -> Mission {
        Mission {
            start: Start {
                lat,
                lon,
                alt,
                v_n: Some(v_n),
            },
            legs: vec![Leg::Cruise { duration }],
            track: None,
        }
    }

    pub fn built_in(name: &str) -> Option<Mission> {
        if name == "leans" {
            return Some(Mission::from_toml(LEANS).expect("the leans mission parses"));
        }
        let deg = |p: (f64, f64)| (p.0.to_radians(), p.1.to_radians());
        let (v_n, v_e) = match name {
            "london-amsterdam" => LONDON_AMSTERDAM,
            "london-glasgow" => LONDON_GLASGOW,
            "long-haul" => {
                return Some(Mission::geodesic(
                    LONDON,
                    deg(SINGAPORE),
                    LONG_HAUL_DURATION,
                ));
            }
            "transpolar" => {
                return Some(Mission::geodesic(
                    deg(SVALBARD),
                    deg(CHUKCHI_SEA),
                    TRANSPOLAR_DURATION,
                ));
            }
            _ => return None,
        };
        Some(Mission::constant_velocity(
            LONDON.0,
            LONDON.1,
            SEED_ALT,
            [v_n, v_e, 0.0],
            SEED_DURATION,
        ))
    }

    /// One great circle at the seed's altitude, flown in `duration` seconds.
    fn geodesic(from: (f64, f64), to: (f64, f64), duration: f64) -> Mission {
        let (s12, _, _) = schuler_nav::geodesic::inverse(from.0, from.1, to.0, to.1)
            .expect("the built-in great circles are not antipodal");
        Mission {
            start: Start {
                lat: from.0,
                lon: from.1,
                alt: SEED_ALT,
                v_n: None,
            },
            legs: vec![Leg::GreatCircle {
                to_lat: to.0,
                to_lon: to.1,
                speed: Some(s12 / duration),
                to_alt: None,
                transition_time: DEFAULT_BLEND,
            }],
            track: None,
        }
    }

    /// A recorded track (CSV, [`crate::track::parse_csv`]) fitted and flown from its first
    /// fitted point.
    pub fn from_track_csv(text: &str) -> Result<Mission, String> {
        let track = crate::track::Track::fit(&crate::track::parse_csv(text)?)?;
        let p = track.at(0.0);
        Ok(Mission {
            start: Start {
                lat: p.llh.0,
                lon: p.llh.1,
                alt: p.llh.2,
                v_n: Some(p.v_n.into()),
            },
            legs: Vec::new(),
            track: Some(std::sync::Arc::new(track)),
        })
    }
}

/// `x ≤ max`, or an error naming both in the user's units (`show` converts).
pub fn limit(
    what: &str,
    x: f64,
    max: f64,
    max_name: &str,
    unit: &str,
    show: fn(f64) -> f64,
) -> Result<(), String> {
    if x <= max {
        Ok(())
    } else {
        Err(format!(
            "{what} {:.3}{unit} exceeds {max_name} = {:.3}{unit}",
            show(x),
            show(max)
        ))
    }
}

/// The ranges the FMU's parameters declare, checked for missions from files as well.
pub fn check_start(s: &Start) -> Result<(), String> {
    use std::f64::consts::{FRAC_PI_2, PI};
    // In degrees first: a mission file may give either, and people think in degrees.
    if s.lat.is_nan() || s.lat.abs() > FRAC_PI_2 {
        return Err(format!(
            "start latitude {}° ({} rad) is outside [-90°, 90°]",
            s.lat.to_degrees(),
            s.lat
        ));
    }
    if s.lon.is_nan() || s.lon.abs() > PI {
        return Err(format!(
            "start longitude {}° ({} rad) is outside [-180°, 180°]",
            s.lon.to_degrees(),
            s.lon
        ));
    }
    check_alt("start altitude", s.alt)?;
    if let Some(v) = s.v_n
        && v.iter().any(|x| !x.is_finite())
    {
        return Err("start velocity must be finite".into());
    }
    Ok(())
}

/// Turn rate (rad/s, positive clockwise seen from above) of a coordinated turn:
/// tan φ = V ψ̇ / g.
pub fn turn_rate(turn: Turn, speed: f64, g: f64) -> Result<f64, String> {
    match turn {
        Turn::Rate(r) if r != 0.0 && r.is_finite() => {
            let bank = (speed * r / g).atan();
            if bank.abs() > MAX_BANK {
                return Err(format!(
                    "rate {r} rad/s at {speed} m/s needs a bank of {:.1}°, beyond ±80°",
                    bank.to_degrees()
                ));
            }
            Ok(r)
        }
        Turn::Bank(b) if b != 0.0 && b.abs() <= MAX_BANK => {
            if speed <= 0.0 {
                return Err("a banked turn needs a ground speed > 0".into());
            }
            Ok(g * b.tan() / speed)
        }
        Turn::Rate(r) => Err(format!("rate must be non-zero and finite, got {r}")),
        Turn::Bank(b) => Err(format!(
            "bank must be non-zero and within ±80°, got {b} rad"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_leans_mission_rolls_in_slowly_and_out_briskly() {
        let m = Mission::built_in("leans").unwrap();
        assert_eq!(m.legs.len(), 3);
        let Leg::Turn {
            turn: Turn::Bank(b),
            extent: Extent::Duration(d),
            roll_in,
            roll_out,
        } = m.legs[1]
        else {
            panic!("{:?}", m.legs[1]);
        };
        assert_eq!(
            (b.to_degrees().round(), d, roll_in, roll_out),
            (30.0, 93.0, 30.0, 3.0)
        );
        // roll_time alone sets both.
        let m = Mission::from_toml(
            "[start]\nlat = 0\nlon = 0\nalt = 0\nv_north = 100\n[[leg]]\ntype = \"turn\"\n\
             rate = 0.01\nduration = 20\nroll_time = 4\nroll_out_time = 2\n",
        )
        .unwrap();
        assert!(matches!(
            m.legs[0],
            Leg::Turn {
                roll_in: 4.0,
                roll_out: 2.0,
                ..
            }
        ));
    }

    #[test]
    fn a_bank_angle_gives_the_coordinated_turn_rate() {
        let r = turn_rate(Turn::Bank(0.5), 200.0, 9.8).unwrap();
        assert!((r - 9.8 * 0.5f64.tan() / 200.0).abs() < 1e-15);
        assert!(turn_rate(Turn::Bank(1.5), 200.0, 9.8).is_err());
    }
}
