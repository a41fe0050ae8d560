//! The scenarios Schuler ships (the seed's two flights, and its flight-simulator case of the
//! leans) and the default wiring of the truth, the INS and the motion platform that every
//! scenario without `[[connection]]`s gets.
//!
//! Built from [`crate::scenario::spec`] alone: this module reads no file and opens no FMU.

use crate::scenario::spec::{
    ConnectionSpec, FlyScenario, FmuSource, Location, ParamSpec, ParamValue, Wiring,
};
use cosim::Kind;

/// The built-in scenarios: name and one line.
pub const BUILT_IN: &[(&str, &str)] = &[
    (
        "london-amsterdam",
        "seed flight 1: London -> Amsterdam, 10 km, V_N 26.78 m/s, V_E 94.69 m/s, 1 h (default)",
    ),
    (
        "london-glasgow",
        "seed flight 2: London -> Glasgow, 10 km, V_N 134.3 m/s, V_E -71.76 m/s, 1 h",
    ),
    (
        "leans",
        "the seed's Type 1 disorientation on the motion platform: a 30 deg turn rolled into \
         below threshold (30 s), held 60 s, rolled out of in 3 s; 233 s",
    ),
    (
        "long-haul",
        "London -> Singapore along the WGS-84 great circle, 10 km, 215.5 m/s, 14 h",
    ),
    (
        "transpolar",
        "Svalbard -> North Pole -> Chukchi Sea along the great circle, 10 km, 236.2 m/s, 4 h",
    ),
];

/// The `leans` scenario's length (the truth's `leans` mission) and its output interval, s.
const LEANS_STOP: f64 = 233.0;
const LEANS_INTERVAL: f64 = 0.1;

/// The FMUs Schuler ships, as a scenario's `[fmus]` without one.
pub(crate) fn shipped_fmus() -> Vec<(String, FmuSource, Option<Location>)> {
    ["truth", "ins"]
        .iter()
        .map(|id| (id.to_string(), FmuSource::Shipped(id.to_string()), None))
        .collect()
}

/// The default wiring: the truth's altitude aids the INS, the IMU signals it reads feed it
/// (the increments, or with `imu_input = "rates"` every IMU signal by name), and the truth's
/// initial state (`lat` … `yaw`) starts it (`lat0` … `yaw0`).
pub fn default_connections(rates: bool) -> Vec<ConnectionSpec> {
    let c = |from: &str, to: &str, kind, suffix: &str| ConnectionSpec {
        from: from.into(),
        to: to.into(),
        kind,
        suffix: suffix.into(),
        at: None,
    };
    let mut v = vec![c("truth.alt", "ins.alt_ref", Kind::Input, "")];
    if rates {
        v.push(c("truth", "ins", Kind::Input, ""));
    } else {
        for axis in ["x", "y", "z"] {
            for signal in ["dtheta", "dvel"] {
                let name = format!("{signal}_{axis}");
                v.push(c(
                    &format!("truth.{name}"),
                    &format!("ins.{name}"),
                    Kind::Input,
                    "",
                ));
            }
        }
    }
    v.push(c("truth", "ins", Kind::Parameter, "0"));
    v
}

/// The default wiring of a `motion` instance: the truth's specific force and angular rate by
/// name (`f_*`, `w_*`), and its attitude to `aircraft_roll`, `aircraft_pitch`, `aircraft_yaw`.
pub fn motion_connections() -> Vec<ConnectionSpec> {
    let c = |from: &str, to: &str| ConnectionSpec {
        from: from.into(),
        to: to.into(),
        kind: Kind::Input,
        suffix: String::new(),
        at: None,
    };
    let mut v: Vec<ConnectionSpec> = ["roll", "pitch", "yaw"]
        .iter()
        .map(|a| c(&format!("truth.{a}"), &format!("motion.aircraft_{a}")))
        .collect();
    v.push(c("truth", "motion"));
    v
}

/// The wiring `aiding = "gnss"` adds: the truth's position and velocity into the receiver
/// (`lat` → `lat_true` …), and with a lever arm its attitude and body rate too (without one the
/// receiver needs neither, and a truth output nobody reads is one the truth need not compute);
/// the fixes and their counter into the INS (`lat` → `gnss_lat` …, `fix_count` →
/// `gnss_fix_count`). The INS's `truth_*` inputs (for its NEES output) are left unconnected:
/// every connection costs each step.
pub fn gnss_connections(lever_arm: bool) -> Vec<ConnectionSpec> {
    let c = |from: String, to: String| ConnectionSpec {
        from,
        to,
        kind: Kind::Input,
        suffix: String::new(),
        at: None,
    };
    let mut truth = vec!["lat", "lon", "alt", "v_north", "v_east", "v_down"];
    if lever_arm {
        truth.extend(["roll", "pitch", "yaw", "w_x", "w_y", "w_z"]);
    }
    let mut v: Vec<ConnectionSpec> = truth
        .iter()
        .map(|n| c(format!("truth.{n}"), format!("gnss.{n}_true")))
        .collect();
    for name in [
        "lat",
        "lon",
        "alt",
        "v_north",
        "v_east",
        "v_down",
        "fix_count",
    ] {
        v.push(c(format!("gnss.{name}"), format!("ins.gnss_{name}")));
    }
    v
}

impl FlyScenario {
    /// The built-in scenario of this name, if there is one.
    pub fn built_in(name: &str) -> Option<FlyScenario> {
        let (name, description) = BUILT_IN.iter().find(|(n, _)| *n == name)?;
        let leans = *name == "leans";
        let mut fmus = shipped_fmus();
        if leans {
            fmus.push(("motion".into(), FmuSource::Shipped("motion".into()), None));
        }
        Some(FlyScenario {
            name: name.to_string(),
            description: Some(description.to_string()),
            file: None,
            fmus,
            connections: None,
            wiring: Wiring::Add,
            parameters: vec![ParamSpec {
                instance: "truth".into(),
                var: "mission".into(),
                value: ParamValue::Str(name.to_string()),
                at: None,
            }],
            imu: None,
            seed: None,
            step: None,
            stop_time: leans.then_some((LEANS_STOP, None)),
            output_interval: leans.then_some((LEANS_INTERVAL, None)),
            algorithm: None,
            aiding: None,
            sets: Vec::new(),
            fmu_dir: None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_leans_scenario_flies_the_motion_platform_over_the_leans_mission() {
        let s = FlyScenario::built_in("leans").unwrap();
        let names: Vec<&str> = s.fmus.iter().map(|(n, _, _)| n.as_str()).collect();
        assert_eq!(names, ["truth", "ins", "motion"]);
        assert_eq!(s.parameters[0].value, ParamValue::Str("leans".into()));
        // 20 s level, 93 s of turn, 120 s level: the mission's end.
        assert_eq!(s.stop_time, Some((20.0 + 93.0 + 120.0, None)));
        assert!(
            FlyScenario::built_in("london-amsterdam")
                .unwrap()
                .fmus
                .len()
                == 2
        );
        let m = motion_connections();
        assert_eq!(m.len(), 4);
        assert_eq!(
            (m[0].from.as_str(), m[0].to.as_str()),
            ("truth.roll", "motion.aircraft_roll")
        );
        assert_eq!((m[3].from.as_str(), m[3].to.as_str()), ("truth", "motion"));
    }
}
