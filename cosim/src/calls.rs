//! The traffic of the step loop: per FMI type a buffer and one batch get/set per FMU and
//! step ([`Port`]), what is recorded ([`Recorded`]), and the single-value calls used at
//! initialization, all through [`Slave`], whichever its FMI version. Every failure becomes an
//! [`ErrorKind::Call`] naming instance, call (as its version names it) and time.

use std::ffi::CString;

use crate::error::{CallStatus, Error, ErrorKind, Result, Status};
use crate::slave::{Call, FmiVersion, Slave};
use crate::value::{Outputs, Value, VarType};

/// The latest values of every output some input reads, one slice per FMU and type.
#[derive(Default)]
pub(crate) struct Buffers {
    pub(crate) real: Vec<f64>,
    pub(crate) integer: Vec<i32>,
    pub(crate) boolean: Vec<i32>,
    /// Per FMU stepped every n-th point (n > 1), how many times its outputs were read into
    /// the buffers: while it stays, its values there are those its targets were last set from.
    pub(crate) reads: Vec<u64>,
}

/// One FMI scalar type: its buffer and its batch get/set calls.
pub(crate) trait Access {
    type T: Copy + Default;
    const GET: Call;
    const SET: Call;
    fn buffer(b: &Buffers) -> &[Self::T];
    fn buffer_mut(b: &mut Buffers) -> &mut Vec<Self::T>;
    fn get(i: &mut Slave, vrs: &[u32], out: &mut [Self::T]) -> Status;
    fn set(i: &mut Slave, vrs: &[u32], vals: &[Self::T]) -> Status;
    fn value(x: Self::T) -> Value;
    /// Whether two values are the same bits (a Real: -0.0 is not 0.0, a NaN is itself).
    fn same(a: Self::T, b: Self::T) -> bool;
}

pub(crate) struct Reals;
pub(crate) struct Integers;
pub(crate) struct Booleans;

impl Access for Reals {
    type T = f64;
    const GET: Call = Call::GetReal;
    const SET: Call = Call::SetReal;
    fn buffer(b: &Buffers) -> &[f64] {
        &b.real
    }
    fn buffer_mut(b: &mut Buffers) -> &mut Vec<f64> {
        &mut b.real
    }
    #[inline]
    fn get(i: &mut Slave, vrs: &[u32], out: &mut [f64]) -> Status {
        i.get_real(vrs, out)
    }
    #[inline]
    fn set(i: &mut Slave, vrs: &[u32], vals: &[f64]) -> Status {
        i.set_real(vrs, vals)
    }
    fn value(x: f64) -> Value {
        Value::Real(x)
    }
    #[inline]
    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits()
    }
}

impl Access for Integers {
    type T = i32;
    const GET: Call = Call::GetInteger;
    const SET: Call = Call::SetInteger;
    fn buffer(b: &Buffers) -> &[i32] {
        &b.integer
    }
    fn buffer_mut(b: &mut Buffers) -> &mut Vec<i32> {
        &mut b.integer
    }
    #[inline]
    fn get(i: &mut Slave, vrs: &[u32], out: &mut [i32]) -> Status {
        i.get_integer(vrs, out)
    }
    #[inline]
    fn set(i: &mut Slave, vrs: &[u32], vals: &[i32]) -> Status {
        i.set_integer(vrs, vals)
    }
    fn value(x: i32) -> Value {
        Value::Integer(x)
    }
    #[inline]
    fn same(a: i32, b: i32) -> bool {
        a == b
    }
}

impl Access for Booleans {
    type T = i32;
    const GET: Call = Call::GetBoolean;
    const SET: Call = Call::SetBoolean;
    fn buffer(b: &Buffers) -> &[i32] {
        &b.boolean
    }
    fn buffer_mut(b: &mut Buffers) -> &mut Vec<i32> {
        &mut b.boolean
    }
    #[inline]
    fn get(i: &mut Slave, vrs: &[u32], out: &mut [i32]) -> Status {
        i.get_boolean(vrs, out)
    }
    #[inline]
    fn set(i: &mut Slave, vrs: &[u32], vals: &[i32]) -> Status {
        i.set_boolean(vrs, vals)
    }
    fn value(x: i32) -> Value {
        Value::Boolean(x != 0)
    }
    #[inline]
    fn same(a: i32, b: i32) -> bool {
        a == b
    }
}

/// A call's status as a result; a failure names the instance, the call and the time.
#[inline]
pub(crate) fn check(r: Status, inst: &Slave, fmu: &str, call: Call, t: f64) -> Result<()> {
    match r {
        Ok(()) => Ok(()),
        Err(status) => Err(failure(fmu, call, inst.version(), t, None, status)),
    }
}

