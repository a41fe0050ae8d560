//! FMI 3.0 Co-Simulation through its C API: the binary's functions looked up once per instance
//! with the signatures of the FMI 3.0 headers (`fmi-sys`'s bindings of them), and the calls of
//! [`super::Slave`].
//!
//! Not the `fmi` crate's `fmi3` module: its instances give the FMU no instance environment, so
//! a log message could not be told apart by instance (a failed run names the FMU by its own
//! last log line), and it would read the model description a second time with another schema.
//! Here the environment is the instance's name, and the messages are logged as `fmi-sys` logs
//! FMI 2.0's: module path `logger`, target the instance, so a logger sees both versions alike.
//!
//! The instance is created without event mode and without early return: exit from
//! initialization enters Step Mode, and `fmi3DoStep` must take the whole step.

use std::borrow::Cow;
use std::ffi::{CStr, CString, c_void};
use std::path::{Path, PathBuf};

use fmi_sys::fmi3 as c;
use model_description::ModelDescription;

use crate::error::{ArchiveError, CallStatus, Status};

/// The function type inside one of the headers' `Option<fn>` typedefs.
trait Callable {
    type Fn;
}
impl<F> Callable for Option<F> {
    type Fn = F;
}
type Fn<T> = <T as Callable>::Fn;

/// The FMI 3.0 functions the engine calls, from one loaded binary.
struct Api {
    instantiate: Fn<c::fmi3InstantiateCoSimulationTYPE>,
    free: Fn<c::fmi3FreeInstanceTYPE>,
    enter_initialization: Fn<c::fmi3EnterInitializationModeTYPE>,
    exit_initialization: Fn<c::fmi3ExitInitializationModeTYPE>,
    do_step: Fn<c::fmi3DoStepTYPE>,
    terminate: Fn<c::fmi3TerminateTYPE>,
    get_float64: Fn<c::fmi3GetFloat64TYPE>,
    set_float64: Fn<c::fmi3SetFloat64TYPE>,
    get_int32: Fn<c::fmi3GetInt32TYPE>,
    set_int32: Fn<c::fmi3SetInt32TYPE>,
    get_boolean: Fn<c::fmi3GetBooleanTYPE>,
    set_boolean: Fn<c::fmi3SetBooleanTYPE>,
    get_string: Fn<c::fmi3GetStringTYPE>,
    set_string: Fn<c::fmi3SetStringTYPE>,
    /// The functions above point into it: it is unloaded only with them.
    _library: libloading::Library,
}

impl Api {
    fn load(path: &Path) -> Result<Api, String> {
        // SAFETY: loading runs the binary's initializers: an FMU's binary is code the user chose
        // to run, as with FMI 2.0 (whose `fmi` crate loads it the same way).
        let library = unsafe { libloading::Library::new(path) }
            .map_err(|e| format!("cannot load {}: {e}", path.display()))?;
        macro_rules! function {
            ($name:ident, $ty:ident) => {{
                // SAFETY: the symbol of this name has this signature in the FMI 3.0 headers
                // (`c::$ty` is their typedef); `Option` stands for a NULL address.
                let f =
                    unsafe { library.get::<c::$ty>(concat!(stringify!($name), "\0").as_bytes()) }
                        .ok()
                        .and_then(|f| *f);
                f.ok_or_else(|| {
                    format!("{} does not export {}", path.display(), stringify!($name))
                })?
            }};
        }
        Ok(Api {
            instantiate: function!(fmi3InstantiateCoSimulation, fmi3InstantiateCoSimulationTYPE),
            free: function!(fmi3FreeInstance, fmi3FreeInstanceTYPE),
            enter_initialization: function!(
                fmi3EnterInitializationMode,
                fmi3EnterInitializationModeTYPE
            ),
            exit_initialization: function!(
                fmi3ExitInitializationMode,
                fmi3ExitInitializationModeTYPE
            ),
            do_step: function!(fmi3DoStep, fmi3DoStepTYPE),
            terminate: function!(fmi3Terminate, fmi3TerminateTYPE),
            get_float64: function!(fmi3GetFloat64, fmi3GetFloat64TYPE),
            set_float64: function!(fmi3SetFloat64, fmi3SetFloat64TYPE),
            get_int32: function!(fmi3GetInt32, fmi3GetInt32TYPE),
            set_int32: function!(fmi3SetInt32, fmi3SetInt32TYPE),
            get_boolean: function!(fmi3GetBoolean, fmi3GetBooleanTYPE),
            set_boolean: function!(fmi3SetBoolean, fmi3SetBooleanTYPE),
            get_string: function!(fmi3GetString, fmi3GetStringTYPE),
            set_string: function!(fmi3SetString, fmi3SetStringTYPE),
            _library: library,
        })
    }
}

