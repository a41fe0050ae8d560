//! The C side of the FMI 2.0 interface: its status codes, its logger ([`Fmi2`], the
//! [`Version`] of the shared [`Component`]) and the body of every `fmi2*` function.
//!
//! Every function here is generic over the model and is called from the `#[no_mangle]` shims
//! that [`crate::export_fmu!`] expands in the FMU crate. A function turns its pointers into
//! slices, calls the safe [`Instance`] method inside [`with`], which logs a failure and returns
//! the status. A panic is caught, logged and answered with `fmi2Fatal`; it never unwinds into
//! the importer. It must not know what FMI 3.0 does differently (`fmi3-export`).

use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

use fmi_export::component::{Component, Version, with};
use fmi_export::ptr::{c_strings, copy_text, panic_message, slice, slice_mut, string, strings};
use fmi_export::status::Failure;
use fmi_export::{
    CAT_ERROR, CAT_EVENTS, CAT_WARNING, Instance, LOG_CATEGORIES, Model, guid, shared,
};
pub use fmi_sys::fmi2 as sys;
use sys::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2ComponentEnvironment,
    fmi2FMUstate, fmi2Integer, fmi2Real, fmi2Status, fmi2StatusKind, fmi2String, fmi2Type,
    fmi2ValueReference,
};

use crate::resource;

pub const OK: fmi2Status = sys::fmi2Status_fmi2OK;
pub const WARNING: fmi2Status = sys::fmi2Status_fmi2Warning;
pub const DISCARD: fmi2Status = sys::fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = sys::fmi2Status_fmi2Error;
pub const FATAL: fmi2Status = sys::fmi2Status_fmi2Fatal;

type LoggerFn = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);

/// The importer's logger, bound to one instance.
#[derive(Clone)]
pub struct Logger {
    callback: LoggerFn,
    env: fmi2ComponentEnvironment,
    name: CString,
}

impl Logger {
    fn log(&self, status: fmi2Status, category: usize, message: &str) {
        let category = CString::new(LOG_CATEGORIES[category].0).expect("no NUL in names");
        let message = CString::new(message.replace('\0', " ")).expect("NULs replaced");
        // SAFETY: the callback came from the importer's fmi2CallbackFunctions and FMI requires it
        // to stay callable for the instance's lifetime; every string passed is NUL-terminated
        // and outlives the call, and "%s" consumes exactly the one variadic argument given.
        unsafe {
            (self.callback)(
                self.env,
                self.name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// FMI 2.0, as the [`Version`] of the shared [`Component`].
pub struct Fmi2;

impl Version for Fmi2 {
    type Status = fmi2Status;
    type Logger = Logger;
    const OK: fmi2Status = OK;
    const WARNING: fmi2Status = WARNING;
    const DISCARD: fmi2Status = DISCARD;
    const ERROR: fmi2Status = ERROR;
    const FATAL: fmi2Status = FATAL;
    const MAGIC_SALT: u64 = 0;
    const NAMES: &'static fmi_export::Names = crate::NAMES;

    fn log(logger: &Logger, status: fmi2Status, category: usize, message: &str) {
        logger.log(status, category, message);
    }
}

/// What `fmi2Component` points to.
pub type Fmi2Component<M> = Component<M, Fmi2>;

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`.
///
/// # Safety
/// The pointers must be NULL or valid as FMI 2.0 defines them.
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-NULL, and FMI requires it to point to a valid fmi2CallbackFunctions.
    let functions = unsafe { &*functions };
    let Some(callback) = functions.logger else {
        return std::ptr::null_mut();
    };
    let name = if instance_name.is_null() {
        None
    } else {
        // SAFETY: non-NULL and NUL-terminated as FMI requires.
        unsafe { CStr::from_ptr(instance_name) }
            .to_str()
            .ok()
            .filter(|s| !s.is_empty())
    };
    let logger = Logger {
        callback,
        env: functions.componentEnvironment,
        name: CString::new(name.unwrap_or("")).expect("from a C string"),
    };
    let refuse = |msg: String| {
        logger.log(ERROR, CAT_ERROR, &format!("fmi2Instantiate: {msg}"));
        std::ptr::null_mut()
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        let Some(name) = name else {
            return Err("instanceName is NULL or empty".to_owned());
        };
        if fmu_type != sys::fmi2Type_fmi2CoSimulation {
            return Err(format!(
                "{} supports fmi2CoSimulation only, not fmuType {fmu_type}",
                M::MODEL_IDENTIFIER
            ));
        }
        let expected = guid::<M>();
        // SAFETY: NULL or NUL-terminated as FMI requires.
        let given =
            unsafe { string(fmu_guid, "fmi2Instantiate", "fmuGUID") }.map_err(|f| f.message)?;
        if given != expected {
            return Err(format!(
                "fmuGUID \"{given}\" does not match this binary's \"{expected}\" \
                 (modelDescription.xml and binary are from different builds)"
            ));
        }
        let resources = if resource_location.is_null() {
            None
        } else {
            // SAFETY: non-NULL and NUL-terminated as FMI requires.
            let uri = unsafe { string(resource_location, "fmi2Instantiate", "location") }
                .map_err(|f| f.message)?;
            Some(resource::resource_path(uri)?)
        };
        let comp = Box::new(Fmi2Component::<M>::new(
            // The logger that reports refusals, already bound to this (non-empty) name.
            logger.clone(),
            name.to_owned(),
            resources.clone(),
            logging_on != 0,
        ));
        comp.log(
            OK,
            CAT_EVENTS,
            &format!(
                "fmi2Instantiate: {} instance \"{name}\", resources {}",
                M::MODEL_IDENTIFIER,
                resources.map_or("none".to_owned(), |p| p.display().to_string())
            ),
        );
        Ok(comp)
    }));
    match result {
        Ok(Ok(comp)) => Box::into_raw(comp) as fmi2Component,
        Ok(Err(msg)) => refuse(msg),
        Err(payload) => refuse(format!("internal error: {}", panic_message(&*payload))),
    }
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` must be NULL or a live component of `M`; it is invalid afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    // SAFETY: forwarded contract.
    unsafe { fmi_export::component::free_instance::<M, Fmi2>(c) }
}

/// # Safety
/// `c` as in [`with`]; `categories` NULL or `n` C strings.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    // SAFETY: `c` and the array satisfy the contract of `with` and `slice` by ours.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            shared::set_debug_logging(&mut comp.instance, logging_on != 0, n, categories, F)
        })
    }
}

