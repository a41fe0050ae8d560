//! The flight contract: the instances and variables the app relies on, named once. `fly`,
//! `batch`, `allan` and the scenario side read the truth's position (`truth.lat` …), the INS's
//! (`ins.lat` …), its predicted σ (`ins.sigma_north` …) and position covariance, its NIS, its
//! `imu_grade` and `seed`, the receiver's `gnss.valid` and `gnss.fix_count`, the truth's
//! recorded-track fit; this module says which they are, finds them among a master's columns
//! once ([`Columns`]), and derives a flight's GNSS outages once, from the receiver's parameters
//! ([`GnssAiding`]).
//!
//! Knows the names and Schuler's IMU grades ([`schuler_nav::imu_grade`]); not the engine, the
//! scenario formats, nor what is done with a flight.

use anyhow::{Result, anyhow};
use schuler_nav::imu_grade::ImuGrade;

/// The instances a flight must have.
pub const TRUTH: &str = "truth";
pub const INS: &str = "ins";
/// The GNSS receiver (`aiding = "gnss"`) and the motion platform, when they fly.
pub const GNSS: &str = "gnss";
pub const MOTION: &str = "motion";

/// The INS's parameters the scenario's shortcuts `imu` and `seed` set.
pub const IMU_GRADE: &str = "imu_grade";
pub const SEED: &str = "seed";

/// The truth's and the INS's position (rad, rad, m): what the position error is of.
pub const TRUTH_POSITION: [&str; 3] = ["truth.lat", "truth.lon", "truth.alt"];
pub const INS_POSITION: [&str; 3] = ["ins.lat", "ins.lon", "ins.alt"];
/// The INS's predicted 1σ position error north, east, down (m).
pub const SIGMA: [&str; 3] = ["ins.sigma_north", "ins.sigma_east", "ins.sigma_down"];
/// The filter's position covariance beyond the σ outputs ([`SIGMA`]), m².
pub const COVARIANCE_OUTPUTS: [&str; 3] = ["ins.cov_pos_ne", "ins.cov_pos_nd", "ins.cov_pos_ed"];
/// The filter's normalized innovation squared of its last update.
pub const NIS: &str = "ins.nis";
/// The receiver's outputs that show an outage: `valid` false after the first fix.
pub const GNSS_VALID: &str = "gnss.valid";
pub const GNSS_FIX_COUNT: &str = "gnss.fix_count";

/// The truth's body angular rate (rad/s), what the INS integrates each step.
pub const TRUTH_BODY_RATE: [&str; 3] = ["truth.w_x", "truth.w_y", "truth.w_z"];

/// The largest rotation of the body in one step (ω·h, rad) before the INS's integration of the
/// step is a visible part of a flight's error. The strapdown update integrates each step's
/// rotation with a series in α = ω·h (coning, and sculling to third order in α:
/// [`schuler_nav::strapdown`]), whose error grows as α³: the aerobatic mission (roll rate up
/// to π rad/s) flown with the ideal IMU ends 0.4 mm off at α = 0.031 (h = 0.01 s), 0.42 m at
/// α = 0.31 (h = 0.1 s), 78 m at α = 1.6 (h = 0.5 s). At 0.1 rad that is about 13 mm over its
/// ten minutes, 1–2 % of the ~1 m σ of a GNSS-aided INS, the smallest error a flight shows.
pub const STEP_ROTATION_LIMIT: f64 = 0.1;

/// The motion platform's parameters its figures draw (the legs of its washout), as set or
/// else as the FMU's start values.
pub const MOTION_DRAWN: [&str; 2] = ["motion.leg_min", "motion.leg_max"];

/// The truth's variables of a recorded track's fit residual, in [`TrackFit`]'s order.
pub const TRACK_FIT: [&str; 4] = [
    "track_rms_horizontal",
    "track_max_horizontal",
    "track_rms_vertical",
    "track_max_vertical",
];

/// A recorded track's fit residual as the truth reports it (its calculated parameters
/// [`TRACK_FIT`]): the samples minus the fitted path at their times, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackFit {
    pub rms_horizontal: f64,
    pub max_horizontal: f64,
    pub rms_vertical: f64,
    pub max_vertical: f64,
}

impl TrackFit {
    /// From the [`TRACK_FIT`] values; `None` when all are 0, a mission that is not a track.
    pub fn from_values(v: [f64; 4]) -> Option<TrackFit> {
        v.iter().any(|x| *x != 0.0).then_some(TrackFit {
            rms_horizontal: v[0],
            max_horizontal: v[1],
            rms_vertical: v[2],
            max_vertical: v[3],
        })
    }
}

/// The grade the INS flies when none is given and its FMU declares no start value.
pub fn default_grade() -> &'static str {
    ImuGrade::Navigation.name()
}

/// The IMU grades the INS knows, by name (`ideal`, `seed`, `navigation` …).
pub fn grades() -> [&'static str; ImuGrade::ALL.len()] {
    ImuGrade::ALL.map(ImuGrade::name)
}

