//! SSP 1.0 (System Structure and Parameterization): `schuler export --ssp` writes the default
//! flight as `flight.ssp`, and `schuler fly FILE.ssp` flies an SSP.
//!
//! # The archive
//!
//! ```text
//! flight.ssp                      a zip archive
//! ├── SystemStructure.ssd         the system structure description (below)
//! └── resources/
//!     ├── truth.fmu               copies of the exported FMUs, stored uncompressed
//!     └── ins.fmu
//! ```
//!
//! # The SSD `export --ssp` writes
//!
//! ```text
//! ssd:SystemStructureDescription  version 1.0, name "flight", generationTool "schuler …"
//! ├── ssd:System "flight"
//! │   ├── ssd:Elements
//! │   │   ├── ssd:Component "truth"   type application/x-fmu-sharedlibrary,
//! │   │   │   │                       source resources/truth.fmu, implementation CoSimulation
//! │   │   │   ├── ssd:Connectors      every output (kind output), the parameters bound
//! │   │   │   │                       (kind parameter); each with its ssc:Real … type and unit
//! │   │   │   └── ssd:ParameterBindings/ParameterBinding/ParameterValues/ssv:ParameterSet
//! │   │   │                           mission = "london-amsterdam"
//! │   │   └── ssd:Component "ins"     source resources/ins.fmu
//! │   │       ├── ssd:Connectors      the connected inputs, the bound parameters, every output
//! │   │       └── … ssv:ParameterSet  imu_grade, seed, lat0 … yaw0 (see below)
//! │   └── ssd:Connections             truth.alt → ins.alt_ref, and truth.x → ins.x for the 12
//! │                                   IMU signals dtheta_*, dvel_*, f_*, w_*
//! ├── ssd:Units                       the units of the connectors as SI exponents
//! ├── ssd:DefaultExperiment           startTime 0, stopTime 3600
//! └── ssd:Annotations/ssc:Annotation  type "com.github.schuler-nav.schuler": a schuler:Fly
//!                                     element with the step (0.01), outputInterval (1) and
//!                                     algorithm (gauss-seidel) of `schuler fly`
//! ```
//!
//! # The INS's initial state is bound, not connected
//!
//! `fly`'s default wiring sets the INS's `lat0` … `yaw0` from the truth's `lat` … `yaw` during
//! initialization (an output → parameter connection). SSP 1.0 can draw that as a connection
//! to a connector of kind `parameter`, but fmpy 0.3.32's `simulate_ssp` would ignore it: it
//! copies values only into connectors of kind `input`, and only after each step. (It ignores
//! the SSD's parameter bindings too, applying just a ParameterSet its caller passes, and it
//! cannot set String parameters; `tests/python/test_ssp.py` passes it the bindings.) So the
//! export initializes the system once through the [`Master`] (one step) and binds `lat0` …
//! `yaw0` to the values the truth gave at t = 0, written so that they read back to the same
//! doubles: `schuler fly flight.ssp` flies exactly what `schuler fly london-amsterdam` flies.
//! The price: the bound values describe this mission; a tool that changes the truth's mission
//! must rebind them.
//!
//! # What `fly` reads
//!
//! One system of FMU components (type `application/x-fmu-sharedlibrary`, source an entry of
//! the archive), their connectors, connections between components (output → input, carried
//! every step; output → parameter, set once at initialization), parameter bindings with
//! inline `ssv:ParameterSet`s or `.ssv` files of the archive, on the components (bare names) or
//! on the system (`component.variable`; a binding's `prefix` is prepended), later bindings and
//! system bindings taking priority; `DefaultExperiment` (startTime 0) and the annotation above.
//! Nested systems, signal dictionaries, parameter mappings, connections to the system's own
//! connectors and transformations on connections are refused with a message naming the
//! `SystemStructure.ssd` line. Like a scenario file, the SSP must name its instances `truth`
//! and `ins`, and the command line's options override it.

use std::collections::HashSet;
use std::fmt::Write as _;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use fmi::fmi2::schema::{Causality, ScalarVariableElement};
use quick_xml::events::Event;

use crate::flight::{
    ConnectionSpec, Flight, FlyScenario, FmuSource, Location, ParamSpec, ParamValue, line_column,
};
use crate::fmu::Fmu;
use crate::master::{Algorithm, Kind, Master, Options, Value};

/// The SSD's name inside the archive.
pub const SSD_FILE: &str = "SystemStructure.ssd";
/// The component type of an FMU.
pub const FMU_TYPE: &str = "application/x-fmu-sharedlibrary";
/// The type of the annotation that carries `fly`'s step, output interval and algorithm.
pub const ANNOTATION_TYPE: &str = "com.github.schuler-nav.schuler";
/// The file `export --ssp` writes.
pub const FILE_NAME: &str = "flight.ssp";

const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const NS_SCHULER: &str = "https://github.com/schuler-nav/schuler/ssp";
const PARAMETER_SET_TYPE: &str = "application/x-ssp-parameter-set";

/// The kind of a connector (SSP 1.0 §5.3.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConnectorKind {
    Input,
    Output,
    Parameter,
    CalculatedParameter,
    Inout,
}

impl ConnectorKind {
    pub fn as_str(self) -> &'static str {
        match self {
            ConnectorKind::Input => "input",
            ConnectorKind::Output => "output",
            ConnectorKind::Parameter => "parameter",
            ConnectorKind::CalculatedParameter => "calculatedParameter",
            ConnectorKind::Inout => "inout",
        }
    }

    fn parse(s: &str) -> Option<ConnectorKind> {
        Some(match s {
            "input" => ConnectorKind::Input,
            "output" => ConnectorKind::Output,
            "parameter" => ConnectorKind::Parameter,
            "calculatedParameter" => ConnectorKind::CalculatedParameter,
            "inout" => ConnectorKind::Inout,
            _ => return None,
        })
    }
}

/// A connector's type element (`ssc:Real`, …); Real ones may carry a unit.
#[derive(Debug, Clone, PartialEq)]
pub enum ConnectorType {
    Real(Option<String>),
    Integer,
    Boolean,
    String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Connector {
    pub name: String,
    pub kind: ConnectorKind,
    pub ty: Option<ConnectorType>,
}

/// One parameter of a binding; `note` is written as an XML comment before it.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    pub name: String,
    pub value: ParamValue,
    pub note: Option<String>,
    pub at: Option<Location>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    pub name: String,
    /// The archive entry of the FMU, `resources/x.fmu`.
    pub source: String,
    pub connectors: Vec<Connector>,
    /// Bare variable names, in the order they take effect (a later one wins).
    pub parameters: Vec<Parameter>,
    pub at: Option<Location>,
}

