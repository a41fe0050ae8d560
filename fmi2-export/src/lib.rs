//! The FMI 2.0 Co-Simulation export layer of Schuler: the C entry points of FMI 2.0
//! ([`abi`]), expanded in an FMU crate by [`export_fmu!`], and the FMI 2.0 model description.
//! Everything the two FMI versions share (the model trait, the variable table, the instance
//! and its state machine, FMU states, the model description built from the table) is
//! `fmi-export`'s. It must not know any model's physics, nor how FMUs are packed, imported or
//! flown: those are the FMU crates', `cosim`'s and the app's.
//!
//! An FMU crate implements [`fmi_export::Model`] and calls [`export_fmu!`] once.

pub mod abi;
mod exports;
mod resource;

use fmi_export::{Model, Names};

pub use resource::resource_path;

/// The FMI 2.0 functions' names, for the messages of an [`fmi_export::Instance`].
pub const NAMES: &Names = &Names {
    set_debug_logging: "fmi2SetDebugLogging",
    setup_experiment: "fmi2SetupExperiment",
    enter_initialization_mode: "fmi2EnterInitializationMode",
    exit_initialization_mode: "fmi2ExitInitializationMode",
    terminate: "fmi2Terminate",
    reset: "fmi2Reset",
    get_real: "fmi2GetReal",
    get_integer: "fmi2GetInteger",
    get_boolean: "fmi2GetBoolean",
    get_string: "fmi2GetString",
    set_real: "fmi2SetReal",
    set_integer: "fmi2SetInteger",
    set_boolean: "fmi2SetBoolean",
    set_string: "fmi2SetString",
    do_step: "fmi2DoStep",
    get_fmu_state: "fmi2GetFMUstate",
    set_fmu_state: "fmi2SetFMUstate",
};

/// The FMI 2.0 model description of `M`, from its variable table.
pub fn model_description<M: Model>() -> Result<model_description::ModelDescription, String> {
    fmi_export::model_description::<M>(&format!(
        "Schuler fmi2-export {}",
        env!("CARGO_PKG_VERSION")
    ))
}

/// The XML text of `modelDescription.xml`.
pub fn model_description_xml<M: Model>() -> Result<String, String> {
    model_description::<M>()?
        .to_xml()
        .map_err(|e| e.to_string())
}

/// The text of `documentation/index.html`, from the FMI 2.0 model description.
pub fn documentation_html<M: Model>() -> Result<String, String> {
    Ok(fmi_export::documentation_html::<M>(
        &model_description::<M>()?,
    ))
}

/// Exports every FMI 2.0 function for `$model` from the cdylib this is expanded in.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        $crate::__export_fmu_functions!($model);
    };
}
