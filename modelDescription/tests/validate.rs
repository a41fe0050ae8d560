//! Each validation rule fires, with a message naming the variable (or section) concerned.

mod common;

use model_description::*;

// Fixture indices (0-based) into `common::variables()`.
const G: usize = 0;
const OMEGA: usize = 1;
const POS: usize = 2;
const VEL: usize = 3;
const BIAS: usize = 4;
const SEED: usize = 5;
const ENABLED: usize = 6;
const LABEL: usize = 7;
const COUNT: usize = 8;
const ROLL: usize = 9;
const TIME: usize = 10;

/// The fixture after `f`, with ModelStructure re-derived so only the rule under test fires.
fn changed(f: impl FnOnce(&mut ModelDescription)) -> ModelDescription {
    let mut md = common::model();
    f(&mut md);
    md.model_structure = model_structure(&md.model_variables);
    md
}

/// The fixture after `f`, ModelStructure left as it was.
fn raw(f: impl FnOnce(&mut ModelDescription)) -> ModelDescription {
    let mut md = common::model();
    f(&mut md);
    md
}

fn problems(md: &ModelDescription) -> Vec<String> {
    md.validate().err().unwrap_or_default()
}

#[track_caller]
fn assert_flags(md: &ModelDescription, fragments: &[&str]) {
    let problems = problems(md);
    assert!(
        problems
            .iter()
            .any(|p| fragments.iter().all(|f| p.contains(f))),
        "expected a problem containing {fragments:?}, got {problems:#?}"
    );
    assert!(problems.iter().all(|p| !p.contains('\n')), "{problems:#?}");
}

/// (min, max, nominal, start) of a Real variable.
fn real_attrs(
    v: &mut ScalarVariable,
) -> (
    &mut Option<f64>,
    &mut Option<f64>,
    &mut Option<f64>,
    &mut Option<f64>,
) {
    match &mut v.kind {
        VariableKind::Real {
            attributes: RealAttributes {
                min, max, nominal, ..
            },
            start,
            ..
        } => (min, max, nominal, start),
        other => panic!("{} is {other:?}", v.name),
    }
}

fn start_of(v: &mut ScalarVariable) -> &mut Option<f64> {
    real_attrs(v).3
}

#[test]
fn fixture_is_valid() {
    assert_eq!(common::model().validate(), Ok(()));
}

#[test]
fn names_must_be_unique_and_structured() {
    assert_flags(
        &changed(|md| md.model_variables[ROLL].name = "pos.x".to_owned()),
        &["variable \"pos.x\"", "not unique"],
    );
    assert_flags(
        &changed(|md| md.model_variables[ROLL].name = "att roll".to_owned()),
        &["variable \"att roll\"", "structured"],
    );
    assert_flags(
        &changed(|md| md.model_variables[ROLL].name = String::new()),
        &["valueReference 5", "name is empty"],
    );
}

#[test]
fn value_references_are_unique_per_type() {
    assert_flags(
        &changed(|md| md.model_variables[ROLL].value_reference = 2),
        &[
            "variable \"att.roll\"",
            "valueReference 2",
            "Real variable \"pos.x\"",
        ],
    );
    assert_flags(
        &changed(|md| md.model_variables[COUNT].value_reference = 0),
        &["variable \"count\"", "Integer variable \"seed\""],
    );
}

/// One Real variable per causality/variability pair, with a start value exactly when needed.
fn single(c: Causality, v: Variability) -> ModelDescription {
    let needs_start = matches!(c, Causality::Parameter | Causality::Input)
        || matches!(
            default_initial(c, v),
            Some(Initial::Exact | Initial::Approx)
        );
    let var = common::real("x", 0, c, v, None, None, needs_start.then_some(1.5));
    ModelDescription {
        model_name: "m".to_owned(),
        guid: "g".to_owned(),
        co_simulation: CoSimulation {
            model_identifier: "m".to_owned(),
            ..CoSimulation::default()
        },
        model_structure: model_structure(std::slice::from_ref(&var)),
        model_variables: vec![var],
        ..ModelDescription::default()
    }
}

