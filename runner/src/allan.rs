//! `schuler allan`: the Allan deviation of the IMU's measured output over a long stationary
//! record, and the IEEE Std 952 lines fitted to it.
//!
//! The record: the truth FMU's `custom` mission standing still (no velocity, at the start
//! position: London, on the ellipsoid, unless `--set truth.lat0=…` says otherwise) feeds the
//! INS FMU, and every step the INS's measured angular rate and specific force (`w_meas_*`,
//! `f_meas_*`, the IMU's output over the step) less the truth's (`w_*`, `f_*`: for a
//! stationary IMU the earth rate and the reaction to gravity, constant) is kept. What remains
//! is the IMU's error: its turn-on bias (which the Allan variance does not see) and its
//! noise processes. The curves, the fits ([`schuler_nav::allan`]) and the figure
//! ([`crate::report::allan`]) are written to one folder:
//!
//! - `allan.csv`: per cluster time `tau` (s), `m` (samples a cluster), `clusters` (whole ones
//!   in the record), the Allan deviation of `gyro_x` … `gyro_z` (rad/s) and `accel_x` …
//!   `accel_z` (m/s²);
//! - `summary.json`: the setup, and N, B, K of each axis in datasheet and SI units, fitted or
//!   the bound the curve sets;
//! - `plots/allan.svg`: the curves and the fitted lines, log-log.
//!
//! Written aside and moved in together, `summary.json` last, under the folder's lock
//! ([`crate::files`]), as `fly` writes. Knows the engine, the scenario types and the results;
//! not the command line.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use cosim::{Master, Value, VarRef};
use schuler_nav::allan::{Reading, allan_variance, fit::fit};

use crate::console::Progress;
use crate::csv;
use crate::files::OutputLock;
use crate::report::allan::{PLOT_FILE, duration_words, figure, rate_words};
use crate::report::page::human;
use crate::results::allan::{Analysis, Axis, Sensor};
use crate::scenario::builtin::shipped_fmus;
use crate::scenario::{Flight, FlyScenario, ParamSpec, ParamValue, Set};

/// The defaults: a 6-h record at 100 Hz, ten cluster times a decade.
pub const DEFAULT_DURATION: f64 = 21_600.0;
pub const DEFAULT_STEP: f64 = 0.01;
pub const DEFAULT_PER_DECADE: usize = 10;
pub const DEFAULT_GRADE: &str = "navigation";
/// The shortest record: enough for a curve and a fit of its short end.
pub const MIN_SAMPLES: usize = 1000;
/// The longest: six channels of 8 bytes a sample, plus the sums of one, about 1.1 GB.
pub const MAX_SAMPLES: usize = 20_000_000;
/// The truth's longest mission, s.
const MAX_DURATION: f64 = 1e7;

/// What to record and how to analyse it.
#[derive(Debug, Clone, PartialEq)]
pub struct Setup {
    pub imu: String,
    pub seed: i64,
    /// The record's length and the sample interval (the communication step), s.
    pub duration: f64,
    pub step: f64,
    /// Cluster times a decade.
    pub per_decade: usize,
    /// `FMU.NAME=VALUE`, after everything else (the custom grade's parameters, the site).
    pub sets: Vec<Set>,
    /// Searched first for the shipped FMUs (`--fmu-dir`).
    pub fmu_dir: Option<PathBuf>,
}

impl Default for Setup {
    fn default() -> Setup {
        Setup {
            imu: DEFAULT_GRADE.to_owned(),
            seed: 1,
            duration: DEFAULT_DURATION,
            step: DEFAULT_STEP,
            per_decade: DEFAULT_PER_DECADE,
            sets: Vec::new(),
            fmu_dir: None,
        }
    }
}

impl Setup {
    /// The number of samples, or why the numbers do not make a record.
    pub fn samples(&self) -> Result<usize> {
        let (t, h) = (self.duration, self.step);
        if !(t > 0.0 && t <= MAX_DURATION) {
            bail!(
                "--duration {t} s: must be > 0 and at most {MAX_DURATION} s (the truth's longest mission)"
            );
        }
        if !(h > 0.0 && h.is_finite()) {
            bail!("--step {h} s: must be > 0");
        }
        let n = (t / h).round();
        if (n * h - t).abs() > 1e-9 * t {
            bail!("--duration {t} s is not a whole number of steps of {h} s");
        }
        if n < MIN_SAMPLES as f64 {
            bail!(
                "--duration {t} s at --step {h} s gives {n} samples; the Allan deviation needs at \
                 least {MIN_SAMPLES} (a longer --duration or a shorter --step)"
            );
        }
        if n > MAX_SAMPLES as f64 {
            bail!(
                "--duration {t} s at --step {h} s gives {n} samples; at most {MAX_SAMPLES} are \
                 kept in memory (about 1.1 GB; a longer --step or a shorter --duration)"
            );
        }
        if !(1..=100).contains(&self.per_decade) {
            bail!(
                "--per-decade {}: must be 1 … 100 cluster times a decade",
                self.per_decade
            );
        }
        Ok(n as usize)
    }

