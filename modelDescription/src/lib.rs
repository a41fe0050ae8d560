//! FMI 2.0 `modelDescription.xml` as Rust types (FMI 2.0.4 §2.2), written with serde + quick-xml
//! and read back with [`ModelDescription::from_xml`], so exporter and importer share one schema.
//! It must not know FMU archives, binaries or any model: it is the schema alone.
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
//!         declared_type: None,
//!         attributes: RealAttributes {
//!             unit: Some("rad/s".to_owned()),
//!             display_unit: Some("deg/h".to_owned()),
//!             ..RealAttributes::default()
//!         },
//!         start: None,
//!         derivative: None,
//!         reinit: false,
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
//! let xml = md.to_xml()?;
//! assert!(xml.contains(r#"<Real unit="rad/s" displayUnit="deg/h"/>"#));
//! let back = ModelDescription::from_xml(&xml)?;
//! assert_eq!(back, md);
//! assert_eq!(back.variable("imu.omega").and_then(|v| v.display_unit()), Some("deg/h"));
//! # Ok::<(), Error>(())
//! ```

mod convert;
mod error;
mod fmi3;
mod initial;
mod names;
mod read;
mod structure;
mod units;
mod validate;
mod xml;

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

pub use convert::normalize_unit;
pub use error::Error;
pub use initial::{allowed_initials, default_initial, is_valid_combination};
pub use structure::{declare_dependencies, model_structure};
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

/// `variableNamingConvention` of `<fmiModelDescription>` (FMI 2.0.4 §2.2.9).
///
/// `Default` is `Structured`, not the XSD's `flat`: every FMU of this project declares it, so
/// descriptions built with `..ModelDescription::default()` keep their XML.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum VariableNamingConvention {
    /// Any string is a name (the XSD default when the attribute is absent).
    Flat,
    /// Hierarchical names such as `a.b[2]` and `der(x)`.
    #[default]
    Structured,
}

xml_enum!(VariableNamingConvention, "variableNamingConvention", [
    Flat => "flat",
    Structured => "structured",
]);

/// The root `<fmiModelDescription>` of a Co-Simulation FMU.
///
/// `fmiVersion="2.0"` is fixed and therefore not a field. `<VendorAnnotations>` and
/// `<SourceFiles>` are neither kept nor written.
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
    /// Decides which names [`validate`](Self::validate) accepts.
    pub variable_naming_convention: VariableNamingConvention,
    /// Only meaningful for Model Exchange; read as 0 when absent.
    pub number_of_event_indicators: u32,
    /// `<ModelExchange>`, recorded so an importer can tell the FMU also supports it; the writer
    /// omits it when `None`.
    pub model_exchange: Option<ModelExchange>,
    pub co_simulation: CoSimulation,
    pub unit_definitions: Vec<Unit>,
    /// `<TypeDefinitions>` as read; variables already carry what they inherit from them.
    pub type_definitions: Vec<SimpleType>,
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

/// `<ModelExchange>`: only its presence and identifier; this crate co-simulates.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct ModelExchange {
    /// Prefix of the exported C functions of the Model Exchange interface.
    pub model_identifier: String,
}

/// `<Unit>`: the unit the FMU's get/set values are expressed in.
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    pub name: String,
    /// Its SI exponents, factor and offset; `None` where the unit declares no `<BaseUnit>`
    /// (optional in FMI 2.0 and 3.0), as a unit with a fractional exponent must
    /// (`rad/sqrt(s)`: the exponents are integers).
    pub base_unit: Option<BaseUnit>,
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

impl Unit {
    /// The display unit of this name, for converting values to what a user reads.
    pub fn display_unit(&self, name: &str) -> Option<&DisplayUnit> {
        self.display_units.iter().find(|d| d.name == name)
    }
}

/// `<SimpleType>` of `<TypeDefinitions>`: shared attributes a variable names via `declaredType`.
#[derive(Debug, Clone, PartialEq)]
pub struct SimpleType {
    /// Unique among the type definitions; what `declaredType` refers to.
    pub name: String,
    pub description: Option<String>,
    pub kind: SimpleTypeKind,
}

/// The attributes a Real variable shares with a Real [`SimpleType`] (FMI 2.0.4 §2.2.3,
/// `fmi2RealAttributes`): what a variable inherits from its `declaredType` for each one it
/// does not give itself.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RealAttributes {
    pub quantity: Option<String>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    /// A difference quantity, to which a unit's offset does not apply.
    pub relative_quantity: bool,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
    /// The solver should not bound the error of this (usually unbounded) state.
    pub unbounded: bool,
}