/// A connection between two components' connectors, as written (start and end, not yet
/// source and target).
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    pub start: (String, String),
    pub end: (String, String),
    pub at: Option<Location>,
}

/// What the schuler annotation carries.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FlyAnnotation {
    pub step: Option<f64>,
    pub output_interval: Option<f64>,
    pub algorithm: Option<Algorithm>,
}

/// The part of an SSD that `fly` and `export --ssp` use.
#[derive(Debug, Clone, PartialEq)]
pub struct Ssd {
    pub name: String,
    pub description: Option<String>,
    pub system: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    /// System-level bindings: `component.variable` names.
    pub system_parameters: Vec<Parameter>,
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub fly: FlyAnnotation,
    pub at: Option<Location>,
}

// ---------------------------------------------------------------------------------------------
// Writing

fn esc(s: &str) -> String {
    quick_xml::escape::escape(s).into_owned()
}

/// A double as `xs:double` that reads back to the same value.
fn double(x: f64) -> Result<String> {
    if !x.is_finite() {
        bail!("{x} cannot be written as a parameter value");
    }
    Ok(format!("{x:?}"))
}

/// An XML comment's text: no `--` inside, no `-` at the end.
fn comment(s: &str) -> String {
    let mut t = s.replace("--", "- -");
    if t.ends_with('-') {
        t.push(' ');
    }
    t
}

/// The SI base units, in the order of [`base_unit`]'s exponents and of SSP's `BaseUnit`
/// attributes.
const SYMBOLS: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// SI base-unit exponents (kg, m, s, A, K, mol, cd, rad) of a unit written like `m/s2`,
/// `rad/s` or `1`; `None` for a unit this does not know.
pub fn base_unit(unit: &str) -> Option<[i32; 8]> {
    let mut exps = [0i32; 8];
    if unit == "1" {
        return Some(exps);
    }
    let (num, den) = match unit.split_once('/') {
        Some((n, d)) => (n, Some(d)),
        None => (unit, None),
    };
    for (part, sign) in [(num, 1), (den.unwrap_or(""), -1)] {
        if part.is_empty() || part == "1" {
            if sign == 1 && part.is_empty() {
                return None;
            }
            continue;
        }
        for factor in part.split(['.', '*']) {
            let digits = factor.trim_start_matches(|c: char| c.is_ascii_alphabetic());
            let symbol = &factor[..factor.len() - digits.len()];
            let power: i32 = if digits.is_empty() {
                1
            } else {
                digits.parse().ok()?
            };
            let i = SYMBOLS.iter().position(|s| *s == symbol)?;
            exps[i] += sign * power;
        }
    }
    Some(exps)
}

fn param_xml(x: &mut String, p: &Parameter, indent: &str) -> Result<()> {
    if let Some(n) = &p.note {
        writeln!(x, "{indent}<!-- {} -->", comment(n))?;
    }
    let (ty, value) = match &p.value {
        ParamValue::Float(v) => ("Real", double(*v)?),
        ParamValue::Integer(i) => {
            i32::try_from(*i).map_err(|_| anyhow!("{} = {i} is not an xs:int", p.name))?;
            ("Integer", i.to_string())
        }
        ParamValue::Bool(b) => ("Boolean", b.to_string()),
        ParamValue::Str(s) => ("String", s.clone()),
    };
    writeln!(
        x,
        "{indent}<ssv:Parameter name=\"{}\"><ssv:{ty} value=\"{}\"/></ssv:Parameter>",
        esc(&p.name),
        esc(&value)
    )?;
    Ok(())
}

fn bindings_xml(x: &mut String, name: &str, params: &[Parameter], indent: &str) -> Result<()> {
    if params.is_empty() {
        return Ok(());
    }
    let i = |n: usize| format!("{indent}{}", "  ".repeat(n));
    writeln!(x, "{}<ssd:ParameterBindings>", i(0))?;
    writeln!(x, "{}<ssd:ParameterBinding>", i(1))?;
    writeln!(x, "{}<ssd:ParameterValues>", i(2))?;
    writeln!(
        x,
        "{}<ssv:ParameterSet version=\"1.0\" name=\"{}\">",
        i(3),
        esc(name)
    )?;
    writeln!(x, "{}<ssv:Parameters>", i(4))?;
    for p in params {
        param_xml(x, p, &i(5))?;
    }
    writeln!(x, "{}</ssv:Parameters>", i(4))?;
    writeln!(x, "{}</ssv:ParameterSet>", i(3))?;
    writeln!(x, "{}</ssd:ParameterValues>", i(2))?;
    writeln!(x, "{}</ssd:ParameterBinding>", i(1))?;
    writeln!(x, "{}</ssd:ParameterBindings>", i(0))?;
    Ok(())
}

