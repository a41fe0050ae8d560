//! The co-simulation master: any number of FMI 2.0 Co-Simulation FMUs, coupled output → input
//! (every communication step) and output → parameter (once, at initialization), stepped at a
//! fixed communication step by Gauss–Seidel or Jacobi.
//!
//! Everything that can be checked without running is checked in [`Master::new`] (names, types,
//! causalities, algebraic loops, the time grid), so that [`Master::run`] only talks to the FMUs:
//! the step loop works on value references resolved once and on preallocated buffers, with one
//! `fmi2SetXXX` and one `fmi2GetXXX` call per FMU and type per step, and allocates nothing.

use std::collections::{HashMap, HashSet};
use std::ffi::CString;
use std::fmt;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, anyhow, bail};
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::{Causality, ScalarVariable, ScalarVariableElement, Variability};
use fmi::fmi2::{Fmi2Error, Fmi2Res};
use fmi::traits::FmiInstance;

use crate::fmu::{Fmu, closest_names};

/// A variable of one FMU instance of a [`System`], written `instance.variable`.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct VarRef {
    pub fmu: String,
    pub var: String,
}

impl VarRef {
    pub fn new(fmu: impl Into<String>, var: impl Into<String>) -> VarRef {
        VarRef {
            fmu: fmu.into(),
            var: var.into(),
        }
    }

    /// Splits at the first dot: instance names have none, while variable names may (Modelica
    /// tools export `body.r[1]`).
    pub fn parse(s: &str) -> Result<VarRef> {
        match s.split_once('.') {
            Some((fmu, var)) if !fmu.trim().is_empty() && !var.trim().is_empty() => {
                Ok(VarRef::new(fmu.trim(), var.trim()))
            }
            _ => bail!("\"{s}\" is not of the form INSTANCE.VARIABLE"),
        }
    }
}

impl fmt::Display for VarRef {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "{}.{}", self.fmu, self.var)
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

#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    pub from: VarRef,
    pub to: VarRef,
    pub kind: Kind,
}

/// The FMUs, how they are wired and what is set on them; checked when a [`Master`] is made.
#[derive(Default)]
pub struct System {
    /// Instance name and FMU, in the order that breaks ties of the step order.
    pub fmus: Vec<(String, Fmu)>,
    pub connections: Vec<Connection>,
    /// Values set after instantiation, before initialization (parameters and start values).
    pub parameters: Vec<(VarRef, String)>,
    /// What [`Master::run`] hands to `on_output`; `None`: every output of every FMU, in system
    /// and then model-description order.
    pub record: Option<Vec<VarRef>>,
}

impl System {
    pub fn new() -> System {
        System::default()
    }

    /// Adds an FMU under an instance name (unique, without dots since `a.b` names variables).
    pub fn add_fmu(&mut self, name: impl Into<String>, fmu: Fmu) -> Result<()> {
        let name = name.into();
        if name.is_empty() || name.contains('.') || name.contains(char::is_whitespace) {
            bail!("instance name \"{name}\" must be non-empty, without dots or spaces");
        }
        if self.fmus.iter().any(|(n, _)| *n == name) {
            bail!("two FMUs are named \"{name}\"");
        }
        self.fmus.push((name, fmu));
        Ok(())
    }

    fn index(&self, name: &str) -> Result<usize> {
        self.fmus
            .iter()
            .position(|(n, _)| n == name)
            .ok_or_else(|| {
                let close = closest_names(name, self.fmus.iter().map(|(n, _)| n.as_str()));
                let known: Vec<&str> = self.fmus.iter().map(|(n, _)| n.as_str()).collect();
                if close.is_empty() {
                    anyhow!(
                        "unknown FMU instance \"{name}\" (instances: {})",
                        known.join(", ")
                    )
                } else {
                    anyhow!(
                        "unknown FMU instance \"{name}\" (did you mean {})",
                        close.join(", ")
                    )
                }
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
            .get_model_variables()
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
            bail!(
                "no output x of {from} has a matching {} x{suffix} in {to}",
                if kind == Kind::Input {
                    "input"
                } else {
                    "parameter"
                }
            );
        }
        let n = new.len();
        self.connections.extend(new);
        Ok(n)
    }

    /// Sets `target` (`A.p`) from its text, parsed by the variable's type, before initialization.
    pub fn set(&mut self, target: &str, value: &str) -> Result<()> {
        self.parameters
            .push((VarRef::parse(target)?, value.to_owned()));
        Ok(())
    }

    fn variable(&self, r: &VarRef) -> Result<(usize, &ScalarVariable)> {
        let i = self.index(&r.fmu).with_context(|| r.to_string())?;
        let v = self.fmus[i]
            .1
            .variable(&r.var)
            .with_context(|| r.to_string())?;
        Ok((i, v))
    }
}

/// How the FMUs are advanced over one communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// Sequential: each FMU sees the outputs its sources have just computed for the end of the
    /// step. Exact for feed-forward chains; algebraic loops are refused.
    #[default]
    GaussSeidel,
    /// Parallel: every FMU sees its sources' outputs from the start of the step (one step of
    /// lag on every connection); loops are allowed.
    Jacobi,
}