/// An unpacked FMI 3.0 FMU: its folder, its binary, what instantiation passes.
pub(crate) struct Import {
    /// The unpacked archive, removed on drop.
    _dir: tempfile::TempDir,
    library: PathBuf,
    token: CString,
    /// FMI 3.0 §2.3.1: the absolute path of `resources/`, with a trailing separator.
    resources: CString,
}

impl Import {
    /// `binary` is the binary's path inside the archive.
    pub(crate) fn new(
        dir: tempfile::TempDir,
        description: &ModelDescription,
        binary: &str,
    ) -> Result<Import, ArchiveError> {
        let nul = |what: &str| ArchiveError::Load(format!("{what} holds a NUL character"));
        let token =
            CString::new(description.guid.as_str()).map_err(|_| nul("the instantiationToken"))?;
        let mut resources = std::path::absolute(dir.path().join("resources"))
            .map_err(|e| ArchiveError::Load(format!("the resources folder: {e}")))?
            .into_os_string();
        resources.push(std::path::MAIN_SEPARATOR_STR);
        let resources = CString::new(resources.into_encoded_bytes())
            .map_err(|_| nul("the path of the resources folder"))?;
        Ok(Import {
            library: dir.path().join(binary),
            _dir: dir,
            token,
            resources,
        })
    }

    /// `fmi3InstantiateCoSimulation`: not visible, no event mode, no early return, no
    /// intermediate update.
    pub(crate) fn instantiate(&self, name: &str, logging: bool) -> Result<Instance, String> {
        let api = Api::load(&self.library)?;
        let c_name =
            CString::new(name).map_err(|_| format!("instance name {name:?} holds a NUL"))?;
        let env = Box::new(Environment {
            name: name.to_owned(),
        });
        let env_ptr = std::ptr::from_ref::<Environment>(&env)
            .cast_mut()
            .cast::<c_void>();
        // SAFETY: the strings are NUL-terminated and outlive the call; no intermediate
        // variables (NULL, 0); `env_ptr` points to the boxed environment, which the instance
        // keeps until after `fmi3FreeInstance`, so `log_message` may read it whenever the FMU
        // calls it; `log_message` has the signature of `fmi3LogMessageCallback`.
        let ptr = unsafe {
            (api.instantiate)(
                c_name.as_ptr(),
                self.token.as_ptr(),
                self.resources.as_ptr(),
                false,
                logging,
                false,
                false,
                std::ptr::null(),
                0,
                env_ptr,
                Some(log_message),
                None,
            )
        };
        if ptr.is_null() {
            return Err("fmi3InstantiateCoSimulation returned NULL".to_owned());
        }
        Ok(Instance {
            ptr,
            booleans: Vec::new(),
            api,
            _env: env,
        })
    }
}

/// What the FMU hands back to [`log_message`]: whose message it is.
struct Environment {
    name: String,
}

/// The `fmi3LogMessageCallback`: the message as a `log` record of the instance.
unsafe extern "C" fn log_message(
    env: c::fmi3InstanceEnvironment,
    status: c::fmi3Status,
    _category: c::fmi3String,
    message: c::fmi3String,
) {
    // Nothing may unwind into the FMU.
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let name = if env.is_null() {
            "?"
        } else {
            // SAFETY: a non-NULL environment is the one `instantiate` passed, alive until the
            // instance is freed, and no FMU calls the callback after that.
            unsafe { &(*env.cast::<Environment>()).name }.as_str()
        };
        let message = if message.is_null() {
            Cow::Borrowed("")
        } else {
            // SAFETY: a non-NULL fmi3String is NUL-terminated and valid during the call.
            unsafe { CStr::from_ptr(message) }.to_string_lossy()
        };
        let level = match status {
            c::fmi3Status_fmi3OK => log::Level::Info,
            c::fmi3Status_fmi3Warning | c::fmi3Status_fmi3Discard => log::Level::Warn,
            _ => log::Level::Error,
        };
        log::logger().log(
            &log::Record::builder()
                .args(format_args!("{message}"))
                .level(level)
                .module_path(Some("logger"))
                .target(name)
                .build(),
        );
    }));
}

fn status(s: c::fmi3Status) -> Status {
    match s {
        c::fmi3Status_fmi3OK | c::fmi3Status_fmi3Warning => Ok(()),
        c::fmi3Status_fmi3Discard => Err(CallStatus::Discard),
        c::fmi3Status_fmi3Fatal => Err(CallStatus::Fatal),
        _ => Err(CallStatus::Error),
    }
}

/// One FMI 3.0 instance, freed on drop. Every call below passes `ptr`, the instance
/// `fmi3InstantiateCoSimulation` returned, to a function of the same loaded binary, with
/// `n` value references and `n` values (scalars only: `model_description` refuses arrays).
pub(crate) struct Instance {
    ptr: c::fmi3Instance,
    /// Room for `fmi3Boolean`s (C `bool`), which the engine keeps as FMI 2.0's integers.
    booleans: Vec<bool>,
    api: Api,
    _env: Box<Environment>,
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: `ptr` is live and freed once; the binary is still loaded (`api` drops after).
        unsafe { (self.api.free)(self.ptr) }
    }
}

