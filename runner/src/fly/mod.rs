//! `schuler fly`: a [`Flight`] (the truth flying, the INS following it) run by the
//! [`Master`], with what a person wants to look at afterwards, in one folder:
//!
//! - `trajectory.csv`: `time`, every truth output `truth.NAME`, every INS output `ins.NAME`
//!   (then those of any further FMU), and the INS's position error `err.north`, `err.east`,
//!   `err.down`, `err.horizontal` (m, INS minus truth, see [`position_error`]), one row per
//!   output interval, written as it is computed: a run that fails keeps its rows.
//! - `summary.json`: the setup, whether the run completed (and why not), the final and largest
//!   horizontal error, the drift rate (over at least one Schuler period, else `null` and a
//!   `drift_rate_note`), the final predicted 1σ, the speed, and `columns`: every column of
//!   trajectory.csv with its unit (and display unit) from the FMUs' model descriptions; for a
//!   recorded track the truth's fit residual.
//! - `plots/*.svg` and `report.html`: the seed's figures 11–18 rebuilt from this run, plus the
//!   ground track and the errors inside their predicted envelopes ([`crate::report`]).
//!
//! The default folder is `out/<scenario>-<grade>-seed<N>` ([`default_dir`]); a run that
//! replaces the results of another setup in its folder says what it replaced
//! ([`Flown::replaced`]). The folder is owned while it is written ([`OutputLock`]), and the files are written aside
//! and moved in together when the run ends ([`crate::files::Staging`]): the stale files of an
//! earlier run are removed only then, so that a run killed on the way leaves the earlier
//! results whole, and nothing in the folder claims to describe a run it does not.
//!
//! The result types are in [`crate::results::flight`], the figures and the page in
//! [`crate::report::flight`]. This module knows the engine, the prepared [`Flight`], the
//! flight contract's columns ([`crate::contract::Columns`]) and those two; not the command
//! line, nor how a scenario was read.

use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, anyhow};
use schuler_nav::error::{NM, position_error};

use crate::console::Progress;
use crate::contract::{Columns, MOTION_DRAWN};
use crate::csv;
use crate::files::OutputLock;
use crate::report;
use crate::report::page::{human, north_east_down};
use crate::results::aided::AidedScore;
use crate::results::flight::schuler_period;
use crate::results::flight::{
    Column, ERROR_COLUMNS, ERROR_UNIT, Failure, Recorded, SETUP_KEYS, Summary,
};
use crate::results::{earlier_summary, replaced_setup};
use crate::scenario::Flight;
use cosim::{Master, Outputs, Value};

pub mod output;
use output::StepCheck;
pub use output::Trajectory;

/// The most rows kept in memory for the plots; longer runs keep every k-th row (and the last).
const PLOT_ROWS: usize = 4000;

/// What `fly` wrote.
#[derive(Debug, Clone)]
pub struct Flown {
    pub summary: Summary,
    pub dir: PathBuf,
    pub csv: PathBuf,
    pub report: PathBuf,
    pub plots: Vec<PathBuf>,
    /// The setup of the results this run replaced, where it differs ("seed 3 (now 1)").
    pub replaced: Option<String>,
}

/// What `fly` is asked to write besides the defaults: the columns of trajectory.csv
/// (`--output-variables`, [`Trajectory::choose`]; none: all of them).
#[derive(Debug, Clone, Default)]
pub struct Asked {
    pub output_variables: Vec<String>,
}

/// The default output folder: `out/<scenario>-<grade>-seed<N>` (and `-gnss` when aided), so
/// that runs of another scenario, grade or seed never replace each other's results.
pub fn default_dir(flight: &Flight) -> PathBuf {
    let mut name = format!("{}-{}-seed{}", flight.name, flight.grade, flight.seed);
    if flight.gnss.is_some() {
        name.push_str("-gnss");
    }
    PathBuf::from("out").join(name)
}

/// The parameters the figures draw, as set or else as the FMU's start values.
fn drawn_parameters(flight: &Flight) -> Vec<(String, f64)> {
    let system = &flight.system;
    MOTION_DRAWN
        .iter()
        .filter_map(|name| {
            let r = cosim::VarRef::parse(name).ok()?;
            let value = match system.setting(&r) {
                Some(v) => v.clone(),
                None => system.fmu(&r.fmu).ok()?.start(&r.var)?,
            };
            Some((name.to_string(), value.as_f64()))
        })
        .collect()
}

