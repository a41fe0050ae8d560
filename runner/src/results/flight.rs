//! The results of one flight: the rows kept for the plots ([`Recorded`]) and the summary
//! ([`Summary`], as `summary.json` holds it). Plain data: no files, no FMUs, no figures.

use schuler_nav::error::NM;
use schuler_nav::wgs84;
use serde_json::{Value as Json, json};

pub use crate::contract::TrackFit;
use crate::results::aided::AidedScore;
use crate::results::num;

/// What makes two flights the same setup: a run replacing the results of another says so.
pub const SETUP_KEYS: [&str; 9] = [
    "scenario",
    "grade",
    "seed",
    "aiding",
    "algorithm",
    "step",
    "output_interval",
    "stop_time",
    "runs",
];

/// The derived columns after the recorded ones.
pub const ERROR_COLUMNS: [&str; 4] = ["err.north", "err.east", "err.down", "err.horizontal"];
/// The unit of the derived columns (the FMUs' columns take theirs from the model
/// descriptions).
pub const ERROR_UNIT: &str = "m";

/// The Schuler period 2π√(a/γ_e), with WGS-84's equatorial radius and gravity: 5074 s,
/// 84.6 min, the period of the oscillation every free-inertial position error rides on.
pub fn schuler_period() -> f64 {
    std::f64::consts::TAU * (wgs84::A / wgs84::GAMMA_E).sqrt()
}

/// Why no drift rate is given for a flight shorter than one Schuler period.
pub fn drift_rate_note(span: f64) -> String {
    format!(
        "not given for {span} s of flight: a drift rate needs at least one Schuler period \
         ({:.0} s, {:.1} min)",
        schuler_period(),
        schuler_period() / 60.0
    )
}

/// A column of a result CSV with its unit (`None`: a number without one, a flag or a count;
/// `display_unit`, when the FMU declares one, is how a reader would rather see it).
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    pub name: String,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
}

impl Column {
    pub fn new(name: &str, unit: Option<&str>) -> Column {
        Column {
            name: name.to_owned(),
            unit: unit.map(str::to_owned),
            display_unit: None,
        }
    }

    pub fn to_json(&self) -> Json {
        let mut j = json!({"name": self.name, "unit": self.unit});
        if let Some(d) = &self.display_unit {
            j["display_unit"] = json!(d);
        }
        j
    }
}

/// The rows kept for the plots: every recorded column as a number, then the error columns.
#[derive(Debug, Clone, Default)]
pub struct Recorded {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
    /// Parameter values the figures draw, by `instance.name` (the motion platform's leg
    /// limits).
    pub parameters: Vec<(String, f64)>,
}

impl Recorded {
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.columns.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }
}

/// The JSON of a recorded track's fit residual, m.
fn track_fit_json(f: &TrackFit) -> Json {
    json!({
        "rms_horizontal": num(f.rms_horizontal),
        "max_horizontal": num(f.max_horizontal),
        "rms_vertical": num(f.rms_vertical),
        "max_vertical": num(f.max_vertical),
    })
}

/// What a finished or stopped flight gives: the summary (as written to `summary.json`).
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub scenario: String,
    pub description: Option<String>,
    pub grade: String,
    pub seed: i64,
    pub algorithm: String,
    pub step: f64,
    pub output_interval: f64,
    pub stop_time: f64,
    /// The time of the last row.
    pub end_time: f64,
    /// Communication steps completed up to the last row.
    pub steps: usize,
    pub rows: usize,
    pub completed: bool,
    pub error: Option<String>,
    /// Which FMU stopped the run, when, with what status, and its own last log line.
    pub failure: Option<Failure>,
    /// At the last row: north, east, down, horizontal, m.
    pub final_error: [f64; 4],
    pub max_horizontal_error: f64,
    pub max_horizontal_error_time: f64,
    /// At the last row, m; NaN when the INS has no such output.
    pub final_sigma: [f64; 3],
    pub wall_time: f64,
    /// With GNSS aiding, the filter's scores.
    pub aided: Option<AidedScore>,
    /// A recorded track's fit residual.
    pub track_fit: Option<TrackFit>,
    /// Every column of trajectory.csv, in order, with its unit.
    pub columns: Vec<Column>,
    /// When the step is long enough for the INS's integration of it to be a visible part of
    /// the error: why ([`crate::fly::output::StepCheck`]).
    pub step_warning: Option<String>,
}

/// Why a run stopped early: the FMU, the FMI call, the time, the status it returned and the
/// message it logged (its own words, else the engine's).
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    pub fmu: String,
    pub call: String,
    pub time: f64,
    pub status: String,
    pub message: String,
}

impl Failure {
    pub fn to_json(&self) -> Json {
        json!({
            "fmu": self.fmu,
            "call": self.call,
            "time": num(self.time),
            "status": self.status,
            "message": self.message,
        })
    }
}

impl Summary {
    /// Final horizontal error in NM per hour flown, over at least one Schuler period (the
    /// first row is at t = 0). A free-inertial error is a Schuler oscillation (from the
    /// initial tilt and velocity errors and the accelerometer biases, which swing out and
    /// back each period) on top of a growth (from the gyro drifts): only over a whole period
    /// does the error per hour stop depending on where in the swing the flight ends, and
    /// become a rate. `None` for a shorter flight.
    pub fn drift_rate(&self) -> Option<f64> {
        (self.end_time >= schuler_period())
            .then(|| self.final_error[3] / NM / (self.end_time / 3600.0))
    }

