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
//! # Files (in `DIR`, default `out/batch-<scenario>`)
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
//! - `plots/*.svg` ([`PLOT_FILES`]) and `report.html`.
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

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, anyhow, bail};
use serde::{Deserialize, Serialize};
use serde_json::{Value as Json, json};

use crate::csv;
use crate::flight::{
    DEFAULT_STEP, Flight, FlyScenario, FmuSource, Overrides, default_fmu_dir, shipped_fmu,
};
use crate::fly::{NM, position_error, progress_wanted, remove_if_there};
use crate::master::{Algorithm, Master, Value, VarRef};
use crate::plot::{Band, Figure, Line, PALETTE, Panel, escape};
use crate::report::human;
use crate::stats::AtTime;

/// The default time between output rows of a batch, s (rounded up to a multiple of the step).
pub const DEFAULT_OUTPUT_INTERVAL: f64 = 10.0;
/// The runs whose ground tracks are kept for the plots: runs 0 … TRACKS − 1 (when completed).
pub const TRACKS: u64 = 5;
/// Every plot file a batch writes, in report order.
pub const PLOT_FILES: &[&str] = &[
    "error_envelopes.svg",
    "horizontal_error.svg",
    "final_error.svg",
    "ground_tracks.svg",
];
/// The result files of an unsharded batch (and of `merge`), besides the plots.
pub const RESULT_FILES: &[&str] = &["stats.csv", "runs.csv", "summary.json", "report.html"];
pub const JOURNAL: &str = "journal.bin";
pub const PARTIAL: &str = "partial.json";
const PARTIAL_FORMAT: &str = "schuler-batch-partial";
const PARTIAL_VERSION: u32 = 1;
const JOURNAL_MAGIC: &[u8] = b"schuler batch journal 1\n";

/// `schuler batch`'s command line.
#[derive(Debug, Clone, clap::Args)]
pub struct BatchArgs {
    /// A built-in scenario (see `schuler scenarios`) or a scenario file (TOML).
    #[arg(default_value = "london-amsterdam")]
    pub scenario: String,
    /// Number of runs N: runs 0 … N−1.
    #[arg(long, value_name = "N")]
    pub runs: u64,
    /// Worker threads, each with its own FMU instances; default: the available cores.
    #[arg(long, value_name = "T")]
    pub threads: Option<usize>,
    /// Batch seed S (0 … 2^32−1): run i flies with the INS seed splitmix64(S·2^32 + i) >> 33.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u32,
    /// IMU grade: ideal, seed, navigation, tactical, consumer or custom.
    #[arg(long, value_name = "GRADE")]
    pub imu: Option<String>,
    /// Output folder; default: out/batch-<scenario name>.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Run only the runs i with i % M == K and write DIR/partial.json, for `schuler merge`.
    #[arg(long, value_name = "K/M")]
    pub shard: Option<String>,
    /// Skip the runs already in DIR/journal.bin (of an interrupted batch of the same setup).
    #[arg(long)]
    pub resume: bool,
    /// Communication step (s); default 0.01.
    #[arg(long, value_name = "H", allow_negative_numbers = true)]
    pub step: Option<f64>,
    /// Stop time (s); default: the truth's default experiment (3600 s).
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    pub stop_time: Option<f64>,
    /// Time between statistics rows (s), a multiple of the step; default 10 s.
    #[arg(long, value_name = "DT", allow_negative_numbers = true)]
    pub output_interval: Option<f64>,
    /// gauss-seidel (default) or jacobi.
    #[arg(long)]
    pub algorithm: Option<Algorithm>,
    /// No progress line and no closing summary.
    #[arg(long, short)]
    pub quiet: bool,
}

/// `schuler merge`'s command line.
#[derive(Debug, Clone, clap::Args)]
pub struct MergeArgs {
    /// The output folders (or partial.json files) of `schuler batch --shard K/M`, one per shard.
    #[arg(required = true, value_name = "DIR")]
    pub parts: Vec<PathBuf>,
    /// Where to write the merged results.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// No closing summary.
    #[arg(long, short)]
    pub quiet: bool,
}

/// splitmix64's output function of `x` (Steele, Lea & Flood 2014; Vigna's `splitmix64.c`).
pub fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The INS seed of run `run` of a batch with seed `batch_seed`: splitmix64(S·2³² + i) >> 33.
pub fn run_seed(batch_seed: u32, run: u64) -> i32 {
    let x = (u64::from(batch_seed) << 32).wrapping_add(run);
    (splitmix64(x) >> 33) as i32
}

/// `K/M`, with 0 ≤ K < M.
pub fn parse_shard(s: &str) -> Result<(u64, u64)> {
    let bad =
        || anyhow!("--shard {s}: not of the form K/M with whole numbers 0 <= K < M (e.g. 0/4)");
    let (k, m) = s.split_once('/').ok_or_else(bad)?;
    let k: u64 = k.trim().parse().map_err(|_| bad())?;
    let m: u64 = m.trim().parse().map_err(|_| bad())?;
    if m == 0 {
        bail!("--shard {s}: M must be at least 1");
    }
    if k >= m {
        bail!("--shard {s}: K must be in 0..{m} (0 <= K < M)");
    }
    Ok((k, m))
}

/// FNV-1a, 64 bits.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// What makes two batches the same batch: compared on `--resume` and by `merge`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Setup {
    pub scenario: String,
    pub description: Option<String>,
    pub grade: String,
    pub seed: u32,
    pub runs: u64,
    pub step: f64,
    pub stop_time: f64,
    pub output_interval: f64,
    pub algorithm: String,
    /// FNV-1a (hex) of the FMUs (instance names and GUIDs), connections and parameters, the
    /// per-run `ins.seed` aside.
    pub system: String,
    /// Whether the INS gives its predicted σ (`ins.sigma_north` …).
    pub has_sigma: bool,
    pub times: Vec<f64>,
}

impl Setup {
    /// The first thing two setups differ in, as "seeds (1 and 2)".
    pub fn difference(&self, o: &Setup) -> Option<String> {
        let pairs: [(&str, String, String); 11] = [
            ("scenarios", self.scenario.clone(), o.scenario.clone()),
            ("seeds", self.seed.to_string(), o.seed.to_string()),
            ("run counts", self.runs.to_string(), o.runs.to_string()),
            ("IMU grades", self.grade.clone(), o.grade.clone()),
            ("steps", self.step.to_string(), o.step.to_string()),
            (
                "stop times",
                self.stop_time.to_string(),
                o.stop_time.to_string(),
            ),
            (
                "output intervals",
                self.output_interval.to_string(),
                o.output_interval.to_string(),
            ),
            ("algorithms", self.algorithm.clone(), o.algorithm.clone()),
            (
                "systems (FMUs, connections or parameters; hash)",
                self.system.clone(),
                o.system.clone(),
            ),
            (
                "descriptions",
                format!("{:?}", self.description),
                format!("{:?}", o.description),
            ),
            (
                "output times",
                format!("{} times", self.times.len()),
                format!("{} times", o.times.len()),
            ),
        ];
        for (what, a, b) in pairs {
            if a != b {
                return Some(format!("{what} ({a} and {b})"));
            }
        }
        if self.times != o.times || self.has_sigma != o.has_sigma {
            return Some("output times or outputs".to_owned());
        }
        None
    }
}