/// The SSD text: SSP 1.0, valid against the standard's `SystemStructureDescription.xsd`.
pub fn ssd_xml(ssd: &Ssd) -> Result<String> {
    let mut x = String::new();
    writeln!(x, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>")?;
    write!(
        x,
        "<ssd:SystemStructureDescription xmlns:ssd=\"{NS_SSD}\" xmlns:ssc=\"{NS_SSC}\" \
         xmlns:ssv=\"{NS_SSV}\" version=\"1.0\" name=\"{}\"",
        esc(&ssd.name)
    )?;
    if let Some(d) = &ssd.description {
        write!(x, " description=\"{}\"", esc(d))?;
    }
    writeln!(
        x,
        " generationTool=\"schuler {}\">",
        env!("CARGO_PKG_VERSION")
    )?;
    writeln!(x, "  <ssd:System name=\"{}\">", esc(&ssd.system))?;
    writeln!(x, "    <ssd:Elements>")?;
    let mut units: Vec<String> = Vec::new();
    for c in &ssd.components {
        writeln!(
            x,
            "      <ssd:Component name=\"{}\" type=\"{FMU_TYPE}\" source=\"{}\" \
             implementation=\"CoSimulation\">",
            esc(&c.name),
            esc(&c.source)
        )?;
        if !c.connectors.is_empty() {
            writeln!(x, "        <ssd:Connectors>")?;
            for k in &c.connectors {
                let ty = match &k.ty {
                    None => String::new(),
                    Some(ConnectorType::Real(Some(u))) => {
                        if !units.contains(u) {
                            units.push(u.clone());
                        }
                        format!("<ssc:Real unit=\"{}\"/>", esc(u))
                    }
                    Some(ConnectorType::Real(None)) => "<ssc:Real/>".into(),
                    Some(ConnectorType::Integer) => "<ssc:Integer/>".into(),
                    Some(ConnectorType::Boolean) => "<ssc:Boolean/>".into(),
                    Some(ConnectorType::String) => "<ssc:String/>".into(),
                };
                writeln!(
                    x,
                    "          <ssd:Connector name=\"{}\" kind=\"{}\">{ty}</ssd:Connector>",
                    esc(&k.name),
                    k.kind.as_str()
                )?;
            }
            writeln!(x, "        </ssd:Connectors>")?;
        }
        bindings_xml(&mut x, &c.name, &c.parameters, "        ")?;
        writeln!(x, "      </ssd:Component>")?;
    }
    writeln!(x, "    </ssd:Elements>")?;
    if !ssd.connections.is_empty() {
        writeln!(x, "    <ssd:Connections>")?;
        for c in &ssd.connections {
            writeln!(
                x,
                "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" \
                 endElement=\"{}\" endConnector=\"{}\"/>",
                esc(&c.start.0),
                esc(&c.start.1),
                esc(&c.end.0),
                esc(&c.end.1)
            )?;
        }
        writeln!(x, "    </ssd:Connections>")?;
    }
    writeln!(x, "  </ssd:System>")?;
    if !units.is_empty() {
        writeln!(x, "  <ssd:Units>")?;
        for u in &units {
            let exps = base_unit(u).expect("only known units are written");
            let attrs: String = SYMBOLS
                .iter()
                .zip(exps)
                .filter(|(_, e)| *e != 0)
                .map(|(s, e)| format!(" {s}=\"{e}\""))
                .collect();
            writeln!(
                x,
                "    <ssc:Unit name=\"{}\"><ssc:BaseUnit{attrs}/></ssc:Unit>",
                esc(u)
            )?;
        }
        writeln!(x, "  </ssd:Units>")?;
    }
    if ssd.start_time.is_some() || ssd.stop_time.is_some() {
        write!(x, "  <ssd:DefaultExperiment")?;
        if let Some(t) = ssd.start_time {
            write!(x, " startTime=\"{}\"", double(t)?)?;
        }
        if let Some(t) = ssd.stop_time {
            write!(x, " stopTime=\"{}\"", double(t)?)?;
        }
        writeln!(x, "/>")?;
    }
    let f = &ssd.fly;
    if f.step.is_some() || f.output_interval.is_some() || f.algorithm.is_some() {
        write!(
            x,
            "  <ssd:Annotations>\n    <ssc:Annotation type=\"{ANNOTATION_TYPE}\">"
        )?;
        write!(x, "<schuler:Fly xmlns:schuler=\"{NS_SCHULER}\"")?;
        if let Some(h) = f.step {
            write!(x, " step=\"{}\"", double(h)?)?;
        }
        if let Some(dt) = f.output_interval {
            write!(x, " outputInterval=\"{}\"", double(dt)?)?;
        }
        if let Some(a) = f.algorithm {
            write!(x, " algorithm=\"{a}\"")?;
        }
        writeln!(x, "/></ssc:Annotation>\n  </ssd:Annotations>")?;
    }
    writeln!(x, "</ssd:SystemStructureDescription>")?;
    Ok(x)
}

/// Writes the SSP: the SSD and each `(entry, file)` FMU, through a partial file moved into place.
pub fn write_ssp(path: &Path, ssd: &Ssd, fmus: &[(String, PathBuf)]) -> Result<()> {
    let xml = ssd_xml(ssd)?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let partial = tempfile::Builder::new()
        .prefix(".ssp-")
        .tempfile_in(dir)
        .with_context(|| format!("cannot write in {}", dir.display()))?;
    let mut zip = zip::ZipWriter::new(partial.reopen()?);
    let deflated = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    // An FMU is a zip already.
    let stored = deflated.compression_method(zip::CompressionMethod::Stored);
    zip.start_file(SSD_FILE, deflated)?;
    zip.write_all(xml.as_bytes())?;
    for (entry, file) in fmus {
        let bytes =
            std::fs::read(file).with_context(|| format!("cannot read {}", file.display()))?;
        zip.start_file(entry, stored)?;
        zip.write_all(&bytes)?;
    }
    zip.finish()?;
    partial
        .persist(path)
        .map_err(|e| anyhow!("cannot write {}: {}", path.display(), e.error))?;
    Ok(())
}

/// The SSD of a prepared flight whose FMU instances come from the archive entries `sources`
/// (instance → entry). Output → input connections become SSD connections; output → parameter
/// connections become bindings to the values the system gives at initialization (module
/// docs); set values become bindings, with the INS's grade and seed always among them.
pub fn from_flight(flight: &Flight, sources: &[(String, String)]) -> Result<Ssd> {
    let system = &flight.system;
    let param_links: Vec<_> = system
        .connections
        .iter()
        .filter(|c| c.kind == Kind::Parameter)
        .collect();
    // Initialize once (and take one step: the master runs at least one).
    let mut initial: Vec<Value> = Vec::new();
    if !param_links.is_empty() {
        let options = Options {
            stop_time: flight.options.start_time + flight.options.step,
            output_interval: None,
            ..flight.options.clone()
        };
        let mut master = Master::new(system, options)?;
        let mut first = true;
        master
            .run(|_, o| {
                if first {
                    first = false;
                    for c in &param_links {
                        let v = o.get(&c.from.to_string()).ok_or_else(|| {
                            anyhow!("{} is not recorded, cannot bind {}", c.from, c.to)
                        })?;
                        initial.push(v.clone());
                    }
                }
                Ok(())
            })
            .context("cannot initialize the system to bind its initial values")?;
    }

    let to_param = |v: &Value| match v {
        Value::Real(x) => ParamValue::Float(*x),
        Value::Integer(i) => ParamValue::Integer(i64::from(*i)),
        Value::Boolean(b) => ParamValue::Bool(*b),
        Value::String(s) => ParamValue::Str(s.clone()),
    };
    let mut components = Vec::new();
    for (name, fmu) in &system.fmus {
        let source = sources
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, e)| e.clone())
            .ok_or_else(|| anyhow!("no archive entry for the FMU {name}"))?;
        let mut parameters: Vec<Parameter> = Vec::new();
        let mut set = |var: &str, value: ParamValue, note: Option<String>| {
            parameters.retain(|p| p.name != var);
            parameters.push(Parameter {
                name: var.to_owned(),
                value,
                note,
                at: None,
            });
        };
        for (r, text) in system.parameters.iter().filter(|(r, _)| r.fmu == *name) {
            let v = fmu.variable(&r.var)?;
            let value = match &v.elem {
                ScalarVariableElement::Real(_) => ParamValue::Float(
                    text.trim()
                        .parse()
                        .map_err(|_| anyhow!("{r} = {text} is not a number"))?,
                ),
                ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration => {
                    ParamValue::Integer(
                        text.trim()
                            .parse()
                            .map_err(|_| anyhow!("{r} = {text} is not an integer"))?,
                    )
                }
                ScalarVariableElement::Boolean(_) => {
                    ParamValue::Bool(matches!(text.trim(), "true" | "1"))
                }
                ScalarVariableElement::String => ParamValue::Str(text.clone()),
            };
            set(&r.var, value, None);
        }
        if name == "ins" {
            for (var, value) in [
                ("imu_grade", ParamValue::Str(flight.grade.clone())),
                ("seed", ParamValue::Integer(flight.seed)),
            ] {
                if !system
                    .parameters
                    .iter()
                    .any(|(r, _)| r.fmu == "ins" && r.var == var)
                {
                    set(var, value, None);
                }
            }
        }
        let mut noted = false;
        for (c, v) in param_links.iter().zip(&initial) {
            if c.to.fmu != *name {
                continue;
            }
            let note = (!noted).then(|| {
                format!(
                    "{}: schuler connects these parameters from outputs at initialization; here \
                     they are bound to the values those outputs had at t = {} when this file \
                     was exported (simulate_ssp of fmpy does not carry output -> parameter \
                     connections)",
                    param_links
                        .iter()
                        .filter(|l| l.to.fmu == *name)
                        .map(|l| format!("{} = {}", l.to.var, l.from))
                        .collect::<Vec<_>>()
                        .join(", "),
                    flight.options.start_time
                )
            });
            noted = true;
            set(&c.to.var, to_param(v), note);
        }

        let connected: HashSet<&str> = system
            .connections
            .iter()
            .filter(|c| c.kind == Kind::Input && c.to.fmu == *name)
            .map(|c| c.to.var.as_str())
            .collect();
        let bound: HashSet<&str> = parameters.iter().map(|p| p.name.as_str()).collect();
        let units = fmu.units();
        let mut connectors = Vec::new();
        for v in fmu.description().get_model_variables() {
            let kind = match v.causality {
                Causality::Output => ConnectorKind::Output,
                Causality::Input if connected.contains(v.name.as_str()) => ConnectorKind::Input,
                Causality::Input if bound.contains(v.name.as_str()) => ConnectorKind::Input,
                Causality::Parameter if bound.contains(v.name.as_str()) => ConnectorKind::Parameter,
                _ => continue,
            };
            let ty = match v.elem {
                ScalarVariableElement::Real(_) => Some(ConnectorType::Real(
                    units
                        .get(&v.name)
                        .filter(|u| base_unit(u).is_some())
                        .cloned(),
                )),
                ScalarVariableElement::Integer(_) => Some(ConnectorType::Integer),
                ScalarVariableElement::Boolean(_) => Some(ConnectorType::Boolean),
                ScalarVariableElement::String => Some(ConnectorType::String),
                ScalarVariableElement::Enumeration => None,
            };
            connectors.push(Connector {
                name: v.name.clone(),
                kind,
                ty,
            });
        }
        components.push(Component {
            name: name.clone(),
            source,
            connectors,
            parameters,
            at: None,
        });
    }
    let connections = system
        .connections
        .iter()
        .filter(|c| c.kind == Kind::Input)
        .map(|c| Connection {
            start: (c.from.fmu.clone(), c.from.var.clone()),
            end: (c.to.fmu.clone(), c.to.var.clone()),
            at: None,
        })
        .collect();
    Ok(Ssd {
        name: flight.name.clone(),
        description: flight.description.clone(),
        system: flight.name.clone(),
        components,
        connections,
        system_parameters: Vec::new(),
        start_time: Some(flight.options.start_time),
        stop_time: Some(flight.options.stop_time),
        fly: FlyAnnotation {
            step: Some(flight.options.step),
            output_interval: flight.options.output_interval,
            algorithm: Some(flight.options.algorithm),
        },
        at: None,
    })
}

