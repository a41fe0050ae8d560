//! One FMU instance: the state machine, argument checks and the model, in safe Rust, the same
//! for FMI 2.0 and 3.0 but for the function names of its messages ([`Names`]). It must not
//! know C pointers: the ABI files of `fmi2-export` and `fmi3-export` turn pointers into slices
//! and call these methods.

use std::path::PathBuf;

use model_description::Causality;
use serde::{Deserialize, Serialize};

use crate::model::{Context, Model};
use crate::state::{self, Mask, State};
use crate::status::{Done, Failure, Result, Severity};
use crate::values::Values;
use crate::var::{Kind, Var, VarType};

/// The log categories every FMU declares; messages of status OK go to `logEvents`.
pub const LOG_CATEGORIES: [(&str, &str); 4] = [
    (
        "logEvents",
        "Informational messages: initialization, steps, state changes",
    ),
    ("logStatusWarning", "Messages of status fmi2Warning"),
    ("logStatusError", "Messages of status fmi2Error"),
    ("logStatusFatal", "Messages of status fmi2Fatal"),
];

/// Indices into [`LOG_CATEGORIES`].
pub const CAT_EVENTS: usize = 0;
/// Also where discards go: a category of their own would change the model description.
pub const CAT_WARNING: usize = 1;
pub const CAT_ERROR: usize = 2;
pub const CAT_FATAL: usize = 3;

/// Everything that `fmi2GetFMUstate` captures and `fmi2Reset` restores.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot<M> {
    pub(crate) state: State,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) values: Values,
    /// Built at the end of initialization (or earlier, when an output is read in it).
    pub(crate) model: Option<M>,
    /// A parameter changed since `model` was built.
    pub(crate) dirty: bool,
    /// The model stepped since its outputs were last refreshed.
    pub(crate) stale_outputs: bool,
    /// The model asked to end the simulation ([`Severity::Terminate`]): `fmi2Terminated`.
    pub(crate) terminated: bool,
}

impl<M: Model> Snapshot<M> {
    pub fn instantiated() -> Snapshot<M> {
        Snapshot {
            state: State::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            values: Values::from_table(M::VARIABLES),
            model: None,
            dirty: true,
            stale_outputs: false,
            terminated: false,
        }
    }
}

pub struct Instance<M: Model> {
    pub(crate) name: String,
    pub(crate) resources: Option<PathBuf>,
    pub(crate) logging_on: bool,
    pub(crate) categories: [bool; LOG_CATEGORIES.len()],
    pub(crate) logging_on_at_instantiate: bool,
    pub(crate) core: Snapshot<M>,
    /// Per value reference, the finite range a Real input accepts after initialization, and an
    /// empty one (NaN bounds) for every other variable: the every-step `fmi2SetReal` needs two
    /// comparisons a value.
    input_ranges: Box<[[f64; 2]]>,
    /// Per value reference, [`REAL`] and its [`Model::output_group`] for a Real variable, 0
    /// for any other: the every-step `fmi2GetReal` checks a value reference and finds its
    /// group with one look.
    real_groups: Box<[u32]>,
    /// Per value reference, what the every-step Integer and Boolean calls need to know: its
    /// type, and for an Integer input its range (`None` for anything else settable or not).
    plain: Box<[Plain]>,
    /// The names of the C functions, for messages.
    names: &'static Names,
}

/// The C functions' names in the messages of an [`Instance`], one set per FMI version (each
/// version's crate supplies its own as [`crate::Version::NAMES`]).
#[derive(Debug)]
pub struct Names {
    pub set_debug_logging: &'static str,
    pub setup_experiment: &'static str,
    pub enter_initialization_mode: &'static str,
    pub exit_initialization_mode: &'static str,
    pub terminate: &'static str,
    pub reset: &'static str,
    pub get_real: &'static str,
    pub get_integer: &'static str,
    pub get_boolean: &'static str,
    pub get_string: &'static str,
    pub set_real: &'static str,
    pub set_integer: &'static str,
    pub set_boolean: &'static str,
    pub set_string: &'static str,
    pub do_step: &'static str,
    pub get_fmu_state: &'static str,
    pub set_fmu_state: &'static str,
}

/// One variable as the every-step fast paths of the Integer and Boolean calls see it.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Plain {
    Other,
    Integer,
    /// An Integer input and its range.
    IntegerInput(i32, i32),
    Boolean,
    BooleanInput,
}

