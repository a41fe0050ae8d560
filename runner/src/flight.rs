//! What `schuler fly` flies: a built-in scenario (`london-amsterdam`, `london-glasgow`, the
//! seed's two flights) or a scenario file, turned into a checked [`System`] and [`Options`].
//!
//! # Scenario files
//!
//! A TOML file; every key is optional. Relative paths are relative to the scenario file.
//!
//! ```toml
//! name = "holding"              # the default output folder is out/<name>; default: file stem
//! description = "One line for `schuler scenarios`"
//! mission = "missions/holding.toml"   # the truth's `mission`: london-amsterdam (default),
//!                               # london-glasgow, custom, or a mission file (fmu-truth docs)
//! imu = "tactical"              # the INS's imu_grade: ideal, seed, navigation (default),
//!                               # tactical, consumer, custom
//! seed = 7                      # the INS's seed (Integer; default 1)
//! step = 0.01                   # communication step, s (default 0.01)
//! stop_time = 3600              # s; default: the truth's DefaultExperiment stop (3600)
//! output_interval = 1           # s between rows, a multiple of step (default: 1 s, rounded
//!                               # up to a multiple of the step)
//! algorithm = "gauss-seidel"    # or "jacobi"
//!
//! [fmus]                        # instance = FMU; default: truth and ins, as below
//! truth = "truth"               # a name Schuler ships (truth, ins): its exported FMU in
//! ins = "ins"                   # target/fmu, exported when absent or stale; else a path:
//! # ins = "../build/my-ins.fmu" #  "./truth" for a file named truth
//!
//! [[connection]]                # default (when no [[connection]] is given): these three,
//! from = "truth.alt"            # output -> input, every step (the default connects only
//!                               # dtheta_*/dvel_* unless [ins] imu_input = "rates")
//! to = "ins.alt_ref"
//!
//! [[connection]]
//! from = "truth"                # instance -> instance: every output x to the input x,
//! to = "ins"                    # except inputs connected one by one (those come first)
//!
//! [[connection]]
//! from = "truth"
//! to = "ins"
//! kind = "parameter"            # "input" (default) or "parameter": set once, at
//! suffix = "0"                  # initialization; by name with a suffix: lat -> lat0 ...
//!
//! [truth]                       # parameter and start values of an instance, by variable
//! gravity_model = "wgs84"       # name; strings, numbers and booleans as the variable's type
//!
//! [ins]
//! covariance_interval = 5.0
//! baro_noise = 0.5
//! # some_file = { path = "data/x.txt" }   # a path, made relative to this file
//! ```
//!
//! A string value ending in `.toml` (a mission file) is a path too. `mission`, `imu` and
//! `seed` are shortcuts for `[truth] mission`, `[ins] imu_grade` and `[ins] seed`: give each
//! once. The command line's `--imu`, `--seed`, `--step`, `--stop-time`, `--output-interval` and
//! `--algorithm` override the file.
//!
//! `fly` needs instances named `truth` and `ins` (it compares them); further FMUs may be added,
//! their outputs are recorded too.
//!
//! A file ending in `.ssp` is read as an SSP 1.0 system instead ([`crate::ssp`]).
//!
//! Mistakes are reported before anything runs, as one line naming the file, line and column:
//! TOML syntax, unknown keys, unknown instances or variables, wrong value types, unknown IMU
//! grades, a step ≤ 0, missing FMU files.

use std::collections::HashMap;
use std::ops::Range;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use fmi::fmi2::schema::{Causality, ScalarVariableElement};
use toml::Value as Toml;

use crate::fmu::{Fmu, did_you_mean};
use crate::master::{Algorithm, Kind, Options, System, VarRef};
use crate::package;

/// The built-in scenarios: name and one line.
pub const BUILT_IN: &[(&str, &str)] = &[
    (
        "london-amsterdam",
        "seed flight 1: London -> Amsterdam, 10 km, V_N 26.78 m/s, V_E 94.69 m/s, 1 h (default)",
    ),
    (
        "london-glasgow",
        "seed flight 2: London -> Glasgow, 10 km, V_N 134.3 m/s, V_E -71.76 m/s, 1 h",
    ),
];

/// The INS's `imu_grade` values (fmu-ins `imu::GRADES`; a test checks them against the FMU).
pub const IMU_GRADES: &[&str] = &[
    "ideal",
    "seed",
    "navigation",
    "tactical",
    "consumer",
    "custom",
];

pub const DEFAULT_STEP: f64 = 0.01;
pub const DEFAULT_OUTPUT_INTERVAL: f64 = 1.0;
const DEFAULT_STOP_TIME: f64 = 3600.0;

