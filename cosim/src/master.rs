//! The co-simulation master: any number of FMI 2.0 and FMI 3.0 Co-Simulation FMUs (mixed as
//! they come: each is driven through its version's calls), coupled output → input
//! (every communication step) and output → parameter (once, at initialization), stepped at a
//! fixed communication step by Gauss–Seidel or Jacobi; an FMU may be stepped at every n-th
//! communication point only ([`System::step_every`]).
//!
//! Everything that can be checked without running is checked in [`Master::new`] (names, types,
//! causalities, algebraic loops, the time grid), so that [`Master::run`] only talks to the FMUs:
//! the step loop works on value references resolved once and on preallocated buffers, with one
//! `fmi2GetXXX` call (FMI 3.0: `fmi3GetFloat64` …) per FMU and type per step and one
//! `fmi2SetXXX` per FMU, type and source FMU, made only when a value from that source changed
//! (an input keeps what was set last), and allocates nothing; an FMU stepped every n-th point
//! is called only then, and what only such FMUs read is read only before they step.

use std::collections::HashMap;
use std::time::{Duration, Instant};

use model_description::{Causality, Variability};

use crate::calls::{Buffers, Unit, check, get_one, set_one};
use crate::error::{Error, ErrorKind, Result};
use crate::grid::Grid;
use crate::names::VarRef;
use crate::options::{Algorithm, Options};
use crate::order::{Edge, topological};
use crate::slave::{Call, Slave};
use crate::system::{Kind, System};
use crate::value::{Outputs, Value, VarType};

/// Why a run's output callback stopped it: any error (`?` converts `anyhow`, `io` and the
/// engine's own).
pub type Stop = Box<dyn std::error::Error + Send + Sync>;

/// What a finished run did.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    /// Communication steps completed (each steps every FMU once).
    pub steps: usize,
    /// The time reached (s).
    pub end_time: f64,
    /// Calls of `on_output`.
    pub outputs: usize,
    /// Wall-clock time from instantiation to termination.
    pub elapsed: Duration,
}

/// A connection with its ends resolved.
struct Link {
    from: usize,
    from_vr: u32,
    to: usize,
    to_vr: u32,
    ty: VarType,
    /// `a.x -> b.u`, for cycles.
    label: String,
}

impl Edge for Link {
    fn from(&self) -> usize {
        self.from
    }
    fn to(&self) -> usize {
        self.to
    }
    fn label(&self) -> &str {
        &self.label
    }
}

/// Initializes one FMU of a system on its own, with the values set on it, and reads
/// `names` (parameters the FMU computes, such as the end of a mission) before any run: what a
/// master needs to know to choose its grid. Connections into it are not made; an FMU that has
/// parameter connections is refused, as its values would differ from the run's.
pub fn probe(
    system: &System,
    instance: &str,
    names: &[&str],
    start_time: f64,
) -> Result<Vec<Value>> {
    let i = system.index(instance)?;
    if let Some(c) = system
        .connections
        .iter()
        .find(|c| c.kind == Kind::Parameter && c.to.fmu == instance)
    {
        return Err(ErrorKind::NotSettable {
            var: c.to.clone(),
            causality: Causality::Parameter,
        }
        .into());
    }
    let fmu = &system.fmus[i].1;
    let vars = names
        .iter()
        .map(|n| system.variable(&VarRef::new(instance, *n)).map(|(_, v)| v))
        .collect::<Result<Vec<_>>>()?;
    let mut inst = instantiate(instance, fmu, false)?;
    for (r, value) in system.parameters.iter().filter(|(r, _)| r.fmu == instance) {
        let (_, v) = system.variable(r)?;
        set_one(&mut inst, v.value_reference, value, instance, start_time)
            .map_err(|e| e.setting(r, value.to_string()))?;
    }
    let r = inst.enter_initialization(start_time, None);
    check(r, &inst, instance, Call::EnterInitialization, start_time)?;
    let r = inst.exit_initialization();
    check(r, &inst, instance, Call::ExitInitialization, start_time)?;
    vars.iter()
        .map(|v| {
            get_one(
                &mut inst,
                v.value_reference,
                v.kind.var_type(),
                instance,
                start_time,
            )
        })
        .collect()
}