/// The type element of a `<SimpleType>` with the attributes variables inherit.
#[derive(Debug, Clone, PartialEq)]
pub enum SimpleTypeKind {
    Real(RealAttributes),
    Integer {
        quantity: Option<String>,
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean,
    String,
    Enumeration {
        quantity: Option<String>,
        /// At least one in a valid description.
        items: Vec<EnumerationItem>,
    },
}

impl SimpleTypeKind {
    /// The element name (`Real`, `Integer`, `Boolean`, `String`, `Enumeration`).
    pub const fn type_name(&self) -> &'static str {
        match self {
            SimpleTypeKind::Real(_) => "Real",
            SimpleTypeKind::Integer { .. } => "Integer",
            SimpleTypeKind::Boolean => "Boolean",
            SimpleTypeKind::String => "String",
            SimpleTypeKind::Enumeration { .. } => "Enumeration",
        }
    }
}

/// `<Item>` of an Enumeration type: the name of one integer value.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EnumerationItem {
    pub name: String,
    pub value: i32,
    pub description: Option<String>,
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

    /// The unit of a Real variable (see [`VariableKind::unit`]).
    pub fn unit(&self) -> Option<&str> {
        self.kind.unit()
    }

    /// The display unit of a Real variable (see [`VariableKind::display_unit`]).
    pub fn display_unit(&self) -> Option<&str> {
        self.kind.display_unit()
    }
}

