//! Reading the minimal description, and every error of the reader, each naming the element,
//! attribute and value it is about.

mod common;

use common::read;
use model_description::*;

const MINIMAL: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="g">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="7"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>
"#;

/// MINIMAL with one piece of text replaced.
fn with(from: &str, to: &str) -> String {
    assert!(MINIMAL.contains(from), "{from}");
    MINIMAL.replacen(from, to, 1)
}

fn error(xml: &str) -> Error {
    let e = ModelDescription::from_xml(xml).expect_err("must be refused");
    let message = e.to_string();
    assert!(!message.contains('\n'), "{message}");
    e
}

#[test]
fn minimal_description_takes_the_xsd_defaults() {
    let md = read(MINIMAL);
    let x = &md.model_variables[0];
    assert_eq!(
        (x.value_reference, x.causality, x.variability, x.initial),
        (7, Causality::Local, Variability::Continuous, None)
    );
    assert_eq!(md.co_simulation.max_output_derivative_order, 0);
    assert_eq!(
        md.variable_naming_convention,
        VariableNamingConvention::Flat
    );
    assert_eq!(md.model_structure, ModelStructure::default());
    assert!(md.variable("y").is_none() && md.unit("m").is_none());
}

#[test]
fn malformed_xml() {
    for xml in [
        "",
        "<fmiModelDescription fmiVersion=\"2.0\">",
        "<fmiModelDescription fmiVersion=\"2.0\"></ModelVariables>",
        "<fmiModelDescription fmiVersion=2.0/>",
        &with("guid=\"g\"", "guid=\"&bogus;\""),
    ] {
        assert!(
            matches!(error(xml), Error::MalformedXml { .. }),
            "{xml}: {:?}",
            ModelDescription::from_xml(xml)
        );
    }
}

#[test]
fn other_fmi_versions_are_refused_by_name() {
    for v in ["1.0", "3.0"] {
        let e = error(&with("fmiVersion=\"2.0\"", &format!("fmiVersion=\"{v}\"")));
        assert_eq!(
            e,
            Error::UnsupportedVersion {
                version: v.to_owned()
            }
        );
        assert!(e.to_string().contains(v));
    }
}

#[test]
fn model_exchange_only_is_refused() {
    let xml = with(
        "<CoSimulation modelIdentifier=\"m\"/>",
        "<ModelExchange modelIdentifier=\"m\"/>",
    );
    assert_eq!(
        error(&xml),
        Error::NotCoSimulation {
            model_name: "m".to_owned()
        }
    );
}

#[test]
fn missing_elements() {
    let no_type = with("<Real/>", "<Annotations/>");
    assert!(matches!(
        error(&no_type),
        Error::MissingElement { element, .. } if element == "ScalarVariable \"x\""
    ));
    let no_structure = with("<ModelStructure/>", "");
    assert!(matches!(
        error(&no_structure),
        Error::MissingElement {
            child: "ModelStructure",
            ..
        }
    ));
}

#[test]
fn missing_attributes() {
    for (xml, want_element, want_attribute) in [
        (with(" guid=\"g\"", ""), "fmiModelDescription", "guid"),
        (
            with(" valueReference=\"7\"", ""),
            "ScalarVariable \"x\"",
            "valueReference",
        ),
        (with(" name=\"x\"", ""), "ScalarVariable #1", "name"),
        (
            with("<Real/>", "<Enumeration start=\"1\"/>"),
            "ScalarVariable \"x\"",
            "declaredType",
        ),
        (
            with(
                "<ModelStructure/>",
                "<ModelStructure><Outputs><Unknown/></Outputs></ModelStructure>",
            ),
            "ModelStructure/Outputs Unknown #1",
            "index",
        ),
        (
            with(
                "<ModelVariables>",
                "<UnitDefinitions><Unit name=\"m\"><DisplayUnit factor=\"2\"/></Unit></UnitDefinitions><ModelVariables>",
            ),
            "Unit \"m\" DisplayUnit #1",
            "name",
        ),
    ] {
        match error(&xml) {
            Error::MissingAttribute { element, attribute } => {
                assert_eq!(
                    (element.as_str(), attribute),
                    (want_element, want_attribute)
                )
            }
            e => panic!("{e:?}"),
        }
    }
}