impl Instance {
    pub(crate) fn enter_initialization(&mut self, start: f64, stop: Option<f64>) -> Status {
        // SAFETY: see `Instance`.
        status(unsafe {
            (self.api.enter_initialization)(
                self.ptr,
                false,
                0.0,
                start,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        })
    }

    pub(crate) fn exit_initialization(&mut self) -> Status {
        // SAFETY: see `Instance`.
        status(unsafe { (self.api.exit_initialization)(self.ptr) })
    }

    /// A step that asks to end the simulation, or returns early (not allowed at
    /// instantiation), is a failed one.
    #[inline]
    pub(crate) fn do_step(&mut self, t: f64, h: f64) -> Status {
        let (mut event, mut terminate, mut early, mut reached) = (false, false, false, t);
        // SAFETY: see `Instance`; the four out-pointers are locals.
        status(unsafe {
            (self.api.do_step)(
                self.ptr,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut reached,
            )
        })?;
        if terminate {
            return Err(CallStatus::Terminated);
        }
        if early {
            return Err(CallStatus::EarlyReturn);
        }
        Ok(())
    }

    pub(crate) fn terminate(&mut self) -> Status {
        // SAFETY: see `Instance`.
        status(unsafe { (self.api.terminate)(self.ptr) })
    }

    #[inline]
    pub(crate) fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        debug_assert_eq!(vrs.len(), out.len());
        let n = vrs.len().min(out.len());
        // SAFETY: see `Instance`; both slices hold at least `n` elements.
        status(unsafe { (self.api.get_float64)(self.ptr, vrs.as_ptr(), n, out.as_mut_ptr(), n) })
    }

    #[inline]
    pub(crate) fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        debug_assert_eq!(vrs.len(), values.len());
        let n = vrs.len().min(values.len());
        // SAFETY: see `Instance`; both slices hold at least `n` elements.
        status(unsafe { (self.api.set_float64)(self.ptr, vrs.as_ptr(), n, values.as_ptr(), n) })
    }

    #[inline]
    pub(crate) fn get_int32(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        debug_assert_eq!(vrs.len(), out.len());
        let n = vrs.len().min(out.len());
        // SAFETY: see `Instance`; both slices hold at least `n` elements.
        status(unsafe { (self.api.get_int32)(self.ptr, vrs.as_ptr(), n, out.as_mut_ptr(), n) })
    }

    #[inline]
    pub(crate) fn set_int32(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        debug_assert_eq!(vrs.len(), values.len());
        let n = vrs.len().min(values.len());
        // SAFETY: see `Instance`; both slices hold at least `n` elements.
        status(unsafe { (self.api.set_int32)(self.ptr, vrs.as_ptr(), n, values.as_ptr(), n) })
    }

    #[inline]
    pub(crate) fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        debug_assert_eq!(vrs.len(), out.len());
        let n = vrs.len().min(out.len());
        self.booleans.resize(n, false);
        // SAFETY: see `Instance`; `vrs` and `booleans` hold at least `n` elements.
        status(unsafe {
            (self.api.get_boolean)(self.ptr, vrs.as_ptr(), n, self.booleans.as_mut_ptr(), n)
        })?;
        for (o, &b) in out.iter_mut().zip(&self.booleans) {
            *o = i32::from(b);
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        debug_assert_eq!(vrs.len(), values.len());
        let n = vrs.len().min(values.len());
        self.booleans.clear();
        self.booleans.extend(values[..n].iter().map(|&v| v != 0));
        // SAFETY: see `Instance`; `vrs` and `booleans` hold at least `n` elements.
        status(unsafe {
            (self.api.set_boolean)(self.ptr, vrs.as_ptr(), n, self.booleans.as_ptr(), n)
        })
    }

    pub(crate) fn get_string(&mut self, vr: u32) -> Result<String, CallStatus> {
        let mut s: c::fmi3String = std::ptr::null();
        // SAFETY: see `Instance`; one value reference, room for one pointer.
        status(unsafe { (self.api.get_string)(self.ptr, &vr, 1, &mut s, 1) })?;
        if s.is_null() {
            return Err(CallStatus::Error);
        }
        // SAFETY: a non-NULL fmi3String is NUL-terminated and valid until the next call on the
        // instance; it is copied before that.
        Ok(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
    }

    pub(crate) fn set_string(&mut self, vr: u32, value: &CString) -> Status {
        let p = value.as_ptr();
        // SAFETY: see `Instance`; one value reference, one NUL-terminated string that outlives
        // the call.
        status(unsafe { (self.api.set_string)(self.ptr, &vr, 1, &p, 1) })
    }
}
