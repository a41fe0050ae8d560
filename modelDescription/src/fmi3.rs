//! FMI 3.0 `modelDescription.xml` (FMI 3.0 §2.4) written from and read into the same
//! [`ModelDescription`] as FMI 2.0, so that one variable table describes both versions.
//!
//! The mapping: `guid` is the `instantiationToken`; a `Real` is a `<Float64>`, an `Integer` an
//! `<Int32>`, a `Boolean` and a `String` keep their names (a String's start is a `<Start>`
//! child); `<ModelStructure>` lists `<Output>` and `<InitialUnknown>` by value reference, and
//! so do their `dependencies` (the 1-based indices of FMI 2.0 are translated both ways).
//! `<CoSimulation>` carries the flags both versions share; FMI 3.0 has no memory callbacks, so
//! `canNotUseMemoryManagementFunctions` reads back as true. Type definitions, Model Exchange
//! and `<Derivatives>` are not written: a Co-Simulation FMU of this project has none.

use std::fmt::Write;

use quick_xml::escape::escape;

use crate::read::{
    Attrs, Element, default_experiment, log_categories, parse_tree, read_all, read_unit,
};
use crate::xml::real;
use crate::{
    Causality, CoSimulation, Error, ModelDescription, ModelStructure, RealAttributes,
    ScalarVariable, Unknown, Variability, VariableKind,
};

fn attr(out: &mut String, name: &str, value: &str) {
    let _ = write!(out, " {name}=\"{}\"", escape(value));
}

fn opt_attr(out: &mut String, name: &str, value: Option<&str>) {
    if let Some(v) = value {
        attr(out, name, v);
    }
}

fn real_attr(out: &mut String, name: &str, value: Option<f64>, at: &str) -> Result<(), Error> {
    if let Some(x) = value {
        attr(out, name, &real(x, || format!("{at} attribute {name}"))?);
    }
    Ok(())
}

fn vr_list(vars: &[ScalarVariable], indices: &[u32]) -> Result<String, Error> {
    let vrs: Result<Vec<String>, Error> = indices
        .iter()
        .map(|&i| {
            usize::try_from(i)
                .ok()
                .and_then(|i| i.checked_sub(1))
                .and_then(|i| vars.get(i))
                .map(|v| v.value_reference.to_string())
                .ok_or_else(|| Error::MalformedXml {
                    message: format!("ModelStructure index {i} is out of range"),
                })
        })
        .collect();
    Ok(vrs?.join(" "))
}