/// Whether `g` names an IMU grade of [`grades`].
pub fn is_grade(g: &str) -> bool {
    g.parse::<ImuGrade>().is_ok()
}

/// Where the variables of the contract are among a master's columns (`instance.variable`,
/// in recording order), found once: the position (required), and the σ, covariance and NIS
/// when recorded.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Columns {
    pub truth: [usize; 3],
    pub ins: [usize; 3],
    /// Each of [`SIGMA`], when recorded.
    pub sigma: [Option<usize>; 3],
    pub covariance: Option<[usize; 3]>,
    pub nis: Option<usize>,
}

impl Columns {
    /// Finds them; `who` (`fly`, `batch`) names the refusal of a column the position lacks
    /// ("fly needs the output truth.lat").
    pub fn find(columns: &[impl AsRef<str>], who: &str) -> Result<Columns> {
        let at = |name: &str| columns.iter().position(|c| c.as_ref() == name);
        let need = |name: &str| at(name).ok_or_else(|| anyhow!("{who} needs the output {name}"));
        let triad = |names: [&str; 3]| -> Option<[usize; 3]> {
            Some([at(names[0])?, at(names[1])?, at(names[2])?])
        };
        Ok(Columns {
            truth: [
                need(TRUTH_POSITION[0])?,
                need(TRUTH_POSITION[1])?,
                need(TRUTH_POSITION[2])?,
            ],
            ins: [
                need(INS_POSITION[0])?,
                need(INS_POSITION[1])?,
                need(INS_POSITION[2])?,
            ],
            sigma: SIGMA.map(at),
            covariance: triad(COVARIANCE_OUTPUTS),
            nis: at(NIS),
        })
    }

    /// All three σ, when recorded.
    pub fn sigma(&self) -> Option<[usize; 3]> {
        Some([self.sigma[0]?, self.sigma[1]?, self.sigma[2]?])
    }

    /// What the filter's scores read, in this order: the three σ, the covariance, the NIS.
    pub fn filter(&self) -> Option<[usize; 7]> {
        let [s0, s1, s2] = self.sigma()?;
        let [c0, c1, c2] = self.covariance?;
        Some([s0, s1, s2, c0, c1, c2, self.nis?])
    }
}

/// How the INS filters GNSS fixes, derived once from the parameters when the flight is
/// prepared: the receiver's outages and the degrees of freedom of one update.
#[derive(Debug, Clone, PartialEq)]
pub struct GnssAiding {
    /// (start, duration), s: `outage_start`/`outage_duration` and the `outages` list, those of
    /// a positive duration, checked as the receiver checks them ([`schuler_nav::outages`]).
    pub outages: Vec<(f64, f64)>,
    /// 3 (position), or 6 (`position-velocity`).
    pub dof: f64,
}

/// The INS's inputs its navigation reads, by its parameters: the IMU signals (`imu_input`:
/// `increments` reads `dtheta_*`, `dvel_*`; `rates` reads `f_*`, `w_*`), the reference
/// altitude of the baro loop (`altitude_aiding = "baro"`: `alt_ref`), and the GNSS fixes its
/// filter takes (`gnss_aiding`: `position` reads `gnss_lat`, `gnss_lon`, `gnss_alt` and the
/// counter `gnss_fix_count`; `position-velocity` also `gnss_v_*`). The `truth_*` inputs feed
/// only its NEES output: not needed. A flight with one of these fed by nothing is refused.
pub fn ins_needs(imu_input: &str, altitude_aiding: &str, gnss_aiding: &str) -> Vec<String> {
    let axes = |names: &[&str]| -> Vec<String> {
        names
            .iter()
            .flat_map(|n| ["x", "y", "z"].map(|a| format!("{n}_{a}")))
            .collect()
    };
    let mut v = match imu_input {
        "rates" => axes(&["f", "w"]),
        _ => axes(&["dtheta", "dvel"]),
    };
    if altitude_aiding == "baro" {
        v.push("alt_ref".into());
    }
    if gnss_aiding != "none" {
        v.extend(["gnss_lat", "gnss_lon", "gnss_alt"].map(String::from));
        if gnss_aiding == "position-velocity" {
            v.extend(["gnss_v_north", "gnss_v_east", "gnss_v_down"].map(String::from));
        }
        v.push("gnss_fix_count".into());
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_are_found_once() {
        let names = [
            "truth.lat",
            "truth.lon",
            "truth.alt",
            "ins.lat",
            "ins.lon",
            "ins.alt",
            "ins.sigma_north",
            "ins.sigma_east",
            "ins.sigma_down",
        ];
        let c = Columns::find(&names, "batch").unwrap();
        assert_eq!((c.truth, c.ins), ([0, 1, 2], [3, 4, 5]));
        assert_eq!(c.sigma(), Some([6, 7, 8]));
        assert_eq!(c.filter(), None);
        let e = Columns::find(&names[1..], "fly").unwrap_err().to_string();
        assert_eq!(e, "fly needs the output truth.lat");
    }
}
