//! The FMI 3.0 Co-Simulation export layer of Schuler, beside `fmi2-export` and over the same
//! [`Model`] implementations: an FMU crate that calls `fmi2_export::export_fmu!` calls
//! [`export_fmu3!`] too, and its one shared library then exports both `fmi2*` and `fmi3*`
//! functions, packaged as an FMI 2.0 FMU (`binaries/linux64/`) and an FMI 3.0 FMU
//! (`binaries/x86_64-linux/`). It must not know what FMI 2.0 does differently
//! (`fmi2-export`), nor any model's physics.
//!
//! Shared with FMI 2.0, from `fmi-export`: the model trait, the variable table, the
//! [`fmi_export::Instance`] with its state machine, argument and value checks and messages
//! (named with the FMI 3.0 functions, [`NAMES`]), the component behind the C pointer, FMU
//! state snapshots and their serialized form. Here: the C entry points of FMI 3.0 ([`abi`])
//! and the FMI 3.0 model description.
//!
//! The FMI 3.0 states map onto the shared ones: Instantiated, Initialization Mode, Step Mode
//! (FMI 2.0's stepComplete), Terminated, Error and Fatal. There is no Event Mode
//! (`hasEventMode="false"`), so Exit Initialization Mode enters Step Mode. A discarded step
//! (the model could not take it) returns `fmi3Discard` with `terminateSimulation = true`:
//! after it only getters, FMU state, `fmi3Terminate`, `fmi3Reset` and `fmi3FreeInstance` are
//! accepted, as FMI 2.0's stepFailed.
//!
//! FMI 3.0 wants one variable of causality `independent`: `time`, value reference
//! [`time_vr`] (one past the table), readable with `fmi3GetFloat64` wherever outputs are.

pub mod abi;
mod exports;

use fmi_export::{Model, Names};
use model_description as md;

/// The FMI 3.0 functions' names, for the messages of an [`fmi_export::Instance`].
pub const NAMES: &Names = &Names {
    set_debug_logging: "fmi3SetDebugLogging",
    setup_experiment: "fmi3EnterInitializationMode",
    enter_initialization_mode: "fmi3EnterInitializationMode",
    exit_initialization_mode: "fmi3ExitInitializationMode",
    terminate: "fmi3Terminate",
    reset: "fmi3Reset",
    get_real: "fmi3GetFloat64",
    get_integer: "fmi3GetInt32",
    get_boolean: "fmi3GetBoolean",
    get_string: "fmi3GetString",
    set_real: "fmi3SetFloat64",
    set_integer: "fmi3SetInt32",
    set_boolean: "fmi3SetBoolean",
    set_string: "fmi3SetString",
    do_step: "fmi3DoStep",
    get_fmu_state: "fmi3GetFMUState",
    set_fmu_state: "fmi3SetFMUState",
};

/// The value reference of the independent variable `time`: one past the variable table.
pub const fn time_vr<M: Model>() -> u32 {
    M::VARIABLES.len() as u32
}

/// The FMI 3.0 model description of `M`: FMI 2.0's, from the same table, with `time` added.
pub fn model_description<M: Model>() -> Result<md::ModelDescription, String> {
    let mut d = fmi_export::model_description::<M>(&format!(
        "Schuler fmi3-export {}",
        env!("CARGO_PKG_VERSION")
    ))?;
    d.model_variables.push(md::ScalarVariable {
        name: "time".to_owned(),
        value_reference: time_vr::<M>(),
        description: Some("Simulation time".to_owned()),
        causality: md::Causality::Independent,
        variability: md::Variability::Continuous,
        initial: None,
        kind: md::VariableKind::Real {
            declared_type: None,
            attributes: md::RealAttributes::default(),
            start: None,
            derivative: None,
            reinit: false,
        },
    });
    Ok(d)
}

/// The text of the FMI 3.0 `modelDescription.xml`.
pub fn model_description_xml<M: Model>() -> Result<String, String> {
    model_description::<M>()?
        .to_xml_fmi3()
        .map_err(|e| e.to_string())
}

/// Exports every FMI 3.0 function for `$model` from the cdylib this is expanded in.
#[macro_export]
macro_rules! export_fmu3 {
    ($model:ty) => {
        $crate::__export_fmi3_functions!($model);
    };
}