/// `schuler export --ssp`: `out/flight.ssp` of the default flight (London → Amsterdam, the
/// INS's default grade and seed) over `out/truth.fmu` and `out/ins.fmu`, exported before.
pub fn export(out: &Path) -> Result<PathBuf> {
    let files: Vec<(String, PathBuf)> = ["truth", "ins"]
        .iter()
        .map(|id| (id.to_string(), out.join(format!("{id}.fmu"))))
        .collect();
    let mut scenario = FlyScenario::built_in("london-amsterdam").expect("built in");
    scenario.name = "flight".into();
    scenario.description = scenario
        .description
        .map(|d| format!("{d}; exported by schuler export --ssp"));
    scenario.fmus = files
        .iter()
        .map(|(id, p)| (id.clone(), FmuSource::File(p.clone()), None))
        .collect();
    let flight = scenario.prepare()?;
    let sources: Vec<(String, String)> = files
        .iter()
        .map(|(id, _)| (id.clone(), format!("resources/{id}.fmu")))
        .collect();
    let ssd = from_flight(&flight, &sources)?;
    let entries: Vec<(String, PathBuf)> = sources
        .iter()
        .zip(&files)
        .map(|((_, entry), (_, file))| (entry.clone(), file.clone()))
        .collect();
    let path = out.join(FILE_NAME);
    write_ssp(&path, &ssd, &entries)?;
    Ok(path)
}

// ---------------------------------------------------------------------------------------------
// Reading

/// An element: local name, attributes by local name, children, byte offset of its `<`.
#[derive(Debug)]
struct Node {
    name: String,
    attrs: Vec<(String, String)>,
    children: Vec<Node>,
    at: usize,
}

impl Node {
    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    fn all<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Node> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }

    fn first(&self, name: &str) -> Option<&Node> {
        self.children.iter().find(|c| c.name == name)
    }
}