#[test]
fn every_causality_variability_pair() {
    let mut invalid = 0;
    for &c in Causality::ALL {
        for &v in Variability::ALL {
            let md = single(c, v);
            if is_valid_combination(c, v) {
                assert_eq!(md.validate(), Ok(()), "{c}/{v}");
            } else {
                invalid += 1;
                assert_flags(
                    &md,
                    &[&format!(
                        "variable \"x\": causality=\"{c}\" with variability=\"{v}\" is not allowed"
                    )],
                );
            }
        }
    }
    assert_eq!(invalid, 15);
    assert_flags(
        &single(Causality::Input, Variability::Tunable),
        &["must be a parameter instead"],
    );
    assert_flags(
        &single(Causality::Output, Variability::Fixed),
        &["must be a calculatedParameter instead"],
    );
    assert_flags(
        &single(Causality::Independent, Variability::Discrete),
        &["must be continuous"],
    );
    assert_flags(
        &single(Causality::Parameter, Variability::Constant),
        &["a constant cannot be a parameter"],
    );
    assert_flags(
        &single(Causality::CalculatedParameter, Variability::Continuous),
        &["parameters must be fixed or tunable"],
    );
}

#[test]
fn explicit_initial_must_be_allowed() {
    assert_flags(
        &changed(|md| md.model_variables[G].initial = Some(Initial::Approx)),
        &[
            "variable \"g\"",
            "initial=\"approx\" is not allowed",
            "allowed: exact",
        ],
    );
    assert_flags(
        &changed(|md| md.model_variables[BIAS].initial = Some(Initial::Exact)),
        &["variable \"bias\"", "allowed: approx, calculated"],
    );
    assert_flags(
        &changed(|md| md.model_variables[OMEGA].initial = Some(Initial::Exact)),
        &["variable \"imu.omega[3]\"", "takes no initial attribute"],
    );
    assert_flags(
        &changed(|md| md.model_variables[TIME].initial = Some(Initial::Calculated)),
        &["variable \"time\"", "takes no initial attribute"],
    );
}

#[test]
fn start_required_for_exact_approx_parameters_and_inputs() {
    let cases: [(usize, &str, &str); 3] = [
        (
            G,
            "variable \"g\"",
            "causality=\"parameter\" requires a start value",
        ),
        (
            OMEGA,
            "variable \"imu.omega[3]\"",
            "causality=\"input\" requires a start value",
        ),
        (
            VEL,
            "variable \"vel\"",
            "initial=\"exact\" requires a start value",
        ),
    ];
    for (i, name, message) in cases {
        assert_flags(
            &changed(|md| *start_of(&mut md.model_variables[i]) = None),
            &[name, message],
        );
    }
    assert_flags(
        &changed(|md| {
            md.model_variables[COUNT].kind = VariableKind::Integer {
                declared_type: None,
                quantity: None,
                min: None,
                max: None,
                start: None,
            }
        }),
        &[
            "variable \"count\"",
            "initial=\"approx\" requires a start value",
        ],
    );
    assert_flags(
        &changed(|md| {
            md.model_variables[ENABLED].kind = VariableKind::Boolean {
                declared_type: None,
                start: None,
            }
        }),
        &["variable \"enabled\"", "requires a start value"],
    );
    assert_flags(
        &changed(|md| {
            md.model_variables[LABEL].kind = VariableKind::String {
                declared_type: None,
                start: None,
            }
        }),
        &["variable \"label\"", "requires a start value"],
    );
    assert_flags(
        &changed(|md| {
            let v = &mut md.model_variables[ROLL];
            v.initial = Some(Initial::Approx);
        }),
        &[
            "variable \"att.roll\"",
            "initial=\"approx\" requires a start value",
        ],
    );
}

#[test]
fn start_forbidden_for_calculated_and_independent() {
    assert_flags(
        &changed(|md| *start_of(&mut md.model_variables[POS]) = Some(1.0)),
        &[
            "variable \"pos.x\"",
            "initial=\"calculated\" (the default) must not have a start value",
        ],
    );
    assert_flags(
        &changed(|md| {
            let v = &mut md.model_variables[BIAS];
            v.initial = Some(Initial::Calculated);
            *start_of(v) = Some(0.0);
        }),
        &[
            "variable \"bias\"",
            "initial=\"calculated\" must not have a start value",
        ],
    );
    assert_flags(
        &changed(|md| *start_of(&mut md.model_variables[TIME]) = Some(0.0)),
        &[
            "variable \"time\"",
            "independent\" must not have a start value",
        ],
    );
}