macro_rules! simple {
    ($(#[$doc:meta])* $fn:ident, $name:literal, $method:ident) => {
        $(#[$doc])*
        /// # Safety
        /// `c` must be NULL or a live component of `M`.
        pub unsafe fn $fn<M: Model>(c: fmi2Component) -> fmi2Status {
            // SAFETY: forwarded contract.
            unsafe {
                with::<M, Fmi2>(c, $name, |comp| {
                    comp.instance.$method()?;
                    comp.log(OK, CAT_EVENTS, concat!($name, " done"));
                    Ok(())
                })
            }
        }
    };
}

simple!(
    enter_initialization_mode,
    "fmi2EnterInitializationMode",
    enter_initialization_mode
);
simple!(
    exit_initialization_mode,
    "fmi2ExitInitializationMode",
    exit_initialization_mode
);
simple!(terminate, "fmi2Terminate", terminate);
simple!(reset, "fmi2Reset", reset);

/// # Safety
/// `c` must be NULL or a live component of `M`.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, "fmi2SetupExperiment", |comp| {
            let stop = (stop_time_defined != 0).then_some(stop_time);
            comp.instance.setup_experiment(start_time, stop)
        })
    }
}

/// # Safety
/// `c` as in [`with`]; `vr` and `value` NULL or valid for `n` elements.
pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetReal";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            let vrs = slice(vr, n, F, "vr")?;
            let out = slice_mut(value, n, F, "value")?;
            comp.instance.get_real(vrs, out)
        })
    }
}

/// # Safety
/// As [`get_real`].
pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2GetInteger";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            let vrs = slice(vr, n, F, "vr")?;
            let out = slice_mut(value, n, F, "value")?;
            comp.instance.get_integer(vrs, out)
        })
    }
}

/// # Safety
/// As [`get_real`].
pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBoolean";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            let vrs = slice(vr, n, F, "vr")?;
            let out = slice_mut(value, n, F, "value")?;
            let mut b = vec![false; n];
            comp.instance.get_boolean(vrs, &mut b)?;
            for (o, b) in out.iter_mut().zip(b) {
                *o = fmi2Boolean::from(b);
            }
            Ok(())
        })
    }
}

/// # Safety
/// As [`get_real`]; the returned strings live until the next call on this instance.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2GetString";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            let vrs = slice(vr, n, F, "vr")?;
            let out = slice_mut(value, n, F, "value")?;
            comp.strings = c_strings(comp.instance.get_string(vrs)?);
            for (o, s) in out.iter_mut().zip(&comp.strings) {
                *o = s.as_ptr();
            }
            Ok(())
        })
    }
}

/// # Safety
/// `c` as in [`with`]; `vr` and `value` NULL or valid for `n` elements.
pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetReal";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            comp.instance
                .set_real(slice(vr, n, F, "vr")?, slice(value, n, F, "value")?)
        })
    }
}

/// # Safety
/// As [`set_real`].
pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2SetInteger";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            comp.instance
                .set_integer(slice(vr, n, F, "vr")?, slice(value, n, F, "value")?)
        })
    }
}

/// # Safety
/// As [`set_real`].
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2SetBoolean";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            let values: Vec<bool> = slice(value, n, F, "value")?
                .iter()
                .map(|&b| b != 0)
                .collect();
            comp.instance.set_boolean(slice(vr, n, F, "vr")?, &values)
        })
    }
}