const TOP_KEYS: &[&str] = &[
    "name",
    "description",
    "mission",
    "imu",
    "seed",
    "step",
    "stop_time",
    "output_interval",
    "algorithm",
    "fmus",
    "connection",
];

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
fn located(at: &Option<Location>, message: impl std::fmt::Display) -> anyhow::Error {
    match at {
        Some(l) => anyhow!("{l}: {message}"),
        None => anyhow!("{message}"),
    }
}

/// Key and value spans of every entry of a TOML document, by path (`a.b`, `connection[1].to`).
struct Spans {
    file: PathBuf,
    text: String,
    entries: HashMap<String, (Range<usize>, Range<usize>)>,
}

impl Spans {
    fn new(file: &Path, text: &str) -> Spans {
        let mut entries = HashMap::new();
        if let Ok(doc) = toml::de::DeTable::parse(text) {
            index_table("", doc.get_ref(), &mut entries);
        }
        Spans {
            file: file.to_path_buf(),
            text: text.to_owned(),
            entries,
        }
    }

    fn at(&self, offset: usize) -> Location {
        let (line, column) = line_column(&self.text, offset);
        Location {
            file: self.file.clone(),
            line,
            column,
        }
    }

    fn key(&self, path: &str) -> Option<Location> {
        self.entries.get(path).map(|(k, _)| self.at(k.start))
    }

    fn value(&self, path: &str) -> Option<Location> {
        self.entries.get(path).map(|(_, v)| self.at(v.start))
    }
}

fn index_table(
    prefix: &str,
    table: &toml::de::DeTable,
    out: &mut HashMap<String, (Range<usize>, Range<usize>)>,
) {
    for (k, v) in table.iter() {
        let path = if prefix.is_empty() {
            k.get_ref().to_string()
        } else {
            format!("{prefix}.{}", k.get_ref())
        };
        index_value(&path, v, out);
        out.insert(path, (k.span(), v.span()));
    }
}