#[test]
fn real_start_within_bounds_and_finite() {
    assert_flags(
        &changed(|md| *real_attrs(&mut md.model_variables[G]).0 = Some(10.0)),
        &["variable \"g\"", "start=9.80665 is below min=10.0"],
    );
    assert_flags(
        &changed(|md| *real_attrs(&mut md.model_variables[G]).1 = Some(9.0)),
        &["variable \"g\"", "start=9.80665 is above max=9.0"],
    );
    assert_flags(
        &changed(|md| {
            let (min, max, _, _) = real_attrs(&mut md.model_variables[POS]);
            *min = Some(1.0);
            *max = Some(-1.0);
        }),
        &["variable \"pos.x\"", "min=1.0 is greater than max=-1.0"],
    );
    assert_flags(
        &changed(|md| *real_attrs(&mut md.model_variables[POS]).2 = Some(0.0)),
        &["variable \"pos.x\"", "nominal=0.0 must be positive"],
    );
    assert_flags(
        &changed(|md| *start_of(&mut md.model_variables[G]) = Some(f64::NAN)),
        &["variable \"g\"", "start=NaN is not a finite number"],
    );
    assert_flags(
        &changed(|md| *real_attrs(&mut md.model_variables[G]).1 = Some(f64::INFINITY)),
        &["variable \"g\"", "max=inf is not a finite number"],
    );
    let inclusive = changed(|md| {
        let (min, max, _, _) = real_attrs(&mut md.model_variables[G]);
        *min = Some(9.80665);
        *max = Some(9.80665);
    });
    assert_eq!(inclusive.validate(), Ok(()));
}

#[test]
fn integer_start_within_bounds() {
    let set = |min, max| {
        changed(move |md| {
            md.model_variables[SEED].kind = VariableKind::Integer {
                declared_type: None,
                quantity: None,
                min,
                max,
                start: Some(42),
            }
        })
    };
    assert_flags(
        &set(Some(50), None),
        &["variable \"seed\"", "start=42 is below min=50"],
    );
    assert_flags(
        &set(None, Some(7)),
        &["variable \"seed\"", "start=42 is above max=7"],
    );
    assert_flags(
        &set(Some(2), Some(1)),
        &["variable \"seed\"", "min=2 is greater than max=1"],
    );
}

#[test]
fn only_reals_may_be_continuous() {
    assert_flags(
        &changed(|md| md.model_variables[COUNT].variability = Variability::Continuous),
        &[
            "variable \"count\"",
            "Integer variables cannot be continuous",
        ],
    );
    assert_flags(
        &changed(|md| {
            let v = &mut md.model_variables[LABEL];
            v.causality = Causality::Input;
            v.variability = Variability::Continuous;
        }),
        &[
            "variable \"label\"",
            "String variables cannot be continuous",
        ],
    );
}

#[test]
fn units_must_be_defined_and_display_units_belong_to_them() {
    assert_flags(
        &changed(|md| md.unit_definitions.retain(|u| u.name != "m")),
        &[
            "variable \"pos.x\"",
            "unit \"m\" is not defined in UnitDefinitions",
        ],
    );
    assert_flags(
        &changed(|md| {
            if let VariableKind::Real {
                attributes: RealAttributes { display_unit, .. },
                ..
            } = &mut md.model_variables[OMEGA].kind
            {
                *display_unit = Some("deg".to_owned());
            }
        }),
        &[
            "variable \"imu.omega[3]\"",
            "display unit \"deg\" is not a display unit of unit \"rad/s\"",
        ],
    );
    assert_flags(
        &changed(|md| {
            if let VariableKind::Real {
                attributes:
                    RealAttributes {
                        unit, display_unit, ..
                    },
                ..
            } = &mut md.model_variables[ROLL].kind
            {
                *unit = None;
                *display_unit = Some("deg".to_owned());
            }
        }),
        &[
            "variable \"att.roll\"",
            "displayUnit=\"deg\" requires a unit",
        ],
    );
    assert_flags(
        &changed(|md| md.unit_definitions.push(builtin_unit("m").unwrap())),
        &["unit \"m\"", "defined more than once"],
    );
    assert_flags(
        &changed(|md| md.unit_definitions[0].display_units[0].factor = 0.0),
        &[
            "unit \"m\" display unit \"km\"",
            "factor=0 must be finite and non-zero",
        ],
    );
}