#[cold]
fn failure(
    fmu: &str,
    call: Call,
    version: FmiVersion,
    t: f64,
    step: Option<f64>,
    status: CallStatus,
) -> Error {
    ErrorKind::Call {
        fmu: fmu.to_owned(),
        call: call.name(version),
        time: t,
        step,
        status,
    }
    .into()
}

/// One type's traffic of one FMU in the step loop.
pub(crate) struct Port<A: Access> {
    /// Outputs that some FMU stepped at every communication point reads: read after every step
    /// of this FMU.
    pub(crate) always: Get,
    /// Outputs read only by FMUs stepped every n-th point ([`crate::System::step_every`]):
    /// read when one of those steps next.
    pub(crate) sampled: Get,
    /// `always` then `sampled`, as they sit side by side in the buffer, when neither is
    /// empty (else empty): read in one call when both are due (a call less for the source at
    /// each of its samplers' steps).
    pub(crate) both: Vec<u32>,
    /// Inputs set before each step, one group per source FMU.
    pub(crate) sets: Vec<SetGroup<A>>,
}

impl<A: Access> Default for Port<A> {
    fn default() -> Self {
        Port {
            always: Get::default(),
            sampled: Get::default(),
            both: Vec::new(),
            sets: Vec::new(),
        }
    }
}

/// Outputs read in one call into the shared buffer at `offset..offset + vrs.len()`.
pub(crate) struct Get {
    pub(crate) vrs: Vec<u32>,
    pub(crate) offset: usize,
    /// The communication point the FMU was at when they were read ([`NEVER`]: not yet).
    read_at: usize,
}

/// See [`Get::read_at`].
const NEVER: usize = usize::MAX;

impl Default for Get {
    fn default() -> Self {
        Get {
            vrs: Vec::new(),
            offset: 0,
            read_at: NEVER,
        }
    }
}

/// The inputs one FMU takes from one source FMU, set in one call, and only when one of them
/// changed: an input keeps the value last set (FMI 2.0.4 §4.2.1, FMI 3.0 §2.3.3), so setting
/// it again to the same bits is no new input, and a source that changes its outputs seldom (a
/// 1 Hz receiver in a 100 Hz system) costs its targets nothing in between.
pub(crate) struct SetGroup<A: Access> {
    /// The source FMU.
    from: usize,
    set: Vec<u32>,
    /// Indices of the shared buffer.
    source: Vec<usize>,
    /// The values set last, valid when `known` (and kept only while `watch` > 0).
    values: Vec<A::T>,
    known: bool,
    /// `Some(i)` when `source` is `i, i + 1, …`: the values are set straight from the buffer.
    run_start: Option<usize>,
    /// The gathered values when not.
    scratch: Vec<A::T>,
    /// Pushes left before a group whose values changed at every push is set without comparing
    /// (a comparison that never spares a call only costs); a skip starts the count again.
    watch: u32,
    /// Whether the source steps at every n-th point only (n > 1): its outputs are then read
    /// seldom, and [`Buffers::reads`] tells when.
    held: bool,
    /// The source's [`Buffers::reads`] at the last push, valid when `known`: the same, and
    /// the values are too.
    reads: u64,
}

/// See [`SetGroup::watch`]. A source that holds its outputs repeats them at the very next push,
/// so a few would do; 64 also covers a source that starts changing only after a while.
const WATCH: u32 = 64;

impl<A: Access> Port<A> {
    pub(crate) fn add_input(&mut self, vr: u32, (from, held): (usize, bool), source: usize) {
        let g = match self.sets.iter().position(|g| g.from == from) {
            Some(g) => &mut self.sets[g],
            None => {
                self.sets.push(SetGroup {
                    from,
                    set: Vec::new(),
                    source: Vec::new(),
                    values: Vec::new(),
                    known: false,
                    run_start: None,
                    scratch: Vec::new(),
                    watch: WATCH,
                    held,
                    reads: 0,
                });
                self.sets.last_mut().expect("pushed")
            }
        };
        g.set.push(vr);
        g.source.push(source);
        g.values.push(A::T::default());
        g.scratch.push(A::T::default());
        let first = g.source[0];
        let contiguous = g.source.iter().enumerate().all(|(k, &s)| s == first + k);
        g.run_start = contiguous.then_some(first);
    }

    /// Whether it reads outputs or sets inputs at all.
    pub(crate) fn is_used(&self) -> bool {
        !(self.always.vrs.is_empty() && self.sampled.vrs.is_empty() && self.sets.is_empty())
    }

