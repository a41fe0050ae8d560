//! The mission file reader: a TOML mission (legs, or waypoints) into a [`Mission`], every key
//! checked and errors carrying the line and column (the format is [`super`]'s doc).
//!
//! It must not know how a mission is flown.

use serde::Deserialize;

use super::{
    DEFAULT_BLEND, DEG, Direction, Extent, Leg, MAX_BANK, Mission, Pace, Pull, Start, Target, Turn,
    Waypoint, check_start, limit,
};
use crate::ranges::check_alt;

const MAX_CLIMB: f64 = 45.0 * DEG;
/// Aerobatic manoeuvres blend their rates in and out faster.
const AEROBATIC_BLEND: f64 = 1.0;
const DEFAULT_MAX_G: f64 = 9.0;
const DEFAULT_MAX_PITCH_RATE: f64 = 30.0 * DEG;
const DEFAULT_MAX_ROLL_RATE: f64 = 360.0 * DEG;
const IMMELMANN_ROLL_RATE: f64 = 90.0 * DEG;
/// Standard rate: 3°/s.
const STANDARD_RATE: f64 = 3.0 * DEG;
const DEFAULT_BANK_LIMIT: f64 = 30.0 * DEG;
const DEFAULT_CLIMB_LIMIT: f64 = 10.0 * DEG;
const DEFAULT_WAYPOINT_TRANSITION: f64 = 10.0;
const DEFAULT_TOLERANCE: f64 = 1000.0;
/// The ground speeds a timed waypoint leg may ask for, m/s: from a light aircraft's cruise
/// to about Mach 1 at sea level.
const DEFAULT_MIN_SPEED: f64 = 50.0;
const DEFAULT_MAX_SPEED: f64 = 340.0;
/// The largest along-track acceleration of a timed waypoint mission's speed changes, m/s²
/// (about 0.05 g, an airliner's).
const DEFAULT_WAYPOINT_ACCELERATION: f64 = 0.5;

impl Mission {
    /// Parses a mission file; errors carry the line and column.
    pub fn from_toml(text: &str) -> Result<Mission, String> {
        let raw: RawMission = toml::from_str(text).map_err(|e| {
            let msg = e.message().to_owned();
            match e.span() {
                Some(span) => {
                    let (line, col) = line_col(text, span.start);
                    format!("line {line}, column {col}: {msg}")
                }
                None => msg,
            }
        })?;
        raw.resolve()
    }
}

fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMission {
    start: Option<RawStart>,
    #[serde(rename = "leg", default)]
    legs: Vec<RawLeg>,
    waypoints: Option<RawWaypoints>,
    #[serde(rename = "waypoint", default)]
    waypoint_list: Vec<RawWaypoint>,
}