    /// The stationary scenario: the truth's `custom` mission with no velocity, on the
    /// ellipsoid, for the record's length; the INS without its error prediction (which the
    /// IMU's output does not depend on).
    pub fn scenario(&self) -> FlyScenario {
        let p = |instance: &str, var: &str, value: ParamValue| ParamSpec {
            instance: instance.into(),
            var: var.into(),
            value,
            at: None,
        };
        FlyScenario {
            name: format!("allan-{}", self.imu),
            description: Some(format!(
                "the {} IMU standing still for {}",
                self.imu,
                duration_words(self.duration)
            )),
            file: None,
            fmus: shipped_fmus(),
            connections: None,
            wiring: Default::default(),
            parameters: vec![
                p("truth", "mission", ParamValue::Str("custom".into())),
                p("truth", "v_north0", ParamValue::Float(0.0)),
                p("truth", "v_east0", ParamValue::Float(0.0)),
                p("truth", "v_down0", ParamValue::Float(0.0)),
                p("truth", "alt0", ParamValue::Float(0.0)),
                p("truth", "duration", ParamValue::Float(self.duration)),
                p("ins", "predict_errors", ParamValue::Bool(false)),
            ],
            imu: Some((self.imu.clone(), None)),
            seed: Some((self.seed, None)),
            step: Some((self.step, None)),
            stop_time: None,
            output_interval: Some((self.step, None)),
            algorithm: None,
            aiding: None,
            sets: self.sets.clone(),
            fmu_dir: self.fmu_dir.clone(),
        }
    }
}

/// The stationary record: measured minus true, gyro x, y, z (rad/s) then accelerometer x, y,
/// z (m/s²), one sample a step.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub step: f64,
    pub channels: [Vec<f64>; 6],
    /// The truth's start latitude, longitude (rad) and height (m).
    pub site: [f64; 3],
}

/// A parameter of the truth as it will be set, or its start value.
fn truth_parameter(flight: &Flight, var: &str) -> f64 {
    let r = VarRef::new("truth", var);
    flight
        .system
        .setting(&r)
        .cloned()
        .or_else(|| flight.system.fmu("truth").ok()?.start(var))
        .map_or(f64::NAN, |v| v.as_f64())
}

/// Flies the prepared stationary flight, keeping the six differences at every step (the
/// output at the start, before any step, is no measurement and is left out).
pub fn record(flight: &mut Flight, progress: bool) -> Result<Record> {
    let pairs: Vec<(&str, &str)> = Sensor::BOTH.iter().flat_map(|s| s.outputs()).collect();
    let names: Vec<VarRef> = pairs
        .iter()
        .flat_map(|(m, t)| [m, t])
        .map(|n| VarRef::parse(n).expect("instance.variable"))
        .collect();
    flight.system.record = Some(names);
    flight.options.output_interval = None;
    let mut master = Master::new(&flight.system, flight.options.clone())?;
    let steps = master.grid().steps();
    let (start, stop) = (flight.options.start_time, flight.options.stop_time);
    let mut channels: [Vec<f64>; 6] = std::array::from_fn(|_| Vec::with_capacity(steps));
    let mut bar = Progress::new(progress);
    let mut first = true;
    master
        .run(|t, o| {
            if std::mem::take(&mut first) {
                return Ok(());
            }
            let v = o.values();
            for (k, c) in channels.iter_mut().enumerate() {
                let (Value::Real(measured), Value::Real(truth)) = (&v[2 * k], &v[2 * k + 1]) else {
                    return Err("the IMU outputs are not Reals".into());
                };
                c.push(measured - truth);
            }
            bar.time(t, start, stop);
            Ok(())
        })
        .context("the stationary record stopped")?;
    bar.finish();
    if channels[0].len() != steps {
        bail!(
            "the record has {} samples of the {steps} steps",
            channels[0].len()
        );
    }
    Ok(Record {
        step: flight.options.step,
        channels,
        site: ["lat0", "lon0", "alt0"].map(|v| truth_parameter(flight, v)),
    })
}

/// The curve and the fits of each channel.
pub fn analyse(record: &Record, per_decade: usize) -> [Axis; 6] {
    std::array::from_fn(|k| {
        let points = allan_variance(&record.channels[k], record.step, per_decade);
        let fits = fit(&points);
        Axis { points, fits }
    })
}

/// `allan.csv`: a row per cluster time, the deviations in SI units.
pub fn csv_text(a: &Analysis) -> String {
    let mut s = String::from("tau,m,clusters,gyro_x,gyro_y,gyro_z,accel_x,accel_y,accel_z\n");
    for (i, p) in a.axes[0].points.iter().enumerate() {
        csv::push_number(&mut s, p.tau);
        let _ = write!(s, ",{},{}", p.m, p.clusters);
        for axis in &a.axes {
            s.push(',');
            csv::push_number(&mut s, axis.points[i].adev());
        }
        s.push('\n');
    }
    s
}

/// What `allan` wrote.
#[derive(Debug, Clone)]
pub struct Written {
    pub analysis: Analysis,
    pub dir: PathBuf,
}

