//! Reading: round trips through the writer and foreign-style descriptions; the minimal
//! description and every error are in `read_errors.rs`.

mod common;

use common::read;
use model_description::*;

fn round_trip(md: &ModelDescription) {
    let xml = md.to_xml().expect("serializes");
    assert_eq!(&read(&xml), md, "{xml}");
}

#[test]
fn existing_writer_output_is_byte_identical() {
    // Written by the writer before the reader existed (commit b9000e1).
    let before = include_str!("fixtures/written_truth.xml");
    assert_eq!(common::model().to_xml().unwrap(), before);
}

#[test]
fn existing_descriptions_round_trip() {
    let md = common::model();
    round_trip(&md);

    let mut with_dependencies = md.clone();
    with_dependencies.model_structure.outputs[0].dependencies = Some(vec![2, 11]);
    with_dependencies.model_structure.outputs[1].dependencies = Some(vec![]);
    round_trip(&with_dependencies);

    let mut escaped = md.clone();
    escaped.description = Some("a <b> & \"c\" 'd'\nsecond line\ttab".to_owned());
    round_trip(&escaped);

    let mut odd_units = md;
    odd_units.unit_definitions = vec![
        Unit {
            name: "km".to_owned(),
            base_unit: Some(BaseUnit {
                m: 1,
                factor: 1000.0,
                ..BaseUnit::ONE
            }),
            display_units: vec![],
        },
        builtin_unit("K").unwrap(),
        builtin_unit("Pa").unwrap(),
    ];
    round_trip(&odd_units);
}

fn variable(name: &str, vr: u32, causality: Causality, kind: VariableKind) -> ScalarVariable {
    ScalarVariable {
        name: name.to_owned(),
        value_reference: vr,
        description: Some(format!("the {name}")),
        causality,
        variability: if matches!(kind, VariableKind::Real { .. }) {
            Variability::Continuous
        } else {
            Variability::Discrete
        },
        initial: None,
        kind,
    }
}