fn index_value(
    path: &str,
    v: &toml::Spanned<toml::de::DeValue>,
    out: &mut HashMap<String, (Range<usize>, Range<usize>)>,
) {
    match v.get_ref() {
        toml::de::DeValue::Table(t) => index_table(path, t, out),
        toml::de::DeValue::Array(a) => {
            for (i, item) in a.iter().enumerate() {
                let p = format!("{path}[{i}]");
                index_value(&p, item, out);
                out.insert(p, (item.span(), item.span()));
            }
        }
        _ => {}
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

/// A parameter value as written.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamValue {
    Integer(i64),
    Float(f64),
    Bool(bool),
    Str(String),
}

impl ParamValue {
    fn text(&self) -> String {
        match self {
            ParamValue::Integer(i) => i.to_string(),
            ParamValue::Float(x) => format!("{x:?}"),
            ParamValue::Bool(b) => b.to_string(),
            ParamValue::Str(s) => s.clone(),
        }
    }

    fn type_name(&self) -> &'static str {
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
    pub parameters: Vec<ParamSpec>,
    pub imu: Option<(String, Option<Location>)>,
    pub seed: Option<(i64, Option<Location>)>,
    pub step: Option<(f64, Option<Location>)>,
    pub stop_time: Option<(f64, Option<Location>)>,
    pub output_interval: Option<(f64, Option<Location>)>,
    pub algorithm: Option<Algorithm>,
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
}

fn shipped_fmus() -> Vec<(String, FmuSource, Option<Location>)> {
    ["truth", "ins"]
        .iter()
        .map(|id| (id.to_string(), FmuSource::Shipped(id.to_string()), None))
        .collect()
}

/// The default wiring: the truth's altitude aids the INS, the IMU signals it reads feed it
/// (the increments, or with `imu_input = "rates"` every IMU signal by name), and the truth's
/// initial state (`lat` … `yaw`) starts it (`lat0` … `yaw0`).
pub fn default_connections(rates: bool) -> Vec<ConnectionSpec> {
    let c = |from: &str, to: &str, kind, suffix: &str| ConnectionSpec {
        from: from.into(),
        to: to.into(),
        kind,
        suffix: suffix.into(),
        at: None,
    };
    let mut v = vec![c("truth.alt", "ins.alt_ref", Kind::Input, "")];
    if rates {
        v.push(c("truth", "ins", Kind::Input, ""));
    } else {
        for axis in ["x", "y", "z"] {
            for signal in ["dtheta", "dvel"] {
                let name = format!("{signal}_{axis}");
                v.push(c(
                    &format!("truth.{name}"),
                    &format!("ins.{name}"),
                    Kind::Input,
                    "",
                ));
            }
        }
    }
    v.push(c("truth", "ins", Kind::Parameter, "0"));
    v
}

impl FlyScenario {
    pub fn built_in(name: &str) -> Option<FlyScenario> {
        let (name, description) = BUILT_IN.iter().find(|(n, _)| *n == name)?;
        Some(FlyScenario {
            name: name.to_string(),
            description: Some(description.to_string()),
            file: None,
            fmus: shipped_fmus(),
            connections: None,
            parameters: vec![ParamSpec {
                instance: "truth".into(),
                var: "mission".into(),
                value: ParamValue::Str(name.to_string()),
                at: None,
            }],
            imu: None,
            seed: None,
            step: None,
            stop_time: None,
            output_interval: None,
            algorithm: None,
        })
    }

    /// A built-in name, or the path of a scenario file.
    pub fn load(arg: &str) -> Result<FlyScenario> {
        if let Some(s) = FlyScenario::built_in(arg) {
            return Ok(s);
        }
        let path = Path::new(arg);
        if path.is_file() && path.extension().is_some_and(|x| x == "ssp") {
            return crate::ssp::load(path);
        }
        if path.is_file() {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("cannot read the scenario file {arg}"))?;
            return FlyScenario::parse(path, &text);
        }
        if arg.ends_with(".toml")
            || arg.ends_with(".ssp")
            || arg.contains(std::path::MAIN_SEPARATOR)
        {
            bail!("scenario file {arg} not found");
        }
        let names: Vec<&str> = BUILT_IN.iter().map(|(n, _)| *n).collect();
        let hint = did_you_mean(arg, names.iter().copied());
        bail!(
            "unknown scenario \"{arg}\" ({hint}built in: {}; or the path of a scenario file)",
            names.join(", ")
        )
    }

    /// Reads a scenario file's text; `file` names it in errors and anchors relative paths.
    pub fn parse(file: &Path, text: &str) -> Result<FlyScenario> {
        let table: toml::Table = toml::from_str(text).map_err(|e| {
            let message = e.message().replace('\n', " ");
            match e.span() {
                Some(span) => {
                    let (line, column) = line_column(text, span.start);
                    anyhow!("{}:{line}:{column}: {message}", file.display())
                }
                None => anyhow!("{}: {message}", file.display()),
            }
        })?;
        let spans = Spans::new(file, text);
        let dir = file.parent().unwrap_or(Path::new("")).to_path_buf();
        let relative = |p: &str| -> PathBuf {
            let p = Path::new(p);
            if p.is_absolute() {
                p.to_path_buf()
            } else {
                dir.join(p)
            }
        };
        let wrong_type = |path: &str, want: &str, got: &Toml| {
            located(
                &spans.value(path),
                format!("{path} must be {want}, not {}", toml_type(got)),
            )
        };
        let string = |key: &str| -> Result<Option<(String, Option<Location>)>> {
            match table.get(key) {
                None => Ok(None),
                Some(Toml::String(s)) => Ok(Some((s.clone(), spans.value(key)))),
                Some(v) => Err(wrong_type(key, "a string", v)),
            }
        };
        let number = |key: &str| -> Result<Option<(f64, Option<Location>)>> {
            match table.get(key) {
                None => Ok(None),
                Some(Toml::Float(x)) => Ok(Some((*x, spans.value(key)))),
                Some(Toml::Integer(i)) => Ok(Some((*i as f64, spans.value(key)))),
                Some(v) => Err(wrong_type(key, "a number", v)),
            }
        };

        let stem = file
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scenario".into());
        let name = string("name")?.map_or(stem, |(n, _)| n);
        if name.is_empty() || name.contains(['/', '\\']) || name.starts_with('.') {
            bail!(located(
                &spans.value("name"),
                format!("name \"{name}\" must be usable as a folder name")
            ));
        }
        let description = string("description")?.map(|(d, _)| d);

        let mut fmus = Vec::new();
        match table.get("fmus") {
            None => fmus = shipped_fmus(),
            Some(Toml::Table(t)) => {
                for (instance, v) in t {
                    let path = format!("fmus.{instance}");
                    let Toml::String(s) = v else {
                        return Err(wrong_type(&path, "a string (an FMU file)", v));
                    };
                    let source = if package::FMUS.contains(&s.as_str()) {
                        FmuSource::Shipped(s.clone())
                    } else {
                        FmuSource::File(relative(s))
                    };
                    fmus.push((instance.clone(), source, spans.key(&path)));
                }
                // In the order written (the table is sorted by name).
                fmus.sort_by_key(|(_, _, at)| at.as_ref().map(|l| (l.line, l.column)));
            }
            Some(v) => return Err(wrong_type("fmus", "a table", v)),
        }

        let connections = match table.get("connection") {
            None => None,
            Some(Toml::Array(items)) => {
                let mut list = Vec::new();
                for (i, item) in items.iter().enumerate() {
                    let path = format!("connection[{i}]");
                    let Toml::Table(c) = item else {
                        return Err(wrong_type(&path, "a table ([[connection]])", item));
                    };
                    let at = spans.value(&path);
                    for key in c.keys() {
                        if !["from", "to", "kind", "suffix"].contains(&key.as_str()) {
                            bail!(located(
                                &spans.key(&format!("{path}.{key}")),
                                format!(
                                    "unknown key \"{key}\" in [[connection]] (valid: from, to, \
                                     kind, suffix)"
                                )
                            ));
                        }
                    }
                    let field = |key: &str| -> Result<Option<String>> {
                        match c.get(key) {
                            None => Ok(None),
                            Some(Toml::String(s)) => Ok(Some(s.clone())),
                            Some(v) => Err(wrong_type(&format!("{path}.{key}"), "a string", v)),
                        }
                    };
                    let need = |key: &str| -> Result<String> {
                        field(key)?
                            .ok_or_else(|| located(&at, format!("[[connection]] needs \"{key}\"")))
                    };
                    let (from, to) = (need("from")?, need("to")?);
                    let kind = match field("kind")?.as_deref() {
                        None | Some("input") => Kind::Input,
                        Some("parameter") => Kind::Parameter,
                        Some(k) => bail!(located(
                            &spans.value(&format!("{path}.kind")),
                            format!("unknown connection kind \"{k}\" (valid: input, parameter)")
                        )),
                    };
                    let suffix = field("suffix")?.unwrap_or_default();
                    let by_name = !from.contains('.') && !to.contains('.');
                    if !by_name && !suffix.is_empty() {
                        bail!(located(
                            &spans.value(&format!("{path}.suffix")),
                            "a suffix is for instance-to-instance connections only"
                        ));
                    }
                    if !by_name && (!from.contains('.') || !to.contains('.')) {
                        bail!(located(
                            &at,
                            format!(
                                "connection {from} -> {to}: connect INSTANCE.VARIABLE to \
                                 INSTANCE.VARIABLE, or INSTANCE to INSTANCE"
                            )
                        ));
                    }
                    list.push(ConnectionSpec {
                        from,
                        to,
                        kind,
                        suffix,
                        at,
                    });
                }
                Some(list)
            }
            Some(v) => return Err(wrong_type("connection", "an array of tables", v)),
        };

        let mut parameters = Vec::new();
        for (key, v) in &table {
            if TOP_KEYS.contains(&key.as_str()) {
                continue;
            }
            let Toml::Table(t) = v else {
                let hint = did_you_mean(key, TOP_KEYS.iter().copied());
                bail!(located(
                    &spans.key(key),
                    format!(
                        "unknown key \"{key}\" ({hint}valid: {}, or a [table] of an FMU \
                         instance's parameters)",
                        TOP_KEYS.join(", ")
                    )
                ));
            };
            if !fmus.iter().any(|(n, _, _)| n == key) {
                let names: Vec<&str> = fmus.iter().map(|(n, _, _)| n.as_str()).collect();
                let hint = did_you_mean(key, names.iter().copied());
                bail!(located(
                    &spans.key(key),
                    format!(
                        "[{key}]: no FMU instance \"{key}\" ({hint}instances: {})",
                        names.join(", ")
                    )
                ));
            }
            for (var, value) in t {
                let path = format!("{key}.{var}");
                let at = spans.value(&path);
                let value = match value {
                    Toml::Integer(i) => ParamValue::Integer(*i),
                    Toml::Float(x) => ParamValue::Float(*x),
                    Toml::Boolean(b) => ParamValue::Bool(*b),
                    Toml::String(s) if s.ends_with(".toml") => {
                        ParamValue::Str(existing(&relative(s), &path, &at)?)
                    }
                    Toml::String(s) => ParamValue::Str(s.clone()),
                    Toml::Table(p)
                        if p.len() == 1 && matches!(p.get("path"), Some(Toml::String(_))) =>
                    {
                        let Some(Toml::String(s)) = p.get("path") else {
                            unreachable!()
                        };
                        ParamValue::Str(relative(s).to_string_lossy().into_owned())
                    }
                    other => {
                        return Err(wrong_type(
                            &path,
                            "a string, number, boolean or { path = \"...\" }",
                            other,
                        ));
                    }
                };
                parameters.push(ParamSpec {
                    instance: key.clone(),
                    var: var.clone(),
                    value,
                    at: at.clone(),
                });
            }
        }
        parameters.sort_by_key(|p| p.at.as_ref().map(|l| (l.line, l.column)));
        if let Some((mission, at)) = string("mission")? {
            let value = if mission.ends_with(".toml") {
                existing(&relative(&mission), "mission", &at)?
            } else {
                mission
            };
            parameters.push(ParamSpec {
                instance: "truth".into(),
                var: "mission".into(),
                value: ParamValue::Str(value),
                at,
            });
        }

        let seed = match table.get("seed") {
            None => None,
            Some(Toml::Integer(i)) => Some((*i, spans.value("seed"))),
            Some(v) => return Err(wrong_type("seed", "an integer", v)),
        };
        let algorithm = match string("algorithm")? {
            None => None,
            Some((a, at)) => Some(a.parse::<Algorithm>().map_err(|e| located(&at, e))?),
        };
        let scenario = FlyScenario {
            name,
            description,
            file: Some(file.to_path_buf()),
            fmus,
            connections,
            parameters,
            imu: string("imu")?,
            seed,
            step: number("step")?,
            stop_time: number("stop_time")?,
            output_interval: number("output_interval")?,
            algorithm,
        };
        scenario.check_duplicates()?;
        Ok(scenario)
    }

    /// A parameter given twice, directly and through a shortcut, is refused.
    fn check_duplicates(&self) -> Result<()> {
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
            ("imu", "imu_grade", self.imu.as_ref().map(|x| &x.1)),
            ("seed", "seed", self.seed.as_ref().map(|x| &x.1)),
        ] {
            if let Some(at) = given
                && self
                    .parameters
                    .iter()
                    .any(|p| p.instance == "ins" && p.var == var)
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
                .retain(|p| !(p.instance == "ins" && p.var == "imu_grade"));
            self.imu = Some((g.clone(), None));
        }
        if let Some(s) = o.seed {
            self.parameters
                .retain(|p| !(p.instance == "ins" && p.var == "seed"));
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
    }
}