pub(crate) fn to_xml(md: &ModelDescription) -> Result<String, Error> {
    // FMI 3.0 value references are unique among all variables, not per type as in FMI 2.0.
    let mut seen = std::collections::HashMap::new();
    for v in &md.model_variables {
        if let Some(other) = seen.insert(v.value_reference, &v.name) {
            return Err(Error::MalformedXml {
                message: format!(
                    "variables \"{other}\" and \"{}\" share value reference {}, which FMI 3.0 \
                     does not allow",
                    v.name, v.value_reference
                ),
            });
        }
    }
    let mut o = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription");
    attr(&mut o, "fmiVersion", "3.0");
    attr(&mut o, "modelName", &md.model_name);
    attr(&mut o, "instantiationToken", &md.guid);
    opt_attr(&mut o, "description", md.description.as_deref());
    opt_attr(&mut o, "author", md.author.as_deref());
    opt_attr(&mut o, "version", md.version.as_deref());
    opt_attr(&mut o, "generationTool", md.generation_tool.as_deref());
    opt_attr(
        &mut o,
        "generationDateAndTime",
        md.generation_date_and_time.as_deref(),
    );
    attr(
        &mut o,
        "variableNamingConvention",
        md.variable_naming_convention.as_str(),
    );
    o.push_str(">\n  <CoSimulation");
    let cs = &md.co_simulation;
    attr(&mut o, "modelIdentifier", &cs.model_identifier);
    let flags = [
        ("needsExecutionTool", cs.needs_execution_tool),
        (
            "canBeInstantiatedOnlyOncePerProcess",
            cs.can_be_instantiated_only_once_per_process,
        ),
        ("canGetAndSetFMUState", cs.can_get_and_set_fmu_state),
        ("canSerializeFMUState", cs.can_serialize_fmu_state),
        (
            "providesDirectionalDerivatives",
            cs.provides_directional_derivative,
        ),
        (
            "canHandleVariableCommunicationStepSize",
            cs.can_handle_variable_communication_step_size,
        ),
    ];
    for (name, on) in flags {
        attr(&mut o, name, if on { "true" } else { "false" });
    }
    attr(
        &mut o,
        "maxOutputDerivativeOrder",
        &cs.max_output_derivative_order.to_string(),
    );
    attr(&mut o, "hasEventMode", "false");
    o.push_str("/>\n");
    if !md.unit_definitions.is_empty() {
        o.push_str("  <UnitDefinitions>\n");
        for u in &md.unit_definitions {
            let at = format!("unit \"{}\"", u.name);
            o.push_str("    <Unit");
            attr(&mut o, "name", &u.name);
            o.push_str(">\n");
            if let Some(b) = &u.base_unit {
                o.push_str("      <BaseUnit");
                for (name, e) in [
                    ("kg", b.kg),
                    ("m", b.m),
                    ("s", b.s),
                    ("A", b.a),
                    ("K", b.k),
                    ("mol", b.mol),
                    ("cd", b.cd),
                    ("rad", b.rad),
                ] {
                    if e != 0 {
                        attr(&mut o, name, &e.to_string());
                    }
                }
                real_attr(&mut o, "factor", (b.factor != 1.0).then_some(b.factor), &at)?;
                real_attr(&mut o, "offset", (b.offset != 0.0).then_some(b.offset), &at)?;
                o.push_str("/>\n");
            }
            for d in &u.display_units {
                o.push_str("      <DisplayUnit");
                attr(&mut o, "name", &d.name);
                real_attr(&mut o, "factor", (d.factor != 1.0).then_some(d.factor), &at)?;
                real_attr(&mut o, "offset", (d.offset != 0.0).then_some(d.offset), &at)?;
                o.push_str("/>\n");
            }
            o.push_str("    </Unit>\n");
        }
        o.push_str("  </UnitDefinitions>\n");
    }
    if !md.log_categories.is_empty() {
        o.push_str("  <LogCategories>\n");
        for c in &md.log_categories {
            o.push_str("    <Category");
            attr(&mut o, "name", &c.name);
            opt_attr(&mut o, "description", c.description.as_deref());
            o.push_str("/>\n");
        }
        o.push_str("  </LogCategories>\n");
    }
    if let Some(e) = &md.default_experiment {
        o.push_str("  <DefaultExperiment");
        real_attr(&mut o, "startTime", e.start_time, "DefaultExperiment")?;
        real_attr(&mut o, "stopTime", e.stop_time, "DefaultExperiment")?;
        real_attr(&mut o, "tolerance", e.tolerance, "DefaultExperiment")?;
        real_attr(&mut o, "stepSize", e.step_size, "DefaultExperiment")?;
        o.push_str("/>\n");
    }
    o.push_str("  <ModelVariables>\n");
    for v in &md.model_variables {
        variable(&mut o, v)?;
    }
    o.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let vars = &md.model_variables;
    for (element, list) in [
        ("Output", &md.model_structure.outputs),
        ("InitialUnknown", &md.model_structure.initial_unknowns),
    ] {
        for u in list {
            let _ = write!(o, "    <{element}");
            attr(&mut o, "valueReference", &vr_list(vars, &[u.index])?);
            if let Some(d) = &u.dependencies {
                attr(&mut o, "dependencies", &vr_list(vars, d)?);
            }
            o.push_str("/>\n");
        }
    }
    o.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    Ok(o)
}