    /// Forgets the values set: the next [`Port::push`] sets every input (a new run's
    /// instances have only their initialization values).
    pub(crate) fn forget(&mut self) {
        for g in &mut self.sets {
            g.known = false;
            g.watch = WATCH;
        }
    }

    #[inline]
    pub(crate) fn push(&mut self, inst: &mut Slave, b: &Buffers, fmu: &str, t: f64) -> Result<()> {
        let buffer = A::buffer(b);
        for g in &mut self.sets {
            if g.held {
                let reads = b.reads[g.from];
                if g.known && g.reads == reads {
                    continue;
                }
                g.reads = reads;
            }
            let values = match g.run_start {
                Some(i) => &buffer[i..i + g.set.len()],
                None => {
                    for (v, &s) in g.scratch.iter_mut().zip(&g.source) {
                        *v = buffer[s];
                    }
                    &g.scratch
                }
            };
            if g.watch > 0 {
                if g.known && values.iter().zip(&g.values).all(|(&a, &b)| A::same(a, b)) {
                    g.watch = WATCH;
                    continue;
                }
                g.watch -= 1;
                g.values.copy_from_slice(values);
            }
            // Known only once the call succeeded: a failed set stops the run anyway.
            g.known = false;
            let r = A::set(inst, &g.set, values);
            check(r, inst, fmu, A::SET, t)?;
            g.known = true;
        }
        Ok(())
    }

    /// Reads the outputs not read since the FMU came to point `at`: the sampled ones only when
    /// `sampled`, in one call with the others when both are due.
    #[inline(always)]
    fn pull(
        &mut self,
        inst: &mut Slave,
        b: &mut Buffers,
        (fmu, t): (&str, f64),
        at: usize,
        sampled: bool,
    ) -> Result<bool> {
        if !sampled {
            return Self::pull_get(&mut self.always, inst, b, (fmu, t), at);
        }
        if !self.both.is_empty() && self.always.read_at != at && self.sampled.read_at != at {
            let offset = self.always.offset;
            let out = &mut A::buffer_mut(b)[offset..offset + self.both.len()];
            let r = A::get(inst, &self.both, out);
            check(r, inst, fmu, A::GET, t)?;
            self.always.read_at = at;
            self.sampled.read_at = at;
            return Ok(true);
        }
        let read = Self::pull_get(&mut self.always, inst, b, (fmu, t), at)?;
        Ok(Self::pull_get(&mut self.sampled, inst, b, (fmu, t), at)? || read)
    }

    #[inline(always)]
    fn pull_get(
        get: &mut Get,
        inst: &mut Slave,
        b: &mut Buffers,
        (fmu, t): (&str, f64),
        at: usize,
    ) -> Result<bool> {
        if get.read_at == at || get.vrs.is_empty() {
            return Ok(false);
        }
        let out = &mut A::buffer_mut(b)[get.offset..get.offset + get.vrs.len()];
        let r = A::get(inst, &get.vrs, out);
        check(r, inst, fmu, A::GET, t)?;
        get.read_at = at;
        Ok(true)
    }

    /// Every output is to be read again (a new run).
    fn unread(&mut self) {
        self.always.read_at = NEVER;
        self.sampled.read_at = NEVER;
    }
}

/// One type's recorded variables of one FMU: value references and their columns in [`Outputs`].
pub(crate) struct Recorded<A: Access> {
    pub(crate) vrs: Vec<u32>,
    pub(crate) columns: Vec<usize>,
    pub(crate) values: Vec<A::T>,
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
    pub(crate) fn add(&mut self, vr: u32, column: usize) {
        self.vrs.push(vr);
        self.columns.push(column);
        self.values.push(A::T::default());
    }

    pub(crate) fn read(
        &mut self,
        inst: &mut Slave,
        out: &mut Outputs,
        fmu: &str,
        t: f64,
    ) -> Result<()> {
        if self.vrs.is_empty() {
            return Ok(());
        }
        let r = A::get(inst, &self.vrs, &mut self.values);
        check(r, inst, fmu, A::GET, t)?;
        for (&c, &x) in self.columns.iter().zip(&self.values) {
            out.values[c] = A::value(x);
        }
        Ok(())
    }
}