/// NaN as JSON null and back (serde_json writes non-finite numbers as null).
mod nan_null {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
        if x.is_finite() {
            s.serialize_f64(*x)
        } else {
            s.serialize_none()
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
    }
}

/// One row of runs.csv.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRow {
    pub run: u64,
    pub seed: i32,
    pub ok: bool,
    /// The time of the last output row; NaN when the run failed before its first.
    #[serde(with = "nan_null")]
    pub end_time: f64,
    #[serde(with = "nan_null")]
    pub final_north: f64,
    #[serde(with = "nan_null")]
    pub final_east: f64,
    #[serde(with = "nan_null")]
    pub final_down: f64,
    #[serde(with = "nan_null")]
    pub final_horizontal: f64,
    #[serde(with = "nan_null")]
    pub max_horizontal: f64,
    pub message: String,
}

impl RunRow {
    /// The numbers of the row, in the order of runs.csv and of the journal.
    fn numbers(&self) -> [f64; 6] {
        [
            self.end_time,
            self.final_north,
            self.final_east,
            self.final_down,
            self.final_horizontal,
            self.max_horizontal,
        ]
    }
}

/// The true and the INS ground track of one run: (lat, lon) in rad at every output time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Track {
    pub run: u64,
    pub truth: Vec<[f64; 2]>,
    pub ins: Vec<[f64; 2]>,
}

/// One finished run, as the journal holds it.
#[derive(Debug, Clone, PartialEq)]
pub struct RunRecord {
    pub row: RunRow,
    /// Completed runs: at every output time, the north, east, down error and predicted σ (m).
    pub errors: Vec<[f64; 6]>,
    pub track: Option<Track>,
}

/// Everything the result files are made from: the order-free accumulators and the rows.
#[derive(Debug, Clone, PartialEq)]
pub struct Results {
    pub setup: Setup,
    pub at: Vec<AtTime>,
    pub rows: BTreeMap<u64, RunRow>,
    pub tracks: BTreeMap<u64, Track>,
    /// Wall time of the runs, s (merged: the sum of the shards').
    pub wall_time: f64,
}

impl Results {
    pub fn new(setup: Setup) -> Results {
        let at = vec![AtTime::default(); setup.times.len()];
        Results {
            setup,
            at,
            rows: BTreeMap::new(),
            tracks: BTreeMap::new(),
            wall_time: 0.0,
        }
    }

    /// Adds a run; false (and nothing added) when the run is already in.
    pub fn add(&mut self, r: RunRecord) -> bool {
        if self.rows.contains_key(&r.row.run) {
            return false;
        }
        if r.row.ok {
            for (a, e) in self.at.iter_mut().zip(&r.errors) {
                a.add([e[0], e[1], e[2]], [e[3], e[4], e[5]]);
            }
            if let Some(t) = r.track {
                self.tracks.insert(t.run, t);
            }
        }
        self.rows.insert(r.row.run, r.row);
        true
    }

    fn merge(&mut self, o: Results) {
        for (a, b) in self.at.iter_mut().zip(&o.at) {
            a.merge(b);
        }
        self.rows.extend(o.rows);
        self.tracks.extend(o.tracks);
        self.wall_time += o.wall_time;
    }

    pub fn ok(&self) -> usize {
        self.rows.values().filter(|r| r.ok).count()
    }

    pub fn failed(&self) -> usize {
        self.rows.len() - self.ok()
    }

    /// The completed runs' final horizontal errors, sorted.
    fn finals(&self) -> Vec<f64> {
        let mut f: Vec<f64> = self
            .rows
            .values()
            .filter(|r| r.ok)
            .map(|r| r.final_horizontal)
            .collect();
        f.sort_by(f64::total_cmp);
        f
    }

    /// CEP50 and CEP95 of the final horizontal error, m.
    pub fn cep(&self) -> (f64, f64) {
        let f = self.finals();
        (quantile(&f, 0.5), quantile(&f, 0.95))
    }

    /// Median final horizontal error in NM per hour flown.
    pub fn drift_rate(&self) -> f64 {
        quantile(&self.finals(), 0.5) / NM / (self.setup.stop_time / 3600.0)
    }
}

