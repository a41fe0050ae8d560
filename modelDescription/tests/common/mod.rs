//! A small Co-Simulation model touching every variable type and ModelStructure case.

#![allow(dead_code)]

use model_description::*;

/// A description read from `xml`, which must be readable.
pub fn read(xml: &str) -> ModelDescription {
    ModelDescription::from_xml(xml).unwrap_or_else(|e| panic!("{e}"))
}

pub fn real(
    name: &str,
    vr: u32,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
    unit: Option<&str>,
    start: Option<f64>,
) -> ScalarVariable {
    ScalarVariable {
        name: name.to_owned(),
        value_reference: vr,
        description: None,
        causality,
        variability,
        initial,
        kind: VariableKind::Real {
            declared_type: None,
            attributes: RealAttributes {
                quantity: None,
                unit: unit.map(str::to_owned),
                display_unit: None,
                relative_quantity: false,
                min: None,
                max: None,
                nominal: None,
                unbounded: false,
            },
            start,
            derivative: None,
            reinit: false,
        },
    }
}

pub fn variables() -> Vec<ScalarVariable> {
    use Causality::*;
    use Variability::*;
    let mut omega = real(
        "imu.omega[3]",
        1,
        Input,
        Continuous,
        None,
        Some("rad/s"),
        Some(0.0),
    );
    if let VariableKind::Real {
        attributes: RealAttributes { display_unit, .. },
        ..
    } = &mut omega.kind
    {
        *display_unit = Some("deg/h".to_owned());
    }
    let mut g = real(
        "g",
        0,
        Parameter,
        Fixed,
        Some(Initial::Exact),
        Some("m/s2"),
        Some(9.80665),
    );
    g.description = Some("gravity <&\"> 'magnitude'".to_owned());
    vec![
        g,
        omega,
        real("pos.x", 2, Output, Continuous, None, Some("m"), None),
        real(
            "vel",
            3,
            Output,
            Continuous,
            Some(Initial::Exact),
            Some("m/s"),
            Some(0.0),
        ),
        real(
            "bias",
            4,
            CalculatedParameter,
            Fixed,
            None,
            Some("rad/s"),
            None,
        ),
        ScalarVariable {
            name: "seed".to_owned(),
            value_reference: 0,
            description: None,
            causality: Parameter,
            variability: Fixed,
            initial: None,
            kind: VariableKind::Integer {
                declared_type: None,
                quantity: None,
                min: Some(0),
                max: None,
                start: Some(42),
            },
        },
        ScalarVariable {
            name: "enabled".to_owned(),
            value_reference: 0,
            description: None,
            causality: Parameter,
            variability: Tunable,
            initial: None,
            kind: VariableKind::Boolean {
                declared_type: None,
                start: Some(true),
            },
        },
        ScalarVariable {
            name: "label".to_owned(),
            value_reference: 0,
            description: Some("free text".to_owned()),
            causality: Parameter,
            variability: Fixed,
            initial: None,
            kind: VariableKind::String {
                declared_type: None,
                start: Some("imu & <gps>".to_owned()),
            },
        },
        ScalarVariable {
            name: "count".to_owned(),
            value_reference: 1,
            description: None,
            causality: Output,
            variability: Discrete,
            initial: Some(Initial::Approx),
            kind: VariableKind::Integer {
                declared_type: None,
                quantity: None,
                min: None,
                max: None,
                start: Some(0),
            },
        },
        real("att.roll", 5, Local, Continuous, None, Some("rad"), None),
        real("time", 6, Independent, Continuous, None, Some("s"), None),
    ]
}

pub fn model() -> ModelDescription {
    let model_variables = variables();
    ModelDescription {
        model_name: "Truth".to_owned(),
        guid: "{8c4e810f-3df3-4a00-8276-176fa3c9f000}".to_owned(),
        description: Some("Truth trajectory".to_owned()),
        author: None,
        version: Some("0.1.0".to_owned()),
        generation_tool: Some("schuler".to_owned()),
        generation_date_and_time: Some("2024-05-01T12:00:00Z".to_owned()),
        variable_naming_convention: VariableNamingConvention::Structured,
        number_of_event_indicators: 0,
        model_exchange: None,
        co_simulation: CoSimulation {
            model_identifier: "truth".to_owned(),
            can_handle_variable_communication_step_size: true,
            can_get_and_set_fmu_state: true,
            ..CoSimulation::default()
        },
        unit_definitions: unit_definitions(&model_variables).expect("all units are in the table"),
        type_definitions: vec![],
        log_categories: vec![Category {
            name: "logAll".to_owned(),
            description: Some("everything".to_owned()),
        }],
        default_experiment: Some(DefaultExperiment {
            start_time: Some(0.0),
            stop_time: Some(3600.0),
            tolerance: None,
            step_size: Some(0.01),
        }),
        model_structure: model_structure(&model_variables),
        model_variables,
    }
}