/// The settings of a waypoint mission.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWaypoints {
    speed: Option<f64>,
    min_speed: Option<f64>,
    max_speed: Option<f64>,
    acceleration: Option<f64>,
    turn_rate: Option<f64>,
    turn_rate_deg: Option<f64>,
    bank_limit: Option<f64>,
    bank_limit_deg: Option<f64>,
    climb_limit: Option<f64>,
    climb_limit_deg: Option<f64>,
    roll_time: Option<f64>,
    transition_time: Option<f64>,
    tolerance: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWaypoint {
    lat: Option<f64>,
    lat_deg: Option<f64>,
    lon: Option<f64>,
    lon_deg: Option<f64>,
    alt: f64,
    tolerance: Option<f64>,
    time: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStart {
    lat: Option<f64>,
    lat_deg: Option<f64>,
    lon: Option<f64>,
    lon_deg: Option<f64>,
    alt: f64,
    v_north: Option<f64>,
    v_east: Option<f64>,
    v_down: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLeg {
    #[serde(rename = "type")]
    kind: String,
    duration: Option<f64>,
    rate: Option<f64>,
    rate_deg: Option<f64>,
    bank: Option<f64>,
    bank_deg: Option<f64>,
    heading_change: Option<f64>,
    heading_change_deg: Option<f64>,
    roll_time: Option<f64>,
    roll_in_time: Option<f64>,
    roll_out_time: Option<f64>,
    to_alt: Option<f64>,
    transition_time: Option<f64>,
    to_speed: Option<f64>,
    acceleration: Option<f64>,
    to_lat: Option<f64>,
    to_lat_deg: Option<f64>,
    to_lon: Option<f64>,
    to_lon_deg: Option<f64>,
    speed: Option<f64>,
    course: Option<f64>,
    course_deg: Option<f64>,
    direction: Option<String>,
    load_factor: Option<f64>,
    max_g: Option<f64>,
    max_rate: Option<f64>,
    max_rate_deg: Option<f64>,
    roll_rate: Option<f64>,
    roll_rate_deg: Option<f64>,
}

/// One of `rad` or `deg` (converted), naming the field when both or neither are there.
fn angle(what: &str, rad: Option<f64>, deg: Option<f64>) -> Result<Option<f64>, String> {
    match (rad, deg) {
        (Some(_), Some(_)) => Err(format!("give {what} or {what}_deg, not both")),
        (Some(r), None) => Ok(Some(r)),
        (None, Some(d)) => Ok(Some(d.to_radians())),
        (None, None) => Ok(None),
    }
}

fn required(what: &str, v: Option<f64>) -> Result<f64, String> {
    v.ok_or_else(|| format!("{what} is required"))
}

fn positive(what: &str, v: f64) -> Result<f64, String> {
    if v > 0.0 && v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{what} must be > 0, got {v}"))
    }
}

/// Exactly one of two alternatives.
fn one_of<A, B>(a: (&str, Option<A>), b: (&str, Option<B>)) -> Result<Result<A, B>, String> {
    match (a.1, b.1) {
        (Some(x), None) => Ok(Ok(x)),
        (None, Some(y)) => Ok(Err(y)),
        (Some(_), Some(_)) => Err(format!("give {} or {}, not both", a.0, b.0)),
        (None, None) => Err(format!("give {} or {}", a.0, b.0)),
    }
}

impl RawMission {
    fn resolve(self) -> Result<Mission, String> {
        if let Some(w) = &self.waypoints {
            if self.start.is_some() || !self.legs.is_empty() {
                return Err(
                    "a waypoint mission starts at its first [[waypoint]]: give [waypoints] and \
                     [[waypoint]]s, or [start] and [[leg]]s, not both"
                        .into(),
                );
            }
            return w.resolve(&self.waypoint_list);
        }
        if !self.waypoint_list.is_empty() {
            return Err("[[waypoint]]s need a [waypoints] table (speed or times, limits)".into());
        }
        let s = self.start.as_ref().ok_or("[start] is required")?;
        let lat = angle("start.lat", s.lat, s.lat_deg)?.ok_or("start.lat is required")?;
        let lon = angle("start.lon", s.lon, s.lon_deg)?.ok_or("start.lon is required")?;
        let v_n = match (s.v_north, s.v_east, s.v_down) {
            (None, None, None) => None,
            (n, e, d) => Some([n.unwrap_or(0.0), e.unwrap_or(0.0), d.unwrap_or(0.0)]),
        };
        let legs = self
            .legs
            .iter()
            .enumerate()
            .map(|(i, l)| {
                l.resolve()
                    .map_err(|e| format!("leg {} ({}): {e}", i + 1, l.kind))
            })
            .collect::<Result<Vec<_>, _>>()?;
        if legs.is_empty() {
            return Err("a mission needs at least one [[leg]]".into());
        }
        let mission = Mission {
            start: Start {
                lat,
                lon,
                alt: s.alt,
                v_n,
            },
            legs,
            track: None,
        };
        check_start(&mission.start)?;
        Ok(mission)
    }
}

impl RawLeg {
    fn resolve(&self) -> Result<Leg, String> {
        match self.kind.as_str() {
            "cruise" => Ok(Leg::Cruise {
                duration: positive("duration", required("duration", self.duration)?)?,
            }),
            "turn" => {
                let rate = angle("rate", self.rate, self.rate_deg)?;
                let bank = angle("bank", self.bank, self.bank_deg)?;
                let turn = match one_of(("rate", rate), ("bank", bank))? {
                    Ok(r) => Turn::Rate(r),
                    Err(b) => Turn::Bank(b),
                };
                let change = angle(
                    "heading_change",
                    self.heading_change,
                    self.heading_change_deg,
                )?;
                let extent = match one_of(("duration", self.duration), ("heading_change", change))?
                {
                    Ok(d) => Extent::Duration(positive("duration", d)?),
                    Err(c) => Extent::Until(c),
                };
                let roll_time = positive("roll_time", self.roll_time.unwrap_or(DEFAULT_BLEND))?;
                let roll_in = positive("roll_in_time", self.roll_in_time.unwrap_or(roll_time))?;
                let roll_out = positive("roll_out_time", self.roll_out_time.unwrap_or(roll_time))?;
                Ok(Leg::Turn {
                    turn,
                    extent,
                    roll_in,
                    roll_out,
                })
            }
            "climb" => {
                let rate = required("rate", self.rate)?;
                let extent = match one_of(("duration", self.duration), ("to_alt", self.to_alt))? {
                    Ok(d) => Extent::Duration(positive("duration", d)?),
                    Err(h) => Extent::Until(h),
                };
                let transition_time = positive(
                    "transition_time",
                    self.transition_time.unwrap_or(DEFAULT_BLEND),
                )?;
                Ok(Leg::Climb {
                    rate,
                    extent,
                    transition_time,
                })
            }
            "speed" => Ok(Leg::Speed {
                to_speed: positive("to_speed", required("to_speed", self.to_speed)?)?,
                acceleration: positive(
                    "acceleration",
                    required("acceleration", self.acceleration)?,
                )?,
            }),
            "great_circle" => {
                let (to_lat, to_lon) = self.point()?.ok_or("to_lat and to_lon are required")?;
                if let Some(h) = self.to_alt {
                    check_alt("to_alt", h)?;
                }
                Ok(Leg::GreatCircle {
                    to_lat,
                    to_lon,
                    speed: self.speed.map(|v| positive("speed", v)).transpose()?,
                    to_alt: self.to_alt,
                    transition_time: self.blend("transition_time", self.transition_time)?,
                })
            }
            "turn_to" => {
                let rate = angle("rate", self.rate, self.rate_deg)?;
                let bank = angle("bank", self.bank, self.bank_deg)?;
                let turn = match one_of(("rate", rate), ("bank", bank))? {
                    Ok(r) => Turn::Rate(positive_angle("rate", r, "°/s")?),
                    Err(b) => Turn::Bank(positive_angle("bank", b, "°")?),
                };
                let course = angle("course", self.course, self.course_deg)?;
                let target = match one_of(("course", course), ("to_lat/to_lon", self.point()?))? {
                    Ok(c) => Target::Course(c),
                    Err((lat, lon)) => Target::Towards { lat, lon },
                };
                let direction = match self.direction.as_deref() {
                    None | Some("shortest") => Direction::Shortest,
                    Some("left") => Direction::Left,
                    Some("right") => Direction::Right,
                    Some(other) => {
                        return Err(format!(
                            "direction \"{other}\" is not one of left, right, shortest"
                        ));
                    }
                };
                Ok(Leg::TurnTo {
                    turn,
                    target,
                    direction,
                    roll_time: self.blend("roll_time", self.roll_time)?,
                })
            }
            "aileron_roll" => {
                let rate = angle("rate", self.rate, self.rate_deg)?.ok_or("rate is required")?;
                let max_rate = self.max_rate(DEFAULT_MAX_ROLL_RATE)?;
                limit(
                    "rate",
                    rate.abs(),
                    max_rate,
                    "max_rate",
                    "°/s",
                    f64::to_degrees,
                )?;
                if rate == 0.0 {
                    return Err("rate must be non-zero (> 0 rolls right, < 0 left)".into());
                }
                Ok(Leg::AileronRoll {
                    rate,
                    roll_time: positive("roll_time", self.roll_time.unwrap_or(AEROBATIC_BLEND))?,
                })
            }
            "loop" | "immelmann" => {
                let rate = angle("rate", self.rate, self.rate_deg)?;
                let pull = match one_of(("load_factor", self.load_factor), ("rate", rate))? {
                    Ok(n) if n > 1.0 && n.is_finite() => Pull::LoadFactor(n),
                    Ok(n) => return Err(format!("load_factor must be > 1 g, got {n} g")),
                    Err(q) => Pull::Rate(positive_angle("rate", q, "°/s")?),
                };
                let roll_rate = angle("roll_rate", self.roll_rate, self.roll_rate_deg)?
                    .unwrap_or(IMMELMANN_ROLL_RATE);
                let roll_rate = positive_angle("roll_rate", roll_rate, "°/s")?;
                if self.kind == "loop" && (self.roll_rate.is_some() || self.roll_rate_deg.is_some())
                {
                    return Err("roll_rate is for an immelmann's half roll, not a loop".into());
                }
                Ok(Leg::Loop {
                    pull,
                    immelmann: self.kind == "immelmann",
                    transition_time: positive(
                        "transition_time",
                        self.transition_time.unwrap_or(AEROBATIC_BLEND),
                    )?,
                    roll_rate,
                    max_g: positive("max_g", self.max_g.unwrap_or(DEFAULT_MAX_G))?,
                    max_rate: self.max_rate(DEFAULT_MAX_PITCH_RATE)?,
                })
            }
            other => Err(format!(
                "unknown leg type \"{other}\" (valid: cruise, turn, climb, speed, great_circle, \
                 turn_to, aileron_roll, loop, immelmann)"
            )),
        }
    }

    /// `to_lat` and `to_lon`, both or neither.
    fn point(&self) -> Result<Option<(f64, f64)>, String> {
        let lat = angle("to_lat", self.to_lat, self.to_lat_deg)?;
        let lon = angle("to_lon", self.to_lon, self.to_lon_deg)?;
        match (lat, lon) {
            (Some(lat), Some(lon)) => {
                check_lat_lon("to_lat/to_lon", lat, lon)?;
                Ok(Some((lat, lon)))
            }
            (None, None) => Ok(None),
            _ => Err("give both to_lat and to_lon".into()),
        }
    }

    fn blend(&self, what: &str, t: Option<f64>) -> Result<f64, String> {
        positive(what, t.unwrap_or(DEFAULT_BLEND))
    }

    fn max_rate(&self, default: f64) -> Result<f64, String> {
        let r = angle("max_rate", self.max_rate, self.max_rate_deg)?.unwrap_or(default);
        positive_angle("max_rate", r, "°/s")
    }
}

impl RawWaypoints {
    fn resolve(&self, list: &[RawWaypoint]) -> Result<Mission, String> {
        if list.len() < 2 {
            return Err(format!(
                "a waypoint mission needs at least two [[waypoint]]s, got {}",
                list.len()
            ));
        }
        let paces = self.paces(list)?;
        let turn_rate = angle("waypoints.turn_rate", self.turn_rate, self.turn_rate_deg)?
            .unwrap_or(STANDARD_RATE);
        let turn_rate = positive_angle("waypoints.turn_rate", turn_rate, "°/s")?;
        let bank_limit = angle("waypoints.bank_limit", self.bank_limit, self.bank_limit_deg)?
            .unwrap_or(DEFAULT_BANK_LIMIT);
        limit(
            "waypoints.bank_limit",
            positive_angle("waypoints.bank_limit", bank_limit, "°")?,
            MAX_BANK,
            "the truth's limit",
            "°",
            f64::to_degrees,
        )?;
        let climb_limit = angle(
            "waypoints.climb_limit",
            self.climb_limit,
            self.climb_limit_deg,
        )?
        .unwrap_or(DEFAULT_CLIMB_LIMIT);
        limit(
            "waypoints.climb_limit",
            positive_angle("waypoints.climb_limit", climb_limit, "°")?,
            MAX_CLIMB,
            "the truth's limit",
            "°",
            f64::to_degrees,
        )?;
        let roll_time = positive(
            "waypoints.roll_time",
            self.roll_time.unwrap_or(DEFAULT_BLEND),
        )?;
        let transition_time = positive(
            "waypoints.transition_time",
            self.transition_time.unwrap_or(DEFAULT_WAYPOINT_TRANSITION),
        )?;
        let tolerance = positive(
            "waypoints.tolerance",
            self.tolerance.unwrap_or(DEFAULT_TOLERANCE),
        )?;
        let points = list
            .iter()
            .enumerate()
            .map(|(i, w)| {
                let what = format!("waypoint {}", i + 1);
                let lat = angle(&format!("{what} lat"), w.lat, w.lat_deg)?
                    .ok_or(format!("{what}: lat is required"))?;
                let lon = angle(&format!("{what} lon"), w.lon, w.lon_deg)?
                    .ok_or(format!("{what}: lon is required"))?;
                check_lat_lon(&what, lat, lon)?;
                check_alt(&format!("{what} altitude"), w.alt)?;
                let tol = w
                    .tolerance
                    .map(|t| positive(&format!("{what} tolerance"), t))
                    .transpose()?;
                Ok((lat, lon, w.alt, tol.unwrap_or(tolerance)))
            })
            .collect::<Result<Vec<_>, String>>()?;
        let legs = (1..points.len())
            .map(|i| {
                let (lat, lon, alt, tolerance) = points[i];
                Leg::Waypoint(Waypoint {
                    index: i + 1,
                    lat,
                    lon,
                    alt,
                    next: points.get(i + 1).map(|p| (p.0, p.1)),
                    pace: paces[i],
                    turn_rate,
                    bank_limit,
                    climb_limit,
                    roll_time,
                    transition_time,
                    tolerance,
                })
            })
            .collect();
        let (lat, lon, alt, _) = points[0];
        Ok(Mission {
            start: Start {
                lat,
                lon,
                alt,
                v_n: None,
            },
            legs,
            track: None,
        })
    }
}

impl RawWaypoints {
    /// Each waypoint's pace (the first's unused): `[waypoints] speed`, or a `time` on every
    /// waypoint, increasing from 0 at the first.
    fn paces(&self, list: &[RawWaypoint]) -> Result<Vec<Pace>, String> {
        let timed = list.iter().position(|w| w.time.is_some());
        if let Some(speed) = self.speed {
            if let Some(i) = timed {
                return Err(format!(
                    "waypoint {}: give [waypoints] speed or a time on every waypoint, not both",
                    i + 1
                ));
            }
            for (what, x) in [
                ("min_speed", self.min_speed),
                ("max_speed", self.max_speed),
                ("acceleration", self.acceleration),
            ] {
                if x.is_some() {
                    return Err(format!(
                        "waypoints.{what} is for waypoints with times; with one speed it has no \
                         use"
                    ));
                }
            }
            let speed = positive("waypoints.speed", speed)?;
            return Ok(vec![Pace::Speed(speed); list.len()]);
        }
        if timed.is_none() {
            return Err(
                "give [waypoints] speed (m/s), or a time (s from the start) on every [[waypoint]]"
                    .into(),
            );
        }
        let speed = |what: &str, x: Option<f64>, default: f64| {
            positive(&format!("waypoints.{what}"), x.unwrap_or(default))
        };
        let speeds = (
            speed("min_speed", self.min_speed, DEFAULT_MIN_SPEED)?,
            speed("max_speed", self.max_speed, DEFAULT_MAX_SPEED)?,
        );
        if speeds.0 >= speeds.1 {
            return Err(format!(
                "waypoints.min_speed {} m/s must be below max_speed {} m/s",
                speeds.0, speeds.1
            ));
        }
        let acceleration = positive(
            "waypoints.acceleration",
            self.acceleration.unwrap_or(DEFAULT_WAYPOINT_ACCELERATION),
        )?;
        let mut before = 0.0;
        list.iter()
            .enumerate()
            .map(|(i, w)| {
                let time = match (i, w.time) {
                    (0, None | Some(0.0)) => 0.0,
                    (0, Some(t)) => {
                        return Err(format!(
                            "waypoint 1: time must be 0 s (the flight starts there), got {t} s"
                        ));
                    }
                    (_, None) => {
                        return Err(format!(
                            "waypoint {}: time is required (the other waypoints have one; or \
                             give [waypoints] speed for the whole mission)",
                            i + 1
                        ));
                    }
                    (_, Some(t)) if !(t > before && t.is_finite()) => {
                        return Err(format!(
                            "waypoint {}: time {t} s is not after waypoint {}'s {before} s",
                            i + 1,
                            i
                        ));
                    }
                    (_, Some(t)) => t,
                };
                before = time;
                Ok(Pace::Arrive {
                    time,
                    speeds,
                    acceleration,
                })
            })
            .collect()
    }
}

/// An angle or angular rate that must be > 0, named in degrees.
fn positive_angle(what: &str, x: f64, unit: &str) -> Result<f64, String> {
    if x > 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(format!(
            "{what} must be > 0{unit}, got {}{unit}",
            x.to_degrees()
        ))
    }
}

