//! The XML reader: quick-xml events into a small element tree, then into the public types with
//! the XSD defaults applied and `declaredType` resolved.
//!
//! Hand-rolled rather than serde so that every error names the element and attribute it
//! concerns, and so that unknown (vendor) elements and attributes simply stay unvisited.

use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};

use crate::{
    BaseUnit, Category, Causality, CoSimulation, DefaultExperiment, DisplayUnit, EnumerationItem,
    Error, Initial, ModelDescription, ModelExchange, ModelStructure, RealAttributes,
    ScalarVariable, SimpleType, SimpleTypeKind, Unit, Unknown, Variability, VariableKind,
    VariableNamingConvention,
};

/// The type elements of a ScalarVariable or SimpleType.
const TYPE_ELEMENTS: [&str; 5] = ["Real", "Integer", "Boolean", "String", "Enumeration"];
const TYPE_ELEMENTS_TEXT: &str = "Real, Integer, Boolean, String or Enumeration";

pub(crate) struct Element {
    pub(crate) name: String,
    attributes: Vec<(String, String)>,
    pub(crate) children: Vec<Element>,
}

impl Element {
    fn new(start: &BytesStart) -> Result<Self, Error> {
        let name = start.name().0.to_owned();
        let attributes = start
            .attributes()
            .map(|a| {
                let a = a.map_err(quick_xml::Error::from)?;
                let key = a.key.0.to_owned();
                Ok((
                    key,
                    a.normalized_value(XmlVersion::Implicit1_0)?.into_owned(),
                ))
            })
            .collect::<Result<_, Error>>()?;
        Ok(Element {
            name,
            attributes,
            children: Vec::new(),
        })
    }

    pub(crate) fn attr(&self, name: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    pub(crate) fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.name == name)
    }

    pub(crate) fn children<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> {
        self.children.iter().filter(move |c| c.name == name)
    }

    /// `<section><item/>...</section>`, empty when the section is absent.
    pub(crate) fn items<'a>(
        &'a self,
        section: &'a str,
        item: &'a str,
    ) -> impl Iterator<Item = &'a Element> {
        self.child(section)
            .into_iter()
            .flat_map(move |s| s.children(item))
    }

    /// The first type element (`Real`, ...) among the children.
    fn type_element(&self, label: &str) -> Result<&Element, Error> {
        self.children
            .iter()
            .find(|c| TYPE_ELEMENTS.contains(&c.name.as_str()))
            .ok_or_else(|| Error::MissingElement {
                element: label.to_owned(),
                child: TYPE_ELEMENTS_TEXT,
            })
    }
}

/// The root element with all its descendants; text, comments and processing instructions are
/// dropped (FMI 2.0 carries everything in attributes).
pub(crate) fn parse_tree(xml: &str) -> Result<Element, Error> {
    let mut reader = Reader::from_str(xml);
    let mut open: Vec<Element> = Vec::new();
    loop {
        let closed = match reader.read_event()? {
            Event::Start(e) => {
                open.push(Element::new(&e)?);
                continue;
            }
            Event::Empty(e) => Element::new(&e)?,
            Event::End(_) => open.pop().expect("the reader checks end tags"),
            Event::Eof => {
                return Err(Error::MalformedXml {
                    message: match open.last() {
                        Some(e) => format!("document ends inside <{}>", e.name),
                        None => "no root element".to_owned(),
                    },
                });
            }
            _ => continue,
        };
        match open.last_mut() {
            Some(parent) => parent.children.push(closed),
            None => return Ok(closed),
        }
    }
}

/// An element's attributes with the label that errors name it by.
pub(crate) struct Attrs<'a> {
    pub(crate) element: &'a Element,
    pub(crate) label: &'a str,
}