/// The per-FMU plan of the step loop and of the reports.
pub(crate) struct Unit {
    pub(crate) name: String,
    /// Its index in the system.
    pub(crate) index: usize,
    /// Stepped at every `every`-th communication point (and at the stop time).
    pub(crate) every: usize,
    /// The `every` of the FMUs that read the sampled outputs.
    pub(crate) sampled_by: Vec<usize>,
    /// Per entry of `sampled_by`, the next point at which such a reader steps: counted
    /// rather than found by division on every step.
    pub(crate) sampled_next: Vec<usize>,
    /// The smallest of `sampled_next` (`usize::MAX`: none): at any other point no reader is
    /// due, which one comparison tells.
    pub(crate) sampled_first: usize,
    /// The communication point the instance is at, in a run.
    pub(crate) at: usize,
    /// Whether any input reads an output of it.
    pub(crate) pulls: bool,
    /// Whether its Integer or Boolean port reads or sets anything: most FMUs exchange Reals
    /// only, and the step loop then looks at those two ports not at all.
    pub(crate) others: bool,
    pub(crate) real: Port<Reals>,
    pub(crate) integer: Port<Integers>,
    pub(crate) boolean: Port<Booleans>,
    pub(crate) rec_real: Recorded<Reals>,
    pub(crate) rec_integer: Recorded<Integers>,
    pub(crate) rec_boolean: Recorded<Booleans>,
    pub(crate) rec_string: Vec<(u32, usize)>,
}

impl Unit {
    pub(crate) fn new(name: &str, index: usize) -> Unit {
        Unit {
            name: name.to_owned(),
            index,
            every: 1,
            sampled_by: Vec::new(),
            sampled_next: Vec::new(),
            sampled_first: usize::MAX,
            at: 0,
            pulls: false,
            others: true,
            real: Port::default(),
            integer: Port::default(),
            boolean: Port::default(),
            rec_real: Recorded::default(),
            rec_integer: Recorded::default(),
            rec_boolean: Recorded::default(),
            rec_string: Vec::new(),
        }
    }

    /// See [`Port::forget`]; every output is to be read again.
    pub(crate) fn forget(&mut self) {
        self.real.forget();
        self.integer.forget();
        self.boolean.forget();
        self.real.unread();
        self.integer.unread();
        self.boolean.unread();
        self.at = 0;
        self.sampled_next.clone_from(&self.sampled_by);
        self.sampled_first = self
            .sampled_next
            .iter()
            .copied()
            .min()
            .unwrap_or(usize::MAX);
    }

    /// Whether it steps at point `i` of `steps`: every point, or `every` points after the one
    /// it is at (its last step, a multiple of `every`), or the stop.
    #[inline]
    pub(crate) fn due(&self, i: usize, steps: usize) -> bool {
        self.every == 1 || i == self.at + self.every || i == steps
    }

    #[inline]
    pub(crate) fn push(&mut self, inst: &mut Slave, b: &Buffers, t: f64) -> Result<()> {
        self.real.push(inst, b, &self.name, t)?;
        if self.others {
            self.integer.push(inst, b, &self.name, t)?;
            self.boolean.push(inst, b, &self.name, t)?;
        }
        Ok(())
    }

    /// Reads the outputs that inputs read, if the FMU stepped since they were read last: the
    /// sampled ones only when `sampled` (one of their readers steps next).
    #[inline(always)]
    pub(crate) fn pull(
        &mut self,
        inst: &mut Slave,
        b: &mut Buffers,
        t: f64,
        sampled: bool,
    ) -> Result<()> {
        if !self.pulls {
            return Ok(());
        }
        let (at, name) = (self.at, self.name.as_str());
        let mut read = self.real.pull(inst, b, (name, t), at, sampled)?;
        if self.others {
            read |= self.integer.pull(inst, b, (name, t), at, sampled)?;
            read |= self.boolean.pull(inst, b, (name, t), at, sampled)?;
        }
        if read && self.every > 1 {
            b.reads[self.index] += 1;
        }
        Ok(())
    }

    /// Whether a reader of the sampled outputs steps at point `i` of `steps` (a multiple of
    /// its `every`, or the stop). A run asks at consecutive points after [`Unit::forget`]
    /// (from 1 under Gauss–Seidel, from 2 under Jacobi, which asks about the next point), so
    /// each reader's next point is met, never passed.
    #[inline]
    pub(crate) fn sampled_due(&mut self, i: usize, steps: usize) -> bool {
        debug_assert!(
            i <= self.sampled_first,
            "point {i} passed a reader's next point"
        );
        let stop = i == steps && !self.sampled_by.is_empty();
        if i != self.sampled_first {
            return stop;
        }
        let mut first = usize::MAX;
        for (next, &every) in self.sampled_next.iter_mut().zip(&self.sampled_by) {
            if *next == i {
                *next += every;
            }
            first = first.min(*next);
        }
        self.sampled_first = first;
        true
    }