/// Every variable kind and attribute, every section, with the values a reader resolves to.
fn everything() -> ModelDescription {
    let some = |s: &str| Some(s.to_owned());
    let type_definitions = vec![
        SimpleType {
            name: "Angle".to_owned(),
            description: some("plane angle"),
            kind: SimpleTypeKind::Real(RealAttributes {
                quantity: some("Angle"),
                unit: some("rad"),
                display_unit: some("deg"),
                relative_quantity: true,
                min: Some(-4.0),
                max: Some(4.0),
                nominal: Some(0.5),
                unbounded: true,
            }),
        },
        SimpleType {
            name: "Count".to_owned(),
            description: None,
            kind: SimpleTypeKind::Integer {
                quantity: some("Count"),
                min: Some(0),
                max: Some(99),
            },
        },
        SimpleType {
            name: "Flag".to_owned(),
            description: None,
            kind: SimpleTypeKind::Boolean,
        },
        SimpleType {
            name: "Text".to_owned(),
            description: None,
            kind: SimpleTypeKind::String,
        },
        SimpleType {
            name: "Mode".to_owned(),
            description: some("alignment mode"),
            kind: SimpleTypeKind::Enumeration {
                quantity: some("Mode"),
                items: vec![
                    EnumerationItem {
                        name: "coarse".to_owned(),
                        value: 1,
                        description: some("gyrocompassing"),
                    },
                    EnumerationItem {
                        name: "fine".to_owned(),
                        value: 2,
                        description: None,
                    },
                ],
            },
        },
    ];
    let model_variables = vec![
        variable(
            "angle",
            0,
            Causality::Output,
            VariableKind::Real {
                declared_type: some("Angle"),
                attributes: RealAttributes {
                    quantity: some("Angle"),
                    unit: some("rad"),
                    display_unit: some("deg"),
                    relative_quantity: true,
                    min: Some(-4.0),
                    max: Some(4.0),
                    nominal: Some(0.5),
                    unbounded: true,
                },
                start: None,
                derivative: None,
                reinit: false,
            },
        ),
        variable(
            "rate",
            1,
            Causality::Local,
            VariableKind::Real {
                declared_type: None,
                attributes: RealAttributes {
                    quantity: some("AngularVelocity"),
                    unit: some("rad/s"),
                    display_unit: some("deg/h"),
                    relative_quantity: false,
                    min: Some(-1e-3),
                    max: Some(1e3),
                    nominal: Some(7.292115e-5),
                    unbounded: false,
                },
                start: Some(0.25),
                derivative: Some(1),
                reinit: true,
            },
        ),
        variable(
            "count",
            0,
            Causality::Output,
            VariableKind::Integer {
                declared_type: some("Count"),
                quantity: some("Count"),
                min: Some(0),
                max: Some(99),
                start: Some(3),
            },
        ),
        variable(
            "mode",
            1,
            Causality::Input,
            VariableKind::Enumeration {
                declared_type: "Mode".to_owned(),
                quantity: some("Mode"),
                min: Some(1),
                max: Some(2),
                start: Some(2),
            },
        ),
        variable(
            "on",
            0,
            Causality::Input,
            VariableKind::Boolean {
                declared_type: some("Flag"),
                start: Some(false),
            },
        ),
        variable(
            "label",
            0,
            Causality::Input,
            VariableKind::String {
                declared_type: some("Text"),
                start: some(""),
            },
        ),
    ];
    let mut model_variables = model_variables;
    model_variables[1].initial = Some(Initial::Approx);
    model_variables[2].initial = Some(Initial::Exact);
    let mut model_structure = model_structure(&model_variables);
    model_structure.derivatives[0].dependencies = Some(vec![4, 5]);
    ModelDescription {
        model_name: "Everything".to_owned(),
        guid: "{00000000-0000-0000-0000-00000000000e}".to_owned(),
        description: some("all of it"),
        author: some("A. Uthor"),
        version: some("2"),
        generation_tool: some("hand"),
        generation_date_and_time: some("2024-05-01T12:00:00Z"),
        variable_naming_convention: VariableNamingConvention::Flat,
        number_of_event_indicators: 2,
        model_exchange: Some(ModelExchange {
            model_identifier: "everything_me".to_owned(),
        }),
        co_simulation: CoSimulation {
            model_identifier: "everything".to_owned(),
            needs_execution_tool: true,
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: true,
            max_output_derivative_order: 2,
            can_run_asynchronuously: true,
            can_be_instantiated_only_once_per_process: true,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: true,
        },
        unit_definitions: unit_definitions(&model_variables).unwrap(),
        type_definitions,
        log_categories: vec![Category {
            name: "logAll".to_owned(),
            description: None,
        }],
        default_experiment: Some(DefaultExperiment {
            start_time: Some(-1.5),
            stop_time: Some(1e9),
            tolerance: Some(1e-12),
            step_size: Some(0.125),
        }),
        model_variables,
        model_structure,
    }
}

#[test]
fn every_kind_and_attribute_round_trips() {
    let md = everything();
    assert_eq!(md.validate(), Ok(()));
    round_trip(&md);
    let xml = md.to_xml().unwrap();
    for s in [
        r#"<ModelExchange modelIdentifier="everything_me"/>"#,
        r#"variableNamingConvention="flat" numberOfEventIndicators="2""#,
        r#"<Real quantity="Angle" unit="rad" displayUnit="deg" relativeQuantity="true" min="-4.0" max="4.0" nominal="0.5" unbounded="true"/>"#,
        r#"<Enumeration declaredType="Mode" quantity="Mode" min="1" max="2" start="2"/>"#,
        r#"<Item name="coarse" value="1" description="gyrocompassing"/>"#,
        r#"start="0.25" derivative="1" reinit="true"/>"#,
        r#"<Unknown index="2" dependencies="4 5"/>"#,
    ] {
        assert!(xml.contains(s), "{s} missing from\n{xml}");
    }
    let order = ["<ModelExchange ", "<CoSimulation ", "<UnitDefinitions>"];
    let order2 = ["<TypeDefinitions>", "<LogCategories>", "<Outputs>"];
    for pair in order.windows(2).chain(order2.windows(2)) {
        assert!(xml.find(pair[0]) < xml.find(pair[1]), "{pair:?}");
    }
    assert!(xml.find("<Derivatives>") < xml.find("<InitialUnknowns>"));
}

