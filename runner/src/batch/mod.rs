//! `schuler batch`: a Monte Carlo batch of one scenario, N runs that differ only in the INS's
//! `seed`, on T worker threads; and `schuler merge`, which combines the partial results of
//! sharded batches into what one unsharded batch writes.
//!
//! # Seeds
//!
//! Run i (0-based) of a batch with seed S (0 ≤ S < 2³²) flies with the INS parameter
//! `seed = splitmix64(S·2³² + i) >> 33`, a non-negative Integer (31 bits) that depends on S and
//! i alone ([`run_seed`]): whatever the threads, shards or order, run i is the same flight.
//! splitmix64 is Steele, Lea and Flood's finalizer (the one of Java's `SplittableRandom`), so
//! neighbouring runs get unrelated seeds; distinct (S, i) may still share a seed, as any 31-bit
//! value may repeat (about one pair in 2³¹ runs² / 2).
//!
//! # Files (in `DIR`, default `out/batch-<scenario>-<grade>-seed<S>`, `-gnss` when aided)
//!
//! - `stats.csv`: one row per output time: `time`, `n` (runs that completed), the mean and
//!   sample standard deviation of the north, east and down position errors (m, INS minus
//!   truth, as `schuler fly` computes them), the 50 % and 95 % quantiles of the horizontal error
//!   (m, from a histogram of 50 logarithmic bins per decade: the upper edge of the bin, within
//!   4.7 %), and the mean predicted 1σ north, east and down of the INS's covariance.
//! - `runs.csv`: one row per run, in run order: `run`, `seed`, `status` (`ok`, `failed`),
//!   `end_time` (of the last output row), the final north, east and down error, the final and
//!   the largest horizontal error (m), and the `message` of a failed run.
//! - `summary.json`: the setup, runs, ok, failed, CEP50 and CEP95 of the final horizontal error
//!   (m and NM, exact: the linear interpolation between the sorted final errors of the
//!   completed runs), the drift rate (median final horizontal error in NM per hour flown), the
//!   distribution of the final errors, the wall time and runs per second.
//! - `plots/*.svg` ([`PLOT_FILES`](crate::report::batch::PLOT_FILES)) and `report.html`.
//! - `journal.bin`: every finished run as it finishes (see below).
//! - With `--shard K/M`: `partial.json` instead of the CSV, JSON and plot files.
//!
//! Only completed runs enter the statistics; a failed run (an FMU error, or a non-finite
//! position error) is a row of runs.csv with its message, and the batch goes on.
//!
//! # Determinism
//!
//! The statistics are sums over runs kept as exact integers ([`crate::stats`]: errors in whole
//! micrometres, 128-bit sums, a fixed-bin histogram), so they do not depend on the order in
//! which the runs finish; runs.csv is written in run order; the CEPs come from the sorted
//! final errors. One, two or T threads, one or M shards give the same bytes.
//!
//! # Shards
//!
//! `--shard K/M` runs the runs i with i mod M = K and writes `partial.json`: the setup
//! ([`Setup`]: scenario, seed, runs, grade, grid, output times and a hash of the FMUs, their
//! connections and parameters), the shard, the accumulators and the per-run rows.
//! `schuler merge DIR... --out DIR` checks that the partials are of one setup, that the M
//! shards are all there once each and complete, and writes exactly what the unsharded batch
//! writes (summary.json differs in `wall_time_s` and `runs_per_second`: the merged wall time is
//! the sum of the shards').
//!
//! # Journal and resume
//!
//! Each finished run is appended to `journal.bin` with one `write` as it is collected (its
//! row and, for a completed run, the errors and predicted σ at every output time: what the
//! accumulators need), so an interrupted batch keeps every run it finished. `--resume` reads
//! the journal (a torn last record is dropped), checks that it is of the same setup and shard,
//! rebuilds the accumulators from it and runs only the rest; as the sums are order-free the
//! result is the same as that of an uninterrupted batch. Without `--resume` the journal is
//! started afresh.
//!
//! # Instances
//!
//! The T workers are the main thread (which also journals the runs the others send) and T − 1
//! threads. Each opens its own copy of the FMUs (FMU instances are not `Send`) and makes a new
//! [`Master`] per run, which instantiates the FMUs afresh (`fmi2Instantiate`, the run's seed,
//! initialization). Reusing instances with `fmi2Reset` is not worth it: instantiation and
//! initialization together take about 3 ms of a one-hour run's 230 ms, and a reset repeats the
//! initialization (the truth flies its mission into Chebyshev series there) anyway.
//!
//! # Parts
//!
//! [`setup`] (seeds, shards, the grid and the system hash), [`journal`] (the binary record
//! codec), [`worker`] (one thread's flights), [`shards`] (partial results and `merge`),
//! [`output`] (stats.csv, runs.csv, summary.json, the closing lines); the result types are in
//! [`crate::results::batch`], the figures and page in [`crate::report::batch`]. This module
//! knows the engine, the scenario side ([`crate::load`], [`crate::scenario`], the shipped FMUs
//! of [`crate::package`]) and those; not the command line (whose overrides come in a [`Plan`],
//! `--set` already parsed).