/// `fmi2DoStep` accepts a communication point this close to the instance's own time, so that a
/// master accumulating `t += h` in floating point is not refused.
fn time_tolerance(t: f64, h: f64) -> f64 {
    1e-9 * (1.0 + t.abs()) + 1e-9 * h
}

impl<M: Model> Instance<M> {
    /// An instance whose messages name the C functions of `names`.
    pub fn new(
        name: String,
        resources: Option<PathBuf>,
        logging_on: bool,
        names: &'static Names,
    ) -> Instance<M> {
        Instance {
            names,
            name,
            resources,
            logging_on,
            categories: [true; LOG_CATEGORIES.len()],
            logging_on_at_instantiate: logging_on,
            core: Snapshot::instantiated(),
            input_ranges: M::VARIABLES
                .iter()
                .map(|v| match v.kind {
                    Kind::Real { min, max, .. } if v.causality == Causality::Input => {
                        [min.max(f64::MIN), max.min(f64::MAX)]
                    }
                    _ => [f64::NAN; 2],
                })
                .collect(),
            real_groups: M::VARIABLES
                .iter()
                .enumerate()
                .map(|(vr, v)| match v.kind {
                    Kind::Real { .. } => REAL | M::output_group(vr as u32),
                    _ => 0,
                })
                .collect(),
            plain: M::VARIABLES
                .iter()
                .map(|v| {
                    let input = v.causality == Causality::Input;
                    match v.kind {
                        Kind::Integer { min, max, .. } if input => Plain::IntegerInput(min, max),
                        Kind::Integer { .. } => Plain::Integer,
                        Kind::Boolean { .. } if input => Plain::BooleanInput,
                        Kind::Boolean { .. } => Plain::Boolean,
                        _ => Plain::Other,
                    }
                })
                .collect(),
        }
    }

    pub fn state(&self) -> State {
        self.core.state
    }

    pub fn time(&self) -> f64 {
        self.core.time
    }

    /// Whether the model asked to end the simulation at [`Instance::time`].
    pub fn terminated(&self) -> bool {
        self.core.terminated
    }

    pub fn values(&self) -> &Values {
        &self.core.values
    }

    pub fn set_fatal(&mut self) {
        self.core.state = State::Fatal;
    }

    /// Whether a message of this category reaches the logger.
    pub fn logs(&self, category: usize) -> bool {
        category != 0 || (self.logging_on && self.categories[0])
    }