/// A file a value names, which must be there.
fn existing(file: &Path, what: &str, at: &Option<Location>) -> Result<String> {
    if file.is_file() {
        Ok(file.to_string_lossy().into_owned())
    } else {
        Err(located(at, format!("{what}: no file {}", file.display())))
    }
}

fn toml_type(v: &Toml) -> &'static str {
    match v {
        Toml::String(_) => "a string",
        Toml::Integer(_) => "an integer",
        Toml::Float(_) => "a float",
        Toml::Boolean(_) => "a boolean",
        Toml::Datetime(_) => "a date",
        Toml::Array(_) => "an array",
        Toml::Table(_) => "a table",
    }
}

/// A scenario with its FMUs open and its system checked, ready to fly.
pub struct Flight {
    pub name: String,
    pub description: Option<String>,
    pub system: System,
    pub options: Options,
    /// The INS's IMU grade and seed as they will be set (given, or the FMU's start values).
    pub grade: String,
    pub seed: i64,
}

/// The folder of the exported FMUs: `target/fmu` of the build that made this executable
/// (where `schuler export` writes by default), or `target/fmu` under the current folder.
pub fn default_fmu_dir() -> PathBuf {
    if let Ok(exe) = std::env::current_exe()
        && let Some(target) = exe.parent().and_then(Path::parent)
        && target.join("CACHEDIR.TAG").is_file()
    {
        return target.join("fmu");
    }
    PathBuf::from("target/fmu")
}

