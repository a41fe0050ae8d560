//! One worker's flights: its own FMUs (instances are not `Send`), a new master per run, the
//! run's INS seed set, the errors and σ recorded at every output time. A failed run is a
//! record with its message (the FMUs' log lines of the run included), never an error.
//!
//! Knows the engine, the scenario side, the flight contract ([`crate::contract`]: which
//! outputs, found once) and [`crate::results::batch`]; not files or threads.

use std::fmt::Write as _;

use anyhow::{Result, anyhow, bail};
use schuler_nav::error::position_error;

use crate::console;
use crate::contract::{
    COVARIANCE_OUTPUTS, Columns, GNSS, INS, INS_POSITION, SEED, SIGMA, TRUTH_POSITION,
};
use crate::results::aided::position_nees;
use crate::results::batch::{RunRecord, RunRow, Track};
use crate::scenario::{Flight, FlyScenario};
use cosim::{ErrorKind, Master, Value, VarRef};

/// The runs whose ground tracks are kept for the plots: runs 0 … TRACKS − 1 (when completed).
pub const TRACKS: u64 = 5;

/// A worker's own flight: FMUs opened on its thread, recording what the batch needs.
pub(crate) struct Worker {
    pub(crate) flight: Flight,
    /// Where the contract's variables are among the recorded outputs: the truth's and the
    /// INS's position, then (when recorded) the σ, then (with GNSS aiding) the covariance.
    columns: Columns,
    /// Where `ins.seed` is in the system's parameters.
    seed_at: usize,
    /// Where `gnss.seed` is, when a GNSS receiver flies too: it gets the run's seed as well
    /// (the receiver salts it, so its stream is not the INS's).
    gnss_seed_at: Option<usize>,
    pub(crate) has_sigma: bool,
    pub(crate) has_nees: bool,
}

impl Worker {
    pub(crate) fn new(scenario: &FlyScenario) -> Result<Worker> {
        let mut flight = Flight::prepare(scenario)?;
        let outputs: Vec<String> = flight
            .system
            .record
            .as_ref()
            .map(|r| r.iter().map(|v| v.to_string()).collect())
            .unwrap_or_default();
        let found = Columns::find(&outputs, "batch")?;
        let has_sigma = found.sigma().is_some();
        let mut record: Vec<VarRef> = TRUTH_POSITION
            .iter()
            .chain(&INS_POSITION)
            .map(|r| VarRef::parse(r).expect("instance.variable"))
            .collect();
        if has_sigma {
            record.extend(SIGMA.iter().map(|r| VarRef::parse(r).expect("ok")));
        }
        let has_nees = has_sigma && flight.gnss.is_some() && found.covariance.is_some();
        if has_nees {
            record.extend(
                COVARIANCE_OUTPUTS
                    .iter()
                    .map(|r| VarRef::parse(r).expect("ok")),
            );
        }
        let names: Vec<String> = record.iter().map(VarRef::to_string).collect();
        let columns = Columns::find(&names, "batch")?;
        flight.system.record = Some(record);
        let seed_at = flight
            .system
            .parameters
            .iter()
            .rposition(|(r, _)| r.fmu == INS && r.var == SEED)
            .ok_or_else(|| anyhow!("the batch sets ins.seed, which the scenario lacks"))?;
        let gnss_seed_at = flight
            .system
            .parameters
            .iter()
            .rposition(|(r, _)| r.fmu == GNSS && r.var == SEED);
        Ok(Worker {
            flight,
            columns,
            seed_at,
            gnss_seed_at,
            has_sigma,
            has_nees,
        })
    }

    /// Instantiates and initializes run `run`'s FMUs and stops at the first output, so that a
    /// setup no run can start (an IMU grade without its parameters, a parameter an FMU
    /// refuses) is an error before the batch writes anything, not N failed runs. Costs one
    /// initialization.
    pub(crate) fn check_start(&mut self, run: u64, seed: i32) -> Result<()> {
        self.set_seed(seed);
        let (result, said) = console::captured(|| {
            Master::new(&self.flight.system, self.flight.options.clone())
                .and_then(|mut m| m.run(|_, _| Err("initialized".into())))
        });
        match result {
            Err(e) if matches!(e.kind(), ErrorKind::Stopped(_)) => Ok(()),
            Err(e) => {
                let mut m = format!("run {run} (seed {seed}) cannot start: {e:#}");
                if !said.is_empty() {
                    let _ = write!(m, " ({})", said.join("; "));
                }
                bail!(m)
            }
            Ok(_) => Ok(()),
        }
    }