fn variable(o: &mut String, v: &ScalarVariable) -> Result<(), Error> {
    let at = format!("variable \"{}\"", v.name);
    let element = match &v.kind {
        VariableKind::Real { .. } => "Float64",
        VariableKind::Integer { .. } | VariableKind::Enumeration { .. } => "Int32",
        VariableKind::Boolean { .. } => "Boolean",
        VariableKind::String { .. } => "String",
    };
    let _ = write!(o, "    <{element}");
    attr(o, "name", &v.name);
    attr(o, "valueReference", &v.value_reference.to_string());
    opt_attr(o, "description", v.description.as_deref());
    attr(o, "causality", v.causality.as_str());
    attr(o, "variability", v.variability.as_str());
    opt_attr(o, "initial", v.initial.map(|i| i.as_str()));
    let mut string_start = None;
    match &v.kind {
        VariableKind::Real {
            attributes, start, ..
        } => {
            // The FMI 3.0 writer has never written relativeQuantity and unbounded.
            opt_attr(o, "quantity", attributes.quantity.as_deref());
            opt_attr(o, "unit", attributes.unit.as_deref());
            opt_attr(o, "displayUnit", attributes.display_unit.as_deref());
            real_attr(o, "min", attributes.min, &at)?;
            real_attr(o, "max", attributes.max, &at)?;
            real_attr(o, "nominal", attributes.nominal, &at)?;
            real_attr(o, "start", *start, &at)?;
        }
        VariableKind::Integer {
            quantity,
            min,
            max,
            start,
            ..
        }
        | VariableKind::Enumeration {
            quantity,
            min,
            max,
            start,
            ..
        } => {
            opt_attr(o, "quantity", quantity.as_deref());
            for (name, x) in [("min", min), ("max", max), ("start", start)] {
                opt_attr(o, name, x.map(|x| x.to_string()).as_deref());
            }
        }
        VariableKind::Boolean { start, .. } => {
            opt_attr(o, "start", start.map(|b| if b { "true" } else { "false" }));
        }
        VariableKind::String { start, .. } => string_start = start.as_deref(),
    }
    match string_start {
        Some(s) => {
            o.push_str(">\n      <Start");
            attr(o, "value", s);
            o.push_str("/>\n    </String>\n");
        }
        None => o.push_str("/>\n"),
    }
    Ok(())
}

/// The `fmiVersion` attribute of a model description's root element.
pub(crate) fn fmi_version(xml: &str) -> Result<String, Error> {
    let root = parse_tree(xml)?;
    let at = Attrs {
        element: &root,
        label: "fmiModelDescription",
    };
    at.required("fmiVersion")
}

pub(crate) fn from_xml(xml: &str) -> Result<ModelDescription, Error> {
    let root = parse_tree(xml)?;
    const ROOT: &str = "fmiModelDescription";
    let at = Attrs {
        element: &root,
        label: ROOT,
    };
    let version = at.required("fmiVersion")?;
    if !version.trim().starts_with("3.") {
        return Err(Error::UnsupportedVersion { version });
    }
    let model_name = at.required("modelName")?;
    let Some(cs) = root.child("CoSimulation") else {
        return Err(Error::NotCoSimulation { model_name });
    };
    let required_child = |child: &'static str| {
        root.child(child).ok_or(Error::MissingElement {
            element: ROOT.to_owned(),
            child,
        })
    };
    let cs_at = Attrs {
        element: cs,
        label: "CoSimulation",
    };
    let co_simulation = CoSimulation {
        model_identifier: cs_at.required("modelIdentifier")?,
        needs_execution_tool: cs_at.flag("needsExecutionTool")?,
        can_handle_variable_communication_step_size: cs_at
            .flag("canHandleVariableCommunicationStepSize")?,
        max_output_derivative_order: cs_at.uint("maxOutputDerivativeOrder")?.unwrap_or(0),
        can_be_instantiated_only_once_per_process: cs_at
            .flag("canBeInstantiatedOnlyOncePerProcess")?,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: cs_at.flag("canGetAndSetFMUState")?,
        can_serialize_fmu_state: cs_at.flag("canSerializeFMUState")?,
        provides_directional_derivative: cs_at.flag("providesDirectionalDerivatives")?,
        ..CoSimulation::default()
    };
    let variables = required_child("ModelVariables")?;
    let model_variables = read_all(variables.children.iter(), "", "variable", read_variable)?;
    let index_of = |vr: u32| {
        (1u32..)
            .zip(&model_variables)
            .find(|(_, v)| v.value_reference == vr)
            .map(|(i, _)| i)
            .ok_or_else(|| Error::MalformedXml {
                message: format!("ModelStructure: no variable has valueReference {vr}"),
            })
    };
    let ms = required_child("ModelStructure")?;
    let list = |element: &'static str| -> Result<Vec<Unknown>, Error> {
        ms.children(element)
            .enumerate()
            .map(|(i, e)| {
                let label = format!("ModelStructure {element} #{}", i + 1);
                let at = Attrs {
                    element: e,
                    label: &label,
                };
                let dependencies: Option<Vec<u32>> = at.parsed(
                    "dependencies",
                    || "a space-separated list of value references".to_owned(),
                    |s| s.split_whitespace().map(|d| d.parse().ok()).collect(),
                )?;
                Ok(Unknown {
                    index: index_of(at.required_uint("valueReference")?)?,
                    dependencies: dependencies
                        .map(|d| d.into_iter().map(index_of).collect::<Result<_, _>>())
                        .transpose()?,
                })
            })
            .collect()
    };
    Ok(ModelDescription {
        guid: at.required("instantiationToken")?,
        description: at.text("description"),
        author: at.text("author"),
        version: at.text("version"),
        generation_tool: at.text("generationTool"),
        generation_date_and_time: at.text("generationDateAndTime"),
        variable_naming_convention: at
            .keyword(
                "variableNamingConvention",
                crate::VariableNamingConvention::ALL,
                crate::VariableNamingConvention::as_str,
            )?
            .unwrap_or(crate::VariableNamingConvention::Flat),
        number_of_event_indicators: 0,
        model_exchange: None,
        co_simulation,
        unit_definitions: read_all(root.items("UnitDefinitions", "Unit"), "", "Unit", read_unit)?,
        type_definitions: Vec::new(),
        log_categories: log_categories(&root)?,
        default_experiment: default_experiment(&root)?,
        model_structure: ModelStructure {
            outputs: list("Output")?,
            derivatives: Vec::new(),
            initial_unknowns: list("InitialUnknown")?,
        },
        model_variables,
        model_name,
    })
}