impl std::str::FromStr for Algorithm {
    type Err = String;
    fn from_str(s: &str) -> Result<Algorithm, String> {
        match s {
            "gauss-seidel" => Ok(Algorithm::GaussSeidel),
            "jacobi" => Ok(Algorithm::Jacobi),
            _ => Err(format!(
                "unknown algorithm \"{s}\" (valid: gauss-seidel, jacobi)"
            )),
        }
    }
}

impl fmt::Display for Algorithm {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(match self {
            Algorithm::GaussSeidel => "gauss-seidel",
            Algorithm::Jacobi => "jacobi",
        })
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    pub start_time: f64,
    pub stop_time: f64,
    /// Communication step h; the communication points are start + i·h (computed, not summed,
    /// so that a long run stays on the grid), the last one clipped to the stop time.
    pub step: f64,
    pub algorithm: Algorithm,
    /// Time between two calls of `on_output`, an integer multiple of `step`; `None`: every
    /// step. The start and the stop time are always reported.
    pub output_interval: Option<f64>,
    /// `loggingOn` passed to every FMU.
    pub logging: bool,
}

impl Options {
    pub fn new(stop_time: f64, step: f64) -> Options {
        Options {
            start_time: 0.0,
            stop_time,
            step,
            algorithm: Algorithm::GaussSeidel,
            output_interval: None,
            logging: false,
        }
    }

    /// The number of steps and the number of steps between reports.
    pub fn grid(&self) -> Result<(usize, usize)> {
        let h = self.step;
        if !(h > 0.0 && h.is_finite()) {
            bail!("the step must be > 0, got {h}");
        }
        if !self.start_time.is_finite() {
            bail!("the start time must be finite, got {}", self.start_time);
        }
        if !(self.stop_time > self.start_time && self.stop_time.is_finite()) {
            bail!(
                "the stop time must be > the start time {}, got {}",
                self.start_time,
                self.stop_time
            );
        }
        let span = self.stop_time - self.start_time;
        let steps = ((span / h) - 1e-9).ceil().max(1.0);
        if steps > 1e15 {
            bail!("{steps} steps of {h} are too many");
        }
        let every = match self.output_interval {
            None => 1,
            Some(dt) => {
                let k = (dt / h).round();
                if !(dt > 0.0 && dt.is_finite() && k >= 1.0 && (k * h - dt).abs() <= 1e-9 * dt) {
                    bail!("the output interval {dt} is not an integer multiple of the step {h}");
                }
                k as usize
            }
        };
        Ok((steps as usize, every))
    }
}

/// A value as the FMU holds it.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// The recorded variables at one communication point; the names are `instance.variable`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Outputs {
    names: Vec<String>,
    values: Vec<Value>,
}

impl Outputs {
    pub fn names(&self) -> &[String] {
        &self.names
    }
    pub fn values(&self) -> &[Value] {
        &self.values
    }
    pub fn get(&self, name: &str) -> Option<&Value> {
        let i = self.names.iter().position(|n| n == name)?;
        Some(&self.values[i])
    }
    /// A Real by name; `None` for an unknown name or another type.
    pub fn real(&self, name: &str) -> Option<f64> {
        match self.get(name)? {
            Value::Real(x) => Some(*x),
            _ => None,
        }
    }
}

/// What a finished run did.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    /// Communication steps completed (each steps every FMU once).
    pub steps: usize,
    pub end_time: f64,
    /// Calls of `on_output`.
    pub outputs: usize,
    /// Wall-clock time from instantiation to termination.
    pub elapsed: Duration,
}

/// The scalar types the step loop moves, each with its own buffer and FMI calls.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Ty {
    Real,
    Integer,
    Boolean,
    String,
}

fn type_of(v: &ScalarVariable) -> Ty {
    match v.elem {
        ScalarVariableElement::Real(_) => Ty::Real,
        ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration => Ty::Integer,
        ScalarVariableElement::Boolean(_) => Ty::Boolean,
        ScalarVariableElement::String => Ty::String,
    }
}

/// The latest values of every output some input reads, one slice per FMU and type.
#[derive(Default)]
struct Buffers {
    real: Vec<f64>,
    integer: Vec<i32>,
    boolean: Vec<i32>,
}

/// One FMI scalar type: its buffer and its batch get/set calls.
trait Access {
    type T: Copy + Default;
    const GET: &'static str;
    const SET: &'static str;
    fn buffer(b: &Buffers) -> &[Self::T];
    fn buffer_mut(b: &mut Buffers) -> &mut Vec<Self::T>;
    fn get(i: &mut InstanceCS, vrs: &[u32], out: &mut [Self::T]) -> Result<Fmi2Res, Fmi2Error>;
    fn set(i: &mut InstanceCS, vrs: &[u32], vals: &[Self::T]) -> Result<Fmi2Res, Fmi2Error>;
    fn value(x: Self::T) -> Value;
}