impl Attrs<'_> {
    pub(crate) fn text(&self, attribute: &str) -> Option<String> {
        self.element.attr(attribute).map(str::to_owned)
    }

    pub(crate) fn required(&self, attribute: &'static str) -> Result<String, Error> {
        self.text(attribute).ok_or_else(|| Error::MissingAttribute {
            element: self.label.to_owned(),
            attribute,
        })
    }

    pub(crate) fn parsed<T>(
        &self,
        attribute: &'static str,
        expected: impl FnOnce() -> String,
        parse: impl FnOnce(&str) -> Option<T>,
    ) -> Result<Option<T>, Error> {
        let Some(value) = self.element.attr(attribute) else {
            return Ok(None);
        };
        parse(value)
            .map(Some)
            .ok_or_else(|| Error::InvalidAttribute {
                element: self.label.to_owned(),
                attribute,
                value: value.to_owned(),
                expected: expected(),
            })
    }

    /// `xs:double`, including `INF`, `-INF` and `NaN`.
    pub(crate) fn real(&self, attribute: &'static str) -> Result<Option<f64>, Error> {
        self.parsed(
            attribute,
            || "an xs:double".to_owned(),
            |s| s.trim().parse().ok(),
        )
    }

    /// `xs:int`.
    pub(crate) fn int(&self, attribute: &'static str) -> Result<Option<i32>, Error> {
        self.parsed(
            attribute,
            || "an integer".to_owned(),
            |s| s.trim().parse().ok(),
        )
    }

    /// `xs:unsignedInt`.
    pub(crate) fn uint(&self, attribute: &'static str) -> Result<Option<u32>, Error> {
        self.parsed(
            attribute,
            || "an unsigned integer".to_owned(),
            |s| s.trim().parse().ok(),
        )
    }

    pub(crate) fn required_uint(&self, attribute: &'static str) -> Result<u32, Error> {
        self.uint(attribute)?
            .ok_or_else(|| Error::MissingAttribute {
                element: self.label.to_owned(),
                attribute,
            })
    }

    /// `xs:boolean`: `true`, `false`, `1` or `0`.
    pub(crate) fn boolean(&self, attribute: &'static str) -> Result<Option<bool>, Error> {
        self.parsed(
            attribute,
            || "an xs:boolean (true, false, 1 or 0)".to_owned(),
            |s| match s.trim() {
                "true" | "1" => Some(true),
                "false" | "0" => Some(false),
                _ => None,
            },
        )
    }

    pub(crate) fn flag(&self, attribute: &'static str) -> Result<bool, Error> {
        Ok(self.boolean(attribute)?.unwrap_or(false))
    }

    /// One of the values of an enumerated attribute (`causality`, ...).
    pub(crate) fn keyword<T: Copy>(
        &self,
        attribute: &'static str,
        all: &[T],
        text: fn(T) -> &'static str,
    ) -> Result<Option<T>, Error> {
        let expected = || {
            let names: Vec<_> = all.iter().map(|&t| text(t)).collect();
            format!("one of {}", names.join(", "))
        };
        self.parsed(attribute, expected, |s| {
            all.iter().copied().find(|&t| text(t) == s.trim())
        })
    }
}

/// Reads each element with `read`, labelled `{within} {what} "name"` (or `#position` when
/// the name is missing) so that errors point at the one that is wrong.
pub(crate) fn read_all<'e, T>(
    elements: impl Iterator<Item = &'e Element>,
    within: &str,
    what: &str,
    mut read: impl FnMut(Attrs) -> Result<T, Error>,
) -> Result<Vec<T>, Error> {
    elements
        .enumerate()
        .map(|(i, element)| {
            let label = match element.attr("name") {
                Some(name) => format!("{what} \"{name}\""),
                None => format!("{what} #{}", i + 1),
            };
            let label = format!("{within} {label}");
            read(Attrs {
                element,
                label: label.trim_start(),
            })
        })
        .collect()
}

