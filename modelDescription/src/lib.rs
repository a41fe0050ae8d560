//! FMI 2.0 `modelDescription.xml` as Rust types (FMI 2.0.4 §2.2), written with serde + quick-xml.
//!
//! The export layer builds a [`ModelDescription`] from each FMU's variable table, so the XML and
//! the get/set code can never disagree. [`model_structure`] and [`unit_definitions`] derive the
//! parts of the description that follow from the variables; [`ModelDescription::validate`]
//! checks the static consistency rules before anything is written.
//!
//! ```
//! use model_description::*;
//!
//! let model_variables = vec![ScalarVariable {
//!     name: "imu.omega".to_owned(),
//!     value_reference: 0,
//!     description: Some("body rate".to_owned()),
//!     causality: Causality::Output,
//!     variability: Variability::Continuous,
//!     initial: None,
//!     kind: VariableKind::Real {
//!         unit: Some("rad/s".to_owned()),
//!         display_unit: Some("deg/h".to_owned()),
//!         min: None,
//!         max: None,
//!         nominal: None,
//!         start: None,
//!     },
//! }];
//! let md = ModelDescription {
//!     model_name: "Imu".to_owned(),
//!     guid: "{00000000-0000-0000-0000-000000000001}".to_owned(),
//!     co_simulation: CoSimulation {
//!         model_identifier: "imu".to_owned(),
//!         ..CoSimulation::default()
//!     },
//!     unit_definitions: unit_definitions(&model_variables)?,
//!     model_structure: model_structure(&model_variables),
//!     model_variables,
//!     ..ModelDescription::default()
//! };
//! md.validate().expect("consistent");
//! assert!(md.to_xml()?.contains(r#"<Real unit="rad/s" displayUnit="deg/h"/>"#));
//! # Ok::<(), Error>(())
//! ```

mod error;
mod initial;
mod names;
mod structure;
mod units;
mod validate;
mod xml;

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

pub use error::Error;
pub use initial::{allowed_initials, default_initial, is_valid_combination};
pub use structure::model_structure;
pub use units::{builtin_unit, unit_definitions};

/// `causality` of a ScalarVariable (FMI 2.0.4 §2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// `variability` of a ScalarVariable (FMI 2.0.4 §2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// `initial` of a ScalarVariable (FMI 2.0.4 §2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// Attribute spelling and parsing shared by the three enums.
macro_rules! xml_enum {
    ($ty:ident, $what:literal, [$($variant:ident => $text:literal),+ $(,)?]) => {
        impl $ty {
            /// Every variant, in the order of the FMI 2.0 tables.
            pub const ALL: &'static [$ty] = &[$($ty::$variant),+];

            /// The attribute value as written in `modelDescription.xml`.
            pub const fn as_str(self) -> &'static str {
                match self {
                    $($ty::$variant => $text),+
                }
            }
        }

        impl fmt::Display for $ty {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.as_str())
            }
        }

        impl FromStr for $ty {
            type Err = Error;

            fn from_str(s: &str) -> Result<Self, Error> {
                match s {
                    $($text => Ok($ty::$variant),)+
                    _ => Err(Error::UnknownAttributeValue { attribute: $what, value: s.to_owned() }),
                }
            }
        }
    };
}

xml_enum!(Causality, "causality", [
    Parameter => "parameter",
    CalculatedParameter => "calculatedParameter",
    Input => "input",
    Output => "output",
    Local => "local",
    Independent => "independent",
]);

xml_enum!(Variability, "variability", [
    Constant => "constant",
    Fixed => "fixed",
    Tunable => "tunable",
    Discrete => "discrete",
    Continuous => "continuous",
]);

xml_enum!(Initial, "initial", [
    Exact => "exact",
    Approx => "approx",
    Calculated => "calculated",
]);

/// The root `<fmiModelDescription>` of a Co-Simulation FMU.
///
/// `fmiVersion="2.0"`, `variableNamingConvention="structured"` and
/// `numberOfEventIndicators="0"` are fixed and therefore not fields.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelDescription {
    pub model_name: String,
    pub guid: String,
    pub description: Option<String>,
    pub author: Option<String>,
    pub version: Option<String>,
    pub generation_tool: Option<String>,
    /// `xs:dateTime`, e.g. `2024-05-01T12:00:00Z`.
    pub generation_date_and_time: Option<String>,
    pub co_simulation: CoSimulation,
    pub unit_definitions: Vec<Unit>,
    pub log_categories: Vec<Category>,
    pub default_experiment: Option<DefaultExperiment>,
    pub model_variables: Vec<ScalarVariable>,
    pub model_structure: ModelStructure,
}

