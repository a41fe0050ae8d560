//! The [`System`]: FMUs under instance names, how they are wired, and what is set on them.
//! Nothing here talks to an FMU; [`crate::Master::new`] checks the whole system.

use std::collections::HashSet;

use model_description::{Causality, ScalarVariable};

use crate::error::{Error, ErrorKind, Result};
use crate::fmu::Fmu;
use crate::names::{VarRef, closest_names};
use crate::value::Value;

/// Parsed here, not in [`crate::names`], which stays below the errors.
impl VarRef {
    /// Splits at the first dot: instance names have none, while variable names may (Modelica
    /// tools export `body.r[1]`).
    pub fn parse(s: &str) -> Result<VarRef> {
        match s.split_once('.') {
            Some((fmu, var)) if !fmu.trim().is_empty() && !var.trim().is_empty() => {
                Ok(VarRef::new(fmu.trim(), var.trim()))
            }
            _ => Err(ErrorKind::NotAVarRef(s.to_owned()).into()),
        }
    }
}

/// When a connection carries its value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Output → input, before every step (and once at initialization).
    Input,
    /// Output → parameter, once during initialization: the source leaves initialization mode
    /// first, then its value is set on the target, which leaves initialization mode after.
    Parameter,
}

/// A wire from an output to an input or a parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    /// The source, an output (or, for a parameter connection, a parameter).
    pub from: VarRef,
    /// The target.
    pub to: VarRef,
    /// Every step, or once.
    pub kind: Kind,
}

/// The FMUs, how they are wired and what is set on them; checked when a [`crate::Master`]
/// is made.
#[derive(Default)]
pub struct System {
    /// Instance name and FMU, in the order that breaks ties of the step order.
    pub fmus: Vec<(String, Fmu)>,
    /// The wires.
    pub connections: Vec<Connection>,
    /// Values set after instantiation, before initialization (parameters and start values),
    /// typed as the variables are: [`crate::Master::new`] refuses a value of another type.
    pub parameters: Vec<(VarRef, Value)>,
    /// What [`crate::Master::run`] hands to its callback; `None`: every output of every FMU,
    /// in system and then model-description order.
    pub record: Option<Vec<VarRef>>,
    /// FMUs stepped at every n-th communication point only ([`System::step_every`]).
    pub step_every: Vec<(String, usize)>,
}

impl System {
    /// An empty system.
    pub fn new() -> System {
        System::default()
    }

    /// A system of one FMU, every output recorded: what running an FMU alone is.
    pub fn single(name: impl Into<String>, fmu: Fmu) -> Result<System> {
        let mut s = System::new();
        s.add_fmu(name, fmu)?;
        Ok(s)
    }

    /// Adds an FMU under an instance name (unique, without dots since `a.b` names variables).
    pub fn add_fmu(&mut self, name: impl Into<String>, fmu: Fmu) -> Result<()> {
        let name = name.into();
        if name.is_empty() || name.contains('.') || name.contains(char::is_whitespace) {
            return Err(ErrorKind::InstanceName(name).into());
        }
        if self.fmus.iter().any(|(n, _)| *n == name) {
            return Err(ErrorKind::DuplicateInstance(name).into());
        }
        self.fmus.push((name, fmu));
        Ok(())
    }

    pub(crate) fn index(&self, name: &str) -> Result<usize> {
        self.fmus
            .iter()
            .position(|(n, _)| n == name)
            .ok_or_else(|| {
                Error::from(ErrorKind::UnknownInstance {
                    name: name.to_owned(),
                    suggestions: closest_names(name, self.fmus.iter().map(|(n, _)| n.as_str())),
                    known: self.fmus.iter().map(|(n, _)| n.clone()).collect(),
                })
            })
    }

    /// The FMU of an instance name; the error suggests close names.
    pub fn fmu(&self, name: &str) -> Result<&Fmu> {
        Ok(&self.fmus[self.index(name)?].1)
    }

    /// Connects `from` (`A.x`) to the input `to` (`B.u`).
    pub fn connect(&mut self, from: &str, to: &str) -> Result<()> {
        self.add_connection(from, to, Kind::Input)
    }

    /// Connects `from` (`A.x`) to the parameter `to` (`B.p`), set once at initialization.
    pub fn connect_parameter(&mut self, from: &str, to: &str) -> Result<()> {
        self.add_connection(from, to, Kind::Parameter)
    }

    fn add_connection(&mut self, from: &str, to: &str, kind: Kind) -> Result<()> {
        let (from, to) = (VarRef::parse(from)?, VarRef::parse(to)?);
        self.connections.push(Connection { from, to, kind });
        Ok(())
    }