pub(crate) fn from_xml(xml: &str) -> Result<ModelDescription, Error> {
    let root = parse_tree(xml)?;
    const ROOT: &str = "fmiModelDescription";
    let at = Attrs {
        element: &root,
        label: ROOT,
    };
    let version = at.required("fmiVersion")?;
    if version.trim() != "2.0" {
        return Err(Error::UnsupportedVersion { version });
    }
    let model_name = at.required("modelName")?;
    let Some(co_simulation) = root.child("CoSimulation") else {
        return Err(Error::NotCoSimulation { model_name });
    };
    let required_child = |child: &'static str| {
        root.child(child).ok_or(Error::MissingElement {
            element: ROOT.to_owned(),
            child,
        })
    };
    let type_definitions = read_all(
        root.items("TypeDefinitions", "SimpleType"),
        "",
        "SimpleType",
        simple_type,
    )?;
    let model_variables = read_all(
        required_child("ModelVariables")?.children("ScalarVariable"),
        "",
        "ScalarVariable",
        |at| variable(at, &type_definitions),
    )?;
    Ok(ModelDescription {
        guid: at.required("guid")?,
        description: at.text("description"),
        author: at.text("author"),
        version: at.text("version"),
        generation_tool: at.text("generationTool"),
        generation_date_and_time: at.text("generationDateAndTime"),
        variable_naming_convention: at
            .keyword(
                "variableNamingConvention",
                VariableNamingConvention::ALL,
                VariableNamingConvention::as_str,
            )?
            .unwrap_or(VariableNamingConvention::Flat),
        number_of_event_indicators: at.uint("numberOfEventIndicators")?.unwrap_or(0),
        model_exchange: root
            .child("ModelExchange")
            .map(|e| {
                let at = Attrs {
                    element: e,
                    label: "ModelExchange",
                };
                at.required("modelIdentifier")
                    .map(|model_identifier| ModelExchange { model_identifier })
            })
            .transpose()?,
        co_simulation: co_simulation_of(co_simulation)?,
        unit_definitions: read_all(root.items("UnitDefinitions", "Unit"), "", "Unit", read_unit)?,
        type_definitions,
        log_categories: log_categories(&root)?,
        default_experiment: default_experiment(&root)?,
        model_variables,
        model_structure: model_structure(required_child("ModelStructure")?)?,
        model_name,
    })
}

/// `<LogCategories>`, the same in FMI 2.0 and 3.0.
pub(crate) fn log_categories(root: &Element) -> Result<Vec<Category>, Error> {
    read_all(
        root.items("LogCategories", "Category"),
        "",
        "Category",
        |at| {
            Ok(Category {
                name: at.required("name")?,
                description: at.text("description"),
            })
        },
    )
}

/// `<DefaultExperiment>`, the same in FMI 2.0 and 3.0.
pub(crate) fn default_experiment(root: &Element) -> Result<Option<DefaultExperiment>, Error> {
    root.child("DefaultExperiment")
        .map(|e| {
            let at = Attrs {
                element: e,
                label: "DefaultExperiment",
            };
            Ok::<_, Error>(DefaultExperiment {
                start_time: at.real("startTime")?,
                stop_time: at.real("stopTime")?,
                tolerance: at.real("tolerance")?,
                step_size: at.real("stepSize")?,
            })
        })
        .transpose()
}

fn co_simulation_of(e: &Element) -> Result<CoSimulation, Error> {
    let at = Attrs {
        element: e,
        label: "CoSimulation",
    };
    Ok(CoSimulation {
        model_identifier: at.required("modelIdentifier")?,
        needs_execution_tool: at.flag("needsExecutionTool")?,
        can_handle_variable_communication_step_size: at
            .flag("canHandleVariableCommunicationStepSize")?,
        can_interpolate_inputs: at.flag("canInterpolateInputs")?,
        max_output_derivative_order: at.uint("maxOutputDerivativeOrder")?.unwrap_or(0),
        can_run_asynchronuously: at.flag("canRunAsynchronuously")?,
        can_be_instantiated_only_once_per_process: at
            .flag("canBeInstantiatedOnlyOncePerProcess")?,
        can_not_use_memory_management_functions: at.flag("canNotUseMemoryManagementFunctions")?,
        can_get_and_set_fmu_state: at.flag("canGetAndSetFMUstate")?,
        can_serialize_fmu_state: at.flag("canSerializeFMUstate")?,
        provides_directional_derivative: at.flag("providesDirectionalDerivative")?,
    })
}