fn parse_xml(text: &str) -> std::result::Result<Node, (usize, String)> {
    let mut reader = quick_xml::Reader::from_str(text);
    let mut stack: Vec<Node> = Vec::new();
    let mut root = None;
    loop {
        let before = reader.buffer_position() as usize;
        let at = text[before.min(text.len())..]
            .find('<')
            .map_or(before, |i| before + i);
        let event = reader
            .read_event()
            .map_err(|e| (reader.error_position() as usize, e.to_string()))?;
        let open =
            |e: &quick_xml::events::BytesStart| -> std::result::Result<Node, (usize, String)> {
                let name = e.local_name().as_ref().to_owned();
                let mut attrs = Vec::new();
                for a in e.attributes() {
                    let a = a.map_err(|err| (at, err.to_string()))?;
                    let key = a.key;
                    if key.as_ref() == "xmlns"
                        || key.prefix().is_some_and(|p| p.as_ref() == "xmlns")
                    {
                        continue;
                    }
                    let value = a
                        .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                        .map_err(|err| (at, err.to_string()))?
                        .into_owned();
                    attrs.push((key.local_name().as_ref().to_owned(), value));
                }
                Ok(Node {
                    name,
                    attrs,
                    children: Vec::new(),
                    at,
                })
            };
        match event {
            Event::Start(e) => stack.push(open(&e)?),
            Event::Empty(e) => {
                let node = open(&e)?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(node),
                    None => root = Some(node),
                }
            }
            Event::End(_) => {
                let node = stack.pop().ok_or((at, "unexpected end tag".to_owned()))?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(node),
                    None => root = Some(node),
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if !stack.is_empty() {
        return Err((text.len(), "the document ends inside an element".into()));
    }
    root.ok_or((0, "no root element".into()))
}

/// Positions in one XML text, for errors `file:line:column: message`.
struct Source<'t> {
    file: PathBuf,
    text: &'t str,
}

impl Source<'_> {
    fn at(&self, offset: usize) -> Location {
        let (line, column) = line_column(self.text, offset);
        Location {
            file: self.file.clone(),
            line,
            column,
        }
    }

    fn error(&self, node: &Node, message: impl std::fmt::Display) -> anyhow::Error {
        anyhow!("{}: {message}", self.at(node.at))
    }

    fn need<'n>(&self, node: &'n Node, key: &str) -> Result<&'n str> {
        node.attr(key)
            .ok_or_else(|| self.error(node, format!("{} needs the attribute {key}", node.name)))
    }

    fn number(&self, node: &Node, key: &str) -> Result<Option<f64>> {
        node.attr(key)
            .map(|v| {
                v.trim().parse::<f64>().map_err(|_| {
                    self.error(
                        node,
                        format!("{key}=\"{v}\" of {} is not a number", node.name),
                    )
                })
            })
            .transpose()
    }

    /// Refuses child elements other than those listed.
    fn only(&self, node: &Node, allowed: &[&str]) -> Result<()> {
        if let Some(c) = node
            .children
            .iter()
            .find(|c| !allowed.contains(&c.name.as_str()))
        {
            bail!(self.error(
                c,
                format!(
                    "{} in {} is not supported by schuler fly",
                    c.name, node.name
                )
            ));
        }
        Ok(())
    }
}

/// The parameters of an `ssv:ParameterSet` element, each name with `prefix` prepended.
fn parameter_set(src: &Source, set: &Node, prefix: &str) -> Result<Vec<Parameter>> {
    if set.name != "ParameterSet" {
        bail!(src.error(
            set,
            format!("expected ssv:ParameterSet, found {}", set.name)
        ));
    }
    let mut out = Vec::new();
    for ps in set.all("Parameters") {
        for p in ps.all("Parameter") {
            let name = src.need(p, "name")?;
            let Some(v) = p.children.iter().find(|c| c.name != "Annotations") else {
                bail!(src.error(p, format!("parameter {name} has no value")));
            };
            let text = src.need(v, "value")?;
            let bad =
                |what: &str| src.error(v, format!("parameter {name}: \"{text}\" is not {what}"));
            let value = match v.name.as_str() {
                "Real" => ParamValue::Float(text.trim().parse().map_err(|_| bad("a number"))?),
                "Integer" => {
                    ParamValue::Integer(text.trim().parse().map_err(|_| bad("an integer"))?)
                }
                "Boolean" => ParamValue::Bool(match text.trim() {
                    "true" | "1" => true,
                    "false" | "0" => false,
                    _ => return Err(bad("a boolean")),
                }),
                "String" => ParamValue::Str(text.to_owned()),
                other => bail!(src.error(
                    v,
                    format!("parameter {name}: {other} values are not supported by schuler fly")
                )),
            };
            out.push(Parameter {
                name: format!("{prefix}{name}"),
                value,
                note: None,
                at: Some(src.at(p.at)),
            });
        }
    }
    Ok(out)
}

/// The parameters of an element's `ssd:ParameterBindings`, in order.
fn bindings(
    src: &Source,
    element: &Node,
    resource: &mut dyn FnMut(&str) -> Result<String>,
) -> Result<Vec<Parameter>> {
    let mut out = Vec::new();
    for bs in element.all("ParameterBindings") {
        for b in bs.all("ParameterBinding") {
            src.only(b, &["ParameterValues", "Annotations"])?;
            if let Some(t) = b.attr("type")
                && t != PARAMETER_SET_TYPE
            {
                bail!(src.error(
                    b,
                    format!("parameter bindings of type {t} are not supported")
                ));
            }
            if b.attr("sourceBase") == Some("component") {
                bail!(src.error(b, "sourceBase=\"component\" is not supported"));
            }
            let prefix = b.attr("prefix").unwrap_or("");
            if let Some(file) = b.attr("source") {
                let entry = file.trim_start_matches("./");
                let text = resource(entry).map_err(|e| src.error(b, format!("{e:#}")))?;
                let ssv = Source {
                    file: src.file.with_file_name(entry),
                    text: &text,
                };
                let root = parse_xml(&text).map_err(|(at, e)| anyhow!("{}: {e}", ssv.at(at)))?;
                out.extend(parameter_set(&ssv, &root, prefix)?);
            }
            for values in b.all("ParameterValues") {
                for set in &values.children {
                    out.extend(parameter_set(src, set, prefix)?);
                }
            }
        }
    }
    Ok(out)
}

