//! `schuler export --ssp`: a prepared [`Flight`] as an [`Ssd`] (the initial state bound, see
//! [`crate::ssp`]), and `flight.ssp` of the default flight.
//!
//! Knows the scenario side ([`crate::scenario`]) and [`crate::ssp::write`]; not the reader.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow};
use cosim::model_description::{Causality, VariableKind};
use cosim::{Kind, Master, Options, Value};

use crate::scenario::prepare::Flight;
use crate::scenario::spec::{FlyScenario, FmuSource, ParamValue};
use crate::ssp::ssd::*;
use crate::ssp::write::{base_unit, write_ssp};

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
        for (r, value) in system.parameters.iter().filter(|(r, _)| r.fmu == *name) {
            set(&r.var, to_param(value), None);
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
        let mut connectors = Vec::new();
        for v in &fmu.description().model_variables {
            let kind = match v.causality {
                Causality::Output => ConnectorKind::Output,
                Causality::Input if connected.contains(v.name.as_str()) => ConnectorKind::Input,
                Causality::Input if bound.contains(v.name.as_str()) => ConnectorKind::Input,
                Causality::Parameter if bound.contains(v.name.as_str()) => ConnectorKind::Parameter,
                _ => continue,
            };
            let ty = match &v.kind {
                VariableKind::Real { attributes, .. } => Some(ConnectorType::Real(
                    attributes
                        .unit
                        .as_ref()
                        .filter(|u| base_unit(u).is_some())
                        .cloned(),
                )),
                VariableKind::Integer { .. } => Some(ConnectorType::Integer),
                VariableKind::Boolean { .. } => Some(ConnectorType::Boolean),
                VariableKind::String { .. } => Some(ConnectorType::String),
                VariableKind::Enumeration { .. } => None,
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
    let flight = Flight::prepare(&scenario)?;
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
