//! `schuler run`: a system described as text (its `--fmu`, `--connect`, `--set` arguments),
//! and a run written as CSV (also `fly`'s rows). Knows the engine and [`crate::csv`]; not
//! scenarios or flights.

use std::collections::HashSet;
use std::io::Write;
use std::path::PathBuf;

use anyhow::{Context, Result, anyhow, bail};

use crate::csv;
use cosim::fmu::start_of;
use cosim::model_description::{Causality, ScalarVariable, Variability};
use cosim::{Fmu, Kind, Master, Outputs, RunSummary, System, Value};

/// The text form of a [`System`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scenario {
    /// `NAME=PATH`.
    pub fmus: Vec<String>,
    /// `A.x=B.u`; or `A=B`: every output of A to the input of the same name of B, except the
    /// inputs connected explicitly; or `A.*=B.*SUFFIX`: every output x to the input x + SUFFIX.
    pub connections: Vec<String>,
    /// `A.x=B.p`: B's parameter p set from A's x once A is initialized; `A=B` and
    /// `A.*=B.*SUFFIX` by name, as for `connections`.
    pub parameter_connections: Vec<String>,
    /// `A.v=VALUE`, set before initialization.
    pub settings: Vec<String>,
}

/// A connection by name: `A=B` (every output x of A to x of B) or `A.*=B.*SUFFIX` (to x +
/// SUFFIX, e.g. `truth.*=ins.*0`: lat to lat0 ...); `None` for one variable to one.
fn by_name_pattern<'s>(from: &'s str, to: &'s str) -> Option<(&'s str, &'s str, &'s str)> {
    if !from.contains('.') && !to.contains('.') {
        return Some((from, to, ""));
    }
    let a = from.strip_suffix(".*")?;
    let (b, suffix) = to.split_once(".*")?;
    Some((a, b, suffix))
}

/// `LEFT=RIGHT`, both non-empty, split at the first `=`.
fn split<'s>(flag: &str, s: &'s str, form: &str) -> Result<(&'s str, &'s str)> {
    match s.split_once('=') {
        Some((l, r)) if !l.trim().is_empty() && !r.trim().is_empty() => Ok((l.trim(), r.trim())),
        _ => bail!("{flag} \"{s}\" is not of the form {form}"),
    }
}

impl Scenario {
    /// Opens the FMUs and records the wiring; names are resolved by [`Master::new`].
    pub fn system(&self) -> Result<System> {
        let mut system = System::new();
        for arg in &self.fmus {
            let (name, path) = split("--fmu", arg, "NAME=PATH")?;
            let fmu = Fmu::open(&PathBuf::from(path)).with_context(|| format!("FMU \"{name}\""))?;
            system.add_fmu(name, fmu)?;
        }
        let mut by_name = Vec::new();
        for arg in &self.connections {
            let (from, to) = split("--connect", arg, "A.x=B.u, A=B or A.*=B.*SUFFIX")?;
            match by_name_pattern(from, to) {
                Some((a, b, suffix)) => by_name.push((arg, a, b, suffix, Kind::Input)),
                None => system
                    .connect(from, to)
                    .with_context(|| format!("--connect {arg}"))?,
            }
        }
        for arg in &self.parameter_connections {
            let (from, to) = split("--param-connect", arg, "A.x=B.p, A=B or A.*=B.*SUFFIX")?;
            match by_name_pattern(from, to) {
                Some((a, b, suffix)) => by_name.push((arg, a, b, suffix, Kind::Parameter)),
                None => system
                    .connect_parameter(from, to)
                    .with_context(|| format!("--param-connect {arg}"))?,
            }
        }
        // By name after the one-by-one connections, which keep the variables they took.
        for (arg, from, to, suffix, kind) in by_name {
            let flag = match kind {
                Kind::Input => "--connect",
                Kind::Parameter => "--param-connect",
            };
            system
                .connect_by_name(from, to, kind, suffix)
                .with_context(|| format!("{flag} {arg}"))?;
        }
        for arg in &self.settings {
            let (target, value) = split("--set", arg, "NAME.var=VALUE")?;
            system
                .set_text(target, value)
                .with_context(|| format!("--set {arg}"))?;
        }
        if system.fmus.is_empty() {
            bail!("no FMU given (--fmu NAME=PATH)");
        }
        Ok(system)
    }
}