pub mod journal;
pub mod output;
pub mod setup;
pub mod shards;
pub mod worker;

use std::fmt::Write as _;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::Instant;

use anyhow::{Context, Result, bail};

use crate::console::Progress;
use crate::load;
use crate::package;
use crate::results::batch::{Results, RunRecord, Setup};
use crate::scenario::{DEFAULT_STEP, FmuSource, Overrides};
use cosim::Master;

use journal::{JOURNAL, JournalHeader, JournalWriter, read_journal};
use output::write_results;
use setup::{output_times, parse_shard, run_seed, system_hash};
use shards::write_partial;
use worker::Worker;

pub use output::{Outcome, PARTIAL, RESULT_FILES, closing_lines};
pub use shards::merge;
pub use worker::TRACKS;

/// The default time between output rows of a batch, s (rounded up to a multiple of the step).
pub const DEFAULT_OUTPUT_INTERVAL: f64 = 10.0;

/// What to run: `schuler batch`'s options, as the library takes them.
#[derive(Debug, Clone, Default)]
pub struct Plan {
    /// A built-in scenario or a scenario file.
    pub scenario: String,
    pub runs: u64,
    /// Worker threads; `None`: the available cores.
    pub threads: Option<usize>,
    /// The batch seed S.
    pub seed: u32,
    /// Output folder; `None`: `out/batch-<scenario>-<grade>-seed<S>` (`-gnss` when aided).
    pub out: Option<PathBuf>,
    /// `K/M`, as given.
    pub shard: Option<String>,
    pub resume: bool,
    /// What the command line sets over the scenario (`--imu`, the grid, the algorithm,
    /// `--aiding`, `--set`, `--fmu-dir`); its INS seed is not used: every run has its own.
    pub overrides: Overrides,
    /// Whether to draw the progress line.
    pub progress: bool,
}