pub(crate) fn read_unit(at: Attrs) -> Result<Unit, Error> {
    let (e, label) = (at.element, at.label);
    let name = at.required("name")?;
    let base_unit = match e.child("BaseUnit") {
        None => None,
        Some(b) => {
            let at = Attrs {
                element: b,
                label: &format!("{label} BaseUnit"),
            };
            let exponent = |attribute| Ok::<_, Error>(at.int(attribute)?.unwrap_or(0));
            Some(BaseUnit {
                kg: exponent("kg")?,
                m: exponent("m")?,
                s: exponent("s")?,
                a: exponent("A")?,
                k: exponent("K")?,
                mol: exponent("mol")?,
                cd: exponent("cd")?,
                rad: exponent("rad")?,
                factor: at.real("factor")?.unwrap_or(1.0),
                offset: at.real("offset")?.unwrap_or(0.0),
            })
        }
    };
    let display_units = read_all(e.children("DisplayUnit"), label, "DisplayUnit", |at| {
        Ok(DisplayUnit {
            name: at.required("name")?,
            factor: at.real("factor")?.unwrap_or(1.0),
            offset: at.real("offset")?.unwrap_or(0.0),
        })
    })?;
    Ok(Unit {
        name,
        base_unit,
        display_units,
    })
}

fn simple_type(type_at: Attrs) -> Result<SimpleType, Error> {
    let (e, label) = (type_at.element, type_at.label);
    let name = type_at.required("name")?;
    let t = e.type_element(label)?;
    let at = Attrs { element: t, label };
    let kind = match t.name.as_str() {
        "Real" => SimpleTypeKind::Real(real_attributes(&at, None)?),
        "Integer" => {
            let (quantity, min, max) = integer_type(&at, None)?;
            SimpleTypeKind::Integer { quantity, min, max }
        }
        "Boolean" => SimpleTypeKind::Boolean,
        "String" => SimpleTypeKind::String,
        _ => SimpleTypeKind::Enumeration {
            quantity: at.text("quantity"),
            items: read_all(t.children("Item"), label, "Item", |at| {
                Ok(EnumerationItem {
                    name: at.required("name")?,
                    value: at.int("value")?.ok_or(Error::MissingAttribute {
                        element: at.label.to_owned(),
                        attribute: "value",
                    })?,
                    description: at.text("description"),
                })
            })?,
        },
    };
    Ok(SimpleType {
        name,
        description: type_at.text("description"),
        kind,
    })
}

/// The attributes a Real shares with its declared type; each one the element lacks comes from
/// `base` (the declared type's, already checked to be Real).
fn real_attributes(at: &Attrs, base: Option<&SimpleTypeKind>) -> Result<RealAttributes, Error> {
    let base = match base {
        Some(SimpleTypeKind::Real(base)) => base.clone(),
        _ => RealAttributes::default(),
    };
    Ok(RealAttributes {
        quantity: at.text("quantity").or(base.quantity),
        unit: at.text("unit").or(base.unit),
        display_unit: at.text("displayUnit").or(base.display_unit),
        relative_quantity: at
            .boolean("relativeQuantity")?
            .unwrap_or(base.relative_quantity),
        min: at.real("min")?.or(base.min),
        max: at.real("max")?.or(base.max),
        nominal: at.real("nominal")?.or(base.nominal),
        unbounded: at.boolean("unbounded")?.unwrap_or(base.unbounded),
    })
}

/// `quantity`, `min` and `max` of an Integer, each inherited from `base` when absent.
type IntegerAttributes = (Option<String>, Option<i32>, Option<i32>);

fn integer_type(at: &Attrs, base: Option<&SimpleTypeKind>) -> Result<IntegerAttributes, Error> {
    let (quantity, min, max) = match base {
        Some(SimpleTypeKind::Integer { quantity, min, max }) => (quantity.clone(), *min, *max),
        _ => Default::default(),
    };
    Ok((
        at.text("quantity").or(quantity),
        at.int("min")?.or(min),
        at.int("max")?.or(max),
    ))
}