struct Reals;
struct Integers;
struct Booleans;

impl Access for Reals {
    type T = f64;
    const GET: &'static str = "fmi2GetReal";
    const SET: &'static str = "fmi2SetReal";
    fn buffer(b: &Buffers) -> &[f64] {
        &b.real
    }
    fn buffer_mut(b: &mut Buffers) -> &mut Vec<f64> {
        &mut b.real
    }
    fn get(i: &mut InstanceCS, vrs: &[u32], out: &mut [f64]) -> Result<Fmi2Res, Fmi2Error> {
        i.get_real(vrs, out)
    }
    fn set(i: &mut InstanceCS, vrs: &[u32], vals: &[f64]) -> Result<Fmi2Res, Fmi2Error> {
        i.set_real(vrs, vals)
    }
    fn value(x: f64) -> Value {
        Value::Real(x)
    }
}

impl Access for Integers {
    type T = i32;
    const GET: &'static str = "fmi2GetInteger";
    const SET: &'static str = "fmi2SetInteger";
    fn buffer(b: &Buffers) -> &[i32] {
        &b.integer
    }
    fn buffer_mut(b: &mut Buffers) -> &mut Vec<i32> {
        &mut b.integer
    }
    fn get(i: &mut InstanceCS, vrs: &[u32], out: &mut [i32]) -> Result<Fmi2Res, Fmi2Error> {
        i.get_integer(vrs, out)
    }
    fn set(i: &mut InstanceCS, vrs: &[u32], vals: &[i32]) -> Result<Fmi2Res, Fmi2Error> {
        i.set_integer(vrs, vals)
    }
    fn value(x: i32) -> Value {
        Value::Integer(x)
    }
}

impl Access for Booleans {
    type T = i32;
    const GET: &'static str = "fmi2GetBoolean";
    const SET: &'static str = "fmi2SetBoolean";
    fn buffer(b: &Buffers) -> &[i32] {
        &b.boolean
    }
    fn buffer_mut(b: &mut Buffers) -> &mut Vec<i32> {
        &mut b.boolean
    }
    fn get(i: &mut InstanceCS, vrs: &[u32], out: &mut [i32]) -> Result<Fmi2Res, Fmi2Error> {
        i.get_boolean(vrs, out)
    }
    fn set(i: &mut InstanceCS, vrs: &[u32], vals: &[i32]) -> Result<Fmi2Res, Fmi2Error> {
        i.set_boolean(vrs, vals)
    }
    fn value(x: i32) -> Value {
        Value::Boolean(x != 0)
    }
}

/// The `fmi` status of a call as a result; a failure names the instance, the call and the time.
#[inline]
fn check(r: Result<Fmi2Res, Fmi2Error>, fmu: &str, call: &str, t: f64) -> Result<()> {
    match r {
        Ok(Fmi2Res::OK | Fmi2Res::Warning) => Ok(()),
        Ok(Fmi2Res::Pending) => Err(failure(
            fmu,
            call,
            t,
            "Pending (asynchronous steps are not supported)",
        )),
        Err(e) => Err(failure(fmu, call, t, &e.to_string())),
    }
}

#[cold]
fn failure(fmu: &str, call: &str, t: f64, status: &str) -> anyhow::Error {
    anyhow!("{fmu}: {call} at t = {t} returned {status}")
}

/// One type's traffic of one FMU in the step loop.
struct Port<A: Access> {
    /// Outputs read after each step into the shared buffer at `offset..offset + get.len()`.
    get: Vec<u32>,
    offset: usize,
    /// Inputs set before each step, from these indices of the shared buffer.
    set: Vec<u32>,
    source: Vec<usize>,
    values: Vec<A::T>,
    /// `Some(i)` when `source` is `i, i + 1, …`: the inputs are set straight from the buffer.
    run_start: Option<usize>,
}

impl<A: Access> Default for Port<A> {
    fn default() -> Self {
        Port {
            get: Vec::new(),
            offset: 0,
            set: Vec::new(),
            source: Vec::new(),
            values: Vec::new(),
            run_start: None,
        }
    }
}

impl<A: Access> Port<A> {
    fn add_input(&mut self, vr: u32, source: usize) {
        self.set.push(vr);
        self.source.push(source);
        self.values.push(A::T::default());
        let first = self.source[0];
        let contiguous = self.source.iter().enumerate().all(|(k, &s)| s == first + k);
        self.run_start = contiguous.then_some(first);
    }

    #[inline]
    fn push(&mut self, inst: &mut InstanceCS, b: &Buffers, fmu: &str, t: f64) -> Result<()> {
        if self.set.is_empty() {
            return Ok(());
        }
        let buffer = A::buffer(b);
        let values = match self.run_start {
            Some(i) => &buffer[i..i + self.set.len()],
            None => {
                for (v, &s) in self.values.iter_mut().zip(&self.source) {
                    *v = buffer[s];
                }
                &self.values
            }
        };
        check(A::set(inst, &self.set, values), fmu, A::SET, t)
    }