    #[inline]
    pub fn check(&self, function: &str, allowed: impl Into<Mask>) -> Result<()> {
        if allowed.into().allows(self.core.state) {
            Ok(())
        } else {
            let severity = if self.core.state == State::Fatal {
                Severity::Fatal
            } else {
                Severity::Error
            };
            Err(Failure::new(
                severity,
                format!("{function} is not allowed in state {:?}", self.core.state),
            ))
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<()> {
        self.check(self.names.set_debug_logging, state::set_debug_logging())?;
        let mut indices = Vec::with_capacity(categories.len());
        for c in categories {
            let i = LOG_CATEGORIES
                .iter()
                .position(|(name, _)| name == c)
                .ok_or_else(|| {
                    let names: Vec<_> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    Failure::error(format!(
                        "{}: unknown log category \"{c}\" (valid: {})",
                        self.names.set_debug_logging,
                        names.join(", ")
                    ))
                })?;
            indices.push(i);
        }
        // FMI 2.0.4 §2.1.5: no categories switches all; `on` with categories enables exactly
        // those; `off` with categories disables those and leaves the others.
        if indices.is_empty() {
            self.logging_on = on;
            self.categories = [on; LOG_CATEGORIES.len()];
        } else if on {
            self.logging_on = true;
            self.categories = [false; LOG_CATEGORIES.len()];
            for i in indices {
                self.categories[i] = true;
            }
        } else {
            for i in indices {
                self.categories[i] = false;
            }
        }
        Ok(())
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        self.check(self.names.setup_experiment, state::setup_experiment())?;
        if !start.is_finite() {
            return Err(Failure::error(format!(
                "{}: startTime must be finite, got {start}",
                self.names.setup_experiment
            )));
        }
        if let Some(stop) = stop
            && (stop.is_nan() || stop < start)
        {
            return Err(Failure::error(format!(
                "{}: stopTime ({stop}) must be >= startTime ({start})",
                self.names.setup_experiment
            )));
        }
        self.core.start_time = start;
        self.core.stop_time = stop;
        self.core.time = start;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        self.check(
            self.names.enter_initialization_mode,
            state::enter_initialization_mode(),
        )?;
        self.core.state = State::InitializationMode;
        Ok(())
    }

    fn context(&self) -> Context<'_> {
        Context {
            instance_name: &self.name,
            resources: self.resources.as_deref(),
            start_time: self.core.start_time,
            stop_time: self.core.stop_time,
        }
    }

    /// Builds the model from the parameters if they changed; keeps the old one if that fails.
    /// There is no step to discard in initialization, so a discard is an error here.
    fn ensure_model(&mut self) -> Result<()> {
        if self.core.model.is_some() && !self.core.dirty {
            return Ok(());
        }
        let mut values = self.core.values.clone();
        let model = M::initialize(&self.context(), &mut values).map_err(|f| match f.severity {
            Severity::Discard | Severity::Terminate => Failure::error(f.message),
            Severity::Error | Severity::Fatal => f,
        })?;
        self.core.values = values;
        self.core.model = Some(model);
        self.core.dirty = false;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        self.check(
            self.names.exit_initialization_mode,
            state::exit_initialization_mode(),
        )?;
        self.ensure_model()?;
        self.core.state = State::StepComplete;
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<()> {
        self.check(self.names.terminate, state::terminate())?;
        self.core.state = State::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<()> {
        self.check(self.names.reset, state::reset())?;
        self.core = Snapshot::instantiated();
        self.logging_on = self.logging_on_at_instantiate;
        self.categories = [true; LOG_CATEGORIES.len()];
        Ok(())
    }

    #[inline]
    fn var(&self, function: &str, vr: u32, ty: VarType) -> Result<&'static Var> {
        let table = M::VARIABLES;
        let var = table.get(vr as usize).ok_or_else(|| {
            Failure::error(format!(
                "{function}: unknown value reference {vr} (valid: 0..{})",
                table.len()
            ))
        })?;
        if var.kind.var_type() != ty {
            return Err(Failure::error(format!(
                "{function}: variable \"{}\" (vr {vr}) is of type {}, not {}",
                var.name,
                var.kind.type_name(),
                ty.name()
            )));
        }
        Ok(var)
    }

    /// Outputs read during initialization are computed from the parameters set so far.
    #[inline]
    fn prepare_get(&mut self, function: &str, vrs: &[u32], ty: VarType) -> Result<()> {
        self.check(function, state::get_values())?;
        let mut needs_model = false;
        for &vr in vrs {
            let var = self.var(function, vr, ty)?;
            needs_model |= matches!(
                var.causality,
                Causality::Output | Causality::CalculatedParameter | Causality::Local
            );
        }
        if needs_model && self.core.state == State::InitializationMode {
            self.ensure_model()?;
        }
        if needs_model && self.core.stale_outputs {
            self.refresh(groups::<M>(vrs));
        }
        Ok(())
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        // The master's every-step case, checked inline: after a step, Reals by valid vr.
        let mut groups = 0;
        let plain = self.core.state == State::StepComplete
            && vrs.iter().all(|&vr| {
                let g = self.real_groups.get(vr as usize).copied().unwrap_or(0);
                groups |= g;
                g != 0
            });
        if plain {
            if self.core.stale_outputs {
                self.refresh(groups & !REAL);
            }
        } else {
            self.prepare_get(self.names.get_real, vrs, VarType::Real)?;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.core.values.real(vr);
        }
        Ok(())
    }
    /// Whether every vr is of the kinds `ok` accepts and the instance has stepped: the
    /// master's every-step case of the Integer and Boolean calls, checked inline.
    #[inline]
    fn plain(&self, vrs: &[u32], ok: impl Fn(Plain) -> bool) -> bool {
        self.core.state == State::StepComplete
            && vrs
                .iter()
                .all(|&vr| self.plain.get(vr as usize).is_some_and(|&p| ok(p)))
    }

    /// The get of the master's every-step case (see [`Instance::get_real`]): refresh when
    /// stale, as the general path does for outputs.
    #[inline]
    fn prepare_plain_get(
        &mut self,
        function: &str,
        vrs: &[u32],
        ty: VarType,
        ok: impl Fn(Plain) -> bool,
    ) -> Result<()> {
        if self.plain(vrs, ok) {
            if self.core.stale_outputs {
                self.refresh(groups::<M>(vrs));
            }
            Ok(())
        } else {
            self.prepare_get(function, vrs, ty)
        }
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<()> {
        self.prepare_plain_get(self.names.get_integer, vrs, VarType::Integer, |p| {
            matches!(p, Plain::Integer | Plain::IntegerInput(..))
        })?;
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.core.values.integer(vr);
        }
        Ok(())
    }
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<()> {
        self.prepare_plain_get(self.names.get_boolean, vrs, VarType::Boolean, |p| {
            matches!(p, Plain::Boolean | Plain::BooleanInput)
        })?;
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.core.values.boolean(vr);
        }
        Ok(())
    }
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<&str>> {
        self.prepare_get(self.names.get_string, vrs, VarType::String)?;
        Ok(vrs.iter().map(|&vr| self.core.values.string(vr)).collect())
    }

    /// Checks that `vr` may be written now; the value checks come from the caller.
    #[inline]
    fn settable(&self, function: &str, vr: u32, ty: VarType) -> Result<&'static Var> {
        let var = self.var(function, vr, ty)?;
        let ok = match self.core.state {
            State::Instantiated | State::InitializationMode => var.settable_before_init(),
            State::StepComplete => var.settable_after_init(),
            _ => false,
        };
        if ok {
            Ok(var)
        } else {
            Err(Failure::error(format!(
                "{function}: variable \"{}\" ({:?}, {:?}) cannot be set in state {:?}",
                var.name, var.causality, var.variability, self.core.state
            )))
        }
    }

