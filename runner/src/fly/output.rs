//! What `fly` writes into `trajectory.csv` and what it says about it before and after: the
//! columns (`--output-variables`, [`Trajectory`]), the file's size estimated before the first
//! step ([`estimate_bytes`]; above [`MAX_UNASKED_BYTES`] refused unless `--force`), and the
//! step checked against the rates flown ([`StepCheck`]).
//!
//! Knows the prepared [`Flight`], the engine's values and the flight contract's names; not the
//! command line.

use anyhow::{Result, bail};
use cosim::fmu::did_you_mean;
use cosim::{Outputs, Value, VarType};

use crate::contract::{STEP_ROTATION_LIMIT, TRUTH_BODY_RATE};
use crate::csv;
use crate::results::flight::ERROR_COLUMNS;
use crate::run;
use crate::scenario::Flight;

/// The largest `trajectory.csv` written without `--force`: 1 GiB.
pub const MAX_UNASKED_BYTES: u64 = 1 << 30;

/// Above this (100 MiB) `fly` says how large the file will be before it starts.
pub const NOTE_BYTES: u64 = 100 << 20;

/// A trajectory column after `time`: one of the recorded outputs, or an error column.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Pick {
    Output(usize),
    Error(usize),
}

/// The columns of `trajectory.csv` after `time`: every recorded output then the error
/// columns (the default), or those `--output-variables` names, in its order.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    picks: Option<Vec<Pick>>,
    /// The column names after `time`.
    pub names: Vec<String>,
}

impl Trajectory {
    /// [`Trajectory::choose`] over the columns `flight` records, before a master is made.
    pub fn of(flight: &Flight, wanted: &[String]) -> Result<Trajectory> {
        let recorded: Vec<String> = flight
            .system
            .record
            .iter()
            .flatten()
            .map(|r| r.to_string())
            .collect();
        Trajectory::choose(&recorded, wanted)
    }

    /// Over the recorded columns (`instance.variable`, the master's order); `wanted` names
    /// some of them or of the error columns (`err.north` …), each checked, with suggestions.
    pub fn choose(recorded: &[String], wanted: &[String]) -> Result<Trajectory> {
        let all = || {
            recorded
                .iter()
                .cloned()
                .chain(ERROR_COLUMNS.iter().map(|c| c.to_string()))
        };
        if wanted.is_empty() {
            return Ok(Trajectory {
                picks: None,
                names: all().collect(),
            });
        }
        let mut picks = Vec::new();
        for w in wanted.iter().map(|w| w.trim()) {
            let pick = match recorded.iter().position(|c| c == w) {
                Some(i) => Pick::Output(i),
                None => match ERROR_COLUMNS.iter().position(|c| *c == w) {
                    Some(k) => Pick::Error(k),
                    None => {
                        let names: Vec<String> = all().collect();
                        let hint = did_you_mean(w, names.iter().map(String::as_str));
                        bail!(
                            "--output-variables {w}: not a column of trajectory.csv ({hint}the \
                             columns are every output of the flight's FMUs as INSTANCE.NAME, \
                             and {}; `schuler info FMU` lists the outputs)",
                            ERROR_COLUMNS.join(", ")
                        );
                    }
                },
            };
            if picks.contains(&pick) {
                bail!("--output-variables {w}: given twice");
            }
            picks.push(pick);
        }
        let names = wanted.iter().map(|w| w.trim().to_owned()).collect();
        Ok(Trajectory {
            picks: Some(picks),
            names,
        })
    }

    /// One row without its line break: the time, the columns, from the outputs and errors.
    pub fn row(&self, line: &mut String, t: f64, outputs: &Outputs, err: &[f64; 4]) {
        let Some(picks) = &self.picks else {
            run::csv_row(line, t, outputs);
            for e in err {
                line.push(',');
                csv::push_number(line, *e);
            }
            return;
        };
        line.clear();
        csv::push_number(line, t);
        for p in picks {
            line.push(',');
            match *p {
                Pick::Output(i) => csv::push_value(line, &outputs.values()[i]),
                Pick::Error(k) => csv::push_number(line, err[k]),
            }
        }
    }
}

/// The estimated size of `trajectory.csv`, bytes: its header and one row per output time, a
/// row its time and each column at a typical width with its separator (a Real 17 bytes: the
/// mean over the default flight's 82 columns, zeros and the 17-digit shortest round-trip
/// numbers together, is 16.2; an Integer 6, a Boolean 5, a String 16).
pub fn estimate_bytes(flight: &Flight, t: &Trajectory) -> Result<(u64, u64)> {
    let rows = flight.options.grid()?.outputs() as u64;
    let width = |name: &str| -> u64 {
        let ty = cosim::VarRef::parse(name)
            .ok()
            .and_then(|r| flight.system.variable(&r).ok())
            .map(|(_, v)| v.kind.var_type());
        match ty {
            Some(VarType::Integer) => 6,
            Some(VarType::Boolean) => 5,
            Some(VarType::String) => 16,
            _ => 17,
        }
    };
    let header: u64 = 5 + t.names.iter().map(|n| n.len() as u64 + 1).sum::<u64>();
    let row: u64 = 10 + t.names.iter().map(|n| width(n)).sum::<u64>();
    Ok((header + rows * row, rows))
}