/// Every column of trajectory.csv with its unit: `time` in s (FMI's independent variable), the
/// FMUs' outputs in the units (and display units) their model descriptions declare, the
/// position errors in m.
fn columns_with_units(flight: &Flight, written: &[String]) -> Vec<Column> {
    let fmu_column = |name: &str| {
        let v = cosim::VarRef::parse(name)
            .ok()
            .and_then(|r| flight.system.variable(&r).ok().map(|(_, v)| v));
        Column {
            name: name.to_owned(),
            unit: v.and_then(|v| v.unit()).map(str::to_owned),
            display_unit: v.and_then(|v| v.display_unit()).map(str::to_owned),
        }
    };
    std::iter::once(Column::new("time", Some("s")))
        .chain(
            written
                .iter()
                .map(|c| match ERROR_COLUMNS.contains(&c.as_str()) {
                    true => Column::new(c, Some(ERROR_UNIT)),
                    false => fmu_column(c),
                }),
        )
        .collect()
}

/// Flies and writes everything into `dir`. A system the master refuses, or one that fails
/// before its first row (in initialization), is an error and writes nothing; a run an FMU
/// stops later still writes its rows, a summary saying `"completed": false` and the plots of
/// what it has, and comes back `Ok` with `summary.completed == false`.
pub fn fly(flight: &Flight, dir: &Path, progress: bool) -> Result<Flown> {
    fly_asked(flight, dir, progress, &Asked::default())
}

/// [`fly`], writing the columns `asked` names.
pub fn fly_asked(flight: &Flight, dir: &Path, progress: bool, asked: &Asked) -> Result<Flown> {
    let mut master = Master::new(&flight.system, flight.options.clone())?;
    let trajectory = Trajectory::choose(master.columns(), &asked.output_variables)?;
    let existed = dir.exists();
    let lock = OutputLock::take(dir)?;
    let result = fly_locked(flight, &mut master, &lock, progress, &trajectory);
    if result.is_err() && !existed {
        // Refused before its first row: leave no folder behind that this run made.
        let _ = std::fs::remove_file(dir.join(crate::files::LOCK));
        let _ = std::fs::remove_dir(dir);
    }
    result
}

fn fly_locked(
    flight: &Flight,
    master: &mut Master,
    lock: &OutputLock,
    progress: bool,
    trajectory: &Trajectory,
) -> Result<Flown> {
    let dir = lock.dir();
    let columns: Vec<String> = master.columns().to_vec();
    let at = Columns::find(&columns, "fly")?;
    let (truth, ins, sigma) = (at.truth, at.ins, at.sigma);
    let mut aided = flight
        .gnss
        .as_ref()
        .map(|g| AidedScore::new(g.outages.clone(), g.dof));
    let filter = aided.as_ref().and_then(|_| at.filter());

    // Everything is written aside, the trajectory as it is computed.
    let mut staging = lock.staging()?;
    let csv_path = staging.path("trajectory.csv")?;
    let open = || -> Result<std::io::BufWriter<std::fs::File>> {
        let file = std::fs::File::create(&csv_path)
            .with_context(|| format!("cannot create {}", csv_path.display()))?;
        let mut out = std::io::BufWriter::new(file);
        let header: Vec<String> = std::iter::once("time".to_owned())
            .chain(trajectory.names.iter().map(|c| csv::field(c)))
            .collect();
        writeln!(out, "{}", header.join(","))
            .with_context(|| format!("cannot write {}", csv_path.display()))?;
        Ok(out)
    };
    let mut out: Option<std::io::BufWriter<std::fs::File>> = None;
    let write_error = |e: std::io::Error| anyhow!("cannot write {}: {e}", csv_path.display());

    let options = master.options().clone();
    let keep_every = master.grid().outputs().div_ceil(PLOT_ROWS).max(1);
    let mut recorded = Recorded {
        columns: std::iter::once("time".to_owned())
            .chain(columns.iter().cloned())
            .chain(ERROR_COLUMNS.iter().map(|c| c.to_string()))
            .collect(),
        rows: Vec::new(),
        parameters: drawn_parameters(flight),
    };
    let mut last: Vec<f64> = Vec::new();
    let mut rows = 0usize;
    let mut max_h = (f64::NAN, f64::NAN);
    let mut line = String::new();
    let mut bar = Progress::new(progress);
    let mut step_check = StepCheck::new(&columns);

    let began = Instant::now();
    let (result, said) = crate::console::kept(|| {
        master.run(|t, o: &Outputs| {
            let v = o.values();
            let real = |i: usize| v[i].as_f64();
            let err = position_error(truth.map(real), ins.map(real));
            trajectory.row(&mut line, t, o, &err);
            line.push('\n');
            step_check.add(v);
            let w = match &mut out {
                Some(w) => w,
                None => out.insert(open()?),
            };
            w.write_all(line.as_bytes()).map_err(write_error)?;
            if let (Some(a), Some(f)) = (&mut aided, &filter) {
                let x = |k: usize| real(f[k]);
                let c = [x(0) * x(0), x(1) * x(1), x(2) * x(2), x(3), x(4), x(5)];
                a.add(t, [err[0], err[1], err[2]], c, x(6));
            }
            if err[3].is_finite() && (max_h.0.is_nan() || err[3] > max_h.0) {
                max_h = (err[3], t);
            }
            last.clear();
            last.push(t);
            last.extend(v.iter().map(Value::as_f64));
            last.extend(err);
            if rows.is_multiple_of(keep_every) {
                recorded.rows.push(last.clone());
            }
            rows += 1;
            bar.time(t, options.start_time, options.stop_time);
            Ok(())
        })
    });
    let wall_time = began.elapsed().as_secs_f64();
    bar.finish();
    let Some(mut out) = out else {
        // Not even the first row: nothing was written, and this is a plain error.
        return Err(result
            .err()
            .map_or_else(|| anyhow!("the run gave no rows"), anyhow::Error::from));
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
    let failure = result.as_ref().err().and_then(|e| failure_of(e, &said));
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
        failure,
        final_error: [at_end(n - 4), at_end(n - 3), at_end(n - 2), at_end(n - 1)],
        max_horizontal_error: max_h.0,
        max_horizontal_error_time: max_h.1,
        final_sigma: [0, 1, 2].map(|k| sigma[k].map_or(f64::NAN, |i| at_end(i + 1))),
        wall_time,
        aided: aided.filter(|_| filter.is_some()),
        track_fit: flight.track_fit,
        columns: columns_with_units(flight, &trajectory.names),
        step_warning: step_check.warning(options.step),
    };
    let json = summary.to_json();
    let replaced = earlier_summary(dir).and_then(|old| replaced_setup(&old, &json, &SETUP_KEYS));
    let text = serde_json::to_string_pretty(&json).expect("plain JSON") + "\n";
    staging.write("summary.json", text)?;
    let mut plots = Vec::new();
    let figures = report::figures(&recorded);
    for (file, figure) in &figures {
        staging.write(&format!("plots/{file}"), figure.svg())?;
        plots.push(dir.join("plots").join(file));
    }
    staging.write("report.html", report::html(&summary, &figures))?;
    staging.commit(&result_files(), "summary.json")?;
    Ok(Flown {
        summary,
        dir: dir.to_path_buf(),
        csv: dir.join("trajectory.csv"),
        report: dir.join("report.html"),
        plots,
        replaced,
    })
}