    /// Every value is checked before any is written, so a rejected call changes nothing.
    fn set_all<T: Copy>(
        &mut self,
        function: &str,
        ty: VarType,
        vrs: &[u32],
        values: &[T],
        check: impl Fn(&Var, T) -> std::result::Result<(), String>,
        write: impl Fn(&mut Values, u32, T),
    ) -> Result<()> {
        self.check(function, state::set_values())?;
        for (&vr, &v) in vrs.iter().zip(values) {
            let var = self.settable(function, vr, ty)?;
            check(var, v).map_err(|e| {
                Failure::error(format!("{function}: variable \"{}\": {e}", var.name))
            })?;
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            write(&mut self.core.values, vr, v);
        }
        if self.core.state != State::StepComplete && !vrs.is_empty() {
            self.core.dirty = true;
        }
        Ok(())
    }

    #[inline]
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        // The master's every-step case, checked inline: inputs after a step, finite and in
        // range. Anything else takes the general path, which names what is wrong.
        let ranges = &self.input_ranges;
        // Every value tested without a branch each (a bad one is rare; the general path says
        // which it is).
        let plain = self.core.state == State::StepComplete
            && vrs.iter().zip(values).fold(true, |ok, (&vr, &x)| {
                ok & ranges
                    .get(vr as usize)
                    .is_some_and(|&[min, max]| (x >= min) & (x <= max))
            });
        if plain {
            for (&vr, &x) in vrs.iter().zip(values) {
                self.core.values.set_real(vr, x);
            }
            Ok(())
        } else {
            self.set_real_checked(vrs, values)
        }
    }

    /// [`Instance::set_real`] but for the every-step case: out of line, so that the fast path
    /// carries none of its frame.
    #[cold]
    #[inline(never)]
    fn set_real_checked(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        self.set_all(
            self.names.set_real,
            VarType::Real,
            vrs,
            values,
            check_real,
            Values::set_real,
        )
    }
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        // As set_real: inputs after a step, in range, inline; anything else the general path.
        let plain = self.core.state == State::StepComplete
            && vrs.iter().zip(values).all(|(&vr, &x)| {
                matches!(self.plain.get(vr as usize),
                    Some(&Plain::IntegerInput(min, max)) if x >= min && x <= max)
            });
        if plain {
            for (&vr, &x) in vrs.iter().zip(values) {
                self.core.values.set_integer(vr, x);
            }
            return Ok(());
        }
        self.set_all(
            self.names.set_integer,
            VarType::Integer,
            vrs,
            values,
            check_integer,
            Values::set_integer,
        )
    }
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<()> {
        if self.plain(vrs, |p| p == Plain::BooleanInput) {
            for (&vr, &x) in vrs.iter().zip(values) {
                self.core.values.set_boolean(vr, x);
            }
            return Ok(());
        }
        self.set_all(
            self.names.set_boolean,
            VarType::Boolean,
            vrs,
            values,
            |_, _| Ok(()),
            Values::set_boolean,
        )
    }
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<()> {
        self.set_all(
            self.names.set_string,
            VarType::String,
            vrs,
            values,
            |_, _| Ok(()),
            |store, vr, v| store.set_string(vr, v),
        )
    }

    /// Steps the model; `Ok(Some(message))` when it took the step with a warning.
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Option<String>> {
        // The every-step case checked inline, every refusal named out of line.
        let ok = self.core.state == State::StepComplete
            && h > 0.0
            && h.is_finite()
            && t.is_finite()
            && (t - self.core.time).abs() <= time_tolerance(self.core.time, h);
        let model = match &mut self.core.model {
            Some(model) if ok => model,
            _ => return Err(self.refuse_step(t, h)),
        };
        match model.do_step(&mut self.core.values, t, h) {
            Ok(done) => {
                self.core.time = t + h;
                self.core.stale_outputs = true;
                Ok(match done {
                    Done::Ok => None,
                    Done::Warning(w) => Some(format!("{} at t = {t}: {w}", self.names.do_step)),
                })
            }
            Err(failure) => {
                // A discarded step leaves the instance at `t`, where the model stayed.
                self.core.state = match failure.severity {
                    Severity::Discard => State::StepFailed,
                    Severity::Terminate => {
                        self.core.terminated = true;
                        State::StepFailed
                    }
                    Severity::Error => State::Error,
                    Severity::Fatal => State::Fatal,
                };
                Err(failure.context(format_args!("{} at t = {t}", self.names.do_step)))
            }
        }
    }

    /// Why `fmi2DoStep(t, h)` is refused (see [`Instance::do_step`] for when it is).
    #[cold]
    #[inline(never)]
    fn refuse_step(&self, t: f64, h: f64) -> Failure {
        if let Err(e) = self.check(self.names.do_step, state::do_step()) {
            return e;
        }
        if !(h > 0.0 && h.is_finite()) {
            return Failure::error(format!(
                "{}: communicationStepSize must be > 0 and finite, got {h}",
                self.names.do_step
            ));
        }
        if !t.is_finite() || (t - self.core.time).abs() > time_tolerance(self.core.time, h) {
            return Failure::error(format!(
                "{}: currentCommunicationPoint {t} does not match the instance's time {}",
                self.names.do_step, self.core.time
            ));
        }
        Failure::error(format!("{}: model not initialized", self.names.do_step))
    }

    fn refresh(&mut self, groups: u32) {
        self.core.stale_outputs = match &mut self.core.model {
            Some(model) => !model.refresh_outputs(&mut self.core.values, groups),
            None => false,
        };
    }

    pub fn snapshot(&self) -> Result<Snapshot<M>> {
        self.check(self.names.get_fmu_state, state::fmu_state())?;
        Ok(self.core.clone())
    }

    pub fn restore(&mut self, snapshot: &Snapshot<M>) -> Result<()> {
        self.check(self.names.set_fmu_state, state::fmu_state())?;
        self.core.clone_from(snapshot);
        Ok(())
    }
}