/// True when the FMU holds exactly this library as its binary.
fn holds_library(fmu: &Path, id: &str, library: &Path) -> bool {
    let check = || -> Result<bool> {
        let lib_len = std::fs::metadata(library)?.len();
        let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu)?)?;
        let name = format!(
            "binaries/{}/{id}{}",
            package::platform_folder()?,
            std::env::consts::DLL_SUFFIX
        );
        let mut entry = zip.by_name(&name)?;
        if entry.size() != lib_len {
            return Ok(false);
        }
        let mut packed = Vec::with_capacity(lib_len as usize);
        std::io::Read::read_to_end(&mut entry, &mut packed)?;
        Ok(packed == std::fs::read(library)?)
    };
    check().unwrap_or(false)
}

/// The exported FMU of a shipped identifier in `dir`, exported first when it is absent or
/// does not hold the library built next to this executable (older, or another profile's).
/// The export goes to a private folder and is moved into place, so that concurrent runs never
/// see half a file.
pub fn shipped_fmu(id: &str, dir: &Path) -> Result<PathBuf> {
    let path = dir.join(format!("{id}.fmu"));
    let library = match package::find_library(id) {
        Ok(l) => l,
        Err(_) if path.is_file() => return Ok(path),
        Err(e) => return Err(e),
    };
    if path.is_file() && holds_library(&path, id, &library) {
        return Ok(path);
    }
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let tmp = tempfile::Builder::new()
        .prefix(".export-")
        .tempdir_in(dir)
        .with_context(|| format!("cannot write in {}", dir.display()))?;
    let made = package::export(id, tmp.path())?
        .ok_or_else(|| anyhow!("{} exports no FMU", library.display()))?;
    std::fs::rename(&made, &path)
        .with_context(|| format!("cannot move {} into place", path.display()))?;
    Ok(path)
}

/// The `start` attribute of a variable, from the model description text (the `fmi` schema does
/// not keep String starts).
pub fn start_value(fmu: &Fmu, var: &str) -> Option<String> {
    let tag = format!("<ScalarVariable name=\"{var}\"");
    let at = fmu.xml.find(&tag)?;
    let rest = &fmu.xml[at..];
    let element = &rest[..rest.find("</ScalarVariable>").unwrap_or(rest.len())];
    let start = element.find(" start=\"")? + " start=\"".len();
    let end = element[start..].find('"')? + start;
    Some(
        element[start..end]
            .replace("&quot;", "\"")
            .replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&apos;", "'")
            .replace("&amp;", "&"),
    )
}