/// Every file a flight writes, relative to its folder: an earlier run's are replaced.
fn result_files() -> Vec<String> {
    ["trajectory.csv", "summary.json", "report.html"]
        .iter()
        .map(|f| f.to_string())
        .chain(report::PLOT_FILES.iter().map(|f| format!("plots/{f}")))
        .collect()
}

/// The FMU that stopped a run, with its own last log line as the message.
fn failure_of(e: &cosim::Error, said: &[String]) -> Option<Failure> {
    let (fmu, call, time, status) = e.failed_call()?;
    let own = format!("[{fmu}]");
    let message = said
        .iter()
        .rev()
        .find(|l| l.starts_with(&own))
        .cloned()
        .unwrap_or_else(|| e.to_string());
    Some(Failure {
        fmu: fmu.to_owned(),
        call: call.to_owned(),
        time,
        status: status.to_string(),
        message,
    })
}

/// What `fly` prints when it is done: the setup, the errors, the files.
pub fn closing_lines(f: &Flown) -> String {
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
        "final horizontal error {} m ({} NM), max {} m ({} NM) at t = {} s; {}",
        human(s.final_error[3]),
        human(s.final_error[3] / NM),
        human(s.max_horizontal_error),
        human(s.max_horizontal_error / NM),
        human(s.max_horizontal_error_time),
        s.drift_rate().map_or_else(
            || format!(
                "no drift rate (shorter than one Schuler period, {:.1} min)",
                schuler_period() / 60.0
            ),
            |r| format!("drift {} NM/h", human(r))
        )
    );
    let _ = writeln!(
        t,
        "final predicted 1σ north / east / down: {} m",
        north_east_down(&s.final_sigma)
    );
    if let Some(fit) = &s.track_fit {
        let _ = writeln!(
            t,
            "recorded track fit residual: {}",
            report::flight::track_fit_text(fit)
        );
    }
    let _ = writeln!(
        t,
        "wrote {}: trajectory.csv ({} rows), summary.json, report.html, plots/ ({} SVG)",
        f.dir.display(),
        s.rows,
        f.plots.len()
    );
    t
}
