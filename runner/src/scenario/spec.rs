//! The scenario as written, before any FMU is opened: [`FlyScenario`] and its parts, the
//! command-line [`Overrides`] (a `--set` parsed once, into a [`Set`]), the defaults, and where
//! something was written ([`Location`]).
//!
//! Both readers (the TOML one, [`crate::scenario::toml`], and the SSP one, [`crate::ssp`])
//! build these types; this module knows neither of them, nor any file format, nor the FMUs:
//! only the names of the flight contract ([`crate::contract`]) its shortcuts set.

use std::path::PathBuf;

use anyhow::{Result, anyhow, bail};

use crate::contract::{IMU_GRADE, INS, SEED};
use cosim::{Algorithm, Kind, Value, VarRef, VarType};

pub const DEFAULT_STEP: f64 = 0.01;
pub const DEFAULT_OUTPUT_INTERVAL: f64 = 1.0;
pub const DEFAULT_STOP_TIME: f64 = 3600.0;

/// Where something was written: `file:line:column`.
#[derive(Debug, Clone, PartialEq)]
pub struct Location {
    pub file: PathBuf,
    pub line: usize,
    pub column: usize,
}

impl std::fmt::Display for Location {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "{}:{}:{}", self.file.display(), self.line, self.column)
    }
}

impl Location {
    /// The place of byte `offset` of `text`, the contents of `file`.
    pub fn at(file: &std::path::Path, text: &str, offset: usize) -> Location {
        let (line, column) = line_column(text, offset);
        Location {
            file: file.to_path_buf(),
            line,
            column,
        }
    }
}

/// 1-based line and column (in characters) of a byte offset.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

/// An error at a place of the file, or without a place (built-in scenarios, command line).
pub fn located(at: &Option<Location>, message: impl std::fmt::Display) -> anyhow::Error {
    match at {
        Some(l) => anyhow!("{l}: {message}"),
        None => anyhow!("{message}"),
    }
}

/// Where an FMU comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum FmuSource {
    /// One Schuler ships (`truth`, `ins`): the exported FMU, made fresh when needed.
    Shipped(String),
    File(PathBuf),
    /// An entry of an SSP archive (`resources/x.fmu`), see [`crate::ssp`].
    Archive {
        archive: PathBuf,
        entry: String,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct ConnectionSpec {
    /// `A.x`, or `A` for by-name connections.
    pub from: String,
    pub to: String,
    pub kind: Kind,
    /// By-name connections: output `x` to `x` + suffix.
    pub suffix: String,
    pub at: Option<Location>,
}

/// What a scenario's connections do to the default wiring
/// ([`crate::scenario::builtin::default_connections`]): add to it (the default; a default
/// connection to an input or parameter the scenario already feeds is left out), or replace it,
/// only when the scenario says so (`wiring = "replace"`; an SSP, which holds its whole wiring).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Wiring {
    #[default]
    Add,
    Replace,
}

impl Wiring {
    /// The names a scenario file writes.
    pub const NAMES: [&'static str; 2] = ["add", "replace"];

    pub fn parse(name: &str) -> Option<Wiring> {
        match name {
            "add" => Some(Wiring::Add),
            "replace" => Some(Wiring::Replace),
            _ => None,
        }
    }
}

/// A parameter value as written.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamValue {
    Integer(i64),
    Float(f64),
    Bool(bool),
    Str(String),
}

impl ParamValue {
    /// The value as the variable's type holds it, or why it does not fit ("not a string"):
    /// an integer is also a Real (exactly, as TOML's `3` for `3.0`), and a Real variable
    /// takes no text.
    pub fn to_value(&self, ty: VarType) -> Result<Value, String> {
        match (ty, self) {
            (VarType::Real, ParamValue::Float(x)) => Ok(Value::Real(*x)),
            (VarType::Real, ParamValue::Integer(i)) => Ok(Value::Real(*i as f64)),
            (VarType::Integer, ParamValue::Integer(i)) => i32::try_from(*i)
                .map(Value::Integer)
                .map_err(|_| format!("and {i} is outside its range {}..={}", i32::MIN, i32::MAX)),
            (VarType::Boolean, ParamValue::Bool(b)) => Ok(Value::Boolean(*b)),
            (VarType::String, ParamValue::Str(s)) => Ok(Value::String(s.clone())),
            _ => Err(format!("not {}", self.type_name())),
        }
    }