/// `<CoSimulation>` capability flags; `Default` is the XSD default (all false / 0).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct CoSimulation {
    /// Prefix of the exported C functions and name of the shared library, so a C identifier.
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    /// Spelled as in the standard (`canRunAsynchronuously`).
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

/// `<Unit>`: the unit the FMU's get/set values are expressed in.
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    pub name: String,
    pub base_unit: BaseUnit,
    pub display_units: Vec<DisplayUnit>,
}

/// SI exponents of a unit: `base_value = factor * unit_value + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
    pub factor: f64,
    pub offset: f64,
}

impl BaseUnit {
    /// Dimensionless with factor 1 and offset 0; the starting point for `..BaseUnit::ONE`.
    pub const ONE: BaseUnit = BaseUnit {
        kg: 0,
        m: 0,
        s: 0,
        a: 0,
        k: 0,
        mol: 0,
        cd: 0,
        rad: 0,
        factor: 1.0,
        offset: 0.0,
    };
}

impl Default for BaseUnit {
    fn default() -> Self {
        BaseUnit::ONE
    }
}

/// `<DisplayUnit>`: `display_value = factor * value + offset`.
#[derive(Debug, Clone, PartialEq)]
pub struct DisplayUnit {
    pub name: String,
    pub factor: f64,
    pub offset: f64,
}

/// `<Category>` of `<LogCategories>`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Category {
    pub name: String,
    pub description: Option<String>,
}

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// `<ScalarVariable>`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub description: Option<String>,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` omits the attribute, so the table default applies (see [`default_initial`]).
    pub initial: Option<Initial>,
    pub kind: VariableKind,
}

impl ScalarVariable {
    /// `initial` as an importer will see it: the explicit value, else the table default.
    pub fn effective_initial(&self) -> Option<Initial> {
        self.initial
            .or_else(|| default_initial(self.causality, self.variability))
    }
}

/// The type element of a ScalarVariable with its attributes.
#[derive(Debug, Clone, PartialEq)]
pub enum VariableKind {
    Real {
        unit: Option<String>,
        display_unit: Option<String>,
        min: Option<f64>,
        max: Option<f64>,
        nominal: Option<f64>,
        start: Option<f64>,
    },
    Integer {
        min: Option<i32>,
        max: Option<i32>,
        start: Option<i32>,
    },
    Boolean {
        start: Option<bool>,
    },
    String {
        start: Option<String>,
    },
}

impl VariableKind {
    /// The element name (`Real`, `Integer`, `Boolean`, `String`); value references are per type.
    pub const fn type_name(&self) -> &'static str {
        match self {
            VariableKind::Real { .. } => "Real",
            VariableKind::Integer { .. } => "Integer",
            VariableKind::Boolean { .. } => "Boolean",
            VariableKind::String { .. } => "String",
        }
    }

    /// Whether a `start` attribute is present.
    pub const fn has_start(&self) -> bool {
        match self {
            VariableKind::Real { start, .. } => start.is_some(),
            VariableKind::Integer { start, .. } => start.is_some(),
            VariableKind::Boolean { start } => start.is_some(),
            VariableKind::String { start } => start.is_some(),
        }
    }
}

/// `<ModelStructure>`; a Co-Simulation FMU without exposed states has no `<Derivatives>`.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct ModelStructure {
    pub outputs: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
}

/// `<Unknown>` of `<Outputs>` or `<InitialUnknowns>`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unknown {
    /// 1-based index into `model_variables`.
    pub index: u32,
    /// `None`: depends on all knowns; `Some(vec![])`: depends on none.
    pub dependencies: Option<Vec<u32>>,
}

impl ModelDescription {
    /// Serialize to a complete XML document (`<?xml version="1.0" encoding="UTF-8"?>` +
    /// `<fmiModelDescription ...>`), elements in the order the FMI 2.0 XSD requires.
    ///
    /// Empty optional sections are omitted. Fails on non-finite reals and on characters XML 1.0
    /// cannot carry; it does not run [`validate`](Self::validate).
    pub fn to_xml(&self) -> Result<String, Error> {
        xml::to_xml(self)
    }

    /// All FMI 2.0 consistency rules we can check statically; returns every problem found,
    /// each naming the variable (or section) it concerns.
    pub fn validate(&self) -> Result<(), Vec<String>> {
        let problems = validate::problems(self);
        if problems.is_empty() {
            Ok(())
        } else {
            Err(problems)
        }
    }
}