/// The `p` quantile of sorted values, interpolating linearly between order statistics
/// (`numpy.quantile`'s default); NaN for none.
pub fn quantile(sorted: &[f64], p: f64) -> f64 {
    match sorted.len() {
        0 => f64::NAN,
        1 => sorted[0],
        n => {
            let h = (n - 1) as f64 * p.clamp(0.0, 1.0);
            let lo = h.floor() as usize;
            let hi = (lo + 1).min(n - 1);
            sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The journal: a header, then one record per run: length (u32 LE), payload, FNV-1a of the
// payload (u64 LE). Numbers are little-endian, f64 bit for bit.

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct JournalHeader {
    setup: Setup,
    shard: [u64; 2],
}

#[derive(Default)]
struct Enc(Vec<u8>);

impl Enc {
    fn u8(&mut self, x: u8) {
        self.0.push(x);
    }
    fn u32(&mut self, x: u32) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    fn u64(&mut self, x: u64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    fn f64(&mut self, x: f64) {
        self.0.extend_from_slice(&x.to_bits().to_le_bytes());
    }
    fn str(&mut self, s: &str) {
        self.u32(s.len() as u32);
        self.0.extend_from_slice(s.as_bytes());
    }
}

struct Dec<'a>(&'a [u8]);

impl Dec<'_> {
    fn take<const N: usize>(&mut self) -> Option<[u8; N]> {
        let (a, rest) = self.0.split_at_checked(N)?;
        self.0 = rest;
        a.try_into().ok()
    }
    fn u8(&mut self) -> Option<u8> {
        self.take::<1>().map(|b| b[0])
    }
    fn u32(&mut self) -> Option<u32> {
        self.take().map(u32::from_le_bytes)
    }
    fn u64(&mut self) -> Option<u64> {
        self.take().map(u64::from_le_bytes)
    }
    fn f64(&mut self) -> Option<f64> {
        self.u64().map(f64::from_bits)
    }
    fn str(&mut self) -> Option<String> {
        let n = self.u32()? as usize;
        let (a, rest) = self.0.split_at_checked(n)?;
        self.0 = rest;
        String::from_utf8(a.to_vec()).ok()
    }
    fn points(&mut self) -> Option<Vec<[f64; 2]>> {
        let n = self.u32()? as usize;
        (0..n).map(|_| Some([self.f64()?, self.f64()?])).collect()
    }
}

fn encode(r: &RunRecord) -> Vec<u8> {
    let mut e = Enc::default();
    let w = &r.row;
    e.u64(w.run);
    e.u32(w.seed as u32);
    e.u8(u8::from(w.ok));
    for x in w.numbers() {
        e.f64(x);
    }
    e.str(&w.message);
    e.u32(r.errors.len() as u32);
    for row in &r.errors {
        for &x in row {
            e.f64(x);
        }
    }
    match &r.track {
        None => e.u8(0),
        Some(t) => {
            e.u8(1);
            e.u64(t.run);
            for points in [&t.truth, &t.ins] {
                e.u32(points.len() as u32);
                for p in points {
                    e.f64(p[0]);
                    e.f64(p[1]);
                }
            }
        }
    }
    let payload = e.0;
    let mut out = Vec::with_capacity(payload.len() + 12);
    out.extend_from_slice(&(payload.len() as u32).to_le_bytes());
    out.extend_from_slice(&payload);
    out.extend_from_slice(&fnv1a(&payload).to_le_bytes());
    out
}

fn decode(payload: &[u8]) -> Option<RunRecord> {
    let mut d = Dec(payload);
    let run = d.u64()?;
    let seed = d.u32()? as i32;
    let ok = d.u8()? != 0;
    let mut x = [0.0; 6];
    for v in &mut x {
        *v = d.f64()?;
    }
    let message = d.str()?;
    let n = d.u32()? as usize;
    let mut errors = Vec::with_capacity(n.min(1 << 20));
    for _ in 0..n {
        let mut row = [0.0; 6];
        for v in &mut row {
            *v = d.f64()?;
        }
        errors.push(row);
    }
    let track = match d.u8()? {
        0 => None,
        _ => Some(Track {
            run: d.u64()?,
            truth: d.points()?,
            ins: d.points()?,
        }),
    };
    if !d.0.is_empty() {
        return None;
    }
    Some(RunRecord {
        row: RunRow {
            run,
            seed,
            ok,
            end_time: x[0],
            final_north: x[1],
            final_east: x[2],
            final_down: x[3],
            final_horizontal: x[4],
            max_horizontal: x[5],
            message,
        },
        errors,
        track,
    })
}

/// A journal as read back: its header, its whole records, and the length of the file up to
/// the end of the last whole record (a record torn by a kill is left out).
pub struct Journal {
    header: JournalHeader,
    pub records: Vec<RunRecord>,
    pub valid_len: u64,
}

/// Reads `DIR/journal.bin`; `None` when there is none.
pub fn read_journal(dir: &Path) -> Result<Option<Journal>> {
    let path = dir.join(JOURNAL);
    let bytes = match std::fs::read(&path) {
        Ok(b) => b,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => bail!("cannot read {}: {e}", path.display()),
    };
    let not_one = || anyhow!("{} is not a batch journal", path.display());
    let rest = bytes.strip_prefix(JOURNAL_MAGIC).ok_or_else(not_one)?;
    let mut d = Dec(rest);
    let header_text = d.str().ok_or_else(not_one)?;
    let header: JournalHeader = serde_json::from_str(&header_text).map_err(|_| not_one())?;
    let mut records = Vec::new();
    let mut at = bytes.len() - d.0.len();
    loop {
        let rest = &bytes[at..];
        let Some(len) = rest.get(..4) else { break };
        let len = u32::from_le_bytes(len.try_into().expect("4 bytes")) as usize;
        let Some(payload) = rest.get(4..4 + len) else {
            break;
        };
        let Some(sum) = rest.get(4 + len..12 + len) else {
            break;
        };
        if u64::from_le_bytes(sum.try_into().expect("8 bytes")) != fnv1a(payload) {
            break;
        }
        let Some(r) = decode(payload) else { break };
        records.push(r);
        at += 12 + len;
    }
    Ok(Some(Journal {
        header,
        records,
        valid_len: at as u64,
    }))
}

/// The journal being written: one `write` per run, so that a kill loses at most the run being
/// written.
struct JournalWriter {
    file: std::fs::File,
    path: PathBuf,
}

impl JournalWriter {
    fn create(dir: &Path, header: &JournalHeader) -> Result<JournalWriter> {
        let path = dir.join(JOURNAL);
        let mut file = std::fs::File::create(&path)
            .with_context(|| format!("cannot create {}", path.display()))?;
        let mut e = Enc::default();
        e.0.extend_from_slice(JOURNAL_MAGIC);
        e.str(&serde_json::to_string(header).expect("plain JSON"));
        file.write_all(&e.0)
            .with_context(|| format!("cannot write {}", path.display()))?;
        Ok(JournalWriter { file, path })
    }

    fn reopen(dir: &Path, valid_len: u64) -> Result<JournalWriter> {
        let path = dir.join(JOURNAL);
        let file = std::fs::OpenOptions::new()
            .write(true)
            .open(&path)
            .with_context(|| format!("cannot open {}", path.display()))?;
        file.set_len(valid_len)
            .with_context(|| format!("cannot truncate {}", path.display()))?;
        let mut w = JournalWriter { file, path };
        std::io::Seek::seek(&mut w.file, std::io::SeekFrom::End(0))?;
        Ok(w)
    }

    fn append(&mut self, r: &RunRecord) -> Result<()> {
        self.file
            .write_all(&encode(r))
            .with_context(|| format!("cannot write {}", self.path.display()))
    }
}

// ---------------------------------------------------------------------------------------------
// FMU log messages: those of a run go into its failure message, not onto the terminal.

thread_local! {
    static CAPTURED: RefCell<Option<Vec<String>>> = const { RefCell::new(None) };
}

/// Shows the FMUs' warnings and errors on standard error, except during a batch run on this
/// thread, where they are kept for the run's message.
struct BatchLog;

impl log::Log for BatchLog {
    fn enabled(&self, m: &log::Metadata) -> bool {
        m.target() != "fmi" && m.level() <= log::Level::Warn
    }
    fn log(&self, r: &log::Record) {
        if !self.enabled(r.metadata()) || r.module_path() != Some("logger") {
            return;
        }
        let text = format!("[{}] {}: {}", r.target(), r.level(), r.args());
        let kept = CAPTURED.with(|c| match c.borrow_mut().as_mut() {
            Some(v) => {
                if v.len() < 8 {
                    v.push(text.clone());
                }
                true
            }
            None => false,
        });
        if !kept {
            eprintln!("{text}");
        }
    }
    fn flush(&self) {}
}

/// Installs the batch's logger (the `schuler batch` and `merge` commands call this).
pub fn install_logger() {
    let _ = log::set_boxed_logger(Box::new(BatchLog))
        .map(|()| log::set_max_level(log::LevelFilter::Warn));
}

// ---------------------------------------------------------------------------------------------
// Running.

/// What a batch records: the truth's and the INS's position, and the INS's predicted σ.
const POSITION: [&str; 6] = [
    "truth.lat",
    "truth.lon",
    "truth.alt",
    "ins.lat",
    "ins.lon",
    "ins.alt",
];
const SIGMA: [&str; 3] = ["ins.sigma_north", "ins.sigma_east", "ins.sigma_down"];

/// A worker's own flight: FMUs opened on its thread, recording what the batch needs.
struct Worker {
    flight: Flight,
    /// Where `ins.seed` is in the system's parameters.
    seed_at: usize,
    has_sigma: bool,
}

impl Worker {
    fn new(scenario: &FlyScenario) -> Result<Worker> {
        let mut flight = scenario.prepare()?;
        let outputs: Vec<String> = flight
            .system
            .record
            .as_ref()
            .map(|r| r.iter().map(|v| v.to_string()).collect())
            .unwrap_or_default();
        for name in POSITION {
            if !outputs.iter().any(|o| o == name) {
                bail!("batch needs the output {name}");
            }
        }
        let has_sigma = SIGMA.iter().all(|s| outputs.iter().any(|o| o == s));
        let mut record: Vec<VarRef> = POSITION
            .iter()
            .map(|r| VarRef::parse(r).expect("instance.variable"))
            .collect();
        if has_sigma {
            record.extend(SIGMA.iter().map(|r| VarRef::parse(r).expect("ok")));
        }
        flight.system.record = Some(record);
        let seed_at = flight
            .system
            .parameters
            .iter()
            .rposition(|(r, _)| r.fmu == "ins" && r.var == "seed")
            .ok_or_else(|| anyhow!("the batch sets ins.seed, which the scenario lacks"))?;
        Ok(Worker {
            flight,
            seed_at,
            has_sigma,
        })
    }

    /// Flies run `run` with INS seed `seed`; never fails: a failure is the record's message.
    fn run(&mut self, run: u64, seed: i32, times: &[f64]) -> RunRecord {
        self.flight.system.parameters[self.seed_at].1 = seed.to_string();
        let has_sigma = self.has_sigma;
        let mut errors: Vec<[f64; 6]> = Vec::with_capacity(times.len());
        let mut track = (run < TRACKS).then(|| Track {
            run,
            truth: Vec::with_capacity(times.len()),
            ins: Vec::with_capacity(times.len()),
        });
        let mut last = [f64::NAN; 4];
        let mut end_time = f64::NAN;
        let mut max_h = f64::NAN;
        let mut problem: Option<String> = None;
        CAPTURED.with(|c| *c.borrow_mut() = Some(Vec::new()));
        let result =
            Master::new(&self.flight.system, self.flight.options.clone()).and_then(|mut m| {
                m.run(|t, o| {
                    let v = o.values();
                    let x = |i: usize| match v[i] {
                        Value::Real(x) => x,
                        _ => f64::NAN,
                    };
                    let e = position_error([x(0), x(1), x(2)], [x(3), x(4), x(5)]);
                    let s = if has_sigma {
                        [x(6), x(7), x(8)]
                    } else {
                        [0.0; 3]
                    };
                    if problem.is_none() {
                        if errors.len() >= times.len() || times[errors.len()] != t {
                            problem = Some(format!("output time {t} is not on the batch's grid"));
                        } else if !e.iter().chain(&s).all(|x| x.is_finite()) {
                            problem = Some(format!("the position error is not finite at t = {t}"));
                        }
                    }
                    errors.push([e[0], e[1], e[2], s[0], s[1], s[2]]);
                    if let Some(tr) = &mut track {
                        tr.truth.push([x(0), x(1)]);
                        tr.ins.push([x(3), x(4)]);
                    }
                    if e[3].is_finite() && (max_h.is_nan() || e[3] > max_h) {
                        max_h = e[3];
                    }
                    last = e;
                    end_time = t;
                    Ok(())
                })
            });
        let said = CAPTURED.with(|c| c.borrow_mut().take()).unwrap_or_default();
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

/// The output times of a flight's grid, as the master reports them.
fn output_times(flight: &Flight) -> Result<Vec<f64>> {
    let o = &flight.options;
    let (steps, every) = o.grid()?;
    let mut times = vec![o.start_time];
    for i in 1..=steps {
        if i % every == 0 || i == steps {
            times.push(if i == steps {
                o.stop_time
            } else {
                o.start_time + i as f64 * o.step
            });
        }
    }
    Ok(times)
}

fn system_hash(flight: &Flight) -> String {
    let s = &flight.system;
    let mut t = String::new();
    for (name, fmu) in &s.fmus {
        let _ = writeln!(t, "fmu {name} {}", fmu.description().guid);
    }
    for c in &s.connections {
        let _ = writeln!(t, "connect {:?} {} {}", c.kind, c.from, c.to);
    }
    for (r, v) in &s.parameters {
        if !(r.fmu == "ins" && r.var == "seed") {
            let _ = writeln!(t, "set {r} {v}");
        }
    }
    format!("{:016x}", fnv1a(t.as_bytes()))
}

/// A progress line on standard error: runs done, failures, rate, ETA.
struct Progress {
    enabled: bool,
    began: Instant,
    last: Option<Instant>,
}

impl Progress {
    fn update(&mut self, done: usize, total: usize, failed: usize, fresh: usize) {
        if !self.enabled {
            return;
        }
        let now = Instant::now();
        if done < total
            && self
                .last
                .is_some_and(|l| now - l < Duration::from_millis(200))
        {
            return;
        }
        self.last = Some(now);
        let elapsed = self.began.elapsed().as_secs_f64();
        let rate = fresh as f64 / elapsed.max(1e-9);
        let eta = if fresh > 0 {
            format!("ETA {:.0} s", (total - done) as f64 / rate)
        } else {
            "ETA -".to_owned()
        };
        eprint!("\r{done}/{total} runs, {failed} failed, {rate:.1} runs/s, {eta}   \x1b[K");
        let _ = std::io::stderr().flush();
    }

    fn finish(&self) {
        if self.enabled && self.last.is_some() {
            eprint!("\r\x1b[2K");
            let _ = std::io::stderr().flush();
        }
    }
}

/// What a batch or merge did, for the closing lines.
pub struct Outcome {
    pub results: Results,
    pub dir: PathBuf,
    pub shard: Option<(u64, u64)>,
    /// Runs taken from the journal (`--resume`).
    pub resumed: usize,
    pub threads: usize,
    pub files: Vec<PathBuf>,
}

fn remove_stale(dir: &Path) -> Result<()> {
    for f in RESULT_FILES.iter().chain([&PARTIAL]) {
        remove_if_there(&dir.join(f))?;
    }
    for f in PLOT_FILES {
        remove_if_there(&dir.join("plots").join(f))?;
    }
    Ok(())
}

/// Runs a batch (or one shard of it) and writes its files; see the module documentation.
pub fn batch(a: &BatchArgs) -> Result<Outcome> {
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

    let mut scenario = FlyScenario::load(&a.scenario)?;
    let step = a
        .step
        .or(scenario.step.as_ref().map(|s| s.0))
        .unwrap_or(DEFAULT_STEP);
    let output_interval = a
        .output_interval
        .or(scenario.output_interval.as_ref().map(|s| s.0))
        .unwrap_or_else(|| ((DEFAULT_OUTPUT_INTERVAL / step) - 1e-9).ceil().max(1.0) * step);
    scenario.apply(&Overrides {
        imu: a.imu.clone(),
        seed: Some(0),
        step: a.step,
        stop_time: a.stop_time,
        output_interval: Some(output_interval),
        algorithm: a.algorithm,
    });
    // The shipped FMUs are checked against the built libraries (and exported if stale) once,
    // here; the workers open the files.
    let mut fmu_dir = None;
    for (instance, source, _) in &mut scenario.fmus {
        if let FmuSource::Shipped(id) = source {
            let dir = fmu_dir.get_or_insert_with(default_fmu_dir);
            let path = shipped_fmu(id, dir).with_context(|| format!("FMU {instance}"))?;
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
            times: output_times(flight)?,
        }
    };
    let dir = a.out.clone().unwrap_or_else(|| {
        let mut name = format!("batch-{}", setup.scenario);
        if shard.is_some() {
            let _ = write!(name, "-shard-{k}-of-{m}");
        }
        PathBuf::from("out").join(name)
    });
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    remove_stale(&dir)?;

    let header = JournalHeader {
        setup: setup.clone(),
        shard: [k, m],
    };
    let mut results = Results::new(setup.clone());
    let mut resumed = 0;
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
    let mut progress = Progress {
        enabled: progress_wanted(a.quiet),
        began: Instant::now(),
        last: None,
    };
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
                progress.update(results.rows.len(), total, results.failed(), fresh);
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

    let files = if shard.is_some() {
        vec![write_partial(&dir, &results, (k, m))?]
    } else {
        write_results(&dir, &results)?
    };
    Ok(Outcome {
        results,
        dir,
        shard,
        resumed,
        threads,
        files,
    })
}

// ---------------------------------------------------------------------------------------------
// Partial results and merging.

#[derive(Serialize, Deserialize)]
struct Partial {
    format: String,
    version: u32,
    setup: Setup,
    shard: [u64; 2],
    wall_time_s: f64,
    at: Vec<AtTime>,
    runs: Vec<RunRow>,
    tracks: Vec<Track>,
}

fn write_partial(dir: &Path, r: &Results, (k, m): (u64, u64)) -> Result<PathBuf> {
    let p = Partial {
        format: PARTIAL_FORMAT.into(),
        version: PARTIAL_VERSION,
        setup: r.setup.clone(),
        shard: [k, m],
        wall_time_s: r.wall_time,
        at: r.at.clone(),
        runs: r.rows.values().cloned().collect(),
        tracks: r.tracks.values().cloned().collect(),
    };
    let path = dir.join(PARTIAL);
    let text = serde_json::to_string(&p).context("cannot encode the partial result")? + "\n";
    std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(path)
}

fn read_partial(part: &Path) -> Result<(PathBuf, Partial)> {
    let path = if part.is_file() {
        part.to_path_buf()
    } else {
        part.join(PARTIAL)
    };
    let text = std::fs::read_to_string(&path).map_err(|e| {
        if e.kind() == std::io::ErrorKind::NotFound {
            anyhow!(
                "{} not found (the --out of `schuler batch --shard K/M` holds it)",
                path.display()
            )
        } else {
            anyhow!("cannot read {}: {e}", path.display())
        }
    })?;
    let p: Partial = serde_json::from_str(&text).map_err(|e| {
        anyhow!(
            "{} is not a partial result of schuler batch: {e}",
            path.display()
        )
    })?;
    if p.format != PARTIAL_FORMAT || p.version != PARTIAL_VERSION {
        bail!(
            "{} is a {} version {} file, not {PARTIAL_FORMAT} version {PARTIAL_VERSION}",
            path.display(),
            p.format,
            p.version
        );
    }
    if p.at.len() != p.setup.times.len() {
        bail!("{}: accumulators and output times differ", path.display());
    }
    Ok((path, p))
}

/// Combines the partial results of the shards of one batch and writes what the unsharded batch
/// writes. Partials of other setups, a missing, doubled or incomplete shard are refused.
pub fn merge(parts: &[PathBuf], out: &Path) -> Result<Outcome> {
    let mut loaded = Vec::new();
    for part in parts {
        loaded.push(read_partial(part)?);
    }
    let (first_path, first) = loaded.first().ok_or_else(|| anyhow!("nothing to merge"))?;
    let m = first.shard[1];
    let mut seen: BTreeMap<u64, &Path> = BTreeMap::new();
    for (path, p) in &loaded {
        if let Some(d) = first.setup.difference(&p.setup) {
            bail!(
                "cannot merge {} and {}: they are of different {d}",
                first_path.display(),
                path.display()
            );
        }
        let [pk, pm] = p.shard;
        if pm != m {
            bail!(
                "cannot merge {} and {}: they are of different shard counts ({m} and {pm})",
                first_path.display(),
                path.display()
            );
        }
        if let Some(other) = seen.insert(pk, path) {
            bail!(
                "{} and {} are both shard {pk}/{m}",
                other.display(),
                path.display()
            );
        }
        let want: Vec<u64> = (pk..p.setup.runs).step_by(m as usize).collect();
        let have: Vec<u64> = p.runs.iter().map(|r| r.run).collect();
        if have != want {
            bail!(
                "{} is incomplete or not shard {pk}/{m} of {} runs ({} runs of {})",
                path.display(),
                p.setup.runs,
                have.len(),
                want.len()
            );
        }
    }
    if let Some(missing) = (0..m).find(|k| !seen.contains_key(k)) {
        bail!("shard {missing}/{m} is missing");
    }
    let mut results = Results::new(first.setup.clone());
    for (_, p) in loaded {
        let mut r = Results::new(p.setup);
        r.at = p.at;
        r.rows = p.runs.into_iter().map(|x| (x.run, x)).collect();
        r.tracks = p.tracks.into_iter().map(|t| (t.run, t)).collect();
        r.wall_time = p.wall_time_s;
        results.merge(r);
    }
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    remove_stale(out)?;
    let files = write_results(out, &results)?;
    Ok(Outcome {
        results,
        dir: out.to_path_buf(),
        shard: None,
        resumed: 0,
        threads: 0,
        files,
    })
}

// ---------------------------------------------------------------------------------------------
// The result files.

fn stats_csv(r: &Results) -> String {
    let mut s = String::from(
        "time,n,mean_north,std_north,mean_east,std_east,mean_down,std_down,q50_horizontal,\
         q95_horizontal,sigma_north,sigma_east,sigma_down\n",
    );
    for (t, a) in r.setup.times.iter().zip(&r.at) {
        let _ = write!(s, "{},{}", csv::number(*t), a.error[0].n);
        for k in 0..3 {
            let _ = write!(
                s,
                ",{},{}",
                csv::number(a.error[k].mean()),
                csv::number(a.error[k].std())
            );
        }
        let _ = write!(
            s,
            ",{},{}",
            csv::number(a.horizontal.quantile(0.5)),
            csv::number(a.horizontal.quantile(0.95))
        );
        for k in 0..3 {
            let sigma = if r.setup.has_sigma {
                a.sigma[k].mean()
            } else {
                f64::NAN
            };
            let _ = write!(s, ",{}", csv::number(sigma));
        }
        s.push('\n');
    }
    s
}

fn runs_csv(r: &Results) -> String {
    let mut s = String::from(
        "run,seed,status,end_time,final_north,final_east,final_down,final_horizontal,\
         max_horizontal,message\n",
    );
    for w in r.rows.values() {
        let _ = write!(
            s,
            "{},{},{}",
            w.run,
            w.seed,
            if w.ok { "ok" } else { "failed" }
        );
        for x in w.numbers() {
            let _ = write!(s, ",{}", csv::number(x));
        }
        let _ = writeln!(s, ",{}", csv::field(&w.message));
    }
    s
}

fn num(x: f64) -> Json {
    if x.is_finite() { json!(x) } else { Json::Null }
}

/// summary.json: everything but `wall_time_s` and `runs_per_second` depends on the runs alone.
pub fn summary_json(r: &Results) -> Json {
    let s = &r.setup;
    let finals = r.finals();
    let (cep50, cep95) = r.cep();
    let q = |p: f64| num(quantile(&finals, p));
    let mean = if finals.is_empty() {
        f64::NAN
    } else {
        // In run order, so the same whatever the order the runs finished in.
        r.rows
            .values()
            .filter(|w| w.ok)
            .map(|w| w.final_horizontal)
            .sum::<f64>()
            / finals.len() as f64
    };
    let last = r.at.last().cloned().unwrap_or_default();
    let axes = ["north", "east", "down"];
    let mut final_error = serde_json::Map::new();
    let mut final_sigma = serde_json::Map::new();
    for (k, axis) in axes.iter().enumerate() {
        final_error.insert(
            axis.to_string(),
            json!({"mean": num(last.error[k].mean()), "std": num(last.error[k].std())}),
        );
        let sigma = if s.has_sigma {
            last.sigma[k].mean()
        } else {
            f64::NAN
        };
        final_sigma.insert(axis.to_string(), num(sigma));
    }
    let (width, counts) = histogram(&finals, 20);
    let failed: Vec<u64> = r.rows.values().filter(|w| !w.ok).map(|w| w.run).collect();
    json!({
        "scenario": s.scenario,
        "description": s.description,
        "grade": s.grade,
        "seed": s.seed,
        "seed_rule": "run i flies with ins.seed = splitmix64(seed * 2^32 + i) >> 33",
        "algorithm": s.algorithm,
        "step": s.step,
        "output_interval": s.output_interval,
        "stop_time": s.stop_time,
        "runs": r.rows.len(),
        "ok": finals.len(),
        "failed": failed.len(),
        "failed_runs": failed.iter().take(100).collect::<Vec<_>>(),
        "cep50_m": num(cep50),
        "cep95_m": num(cep95),
        "cep50_nm": num(cep50 / NM),
        "cep95_nm": num(cep95 / NM),
        "drift_rate_nm_per_h": num(r.drift_rate()),
        "final_horizontal_error_m": {
            "mean": num(mean),
            "min": q(0.0),
            "p05": q(0.05),
            "p25": q(0.25),
            "p50": q(0.5),
            "p75": q(0.75),
            "p90": q(0.9),
            "p95": q(0.95),
            "p99": q(0.99),
            "max": q(1.0),
            "histogram": {"bin_width_m": num(width), "counts": counts},
        },
        "final_error_m": final_error,
        "final_predicted_sigma_m": final_sigma,
        "wall_time_s": r.wall_time,
        "runs_per_second": num(r.rows.len() as f64 / r.wall_time),
    })
}

/// `bins` equal bins from 0 to the largest value: their width and counts.
fn histogram(sorted: &[f64], bins: usize) -> (f64, Vec<u64>) {
    let Some(&max) = sorted.last() else {
        return (f64::NAN, Vec::new());
    };
    let width = if max > 0.0 { max / bins as f64 } else { 1.0 };
    let mut counts = vec![0u64; bins];
    for &x in sorted {
        let k = ((x / width).floor() as usize).min(bins - 1);
        counts[k] += 1;
    }
    (width, counts)
}

fn column(r: &Results, f: impl Fn(&AtTime) -> f64) -> Vec<f64> {
    r.at.iter().map(f).collect()
}

/// The batch's figures, by file name.
pub fn figures(r: &Results) -> Vec<(&'static str, Figure)> {
    let s = &r.setup;
    let t = s.times.clone();
    let time = "time (s)";
    let mut out = Vec::new();

    let mut env = Figure::new(
        "Position error: Monte Carlo spread and predicted envelope",
        time,
    );
    for (k, axis) in ["north", "east", "down"].iter().enumerate() {
        let mean = column(r, |a| a.error[k].mean());
        let std = column(r, |a| a.error[k].std());
        let lo: Vec<f64> = mean.iter().zip(&std).map(|(m, s)| m - s).collect();
        let hi: Vec<f64> = mean.iter().zip(&std).map(|(m, s)| m + s).collect();
        let mut p = Panel::new(format!("{axis} error (m)"))
            .band(Band::new("mean ± σ Monte Carlo", t.clone(), lo, hi).color(PALETTE[1], 0.25));
        p = p.line(Line::new("mean", t.clone(), mean).color(PALETTE[1]));
        if s.has_sigma {
            let sigma = column(r, |a| a.sigma[k].mean());
            let neg: Vec<f64> = sigma.iter().map(|x| -x).collect();
            p = p
                .line(
                    Line::new("+σ predicted", t.clone(), sigma)
                        .color(PALETTE[0])
                        .dashed(),
                )
                .line(
                    Line::new("−σ predicted", t.clone(), neg)
                        .color(PALETTE[0])
                        .dashed(),
                );
        }
        env = env.panel(p);
    }
    out.push(("error_envelopes.svg", env));

    let mut p = Panel::new("horizontal error (m)")
        .line(
            Line::new(
                "50 % of runs below",
                t.clone(),
                column(r, |a| a.horizontal.quantile(0.5)),
            )
            .color(PALETTE[1]),
        )
        .line(
            Line::new(
                "95 % of runs below",
                t.clone(),
                column(r, |a| a.horizontal.quantile(0.95)),
            )
            .color(PALETTE[3]),
        );
    if s.has_sigma {
        // A circular Gaussian of the mean predicted σN, σE: r50 = 1.1774 σ, r95 = 2.4477 σ.
        let sc = column(r, |a| {
            ((a.sigma[0].mean().powi(2) + a.sigma[1].mean().powi(2)) / 2.0).sqrt()
        });
        for (label, f, c) in [
            ("predicted 50 % (circular)", 1.1774, PALETTE[1]),
            ("predicted 95 % (circular)", 2.4477, PALETTE[3]),
        ] {
            let y = sc.iter().map(|x| f * x).collect();
            p = p.line(Line::new(label, t.clone(), y).color(c).dashed());
        }
    }
    out.push((
        "horizontal_error.svg",
        Figure::new("Horizontal error quantiles over the runs", time).panel(p),
    ));

    let finals = r.finals();
    let (cep50, cep95) = r.cep();
    let mut dist = Figure::new("Final horizontal error", "final horizontal error (m)");
    let (width, counts) = histogram(&finals, 30);
    if !counts.is_empty() {
        let (mut x, mut y) = (vec![0.0], vec![0.0]);
        for (i, c) in counts.iter().enumerate() {
            x.extend([i as f64 * width, (i + 1) as f64 * width]);
            y.extend([*c as f64, *c as f64]);
        }
        x.push(counts.len() as f64 * width);
        y.push(0.0);
        dist =
            dist.panel(Panel::new("runs per bin").line(Line::new("runs", x, y).color(PALETTE[0])));
        let n = finals.len() as f64;
        let (mut x, mut y) = (vec![0.0], vec![0.0]);
        for (i, v) in finals.iter().enumerate() {
            x.extend([*v, *v]);
            y.extend([i as f64 / n, (i + 1) as f64 / n]);
        }
        let mut p = Panel::new("fraction of runs below")
            .line(Line::new("empirical CDF", x, y).color(PALETTE[0]));
        for (label, c, color) in [("CEP50", cep50, PALETTE[1]), ("CEP95", cep95, PALETTE[3])] {
            p = p.line(
                Line::new(
                    format!("{label} {} m", human(c)),
                    vec![c, c],
                    vec![0.0, 1.0],
                )
                .color(color)
                .dashed(),
            );
        }
        dist = dist.panel(p);
    }
    out.push(("final_error.svg", dist));

    let mut track = Figure::new("Ground tracks of the first runs", "longitude (deg)");
    let mut p = Panel::new("latitude (deg)");
    let deg = |v: &[[f64; 2]], i: usize| v.iter().map(|x| x[i].to_degrees()).collect::<Vec<_>>();
    if let Some(first) = r.tracks.values().next() {
        p = p.line(Line::new("true", deg(&first.truth, 1), deg(&first.truth, 0)).color(PALETTE[6]));
    }
    for (i, tr) in r.tracks.values().enumerate() {
        p = p.line(
            Line::new(
                format!("INS, run {}", tr.run),
                deg(&tr.ins, 1),
                deg(&tr.ins, 0),
            )
            .color(PALETTE[i % 6])
            .dashed(),
        );
    }
    track.panel_height = 420.0;
    out.push(("ground_tracks.svg", track.panel(p)));
    out
}

fn caption(file: &str) -> &'static str {
    match file {
        "error_envelopes.svg" => {
            "North, east and down position error over the runs: the Monte Carlo mean and \
             mean ± one sample standard deviation, against ± the mean 1σ the INS's error \
             covariance predicts."
        }
        "horizontal_error.svg" => {
            "The horizontal error that 50 % and 95 % of the runs stay below (histogram bins of \
             4.7 %), and the same radii for a circular Gaussian of the mean predicted σN, σE."
        }
        "final_error.svg" => {
            "Distribution of the final horizontal error of the completed runs: histogram and \
             empirical cumulative distribution, with CEP50 and CEP95."
        }
        "ground_tracks.svg" => "The true ground track and the INS's of the first runs.",
        _ => "",
    }
}

fn report_html(r: &Results, figures: &[(&str, Figure)]) -> String {
    let s = &r.setup;
    let (cep50, cep95) = r.cep();
    let mut h = String::new();
    let title = format!("Schuler Monte Carlo batch: {}", s.scenario);
    crate::report::page_head(&mut h, &title, s.description.as_deref());
    let (ok, failed) = (r.ok(), r.failed());
    let _ = writeln!(
        h,
        "<div class=\"status {}\">{} runs: {ok} completed, {failed} failed.</div>",
        if failed == 0 { "ok" } else { "failed" },
        r.rows.len()
    );
    let rows: Vec<(&str, String)> = vec![
        ("IMU grade", s.grade.clone()),
        (
            "batch seed",
            format!(
                "{} (run i: ins.seed = splitmix64(seed·2³² + i) >> 33)",
                s.seed
            ),
        ),
        ("algorithm", s.algorithm.clone()),
        ("communication step", format!("{} s", s.step)),
        ("output interval", format!("{} s", s.output_interval)),
        ("stop time", format!("{} s", human(s.stop_time))),
        (
            "CEP50 of the final horizontal error",
            format!("{} m = {} NM", human(cep50), human(cep50 / NM)),
        ),
        (
            "CEP95 of the final horizontal error",
            format!("{} m = {} NM", human(cep95), human(cep95 / NM)),
        ),
        (
            "drift rate (median)",
            format!("{} NM/h", human(r.drift_rate())),
        ),
        ("wall time", format!("{} s", human(r.wall_time))),
        ("runs per second", human(r.rows.len() as f64 / r.wall_time)),
    ];
    h.push_str("<table>\n");
    for (k, v) in rows {
        let _ = writeln!(h, "<tr><th>{}</th><td>{}</td></tr>", escape(k), escape(&v));
    }
    h.push_str("</table>\n");
    if failed > 0 {
        h.push_str(
            "<h2>Failed runs</h2>\n<table>\n<tr><th>run</th><th>seed</th><th>message</th></tr>\n",
        );
        for w in r.rows.values().filter(|w| !w.ok).take(20) {
            let _ = writeln!(
                h,
                "<tr><td>{}</td><td>{}</td><td>{}</td></tr>",
                w.run,
                w.seed,
                escape(&w.message)
            );
        }
        h.push_str("</table>\n");
        if failed > 20 {
            let _ = writeln!(h, "<p>… and {} more in runs.csv.</p>", failed - 20);
        }
    }
    crate::report::figures_html(&mut h, figures, caption);
    let _ = writeln!(
        h,
        "<p class=\"foot\">Data: <a href=\"stats.csv\">stats.csv</a> (statistics per output \
         time), <a href=\"runs.csv\">runs.csv</a> (one row per run), \
         <a href=\"summary.json\">summary.json</a>. Made by schuler {}.</p>\n</body>\n</html>",
        env!("CARGO_PKG_VERSION")
    );
    h
}

/// Writes stats.csv, runs.csv, summary.json, plots/ and report.html into `dir`.
pub fn write_results(dir: &Path, r: &Results) -> Result<Vec<PathBuf>> {
    let plots = dir.join("plots");
    std::fs::create_dir_all(&plots)
        .with_context(|| format!("cannot create {}", plots.display()))?;
    let mut files = Vec::new();
    let mut put = |path: PathBuf, text: &str| -> Result<()> {
        std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
        files.push(path);
        Ok(())
    };
    put(dir.join("stats.csv"), &stats_csv(r))?;
    put(dir.join("runs.csv"), &runs_csv(r))?;
    put(
        dir.join("summary.json"),
        &(serde_json::to_string_pretty(&summary_json(r)).expect("plain JSON") + "\n"),
    )?;
    let figs = figures(r);
    for (file, f) in &figs {
        put(plots.join(file), &f.svg())?;
    }
    put(dir.join("report.html"), &report_html(r, &figs))?;
    Ok(files)
}

/// What `batch` and `merge` print when done.
pub fn closing_lines(o: &Outcome) -> String {
    let r = &o.results;
    let s = &r.setup;
    let mut t = String::new();
    let n = r.rows.len();
    let _ = write!(
        t,
        "{}: {n} runs ({} ok, {} failed) of {} s, IMU {}, seed {}",
        s.scenario,
        r.ok(),
        r.failed(),
        human(s.stop_time),
        s.grade,
        s.seed
    );
    if let Some((k, m)) = o.shard {
        let _ = write!(t, ", shard {k}/{m}");
    }
    if o.threads > 0 {
        let _ = write!(
            t,
            "; {} s wall on {} thread{} ({} runs/s)",
            human(r.wall_time),
            o.threads,
            if o.threads == 1 { "" } else { "s" },
            human((n - o.resumed) as f64 / r.wall_time)
        );
    }
    t.push('\n');
    if o.resumed > 0 {
        let _ = writeln!(t, "resumed {} finished runs from the journal", o.resumed);
    }
    let (cep50, cep95) = r.cep();
    let _ = writeln!(
        t,
        "final horizontal error: CEP50 {} m ({} NM), CEP95 {} m ({} NM); drift {} NM/h",
        human(cep50),
        human(cep50 / NM),
        human(cep95),
        human(cep95 / NM),
        human(r.drift_rate())
    );
    if let Some(w) = r.rows.values().find(|w| !w.ok) {
        let _ = writeln!(
            t,
            "{} runs failed (see runs.csv); the first, run {}: {}",
            r.failed(),
            w.run,
            w.message
        );
    }
    let names: Vec<String> = o
        .files
        .iter()
        .filter(|f| f.parent() == Some(o.dir.as_path()))
        .filter_map(|f| f.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    let plots = o.files.len() - names.len();
    let _ = write!(t, "wrote {}: {}", o.dir.display(), names.join(", "));
    if plots > 0 {
        let _ = write!(t, ", plots/ ({plots} SVG)");
    }
    t.push('\n');
    if o.shard.is_some() {
        let _ = writeln!(
            t,
            "combine the shards with `schuler merge DIR... --out DIR`"
        );
    }
    t
}

/// `schuler batch`: runs, prints the closing lines unless quiet; every run failing is an
/// error (after the files are written).
pub fn main(a: &BatchArgs) -> Result<()> {
    install_logger();
    let o = batch(a)?;
    if !a.quiet {
        print!("{}", closing_lines(&o));
    }
    let r = &o.results;
    if r.ok() == 0
        && let Some(w) = r.rows.values().next()
    {
        bail!(
            "every run failed (see {}); the first: {}",
            o.dir
                .join(if o.shard.is_some() {
                    PARTIAL
                } else {
                    "runs.csv"
                })
                .display(),
            w.message
        );
    }
    Ok(())
}

/// `schuler merge`.
pub fn merge_main(a: &MergeArgs) -> Result<()> {
    let o = merge(&a.parts, &a.out)?;
    if !a.quiet {
        print!("{}", closing_lines(&o));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_are_splitmix64_and_non_negative() {
        // Vigna's splitmix64.c from state 0 gives e220a8397b1dcdaf first.
        assert_eq!(splitmix64(0), 0xe220_a839_7b1d_cdaf);
        assert_eq!(run_seed(0, 0), (0xe220_a839_7b1d_cdafu64 >> 33) as i32);
        let seeds: Vec<i32> = (0..1000).map(|i| run_seed(1, i)).collect();
        assert!(seeds.iter().all(|s| *s >= 0));
        let mut d = seeds.clone();
        d.sort();
        d.dedup();
        assert_eq!(d.len(), seeds.len());
        assert_ne!(run_seed(1, 0), run_seed(2, 0));
    }

    #[test]
    fn shards_parse_or_say_why_not() {
        assert_eq!(parse_shard("0/4").unwrap(), (0, 4));
        assert_eq!(parse_shard("3/4").unwrap(), (3, 4));
        for (bad, want) in [
            ("5/4", "K must be in 0..4"),
            ("4/4", "K must be in 0..4"),
            ("a/b", "not of the form K/M"),
            ("1", "not of the form K/M"),
            ("-1/4", "not of the form K/M"),
            ("0/0", "M must be at least 1"),
        ] {
            let e = parse_shard(bad).unwrap_err().to_string();
            assert!(e.contains(want), "{bad}: {e}");
        }
    }

    #[test]
    fn quantiles_interpolate_like_numpy() {
        let x = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(quantile(&x, 0.5), 2.5);
        assert_eq!(quantile(&x, 0.0), 1.0);
        assert_eq!(quantile(&x, 1.0), 4.0);
        assert!((quantile(&x, 0.95) - 3.85).abs() < 1e-12);
        assert!(quantile(&[], 0.5).is_nan());
    }

    fn record(run: u64, ok: bool) -> RunRecord {
        RunRecord {
            row: RunRow {
                run,
                seed: run_seed(1, run),
                ok,
                end_time: 10.0,
                final_north: 0.1 * run as f64,
                final_east: -1.0 / 3.0,
                final_down: f64::NAN,
                final_horizontal: 1e-7,
                max_horizontal: 2.0,
                message: if ok {
                    String::new()
                } else {
                    "bad, \"x\"".into()
                },
            },
            errors: if ok {
                vec![[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]; 2]
            } else {
                vec![]
            },
            track: (ok && run < TRACKS).then(|| Track {
                run,
                truth: vec![[0.9, 0.1]; 2],
                ins: vec![[0.9 + 1e-9, 0.1]; 2],
            }),
        }
    }

    #[test]
    fn journal_records_round_trip_bit_for_bit_and_a_torn_tail_is_dropped() {
        let dir = tempfile::tempdir().unwrap();
        let setup = Setup {
            scenario: "s".into(),
            description: None,
            grade: "navigation".into(),
            seed: 1,
            runs: 3,
            step: 0.01,
            stop_time: 10.0,
            output_interval: 10.0,
            algorithm: "gauss-seidel".into(),
            system: "0".into(),
            has_sigma: true,
            times: vec![0.0, 10.0],
        };
        let header = JournalHeader {
            setup: setup.clone(),
            shard: [0, 1],
        };
        let mut w = JournalWriter::create(dir.path(), &header).unwrap();
        let recs = [record(0, true), record(1, false), record(7, true)];
        for r in &recs {
            w.append(r).unwrap();
        }
        drop(w);
        let j = read_journal(dir.path()).unwrap().unwrap();
        assert_eq!(j.header, header);
        assert_eq!(j.records.len(), 3);
        for (a, b) in j.records.iter().zip(&recs) {
            assert_eq!(encode(a), encode(b));
        }
        let path = dir.path().join(JOURNAL);
        let full = std::fs::metadata(&path).unwrap().len();
        assert_eq!(j.valid_len, full);
        let f = std::fs::OpenOptions::new().write(true).open(&path).unwrap();
        f.set_len(full - 5).unwrap();
        let j = read_journal(dir.path()).unwrap().unwrap();
        assert_eq!(j.records.len(), 2);
        // A partial result keeps NaN and every bit of the numbers.
        let mut r = Results::new(setup);
        for x in recs {
            r.add(x);
        }
        let text = serde_json::to_string(&r.rows.values().cloned().collect::<Vec<_>>()).unwrap();
        let back: Vec<RunRow> = serde_json::from_str(&text).unwrap();
        assert_eq!(
            runs_csv(&r),
            runs_csv(&Results {
                rows: back.into_iter().map(|w| (w.run, w)).collect(),
                ..r.clone()
            })
        );
        let at = serde_json::to_string(&r.at).unwrap();
        assert_eq!(serde_json::from_str::<Vec<AtTime>>(&at).unwrap(), r.at);
    }
}