fn check_positive(what: &str, (x, at): &(f64, Option<Location>)) -> Result<f64> {
    if *x > 0.0 && x.is_finite() {
        Ok(*x)
    } else {
        Err(located(at, format!("{what} must be > 0, got {x}")))
    }
}

/// Checks that `instance.var` exists, with suggestions, for a located error.
fn check_variable(system: &System, r: &str, at: &Option<Location>, what: &str) -> Result<()> {
    let v = VarRef::parse(r).map_err(|e| located(at, format!("{what}: {e}")))?;
    let fmu = system
        .fmu(&v.fmu)
        .map_err(|e| located(at, format!("{what}: {e}")))?;
    fmu.variable(&v.var)
        .map_err(|e| located(at, format!("{what}: {v}: {e}")))?;
    Ok(())
}

impl FlyScenario {
    /// Opens the FMUs (exporting the shipped ones when needed), wires and sets them, and
    /// checks what can be checked before running: variables, types, the IMU grade, the grid.
    pub fn prepare(&self) -> Result<Flight> {
        // The numbers first: they need no FMU.
        let step = match &self.step {
            Some(s) => check_positive("step", s)?,
            None => DEFAULT_STEP,
        };
        if let Some(t) = &self.stop_time {
            check_positive("stop_time", t)?;
        }
        let output_interval = match &self.output_interval {
            Some(dt) => check_positive("output_interval", dt)?,
            // The first multiple of the step at or after one second.
            None => ((DEFAULT_OUTPUT_INTERVAL / step) - 1e-9).ceil().max(1.0) * step,
        };
        if let Some((g, at)) = &self.imu {
            check_grade(g, at)?;
        }
        if let Some((s, at)) = &self.seed
            && i32::try_from(*s).is_err()
        {
            bail!(located(
                at,
                format!("seed {s} is outside the Integer range of the INS")
            ));
        }

        let mut system = System::new();
        let mut shipped_dir = None;
        for (instance, source, at) in &self.fmus {
            let path = match source {
                FmuSource::Shipped(id) => {
                    let dir = shipped_dir.get_or_insert_with(default_fmu_dir);
                    shipped_fmu(id, dir)
                        .map_err(|e| located(at, format!("FMU {instance}: {e:#}")))?
                }
                FmuSource::File(p) => {
                    if !p.is_file() {
                        bail!(located(
                            at,
                            format!("FMU {instance}: file {} not found", p.display())
                        ));
                    }
                    p.clone()
                }
                FmuSource::Archive { archive, entry } => {
                    let fmu = crate::ssp::open_fmu(archive, entry)
                        .map_err(|e| located(at, format!("FMU {instance}: {e:#}")))?;
                    system
                        .add_fmu(instance.clone(), fmu)
                        .map_err(|e| located(at, e))?;
                    continue;
                }
            };
            let fmu =
                Fmu::open(&path).map_err(|e| located(at, format!("FMU {instance}: {e:#}")))?;
            system
                .add_fmu(instance.clone(), fmu)
                .map_err(|e| located(at, e))?;
        }
        for needed in ["truth", "ins"] {
            if system.fmu(needed).is_err() {
                let names: Vec<&str> = system.fmus.iter().map(|(n, _)| n.as_str()).collect();
                bail!(
                    "{}fly needs FMU instances named truth and ins; this scenario has {}",
                    self.file
                        .as_ref()
                        .map_or(String::new(), |f| format!("{}: ", f.display())),
                    names.join(", ")
                );
            }
        }

        // Connections: one by one first, then by name (which skips the inputs already taken).
        let rates = self.parameters.iter().any(|p| {
            p.instance == "ins"
                && p.var == "imu_input"
                && matches!(&p.value, ParamValue::Str(v) if v == "rates")
        });
        let connections = self
            .connections
            .clone()
            .unwrap_or_else(|| default_connections(rates));
        let (single, by_name): (Vec<_>, Vec<_>) = connections
            .iter()
            .partition(|c| c.from.contains('.') || c.to.contains('.'));
        for c in single {
            let what = format!("connection {} -> {}", c.from, c.to);
            check_variable(&system, &c.from, &c.at, &what)?;
            check_variable(&system, &c.to, &c.at, &what)?;
            match c.kind {
                Kind::Input => system.connect(&c.from, &c.to),
                Kind::Parameter => system.connect_parameter(&c.from, &c.to),
            }
            .map_err(|e| located(&c.at, format!("{what}: {e}")))?;
        }
        for c in by_name {
            system
                .connect_by_name(&c.from, &c.to, c.kind, &c.suffix)
                .map_err(|e| located(&c.at, format!("connection {} -> {}: {e}", c.from, c.to)))?;
        }

        // Parameters, then the shortcuts.
        let mut parameters = self.parameters.clone();
        if let Some((g, at)) = &self.imu {
            parameters.push(ParamSpec {
                instance: "ins".into(),
                var: "imu_grade".into(),
                value: ParamValue::Str(g.clone()),
                at: at.clone(),
            });
        }
        if let Some((s, at)) = &self.seed {
            parameters.push(ParamSpec {
                instance: "ins".into(),
                var: "seed".into(),
                value: ParamValue::Integer(*s),
                at: at.clone(),
            });
        }
        for p in &parameters {
            let target = format!("{}.{}", p.instance, p.var);
            let fmu = system.fmu(&p.instance).map_err(|e| {
                located(
                    &p.at,
                    format!(
                        "[{}]: {}",
                        p.instance,
                        e.to_string().replace("FMU instance", "instance")
                    ),
                )
            })?;
            let v = fmu
                .variable(&p.var)
                .map_err(|e| located(&p.at, format!("{target}: {e}")))?;
            let fits = matches!(
                (&v.elem, &p.value),
                (
                    ScalarVariableElement::Real(_),
                    ParamValue::Float(_) | ParamValue::Integer(_)
                ) | (
                    ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration,
                    ParamValue::Integer(_)
                ) | (ScalarVariableElement::Boolean(_), ParamValue::Bool(_))
                    | (ScalarVariableElement::String, ParamValue::Str(_))
            );
            if !fits {
                bail!(located(
                    &p.at,
                    format!(
                        "{target} is {}, not {}",
                        crate::fmu::type_name(v),
                        p.value.type_name()
                    )
                ));
            }
            if matches!(v.causality, Causality::Output | Causality::Independent) {
                bail!(located(
                    &p.at,
                    format!("{target} cannot be set (causality {})", v.causality)
                ));
            }
            if target == "ins.imu_grade"
                && let ParamValue::Str(g) = &p.value
            {
                check_grade(g, &p.at)?;
            }
            system
                .set(&target, &p.value.text())
                .map_err(|e| located(&p.at, e))?;
        }

        // What the INS will run with, for the summary.
        let given = |var: &str| {
            parameters
                .iter()
                .rev()
                .find(|p| p.instance == "ins" && p.var == var)
                .map(|p| p.value.clone())
        };
        let ins = system.fmu("ins")?;
        let grade = match given("imu_grade") {
            Some(ParamValue::Str(g)) => g,
            _ => start_value(ins, "imu_grade").unwrap_or_else(|| "navigation".into()),
        };
        let seed = match given("seed") {
            Some(ParamValue::Integer(s)) => s,
            _ => start_value(ins, "seed")
                .and_then(|s| s.parse().ok())
                .unwrap_or(1),
        };

        let stop_time = match &self.stop_time {
            Some((t, _)) => *t,
            None => system
                .fmu("truth")?
                .description()
                .default_experiment
                .as_ref()
                .and_then(|e| e.stop_time)
                .unwrap_or(DEFAULT_STOP_TIME),
        };
        // Record the truth, then the INS, then any other FMU: every output.
        let mut order: Vec<&str> = vec!["truth", "ins"];
        order.extend(
            system
                .fmus
                .iter()
                .map(|(n, _)| n.as_str())
                .filter(|n| *n != "truth" && *n != "ins"),
        );
        let record: Vec<VarRef> = order
            .iter()
            .flat_map(|n| {
                let fmu = system.fmu(n).expect("listed");
                fmu.outputs()
                    .into_iter()
                    .map(|v| VarRef::new(*n, &v.name))
                    .collect::<Vec<_>>()
            })
            .collect();
        system.record = Some(record);
        let options = Options {
            start_time: 0.0,
            stop_time,
            step,
            algorithm: self.algorithm.unwrap_or_default(),
            output_interval: Some(output_interval),
            logging: false,
        };
        Ok(Flight {
            name: self.name.clone(),
            description: self.description.clone(),
            system,
            options,
            grade,
            seed,
        })
    }
}