/// The warnings of `schuler run` about what a system leaves at its FMUs' defaults that was
/// most likely meant to be wired: inputs neither connected nor set (they keep their start
/// values for the whole run), and initial-state parameters — a parameter `x0` of one FMU
/// where another FMU has an output `x`, the naming by which the INS starts from the truth —
/// neither connected nor set. One line per FMU and kind.
pub fn unwired(system: &System) -> Vec<String> {
    let wired: HashSet<(&str, &str)> = system
        .connections
        .iter()
        .map(|c| (c.to.fmu.as_str(), c.to.var.as_str()))
        .chain(
            system
                .parameters
                .iter()
                .map(|(r, _)| (r.fmu.as_str(), r.var.as_str())),
        )
        .collect();
    let start = |v: &ScalarVariable| match start_of(v) {
        Some(Value::String(t)) => format!("{t:?}"),
        Some(x) => x.to_string(),
        None => "none".into(),
    };
    let mut lines = Vec::new();
    for (name, fmu) in &system.fmus {
        let free = |v: &&ScalarVariable| !wired.contains(&(name.as_str(), v.name.as_str()));
        let vars = &fmu.description().model_variables;
        let inputs: Vec<&ScalarVariable> = vars
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .filter(free)
            .collect();
        if !inputs.is_empty() {
            let zero = inputs.iter().all(|v| {
                matches!(
                    start_of(v),
                    Some(Value::Real(0.0) | Value::Integer(0) | Value::Boolean(false))
                )
            });
            let listed: Vec<String> = inputs
                .iter()
                .map(|v| match zero {
                    true => v.name.clone(),
                    false => format!("{} = {}", v.name, start(v)),
                })
                .collect();
            let (n, many) = (inputs.len(), inputs.len() > 1);
            lines.push(format!(
                "{name}: {n} input{} neither connected nor set, at {} start value{} for the whole \
                 run{}: {} (--connect or --set them)",
                if many { "s" } else { "" },
                if many { "their" } else { "its" },
                if many { "s" } else { "" },
                if zero { " (0)" } else { "" },
                listed.join(", ")
            ));
        }
        // Only from an FMU that feeds this one already: its initial state is meant to be
        // that FMU's.
        let feeds = |other: &str| {
            system
                .connections
                .iter()
                .any(|c| c.from.fmu == other && c.to.fmu == *name)
        };
        for (other, source) in system.fmus.iter().filter(|(n, _)| n != name && feeds(n)) {
            let outputs: HashSet<&str> = source.outputs().map(|v| v.name.as_str()).collect();
            let initial: Vec<&ScalarVariable> = vars
                .iter()
                .filter(|v| {
                    v.causality == Causality::Parameter
                        && v.variability != Variability::Constant
                        && v.name
                            .strip_suffix('0')
                            .is_some_and(|x| outputs.contains(x))
                })
                .filter(free)
                .collect();
            if initial.is_empty() {
                continue;
            }
            let defaults: Vec<String> = initial
                .iter()
                .map(|v| format!("{} = {}", v.name, start(v)))
                .collect();
            lines.push(format!(
                "{name} starts from its defaults {}, not from {other}'s initial {}: \
                 --param-connect '{other}.*={name}.*0' connects them",
                defaults.join(", "),
                initial
                    .iter()
                    .map(|v| &v.name[..v.name.len() - 1])
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
    }
    lines
}

/// One CSV row, without its line break: the time, then every value.
pub fn csv_row(line: &mut String, t: f64, outputs: &Outputs) {
    line.clear();
    csv::push_number(line, t);
    for v in outputs.values() {
        line.push(',');
        csv::push_value(line, v);
    }
}

/// `schuler simulate`'s system: one FMU alone is a one-FMU [`System`] (its instance named by
/// its modelIdentifier); `start_values` are `NAME=VALUE`, parsed by the variable's type;
/// `record` names the variables to write (default: every output), each checked here. Returns
/// the system and the CSV's column names (the variables without the instance).
pub fn simulation(
    fmu: Fmu,
    start_values: &[String],
    record: Option<&[String]>,
) -> Result<(System, Vec<String>)> {
    let instance = fmu.description().co_simulation.model_identifier.clone();
    let record: Option<Vec<&str>> = record.map(|r| r.iter().map(|n| n.trim()).collect());
    for name in record.iter().flatten() {
        fmu.variable(name)
            .with_context(|| format!("--output-variables {name}"))?;
    }
    let mut system = System::single(&instance, fmu)?;
    system.record = record.map(|names| {
        names
            .iter()
            .map(|n| cosim::VarRef::new(&instance, *n))
            .collect()
    });
    for arg in start_values {
        let (name, value) = split("--start-value", arg, "NAME=VALUE")?;
        system
            .set_text(&format!("{instance}.{name}"), value)
            .with_context(|| format!("--start-value {arg}"))?;
    }
    let names = match &system.record {
        Some(r) => r.iter().map(|v| v.var.clone()).collect(),
        None => system.fmus[0]
            .1
            .outputs()
            .map(|v| v.name.clone())
            .collect::<Vec<_>>(),
    };
    Ok((system, names))
}

/// Runs `schuler simulate`'s master and writes its rows as CSV under `names`, row by row.
pub fn simulate_to_csv(
    master: &mut Master,
    names: &[String],
    out: &mut dyn Write,
) -> Result<RunSummary> {
    write_csv(master, names, out)
}

/// Runs the master and writes `time` and every recorded variable as CSV, row by row as they
/// are computed: a run that fails keeps the rows before the failure.
pub fn run_to_csv(master: &mut Master, out: &mut dyn Write) -> Result<RunSummary> {
    let names = master.columns().to_vec();
    write_csv(master, &names, out)
}

fn write_csv(master: &mut Master, names: &[String], out: &mut dyn Write) -> Result<RunSummary> {
    let header: Vec<String> = std::iter::once("time".to_owned())
        .chain(names.iter().map(|c| csv::field(c)))
        .collect();
    let write_error = |e: std::io::Error| anyhow!("cannot write the results: {e}");
    writeln!(out, "{}", header.join(",")).map_err(write_error)?;
    let mut line = String::new();
    let result = master.run(|t, outputs| {
        csv_row(&mut line, t, outputs);
        line.push('\n');
        Ok(out.write_all(line.as_bytes()).map_err(write_error)?)
    });
    let flushed = out.flush().map_err(write_error);
    let summary = result?;
    flushed?;
    Ok(summary)
}