    #[inline]
    fn pull(&self, inst: &mut InstanceCS, b: &mut Buffers, fmu: &str, t: f64) -> Result<()> {
        if self.get.is_empty() {
            return Ok(());
        }
        let out = &mut A::buffer_mut(b)[self.offset..self.offset + self.get.len()];
        check(A::get(inst, &self.get, out), fmu, A::GET, t)
    }
}

/// One type's recorded variables of one FMU: value references and their columns in [`Outputs`].
struct Recorded<A: Access> {
    vrs: Vec<u32>,
    columns: Vec<usize>,
    values: Vec<A::T>,
}

impl<A: Access> Default for Recorded<A> {
    fn default() -> Self {
        Recorded {
            vrs: Vec::new(),
            columns: Vec::new(),
            values: Vec::new(),
        }
    }
}

impl<A: Access> Recorded<A> {
    fn add(&mut self, vr: u32, column: usize) {
        self.vrs.push(vr);
        self.columns.push(column);
        self.values.push(A::T::default());
    }

    fn read(&mut self, inst: &mut InstanceCS, out: &mut Outputs, fmu: &str, t: f64) -> Result<()> {
        if self.vrs.is_empty() {
            return Ok(());
        }
        check(A::get(inst, &self.vrs, &mut self.values), fmu, A::GET, t)?;
        for (&c, &x) in self.columns.iter().zip(&self.values) {
            out.values[c] = A::value(x);
        }
        Ok(())
    }
}

/// The per-FMU plan of the step loop and of the reports.
#[derive(Default)]
struct Unit {
    name: String,
    real: Port<Reals>,
    integer: Port<Integers>,
    boolean: Port<Booleans>,
    rec_real: Recorded<Reals>,
    rec_integer: Recorded<Integers>,
    rec_boolean: Recorded<Booleans>,
    rec_string: Vec<(u32, usize)>,
}

impl Unit {
    #[inline]
    fn push(&mut self, inst: &mut InstanceCS, b: &Buffers, t: f64) -> Result<()> {
        self.real.push(inst, b, &self.name, t)?;
        self.integer.push(inst, b, &self.name, t)?;
        self.boolean.push(inst, b, &self.name, t)
    }

    #[inline]
    fn pull(&self, inst: &mut InstanceCS, b: &mut Buffers, t: f64) -> Result<()> {
        self.real.pull(inst, b, &self.name, t)?;
        self.integer.pull(inst, b, &self.name, t)?;
        self.boolean.pull(inst, b, &self.name, t)
    }

    #[inline]
    fn step(&self, inst: &InstanceCS, t: f64, h: f64) -> Result<()> {
        match inst.do_step(t, h, true) {
            Ok(Fmi2Res::OK | Fmi2Res::Warning) => Ok(()),
            r => Err(step_failure(&self.name, t, h, r)),
        }
    }

    fn record(&mut self, inst: &mut InstanceCS, out: &mut Outputs, t: f64) -> Result<()> {
        self.rec_real.read(inst, out, &self.name, t)?;
        self.rec_integer.read(inst, out, &self.name, t)?;
        self.rec_boolean.read(inst, out, &self.name, t)?;
        for &(vr, c) in &self.rec_string {
            out.values[c] = Value::String(get_one_string(inst, vr, &self.name, t)?);
        }
        Ok(())
    }
}

#[cold]
fn step_failure(fmu: &str, t: f64, h: f64, r: Result<Fmi2Res, Fmi2Error>) -> anyhow::Error {
    let status = match r {
        Ok(Fmi2Res::Pending) => "Pending (asynchronous steps are not supported)".to_owned(),
        Ok(_) => "OK".to_owned(),
        Err(e) => e.to_string(),
    };
    anyhow!("{fmu}: fmi2DoStep at t = {t} (step {h}) returned {status}")
}

fn get_one_string(inst: &mut InstanceCS, vr: u32, fmu: &str, t: f64) -> Result<String> {
    let mut s = [CString::default()];
    inst.get_string(&[vr], &mut s)
        .map_err(|e| failure(fmu, "fmi2GetString", t, &e.to_string()))?;
    Ok(s[0].to_string_lossy().into_owned())
}

fn get_one(inst: &mut InstanceCS, vr: u32, ty: Ty, fmu: &str, t: f64) -> Result<Value> {
    let vrs = [vr];
    Ok(match ty {
        Ty::Real => {
            let mut x = [0.0];
            check(inst.get_real(&vrs, &mut x), fmu, "fmi2GetReal", t)?;
            Value::Real(x[0])
        }
        Ty::Integer => {
            let mut x = [0];
            check(inst.get_integer(&vrs, &mut x), fmu, "fmi2GetInteger", t)?;
            Value::Integer(x[0])
        }
        Ty::Boolean => {
            let mut x = [0];
            check(inst.get_boolean(&vrs, &mut x), fmu, "fmi2GetBoolean", t)?;
            Value::Boolean(x[0] != 0)
        }
        Ty::String => Value::String(get_one_string(inst, vr, fmu, t)?),
    })
}