fn check_grade(g: &str, at: &Option<Location>) -> Result<()> {
    if IMU_GRADES.contains(&g) {
        return Ok(());
    }
    let hint = did_you_mean(g, IMU_GRADES.iter().copied());
    Err(located(
        at,
        format!(
            "unknown IMU grade \"{g}\" ({hint}valid: {})",
            IMU_GRADES.join(", ")
        ),
    ))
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

    fn parse(text: &str) -> Result<FlyScenario> {
        FlyScenario::parse(Path::new("dir/s.toml"), text)
    }

    #[test]
    fn a_full_file_parses() {
        let s = parse(
            r#"
            name = "x"
            mission = "london-glasgow"
            imu = "tactical"
            seed = 3
            step = 0.02
            stop_time = 60
            algorithm = "jacobi"
            [fmus]
            truth = "truth"
            ins = "../ins.fmu"
            [[connection]]
            from = "truth"
            to = "ins"
            kind = "parameter"
            suffix = "0"
            [truth]
            gravity_model = "seed"
            [ins]
            baro_noise = 0.5
            predict_errors = false
            f = { path = "d/f.txt" }
            "#,
        )
        .unwrap();
        assert_eq!(s.name, "x");
        assert_eq!(s.step.as_ref().unwrap().0, 0.02);
        assert_eq!(s.stop_time.as_ref().unwrap().0, 60.0);
        assert_eq!(s.algorithm, Some(Algorithm::Jacobi));
        assert_eq!(
            s.fmus[1].1,
            FmuSource::File(PathBuf::from("dir/../ins.fmu"))
        );
        assert_eq!(s.fmus[0].1, FmuSource::Shipped("truth".into()));
        let c = &s.connections.as_ref().unwrap()[0];
        assert_eq!((c.kind, c.suffix.as_str()), (Kind::Parameter, "0"));
        let p = |inst: &str, var: &str| {
            s.parameters
                .iter()
                .find(|p| p.instance == inst && p.var == var)
                .map(|p| p.value.clone())
        };
        assert_eq!(
            p("truth", "mission"),
            Some(ParamValue::Str("london-glasgow".into()))
        );
        assert_eq!(p("ins", "f"), Some(ParamValue::Str("dir/d/f.txt".into())));
        assert_eq!(p("ins", "baro_noise"), Some(ParamValue::Float(0.5)));
        assert_eq!(p("ins", "predict_errors"), Some(ParamValue::Bool(false)));
        assert_eq!(p("truth", "gravity_model").unwrap().text(), "seed");
        assert_eq!(ParamValue::Float(1e-7).text().parse::<f64>().unwrap(), 1e-7);
    }

    #[test]
    fn mistakes_name_the_line_and_column() {
        let cases = [
            ("step = = 1\n", "dir/s.toml:1:8: "),
            (
                "stepp = 0.1\n",
                "dir/s.toml:1:1: unknown key \"stepp\" (did you mean step",
            ),
            (
                "\n\nstep = \"a\"\n",
                "dir/s.toml:3:8: step must be a number, not a string",
            ),
            (
                "[[connection]]\nfrom = \"truth\"\n",
                "dir/s.toml:1:1: [[connection]] needs \"to\"",
            ),
            (
                "[[connection]]\nfrom = \"a.x\"\nto = \"b.y\"\nsuffix = \"0\"\n",
                "dir/s.toml:4:10: a suffix is for",
            ),
            (
                "imu = \"ideal\"\n[ins]\nimu_grade = \"seed\"\n",
                "dir/s.toml:1:7: give imu or [ins] imu_grade, not both",
            ),
            (
                "mission = \"london-glasgow\"\n[truth]\nmission = \"custom\"\n",
                "dir/s.toml:3:11: truth.mission is given twice (also at line 1)",
            ),
            (
                "algorithm = \"newton\"\n",
                "dir/s.toml:1:13: unknown algorithm",
            ),
        ];
        for (text, want) in cases {
            let e = format!("{:#}", parse(text).unwrap_err());
            assert!(e.starts_with(want), "{text:?}: {e}");
            assert!(!e.contains('\n'), "{e}");
        }
    }

    #[test]
    fn numbers_and_grades_are_checked_before_any_fmu_is_opened() {
        let mut s = FlyScenario::built_in("london-glasgow").unwrap();
        s.fmus = vec![(
            "truth".into(),
            FmuSource::File("/nonexistent.fmu".into()),
            None,
        )];
        let err = |s: &FlyScenario| format!("{:#}", s.prepare().err().unwrap());
        let mut t = s.clone();
        t.apply(&Overrides {
            step: Some(0.0),
            ..Overrides::default()
        });
        assert_eq!(err(&t), "step must be > 0, got 0");
        let mut t = s.clone();
        t.apply(&Overrides {
            imu: Some("tactcal".into()),
            ..Overrides::default()
        });
        assert!(err(&t).starts_with("unknown IMU grade \"tactcal\" (did you mean tactical?"));
        assert!(
            err(&s).contains("/nonexistent.fmu not found"),
            "{}",
            err(&s)
        );
    }

    #[test]
    fn scenario_names_are_resolved() {
        assert_eq!(
            FlyScenario::load("london-glasgow").unwrap().name,
            "london-glasgow"
        );
        let e = FlyScenario::load("london-amsterdan")
            .unwrap_err()
            .to_string();
        assert!(e.contains("did you mean london-amsterdam"), "{e}");
        let e = FlyScenario::load("nope/x.toml").unwrap_err().to_string();
        assert!(e.contains("not found"), "{e}");
    }
}
