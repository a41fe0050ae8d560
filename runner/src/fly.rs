//! `schuler fly`: a [`Flight`] (the truth flying, the INS following it) run by the
//! [`Master`], with what a person wants to look at afterwards, in one folder:
//!
//! - `trajectory.csv`: `time`, every truth output `truth.NAME`, every INS output `ins.NAME`
//!   (then those of any further FMU), and the INS's position error `err.north`, `err.east`,
//!   `err.down`, `err.horizontal` (m, INS minus truth, see [`position_error`]), one row per
//!   output interval, written as it is computed: a run that fails keeps its rows.
//! - `summary.json`: the setup, whether the run completed (and why not), the final and largest
//!   horizontal error, the drift rate, the final predicted 1σ and the speed.
//! - `plots/*.svg` and `report.html`: the seed's figures 11–18 rebuilt from this run, plus the
//!   ground track and the errors inside their predicted envelopes ([`crate::report`]).
//!
//! Before the run starts the stale `summary.json`, `report.html` and plots of an earlier run
//! in the folder are removed, so that nothing there claims to describe a run it does not.

use std::fmt::Write as _;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, anyhow, bail};
use serde_json::{Value as Json, json};

use crate::csv;
use crate::flight::Flight;
use crate::master::{Master, Outputs, Value};
use crate::report;
use crate::scenario;

/// One nautical mile, m.
pub const NM: f64 = 1852.0;

/// The derived columns after the recorded ones.
pub const ERROR_COLUMNS: [&str; 4] = ["err.north", "err.east", "err.down", "err.horizontal"];

/// The most rows kept in memory for the plots; longer runs keep every k-th row (and the last).
const PLOT_ROWS: usize = 4000;

/// The INS's position error, m, from the INS's and the truth's (lat, lon, h) (rad, rad, m):
/// north = Δlat·(R_N + h), east = Δlon·(R_E + h)·cos lat with Δlon wrapped to (−π, π],
/// down = −Δh, and the horizontal distance √(north² + east²). The radii (WGS-84) and h are the
/// truth's.
pub fn position_error(truth: [f64; 3], ins: [f64; 3]) -> [f64; 4] {
    let [lat, lon, h] = truth;
    let (r_n, r_e) = schuler_nav::radii::radii(lat);
    let d_lat = ins[0] - lat;
    let mut d_lon = (ins[1] - lon) % std::f64::consts::TAU;
    if d_lon > std::f64::consts::PI {
        d_lon -= std::f64::consts::TAU;
    } else if d_lon <= -std::f64::consts::PI {
        d_lon += std::f64::consts::TAU;
    }
    let north = d_lat * (r_n + h);
    let east = d_lon * (r_e + h) * lat.cos();
    let down = -(ins[2] - h);
    [north, east, down, north.hypot(east)]
}

/// The rows kept for the plots: every recorded column as a number, then the error columns.
#[derive(Debug, Clone, Default)]
pub struct Recorded {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Recorded {
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.columns.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }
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
    /// At the last row: north, east, down, horizontal, m.
    pub final_error: [f64; 4],
    pub max_horizontal_error: f64,
    pub max_horizontal_error_time: f64,
    /// At the last row, m; NaN when the INS has no such output.
    pub final_sigma: [f64; 3],
    pub wall_time: f64,
}

impl Summary {
    /// Final horizontal error in NM per hour flown.
    pub fn drift_rate(&self) -> Option<f64> {
        (self.end_time > 0.0).then(|| self.final_error[3] / NM / (self.end_time / 3600.0))
    }

    pub fn steps_per_second(&self) -> Option<f64> {
        (self.wall_time > 0.0).then(|| self.steps as f64 / self.wall_time)
    }