    /// Steps from the point it is at to point `i`, at time `t1`.
    #[inline(always)]
    pub(crate) fn step(&mut self, inst: &mut Slave, t: f64, t1: f64, i: usize) -> Result<()> {
        match inst.do_step(t, t1 - t) {
            Ok(()) => {
                self.at = i;
                Ok(())
            }
            Err(s) => Err(failure(
                &self.name,
                Call::DoStep,
                inst.version(),
                t,
                Some(t1 - t),
                s,
            )),
        }
    }

    pub(crate) fn record(&mut self, inst: &mut Slave, out: &mut Outputs, t: f64) -> Result<()> {
        self.rec_real.read(inst, out, &self.name, t)?;
        self.rec_integer.read(inst, out, &self.name, t)?;
        self.rec_boolean.read(inst, out, &self.name, t)?;
        for &(vr, c) in &self.rec_string {
            out.values[c] = Value::String(get_one_string(inst, vr, &self.name, t)?);
        }
        Ok(())
    }
}

fn get_one_string(inst: &mut Slave, vr: u32, fmu: &str, t: f64) -> Result<String> {
    match inst.get_string(vr) {
        Ok(s) => Ok(s),
        Err(status) => Err(failure(
            fmu,
            Call::GetString,
            inst.version(),
            t,
            None,
            status,
        )),
    }
}

pub(crate) fn get_one(inst: &mut Slave, vr: u32, ty: VarType, fmu: &str, t: f64) -> Result<Value> {
    let vrs = [vr];
    Ok(match ty {
        VarType::Real => {
            let mut x = [0.0];
            let r = inst.get_real(&vrs, &mut x);
            check(r, inst, fmu, Call::GetReal, t)?;
            Value::Real(x[0])
        }
        VarType::Integer => {
            let mut x = [0];
            let r = inst.get_integer(&vrs, &mut x);
            check(r, inst, fmu, Call::GetInteger, t)?;
            Value::Integer(x[0])
        }
        VarType::Boolean => {
            let mut x = [0];
            let r = inst.get_boolean(&vrs, &mut x);
            check(r, inst, fmu, Call::GetBoolean, t)?;
            Value::Boolean(x[0] != 0)
        }
        VarType::String => Value::String(get_one_string(inst, vr, fmu, t)?),
    })
}

pub(crate) fn set_one(inst: &mut Slave, vr: u32, v: &Value, fmu: &str, t: f64) -> Result<()> {
    let vrs = [vr];
    let (r, call) = match v {
        Value::Real(x) => (inst.set_real(&vrs, &[*x]), Call::SetReal),
        Value::Integer(x) => (inst.set_integer(&vrs, &[*x]), Call::SetInteger),
        Value::Boolean(x) => (inst.set_boolean(&vrs, &[i32::from(*x)]), Call::SetBoolean),
        Value::String(s) => {
            let s = CString::new(s.as_str())
                .map_err(|_| Error::from(ErrorKind::Nul(fmu.to_owned())))?;
            (inst.set_string(vr, &s), Call::SetString)
        }
    };
    check(r, inst, fmu, call, t)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The counted due points against their definition (a multiple of `every`, or the stop),
    /// for an FMU stepped every 3rd point and a source read by readers every 2nd and 5th,
    /// asked at consecutive points as Gauss–Seidel (from 1) and Jacobi (from 2) ask, over
    /// two runs (the second after `forget`).
    #[test]
    fn counted_due_points_are_the_multiples_and_the_stop() {
        let steps = 31;
        let defined = |every: usize, i: usize| i.is_multiple_of(every) || i == steps;
        let mut stepped = Unit::new("stepped", 0);
        stepped.every = 3;
        let mut source = Unit::new("source", 1);
        source.sampled_by = vec![2, 5];
        // Gauss–Seidel asks from point 1 to the stop; Jacobi from 2 to one past it.
        for (first, last) in [(1, steps), (2, steps + 1)] {
            stepped.forget();
            source.forget();
            for i in first..=last {
                if i <= steps {
                    assert_eq!(stepped.due(i, steps), defined(3, i), "every 3rd at {i}");
                    if stepped.due(i, steps) {
                        stepped.at = i;
                    }
                }
                let want = defined(2, i) || defined(5, i);
                assert_eq!(source.sampled_due(i, steps), want, "read by 2, 5 at {i}");
            }
        }
        // A source nobody samples is never due.
        let mut alone = Unit::new("alone", 2);
        alone.forget();
        assert!((1..=steps).all(|i| !alone.sampled_due(i, steps)));
    }
}