/// A new instance of `fmu` named `name`.
fn instantiate(name: &str, fmu: &crate::Fmu, logging: bool) -> Result<Slave> {
    fmu.import.instantiate(name, logging).map_err(|message| {
        ErrorKind::Instantiate {
            fmu: name.to_owned(),
            call: match fmu.fmi_version() {
                crate::FmiVersion::V2 => "fmi2Instantiate",
                crate::FmiVersion::V3 => "fmi3InstantiateCoSimulation",
            },
            message,
        }
        .into()
    })
}

/// Sets a connection's target from its source, one value: initialization is not the hot loop.
fn copy_at_init(insts: &mut [Slave], units: &[Unit], l: &Link, t: f64) -> Result<()> {
    let copied = get_one(&mut insts[l.from], l.from_vr, l.ty, &units[l.from].name, t)
        .and_then(|v| set_one(&mut insts[l.to], l.to_vr, &v, &units[l.to].name, t));
    copied.map_err(|source| {
        ErrorKind::Initializing {
            connection: l.label.clone(),
            source,
        }
        .into()
    })
}

/// A checked system, ready to run (any number of times: every run instantiates afresh).
pub struct Master<'a> {
    system: &'a System,
    options: Options,
    grid: Grid,
    units: Vec<Unit>,
    /// Gauss–Seidel: a topological order of the input connections; Jacobi: system order.
    step_order: Vec<usize>,
    /// The order in which the FMUs leave initialization mode: sources of parameter (and, when
    /// possible, input) connections first.
    init_order: Vec<usize>,
    /// Values set before initialization, per FMU.
    starts: Vec<(usize, u32, Value, VarRef)>,
    inputs: Vec<Link>,
    parameters: Vec<Link>,
    buffers: Buffers,
    outputs: Outputs,
}