fn variable(at: Attrs, types: &[SimpleType]) -> Result<ScalarVariable, Error> {
    let (e, label) = (at.element, at.label);
    let name = at.required("name")?;
    Ok(ScalarVariable {
        value_reference: at.required_uint("valueReference")?,
        description: at.text("description"),
        causality: at
            .keyword("causality", Causality::ALL, Causality::as_str)?
            .unwrap_or(Causality::Local),
        variability: at
            .keyword("variability", Variability::ALL, Variability::as_str)?
            .unwrap_or(Variability::Continuous),
        initial: at.keyword("initial", Initial::ALL, Initial::as_str)?,
        kind: kind(e.type_element(label)?, label, &name, types)?,
        name,
    })
}

fn kind(
    t: &Element,
    label: &str,
    variable: &str,
    types: &[SimpleType],
) -> Result<VariableKind, Error> {
    let at = Attrs { element: t, label };
    let declared_type = at.text("declaredType");
    let base = match &declared_type {
        None => None,
        Some(name) => {
            let simple = types.iter().find(|s| &s.name == name).ok_or_else(|| {
                Error::UnknownDeclaredType {
                    variable: variable.to_owned(),
                    declared_type: name.clone(),
                }
            })?;
            if simple.kind.type_name() != t.name {
                return Err(Error::DeclaredTypeMismatch {
                    variable: variable.to_owned(),
                    declared_type: name.clone(),
                    variable_type: TYPE_ELEMENTS
                        .into_iter()
                        .find(|n| *n == t.name)
                        .expect("a type element"),
                    declared: simple.kind.type_name(),
                });
            }
            Some(&simple.kind)
        }
    };
    Ok(match t.name.as_str() {
        "Real" => VariableKind::Real {
            declared_type,
            attributes: real_attributes(&at, base)?,
            start: at.real("start")?,
            derivative: at.uint("derivative")?,
            reinit: at.flag("reinit")?,
        },
        "Integer" => {
            let (quantity, min, max) = integer_type(&at, base)?;
            VariableKind::Integer {
                declared_type,
                quantity,
                min,
                max,
                start: at.int("start")?,
            }
        }
        "Boolean" => VariableKind::Boolean {
            declared_type,
            start: at.boolean("start")?,
        },
        "String" => VariableKind::String {
            declared_type,
            start: at.text("start"),
        },
        _ => {
            let quantity = match base {
                Some(SimpleTypeKind::Enumeration { quantity, .. }) => quantity.clone(),
                _ => None,
            };
            VariableKind::Enumeration {
                declared_type: declared_type.ok_or_else(|| Error::MissingAttribute {
                    element: label.to_owned(),
                    attribute: "declaredType",
                })?,
                quantity: at.text("quantity").or(quantity),
                min: at.int("min")?,
                max: at.int("max")?,
                start: at.int("start")?,
            }
        }
    })
}

fn model_structure(e: &Element) -> Result<ModelStructure, Error> {
    let list = |section: &'static str| {
        e.items(section, "Unknown")
            .enumerate()
            .map(|(i, u)| unknown(u, &format!("ModelStructure/{section} Unknown #{}", i + 1)))
            .collect::<Result<Vec<_>, _>>()
    };
    Ok(ModelStructure {
        outputs: list("Outputs")?,
        derivatives: list("Derivatives")?,
        initial_unknowns: list("InitialUnknowns")?,
    })
}

fn unknown(e: &Element, label: &str) -> Result<Unknown, Error> {
    let at = Attrs { element: e, label };
    Ok(Unknown {
        index: at.required_uint("index")?,
        dependencies: at.parsed(
            "dependencies",
            || "a space-separated list of unsigned integers".to_owned(),
            |s| s.split_whitespace().map(|d| d.parse().ok()).collect(),
        )?,
    })
}