/// # Safety
/// As [`set_real`]; each string NUL-terminated.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetString";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            let values = strings(value, n, F, "value")?;
            comp.instance.set_string(slice(vr, n, F, "vr")?, &values)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live component of `M`.
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    let mut warned = false;
    // SAFETY: forwarded contract.
    let status = unsafe {
        with::<M, Fmi2>(c, "fmi2DoStep", |comp| {
            let warning = comp
                .instance
                .do_step(current_communication_point, communication_step_size)?;
            if let Some(w) = warning {
                comp.log(WARNING, CAT_WARNING, &w);
                warned = true;
            }
            Ok(())
        })
    };
    if status == OK && warned {
        WARNING
    } else {
        status
    }
}

/// # Safety
/// `c` as in [`with`]; `state` NULL or a valid pointer to an `fmi2FMUstate` that is NULL or one
/// this FMU returned.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            shared::get_fmu_state(&mut comp.instance, state, F)
        })
    }
}

/// # Safety
/// As [`get_fmu_state`]; `state` one this FMU returned.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            shared::set_fmu_state(&mut comp.instance, state, F)
        })
    }
}

/// # Safety
/// As [`get_fmu_state`]; `*state` is NULL afterwards.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            shared::free_fmu_state(&mut comp.instance, state, F)
        })
    }
}

/// # Safety
/// As [`set_fmu_state`]; `size` valid for writing.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            shared::serialized_fmu_state_size(&mut comp.instance, state, size, F)
        })
    }
}

/// # Safety
/// As [`set_fmu_state`]; `buffer` valid for writing `size` bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    buffer: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            shared::serialize_fmu_state(&mut comp.instance, state, buffer as *mut u8, size, F)
        })
    }
}

/// # Safety
/// `buffer` valid for `size` bytes; `state` as in [`get_fmu_state`].
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    buffer: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, F, |comp| {
            shared::deserialize_fmu_state(&mut comp.instance, buffer as *const u8, size, state, F)
        })
    }
}

/// Functions this FMU does not provide: Model Exchange, directional derivatives, input
/// interpolation, asynchronous steps. They log why and return `fmi2Error`.
///
/// # Safety
/// `c` must be NULL or a live component of `M`.
pub unsafe fn unsupported<M: Model>(c: fmi2Component, function: &str, why: &str) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with::<M, Fmi2>(c, function, |_| {
            Err(Failure::error(format!(
                "{function}: not supported by {} ({why})",
                M::MODEL_IDENTIFIER
            )))
        })
    }
}

/// `fmi2GetXXXStatus`: our steps are synchronous, so only the last successful time and the
/// terminated flag are defined; other kinds are "not available" (`fmi2Discard`). After a
/// discarded step the time is that step's start, and the flag says whether the model asked
/// to end there ([`fmi_export::Severity::Terminate`]).
///
/// # Safety
/// `c` as in [`with`]; `value` valid for writing.
pub unsafe fn get_status<M: Model, T>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut T,
    function: &str,
    answer: impl FnOnce(&Instance<M>, fmi2StatusKind) -> Option<T>,
) -> fmi2Status {
    let mut available = true;
    // SAFETY: forwarded contract.
    let status = unsafe {
        with::<M, Fmi2>(c, function, |comp| {
            comp.instance
                .check(function, fmi_export::state::get_status())?;
            let out = slice_mut(value, 1, function, "value")?;
            match answer(&comp.instance, kind) {
                Some(v) => out[0] = v,
                None => available = false,
            }
            Ok(())
        })
    };
    if status == OK && !available {
        DISCARD
    } else {
        status
    }
}

pub fn last_successful_time<M: Model>(i: &Instance<M>, kind: fmi2StatusKind) -> Option<f64> {
    (kind == sys::fmi2StatusKind_fmi2LastSuccessfulTime).then(|| i.time())
}

pub fn terminated<M: Model>(i: &Instance<M>, kind: fmi2StatusKind) -> Option<fmi2Boolean> {
    (kind == sys::fmi2StatusKind_fmi2Terminated).then(|| fmi2Boolean::from(i.terminated()))
}

/// Writes the model description XML into `buffer` (NUL-terminated) when it fits and returns its
/// length without the NUL; 0 when it cannot be generated. Lets `schuler export` package the
/// XML that this very binary was built from.
///
/// # Safety
/// `buffer` NULL or valid for writing `capacity` bytes.
pub unsafe fn model_description_xml<M: Model>(buffer: *mut c_char, capacity: usize) -> usize {
    // SAFETY: forwarded contract.
    unsafe { copy_text(crate::model_description_xml::<M>, buffer, capacity) }
}

/// The text of `documentation/index.html`, as [`model_description_xml`] gives the XML.
///
/// # Safety
/// `buffer` NULL or valid for writing `capacity` bytes.
pub unsafe fn documentation_html<M: Model>(buffer: *mut c_char, capacity: usize) -> usize {
    // SAFETY: forwarded contract.
    unsafe { copy_text(crate::documentation_html::<M>, buffer, capacity) }
}