    pub fn steps_per_second(&self) -> Option<f64> {
        (self.wall_time > 0.0).then(|| self.steps as f64 / self.wall_time)
    }

    pub fn to_json(&self) -> Json {
        let mut j = json!({
            "scenario": self.scenario,
            "description": self.description,
            "grade": self.grade,
            "seed": self.seed,
            "aiding": if self.aided.is_some() { "gnss" } else { "none" },
            "algorithm": self.algorithm,
            "step": self.step,
            "output_interval": self.output_interval,
            "stop_time": self.stop_time,
            "end_time": self.end_time,
            "steps": self.steps,
            "rows": self.rows,
            "completed": self.completed,
            "final_error_m": {
                "north": num(self.final_error[0]),
                "east": num(self.final_error[1]),
                "down": num(self.final_error[2]),
            },
            "final_horizontal_error_m": num(self.final_error[3]),
            "final_horizontal_error_nm": num(self.final_error[3] / NM),
            "max_horizontal_error_m": num(self.max_horizontal_error),
            "max_horizontal_error_nm": num(self.max_horizontal_error / NM),
            "max_horizontal_error_time": num(self.max_horizontal_error_time),
            "drift_rate_nm_per_h": self.drift_rate().map_or(Json::Null, num),
            "drift_rate_min_span_s": schuler_period(),
            "final_sigma_m": {
                "north": num(self.final_sigma[0]),
                "east": num(self.final_sigma[1]),
                "down": num(self.final_sigma[2]),
            },
            "wall_time_s": self.wall_time,
            "steps_per_second": self.steps_per_second().map_or(Json::Null, num),
        });
        if let Some(e) = &self.error {
            j["error"] = json!(e);
        }
        if let Some(f) = &self.failure {
            j["failure"] = f.to_json();
        }
        if let Some(a) = &self.aided {
            j["gnss_aiding"] = a.to_json();
        }
        if let Some(t) = &self.track_fit {
            j["track_fit_m"] = track_fit_json(t);
        }
        if self.drift_rate().is_none() {
            j["drift_rate_note"] = json!(drift_rate_note(self.end_time));
        }
        if let Some(w) = &self.step_warning {
            j["step_warning"] = json!(w);
        }
        j["columns"] = Json::Array(self.columns.iter().map(Column::to_json).collect());
        j
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_summary_names_its_units() {
        let s = Summary {
            scenario: "x".into(),
            description: None,
            grade: "ideal".into(),
            seed: 1,
            algorithm: "gauss-seidel".into(),
            step: 0.01,
            output_interval: 1.0,
            stop_time: 7200.0,
            end_time: 7200.0,
            steps: 720_000,
            rows: 7201,
            completed: true,
            error: None,
            failure: None,
            final_error: [3.0, 4.0, 0.0, 3704.0],
            max_horizontal_error: 3704.0,
            max_horizontal_error_time: 7200.0,
            final_sigma: [1.0, 2.0, f64::NAN],
            wall_time: 2.0,
            aided: None,
            track_fit: TrackFit::from_values([0.0; 4]),
            step_warning: None,
            columns: vec![
                Column::new("time", Some("s")),
                Column::new("truth.seen", None),
            ],
        };
        let j = s.to_json();
        assert_eq!(j["final_horizontal_error_nm"], json!(2.0));
        assert_eq!(j["drift_rate_nm_per_h"], json!(1.0));
        assert_eq!(j["steps_per_second"], json!(360_000.0));
        assert_eq!(j["final_sigma_m"]["down"], Json::Null);
        assert!(j.get("error").is_none() && j.get("track_fit_m").is_none());
        let fit = TrackFit::from_values([6.5, 17.0, 4.6, 15.0]);
        let j = Summary {
            track_fit: fit,
            ..s.clone()
        }
        .to_json();
        assert_eq!(j["track_fit_m"]["rms_horizontal"], json!(6.5));
        assert_eq!(j["track_fit_m"]["max_vertical"], json!(15.0));
        assert!(j.get("error").is_none());
        assert!(j.get("drift_rate_note").is_none());
        assert_eq!(
            j["columns"],
            json!([{"name": "time", "unit": "s"}, {"name": "truth.seen", "unit": null}])
        );
        // Two hours flown: a rate; one hour, shorter than the Schuler period: none, and why.
        let one_hour = Summary {
            end_time: 3600.0,
            ..s
        };
        assert_eq!(one_hour.drift_rate(), None);
        let j = one_hour.to_json();
        assert_eq!(j["drift_rate_nm_per_h"], Json::Null);
        assert!(
            j["drift_rate_note"]
                .as_str()
                .unwrap()
                .ends_with("one Schuler period (5074 s, 84.6 min)"),
            "{j}"
        );
    }

    #[test]
    fn the_schuler_period_is_that_of_a_pendulum_of_the_earths_radius() {
        // 2π√(R/g) with the textbook R = 6371 km, g = 9.81: 84.4 min; WGS-84's equatorial
        // radius over its equatorial gravity gives 84.57 min.
        let textbook = std::f64::consts::TAU * (6.371e6f64 / 9.81).sqrt();
        assert!((textbook / 60.0 - 84.39).abs() < 0.01);
        assert!(
            (schuler_period() / 60.0 - 84.57).abs() < 0.01,
            "{}",
            schuler_period()
        );
    }
}