#[test]
fn reference_fmu_style() {
    let md = read(include_str!("fixtures/reference_bouncing_ball.xml"));
    assert_eq!(md.model_name, "BouncingBall");
    assert_eq!(md.guid, "{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}");
    assert_eq!(
        md.variable_naming_convention,
        VariableNamingConvention::Flat
    );
    assert_eq!(md.number_of_event_indicators, 1);
    assert_eq!(
        md.model_exchange,
        Some(ModelExchange {
            model_identifier: "BouncingBall".to_owned()
        })
    );
    assert_eq!(
        md.co_simulation,
        CoSimulation {
            model_identifier: "BouncingBall".to_owned(),
            can_handle_variable_communication_step_size: true,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            ..CoSimulation::default()
        }
    );
    assert_eq!(md.type_definitions.len(), 3);
    assert_eq!(md.unit("m/s2").unwrap().base_unit.unwrap().s, -2);
    assert_eq!(md.log_categories[1].name, "logStatusError");
    assert_eq!(
        md.default_experiment,
        Some(DefaultExperiment {
            start_time: Some(0.0),
            stop_time: Some(3.0),
            tolerance: None,
            step_size: Some(0.01),
        })
    );

    let h = md.variable("h").unwrap();
    assert_eq!(h.unit(), Some("m"));
    let VariableKind::Real {
        declared_type,
        attributes: RealAttributes { quantity, .. },
        start,
        ..
    } = &h.kind
    else {
        panic!("{h:?}")
    };
    assert_eq!(declared_type.as_deref(), Some("Position"));
    assert_eq!(quantity.as_deref(), Some("Position"));
    assert_eq!(*start, Some(1.0));
    assert!(matches!(
        md.variable("v").unwrap().kind,
        VariableKind::Real { reinit: true, .. }
    ));
    assert!(matches!(
        md.variable("der(v)").unwrap().kind,
        VariableKind::Real {
            derivative: Some(4),
            ..
        }
    ));
    assert_eq!(md.variable("g").unwrap().unit(), Some("m/s2"));
    let e = &md.variable("e").unwrap().kind;
    assert_eq!((e.min(), e.max(), e.unit()), (Some(0.5), Some(1.0), None));
    let v_min = md.variable("v_min").unwrap();
    assert_eq!(
        (v_min.causality, v_min.variability),
        (Causality::Local, Variability::Constant),
        "causality defaults to local"
    );
    assert_eq!(
        md.outputs().map(|v| v.name.as_str()).collect::<Vec<_>>(),
        ["h", "v"]
    );
    let ms = &md.model_structure;
    assert_eq!(
        ms.derivatives,
        [
            Unknown {
                index: 3,
                dependencies: Some(vec![4])
            },
            Unknown {
                index: 5,
                dependencies: None
            },
        ]
    );
    assert_eq!(ms.outputs.len(), 2);
    assert_eq!(ms.initial_unknowns.len(), 2);
    // What we read, we can write and read again.
    round_trip(&md);
}