#[test]
fn outputs_list_exactly_the_outputs() {
    assert_flags(
        &raw(|md| {
            md.model_structure.outputs.remove(1);
        }),
        &["variable \"vel\"", "missing from ModelStructure/Outputs"],
    );
    assert_flags(
        &raw(|md| {
            md.model_structure.outputs.push(Unknown {
                index: 10,
                dependencies: None,
            });
        }),
        &[
            "variable \"att.roll\"",
            "listed in ModelStructure/Outputs but is not causality=\"output\"",
        ],
    );
    assert_flags(
        &raw(|md| {
            md.model_structure.outputs.push(Unknown {
                index: 3,
                dependencies: None,
            });
        }),
        &[
            "variable \"pos.x\"",
            "listed more than once in ModelStructure/Outputs",
        ],
    );
    assert_flags(
        &raw(|md| {
            md.model_structure.outputs.push(Unknown {
                index: 0,
                dependencies: None,
            });
        }),
        &["ModelStructure/Outputs: index 0 is out of range 1..=11"],
    );
    assert_flags(
        &raw(|md| md.model_variables[ROLL].causality = Causality::Output),
        &[
            "variable \"att.roll\"",
            "missing from ModelStructure/Outputs",
        ],
    );
}

#[test]
fn initial_unknowns_match_model_structure() {
    assert_flags(
        &raw(|md| md.model_structure.initial_unknowns.retain(|u| u.index != 5)),
        &[
            "variable \"bias\"",
            "missing from ModelStructure/InitialUnknowns",
        ],
    );
    assert_flags(
        &raw(|md| {
            md.model_structure.initial_unknowns.insert(
                1,
                Unknown {
                    index: 4,
                    dependencies: None,
                },
            );
        }),
        &[
            "variable \"vel\"",
            "listed in ModelStructure/InitialUnknowns but is not",
        ],
    );
    assert_flags(
        &raw(|md| md.model_structure.initial_unknowns.reverse()),
        &["ModelStructure/InitialUnknowns must be sorted by index"],
    );
    assert_flags(
        &raw(|md| {
            let v = &mut md.model_variables[POS];
            v.initial = Some(Initial::Exact);
            *start_of(v) = Some(0.0);
        }),
        &[
            "variable \"pos.x\"",
            "listed in ModelStructure/InitialUnknowns but is not",
        ],
    );
}

#[test]
fn dependencies_reference_knowns_in_order() {
    assert_flags(
        &raw(|md| md.model_structure.outputs[0].dependencies = Some(vec![1])),
        &[
            "variable \"pos.x\"",
            "depends on \"g\" in ModelStructure/Outputs",
            "not an input",
        ],
    );
    assert_flags(
        &raw(|md| md.model_structure.outputs[0].dependencies = Some(vec![11, 2])),
        &["variable \"pos.x\"", "strictly increasing (2 after 11)"],
    );
    assert_flags(
        &raw(|md| md.model_structure.outputs[0].dependencies = Some(vec![42])),
        &["variable \"pos.x\"", "dependency index 42", "out of range"],
    );
    assert_flags(
        &raw(|md| md.model_structure.initial_unknowns[0].dependencies = Some(vec![10])),
        &[
            "variable \"pos.x\"",
            "depends on \"att.roll\" in ModelStructure/InitialUnknowns",
        ],
    );
    let ok = raw(|md| {
        md.model_structure.initial_unknowns[0].dependencies = Some(vec![1, 2, 4, 6, 11]);
        md.model_structure.outputs[2].dependencies = Some(vec![]);
    });
    assert_eq!(ok.validate(), Ok(()));
}