/// Runs a batch (or one shard of it) and writes its files; see the module documentation.
pub fn batch(a: &Plan) -> Result<Outcome> {
    let began = Instant::now();
    if a.runs == 0 {
        bail!("--runs must be at least 1");
    }
    if a.runs > 1 << 32 {
        bail!("--runs {} is more than 2^32", a.runs);
    }
    if a.threads == Some(0) {
        bail!("--threads must be at least 1");
    }
    let shard = a.shard.as_deref().map(parse_shard).transpose()?;
    let (k, m) = shard.unwrap_or((0, 1));

    let mut scenario = load::scenario(&a.scenario)?;
    let o = &a.overrides;
    let step = o
        .step
        .or(scenario.step.as_ref().map(|s| s.0))
        .unwrap_or(DEFAULT_STEP);
    let output_interval = o
        .output_interval
        .or(scenario.output_interval.as_ref().map(|s| s.0))
        .unwrap_or_else(|| ((DEFAULT_OUTPUT_INTERVAL / step) - 1e-9).ceil().max(1.0) * step);
    scenario.apply(&Overrides {
        seed: Some(0),
        output_interval: Some(output_interval),
        ..o.clone()
    });
    // The shipped FMUs are checked against the built libraries (and exported if stale) once,
    // here; the workers open the files.
    let mut places = None;
    for (instance, source, _) in &mut scenario.fmus {
        if let FmuSource::Shipped(id) = source {
            let places = match &mut places {
                Some(p) => p,
                None => places.insert(crate::places::fmu_places(o.fmu_dir.as_deref())?),
            };
            let path = package::find_shipped(cosim::FmiVersion::V2, id, places)
                .with_context(|| format!("FMU {instance}"))?;
            *source = FmuSource::File(path);
        }
    }

    // Everything is checked once here, before any file is touched or thread started.
    // The main thread's own worker, which runs too.
    let mut first = Worker::new(&scenario)?;
    let setup = {
        let flight = &first.flight;
        Master::new(&flight.system, flight.options.clone())?;
        Setup {
            scenario: flight.name.clone(),
            description: flight.description.clone(),
            grade: flight.grade.clone(),
            seed: a.seed,
            runs: a.runs,
            step: flight.options.step,
            stop_time: flight.options.stop_time,
            output_interval: flight
                .options
                .output_interval
                .unwrap_or(flight.options.step),
            algorithm: flight.options.algorithm.to_string(),
            system: system_hash(flight),
            has_sigma: first.has_sigma,
            has_nees: first.has_nees,
            times: output_times(flight)?,
        }
    };
    // The first pending run must start; its seed is that of the lowest run of the shard.
    first.check_start(k, run_seed(a.seed, k))?;
    let dir = a.out.clone().unwrap_or_else(|| {
        let mut name = format!(
            "batch-{}-{}-seed{}",
            setup.scenario, setup.grade, setup.seed
        );
        if scenario.gnss_aided() {
            name.push_str("-gnss");
        }
        if shard.is_some() {
            let _ = write!(name, "-shard-{k}-of-{m}");
        }
        PathBuf::from("out").join(name)
    });
    // Owned from here; the earlier results stay as they are until the new ones are written.
    let lock = crate::files::OutputLock::take(&dir)?;

    let header = JournalHeader {
        setup: setup.clone(),
        shard: [k, m],
    };
    let mut results = Results::new(setup.clone());
    let mut resumed = 0;
    let mut damage = None;
    let mut journal = match (a.resume, read_journal(&dir)) {
        (true, Ok(Some(j))) => {
            if let Some(d) = j.header.setup.difference(&setup) {
                bail!(
                    "--resume: {} is of another batch: different {d}; run without --resume to \
                     start afresh",
                    dir.join(JOURNAL).display()
                );
            }
            if j.header.shard != [k, m] {
                bail!(
                    "--resume: {} is of shard {}/{}, not {k}/{m}",
                    dir.join(JOURNAL).display(),
                    j.header.shard[0],
                    j.header.shard[1]
                );
            }
            damage = j.damage.clone();
            if let Some(d) = &damage {
                eprintln!("warning: {d}");
            }
            for r in j.records {
                if r.row.run % m == k && r.row.run < a.runs && results.add(r) {
                    resumed += 1;
                }
            }
            JournalWriter::reopen(&dir, j.valid_len)?
        }
        (true, Err(e)) => return Err(e.context("--resume")),
        _ => JournalWriter::create(&dir, &header)?,
    };

    let pending: Vec<u64> = (k..a.runs)
        .step_by(m as usize)
        .filter(|i| !results.rows.contains_key(i))
        .collect();
    let total = results.rows.len() + pending.len();
    let threads = a
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .min(pending.len())
        .max(1);
    let mut progress = Progress::new(a.progress);
    if !pending.is_empty() {
        let next = AtomicUsize::new(0);
        let stop = AtomicBool::new(false);
        let (tx, rx) = mpsc::sync_channel::<Result<RunRecord>>(2 * threads);
        let (scenario, pending, times) = (&scenario, &pending, &setup.times);
        let (next, stop) = (&next, &stop);
        let take = move || {
            if stop.load(Ordering::Relaxed) {
                return None;
            }
            pending.get(next.fetch_add(1, Ordering::Relaxed)).copied()
        };
        std::thread::scope(|s| -> Result<()> {
            // T − 1 more workers, each opening its own FMUs.
            for _ in 1..threads {
                let tx = tx.clone();
                s.spawn(move || {
                    let mut w = match Worker::new(scenario) {
                        Ok(w) => w,
                        Err(e) => {
                            let _ = tx.send(Err(e));
                            return;
                        }
                    };
                    while let Some(run) = take() {
                        let r = w.run(run, run_seed(a.seed, run), times);
                        if tx.send(Ok(r)).is_err() {
                            break;
                        }
                    }
                });
            }
            drop(tx);
            let mut fresh = 0;
            let mut collect = |r: Result<RunRecord>| -> Result<()> {
                let r = r?;
                journal.append(&r)?;
                results.add(r);
                fresh += 1;
                progress.runs(results.rows.len(), total, results.failed(), fresh);
                Ok(())
            };
            // The main thread runs too, and journals what the others send between its runs;
            // when it has no more runs to take, it waits for theirs.
            let mut own = Some(&mut first);
            let outcome = loop {
                let got = match own.as_mut() {
                    Some(w) => match take() {
                        Some(run) => {
                            let r = w.run(run, run_seed(a.seed, run), times);
                            let mut done = collect(Ok(r));
                            while done.is_ok()
                                && let Ok(r) = rx.try_recv()
                            {
                                done = collect(r);
                            }
                            done
                        }
                        None => {
                            own = None;
                            Ok(())
                        }
                    },
                    None => match rx.recv() {
                        Ok(r) => collect(r),
                        Err(_) => break Ok(()),
                    },
                };
                if let Err(e) = got {
                    break Err(e);
                }
            };
            if outcome.is_err() {
                stop.store(true, Ordering::Relaxed);
            }
            drop(rx);
            outcome
        })
        .inspect_err(|_| progress.finish())?;
    }
    progress.finish();
    results.wall_time = began.elapsed().as_secs_f64();

    let (files, replaced) = if shard.is_some() {
        (vec![write_partial(&lock, &results, (k, m))?], None)
    } else {
        write_results(&lock, &results)?
    };
    Ok(Outcome {
        results,
        dir,
        shard,
        resumed,
        journal_damage: damage,
        threads,
        files,
        replaced,
    })
}