#[test]
fn dymola_style() {
    let md = read(include_str!("fixtures/dymola_gimbal.xml"));
    assert_eq!(md.model_name, "Pendulum.Gimbal");
    assert_eq!(
        md.description.as_deref(),
        Some("Gimbal with \"servo\" & limits")
    );
    assert_eq!(
        md.variable_naming_convention,
        VariableNamingConvention::Structured
    );
    assert_eq!(md.number_of_event_indicators, 4);
    assert_eq!(md.model_exchange, None);
    let cs = &md.co_simulation;
    assert!(cs.can_interpolate_inputs, "xs:boolean 1");
    assert!(!cs.provides_directional_derivative, "xs:boolean 0");
    assert_eq!(cs.max_output_derivative_order, 1);
    assert_eq!(cs.model_identifier, "Pendulum_Gimbal");
    assert_eq!(md.default_experiment.unwrap().tolerance, Some(1e-4));

    let angle = md.variable("angle").unwrap();
    assert_eq!(
        (angle.causality, angle.variability),
        (Causality::Output, Variability::Continuous)
    );
    assert_eq!(
        (angle.unit(), angle.display_unit()),
        (Some("rad"), Some("deg"))
    );
    assert_eq!(
        (angle.kind.min(), angle.kind.max()),
        (Some(f64::NEG_INFINITY), Some(f64::INFINITY))
    );
    let deg = md.unit("rad").unwrap().display_unit("deg").unwrap();
    assert_eq!(deg.factor, 57.29577951308232);
    assert_eq!(
        md.unit("K").unwrap().display_unit("degC").unwrap().offset,
        -273.15
    );
    assert_eq!(md.variable("tau").unwrap().unit(), Some("N.m"));

    // Overrides win, the rest comes from the declared type.
    let VariableKind::Real {
        attributes:
            RealAttributes {
                quantity,
                unit,
                display_unit,
                min,
                nominal,
                unbounded,
                ..
            },
        start,
        ..
    } = &md.variable("T_amb").unwrap().kind
    else {
        panic!()
    };
    assert_eq!(quantity.as_deref(), Some("ThermodynamicTemperature"));
    assert_eq!(unit.as_deref(), Some("K"));
    assert_eq!(display_unit.as_deref(), Some("K"));
    assert_eq!(
        (*min, *nominal, *unbounded, *start),
        (Some(200.0), Some(300.0), false, Some(293.15))
    );

    let init_type = md.variable("initType").unwrap();
    assert_eq!(
        init_type.kind,
        VariableKind::Enumeration {
            declared_type: "Modelica.Blocks.Types.Init".to_owned(),
            quantity: None,
            min: None,
            max: None,
            start: Some(3),
        }
    );
    let SimpleTypeKind::Enumeration { items, .. } =
        &md.simple_type("Modelica.Blocks.Types.Init").unwrap().kind
    else {
        panic!()
    };
    assert_eq!(items.len(), 3);
    assert_eq!(
        (items[2].name.as_str(), items[2].value),
        ("InitialState", 3)
    );
    assert_eq!(init_type.kind.value_type_name(), "Integer");

    assert_eq!(
        md.variable("limited").unwrap().kind,
        VariableKind::Boolean {
            declared_type: None,
            start: None
        }
    );
    assert_eq!(
        md.variable("servo.name").unwrap().kind,
        VariableKind::String {
            declared_type: None,
            start: Some("Servo <A>".to_owned())
        }
    );
    assert_eq!(
        md.variable("steps").unwrap().kind,
        VariableKind::Integer {
            declared_type: Some("Counts".to_owned()),
            quantity: Some("Count".to_owned()),
            min: Some(0),
            max: Some(1000),
            start: Some(0),
        }
    );
    let der = md.variable("der(angle)").unwrap();
    assert_eq!(
        (der.causality, der.variability),
        (Causality::Local, Variability::Continuous)
    );
    assert!(matches!(
        der.kind,
        VariableKind::Real {
            attributes: RealAttributes {
                relative_quantity: true,
                ..
            },
            derivative: Some(1),
            ..
        }
    ));
    assert_eq!(
        md.outputs().map(|v| v.name.as_str()).collect::<Vec<_>>(),
        ["angle", "limited", "steps"]
    );
    let ms = &md.model_structure;
    assert_eq!(
        ms.outputs
            .iter()
            .map(|u| u.dependencies.clone())
            .collect::<Vec<_>>(),
        [Some(vec![]), Some(vec![2]), None]
    );
    assert_eq!(ms.derivatives[0].dependencies, Some(vec![1, 2]));
    assert_eq!(ms.initial_unknowns[0].dependencies, Some(vec![3, 4]));
    // The infinite bounds are legal xs:double but not something the writer emits.
    assert!(matches!(md.to_xml(), Err(Error::NonFinite { .. })));
}

#[test]
fn validate_handles_read_descriptions() {
    let md = read(include_str!("fixtures/reference_bouncing_ball.xml"));
    assert_eq!(md.validate(), Ok(()), "flat names such as der(h) are fine");
    let mut md = everything();
    if let VariableKind::Enumeration { declared_type, .. } = &mut md.model_variables[3].kind {
        *declared_type = "Count".to_owned();
    }
    let problems = md.validate().unwrap_err();
    assert!(
        problems
            .iter()
            .any(|p| p.contains("\"mode\"") && p.contains("Integer type")),
        "{problems:?}"
    );
}