/// Reads an SSD text; `file` names it in errors (`x.ssp/SystemStructure.ssd`), `resource`
/// gives the text of other files of the archive (`.ssv` parameter sets).
pub fn parse_ssd(
    text: &str,
    file: &Path,
    resource: &mut dyn FnMut(&str) -> Result<String>,
) -> Result<Ssd> {
    let src = Source {
        file: file.to_path_buf(),
        text,
    };
    let root = parse_xml(text).map_err(|(at, e)| anyhow!("{}: {e}", src.at(at)))?;
    if root.name != "SystemStructureDescription" {
        bail!(src.error(
            &root,
            format!(
                "the root element is {}, not ssd:SystemStructureDescription",
                root.name
            )
        ));
    }
    let version = src.need(&root, "version")?;
    if !version.starts_with("1.") {
        bail!(src.error(
            &root,
            format!("SSP version {version} is not supported (1.x is)")
        ));
    }
    let name = src.need(&root, "name")?.to_owned();
    let system = root
        .first("System")
        .ok_or_else(|| src.error(&root, "no ssd:System"))?;
    src.only(
        system,
        &[
            "Connectors",
            "ElementGeometry",
            "ParameterBindings",
            "Elements",
            "Connections",
            "SystemGeometry",
            "GraphicalElements",
            "Annotations",
        ],
    )?;

    let mut components = Vec::new();
    if let Some(elements) = system.first("Elements") {
        for e in &elements.children {
            if e.name != "Component" {
                bail!(src.error(
                    e,
                    format!(
                        "{} elements are not supported by schuler fly (FMU components only)",
                        e.name
                    )
                ));
            }
            let cname = src.need(e, "name")?.to_owned();
            if let Some(t) = e.attr("type")
                && t != FMU_TYPE
            {
                bail!(src.error(
                    e,
                    format!("component {cname}: type {t} is not an FMU ({FMU_TYPE})")
                ));
            }
            if e.attr("implementation") == Some("ModelExchange") {
                bail!(src.error(
                    e,
                    format!("component {cname}: schuler co-simulates, not ModelExchange")
                ));
            }
            let source = src.need(e, "source")?;
            if source.contains(':') || source.starts_with('/') {
                bail!(src.error(
                    e,
                    format!("component {cname}: source {source} must be a file of the archive")
                ));
            }
            let mut connectors = Vec::new();
            for cs in e.all("Connectors") {
                for k in cs.all("Connector") {
                    let kname = src.need(k, "name")?.to_owned();
                    let kind_text = src.need(k, "kind")?;
                    let kind = ConnectorKind::parse(kind_text).ok_or_else(|| {
                        src.error(
                            k,
                            format!("connector {cname}.{kname}: unknown kind {kind_text}"),
                        )
                    })?;
                    let ty = k.children.iter().find_map(|t| match t.name.as_str() {
                        "Real" => Some(ConnectorType::Real(t.attr("unit").map(str::to_owned))),
                        "Integer" | "Enumeration" => Some(ConnectorType::Integer),
                        "Boolean" => Some(ConnectorType::Boolean),
                        "String" => Some(ConnectorType::String),
                        _ => None,
                    });
                    connectors.push(Connector {
                        name: kname,
                        kind,
                        ty,
                    });
                }
            }
            let parameters = bindings(&src, e, resource)?;
            components.push(Component {
                name: cname,
                source: source.trim_start_matches("./").to_owned(),
                connectors,
                parameters,
                at: Some(src.at(e.at)),
            });
        }
    }

    let mut connections = Vec::new();
    if let Some(cs) = system.first("Connections") {
        for c in cs.all("Connection") {
            src.only(c, &["ConnectionGeometry", "Annotations"])?;
            let (Some(se), Some(ee)) = (c.attr("startElement"), c.attr("endElement")) else {
                bail!(src.error(
                    c,
                    "connections to the system's own connectors are not supported by schuler fly"
                ));
            };
            connections.push(Connection {
                start: (se.to_owned(), src.need(c, "startConnector")?.to_owned()),
                end: (ee.to_owned(), src.need(c, "endConnector")?.to_owned()),
                at: Some(src.at(c.at)),
            });
        }
    }
    let system_parameters = bindings(&src, system, resource)?;

    let (mut start_time, mut stop_time) = (None, None);
    if let Some(d) = root.first("DefaultExperiment") {
        start_time = src.number(d, "startTime")?;
        stop_time = src.number(d, "stopTime")?;
    }
    let mut fly = FlyAnnotation::default();
    for a in root
        .all("Annotations")
        .flat_map(|a| a.all("Annotation"))
        .filter(|a| a.attr("type") == Some(ANNOTATION_TYPE))
    {
        for f in a.all("Fly") {
            fly.step = src.number(f, "step")?.or(fly.step);
            fly.output_interval = src.number(f, "outputInterval")?.or(fly.output_interval);
            if let Some(alg) = f.attr("algorithm") {
                fly.algorithm = Some(alg.parse().map_err(|e| src.error(f, e))?);
            }
        }
    }
    Ok(Ssd {
        name,
        description: root
            .attr("description")
            .or(system.attr("description"))
            .map(str::to_owned),
        system: src.need(system, "name")?.to_owned(),
        components,
        connections,
        system_parameters,
        start_time,
        stop_time,
        fly,
        at: Some(src.at(root.at)),
    })
}

/// An error at a place of the SSD, or without one.
fn located(at: &Option<Location>, message: impl std::fmt::Display) -> anyhow::Error {
    match at {
        Some(l) => anyhow!("{l}: {message}"),
        None => anyhow!("{message}"),
    }
}

impl Ssd {
    /// The scenario `fly` flies: the components from `archive` (whose entries are `entries`),
    /// the connections with their direction and kind from the connectors, the bindings.
    pub fn scenario(&self, archive: &Path, entries: &HashSet<String>) -> Result<FlyScenario> {
        let mut fmus = Vec::new();
        for c in &self.components {
            if !entries.contains(&c.source) {
                bail!(located(
                    &c.at,
                    format!("component {}: the archive has no {}", c.name, c.source)
                ));
            }
            fmus.push((
                c.name.clone(),
                FmuSource::Archive {
                    archive: archive.to_path_buf(),
                    entry: c.source.clone(),
                },
                c.at.clone(),
            ));
        }
        let connector = |(element, name): &(String, String), at: &Option<Location>| {
            let comp = self
                .components
                .iter()
                .find(|c| c.name == *element)
                .ok_or_else(|| located(at, format!("no component {element}")))?;
            comp.connectors
                .iter()
                .find(|k| k.name == *name)
                .ok_or_else(|| {
                    located(
                        at,
                        format!("component {element} declares no connector {name}"),
                    )
                })
        };
        let mut connections = Vec::new();
        for c in &self.connections {
            let (a, b) = (connector(&c.start, &c.at)?, connector(&c.end, &c.at)?);
            use ConnectorKind::*;
            let (from, to, kind) = match (a.kind, b.kind) {
                (Output, Input) => (&c.start, &c.end, Kind::Input),
                (Input, Output) => (&c.end, &c.start, Kind::Input),
                (Output | CalculatedParameter | Parameter, Parameter) => {
                    (&c.start, &c.end, Kind::Parameter)
                }
                (Parameter, Output | CalculatedParameter) => (&c.end, &c.start, Kind::Parameter),
                (x, y) => bail!(located(
                    &c.at,
                    format!(
                        "connection {}.{} -> {}.{}: {} to {} is not supported by schuler fly \
                         (output to input, or output to parameter)",
                        c.start.0,
                        c.start.1,
                        c.end.0,
                        c.end.1,
                        x.as_str(),
                        y.as_str()
                    )
                )),
            };
            connections.push(ConnectionSpec {
                from: format!("{}.{}", from.0, from.1),
                to: format!("{}.{}", to.0, to.1),
                kind,
                suffix: String::new(),
                at: c.at.clone(),
            });
        }

        // Component bindings in order, then the system's: a later value replaces an earlier.
        let mut parameters: Vec<ParamSpec> = Vec::new();
        let mut bind = |instance: &str, var: &str, p: &Parameter| {
            parameters.retain(|q| !(q.instance == instance && q.var == var));
            parameters.push(ParamSpec {
                instance: instance.to_owned(),
                var: var.to_owned(),
                value: p.value.clone(),
                at: p.at.clone(),
            });
        };
        for c in &self.components {
            for p in &c.parameters {
                bind(&c.name, &p.name, p);
            }
        }
        for p in &self.system_parameters {
            let Some((instance, var)) = p.name.split_once('.') else {
                bail!(located(
                    &p.at,
                    format!(
                        "system parameter {}: name it component.variable (schuler fly has no \
                         system connectors)",
                        p.name
                    )
                ));
            };
            bind(instance, var, p);
        }

        if let Some(t) = self.start_time
            && t != 0.0
        {
            bail!(located(
                &self.at,
                format!("DefaultExperiment startTime {t}: schuler fly starts at 0")
            ));
        }
        let stem = archive
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "ssp".into());
        let usable = |n: &str| !n.is_empty() && !n.contains(['/', '\\']) && !n.starts_with('.');
        Ok(FlyScenario {
            name: if usable(&self.name) {
                self.name.clone()
            } else {
                stem
            },
            description: self.description.clone(),
            file: Some(archive.to_path_buf()),
            fmus,
            connections: Some(connections),
            parameters,
            imu: None,
            seed: None,
            step: self.fly.step.map(|h| (h, self.at.clone())),
            stop_time: self.stop_time.map(|t| (t, self.at.clone())),
            output_interval: self.fly.output_interval.map(|dt| (dt, self.at.clone())),
            algorithm: self.fly.algorithm,
        })
    }
}