#[test]
fn invalid_attributes_name_element_attribute_and_value() {
    let e = error(&with("valueReference=\"7\"", "valueReference=\"abc\""));
    assert!(matches!(
        &e,
        Error::InvalidAttribute {
            attribute: "valueReference",
            ..
        }
    ));
    assert_eq!(
        e.to_string(),
        "ScalarVariable \"x\": valueReference \"abc\" is not an unsigned integer"
    );
    for (from, to, attribute) in [
        (
            "valueReference=\"7\"",
            "valueReference=\"-1\"",
            "valueReference",
        ),
        ("<Real/>", "<Real start=\"1,5\"/>", "start"),
        ("<Real/>", "<Integer start=\"1.5\"/>", "start"),
        ("<Real/>", "<Boolean start=\"yes\"/>", "start"),
        ("<Real/>", "<Real reinit=\"True\"/>", "reinit"),
        ("name=\"x\"", "name=\"x\" causality=\"inputs\"", "causality"),
        (
            "name=\"x\"",
            "name=\"x\" variability=\"steady\"",
            "variability",
        ),
        ("name=\"x\"", "name=\"x\" initial=\"guess\"", "initial"),
        (
            "guid=\"g\"",
            "guid=\"g\" variableNamingConvention=\"tree\"",
            "variableNamingConvention",
        ),
        (
            "modelIdentifier=\"m\"",
            "modelIdentifier=\"m\" canGetAndSetFMUstate=\"yes\"",
            "canGetAndSetFMUstate",
        ),
        (
            "<ModelStructure/>",
            "<ModelStructure><Outputs><Unknown index=\"1\" dependencies=\"1 a\"/></Outputs></ModelStructure>",
            "dependencies",
        ),
        (
            "<ModelVariables>",
            "<DefaultExperiment stopTime=\"soon\"/><ModelVariables>",
            "stopTime",
        ),
    ] {
        match error(&with(from, to)) {
            Error::InvalidAttribute { attribute: a, .. } => assert_eq!(a, attribute, "{to}"),
            e => panic!("{to}: {e:?}"),
        }
    }
    let e = error(&with("name=\"x\"", "name=\"x\" causality=\"inputs\""));
    assert!(
        e.to_string()
            .contains("one of parameter, calculatedParameter"),
        "{e}"
    );
}

#[test]
fn xs_double_and_xs_boolean_spellings() {
    let xml = with(
        "<Real/>",
        "<Real min=\"-INF\" max=\"INF\" nominal=\" 1E3 \" start=\"NaN\" relativeQuantity=\"1\" unbounded=\"0\"/>",
    );
    let md = read(&xml);
    let VariableKind::Real {
        attributes:
            RealAttributes {
                min,
                max,
                nominal,
                relative_quantity,
                unbounded,
                ..
            },
        start,
        ..
    } = md.model_variables[0].kind
    else {
        panic!()
    };
    assert_eq!(
        (min, max, nominal),
        (Some(f64::NEG_INFINITY), Some(f64::INFINITY), Some(1000.0))
    );
    assert!(start.unwrap().is_nan());
    assert!(relative_quantity && !unbounded);
}

#[test]
fn declared_types_must_exist_and_match() {
    let types = |body: &str| {
        with(
            "<ModelVariables>",
            &format!(
                "<TypeDefinitions><SimpleType name=\"T\">{body}</SimpleType></TypeDefinitions><ModelVariables>"
            ),
        )
    };
    let unknown = with("<Real/>", "<Real declaredType=\"Nope\"/>");
    assert_eq!(
        error(&unknown),
        Error::UnknownDeclaredType {
            variable: "x".to_owned(),
            declared_type: "Nope".to_owned()
        }
    );
    let mismatch = types("<Integer/>").replacen("<Real/>", "<Real declaredType=\"T\"/>", 1);
    assert_eq!(
        error(&mismatch),
        Error::DeclaredTypeMismatch {
            variable: "x".to_owned(),
            declared_type: "T".to_owned(),
            variable_type: "Real",
            declared: "Integer",
        }
    );
    let matching = types("<Real unit=\"m\" max=\"2\"/>").replacen(
        "<Real/>",
        "<Real declaredType=\"T\" max=\"1\"/>",
        1,
    );
    let md = read(&matching);
    let kind = &md.model_variables[0].kind;
    assert_eq!(
        (kind.unit(), kind.max(), kind.declared_type()),
        (Some("m"), Some(1.0), Some("T"))
    );
    let no_items = types("<Enumeration/>");
    assert!(
        read(&no_items).validate().is_err(),
        "an Enumeration type needs items"
    );
}