    pub(crate) fn type_name(&self) -> &'static str {
        match self {
            ParamValue::Integer(_) => "an integer",
            ParamValue::Float(_) => "a float",
            ParamValue::Bool(_) => "a boolean",
            ParamValue::Str(_) => "a string",
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct ParamSpec {
    pub instance: String,
    pub var: String,
    pub value: ParamValue,
    pub at: Option<Location>,
}

/// A scenario as written (built in or from a file), before the FMUs are opened.
#[derive(Debug, Clone, PartialEq)]
pub struct FlyScenario {
    pub name: String,
    pub description: Option<String>,
    /// The scenario file, when there is one.
    pub file: Option<PathBuf>,
    pub fmus: Vec<(String, FmuSource, Option<Location>)>,
    /// `None`: the default truth → INS set.
    pub connections: Option<Vec<ConnectionSpec>>,
    /// Whether the connections add to the default wiring or replace it ([`Wiring`]).
    pub wiring: Wiring,
    pub parameters: Vec<ParamSpec>,
    pub imu: Option<(String, Option<Location>)>,
    pub seed: Option<(i64, Option<Location>)>,
    pub step: Option<(f64, Option<Location>)>,
    pub stop_time: Option<(f64, Option<Location>)>,
    pub output_interval: Option<(f64, Option<Location>)>,
    pub algorithm: Option<Algorithm>,
    /// `aiding`: `none` (default) or `gnss` (truth → gnss → ins, [`crate::scenario::builtin`]).
    pub aiding: Option<(String, Option<Location>)>,
    /// `--set FMU.NAME=VALUE`, typed by the variable's type, applied after everything else.
    pub sets: Vec<Set>,
    /// `--fmu-dir`: the first place the shipped FMUs are looked for ([`crate::places`]).
    pub fmu_dir: Option<PathBuf>,
}

/// `--set FMU.NAME=VALUE`, parsed once where it is given: the variable and the text of its
/// value, set by the variable's type ([`cosim::System::set_text`]) when the flight is
/// prepared.
#[derive(Debug, Clone, PartialEq)]
pub struct Set {
    /// `FMU.NAME`.
    pub target: VarRef,
    /// `VALUE`, trimmed.
    pub text: String,
    /// The whole argument as given, for the messages (`--set x=1: ...`).
    pub given: String,
}

impl std::str::FromStr for Set {
    type Err = anyhow::Error;

    fn from_str(s: &str) -> Result<Set> {
        let (target, text) = s
            .split_once('=')
            .ok_or_else(|| anyhow!("--set {s}: expected FMU.NAME=VALUE"))?;
        let target = VarRef::parse(target.trim()).map_err(|e| anyhow!("--set {s}: {e}"))?;
        Ok(Set {
            target,
            text: text.trim().to_owned(),
            given: s.to_owned(),
        })
    }
}

impl Set {
    /// Each of `sets` parsed, the first refusal the error.
    pub fn parse_all(sets: &[impl AsRef<str>]) -> Result<Vec<Set>> {
        sets.iter().map(|s| s.as_ref().parse()).collect()
    }
}

/// What the command line sets over the scenario.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Overrides {
    pub imu: Option<String>,
    pub seed: Option<i64>,
    pub step: Option<f64>,
    pub stop_time: Option<f64>,
    pub output_interval: Option<f64>,
    pub algorithm: Option<Algorithm>,
    pub aiding: Option<String>,
    pub sets: Vec<Set>,
    pub fmu_dir: Option<PathBuf>,
}

impl FlyScenario {
    /// A parameter given twice, directly and through a shortcut, is refused.
    pub(crate) fn check_duplicates(&self) -> Result<()> {
        for (i, p) in self.parameters.iter().enumerate() {
            if let Some(q) = self.parameters[..i]
                .iter()
                .find(|q| q.instance == p.instance && q.var == p.var)
            {
                let (first, second) = match (&q.at, &p.at) {
                    (Some(a), Some(b)) if (a.line, a.column) > (b.line, b.column) => (p, q),
                    _ => (q, p),
                };
                bail!(located(
                    &second.at,
                    format!(
                        "{}.{} is given twice (also at line {})",
                        first.instance,
                        first.var,
                        first.at.as_ref().map_or(0, |l| l.line)
                    )
                ));
            }
        }
        for (short, var, given) in [
            ("imu", IMU_GRADE, self.imu.as_ref().map(|x| &x.1)),
            ("seed", SEED, self.seed.as_ref().map(|x| &x.1)),
        ] {
            if let Some(at) = given
                && self
                    .parameters
                    .iter()
                    .any(|p| p.instance == INS && p.var == var)
            {
                bail!(located(
                    at,
                    format!("give {short} or [ins] {var}, not both")
                ));
            }
        }
        Ok(())
    }

    /// The command line over the file.
    pub fn apply(&mut self, o: &Overrides) {
        if let Some(g) = &o.imu {
            self.parameters
                .retain(|p| !(p.instance == INS && p.var == IMU_GRADE));
            self.imu = Some((g.clone(), None));
        }
        if let Some(s) = o.seed {
            self.parameters
                .retain(|p| !(p.instance == INS && p.var == SEED));
            self.seed = Some((s, None));
        }
        if let Some(h) = o.step {
            self.step = Some((h, None));
        }
        if let Some(t) = o.stop_time {
            self.stop_time = Some((t, None));
        }
        if let Some(dt) = o.output_interval {
            self.output_interval = Some((dt, None));
        }
        if let Some(a) = o.algorithm {
            self.algorithm = Some(a);
        }
        if let Some(a) = &o.aiding {
            self.aiding = Some((a.clone(), None));
        }
        self.sets.extend(o.sets.iter().cloned());
        if let Some(d) = &o.fmu_dir {
            self.fmu_dir = Some(d.clone());
        }
    }

    /// Whether the scenario flies with GNSS aiding.
    pub fn gnss_aided(&self) -> bool {
        matches!(&self.aiding, Some((a, _)) if a == "gnss")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_become_lines_and_columns() {
        let text = "a = 1\nbé = 2\nc";
        assert_eq!(line_column(text, 0), (1, 1));
        assert_eq!(line_column(text, 6), (2, 1));
        assert_eq!(line_column(text, 10), (2, 4));
        assert_eq!(line_column(text, 100), (3, 2));
    }

    #[test]
    fn a_set_is_parsed_once_into_its_variable_and_text() {
        let s: Set = " gnss.rate = 5 Hz ".parse().unwrap();
        assert_eq!(s.target, VarRef::new("gnss", "rate"));
        assert_eq!(
            (s.text.as_str(), s.given.as_str()),
            ("5 Hz", " gnss.rate = 5 Hz ")
        );
        let v: Set = "ins.x=a=b".parse().unwrap();
        assert_eq!(v.text, "a=b");
        let e = "gnss.rate".parse::<Set>().unwrap_err().to_string();
        assert_eq!(e, "--set gnss.rate: expected FMU.NAME=VALUE");
        let e = "rate=5".parse::<Set>().unwrap_err().to_string();
        assert!(e.starts_with("--set rate=5: "), "{e}");
    }
}