fn read_variable(at: Attrs) -> Result<ScalarVariable, Error> {
    let e: &Element = at.element;
    let causality = at
        .keyword("causality", Causality::ALL, Causality::as_str)?
        .unwrap_or(Causality::Local);
    let variability = at.keyword("variability", Variability::ALL, Variability::as_str)?;
    if e.child("Dimension").is_some() {
        return Err(Error::MalformedXml {
            message: format!(
                "{}: array variables (<Dimension>) are not supported, only scalars",
                at.label
            ),
        });
    }
    let kind = match e.name.as_str() {
        "Float64" => VariableKind::Real {
            declared_type: at.text("declaredType"),
            attributes: RealAttributes {
                quantity: at.text("quantity"),
                unit: at.text("unit"),
                display_unit: at.text("displayUnit"),
                relative_quantity: at.flag("relativeQuantity")?,
                min: at.real("min")?,
                max: at.real("max")?,
                nominal: at.real("nominal")?,
                unbounded: at.flag("unbounded")?,
            },
            start: at.real("start")?,
            derivative: at.uint("derivative")?,
            reinit: at.flag("reinit")?,
        },
        "Int32" => VariableKind::Integer {
            declared_type: at.text("declaredType"),
            quantity: at.text("quantity"),
            min: at.int("min")?,
            max: at.int("max")?,
            start: at.int("start")?,
        },
        "Boolean" => VariableKind::Boolean {
            declared_type: at.text("declaredType"),
            start: at.boolean("start")?,
        },
        "String" => VariableKind::String {
            declared_type: at.text("declaredType"),
            start: e
                .child("Start")
                .and_then(|s| s.attr("value"))
                .map(str::to_owned),
        },
        // Each FMI 3.0 type has its own get and set functions: a Float32 read as a Float64
        // would be got with the wrong one.
        other => {
            return Err(Error::MalformedXml {
                message: format!(
                    "{}: variables of type {other} are not supported (only Float64, Int32, \
                     Boolean and String)",
                    at.label
                ),
            });
        }
    };
    let variability = variability.unwrap_or(match kind {
        VariableKind::Real { .. } => Variability::Continuous,
        _ => Variability::Discrete,
    });
    Ok(ScalarVariable {
        name: at.required("name")?,
        value_reference: at.required_uint("valueReference")?,
        description: at.text("description"),
        causality,
        variability,
        initial: at.keyword("initial", crate::Initial::ALL, crate::Initial::as_str)?,
        kind,
    })
}