fn open_archive(path: &Path) -> Result<zip::ZipArchive<std::fs::File>> {
    let file =
        std::fs::File::open(path).with_context(|| format!("cannot open {}", path.display()))?;
    zip::ZipArchive::new(file)
        .map_err(|e| anyhow!("{}: not an SSP (not a zip archive: {e})", path.display()))
}

fn read_entry(zip: &mut zip::ZipArchive<std::fs::File>, entry: &str) -> Result<Vec<u8>> {
    let mut e = zip
        .by_name(entry)
        .map_err(|_| anyhow!("the archive has no {entry}"))?;
    let mut bytes = Vec::new();
    e.read_to_end(&mut bytes)
        .with_context(|| format!("cannot read {entry}"))?;
    Ok(bytes)
}

/// Reads `x.ssp` as a scenario for `fly`.
pub fn load(path: &Path) -> Result<FlyScenario> {
    let mut zip = open_archive(path)?;
    let text = read_entry(&mut zip, SSD_FILE).map_err(|_| {
        anyhow!(
            "{}: not an SSP: no {SSD_FILE} in the archive",
            path.display()
        )
    })?;
    let text = String::from_utf8(text)
        .map_err(|_| anyhow!("{}/{SSD_FILE} is not UTF-8", path.display()))?;
    let entries: HashSet<String> = zip.file_names().map(str::to_owned).collect();
    let mut resource = |entry: &str| -> Result<String> {
        String::from_utf8(read_entry(&mut zip, entry)?).map_err(|_| anyhow!("{entry} is not UTF-8"))
    };
    let ssd = parse_ssd(&text, &path.join(SSD_FILE), &mut resource)?;
    ssd.scenario(path, &entries)
}

