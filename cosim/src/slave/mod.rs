//! Every FMI call the engine makes, and nothing else: an FMU's binary instantiated as a
//! co-simulation slave of FMI 2.0 (through the `fmi` crate) or of FMI 3.0 ([`fmi3`], over the C
//! declarations of `fmi-sys`), and the calls the master makes on it.
//!
//! A [`Slave`] is an enum, not a trait object: a system may mix the versions, and the step
//! loop then pays one well-predicted match per call and calls each version's function directly.
//! A call that fails comes back as its [`CallStatus`]; the caller names the [`Call`] as the
//! slave's version spells it.

mod fmi3;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _, InstanceCS};
use fmi::fmi2::{Fmi2Error, Fmi2Res};
use fmi::traits::{FmiImport, FmiInstance};
use model_description::ModelDescription;
use std::ffi::CString;
use std::fmt;

use crate::error::{ArchiveError, CallStatus, Status};

/// The FMI version of an FMU, from its model description's `fmiVersion`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum FmiVersion {
    /// FMI 2.0.
    #[default]
    V2,
    /// FMI 3.0.
    V3,
}

impl fmt::Display for FmiVersion {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(match self {
            FmiVersion::V2 => "2.0",
            FmiVersion::V3 => "3.0",
        })
    }
}

impl std::str::FromStr for FmiVersion {
    type Err = String;
    fn from_str(s: &str) -> Result<FmiVersion, String> {
        match s {
            "2" | "2.0" => Ok(FmiVersion::V2),
            "3" | "3.0" => Ok(FmiVersion::V3),
            _ => Err(format!("unknown FMI version \"{s}\" (valid: 2, 3)")),
        }
    }
}

/// The calls the engine makes, named per version in messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Call {
    EnterInitialization,
    ExitInitialization,
    DoStep,
    Terminate,
    GetReal,
    SetReal,
    GetInteger,
    SetInteger,
    GetBoolean,
    SetBoolean,
    GetString,
    SetString,
}

impl Call {
    /// The FMI function (FMI 2.0: `fmi2SetupExperiment` and `fmi2EnterInitializationMode`,
    /// which the `fmi` crate calls together).
    pub(crate) const fn name(self, v: FmiVersion) -> &'static str {
        match v {
            FmiVersion::V2 => match self {
                Call::EnterInitialization => "fmi2SetupExperiment/fmi2EnterInitializationMode",
                Call::ExitInitialization => "fmi2ExitInitializationMode",
                Call::DoStep => "fmi2DoStep",
                Call::Terminate => "fmi2Terminate",
                Call::GetReal => "fmi2GetReal",
                Call::SetReal => "fmi2SetReal",
                Call::GetInteger => "fmi2GetInteger",
                Call::SetInteger => "fmi2SetInteger",
                Call::GetBoolean => "fmi2GetBoolean",
                Call::SetBoolean => "fmi2SetBoolean",
                Call::GetString => "fmi2GetString",
                Call::SetString => "fmi2SetString",
            },
            FmiVersion::V3 => match self {
                Call::EnterInitialization => "fmi3EnterInitializationMode",
                Call::ExitInitialization => "fmi3ExitInitializationMode",
                Call::DoStep => "fmi3DoStep",
                Call::Terminate => "fmi3Terminate",
                Call::GetReal => "fmi3GetFloat64",
                Call::SetReal => "fmi3SetFloat64",
                Call::GetInteger => "fmi3GetInt32",
                Call::SetInteger => "fmi3SetInt32",
                Call::GetBoolean => "fmi3GetBoolean",
                Call::SetBoolean => "fmi3SetBoolean",
                Call::GetString => "fmi3GetString",
                Call::SetString => "fmi3SetString",
            },
        }
    }
}

/// An unpacked FMU's binary, ready to instantiate.
// One per FMU of a system: its size does not matter.
#[allow(clippy::large_enum_variant)]
pub(crate) enum Import {
    V2(Fmi2Import),
    V3(fmi3::Import),
}

impl Import {
    /// The importer of an FMU unpacked into `dir` (which it keeps, and removes on drop).
    pub(crate) fn new(
        version: FmiVersion,
        dir: tempfile::TempDir,
        xml: &str,
        description: &ModelDescription,
        binary: &str,
    ) -> Result<Import, ArchiveError> {
        match version {
            // The `fmi` crate keeps its own reading of the XML for the calls it makes
            // (instantiation needs the GUID); everything Schuler reads comes from `description`.
            FmiVersion::V2 => <Fmi2Import as FmiImport>::new(dir, xml)
                .map(Import::V2)
                .map_err(|e| ArchiveError::Load(e.to_string())),
            FmiVersion::V3 => fmi3::Import::new(dir, description, binary).map(Import::V3),
        }
    }