fn set_one(inst: &mut InstanceCS, vr: u32, v: &Value, fmu: &str, t: f64) -> Result<()> {
    let vrs = [vr];
    match v {
        Value::Real(x) => check(inst.set_real(&vrs, &[*x]), fmu, "fmi2SetReal", t),
        Value::Integer(x) => check(inst.set_integer(&vrs, &[*x]), fmu, "fmi2SetInteger", t),
        Value::Boolean(x) => check(
            inst.set_boolean(&vrs, &[i32::from(*x)]),
            fmu,
            "fmi2SetBoolean",
            t,
        ),
        Value::String(s) => {
            let s = CString::new(s.as_str()).map_err(|_| anyhow!("{fmu}: string with NUL"))?;
            inst.set_string(&vrs, &[s])
                .map_err(|e| failure(fmu, "fmi2SetString", t, &e.to_string()))
        }
    }
}

/// Sets a connection's target from its source, one value: initialization is not the hot loop.
fn copy_at_init(insts: &mut [InstanceCS], units: &[Unit], l: &Link, t: f64) -> Result<()> {
    let v = get_one(&mut insts[l.from], l.from_vr, l.ty, &units[l.from].name, t)?;
    set_one(&mut insts[l.to], l.to_vr, &v, &units[l.to].name, t)
        .with_context(|| format!("cannot initialize {}", l.label))
}

/// A value from its text, by the variable's type.
fn parse_value(v: &ScalarVariable, text: &str) -> Result<Value> {
    let t = text.trim();
    Ok(match type_of(v) {
        Ty::Real => Value::Real(
            t.parse()
                .map_err(|_| anyhow!("\"{text}\" is not a number"))?,
        ),
        Ty::Integer => Value::Integer(
            t.parse()
                .map_err(|_| anyhow!("\"{text}\" is not an integer"))?,
        ),
        Ty::Boolean => Value::Boolean(match t {
            "true" | "1" => true,
            "false" | "0" => false,
            _ => bail!("\"{text}\" is not true or false"),
        }),
        Ty::String => {
            if text.contains('\0') {
                bail!("a string cannot hold NUL");
            }
            Value::String(text.to_owned())
        }
    })
}

/// A connection with its ends resolved.
struct Link {
    from: usize,
    from_vr: u32,
    to: usize,
    to_vr: u32,
    ty: Ty,
    /// `a.x -> b.u`, for cycles.
    label: String,
}

/// The FMUs in an order where every edge goes forward, ties broken by index; or the text of a
/// cycle, `a.x -> b.u -> b.y -> a.u`.
fn topological(n: usize, edges: &[&Link]) -> std::result::Result<Vec<usize>, String> {
    let mut indegree = vec![0usize; n];
    for e in edges {
        indegree[e.to] += 1;
    }
    let mut done = vec![false; n];
    let mut order = Vec::with_capacity(n);
    while let Some(next) = (0..n).find(|&i| !done[i] && indegree[i] == 0) {
        done[next] = true;
        order.push(next);
        for e in edges.iter().filter(|e| e.from == next) {
            indegree[e.to] -= 1;
        }
    }
    if order.len() == n {
        return Ok(order);
    }
    // Every node left has an incoming edge from a node left: walking those edges backwards
    // must come round to a node already seen, which closes a cycle.
    let start = (0..n).find(|&i| !done[i]).expect("a node is left");
    let mut path: Vec<&Link> = Vec::new();
    let mut seen = vec![None; n];
    let mut node = start;
    loop {
        seen[node] = Some(path.len());
        let e = edges
            .iter()
            .find(|e| e.to == node && !done[e.from])
            .expect("a node left has an incoming edge from a node left");
        path.push(e);
        node = e.from;
        if let Some(at) = seen[node] {
            let mut cycle: Vec<&Link> = path[at..].iter().rev().copied().collect();
            let first = (0..cycle.len()).min_by_key(|&i| cycle[i].from).unwrap_or(0);
            cycle.rotate_left(first);
            let labels: Vec<&str> = cycle.iter().map(|e| e.label.as_str()).collect();
            return Err(labels.join(" -> "));
        }
    }
}

/// A checked system, ready to run (any number of times: every run instantiates afresh).
pub struct Master<'a> {
    system: &'a System,
    options: Options,
    steps: usize,
    every: usize,
    units: Vec<Unit>,
    /// Gauss–Seidel: a topological order of the input connections; Jacobi: system order.
    step_order: Vec<usize>,
    /// The order in which the FMUs leave initialization mode: sources of parameter (and, when
    /// possible, input) connections first.
    init_order: Vec<usize>,
    /// Values set before initialization, per FMU.
    starts: Vec<(usize, u32, Value, String)>,
    inputs: Vec<Link>,
    parameters: Vec<Link>,
    buffers: Buffers,
    outputs: Outputs,
}