/// Opens the FMU stored as `entry` of the SSP `archive` (through a temporary copy).
pub fn open_fmu(archive: &Path, entry: &str) -> Result<Fmu> {
    let label = format!("{}/{entry}", archive.display());
    let bytes = read_entry(&mut open_archive(archive)?, entry)
        .with_context(|| archive.display().to_string())?;
    let mut tmp = tempfile::Builder::new()
        .prefix("schuler-ssp-")
        .suffix(".fmu")
        .tempfile()?;
    tmp.write_all(&bytes)?;
    tmp.flush()?;
    Fmu::open(tmp.path()).map_err(|e| {
        // Name the entry, not the temporary copy.
        let causes: Vec<String> = e.chain().skip(1).map(|c| c.to_string()).collect();
        anyhow!("{label}: {}", causes.join(": "))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_become_si_exponents() {
        assert_eq!(base_unit("m/s2"), Some([0, 1, -2, 0, 0, 0, 0, 0]));
        assert_eq!(base_unit("rad/s"), Some([0, 0, -1, 0, 0, 0, 0, 1]));
        assert_eq!(base_unit("1"), Some([0; 8]));
        assert_eq!(base_unit("kg.m2/s3"), Some([1, 2, -3, 0, 0, 0, 0, 0]));
        assert_eq!(base_unit("furlong"), None);
        assert_eq!(base_unit(""), None);
    }

    const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    version="1.0" name="hand &amp; made">
  <ssd:System name="sys" description="by hand">
    <ssd:Elements>
      <ssd:Component name="truth" source="./resources/t.fmu">
        <ssd:Connectors>
          <ssd:Connector name="alt" kind="output"><ssc:Real unit="m"/></ssd:Connector>
          <ssd:Connector name="lat" kind="output"/>
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="ins" source="resources/i.fmu">
        <ssd:Connectors>
          <ssd:Connector name="alt_ref" kind="input"/>
          <ssd:Connector name="lat0" kind="parameter"/>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="a">
                <ssv:Parameters>
                  <ssv:Parameter name="seed"><ssv:Integer value="2"/></ssv:Parameter>
                  <ssv:Parameter name="baro_noise"><ssv:Real value="0.5"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
          <ssd:ParameterBinding source="more.ssv" prefix="coning_"/>
        </ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="ins" startConnector="alt_ref" endElement="truth" endConnector="alt"/>
      <ssd:Connection startElement="truth" startConnector="lat" endElement="ins" endConnector="lat0"/>
    </ssd:Connections>
    <ssd:ParameterBindings>
      <ssd:ParameterBinding prefix="ins.">
        <ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="b">
            <ssv:Parameters>
              <ssv:Parameter name="seed"><ssv:Integer value="9"/></ssv:Parameter>
            </ssv:Parameters>
          </ssv:ParameterSet>
        </ssd:ParameterValues>
      </ssd:ParameterBinding>
    </ssd:ParameterBindings>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="60"/>
  <ssd:Annotations>
    <ssc:Annotation type="com.github.schuler-nav.schuler"><s:Fly xmlns:s="x" step="0.02" algorithm="jacobi"/></ssc:Annotation>
  </ssd:Annotations>
</ssd:SystemStructureDescription>
"#;

    const SSV: &str = r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="c"><ssv:Parameters><ssv:Parameter name="correction"><ssv:Boolean value="false"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>"#;

    fn resources(entry: &str) -> Result<String> {
        match entry {
            "more.ssv" => Ok(SSV.to_owned()),
            _ => bail!("the archive has no {entry}"),
        }
    }

    fn scenario(text: &str) -> Result<FlyScenario> {
        let ssd = parse_ssd(text, Path::new("x.ssp/SystemStructure.ssd"), &mut resources)?;
        let entries = ["resources/t.fmu", "resources/i.fmu"]
            .map(String::from)
            .into_iter()
            .collect();
        ssd.scenario(Path::new("x.ssp"), &entries)
    }

    #[test]
    fn a_hand_written_ssd_is_read() {
        let s = scenario(SSD).unwrap();
        assert_eq!(s.name, "hand & made");
        assert_eq!(s.description.as_deref(), Some("by hand"));
        assert_eq!(
            s.fmus[0].1,
            FmuSource::Archive {
                archive: "x.ssp".into(),
                entry: "resources/t.fmu".into()
            }
        );
        let c = s.connections.as_ref().unwrap();
        // Written end to start, read source to target; a parameter connector makes a
        // parameter connection.
        assert_eq!(
            (c[0].from.as_str(), c[0].to.as_str(), c[0].kind),
            ("truth.alt", "ins.alt_ref", Kind::Input)
        );
        assert_eq!(c[0].at.as_ref().unwrap().line, 35);
        assert_eq!(
            (c[1].from.as_str(), c[1].to.as_str(), c[1].kind),
            ("truth.lat", "ins.lat0", Kind::Parameter)
        );
        let p: Vec<(String, String, ParamValue)> = s
            .parameters
            .iter()
            .map(|p| (p.instance.clone(), p.var.clone(), p.value.clone()))
            .collect();
        assert_eq!(
            p,
            [
                ("ins".into(), "baro_noise".into(), ParamValue::Float(0.5)),
                (
                    "ins".into(),
                    "coning_correction".into(),
                    ParamValue::Bool(false)
                ),
                // The system's binding wins over the component's.
                ("ins".into(), "seed".into(), ParamValue::Integer(9)),
            ]
        );
        assert_eq!(s.stop_time.as_ref().unwrap().0, 60.0);
        assert_eq!(s.step.as_ref().unwrap().0, 0.02);
        assert_eq!(s.algorithm, Some(Algorithm::Jacobi));
    }

    #[test]
    fn what_fly_cannot_do_is_refused_at_its_line() {
        let cases = [
            (
                SSD.replace(
                    "endElement=\"truth\" endConnector=\"alt\"",
                    "endConnector=\"alt\"",
                ),
                "x.ssp/SystemStructure.ssd:35:7: connections to the system's own connectors",
            ),
            (
                SSD.replace("endConnector=\"alt\"", "endConnector=\"altt\""),
                "x.ssp/SystemStructure.ssd:35:7: component truth declares no connector altt",
            ),
            (
                SSD.replace("resources/i.fmu", "resources/j.fmu"),
                "x.ssp/SystemStructure.ssd:14:7: component ins: the archive has no resources/j.fmu",
            ),
            (
                SSD.replace("<ssv:Integer value=\"2\"/>", "<ssv:Integer value=\"two\"/>"),
                "x.ssp/SystemStructure.ssd:24:46: parameter seed: \"two\" is not an integer",
            ),
            (
                SSD.replace("source=\"more.ssv\"", "source=\"less.ssv\""),
                "x.ssp/SystemStructure.ssd:30:11: the archive has no less.ssv",
            ),
            (
                SSD.replace("kind=\"parameter\"", "kind=\"inout\""),
                "x.ssp/SystemStructure.ssd:36:7: connection truth.lat -> ins.lat0: output to inout",
            ),
            (
                SSD.replace("algorithm=\"jacobi\"", "algorithm=\"newton\""),
                "x.ssp/SystemStructure.ssd:52:59: unknown algorithm",
            ),
            (
                SSD.replace("</ssd:System>", "</ssd:Systen>"),
                "x.ssp/SystemStructure.ssd:",
            ),
        ];
        for (text, want) in cases {
            let e = format!("{:#}", scenario(&text).unwrap_err());
            assert!(e.starts_with(want), "want {want}\n got {e}");
            assert!(!e.contains('\n'), "{e}");
        }
    }

    #[test]
    fn what_is_written_reads_back() {
        let ssd = Ssd {
            name: "n".into(),
            description: Some("a <b> & \"c\"".into()),
            system: "n".into(),
            components: vec![Component {
                name: "ins".into(),
                source: "resources/ins.fmu".into(),
                connectors: vec![Connector {
                    name: "alt_ref".into(),
                    kind: ConnectorKind::Input,
                    ty: Some(ConnectorType::Real(Some("m".into()))),
                }],
                parameters: vec![
                    Parameter {
                        name: "lat0".into(),
                        value: ParamValue::Float(0.899_016_741_506_000_1),
                        note: Some("a -- note -".into()),
                        at: None,
                    },
                    Parameter {
                        name: "seed".into(),
                        value: ParamValue::Integer(-3),
                        note: None,
                        at: None,
                    },
                    Parameter {
                        name: "imu_grade".into(),
                        value: ParamValue::Str("x\"<".into()),
                        note: None,
                        at: None,
                    },
                ],
                at: None,
            }],
            connections: vec![],
            system_parameters: vec![],
            start_time: Some(0.0),
            stop_time: Some(3600.0),
            fly: FlyAnnotation {
                step: Some(0.01),
                output_interval: Some(1.0),
                algorithm: Some(Algorithm::GaussSeidel),
            },
            at: None,
        };
        let text = ssd_xml(&ssd).unwrap();
        assert!(text.contains("<ssc:Unit name=\"m\"><ssc:BaseUnit m=\"1\"/></ssc:Unit>"));
        assert!(text.contains("<!-- a - - note -  -->"), "{text}");
        let mut none = |e: &str| -> Result<String> { bail!("no {e}") };
        let back = parse_ssd(&text, Path::new("f"), &mut none).unwrap();
        let strip = |mut s: Ssd| {
            s.at = None;
            for c in &mut s.components {
                c.at = None;
                for p in &mut c.parameters {
                    p.at = None;
                    p.note = None;
                }
            }
            s
        };
        let mut want = ssd.clone();
        want.components[0].parameters[0].note = None;
        assert_eq!(strip(back), want);
    }
}
