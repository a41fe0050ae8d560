//! The C side of the FMI 3.0 Co-Simulation interface: its status codes, its log-message
//! callback ([`Fmi3`], the [`Version`] of the shared [`Component`]) and the body of every
//! `fmi3*` function. As in `fmi2-export`, each function turns its pointers into slices, calls
//! the shared [`fmi_export::Instance`] inside [`with`], which logs a failure; no panic unwinds
//! into the importer. It must not know what FMI 2.0 does differently (`fmi2-export`).

use std::ffi::{CString, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use fmi_export::component::{Component, Version, with};
use fmi_export::ptr::{c_strings, copy_text, panic_message, slice, slice_mut, string, strings};
use fmi_export::status::Failure;
use fmi_export::{
    CAT_ERROR, CAT_EVENTS, CAT_FATAL, CAT_WARNING, LOG_CATEGORIES, Model, Result, guid, shared,
    state,
};

use crate::time_vr;

pub type Fmi3Instance = *mut c_void;
pub type Fmi3InstanceEnvironment = *mut c_void;
pub type Fmi3FmuState = *mut c_void;
pub type Fmi3String = *const c_char;
pub type Fmi3ValueReference = u32;
pub type Fmi3Status = i32;
pub type Fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(Fmi3InstanceEnvironment, Fmi3Status, Fmi3String, Fmi3String)>;

pub const OK: Fmi3Status = 0;
pub const WARNING: Fmi3Status = 1;
pub const DISCARD: Fmi3Status = 2;
pub const ERROR: Fmi3Status = 3;
pub const FATAL: Fmi3Status = 4;

/// The importer's log-message callback, bound to one instance.
#[derive(Clone, Copy)]
pub struct Logger {
    callback: Fmi3LogMessageCallback,
    env: Fmi3InstanceEnvironment,
}

impl Logger {
    fn log(&self, status: Fmi3Status, category: usize, message: &str) {
        let Some(callback) = self.callback else {
            return;
        };
        let category = CString::new(LOG_CATEGORIES[category].0).expect("no NUL in names");
        let message = CString::new(message.replace('\0', " ")).expect("NULs replaced");
        // SAFETY: the callback came from fmi3InstantiateCoSimulation and FMI 3.0 requires it to
        // stay callable for the instance's lifetime; both strings are NUL-terminated and
        // outlive the call.
        unsafe { callback(self.env, status, category.as_ptr(), message.as_ptr()) };
    }
}

/// FMI 3.0, as the [`Version`] of the shared [`Component`].
pub struct Fmi3;

impl Version for Fmi3 {
    type Status = Fmi3Status;
    type Logger = Logger;
    const OK: Fmi3Status = OK;
    const WARNING: Fmi3Status = WARNING;
    const DISCARD: Fmi3Status = DISCARD;
    const ERROR: Fmi3Status = ERROR;
    const FATAL: Fmi3Status = FATAL;
    /// So that this model's FMI 2.0 component is refused by the FMI 3.0 functions.
    const MAGIC_SALT: u64 = 0x3333;
    const NAMES: &'static fmi_export::Names = crate::NAMES;

    fn log(logger: &Logger, status: Fmi3Status, category: usize, message: &str) {
        logger.log(status, category, message);
    }
}

/// What `fmi3Instance` points to.
pub type Fmi3Component<M> = Component<M, Fmi3>;

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3InstantiateCoSimulation`. Event mode, early return and intermediate updates are not
/// used by this FMU (it never asks for them), so those arguments are accepted and ignored.
///
/// # Safety
/// The pointers must be NULL or valid as FMI 3.0 defines them.
pub unsafe fn instantiate<M: Model>(
    instance_name: Fmi3String,
    token: Fmi3String,
    resource_path: Fmi3String,
    logging_on: bool,
    env: Fmi3InstanceEnvironment,
    log_message: Fmi3LogMessageCallback,
) -> Fmi3Instance {
    const F: &str = "fmi3InstantiateCoSimulation";
    let logger = Logger {
        callback: log_message,
        env,
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: NULL or NUL-terminated as FMI requires.
        let name = unsafe { string(instance_name, F, "instanceName") }.map_err(|f| f.message)?;
        if name.is_empty() {
            return Err("instanceName is empty".to_owned());
        }
        let expected = guid::<M>();
        // SAFETY: NULL or NUL-terminated as FMI requires.
        let given = unsafe { string(token, F, "instantiationToken") }.map_err(|f| f.message)?;
        if given != expected {
            return Err(format!(
                "instantiationToken \"{given}\" does not match this binary's \"{expected}\" \
                 (modelDescription.xml and binary are from different builds)"
            ));
        }
        let resources = if resource_path.is_null() {
            None
        } else {
            // SAFETY: non-NULL and NUL-terminated as FMI requires.
            let p = unsafe { string(resource_path, F, "resourcePath") }.map_err(|f| f.message)?;
            Some(std::path::PathBuf::from(p))
        };
        let comp = Box::new(Fmi3Component::<M>::new(
            logger,
            name.to_owned(),
            resources.clone(),
            logging_on,
        ));
        comp.log(
            OK,
            CAT_EVENTS,
            &format!(
                "{F}: {} instance \"{name}\", resources {}",
                M::MODEL_IDENTIFIER,
                resources.map_or("none".to_owned(), |p| p.display().to_string())
            ),
        );
        Ok(comp)
    }));
    match result {
        Ok(Ok(comp)) => Box::into_raw(comp) as Fmi3Instance,
        Ok(Err(msg)) => {
            logger.log(ERROR, CAT_ERROR, &format!("{F}: {msg}"));
            std::ptr::null_mut()
        }
        Err(payload) => {
            let msg = format!("{F}: internal error: {}", panic_message(&*payload));
            logger.log(FATAL, CAT_FATAL, &msg);
            std::ptr::null_mut()
        }
    }
}

/// `fmi3FreeInstance`.
///
/// # Safety
/// `c` must be NULL or a live component of `M`; it is invalid afterwards.
pub unsafe fn free_instance<M: Model>(c: Fmi3Instance) {
    // SAFETY: forwarded contract.
    unsafe { fmi_export::component::free_instance::<M, Fmi3>(c) }
}

/// # Safety
/// `c` as in [`with`]; `categories` NULL or `n` C strings.
pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi3Instance,
    logging_on: bool,
    n: usize,
    categories: *const Fmi3String,
) -> Fmi3Status {
    const F: &str = "fmi3SetDebugLogging";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            shared::set_debug_logging(&mut comp.instance, logging_on, n, categories, F)
        })
    }
}

/// `fmi3EnterInitializationMode`: FMI 2.0's setup of the experiment and entering of
/// Initialization Mode in one call.
///
/// # Safety
/// `c` as in [`with`].
pub unsafe fn enter_initialization_mode<M: Model>(
    c: Fmi3Instance,
    _tolerance_defined: bool,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: bool,
    stop_time: f64,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, "fmi3EnterInitializationMode", |comp| {
            comp.instance
                .setup_experiment(start_time, stop_time_defined.then_some(stop_time))?;
            comp.instance.enter_initialization_mode()?;
            comp.log(OK, CAT_EVENTS, "fmi3EnterInitializationMode done");
            Ok(())
        })
    }
}

macro_rules! simple {
    ($fn:ident, $name:literal, $method:ident) => {
        /// # Safety
        /// `c` must be NULL or a live component of `M`.
        pub unsafe fn $fn<M: Model>(c: Fmi3Instance) -> Fmi3Status {
            // SAFETY: forwarded contract.
            unsafe {
                with::<M, Fmi3>(c, $name, |comp| {
                    comp.instance.$method()?;
                    comp.log(OK, CAT_EVENTS, concat!($name, " done"));
                    Ok(())
                })
            }
        }
    };
}

simple!(
    exit_initialization_mode,
    "fmi3ExitInitializationMode",
    exit_initialization_mode
);
simple!(terminate, "fmi3Terminate", terminate);
simple!(reset, "fmi3Reset", reset);

/// The arrays of a getter or setter: FMI 3.0 passes `nValues` besides `nValueReferences`;
/// for scalar variables they must be equal.
///
/// # Safety
/// `vr` NULL or valid for `n` elements.
unsafe fn vrs_of<'a>(
    vr: *const Fmi3ValueReference,
    n: usize,
    n_values: usize,
    f: &str,
) -> Result<&'a [u32]> {
    if n_values != n {
        return Err(Failure::error(format!(
            "{f}: nValues = {n_values} but nValueReferences = {n} (every variable is a scalar)"
        )));
    }
    // SAFETY: forwarded contract.
    unsafe { slice(vr, n, f, "valueReferences") }
}

/// # Safety
/// `c` as in [`with`]; `vr` and `value` NULL or valid for `n` elements.
pub unsafe fn get_float64<M: Model>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    n: usize,
    value: *mut f64,
    n_values: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetFloat64";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            let vrs = vrs_of(vr, n, n_values, F)?;
            let out = slice_mut(value, n, F, "values")?;
            let time = time_vr::<M>();
            if !vrs.contains(&time) {
                return comp.instance.get_real(vrs, out);
            }
            comp.instance.check(F, state::get_values())?;
            for (o, &vr) in out.iter_mut().zip(vrs) {
                *o = if vr == time {
                    comp.instance.time()
                } else {
                    let mut x = [0.0];
                    comp.instance.get_real(&[vr], &mut x)?;
                    x[0]
                };
            }
            Ok(())
        })
    }
}

/// # Safety
/// As [`get_float64`].
pub unsafe fn get_int32<M: Model>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    n: usize,
    value: *mut i32,
    n_values: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetInt32";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            let vrs = vrs_of(vr, n, n_values, F)?;
            comp.instance
                .get_integer(vrs, slice_mut(value, n, F, "values")?)
        })
    }
}

/// # Safety
/// As [`get_float64`].
pub unsafe fn get_boolean<M: Model>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    n: usize,
    value: *mut bool,
    n_values: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetBoolean";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            let vrs = vrs_of(vr, n, n_values, F)?;
            comp.instance
                .get_boolean(vrs, slice_mut(value, n, F, "values")?)
        })
    }
}

/// # Safety
/// As [`get_float64`]; the strings live until the next call on this instance.
pub unsafe fn get_string<M: Model>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    n: usize,
    value: *mut Fmi3String,
    n_values: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetString";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            let vrs = vrs_of(vr, n, n_values, F)?;
            let out = slice_mut(value, n, F, "values")?;
            comp.strings = c_strings(comp.instance.get_string(vrs)?);
            for (o, s) in out.iter_mut().zip(&comp.strings) {
                *o = s.as_ptr();
            }
            Ok(())
        })
    }
}

/// The independent variable is never set.
fn refuse_time<M: Model>(vrs: &[u32], f: &str) -> Result<()> {
    if vrs.contains(&time_vr::<M>()) {
        return Err(Failure::error(format!(
            "{f}: variable \"time\" (vr {}) is the independent variable and cannot be set",
            time_vr::<M>()
        )));
    }
    Ok(())
}

/// # Safety
/// `c` as in [`with`]; `vr` and `value` NULL or valid for `n` elements.
pub unsafe fn set_float64<M: Model>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    n: usize,
    value: *const f64,
    n_values: usize,
) -> Fmi3Status {
    const F: &str = "fmi3SetFloat64";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            let vrs = vrs_of(vr, n, n_values, F)?;
            if vrs.contains(&time_vr::<M>()) {
                comp.instance.check(F, state::set_values())?;
                refuse_time::<M>(vrs, F)?;
            }
            comp.instance.set_real(vrs, slice(value, n, F, "values")?)
        })
    }
}

/// # Safety
/// As [`set_float64`].
pub unsafe fn set_int32<M: Model>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    n: usize,
    value: *const i32,
    n_values: usize,
) -> Fmi3Status {
    const F: &str = "fmi3SetInt32";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            let vrs = vrs_of(vr, n, n_values, F)?;
            comp.instance
                .set_integer(vrs, slice(value, n, F, "values")?)
        })
    }
}

/// # Safety
/// As [`set_float64`].
pub unsafe fn set_boolean<M: Model>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    n: usize,
    value: *const bool,
    n_values: usize,
) -> Fmi3Status {
    const F: &str = "fmi3SetBoolean";
    // SAFETY: forwarded contract. A C `bool` that is not 0 or 1 would be undefined behaviour
    // in Rust, so the bytes are read as `u8`.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            let vrs = vrs_of(vr, n, n_values, F)?;
            let values: Vec<bool> = slice(value as *const u8, n, F, "values")?
                .iter()
                .map(|&b| b != 0)
                .collect();
            comp.instance.set_boolean(vrs, &values)
        })
    }
}

/// # Safety
/// As [`set_float64`]; each string NUL-terminated.
pub unsafe fn set_string<M: Model>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    n: usize,
    value: *const Fmi3String,
    n_values: usize,
) -> Fmi3Status {
    const F: &str = "fmi3SetString";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            let vrs = vrs_of(vr, n, n_values, F)?;
            let values = strings(value, n, F, "values")?;
            comp.instance.set_string(vrs, &values)
        })
    }
}

/// A getter or setter of a type no variable has (Float32, Int8, ..., Binary, Clock).
///
/// # Safety
/// `c` must be NULL or a live component of `M`; `vr` NULL or valid for `n` elements.
pub unsafe fn no_such_type<M: Model>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    n: usize,
    function: &str,
    type_name: &str,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, function, |comp| {
            comp.instance.check(function, state::alive())?;
            let vrs = slice(vr, n, function, "valueReferences")?;
            match vrs.first() {
                None => Ok(()),
                Some(&vr) => Err(Failure::error(format!(
                    "{function}: no variable of {} is of type {type_name} (vr {vr})",
                    M::MODEL_IDENTIFIER
                ))),
            }
        })
    }
}

/// `fmi3DoStep`. This FMU has no events and never returns early: on success the flags are
/// false and `lastSuccessfulTime` is the end of the step; a discarded step asks the importer to
/// terminate (`terminateSimulation`) and leaves `lastSuccessfulTime` at its start.
///
/// # Safety
/// `c` as in [`with`]; the four out pointers valid for writing.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: Fmi3Instance,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior: bool,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> Fmi3Status {
    const F: &str = "fmi3DoStep";
    let mut warned = false;
    let mut time = None;
    // SAFETY: forwarded contract.
    let status = unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            for (p, what) in [
                (event_handling_needed, "eventHandlingNeeded"),
                (terminate_simulation, "terminateSimulation"),
                (early_return, "earlyReturn"),
            ] {
                slice_mut(p, 1, F, what)?;
            }
            slice_mut(last_successful_time, 1, F, "lastSuccessfulTime")?;
            let result = comp
                .instance
                .do_step(current_communication_point, communication_step_size);
            time = Some(comp.instance.time());
            if let Some(w) = result? {
                comp.log(WARNING, CAT_WARNING, &w);
                warned = true;
            }
            Ok(())
        })
    };
    if let Some(t) = time {
        // SAFETY: checked non-NULL above (`time` is set only after the checks passed), and
        // valid for writing by contract.
        unsafe {
            *event_handling_needed = false;
            *early_return = false;
            *terminate_simulation = status == DISCARD;
            *last_successful_time = t;
        }
    }
    if status == OK && warned {
        WARNING
    } else {
        status
    }
}

/// # Safety
/// `c` as in [`with`]; `state` valid for writing an `fmi3FMUState` that is NULL or one this FMU
/// returned.
pub unsafe fn get_fmu_state<M: Model>(c: Fmi3Instance, state: *mut Fmi3FmuState) -> Fmi3Status {
    const F: &str = "fmi3GetFMUState";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            shared::get_fmu_state(&mut comp.instance, state, F)
        })
    }
}

/// # Safety
/// As [`get_fmu_state`]; `state` one this FMU returned.
pub unsafe fn set_fmu_state<M: Model>(c: Fmi3Instance, state: Fmi3FmuState) -> Fmi3Status {
    const F: &str = "fmi3SetFMUState";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            shared::set_fmu_state(&mut comp.instance, state, F)
        })
    }
}

/// # Safety
/// As [`get_fmu_state`]; `*state` is NULL afterwards.
pub unsafe fn free_fmu_state<M: Model>(c: Fmi3Instance, state: *mut Fmi3FmuState) -> Fmi3Status {
    const F: &str = "fmi3FreeFMUState";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            shared::free_fmu_state(&mut comp.instance, state, F)
        })
    }
}

/// # Safety
/// As [`set_fmu_state`]; `size` valid for writing.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi3Instance,
    state: Fmi3FmuState,
    size: *mut usize,
) -> Fmi3Status {
    const F: &str = "fmi3SerializedFMUStateSize";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            shared::serialized_fmu_state_size(&mut comp.instance, state, size, F)
        })
    }
}

/// # Safety
/// As [`set_fmu_state`]; `buffer` valid for writing `size` bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi3Instance,
    state: Fmi3FmuState,
    buffer: *mut u8,
    size: usize,
) -> Fmi3Status {
    const F: &str = "fmi3SerializeFMUState";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            shared::serialize_fmu_state(&mut comp.instance, state, buffer, size, F)
        })
    }
}

/// # Safety
/// `buffer` valid for `size` bytes; `state` as in [`get_fmu_state`].
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: Fmi3Instance,
    buffer: *const u8,
    size: usize,
    state: *mut Fmi3FmuState,
) -> Fmi3Status {
    const F: &str = "fmi3DeserializeFMUState";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, F, |comp| {
            shared::deserialize_fmu_state(&mut comp.instance, buffer, size, state, F)
        })
    }
}

/// Functions this FMU does not provide (Model Exchange, Scheduled Execution, Event and
/// Configuration Mode, clocks, derivatives): they log why and return `fmi3Error`.
///
/// # Safety
/// `c` must be NULL or a live component of `M`.
pub unsafe fn unsupported<M: Model>(c: Fmi3Instance, function: &str, why: &str) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi3>(c, function, |_| {
            Err(Failure::error(format!(
                "{function}: not supported by {} ({why})",
                M::MODEL_IDENTIFIER
            )))
        })
    }
}

/// Writes the FMI 3.0 model description into `buffer`, as `schulerModelDescriptionXml` does
/// the FMI 2.0 one; returns its length, 0 when it cannot be generated.
///
/// # Safety
/// `buffer` NULL or valid for writing `capacity` bytes.
pub unsafe fn model_description_xml<M: Model>(buffer: *mut c_char, capacity: usize) -> usize {
    // SAFETY: forwarded contract.
    unsafe { copy_text(crate::model_description_xml::<M>, buffer, capacity) }
}