/// A size in decimal units, three digits: 6.76 GB, 210 MB, 12.0 kB.
pub fn bytes_text(b: u64) -> String {
    let units = ["B", "kB", "MB", "GB", "TB", "PB"];
    let mut x = b as f64;
    let mut u = 0;
    while x >= 1000.0 && u + 1 < units.len() {
        x /= 1000.0;
        u += 1;
    }
    match u {
        0 => format!("{b} B"),
        _ if x >= 100.0 => format!("{x:.0} {}", units[u]),
        _ if x >= 10.0 => format!("{x:.1} {}", units[u]),
        _ => format!("{x:.2} {}", units[u]),
    }
}

/// The estimate checked before the first step: a refusal above [`MAX_UNASKED_BYTES`] unless
/// `force`; above [`NOTE_BYTES`] a note to print.
pub fn check_size(flight: &Flight, t: &Trajectory, force: bool) -> Result<Option<String>> {
    let (bytes, rows) = estimate_bytes(flight, t)?;
    let what = format!(
        "trajectory.csv will be about {} ({rows} rows of {} columns, one every {} s)",
        bytes_text(bytes),
        t.names.len() + 1,
        flight
            .options
            .output_interval
            .unwrap_or(flight.options.step)
    );
    if bytes > MAX_UNASKED_BYTES && !force {
        bail!(
            "{what}, over the 1 GiB ({}) that fly writes unasked: give a longer \
             --output-interval, fewer columns with --output-variables, or --force to write it \
             anyway",
            bytes_text(MAX_UNASKED_BYTES)
        );
    }
    Ok((bytes > NOTE_BYTES).then_some(what))
}

/// The largest body rate seen over the rows (the truth's [`TRUTH_BODY_RATE`]), against the
/// step: the INS integrates the rotation of one step, ω·h rad, with a series (coning and
/// sculling, [`schuler_nav::strapdown`]) whose error grows as its cube; above
/// [`STEP_ROTATION_LIMIT`] that error is a visible part of the result.
#[derive(Debug, Clone, Default)]
pub struct StepCheck {
    at: Option<[usize; 3]>,
    max_rate: f64,
}

impl StepCheck {
    pub fn new(columns: &[String]) -> StepCheck {
        let at = |n: &str| columns.iter().position(|c| c == n);
        let at = (|| {
            Some([
                at(TRUTH_BODY_RATE[0])?,
                at(TRUTH_BODY_RATE[1])?,
                at(TRUTH_BODY_RATE[2])?,
            ])
        })();
        StepCheck { at, max_rate: 0.0 }
    }

    /// One row's values.
    pub fn add(&mut self, values: &[Value]) {
        if let Some(at) = self.at {
            let w = at.map(|i| values[i].as_f64());
            let rate = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
            if rate > self.max_rate {
                self.max_rate = rate;
            }
        }
    }

    /// The warning, when the step turns the body by more than the limit.
    pub fn warning(&self, step: f64) -> Option<String> {
        let alpha = self.max_rate * step;
        (alpha > STEP_ROTATION_LIMIT).then(|| {
            format!(
                "the step of {} s turns the body by up to {} rad per step (body rate up to {} \
                 rad/s on the rows), above {STEP_ROTATION_LIMIT} rad: the INS's integration of \
                 each step is then a visible part of the error (docs/flying.md); a step of at \
                 most {} s keeps it below",
                csv::number(step),
                csv::number((alpha * 1000.0).round() / 1000.0),
                csv::number((self.max_rate * 1000.0).round() / 1000.0),
                two_digits_down(STEP_ROTATION_LIMIT / self.max_rate)
            )
        })
    }
}

/// `x` > 0 rounded down to two significant digits, as text: 0.0318… → "0.031".
fn two_digits_down(x: f64) -> String {
    let e = x.log10().floor() as i32 - 1;
    let p = 10f64.powi(e);
    let decimals = (-e).max(0) as usize;
    format!("{:.decimals$}", (x / p).floor() * p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_step_limit_reads_in_two_digits() {
        assert_eq!(two_digits_down(0.1 / std::f64::consts::PI), "0.031");
        assert_eq!(two_digits_down(2.57), "2.5");
        assert_eq!(two_digits_down(1700.0), "1700");
    }

    #[test]
    fn sizes_read_in_three_digits() {
        assert_eq!(bytes_text(999), "999 B");
        assert_eq!(bytes_text(6_760_000_000), "6.76 GB");
        assert_eq!(bytes_text(210_400_000), "210 MB");
        assert_eq!(bytes_text(12_040), "12.0 kB");
    }

    #[test]
    fn columns_are_chosen_by_name_and_checked() {
        let rec = ["truth.lat".to_owned(), "ins.lat".to_owned()];
        let t = Trajectory::choose(&rec, &[]).unwrap();
        assert_eq!(t.names.len(), 2 + ERROR_COLUMNS.len());
        let t = Trajectory::choose(&rec, &["err.north".into(), "ins.lat".into()]).unwrap();
        assert_eq!(t.picks, Some(vec![Pick::Error(0), Pick::Output(1)]));
        let e = Trajectory::choose(&rec, &["ins.lta".into()])
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("--output-variables ins.lta: not a column"),
            "{e}"
        );
        assert!(e.contains("did you mean ins.lat"), "{e}");
        let e = Trajectory::choose(&rec, &["ins.lat".into(), "ins.lat".into()]).unwrap_err();
        assert_eq!(e.to_string(), "--output-variables ins.lat: given twice");
    }
}