/// The default output folder: `out/allan-<grade>-seed<N>`, so records of other seeds (other
/// turn-on errors and noise) never replace each other, as with `fly`.
pub fn default_dir(setup: &Setup) -> PathBuf {
    PathBuf::from("out").join(format!("allan-{}-seed{}", setup.imu, setup.seed))
}

/// Records, analyses and writes into `dir`. Bad numbers are refused before any FMU is opened;
/// a record that stops (an FMU's error) writes nothing.
pub fn allan(setup: &Setup, dir: &Path, progress: bool) -> Result<Written> {
    setup.samples()?;
    let mut flight = Flight::prepare(&setup.scenario())?;
    let grade = flight.grade.clone();
    let seed = flight.seed;
    let existed = dir.exists();
    let lock = OutputLock::take(dir)?;
    let began = Instant::now();
    let result = record(&mut flight, progress).and_then(|r| {
        let axes = analyse(&r, setup.per_decade);
        let analysis = Analysis {
            grade,
            seed,
            step: r.step,
            duration: setup.duration,
            samples: r.channels[0].len(),
            site: r.site,
            axes,
            wall_time: began.elapsed().as_secs_f64(),
        };
        let mut staging = lock.staging()?;
        staging.write("allan.csv", csv_text(&analysis))?;
        staging.write(&format!("plots/{PLOT_FILE}"), figure(&analysis).svg())?;
        let json = serde_json::to_string_pretty(&analysis.to_json()).expect("plain JSON") + "\n";
        staging.write("summary.json", json)?;
        let stale = ["allan.csv", "summary.json"]
            .map(String::from)
            .into_iter()
            .chain([format!("plots/{PLOT_FILE}")])
            .collect::<Vec<_>>();
        staging.commit(&stale, "summary.json")?;
        Ok(analysis)
    });
    match result {
        Ok(analysis) => Ok(Written {
            analysis,
            dir: dir.to_path_buf(),
        }),
        Err(e) => {
            if !existed {
                // Nothing of this run is left: no folder it made either.
                let _ = std::fs::remove_file(dir.join(crate::files::LOCK));
                let _ = std::fs::remove_dir(dir);
            }
            Err(e)
        }
    }
}

/// A reading for people: the value in its datasheet unit, `≤` before a bound.
fn reading_words(r: &Reading, per_si: f64) -> String {
    match r {
        Reading::Fitted { value, .. } => human(value * per_si),
        Reading::Bound { value, .. } => format!("≤ {}", human(value * per_si)),
    }
}

/// What `allan` prints when it is done: the setup, N, B, K per axis, the files.
pub fn closing_lines(w: &Written) -> String {
    let a = &w.analysis;
    let mut t = String::new();
    let _ = writeln!(
        t,
        "allan: {} IMU, seed {}, {} standing still at {} ({} samples), {} s wall",
        a.grade,
        a.seed,
        duration_words(a.duration),
        rate_words(a.step),
        a.samples,
        human(a.wall_time)
    );
    let (lat, lon) = (a.site[0].to_degrees(), a.site[1].to_degrees());
    let _ = writeln!(
        t,
        "measured minus true output (ins.w_meas_*/f_meas_* - truth.w_*/f_*) at {:.4}° {}, \
         {:.4}° {}, {} m",
        lat.abs(),
        if lat >= 0.0 { "N" } else { "S" },
        lon.abs(),
        if lon >= 0.0 { "E" } else { "W" },
        human(a.site[2])
    );
    let mut bounds = false;
    for s in Sensor::BOTH {
        let [n, b, k] = s.coefficient_units();
        let [hn, hb, hk] = [("N", n), ("B", b), ("K", k)].map(|(c, u)| format!("{c} ({})", u.name));
        let _ = writeln!(t, "{:<6} {hn:<18} {hb:<18} {hk}", s.name());
        for (axis, name) in a.sensor(s).iter().zip(["x", "y", "z"]) {
            let Some(f) = &axis.fits else {
                let why = if axis.points.iter().all(|p| p.avar == 0.0) {
                    "(measured equals true: no noise to fit)"
                } else {
                    "(the record is too short for a fit)"
                };
                let _ = writeln!(t, "  {name}    {why}");
                continue;
            };
            bounds |= !(f.n.is_fitted() && f.b.is_fitted() && f.k.is_fitted());
            let _ = writeln!(
                t,
                "  {name}    {:<18} {:<18} {}",
                reading_words(&f.n, n.per_si),
                reading_words(&f.b, b.per_si),
                reading_words(&f.k, k.per_si)
            );
        }
    }
    if bounds {
        let _ = writeln!(
            t,
            "≤: the curve does not show the process (no slope −½ line for N, no minimum inside \
             it for B, no slope +½ line for K); the bound it sets"
        );
    }
    let _ = writeln!(
        t,
        "wrote {}: allan.csv ({} cluster times), summary.json, plots/{PLOT_FILE}",
        w.dir.display(),
        a.axes[0].points.len()
    );
    t
}