impl<'a> Master<'a> {
    /// Resolves and checks the whole system: unknown FMUs and variables (with suggestions),
    /// causalities, types, doubly connected targets, algebraic loops, the time grid.
    pub fn new(system: &'a System, options: Options) -> Result<Master<'a>> {
        let (steps, every) = options.grid()?;
        let n = system.fmus.len();
        if n == 0 {
            bail!("the system has no FMU");
        }
        let mut inputs = Vec::new();
        let mut parameters = Vec::new();
        let mut targets: HashMap<(usize, Ty, u32), &VarRef> = HashMap::new();
        for c in &system.connections {
            let (from, fv) = system.variable(&c.from)?;
            let (to, tv) = system.variable(&c.to)?;
            let label = format!("{} -> {}", c.from, c.to);
            let source_ok = match c.kind {
                Kind::Input => fv.causality == Causality::Output,
                Kind::Parameter => matches!(
                    fv.causality,
                    Causality::Output | Causality::Parameter | Causality::CalculatedParameter
                ),
            };
            if !source_ok {
                bail!(
                    "{label}: {} is not an output (causality {})",
                    c.from,
                    fv.causality
                );
            }
            match c.kind {
                Kind::Input if tv.causality != Causality::Input => {
                    bail!(
                        "{label}: {} is not an input (causality {})",
                        c.to,
                        tv.causality
                    )
                }
                Kind::Parameter
                    if tv.causality != Causality::Parameter
                        || tv.variability == Some(Variability::Constant) =>
                {
                    bail!(
                        "{label}: {} is not a settable parameter (causality {})",
                        c.to,
                        tv.causality
                    )
                }
                _ => {}
            }
            let ty = type_of(fv);
            if ty != type_of(tv) {
                bail!(
                    "{label}: {} is {} but {} is {}",
                    c.from,
                    crate::fmu::type_name(fv),
                    c.to,
                    crate::fmu::type_name(tv)
                );
            }
            if c.kind == Kind::Input && ty == Ty::String {
                bail!("{label}: String inputs cannot be connected");
            }
            if let Some(first) = targets.insert((to, ty, tv.value_reference), &c.from) {
                bail!(
                    "{} is connected twice: from {first} and from {}",
                    c.to,
                    c.from
                );
            }
            let link = Link {
                from,
                from_vr: fv.value_reference,
                to,
                to_vr: tv.value_reference,
                ty,
                label,
            };
            match c.kind {
                Kind::Input => inputs.push(link),
                Kind::Parameter => parameters.push(link),
            }
        }

        let mut starts = Vec::new();
        for (r, text) in &system.parameters {
            let (i, v) = system.variable(r)?;
            if matches!(
                v.causality,
                Causality::Output | Causality::CalculatedParameter | Causality::Independent
            ) || v.variability == Some(Variability::Constant)
            {
                bail!("{r} cannot be set (causality {})", v.causality);
            }
            if let Some(from) = targets.get(&(i, type_of(v), v.value_reference)) {
                bail!("{r} is both set and connected from {from}");
            }
            let value = parse_value(v, text).with_context(|| format!("{r} = {text}"))?;
            starts.push((i, v.value_reference, value, r.to_string()));
        }

        let input_edges: Vec<&Link> = inputs.iter().collect();
        let step_order = match options.algorithm {
            Algorithm::GaussSeidel => topological(n, &input_edges).map_err(|cycle| {
                anyhow!(
                    "algebraic loop: {cycle} (Gauss–Seidel needs an order in which every FMU \
                     comes after its sources; use the Jacobi algorithm or break the loop)"
                )
            })?,
            Algorithm::Jacobi => (0..n).collect(),
        };
        let param_edges: Vec<&Link> = parameters.iter().collect();
        let all_edges: Vec<&Link> = parameters.iter().chain(&inputs).collect();
        let init_order = match topological(n, &all_edges) {
            Ok(order) => order,
            Err(_) => topological(n, &param_edges)
                .map_err(|cycle| anyhow!("parameter connections form a cycle: {cycle}"))?,
        };

        // The shared buffers: each FMU reads the outputs that feed inputs into its own slice.
        let mut units: Vec<Unit> = system
            .fmus
            .iter()
            .map(|(name, _)| Unit {
                name: name.clone(),
                ..Unit::default()
            })
            .collect();
        // Value references are unique per type only (FMI 2.0 §2.2.7), hence the type in the keys.
        let mut slot: HashMap<(usize, Ty, u32), usize> = HashMap::new();
        for l in &inputs {
            let get = match l.ty {
                Ty::Real => &mut units[l.from].real.get,
                Ty::Integer => &mut units[l.from].integer.get,
                Ty::Boolean => &mut units[l.from].boolean.get,
                Ty::String => unreachable!("refused above"),
            };
            if let std::collections::hash_map::Entry::Vacant(e) =
                slot.entry((l.from, l.ty, l.from_vr))
            {
                e.insert(get.len());
                get.push(l.from_vr);
            }
        }
        let mut buffers = Buffers::default();
        for u in &mut units {
            u.real.offset = buffers.real.len();
            buffers.real.resize(u.real.offset + u.real.get.len(), 0.0);
            u.integer.offset = buffers.integer.len();
            buffers
                .integer
                .resize(u.integer.offset + u.integer.get.len(), 0);
            u.boolean.offset = buffers.boolean.len();
            buffers
                .boolean
                .resize(u.boolean.offset + u.boolean.get.len(), 0);
        }
        for l in &inputs {
            let at = slot[&(l.from, l.ty, l.from_vr)];
            match l.ty {
                Ty::Real => {
                    let src = units[l.from].real.offset + at;
                    units[l.to].real.add_input(l.to_vr, src);
                }
                Ty::Integer => {
                    let src = units[l.from].integer.offset + at;
                    units[l.to].integer.add_input(l.to_vr, src);
                }
                Ty::Boolean => {
                    let src = units[l.from].boolean.offset + at;
                    units[l.to].boolean.add_input(l.to_vr, src);
                }
                Ty::String => unreachable!("refused above"),
            }
        }

        let recorded: Vec<VarRef> = match &system.record {
            Some(r) => r.clone(),
            None => system
                .fmus
                .iter()
                .flat_map(|(name, fmu)| {
                    fmu.outputs()
                        .into_iter()
                        .map(move |v| VarRef::new(name, &v.name))
                })
                .collect(),
        };
        let mut outputs = Outputs::default();
        for (column, r) in recorded.iter().enumerate() {
            let (i, v) = system.variable(r)?;
            let vr = v.value_reference;
            let u = &mut units[i];
            let value = match type_of(v) {
                Ty::Real => {
                    u.rec_real.add(vr, column);
                    Value::Real(0.0)
                }
                Ty::Integer => {
                    u.rec_integer.add(vr, column);
                    Value::Integer(0)
                }
                Ty::Boolean => {
                    u.rec_boolean.add(vr, column);
                    Value::Boolean(false)
                }
                Ty::String => {
                    u.rec_string.push((vr, column));
                    Value::String(String::new())
                }
            };
            outputs.names.push(r.to_string());
            outputs.values.push(value);
        }

        Ok(Master {
            system,
            options,
            steps,
            every,
            units,
            step_order,
            init_order,
            starts,
            inputs,
            parameters,
            buffers,
            outputs,
        })
    }

    /// The names of what `on_output` receives, `instance.variable`: the CSV header.
    pub fn columns(&self) -> &[String] {
        &self.outputs.names
    }

    pub fn options(&self) -> &Options {
        &self.options
    }

    /// Instantiates, initializes and steps the system from start to stop, calling `on_output`
    /// at the start, every output interval and at the stop time.
    ///
    /// Initialization: all FMUs are instantiated, given their [`System::parameters`] and put
    /// in initialization mode; then, in an order where sources come first, each FMU gets its
    /// connected parameters and inputs from its sources' current outputs, and leaves
    /// initialization mode.
    ///
    /// Each step from t to t + h under Gauss–Seidel visits the FMUs in topological order of the
    /// input connections; every FMU sets its inputs from the current outputs of their sources,
    /// steps, and publishes its outputs. As a source always comes before its targets, an input
    /// over [t, t + h] holds the source's output *at t + h* (the newest value there is): a
    /// feed-forward chain advances in one pass with no lag. Under Jacobi every input is set
    /// from the outputs at t before any FMU steps.
    ///
    /// An FMU returning Discard, Error or Fatal stops the run with an error naming it, the call,
    /// the time and the status; what `on_output` got so far is unaffected. An error from
    /// `on_output` stops the run too.
    pub fn run(
        &mut self,
        mut on_output: impl FnMut(f64, &Outputs) -> Result<()>,
    ) -> Result<RunSummary> {
        let began = Instant::now();
        let Options {
            start_time: start,
            stop_time: stop,
            step: h,
            algorithm,
            logging,
            ..
        } = self.options;
        let mut insts: Vec<InstanceCS> = Vec::with_capacity(self.units.len());
        for (name, fmu) in &self.system.fmus {
            let inst = fmu
                .import
                .instantiate_cs(name, false, logging)
                .map_err(|e| anyhow!("{name}: fmi2Instantiate failed: {e}"))?;
            insts.push(inst);
        }
        for (i, vr, value, what) in &self.starts {
            set_one(&mut insts[*i], *vr, value, &self.units[*i].name, start)
                .with_context(|| format!("cannot set {what}"))?;
        }
        for (u, inst) in self.units.iter().zip(&mut insts) {
            check(
                FmiInstance::enter_initialization_mode(inst, None, start, Some(stop)),
                &u.name,
                "fmi2SetupExperiment/fmi2EnterInitializationMode",
                start,
            )?;
        }
        let mut initialized = vec![false; insts.len()];
        for &j in &self.init_order {
            for l in self.parameters.iter().filter(|l| l.to == j) {
                debug_assert!(initialized[l.from], "the init order puts sources first");
                copy_at_init(&mut insts, &self.units, l, start)?;
            }
            // Inside a loop (Jacobi) a source may still be in initialization mode: it then
            // gives the value computed from what it has been set so far.
            for l in self.inputs.iter().filter(|l| l.to == j) {
                copy_at_init(&mut insts, &self.units, l, start)?;
            }
            check(
                FmiInstance::exit_initialization_mode(&mut insts[j]),
                &self.units[j].name,
                "fmi2ExitInitializationMode",
                start,
            )?;
            initialized[j] = true;
        }
        for (u, inst) in self.units.iter().zip(&mut insts) {
            u.pull(inst, &mut self.buffers, start)?;
        }
        let mut reported = 0;
        self.report(&mut insts, start)?;
        on_output(start, &self.outputs)?;
        reported += 1;

        let mut t = start;
        let mut until_output = self.every;
        for i in 1..=self.steps {
            let t1 = if i == self.steps {
                stop
            } else {
                start + i as f64 * h
            };
            let dt = t1 - t;
            match algorithm {
                Algorithm::GaussSeidel => {
                    for &j in &self.step_order {
                        let (u, inst) = (&mut self.units[j], &mut insts[j]);
                        u.push(inst, &self.buffers, t)?;
                        u.step(inst, t, dt)?;
                        u.pull(inst, &mut self.buffers, t1)?;
                    }
                }
                Algorithm::Jacobi => {
                    for (u, inst) in self.units.iter_mut().zip(&mut insts) {
                        u.push(inst, &self.buffers, t)?;
                    }
                    for (u, inst) in self.units.iter().zip(&insts) {
                        u.step(inst, t, dt)?;
                    }
                    for (u, inst) in self.units.iter().zip(&mut insts) {
                        u.pull(inst, &mut self.buffers, t1)?;
                    }
                }
            }
            t = t1;
            until_output -= 1;
            if until_output == 0 || i == self.steps {
                until_output = self.every;
                self.report(&mut insts, t)?;
                on_output(t, &self.outputs)?;
                reported += 1;
            }
        }
        for (u, inst) in self.units.iter().zip(&mut insts) {
            check(FmiInstance::terminate(inst), &u.name, "fmi2Terminate", t)?;
        }
        Ok(RunSummary {
            steps: self.steps,
            end_time: t,
            outputs: reported,
            elapsed: began.elapsed(),
        })
    }

    fn report(&mut self, insts: &mut [InstanceCS], t: f64) -> Result<()> {
        for (u, inst) in self.units.iter_mut().zip(insts) {
            u.record(inst, &mut self.outputs, t)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn link(from: usize, to: usize, label: &str) -> Link {
        Link {
            from,
            from_vr: 0,
            to,
            to_vr: 0,
            ty: Ty::Real,
            label: label.to_owned(),
        }
    }

    #[test]
    fn the_order_puts_sources_first_and_keeps_ties_in_system_order() {
        let l = [link(2, 0, "c->a"), link(0, 1, "a->b")];
        let e: Vec<&Link> = l.iter().collect();
        assert_eq!(topological(4, &e).unwrap(), [2, 0, 1, 3]);
    }

    #[test]
    fn a_cycle_is_named_from_its_first_instance() {
        let l = [
            link(3, 0, "d.x -> a.u"),
            link(1, 2, "b.y -> c.u"),
            link(2, 1, "c.x -> b.u"),
            link(0, 1, "a.x -> b.v"),
        ];
        let e: Vec<&Link> = l.iter().collect();
        assert_eq!(topological(4, &e).unwrap_err(), "b.y -> c.u -> c.x -> b.u");
        let own = [link(0, 0, "a.x -> a.u")];
        let e: Vec<&Link> = own.iter().collect();
        assert_eq!(topological(1, &e).unwrap_err(), "a.x -> a.u");
    }

    #[test]
    fn the_grid_needs_a_positive_step_and_a_whole_output_interval() {
        let mut o = Options::new(1.0, 0.1);
        assert_eq!(o.grid().unwrap(), (10, 1));
        o.output_interval = Some(0.5);
        assert_eq!(o.grid().unwrap(), (10, 5));
        o.output_interval = Some(0.25);
        assert!(o.grid().unwrap_err().to_string().contains("multiple"));
        o.output_interval = None;
        o.step = 0.0;
        assert!(o.grid().is_err());
        o.step = -1.0;
        assert!(o.grid().is_err());
        o.step = 0.3;
        assert_eq!(o.grid().unwrap(), (4, 1));
    }

    #[test]
    fn var_refs_split_at_the_first_dot() {
        assert_eq!(
            VarRef::parse("a.b.c[1]").unwrap(),
            VarRef::new("a", "b.c[1]")
        );
        assert!(VarRef::parse("a").is_err());
        assert!(VarRef::parse(".x").is_err());
    }
}
