//! Loading an FMU's shared library and resolving its FMI 2.0 functions.

use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};

use fmi_sys::fmi2 as sys;
use libloading::Library;

/// `Option<unsafe extern "C" fn(..)>` → the function pointer type inside, so that the fields of
/// [`Api`] can be declared with fmi-sys's `fmi2XxxTYPE` aliases yet hold non-NULL pointers.
pub trait FnOf {
    type F: Copy;
}
impl<F: Copy> FnOf for Option<F> {
    type F = F;
}

macro_rules! api {
    ($($name:ident: $ty:ident,)*) => {
        /// Every FMI 2.0 function of one loaded library, resolved at load time.
        #[allow(non_snake_case)]
        #[derive(Clone, Copy)]
        pub struct Api {
            $(pub $name: <sys::$ty as FnOf>::F,)*
        }

        /// The names of all FMI 2.0 functions, in the order of the standard's header.
        pub const FMI2_FUNCTIONS: &[&str] = &[$(stringify!($name),)*];

        impl Api {
            fn load(lib: &Library) -> Result<Api, String> {
                Ok(Api {
                    $($name: {
                        let name = concat!(stringify!($name), "\0").as_bytes();
                        // SAFETY: `$ty` is fmi-sys's bindgen type of this very FMI function, an
                        // `Option` of a function pointer, which has the layout of a nullable
                        // pointer, as `dlsym` returns.
                        let symbol = unsafe { lib.get::<sys::$ty>(name) }
                            .map_err(|e| format!("{}: {e}", stringify!($name)))?;
                        (*symbol).ok_or_else(|| format!("{} is NULL", stringify!($name)))?
                    },)*
                })
            }
        }
    };
}

api! {
    fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
    fmi2GetVersion: fmi2GetVersionTYPE,
    fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
    fmi2Instantiate: fmi2InstantiateTYPE,
    fmi2FreeInstance: fmi2FreeInstanceTYPE,
    fmi2SetupExperiment: fmi2SetupExperimentTYPE,
    fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
    fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
    fmi2Terminate: fmi2TerminateTYPE,
    fmi2Reset: fmi2ResetTYPE,
    fmi2GetReal: fmi2GetRealTYPE,
    fmi2GetInteger: fmi2GetIntegerTYPE,
    fmi2GetBoolean: fmi2GetBooleanTYPE,
    fmi2GetString: fmi2GetStringTYPE,
    fmi2SetReal: fmi2SetRealTYPE,
    fmi2SetInteger: fmi2SetIntegerTYPE,
    fmi2SetBoolean: fmi2SetBooleanTYPE,
    fmi2SetString: fmi2SetStringTYPE,
    fmi2GetFMUstate: fmi2GetFMUstateTYPE,
    fmi2SetFMUstate: fmi2SetFMUstateTYPE,
    fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
    fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
    fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
    fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
    fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
    fmi2EnterEventMode: fmi2EnterEventModeTYPE,
    fmi2NewDiscreteStates: fmi2NewDiscreteStatesTYPE,
    fmi2EnterContinuousTimeMode: fmi2EnterContinuousTimeModeTYPE,
    fmi2CompletedIntegratorStep: fmi2CompletedIntegratorStepTYPE,
    fmi2SetTime: fmi2SetTimeTYPE,
    fmi2SetContinuousStates: fmi2SetContinuousStatesTYPE,
    fmi2GetDerivatives: fmi2GetDerivativesTYPE,
    fmi2GetEventIndicators: fmi2GetEventIndicatorsTYPE,
    fmi2GetContinuousStates: fmi2GetContinuousStatesTYPE,
    fmi2GetNominalsOfContinuousStates: fmi2GetNominalsOfContinuousStatesTYPE,
    fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
    fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
    fmi2DoStep: fmi2DoStepTYPE,
    fmi2CancelStep: fmi2CancelStepTYPE,
    fmi2GetStatus: fmi2GetStatusTYPE,
    fmi2GetRealStatus: fmi2GetRealStatusTYPE,
    fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
    fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
    fmi2GetStringStatus: fmi2GetStringStatusTYPE,
}

