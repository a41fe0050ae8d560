//! A model's FMI 2.0 model description, built from the same table the get/set code uses (the
//! FMI 3.0 one adds `time` to it, in `fmi3-export`), and its GUID, a hash of everything in that
//! table, so that a stale XML cannot instantiate a new binary. It must not know XML (that is
//! `model_description`'s) nor any C interface.

use model_description as md;

use crate::instance::LOG_CATEGORIES;
use crate::model::Model;
use crate::var::{Kind, Var};

/// FNV-1a over 128 bits.
struct Fnv128(u128);

impl Fnv128 {
    fn new() -> Fnv128 {
        Fnv128(0x6c62_272e_07bb_0142_62b8_2175_6295_c58d)
    }
    fn bytes(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u128::from(b);
            self.0 = self
                .0
                .wrapping_mul(0x0000_0000_0100_0000_0000_0000_0000_013b);
        }
        // Field separator so that ("ab","c") and ("a","bc") differ.
        self.0 = self
            .0
            .wrapping_mul(0x0000_0000_0100_0000_0000_0000_0000_013b)
            ^ 0xff;
    }
    fn str(&mut self, s: &str) {
        self.bytes(s.as_bytes());
    }
}

pub fn guid_hash<M: Model>() -> u128 {
    let mut h = Fnv128::new();
    h.str(M::MODEL_IDENTIFIER);
    h.str(M::VERSION);
    for v in M::VARIABLES {
        h.str(&format!("{v:?}"));
    }
    h.0
}

/// The GUID in the usual `{8-4-4-4-12}` form.
pub fn guid<M: Model>() -> String {
    let x = guid_hash::<M>();
    let s = format!("{x:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &s[0..8],
        &s[8..12],
        &s[12..16],
        &s[16..20],
        &s[20..32]
    )
}

fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

fn scalar_variable(vr: usize, v: &Var) -> md::ScalarVariable {
    let kind = match v.kind {
        Kind::Real {
            start,
            min,
            max,
            unit,
            display_unit,
        } => md::VariableKind::Real {
            declared_type: None,
            attributes: md::RealAttributes {
                unit: unit.map(str::to_owned),
                display_unit: display_unit.map(str::to_owned),
                min: finite(min),
                max: finite(max),
                ..md::RealAttributes::default()
            },
            derivative: None,
            reinit: false,
            start,
        },
        Kind::Integer { start, min, max } => md::VariableKind::Integer {
            declared_type: None,
            quantity: None,
            min: (min != i32::MIN).then_some(min),
            max: (max != i32::MAX).then_some(max),
            start,
        },
        Kind::Boolean { start } => md::VariableKind::Boolean {
            declared_type: None,
            start,
        },
        Kind::String { start } => md::VariableKind::String {
            declared_type: None,
            start: start.map(str::to_owned),
        },
    };
    md::ScalarVariable {
        name: v.name.to_owned(),
        value_reference: vr as u32,
        description: (!v.description.is_empty()).then(|| v.description.to_owned()),
        causality: v.causality,
        variability: v.variability,
        initial: v.initial,
        kind,
    }
}

/// The model description of `M`, `generationTool` being the exporting crate with its version.
pub fn model_description<M: Model>(generation_tool: &str) -> Result<md::ModelDescription, String> {
    let model_variables: Vec<_> = M::VARIABLES
        .iter()
        .enumerate()
        .map(|(i, v)| scalar_variable(i, v))
        .collect();
    let unit_definitions = md::unit_definitions(&model_variables).map_err(|e| e.to_string())?;
    let mut model_structure = md::model_structure(&model_variables);
    md::declare_dependencies(
        &mut model_structure,
        &model_variables,
        M::DIRECT_FEEDTHROUGH,
    );
    let e = M::DEFAULT_EXPERIMENT;
    let description = md::ModelDescription {
        model_name: M::MODEL_NAME.to_owned(),
        guid: guid::<M>(),
        description: Some(M::DESCRIPTION.to_owned()),
        author: Some("The Schuler developers".to_owned()),
        version: Some(M::VERSION.to_owned()),
        generation_tool: Some(generation_tool.to_owned()),
        generation_date_and_time: None,
        variable_naming_convention: md::VariableNamingConvention::Structured,
        number_of_event_indicators: 0,
        model_exchange: None,
        type_definitions: Vec::new(),
        co_simulation: md::CoSimulation {
            model_identifier: M::MODEL_IDENTIFIER.to_owned(),
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: false,
            max_output_derivative_order: 0,
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: false,
        },
        unit_definitions,
        log_categories: LOG_CATEGORIES
            .iter()
            .map(|(name, d)| md::Category {
                name: (*name).to_owned(),
                description: Some((*d).to_owned()),
            })
            .collect(),
        default_experiment: Some(md::DefaultExperiment {
            start_time: Some(e.start_time),
            stop_time: Some(e.stop_time),
            tolerance: None,
            step_size: Some(e.step_size),
        }),
        model_variables,
        model_structure,
    };
    description.validate().map_err(|problems| {
        format!(
            "{}: inconsistent variable table: {}",
            M::MODEL_IDENTIFIER,
            problems.join("; ")
        )
    })?;
    Ok(description)
}