impl<'a> Master<'a> {
    /// Resolves and checks the whole system: unknown FMUs and variables (with suggestions),
    /// causalities, types, doubly connected targets, algebraic loops, the time grid.
    pub fn new(system: &'a System, options: Options) -> Result<Master<'a>> {
        let grid = options.grid()?;
        let n = system.fmus.len();
        if n == 0 {
            return Err(ErrorKind::NoFmu.into());
        }
        let mut inputs = Vec::new();
        let mut parameters = Vec::new();
        let mut targets: HashMap<(usize, VarType, u32), &VarRef> = HashMap::new();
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
            let (from_ref, to_ref) = (c.from.clone(), c.to.clone());
            if !source_ok {
                return Err(ErrorKind::NotAnOutput {
                    from: from_ref,
                    to: to_ref,
                    causality: fv.causality,
                }
                .into());
            }
            match c.kind {
                Kind::Input if tv.causality != Causality::Input => {
                    return Err(ErrorKind::NotAnInput {
                        from: from_ref,
                        to: to_ref,
                        causality: tv.causality,
                    }
                    .into());
                }
                Kind::Parameter
                    if tv.causality != Causality::Parameter
                        || tv.variability == Variability::Constant =>
                {
                    return Err(ErrorKind::NotAParameter {
                        from: from_ref,
                        to: to_ref,
                        causality: tv.causality,
                    }
                    .into());
                }
                _ => {}
            }
            let ty = fv.kind.var_type();
            if ty != tv.kind.var_type() {
                return Err(ErrorKind::TypeMismatch {
                    from: from_ref,
                    to: to_ref,
                    from_type: ty,
                    to_type: tv.kind.var_type(),
                }
                .into());
            }
            if c.kind == Kind::Input && ty == VarType::String {
                return Err(ErrorKind::StringInput {
                    from: from_ref,
                    to: to_ref,
                }
                .into());
            }
            if let Some(first) = targets.insert((to, ty, tv.value_reference), &c.from) {
                return Err(ErrorKind::ConnectedTwice {
                    to: to_ref,
                    first: first.clone(),
                    second: from_ref,
                }
                .into());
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
        for (r, value) in &system.parameters {
            let (i, v) = system.variable(r)?;
            if matches!(
                v.causality,
                Causality::Output | Causality::CalculatedParameter | Causality::Independent
            ) || v.variability == Variability::Constant
            {
                return Err(ErrorKind::NotSettable {
                    var: r.clone(),
                    causality: v.causality,
                }
                .into());
            }
            let ty = v.kind.var_type();
            if let Some(from) = targets.get(&(i, ty, v.value_reference)) {
                return Err(ErrorKind::SetAndConnected {
                    var: r.clone(),
                    from: (*from).clone(),
                }
                .into());
            }
            if value.var_type() != ty {
                return Err(ErrorKind::ValueType {
                    var: r.clone(),
                    expected: ty,
                    given: value.var_type(),
                }
                .into());
            }
            if let Value::String(s) = value
                && s.contains('\0')
            {
                return Err(ErrorKind::Nul(r.to_string()).into());
            }
            starts.push((i, v.value_reference, value.clone(), r.clone()));
        }

        let input_edges: Vec<&Link> = inputs.iter().collect();
        let step_order = match options.algorithm {
            Algorithm::GaussSeidel => {
                topological(n, &input_edges).map_err(ErrorKind::AlgebraicLoop)?
            }
            Algorithm::Jacobi => (0..n).collect(),
        };
        let param_edges: Vec<&Link> = parameters.iter().collect();
        let all_edges: Vec<&Link> = parameters.iter().chain(&inputs).collect();
        let init_order = match topological(n, &all_edges) {
            Ok(order) => order,
            Err(_) => topological(n, &param_edges).map_err(ErrorKind::ParameterCycle)?,
        };

        // The communication points at which each FMU steps.
        let mut every = vec![1usize; n];
        for (name, k) in &system.step_every {
            every[system.index(name)?] = *k;
        }

        // The shared buffers: each FMU reads the outputs that feed inputs into its own slice,
        // those read by an FMU stepped at every point first, then those read only by FMUs
        // stepped every n-th point.
        let mut units: Vec<Unit> = system
            .fmus
            .iter()
            .zip(&every)
            .enumerate()
            .map(|(i, ((name, _), &k))| Unit {
                every: k,
                ..Unit::new(name, i)
            })
            .collect();
        // Value references are unique per type only (FMI 2.0 §2.2.7), hence the type in the keys.
        let key = |l: &Link| (l.from, l.ty, l.from_vr);
        let always: std::collections::HashSet<_> = inputs
            .iter()
            .filter(|l| every[l.to] == 1)
            .map(key)
            .collect();
        let mut slot: HashMap<(usize, VarType, u32), usize> = HashMap::new();
        for l in &inputs {
            let sampled = !always.contains(&key(l));
            let u = &mut units[l.from];
            if sampled && !u.sampled_by.contains(&every[l.to]) {
                u.sampled_by.push(every[l.to]);
            }
            let get = match (l.ty, sampled) {
                (VarType::Real, false) => &mut u.real.always.vrs,
                (VarType::Real, true) => &mut u.real.sampled.vrs,
                (VarType::Integer, false) => &mut u.integer.always.vrs,
                (VarType::Integer, true) => &mut u.integer.sampled.vrs,
                (VarType::Boolean, false) => &mut u.boolean.always.vrs,
                (VarType::Boolean, true) => &mut u.boolean.sampled.vrs,
                (VarType::String, _) => unreachable!("refused above"),
            };
            if let std::collections::hash_map::Entry::Vacant(e) = slot.entry(key(l)) {
                e.insert(get.len());
                get.push(l.from_vr);
            }
        }
        let mut buffers = Buffers {
            reads: vec![0; n],
            ..Buffers::default()
        };
        fn place<A: crate::calls::Access>(p: &mut crate::calls::Port<A>, buffer: &mut Vec<A::T>) {
            p.always.offset = buffer.len();
            p.sampled.offset = p.always.offset + p.always.vrs.len();
            buffer.resize(p.sampled.offset + p.sampled.vrs.len(), A::T::default());
            if !p.always.vrs.is_empty() && !p.sampled.vrs.is_empty() {
                p.both = [&p.always.vrs[..], &p.sampled.vrs[..]].concat();
            }
        }
        for u in &mut units {
            u.pulls = [&u.real.always.vrs, &u.real.sampled.vrs]
                .into_iter()
                .chain([&u.integer.always.vrs, &u.integer.sampled.vrs])
                .chain([&u.boolean.always.vrs, &u.boolean.sampled.vrs])
                .any(|v| !v.is_empty());
            place(&mut u.real, &mut buffers.real);
            place(&mut u.integer, &mut buffers.integer);
            place(&mut u.boolean, &mut buffers.boolean);
        }
        for l in &inputs {
            let at = slot[&key(l)];
            let sampled = !always.contains(&key(l));
            let held = every[l.from] > 1;
            let base = |p: &crate::calls::Get, q: &crate::calls::Get| {
                if sampled { q.offset } else { p.offset }
            };
            match l.ty {
                VarType::Real => {
                    let p = &units[l.from].real;
                    let src = base(&p.always, &p.sampled) + at;
                    units[l.to].real.add_input(l.to_vr, (l.from, held), src);
                }
                VarType::Integer => {
                    let p = &units[l.from].integer;
                    let src = base(&p.always, &p.sampled) + at;
                    units[l.to].integer.add_input(l.to_vr, (l.from, held), src);
                }
                VarType::Boolean => {
                    let p = &units[l.from].boolean;
                    let src = base(&p.always, &p.sampled) + at;
                    units[l.to].boolean.add_input(l.to_vr, (l.from, held), src);
                }
                VarType::String => unreachable!("refused above"),
            }
        }
        for u in &mut units {
            u.others = u.integer.is_used() || u.boolean.is_used();
        }

        let recorded: Vec<VarRef> = match &system.record {
            Some(r) => r.clone(),
            None => system
                .fmus
                .iter()
                .flat_map(|(name, fmu)| fmu.outputs().map(move |v| VarRef::new(name, &v.name)))
                .collect(),
        };
        let mut outputs = Outputs::default();
        for (column, r) in recorded.iter().enumerate() {
            let (i, v) = system.variable(r)?;
            let vr = v.value_reference;
            let u = &mut units[i];
            let value = match v.kind.var_type() {
                VarType::Real => {
                    u.rec_real.add(vr, column);
                    Value::Real(0.0)
                }
                VarType::Integer => {
                    u.rec_integer.add(vr, column);
                    Value::Integer(0)
                }
                VarType::Boolean => {
                    u.rec_boolean.add(vr, column);
                    Value::Boolean(false)
                }
                VarType::String => {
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
            grid,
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

    /// The options it runs with.
    pub fn options(&self) -> &Options {
        &self.options
    }

    /// The checked time grid: the steps and the output times of every run.
    pub fn grid(&self) -> &Grid {
        &self.grid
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
    /// from the outputs at t before any FMU steps. An FMU stepped every n-th point
    /// ([`System::step_every`]) takes part at those points (and at the stop time) only,
    /// stepping over the time since its last step with the inputs it would get there; its
    /// outputs hold in between.
    ///
    /// An FMU returning Discard, Error or Fatal stops the run with an error naming it, the call,
    /// the time and the status; what `on_output` got so far is unaffected. An error from
    /// `on_output` stops the run too.
    // Out of line, so that a profiler can count a run alone (`tests/benches/motion_steps.rs`
    // counts its instructions); a call per run costs nothing.
    #[inline(never)]
    pub fn run(
        &mut self,
        mut on_output: impl FnMut(f64, &Outputs) -> std::result::Result<(), Stop>,
    ) -> Result<RunSummary> {
        let began = Instant::now();
        let mut on_output = move |t: f64, o: &Outputs| {
            on_output(t, o).map_err(|e| Error::from(ErrorKind::Stopped(e)))
        };
        let Options {
            start_time: start,
            stop_time: stop,
            step: _,
            algorithm,
            logging,
            ..
        } = self.options;
        let mut insts: Vec<Slave> = Vec::with_capacity(self.units.len());
        for (name, fmu) in &self.system.fmus {
            insts.push(instantiate(name, fmu, logging)?);
        }
        for (i, vr, value, r) in &self.starts {
            set_one(&mut insts[*i], *vr, value, &self.units[*i].name, start)
                .map_err(|e| e.setting(r, value.to_string()))?;
        }
        for (u, inst) in self.units.iter().zip(&mut insts) {
            let r = inst.enter_initialization(start, Some(stop));
            check(r, inst, &u.name, Call::EnterInitialization, start)?;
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
            let r = insts[j].exit_initialization();
            check(
                r,
                &insts[j],
                &self.units[j].name,
                Call::ExitInitialization,
                start,
            )?;
            initialized[j] = true;
        }
        for (u, inst) in self.units.iter_mut().zip(&mut insts) {
            u.forget();
            u.pull(inst, &mut self.buffers, start, true)?;
        }
        let mut reported = 0;
        self.report(&mut insts, start)?;
        on_output(start, &self.outputs)?;
        reported += 1;

        let (steps, every) = (self.grid.steps(), self.grid.every());
        let grid = self.grid;
        let mut t = start;
        let mut until_output = every;
        for i in 1..=steps {
            let t1 = grid.time(i);
            // Where an FMU's step starts: the last point (t), or an earlier one.
            let from = |at: usize| if at + 1 == i { t } else { grid.time(at) };
            match algorithm {
                Algorithm::GaussSeidel => {
                    for &j in &self.step_order {
                        let (u, inst) = (&mut self.units[j], &mut insts[j]);
                        if u.due(i, steps) {
                            let t0 = from(u.at);
                            u.push(inst, &self.buffers, t0)?;
                            u.step(inst, t0, t1, i)?;
                        }
                        let sampled = u.sampled_due(i, steps);
                        u.pull(inst, &mut self.buffers, t1, sampled)?;
                    }
                }
                Algorithm::Jacobi => {
                    for (u, inst) in self.units.iter_mut().zip(&mut insts) {
                        if u.due(i, steps) {
                            u.push(inst, &self.buffers, from(u.at))?;
                        }
                    }
                    for (u, inst) in self.units.iter_mut().zip(&mut insts) {
                        if u.due(i, steps) {
                            u.step(inst, from(u.at), t1, i)?;
                        }
                    }
                    for (u, inst) in self.units.iter_mut().zip(&mut insts) {
                        let sampled = u.sampled_due(i + 1, steps);
                        u.pull(inst, &mut self.buffers, t1, sampled)?;
                    }
                }
            }
            t = t1;
            until_output -= 1;
            if until_output == 0 || i == steps {
                until_output = every;
                self.report(&mut insts, t)?;
                on_output(t, &self.outputs)?;
                reported += 1;
            }
        }
        for (u, inst) in self.units.iter().zip(&mut insts) {
            let r = inst.terminate();
            check(r, inst, &u.name, Call::Terminate, t)?;
        }
        Ok(RunSummary {
            steps,
            end_time: t,
            outputs: reported,
            elapsed: began.elapsed(),
        })
    }

    fn report(&mut self, insts: &mut [Slave], t: f64) -> Result<()> {
        for (u, inst) in self.units.iter_mut().zip(insts) {
            u.record(inst, &mut self.outputs, t)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn var_refs_split_at_the_first_dot() {
        assert_eq!(
            VarRef::parse("a.b.c[1]").unwrap(),
            VarRef::new("a", "b.c[1]")
        );
        for bad in ["a", ".x"] {
            let e = VarRef::parse(bad).unwrap_err();
            assert!(matches!(e.kind(), ErrorKind::NotAVarRef(_)), "{e:?}");
        }
    }
}