/// The bit of [`Instance::real_groups`] that says Real (no [`Model::output_group`] uses it).
const REAL: u32 = 1 << 31;

/// The [`Model::output_group`]s of `vrs`, ORed.
fn groups<M: Model>(vrs: &[u32]) -> u32 {
    vrs.iter().fold(0, |g, &vr| g | M::output_group(vr)) & !REAL
}

#[inline]
fn check_real(var: &Var, v: f64) -> std::result::Result<(), String> {
    if !v.is_finite() {
        return Err(format!("value {v} is not a finite number"));
    }
    if let Kind::Real {
        min,
        max,
        unit,
        display_unit,
        ..
    } = var.kind
        && !(min <= v && v <= max)
    {
        let in_unit = unit.map(|u| format!(" {u}")).unwrap_or_default();
        // Also in the unit people think in (deg for rad), when the variable declares one.
        let shown = display_unit
            .and_then(|d| {
                model_description::builtin_unit(unit?)?
                    .display_unit(d)
                    .cloned()
            })
            .map(|d| {
                let f = |x: f64| d.factor * x + d.offset;
                format!(
                    " ({} {} outside [{}, {}] {})",
                    f(v),
                    d.name,
                    f(min),
                    f(max),
                    d.name
                )
            })
            .unwrap_or_default();
        return Err(format!(
            "value {v} is outside the valid range [{min}, {max}]{in_unit}{shown}"
        ));
    }
    Ok(())
}

fn check_integer(var: &Var, v: i32) -> std::result::Result<(), String> {
    if let Kind::Integer { min, max, .. } = var.kind
        && !(min <= v && v <= max)
    {
        return Err(format!(
            "value {v} is outside the valid range [{min}, {max}]"
        ));
    }
    Ok(())
}