/// The FMI 2.0 base type a variable is got and set as (`fmi2GetReal` …); an Enumeration is
/// an Integer (§2.2.7). Exporter and importer both speak of it, so it is defined here once.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    /// `fmi2Real`.
    Real,
    /// `fmi2Integer` (and enumerations).
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String`.
    String,
}

impl VarType {
    /// The type's name as the model description spells it.
    pub const fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

impl fmt::Display for VarType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The type element of a ScalarVariable with its attributes.
///
/// Read descriptions carry the effective values: what the variable inherits from its
/// `declared_type` is filled in, so importers never look at [`SimpleType`]s themselves.
#[derive(Debug, Clone, PartialEq)]
pub enum VariableKind {
    Real {
        /// Name of a Real [`SimpleType`].
        declared_type: Option<String>,
        /// Effective: what the variable gives, else what its `declared_type` does.
        attributes: RealAttributes,
        start: Option<f64>,
        /// 1-based index of the variable this one is the time derivative of.
        derivative: Option<u32>,
        /// The state can be reinitialized at an event (Model Exchange only).
        reinit: bool,
    },
    Integer {
        /// Name of an Integer [`SimpleType`].
        declared_type: Option<String>,
        quantity: Option<String>,
        min: Option<i32>,
        max: Option<i32>,
        start: Option<i32>,
    },
    Boolean {
        /// Name of a Boolean [`SimpleType`].
        declared_type: Option<String>,
        start: Option<bool>,
    },
    String {
        /// Name of a String [`SimpleType`].
        declared_type: Option<String>,
        start: Option<String>,
    },
    /// Exchanged with `fmi2GetInteger`/`fmi2SetInteger`; the values are the items of its type.
    Enumeration {
        /// Name of an Enumeration [`SimpleType`]; required by the XSD.
        declared_type: String,
        quantity: Option<String>,
        min: Option<i32>,
        max: Option<i32>,
        start: Option<i32>,
    },
}

impl VariableKind {
    /// The element name (`Real`, `Integer`, `Boolean`, `String`, `Enumeration`).
    pub const fn type_name(&self) -> &'static str {
        match self {
            VariableKind::Real { .. } => "Real",
            VariableKind::Integer { .. } => "Integer",
            VariableKind::Boolean { .. } => "Boolean",
            VariableKind::String { .. } => "String",
            VariableKind::Enumeration { .. } => "Enumeration",
        }
    }

    /// The type whose `fmi2Get*`/`fmi2Set*` functions access the variable; value references are
    /// unique per such type (an Enumeration is accessed as Integer).
    pub const fn value_type_name(&self) -> &'static str {
        self.var_type().name()
    }

    /// The base type the variable is got and set as.
    pub const fn var_type(&self) -> VarType {
        match self {
            VariableKind::Real { .. } => VarType::Real,
            VariableKind::Integer { .. } | VariableKind::Enumeration { .. } => VarType::Integer,
            VariableKind::Boolean { .. } => VarType::Boolean,
            VariableKind::String { .. } => VarType::String,
        }
    }

    /// Whether a `start` attribute is present.
    pub const fn has_start(&self) -> bool {
        match self {
            VariableKind::Real { start, .. } => start.is_some(),
            VariableKind::Integer { start, .. } | VariableKind::Enumeration { start, .. } => {
                start.is_some()
            }
            VariableKind::Boolean { start, .. } => start.is_some(),
            VariableKind::String { start, .. } => start.is_some(),
        }
    }

    /// The unit of a Real (values are exchanged in it); `None` for other types.
    pub fn unit(&self) -> Option<&str> {
        match self {
            VariableKind::Real { attributes, .. } => attributes.unit.as_deref(),
            _ => None,
        }
    }

    /// The display unit of a Real; `None` for other types.
    pub fn display_unit(&self) -> Option<&str> {
        match self {
            VariableKind::Real { attributes, .. } => attributes.display_unit.as_deref(),
            _ => None,
        }
    }

    /// `min` of a Real, Integer or Enumeration as `f64` (exact for every `i32`).
    pub fn min(&self) -> Option<f64> {
        self.bounds().0
    }

    /// `max` of a Real, Integer or Enumeration as `f64` (exact for every `i32`).
    pub fn max(&self) -> Option<f64> {
        self.bounds().1
    }

    fn bounds(&self) -> (Option<f64>, Option<f64>) {
        match self {
            VariableKind::Real { attributes, .. } => (attributes.min, attributes.max),
            VariableKind::Integer { min, max, .. } | VariableKind::Enumeration { min, max, .. } => {
                (min.map(f64::from), max.map(f64::from))
            }
            _ => (None, None),
        }
    }

    /// `declaredType`, if the variable names a [`SimpleType`].
    pub fn declared_type(&self) -> Option<&str> {
        match self {
            VariableKind::Real { declared_type, .. }
            | VariableKind::Integer { declared_type, .. }
            | VariableKind::Boolean { declared_type, .. }
            | VariableKind::String { declared_type, .. } => declared_type.as_deref(),
            VariableKind::Enumeration { declared_type, .. } => Some(declared_type),
        }
    }
}

/// `<ModelStructure>`; a Co-Simulation FMU without exposed states has no `<Derivatives>`.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct ModelStructure {
    pub outputs: Vec<Unknown>,
    /// The state derivatives some exporters list even for Co-Simulation; written when non-empty.
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
}

/// `<Unknown>` of `<Outputs>`, `<Derivatives>` or `<InitialUnknowns>`; `dependenciesKind` is
/// not kept (nothing here uses it).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unknown {
    /// 1-based index into `model_variables`.
    pub index: u32,
    /// `None`: depends on all knowns; `Some(vec![])`: depends on none.
    pub dependencies: Option<Vec<u32>>,
}

impl ModelDescription {
    /// Parse a `modelDescription.xml` from any FMI 2.0 exporter.
    ///
    /// Unknown elements and attributes are ignored; `declaredType` is resolved so every variable
    /// carries its effective quantity, unit, display unit, min, max and nominal. A description
    /// without `<CoSimulation>` is refused with [`Error::NotCoSimulation`], since nothing here
    /// can run a Model Exchange FMU. Does not run [`validate`](Self::validate).
    pub fn from_xml(xml: &str) -> Result<ModelDescription, Error> {
        read::from_xml(xml)
    }

    /// The variable of this name.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables.iter().find(|v| v.name == name)
    }

    /// Every `causality="output"` variable, in document order.
    pub fn outputs(&self) -> impl Iterator<Item = &ScalarVariable> {
        self.model_variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
    }

    /// The `<Unit>` definition of this unit name, for its SI exponents and display units.
    pub fn unit(&self, name: &str) -> Option<&Unit> {
        self.unit_definitions.iter().find(|u| u.name == name)
    }

    /// The `<SimpleType>` of this name.
    pub fn simple_type(&self, name: &str) -> Option<&SimpleType> {
        self.type_definitions.iter().find(|t| t.name == name)
    }

    /// Serialize to a complete XML document (`<?xml version="1.0" encoding="UTF-8"?>` +
    /// `<fmiModelDescription ...>`), elements in the order the FMI 2.0 XSD requires.
    ///
    /// Empty optional sections are omitted. Fails on non-finite reals and on characters XML 1.0
    /// cannot carry; it does not run [`validate`](Self::validate).
    pub fn to_xml(&self) -> Result<String, Error> {
        xml::to_xml(self)
    }

    /// Serialize as an FMI 3.0 `modelDescription.xml` (see the mapping in [`fmi3`](crate)):
    /// `guid` becomes the `instantiationToken`, Reals `<Float64>`, Integers `<Int32>`, and
    /// ModelStructure lists value references. Like [`to_xml`](Self::to_xml) it does not
    /// validate; FMI 3.0 wants one variable of causality `independent`, which the caller adds.
    pub fn to_xml_fmi3(&self) -> Result<String, Error> {
        fmi3::to_xml(self)
    }

    /// Parse an FMI 3.0 `modelDescription.xml` of a Co-Simulation FMU (scalar Float64, Int32,
    /// Boolean and String variables; any other type, or an array, is refused by name, as an
    /// importer would call the wrong functions for it) into the same types; ModelStructure
    /// value references become 1-based indices.
    pub fn from_xml_fmi3(xml: &str) -> Result<ModelDescription, Error> {
        fmi3::from_xml(xml)
    }

    /// The `fmiVersion` of a model description (`2.0`, `3.0`, ...), to choose the reader.
    pub fn fmi_version(xml: &str) -> Result<String, Error> {
        fmi3::fmi_version(xml)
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