fn check_lat_lon(what: &str, lat: f64, lon: f64) -> Result<(), String> {
    use std::f64::consts::{FRAC_PI_2, PI};
    if lat.abs() <= FRAC_PI_2 && lon.abs() <= PI {
        Ok(())
    } else {
        Err(format!(
            "{what}: ({:.6}°, {:.6}°) is outside latitude [-90°, 90°], longitude [-180°, 180°]",
            lat.to_degrees(),
            lon.to_degrees()
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fields a struct of the reader takes, as serde lists them for an unknown one.
    fn fields<T: serde::de::DeserializeOwned + std::fmt::Debug>(toml_text: &str) -> Vec<String> {
        let e = toml::from_str::<T>(toml_text).unwrap_err().to_string();
        let list = e
            .split("expected one of ")
            .nth(1)
            .unwrap_or_else(|| panic!("{e}"));
        list.split(',')
            .map(|f| f.trim().trim_matches('`').to_owned())
            .filter(|f| !f.is_empty())
            .collect()
    }

    #[test]
    fn docs_missions_md_lists_every_key_and_leg_type_the_reader_takes() {
        let doc = include_str!("../../../docs/missions.md");
        let documented = |key: &str| {
            [
                format!("`{key}`"),
                format!("`[{key}]`"),
                format!("`[[{key}]]`"),
            ]
            .iter()
            .any(|k| doc.contains(k.as_str()))
        };
        let all = [
            fields::<RawMission>("zzz = 1"),
            fields::<RawStart>("alt = 0\nzzz = 1"),
            fields::<RawLeg>("type = \"cruise\"\nzzz = 1"),
            fields::<RawWaypoints>("speed = 1\nzzz = 1"),
            fields::<RawWaypoint>("alt = 0\nzzz = 1"),
        ];
        let mut n = 0;
        for key in all.iter().flatten() {
            assert!(
                documented(key),
                "docs/missions.md does not document `{key}`"
            );
            n += 1;
        }
        assert!(n > 50, "{n} keys");
        let e = Mission::from_toml("[start]\nlat=0\nlon=0\nalt=0\n[[leg]]\ntype = \"x\"\n")
            .unwrap_err();
        let types = e.split("(valid: ").nth(1).unwrap().trim_end_matches(')');
        for t in types.split(", ") {
            assert!(
                doc.contains(&format!("| `{t}` |")),
                "leg type {t} not documented"
            );
        }
    }

    #[test]
    fn a_full_mission_file_parses() {
        let m = Mission::from_toml(
            r#"
            [start]
            lat_deg = 45
            lon = 0.1
            alt = 5000
            v_north = 200
            [[leg]]
            type = "turn"
            bank_deg = 30
            heading_change_deg = 90
            [[leg]]
            type = "climb"
            rate = 10
            to_alt = 6000
            "#,
        )
        .unwrap();
        assert_eq!(m.start.lat, 45f64.to_radians());
        assert_eq!(m.start.v_n, Some([200.0, 0.0, 0.0]));
        assert!(
            matches!(m.legs[0], Leg::Turn { turn: Turn::Bank(b), extent: Extent::Until(c), .. }
            if b == 30f64.to_radians() && c == 90f64.to_radians())
        );
        assert!(matches!(
            m.legs[1],
            Leg::Climb {
                rate: 10.0,
                extent: Extent::Until(6000.0),
                ..
            }
        ));
    }

    #[test]
    fn syntax_errors_carry_line_and_column() {
        let e = Mission::from_toml("[start]\nlat = 0.1\nlon = = 2\n").unwrap_err();
        assert!(e.starts_with("line 3, column"), "{e}");
    }

    #[test]
    fn bad_legs_are_named() {
        let base = "[start]\nlat = 0.1\nlon = 0.2\nalt = 100\n";
        let e =
            Mission::from_toml(&format!("{base}[[leg]]\ntype = \"barrel_roll\"\n")).unwrap_err();
        assert!(e.contains("leg 1") && e.contains("unknown leg type"), "{e}");
        let e = Mission::from_toml(&format!(
            "{base}[[leg]]\ntype = \"cruise\"\nduration = -1\n"
        ))
        .unwrap_err();
        assert!(e.contains("duration must be > 0"), "{e}");
        let e = Mission::from_toml(&format!(
            "{base}[[leg]]\ntype = \"turn\"\nrate = 0.1\nbank = 0.2\nduration = 10\n"
        ))
        .unwrap_err();
        assert!(e.contains("rate or bank, not both"), "{e}");
        let e = Mission::from_toml(
            "[start]\nlat = 2\nlon = 0\nalt = 0\n[[leg]]\ntype = \"cruise\"\nduration = 1\n",
        )
        .unwrap_err();
        assert!(e.contains("latitude"), "{e}");
    }
}