    pub fn to_json(&self) -> Json {
        let num = |x: f64| if x.is_finite() { json!(x) } else { Json::Null };
        let mut j = json!({
            "scenario": self.scenario,
            "description": self.description,
            "grade": self.grade,
            "seed": self.seed,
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
        j
    }
}

/// A progress bar on standard error: percent, simulated time, ETA; a few updates a second.
struct Progress {
    enabled: bool,
    began: Instant,
    last: Option<Instant>,
    start: f64,
    stop: f64,
}

impl Progress {
    fn new(enabled: bool, start: f64, stop: f64) -> Progress {
        Progress {
            enabled,
            began: Instant::now(),
            last: None,
            start,
            stop,
        }
    }

    fn update(&mut self, t: f64) {
        if !self.enabled {
            return;
        }
        let now = Instant::now();
        if self
            .last
            .is_some_and(|l| now - l < Duration::from_millis(200))
        {
            return;
        }
        self.last = Some(now);
        let f = ((t - self.start) / (self.stop - self.start)).clamp(0.0, 1.0);
        let width = 30;
        let filled = (f * width as f64).round() as usize;
        let elapsed = self.began.elapsed().as_secs_f64();
        let eta = if f > 0.0 {
            format!("ETA {:.0} s", elapsed * (1.0 - f) / f)
        } else {
            "ETA -".to_owned()
        };
        eprint!(
            "\r[{}{}] {:5.1}%  t = {:.0} / {:.0} s  {eta}   ",
            "#".repeat(filled),
            "-".repeat(width - filled),
            100.0 * f,
            t,
            self.stop
        );
        let _ = std::io::stderr().flush();
    }

    fn finish(&self) {
        if self.enabled && self.last.is_some() {
            eprint!("\r\x1b[2K");
            let _ = std::io::stderr().flush();
        }
    }
}

/// What `fly` wrote.
#[derive(Debug, Clone)]
pub struct Flown {
    pub summary: Summary,
    pub dir: PathBuf,
    pub csv: PathBuf,
    pub report: PathBuf,
    pub plots: Vec<PathBuf>,
}

fn value_of(v: &Value) -> f64 {
    match v {
        Value::Real(x) => *x,
        Value::Integer(i) => f64::from(*i),
        Value::Boolean(b) => f64::from(u8::from(*b)),
        Value::String(_) => f64::NAN,
    }
}

/// Whether to draw the progress bar: asked for, and standard error is a terminal.
pub fn progress_wanted(quiet: bool) -> bool {
    !quiet && std::io::stderr().is_terminal()
}

/// Flies and writes everything into `dir`. A system the master refuses, or one that fails
/// before its first row (in initialization), is an error and writes nothing; a run an FMU
/// stops later still writes its rows, a summary saying `"completed": false` and the plots of
/// what it has, and comes back `Ok` with `summary.completed == false`.
pub fn fly(flight: &Flight, dir: &Path, progress: bool) -> Result<Flown> {
    let mut master = Master::new(&flight.system, flight.options.clone())?;
    let columns: Vec<String> = master.columns().to_vec();
    let index = |name: &str| -> Result<usize> {
        columns
            .iter()
            .position(|c| c == name)
            .ok_or_else(|| anyhow!("fly needs the output {name}"))
    };
    let truth = [
        index("truth.lat")?,
        index("truth.lon")?,
        index("truth.alt")?,
    ];
    let ins = [index("ins.lat")?, index("ins.lon")?, index("ins.alt")?];
    let sigma: Vec<Option<usize>> = ["ins.sigma_north", "ins.sigma_east", "ins.sigma_down"]
        .iter()
        .map(|n| index(n).ok())
        .collect();

    // The folder is touched only once the system has initialized, at the first row: a setup
    // the FMUs refuse (a bad mission file, say) leaves nothing behind.
    let plots_dir = dir.join("plots");
    let csv_path = dir.join("trajectory.csv");
    let summary_path = dir.join("summary.json");
    let report_path = dir.join("report.html");
    let open = || -> Result<std::io::BufWriter<std::fs::File>> {
        std::fs::create_dir_all(&plots_dir)
            .with_context(|| format!("cannot create {}", plots_dir.display()))?;
        for stale in [&summary_path, &report_path] {
            remove_if_there(stale)?;
        }
        for name in report::PLOT_FILES {
            remove_if_there(&plots_dir.join(name))?;
        }
        let file = std::fs::File::create(&csv_path)
            .with_context(|| format!("cannot create {}", csv_path.display()))?;
        let mut out = std::io::BufWriter::new(file);
        let header: Vec<String> = std::iter::once("time".to_owned())
            .chain(columns.iter().map(|c| csv::field(c)))
            .chain(ERROR_COLUMNS.iter().map(|c| c.to_string()))
            .collect();
        writeln!(out, "{}", header.join(","))
            .with_context(|| format!("cannot write {}", csv_path.display()))?;
        Ok(out)
    };
    let mut out: Option<std::io::BufWriter<std::fs::File>> = None;
    let write_error = |e: std::io::Error| anyhow!("cannot write {}: {e}", csv_path.display());

    let options = master.options().clone();
    let expected_rows = ((options.stop_time - options.start_time)
        / options.output_interval.unwrap_or(options.step))
    .ceil() as usize
        + 2;
    let keep_every = expected_rows.div_ceil(PLOT_ROWS).max(1);
    let mut recorded = Recorded {
        columns: std::iter::once("time".to_owned())
            .chain(columns.iter().cloned())
            .chain(ERROR_COLUMNS.iter().map(|c| c.to_string()))
            .collect(),
        rows: Vec::new(),
    };
    let mut last: Vec<f64> = Vec::new();
    let mut rows = 0usize;
    let mut max_h = (f64::NAN, f64::NAN);
    let mut line = String::new();
    let mut bar = Progress::new(progress, options.start_time, options.stop_time);

    let began = Instant::now();
    let result = master.run(|t, o: &Outputs| {
        let v = o.values();
        let real = |i: usize| value_of(&v[i]);
        let err = position_error(truth.map(real), ins.map(real));
        scenario::csv_row(&mut line, t, o);
        for e in err {
            line.push(',');
            csv::push_number(&mut line, e);
        }
        line.push('\n');
        let w = match &mut out {
            Some(w) => w,
            None => out.insert(open()?),
        };
        w.write_all(line.as_bytes()).map_err(write_error)?;
        if err[3].is_finite() && (max_h.0.is_nan() || err[3] > max_h.0) {
            max_h = (err[3], t);
        }
        last.clear();
        last.push(t);
        last.extend(v.iter().map(value_of));
        last.extend(err);
        if rows.is_multiple_of(keep_every) {
            recorded.rows.push(last.clone());
        }
        rows += 1;
        bar.update(t);
        Ok(())
    });
    let wall_time = began.elapsed().as_secs_f64();
    bar.finish();
    let Some(mut out) = out else {
        // Not even the first row: nothing was written, and this is a plain error.
        return Err(result
            .err()
            .unwrap_or_else(|| anyhow!("the run gave no rows")));
    };
    let flushed = out.flush().map_err(write_error);
    drop(out);
    if recorded.rows.last() != Some(&last) && !last.is_empty() {
        recorded.rows.push(last.clone());
    }

    let (completed, error, steps) = match (&result, &flushed) {
        (Ok(s), Ok(())) => (true, None, s.steps),
        (Err(e), _) => (false, Some(format!("{e:#}")), 0),
        (Ok(_), Err(e)) => (false, Some(format!("{e:#}")), 0),
    };
    let end_time = last.first().copied().unwrap_or(options.start_time);
    let steps = if completed {
        steps
    } else {
        ((end_time - options.start_time) / options.step).round() as usize
    };
    let n = recorded.columns.len();
    let at_end = |i: usize| last.get(i).copied().unwrap_or(f64::NAN);
    let summary = Summary {
        scenario: flight.name.clone(),
        description: flight.description.clone(),
        grade: flight.grade.clone(),
        seed: flight.seed,
        algorithm: options.algorithm.to_string(),
        step: options.step,
        output_interval: options.output_interval.unwrap_or(options.step),
        stop_time: options.stop_time,
        end_time,
        steps,
        rows,
        completed,
        error,
        final_error: [at_end(n - 4), at_end(n - 3), at_end(n - 2), at_end(n - 1)],
        max_horizontal_error: max_h.0,
        max_horizontal_error_time: max_h.1,
        final_sigma: [0, 1, 2].map(|k| sigma[k].map_or(f64::NAN, |i| at_end(i + 1))),
        wall_time,
    };
    let text = serde_json::to_string_pretty(&summary.to_json()).expect("plain JSON") + "\n";
    std::fs::write(&summary_path, text)
        .with_context(|| format!("cannot write {}", summary_path.display()))?;

    let mut plots = Vec::new();
    let figures = report::figures(&recorded);
    for (file, figure) in &figures {
        let path = plots_dir.join(file);
        std::fs::write(&path, figure.svg())
            .with_context(|| format!("cannot write {}", path.display()))?;
        plots.push(path);
    }
    std::fs::write(&report_path, report::html(&summary, &figures))
        .with_context(|| format!("cannot write {}", report_path.display()))?;
    Ok(Flown {
        summary,
        dir: dir.to_path_buf(),
        csv: csv_path,
        report: report_path,
        plots,
    })
}

/// What `fly` prints when it is done: the setup, the errors, the files.
pub fn closing_lines(f: &Flown) -> String {
    use crate::report::human;
    let s = &f.summary;
    let mut t = String::new();
    let _ = writeln!(
        t,
        "{}: {} s in {} steps of {} s, {} s wall ({} coupled steps/s); IMU {}, seed {}",
        s.scenario,
        human(s.end_time),
        s.steps,
        s.step,
        human(s.wall_time),
        s.steps_per_second()
            .map_or("–".into(), |r| format!("{r:.0}")),
        s.grade,
        s.seed
    );
    let _ = writeln!(
        t,
        "final horizontal error {} m ({} NM), max {} m ({} NM) at t = {} s; drift {} NM/h",
        human(s.final_error[3]),
        human(s.final_error[3] / NM),
        human(s.max_horizontal_error),
        human(s.max_horizontal_error / NM),
        human(s.max_horizontal_error_time),
        s.drift_rate().map_or("–".into(), human)
    );
    let _ = writeln!(
        t,
        "final predicted 1σ north / east / down: {} / {} / {} m",
        human(s.final_sigma[0]),
        human(s.final_sigma[1]),
        human(s.final_sigma[2])
    );
    let _ = writeln!(
        t,
        "wrote {}: trajectory.csv ({} rows), summary.json, report.html, plots/ ({} SVG)",
        f.dir.display(),
        s.rows,
        f.plots.len()
    );
    t
}

/// Removes a file; one already gone is fine (stale outputs of an earlier run).
pub(crate) fn remove_if_there(p: &Path) -> Result<()> {
    match std::fs::remove_file(p) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => bail!("cannot remove the stale {}: {e}", p.display()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn position_errors_are_metres_north_east_down() {
        let lat = 0.9;
        let (r_n, r_e) = schuler_nav::radii::radii(lat);
        let h = 10_000.0;
        let e = position_error([lat, 0.1, h], [lat + 1e-6, 0.1 + 2e-6, h + 3.0]);
        assert!((e[0] - 1e-6 * (r_n + h)).abs() < 1e-6);
        assert!((e[1] - 2e-6 * (r_e + h) * lat.cos()).abs() < 1e-6);
        assert_eq!(e[2], -3.0);
        // The horizontal error from WGS-84 typed here (not schuler_nav's radii): ≈ 10.2028 m.
        // 1e-9 m is far above rounding (~1e-14 m) and far below any real slip (a swapped
        // radius or a missing h is ~1e-2 m, a missing cos lat metres).
        let (a, f) = (6_378_137.0, 1.0 / 298.257_223_563);
        let e2 = f * (2.0 - f);
        let w = (1.0 - e2 * lat.sin().powi(2)).sqrt();
        let north = 1e-6 * (a * (1.0 - e2) / w.powi(3) + h);
        let east = 2e-6 * (a / w + h) * lat.cos();
        let horizontal = (north * north + east * east).sqrt();
        assert!((e[3] - horizontal).abs() < 1e-9, "{} vs {horizontal}", e[3]);
        // Across the antimeridian the longitude difference is the short way round.
        let pi = std::f64::consts::PI;
        let e = position_error([0.0, pi - 1e-7, 0.0], [0.0, -pi + 1e-7, 0.0]);
        let a = schuler_nav::radii::radii(0.0).1;
        assert!((e[1] - 2e-7 * a).abs() < 1e-6, "{}", e[1]);
    }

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
            final_error: [3.0, 4.0, 0.0, 3704.0],
            max_horizontal_error: 3704.0,
            max_horizontal_error_time: 7200.0,
            final_sigma: [1.0, 2.0, f64::NAN],
            wall_time: 2.0,
        };
        let j = s.to_json();
        assert_eq!(j["final_horizontal_error_nm"], json!(2.0));
        assert_eq!(j["drift_rate_nm_per_h"], json!(1.0));
        assert_eq!(j["steps_per_second"], json!(360_000.0));
        assert_eq!(j["final_sigma_m"]["down"], Json::Null);
        assert!(j.get("error").is_none());
    }
}