    fn set_seed(&mut self, seed: i32) {
        self.flight.system.parameters[self.seed_at].1 = Value::Integer(seed);
        if let Some(i) = self.gnss_seed_at {
            self.flight.system.parameters[i].1 = Value::Integer(seed);
        }
    }

    /// Flies run `run` with INS seed `seed`; never fails: a failure is the record's message.
    pub(crate) fn run(&mut self, run: u64, seed: i32, times: &[f64]) -> RunRecord {
        self.set_seed(seed);
        let (has_sigma, has_nees) = (self.has_sigma, self.has_nees);
        let c = self.columns;
        let sigma = c.sigma().unwrap_or_default();
        let cov = c.covariance.unwrap_or_default();
        let mut errors: Vec<[f64; 7]> = Vec::with_capacity(times.len());
        let mut track = (run < TRACKS).then(|| Track {
            run,
            truth: Vec::with_capacity(times.len()),
            ins: Vec::with_capacity(times.len()),
        });
        let mut last = [f64::NAN; 4];
        let mut end_time = f64::NAN;
        let mut max_h = f64::NAN;
        let mut problem: Option<String> = None;
        let (result, said) = console::captured(|| {
            Master::new(&self.flight.system, self.flight.options.clone()).and_then(|mut m| {
                m.run(|t, o| {
                    let v = o.values();
                    let x = |i: usize| match v[i] {
                        Value::Real(x) => x,
                        _ => f64::NAN,
                    };
                    let e = position_error(c.truth.map(x), c.ins.map(x));
                    let s = if has_sigma { sigma.map(x) } else { [0.0; 3] };
                    if problem.is_none() {
                        if errors.len() >= times.len() || times[errors.len()] != t {
                            problem = Some(format!("output time {t} is not on the batch's grid"));
                        } else if !e.iter().chain(&s).all(|x| x.is_finite()) {
                            problem = Some(format!("the position error is not finite at t = {t}"));
                        }
                    }
                    let nees = if has_nees {
                        let [ne, nd, ed] = cov.map(x);
                        let c = [s[0] * s[0], s[1] * s[1], s[2] * s[2], ne, nd, ed];
                        position_nees([e[0], e[1], e[2]], c)
                    } else {
                        f64::NAN
                    };
                    errors.push([e[0], e[1], e[2], s[0], s[1], s[2], nees]);
                    if let Some(tr) = &mut track {
                        tr.truth.push([x(c.truth[0]), x(c.truth[1])]);
                        tr.ins.push([x(c.ins[0]), x(c.ins[1])]);
                    }
                    if e[3].is_finite() && (max_h.is_nan() || e[3] > max_h) {
                        max_h = e[3];
                    }
                    last = e;
                    end_time = t;
                    Ok(())
                })
            })
        });
        let message = match (result, problem) {
            (Err(e), _) => {
                let mut m = format!("{e:#}");
                if !said.is_empty() {
                    let _ = write!(m, " ({})", said.join("; "));
                }
                Some(m)
            }
            (Ok(_), Some(p)) => Some(p),
            (Ok(_), None) if errors.len() != times.len() => Some(format!(
                "{} output rows instead of {}",
                errors.len(),
                times.len()
            )),
            (Ok(_), None) => None,
        };
        let ok = message.is_none();
        if !ok {
            errors = Vec::new();
            track = None;
        }
        RunRecord {
            row: RunRow {
                run,
                seed,
                ok,
                end_time,
                final_north: last[0],
                final_east: last[1],
                final_down: last[2],
                final_horizontal: last[3],
                max_horizontal: max_h,
                message: message.unwrap_or_default().replace(['\n', '\r'], " "),
            },
            errors,
            track,
        }
    }
}