#[test]
fn default_experiment_is_sane() {
    let with = |e: DefaultExperiment| changed(move |md| md.default_experiment = Some(e));
    let base = DefaultExperiment {
        start_time: Some(0.0),
        stop_time: Some(10.0),
        tolerance: None,
        step_size: Some(0.1),
    };
    assert_flags(
        &with(DefaultExperiment {
            step_size: Some(0.0),
            ..base
        }),
        &["DefaultExperiment: stepSize=0.0 must be positive"],
    );
    assert_flags(
        &with(DefaultExperiment {
            stop_time: Some(0.0),
            ..base
        }),
        &["DefaultExperiment: stopTime=0.0 must be greater than startTime=0.0"],
    );
    assert_flags(
        &with(DefaultExperiment {
            tolerance: Some(-1e-6),
            ..base
        }),
        &["DefaultExperiment: tolerance=-1e-6 must be positive"],
    );
    assert_flags(
        &with(DefaultExperiment {
            stop_time: Some(f64::NAN),
            ..base
        }),
        &["DefaultExperiment", "stopTime=NaN is not a finite number"],
    );
    assert_eq!(with(DefaultExperiment::default()).validate(), Ok(()));
}

#[test]
fn header_fields() {
    assert_flags(
        &changed(|md| md.co_simulation.model_identifier = "truth-fmu".to_owned()),
        &["CoSimulation: modelIdentifier \"truth-fmu\" is not a C identifier"],
    );
    assert_flags(
        &changed(|md| md.generation_date_and_time = Some("2024-05-01 12:00".to_owned())),
        &["generationDateAndTime \"2024-05-01 12:00\" is not an xs:dateTime"],
    );
    assert_flags(
        &changed(|md| md.guid.clear()),
        &["fmiModelDescription: guid is empty"],
    );
    assert_flags(
        &changed(|md| md.model_name.clear()),
        &["fmiModelDescription: modelName is empty"],
    );
    assert_flags(
        &changed(|md| md.version = Some("1.0\n".to_owned())),
        &["fmiModelDescription version", "line feed"],
    );
    assert_flags(
        &changed(|md| md.model_variables.clear()),
        &["ModelVariables: the XSD requires at least one ScalarVariable"],
    );
    assert_flags(
        &changed(|md| md.model_variables[G].description = Some("\u{0}".to_owned())),
        &["variable \"g\" description", "U+0000"],
    );
    assert_flags(
        &changed(|md| {
            let again = md.log_categories[0].clone();
            md.log_categories.push(again);
        }),
        &["log category \"logAll\"", "defined more than once"],
    );
}

#[test]
fn at_most_one_independent_variable_and_it_is_real() {
    assert_flags(
        &changed(|md| {
            let mut t2 = md.model_variables[TIME].clone();
            t2.name = "time2".to_owned();
            t2.value_reference = 7;
            md.model_variables.push(t2);
        }),
        &[
            "variable \"time2\"",
            "only one variable may be independent (\"time\" already is)",
        ],
    );
    assert_flags(
        &changed(|md| {
            md.model_variables[TIME].kind = VariableKind::Integer {
                declared_type: None,
                quantity: None,
                min: None,
                max: None,
                start: None,
            }
        }),
        &["variable \"time\"", "must be Real, not Integer"],
    );
}

#[test]
fn every_problem_is_reported_at_once() {
    let md = raw(|md| {
        *start_of(&mut md.model_variables[G]) = None;
        md.model_variables[COUNT].variability = Variability::Continuous;
        md.model_structure.outputs.clear();
        md.default_experiment = Some(DefaultExperiment {
            step_size: Some(-1.0),
            ..DefaultExperiment::default()
        });
    });
    let problems = problems(&md);
    // g, count, three missing outputs, stepSize
    assert_eq!(problems.len(), 6, "{problems:#?}");
    for name in ["\"g\"", "\"count\"", "\"pos.x\"", "\"vel\"", "stepSize"] {
        assert!(
            problems.iter().any(|p| p.contains(name)),
            "{name}: {problems:#?}"
        );
    }
}