    /// A new instance, in the Instantiated state; the error is the importer's message.
    pub(crate) fn instantiate(&self, name: &str, logging: bool) -> Result<Slave, String> {
        match self {
            Import::V2(i) => i
                .instantiate_cs(name, false, logging)
                .map(Slave::V2)
                .map_err(|e| e.to_string()),
            Import::V3(i) => i.instantiate(name, logging).map(Slave::V3),
        }
    }
}

/// One instance of an FMU, freed on drop.
// The `fmi` crate's FMI 2.0 instance holds its whole function table (1.5 kB): a few per run,
// in one vector, where a box would add a load to every FMI 2.0 call of the step loop.
#[allow(clippy::large_enum_variant)]
pub(crate) enum Slave {
    V2(InstanceCS),
    V3(fmi3::Instance),
}

fn v2(r: std::result::Result<Fmi2Res, Fmi2Error>) -> Status {
    match r {
        Ok(Fmi2Res::OK | Fmi2Res::Warning) => Ok(()),
        Ok(Fmi2Res::Pending) => Err(CallStatus::Pending),
        Err(Fmi2Error::Discard) => Err(CallStatus::Discard),
        Err(Fmi2Error::Fatal) => Err(CallStatus::Fatal),
        Err(_) => Err(CallStatus::Error),
    }
}

impl Slave {
    /// Which version's calls it makes.
    pub(crate) fn version(&self) -> FmiVersion {
        match self {
            Slave::V2(_) => FmiVersion::V2,
            Slave::V3(_) => FmiVersion::V3,
        }
    }

    /// Into initialization mode for an experiment from `start` (to `stop`), no tolerance.
    pub(crate) fn enter_initialization(&mut self, start: f64, stop: Option<f64>) -> Status {
        match self {
            Slave::V2(i) => v2(FmiInstance::enter_initialization_mode(i, None, start, stop)),
            Slave::V3(i) => i.enter_initialization(start, stop),
        }
    }

    /// Out of initialization mode, into stepping (FMI 3.0: Step Mode, as no event mode is
    /// asked for).
    pub(crate) fn exit_initialization(&mut self) -> Status {
        match self {
            Slave::V2(i) => v2(FmiInstance::exit_initialization_mode(i)),
            Slave::V3(i) => i.exit_initialization(),
        }
    }

    /// One communication step from `t` over `h`; the master never rolls back.
    #[inline]
    pub(crate) fn do_step(&mut self, t: f64, h: f64) -> Status {
        match self {
            Slave::V2(i) => v2(i.do_step(t, h, true)),
            Slave::V3(i) => i.do_step(t, h),
        }
    }

    pub(crate) fn terminate(&mut self) -> Status {
        match self {
            Slave::V2(i) => v2(FmiInstance::terminate(i)),
            Slave::V3(i) => i.terminate(),
        }
    }

    #[inline]
    pub(crate) fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        match self {
            Slave::V2(i) => v2(i.get_real(vrs, out)),
            Slave::V3(i) => i.get_float64(vrs, out),
        }
    }

    #[inline]
    pub(crate) fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        match self {
            Slave::V2(i) => v2(i.set_real(vrs, values)),
            Slave::V3(i) => i.set_float64(vrs, values),
        }
    }

    #[inline]
    pub(crate) fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        match self {
            Slave::V2(i) => v2(i.get_integer(vrs, out)),
            Slave::V3(i) => i.get_int32(vrs, out),
        }
    }

    #[inline]
    pub(crate) fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        match self {
            Slave::V2(i) => v2(i.set_integer(vrs, values)),
            Slave::V3(i) => i.set_int32(vrs, values),
        }
    }

    /// Booleans as FMI 2.0's `fmi2Boolean` (0 or 1), whatever the version carries.
    #[inline]
    pub(crate) fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        match self {
            Slave::V2(i) => v2(i.get_boolean(vrs, out)),
            Slave::V3(i) => i.get_boolean(vrs, out),
        }
    }

    #[inline]
    pub(crate) fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        match self {
            Slave::V2(i) => v2(i.set_boolean(vrs, values)),
            Slave::V3(i) => i.set_boolean(vrs, values),
        }
    }

    /// One String, copied out (lossily, should it not be UTF-8).
    pub(crate) fn get_string(&mut self, vr: u32) -> std::result::Result<String, CallStatus> {
        match self {
            Slave::V2(i) => {
                let mut s = [CString::default()];
                v2(i.get_string(&[vr], &mut s).map(|()| Fmi2Res::OK))?;
                Ok(s[0].to_string_lossy().into_owned())
            }
            Slave::V3(i) => i.get_string(vr),
        }
    }

    pub(crate) fn set_string(&mut self, vr: u32, value: &CString) -> Status {
        match self {
            Slave::V2(i) => v2(i
                .set_string(&[vr], std::slice::from_ref(value))
                .map(|()| Fmi2Res::OK)),
            Slave::V3(i) => i.set_string(vr, value),
        }
    }
}