/// `schulerModelDescriptionXml(buffer, capacity) -> length`, the Schuler extension that
/// returns the model description the binary was built from.
type ModelDescriptionXmlFn = unsafe extern "C" fn(*mut std::ffi::c_char, usize) -> usize;

/// A loaded FMU binary: its functions, its model description and GUID.
pub struct Fmu {
    pub api: Api,
    pub path: PathBuf,
    /// The `modelDescription.xml` text the binary reports.
    pub xml: String,
    /// The `guid` attribute of [`Fmu::xml`].
    pub guid: String,
    /// Kept loaded for as long as `api` may be called; dropped last.
    library: Library,
}

impl Fmu {
    /// Loads the shared library at `path` and resolves all FMI 2.0 functions.
    pub fn load(path: &Path) -> Result<Fmu, String> {
        // SAFETY: the library is one of our Rust FMUs, whose load-time initializers (only the
        // Rust runtime's) have no preconditions.
        let library = unsafe { Library::new(path) }
            .map_err(|e| format!("cannot load {}: {e}", path.display()))?;
        let api = Api::load(&library)?;
        // SAFETY: the type is the function's signature as fmi2-export's exports.rs defines it.
        let describe =
            unsafe { library.get::<ModelDescriptionXmlFn>(b"schulerModelDescriptionXml\0") }
                .map_err(|e| format!("schulerModelDescriptionXml: {e}"))?;
        // SAFETY: a NULL buffer with capacity 0 only asks for the length.
        let len = unsafe { describe(std::ptr::null_mut(), 0) };
        if len == 0 {
            return Err("schulerModelDescriptionXml returned 0".into());
        }
        let mut buffer = vec![0u8; len + 1];
        // SAFETY: `buffer` holds `len + 1` writable bytes, room for the text and its NUL.
        let written = unsafe { describe(buffer.as_mut_ptr().cast(), buffer.len()) };
        if written != len || buffer[len] != 0 {
            return Err(format!(
                "schulerModelDescriptionXml: length {len}, then {written}"
            ));
        }
        buffer.truncate(len);
        let xml = String::from_utf8(buffer).map_err(|e| format!("model description: {e}"))?;
        let guid = crate::xml::attribute(&xml, "fmiModelDescription", "guid")
            .ok_or("model description has no guid")?;
        Ok(Fmu {
            api,
            path: path.to_owned(),
            xml,
            guid,
            library,
        })
    }

    pub fn library(&self) -> &Library {
        &self.library
    }
}

/// `target/<profile>/lib<identifier>.so`, next to the test binary's `deps/` folder; the newest
/// when cargo left copies in both (a crate built on its own and as a dependency).
pub fn library_path(identifier: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the test binary's path");
    let name = format!(
        "{}{identifier}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    );
    exe.ancestors()
        .skip(1)
        .take(2)
        .flat_map(|dir| [dir.join(&name), dir.join("deps").join(&name)])
        .filter_map(|p| Some((std::fs::metadata(&p).ok()?.modified().ok()?, p)))
        .max()
        .map(|(_, p)| p)
        .unwrap_or_else(|| {
            panic!(
                "{name} not found next to {}; is its crate a dependency of schuler-tests?",
                exe.display()
            )
        })
}

pub fn decay_library_path() -> PathBuf {
    library_path("decay")
}

/// The test FMU `decay`, loaded once per test process.
pub fn decay() -> Arc<Fmu> {
    static DECAY: OnceLock<Arc<Fmu>> = OnceLock::new();
    DECAY
        .get_or_init(|| {
            let path = decay_library_path();
            Arc::new(Fmu::load(&path).unwrap_or_else(|e| panic!("{e}")))
        })
        .clone()
}