    /// Connects every output `x` of FMU `from` to the variable `x` + `suffix` of FMU `to` when
    /// that is an input (`Kind::Input`) or a parameter (`Kind::Parameter`), skipping targets
    /// already connected: make the exceptions first. Returns the number of connections made;
    /// none at all is an error, as it is surely a mistake.
    ///
    /// `connect_by_name("truth", "ins", Kind::Input, "")` wires the IMU signals by their shared
    /// names; `connect_by_name("truth", "ins", Kind::Parameter, "0")` sets `lat0` from `lat`.
    pub fn connect_by_name(
        &mut self,
        from: &str,
        to: &str,
        kind: Kind,
        suffix: &str,
    ) -> Result<usize> {
        let wanted = match kind {
            Kind::Input => Causality::Input,
            Kind::Parameter => Causality::Parameter,
        };
        let source = self.fmu(from)?;
        let targets: HashSet<&str> = self
            .fmu(to)?
            .description()
            .model_variables
            .iter()
            .filter(|v| v.causality == wanted)
            .map(|v| v.name.as_str())
            .collect();
        let taken: HashSet<&VarRef> = self.connections.iter().map(|c| &c.to).collect();
        let mut new = Vec::new();
        for out in source.outputs() {
            let target = VarRef::new(to, format!("{}{suffix}", out.name));
            if targets.contains(target.var.as_str()) && !taken.contains(&target) {
                new.push(Connection {
                    from: VarRef::new(from, &out.name),
                    to: target,
                    kind,
                });
            }
        }
        if new.is_empty() {
            return Err(ErrorKind::NothingToConnect {
                from: from.to_owned(),
                to: to.to_owned(),
                what: match kind {
                    Kind::Input => "input",
                    Kind::Parameter => "parameter",
                },
                suffix: suffix.to_owned(),
            }
            .into());
        }
        let n = new.len();
        self.connections.extend(new);
        Ok(n)
    }

    /// Steps the FMU `instance` at every `n`-th communication point from the start (and at the
    /// stop time) only, over the `n` steps since its last, with the inputs that the last of
    /// them would give it; its outputs hold in between.
    ///
    /// This is the same run as stepping it at every point when the FMU does nothing in a step
    /// that does not end on a multiple of `n` steps (it reads no input, changes no state or
    /// output there) and what it does in the step that ends there depends only on the inputs
    /// set for it: a sampler such as a GNSS receiver at its fix interval. Its outputs are read
    /// only after it stepped (and the inputs they feed compared and set only then), and the
    /// outputs that only FMUs stepped every n-th point read are read only when one of them
    /// steps next.
    pub fn step_every(&mut self, instance: &str, n: std::num::NonZeroUsize) -> Result<()> {
        self.index(instance)?;
        self.step_every.retain(|(name, _)| name != instance);
        self.step_every.push((instance.to_owned(), n.get()));
        Ok(())
    }

    /// Sets `target` (`A.p`) to a typed value before initialization; a later setting of the
    /// same target replaces an earlier one.
    pub fn set(&mut self, target: &str, value: impl Into<Value>) -> Result<()> {
        let target = VarRef::parse(target)?;
        let value = value.into();
        match self.parameters.iter_mut().find(|(r, _)| *r == target) {
            Some(slot) => slot.1 = value,
            None => self.parameters.push((target, value)),
        }
        Ok(())
    }

    /// Sets `target` from the text a user typed, parsed by the variable's declared type; a
    /// Real may carry a unit its FMU declares for it (`"0.01 deg/h"`, [`Value::parse_for`]).
    pub fn set_text(&mut self, target: &str, text: &str) -> Result<()> {
        let r = VarRef::parse(target)?;
        let (i, v) = self.variable(&r)?;
        let value = Value::parse_for(text, v, self.fmus[i].1.description())
            .map_err(|e| e.setting(&r, text))?;
        self.set(target, value)
    }

    /// The value set on `target`, if any.
    pub fn setting(&self, target: &VarRef) -> Option<&Value> {
        self.parameters
            .iter()
            .find(|(r, _)| r == target)
            .map(|(_, v)| v)
    }

    /// The instance index and the variable a reference names; the error names both.
    pub fn variable(&self, r: &VarRef) -> Result<(usize, &ScalarVariable)> {
        let i = self.index(&r.fmu)?;
        let v = self.fmus[i]
            .1
            .variable(&r.var)
            .map_err(|e| match e.into_kind() {
                ErrorKind::UnknownVariable {
                    name, suggestions, ..
                } => Error::from(ErrorKind::UnknownVariable {
                    instance: Some(r.fmu.clone()),
                    name,
                    suggestions,
                }),
                kind => Error::from(kind),
            })?;
        Ok((i, v))
    }
}
