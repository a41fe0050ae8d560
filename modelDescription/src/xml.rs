//! The XML writer: borrowed mirror structs whose field order is the XSD element order, with every
//! number already formatted so that quick-xml only has to escape and nest.

use serde::Serialize;

use crate::names::illegal_xml_char;
use crate::{
    BaseUnit, Category, CoSimulation, DefaultExperiment, EnumerationItem, Error, ModelDescription,
    ModelStructure, RealAttributes, ScalarVariable, SimpleType, SimpleTypeKind, Unit, Unknown,
    VariableKind,
};

const DECLARATION: &str = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

pub(crate) fn to_xml(md: &ModelDescription) -> Result<String, Error> {
    let root = Root::new(md)?;
    let mut out = String::from(DECLARATION);
    let mut ser = quick_xml::se::Serializer::new(&mut out);
    ser.indent(' ', 2);
    root.serialize(ser)?;
    out.push('\n');
    Ok(out)
}

/// Shortest text that parses back to the same bits (`{:?}` switches to exponent form for very
/// large and small magnitudes, which `xs:double` accepts).
pub(crate) fn real(value: f64, location: impl FnOnce() -> String) -> Result<String, Error> {
    if value.is_finite() {
        Ok(format!("{value:?}"))
    } else {
        Err(Error::NonFinite {
            location: location(),
            value,
        })
    }
}

fn opt_real(
    value: Option<f64>,
    location: impl FnOnce() -> String,
) -> Result<Option<String>, Error> {
    value.map(|v| real(v, location)).transpose()
}

fn text(s: &str, location: impl FnOnce() -> String) -> Result<&str, Error> {
    match illegal_xml_char(s) {
        None => Ok(s),
        Some(character) => Err(Error::IllegalCharacter {
            location: location(),
            character,
        }),
    }
}

fn opt_text(s: Option<&String>, location: impl FnOnce() -> String) -> Result<Option<&str>, Error> {
    s.map(|s| text(s, location)).transpose()
}

fn skip_zero(x: &i32) -> bool {
    *x == 0
}

fn is_false(x: &bool) -> bool {
    !*x
}

/// Builds a list section, or `None` when it is empty so the element is left out.
fn section<'a, T, X>(
    items: &'a [T],
    new: impl Fn(&'a T) -> Result<X, Error>,
) -> Result<Option<Vec<X>>, Error> {
    if items.is_empty() {
        return Ok(None);
    }
    items.iter().map(new).collect::<Result<_, _>>().map(Some)
}

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct Root<'a> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'a str,
    #[serde(rename = "@guid")]
    guid: &'a str,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    description: Option<&'a str>,
    #[serde(rename = "@author", skip_serializing_if = "Option::is_none")]
    author: Option<&'a str>,
    #[serde(rename = "@version", skip_serializing_if = "Option::is_none")]
    version: Option<&'a str>,
    #[serde(rename = "@generationTool", skip_serializing_if = "Option::is_none")]
    generation_tool: Option<&'a str>,
    #[serde(
        rename = "@generationDateAndTime",
        skip_serializing_if = "Option::is_none"
    )]
    generation_date_and_time: Option<&'a str>,
    #[serde(rename = "@variableNamingConvention")]
    variable_naming_convention: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    number_of_event_indicators: u32,
    #[serde(rename = "ModelExchange", skip_serializing_if = "Option::is_none")]
    model_exchange: Option<ModelExchangeXml<'a>>,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulationXml<'a>,
    #[serde(rename = "UnitDefinitions", skip_serializing_if = "Option::is_none")]
    unit_definitions: Option<UnitDefinitionsXml<'a>>,
    #[serde(rename = "TypeDefinitions", skip_serializing_if = "Option::is_none")]
    type_definitions: Option<TypeDefinitionsXml<'a>>,
    #[serde(rename = "LogCategories", skip_serializing_if = "Option::is_none")]
    log_categories: Option<LogCategoriesXml<'a>>,
    #[serde(rename = "DefaultExperiment", skip_serializing_if = "Option::is_none")]
    default_experiment: Option<DefaultExperimentXml>,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariablesXml<'a>,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructureXml,
}

impl<'a> Root<'a> {
    fn new(md: &'a ModelDescription) -> Result<Self, Error> {
        let attr = |name: &'static str| move || format!("fmiModelDescription attribute {name}");
        Ok(Root {
            fmi_version: "2.0",
            model_name: text(&md.model_name, attr("modelName"))?,
            guid: text(&md.guid, attr("guid"))?,
            description: opt_text(md.description.as_ref(), attr("description"))?,
            author: opt_text(md.author.as_ref(), attr("author"))?,
            version: opt_text(md.version.as_ref(), attr("version"))?,
            generation_tool: opt_text(md.generation_tool.as_ref(), attr("generationTool"))?,
            generation_date_and_time: opt_text(
                md.generation_date_and_time.as_ref(),
                attr("generationDateAndTime"),
            )?,
            variable_naming_convention: md.variable_naming_convention.as_str(),
            number_of_event_indicators: md.number_of_event_indicators,
            model_exchange: md
                .model_exchange
                .as_ref()
                .map(|me| {
                    Ok::<_, Error>(ModelExchangeXml {
                        model_identifier: text(&me.model_identifier, || {
                            "ModelExchange attribute modelIdentifier".to_owned()
                        })?,
                    })
                })
                .transpose()?,
            co_simulation: CoSimulationXml::new(&md.co_simulation)?,
            unit_definitions: section(&md.unit_definitions, UnitXml::new)?
                .map(|units| UnitDefinitionsXml { units }),
            type_definitions: section(&md.type_definitions, SimpleTypeXml::new)?
                .map(|types| TypeDefinitionsXml { types }),
            log_categories: section(&md.log_categories, CategoryXml::new)?
                .map(|categories| LogCategoriesXml { categories }),
            default_experiment: md
                .default_experiment
                .as_ref()
                .map(DefaultExperimentXml::new)
                .transpose()?,
            model_variables: ModelVariablesXml {
                variables: md
                    .model_variables
                    .iter()
                    .map(ScalarVariableXml::new)
                    .collect::<Result<_, _>>()?,
            },
            model_structure: ModelStructureXml::new(&md.model_structure),
        })
    }
}

#[derive(Serialize)]
struct ModelExchangeXml<'a> {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'a str,
}

#[derive(Serialize)]
struct CoSimulationXml<'a> {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs")]
    can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    provides_directional_derivative: bool,
}

impl<'a> CoSimulationXml<'a> {
    fn new(cs: &'a CoSimulation) -> Result<Self, Error> {
        Ok(CoSimulationXml {
            model_identifier: text(&cs.model_identifier, || {
                "CoSimulation attribute modelIdentifier".to_owned()
            })?,
            needs_execution_tool: cs.needs_execution_tool,
            can_handle_variable_communication_step_size: cs
                .can_handle_variable_communication_step_size,
            can_interpolate_inputs: cs.can_interpolate_inputs,
            max_output_derivative_order: cs.max_output_derivative_order,
            can_run_asynchronuously: cs.can_run_asynchronuously,
            can_be_instantiated_only_once_per_process: cs.can_be_instantiated_only_once_per_process,
            can_not_use_memory_management_functions: cs.can_not_use_memory_management_functions,
            can_get_and_set_fmu_state: cs.can_get_and_set_fmu_state,
            can_serialize_fmu_state: cs.can_serialize_fmu_state,
            provides_directional_derivative: cs.provides_directional_derivative,
        })
    }
}

#[derive(Serialize)]
struct UnitDefinitionsXml<'a> {
    #[serde(rename = "Unit")]
    units: Vec<UnitXml<'a>>,
}

#[derive(Serialize)]
struct UnitXml<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "BaseUnit", skip_serializing_if = "Option::is_none")]
    base_unit: Option<BaseUnitXml>,
    #[serde(rename = "DisplayUnit")]
    display_units: Vec<DisplayUnitXml<'a>>,
}

impl<'a> UnitXml<'a> {
    fn new(u: &'a Unit) -> Result<Self, Error> {
        let here = |what: &str| format!("unit \"{}\" {what}", u.name);
        Ok(UnitXml {
            name: text(&u.name, || here("name"))?,
            base_unit: u
                .base_unit
                .as_ref()
                .map(|b| BaseUnitXml::new(b, || here("BaseUnit")))
                .transpose()?,
            display_units: u
                .display_units
                .iter()
                .map(|d| {
                    let at = || here(&format!("DisplayUnit \"{}\"", d.name));
                    Ok(DisplayUnitXml {
                        name: text(&d.name, at)?,
                        factor: default_omitted(d.factor, 1.0, at)?,
                        offset: default_omitted(d.offset, 0.0, at)?,
                    })
                })
                .collect::<Result<_, Error>>()?,
        })
    }
}

/// `None` when `value` equals the XSD default, so the attribute can be left out.
fn default_omitted(
    value: f64,
    default: f64,
    location: impl FnOnce() -> String,
) -> Result<Option<String>, Error> {
    if value == default {
        Ok(None)
    } else {
        real(value, location).map(Some)
    }
}

#[derive(Serialize)]
struct BaseUnitXml {
    #[serde(rename = "@kg", skip_serializing_if = "skip_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "skip_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "skip_zero")]
    s: i32,
    #[serde(rename = "@A", skip_serializing_if = "skip_zero")]
    a: i32,
    #[serde(rename = "@K", skip_serializing_if = "skip_zero")]
    k: i32,
    #[serde(rename = "@mol", skip_serializing_if = "skip_zero")]
    mol: i32,
    #[serde(rename = "@cd", skip_serializing_if = "skip_zero")]
    cd: i32,
    #[serde(rename = "@rad", skip_serializing_if = "skip_zero")]
    rad: i32,
    #[serde(rename = "@factor", skip_serializing_if = "Option::is_none")]
    factor: Option<String>,
    #[serde(rename = "@offset", skip_serializing_if = "Option::is_none")]
    offset: Option<String>,
}

impl BaseUnitXml {
    fn new(b: &BaseUnit, location: impl Fn() -> String) -> Result<Self, Error> {
        Ok(BaseUnitXml {
            kg: b.kg,
            m: b.m,
            s: b.s,
            a: b.a,
            k: b.k,
            mol: b.mol,
            cd: b.cd,
            rad: b.rad,
            factor: default_omitted(b.factor, 1.0, &location)?,
            offset: default_omitted(b.offset, 0.0, &location)?,
        })
    }
}

#[derive(Serialize)]
struct DisplayUnitXml<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@factor", skip_serializing_if = "Option::is_none")]
    factor: Option<String>,
    #[serde(rename = "@offset", skip_serializing_if = "Option::is_none")]
    offset: Option<String>,
}

#[derive(Serialize)]
struct TypeDefinitionsXml<'a> {
    #[serde(rename = "SimpleType")]
    types: Vec<SimpleTypeXml<'a>>,
}

#[derive(Serialize)]
struct SimpleTypeXml<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    description: Option<&'a str>,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none")]
    real: Option<RealXml<'a>>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none")]
    integer: Option<IntegerXml<'a>>,
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none")]
    boolean: Option<BooleanXml<'a>>,
    #[serde(rename = "String", skip_serializing_if = "Option::is_none")]
    string: Option<StringXml<'a>>,
    #[serde(rename = "Enumeration", skip_serializing_if = "Option::is_none")]
    enumeration: Option<EnumerationTypeXml<'a>>,
}

#[derive(Serialize)]
struct EnumerationTypeXml<'a> {
    #[serde(rename = "@quantity", skip_serializing_if = "Option::is_none")]
    quantity: Option<&'a str>,
    #[serde(rename = "Item")]
    items: Vec<ItemXml<'a>>,
}

#[derive(Serialize)]
struct ItemXml<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@value")]
    value: i32,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    description: Option<&'a str>,
}

impl<'a> SimpleTypeXml<'a> {
    fn new(t: &'a SimpleType) -> Result<Self, Error> {
        let attr =
            |name: &'static str| move || format!("SimpleType \"{}\" attribute {name}", t.name);
        let mut st = SimpleTypeXml {
            name: text(&t.name, attr("name"))?,
            description: opt_text(t.description.as_ref(), attr("description"))?,
            real: None,
            integer: None,
            boolean: None,
            string: None,
            enumeration: None,
        };
        match &t.kind {
            SimpleTypeKind::Real(attributes) => {
                st.real = Some(RealXml::attributes(attributes, attr)?);
            }
            SimpleTypeKind::Integer { quantity, min, max } => {
                st.integer = Some(IntegerXml {
                    quantity: opt_text(quantity.as_ref(), attr("quantity"))?,
                    min: *min,
                    max: *max,
                    ..IntegerXml::default()
                });
            }
            SimpleTypeKind::Boolean => st.boolean = Some(BooleanXml::default()),
            SimpleTypeKind::String => st.string = Some(StringXml::default()),
            SimpleTypeKind::Enumeration { quantity, items } => {
                let item = |i: &'a EnumerationItem| {
                    let at = || format!("SimpleType \"{}\" item \"{}\"", t.name, i.name);
                    Ok(ItemXml {
                        name: text(&i.name, at)?,
                        value: i.value,
                        description: opt_text(i.description.as_ref(), at)?,
                    })
                };
                st.enumeration = Some(EnumerationTypeXml {
                    quantity: opt_text(quantity.as_ref(), attr("quantity"))?,
                    items: items.iter().map(item).collect::<Result<_, Error>>()?,
                });
            }
        }
        Ok(st)
    }
}

#[derive(Serialize)]
struct LogCategoriesXml<'a> {
    #[serde(rename = "Category")]
    categories: Vec<CategoryXml<'a>>,
}

#[derive(Serialize)]
struct CategoryXml<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    description: Option<&'a str>,
}

impl<'a> CategoryXml<'a> {
    fn new(c: &'a Category) -> Result<Self, Error> {
        let here = || format!("log category \"{}\"", c.name);
        Ok(CategoryXml {
            name: text(&c.name, here)?,
            description: opt_text(c.description.as_ref(), here)?,
        })
    }
}

#[derive(Serialize)]
struct DefaultExperimentXml {
    #[serde(rename = "@startTime", skip_serializing_if = "Option::is_none")]
    start_time: Option<String>,
    #[serde(rename = "@stopTime", skip_serializing_if = "Option::is_none")]
    stop_time: Option<String>,
    #[serde(rename = "@tolerance", skip_serializing_if = "Option::is_none")]
    tolerance: Option<String>,
    #[serde(rename = "@stepSize", skip_serializing_if = "Option::is_none")]
    step_size: Option<String>,
}

impl DefaultExperimentXml {
    fn new(e: &DefaultExperiment) -> Result<Self, Error> {
        let attr = |name: &'static str| move || format!("DefaultExperiment attribute {name}");
        Ok(DefaultExperimentXml {
            start_time: opt_real(e.start_time, attr("startTime"))?,
            stop_time: opt_real(e.stop_time, attr("stopTime"))?,
            tolerance: opt_real(e.tolerance, attr("tolerance"))?,
            step_size: opt_real(e.step_size, attr("stepSize"))?,
        })
    }
}

#[derive(Serialize)]
struct ModelVariablesXml<'a> {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariableXml<'a>>,
}

#[derive(Serialize)]
struct ScalarVariableXml<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    description: Option<&'a str>,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none")]
    real: Option<RealXml<'a>>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none")]
    integer: Option<IntegerXml<'a>>,
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none")]
    boolean: Option<BooleanXml<'a>>,
    #[serde(rename = "String", skip_serializing_if = "Option::is_none")]
    string: Option<StringXml<'a>>,
    #[serde(rename = "Enumeration", skip_serializing_if = "Option::is_none")]
    enumeration: Option<IntegerXml<'a>>,
}

/// `<Real>` of a variable or (without start, derivative and reinit) of a SimpleType.
#[derive(Serialize, Default)]
struct RealXml<'a> {
    #[serde(rename = "@declaredType", skip_serializing_if = "Option::is_none")]
    declared_type: Option<&'a str>,
    #[serde(rename = "@quantity", skip_serializing_if = "Option::is_none")]
    quantity: Option<&'a str>,
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'a str>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<&'a str>,
    #[serde(rename = "@relativeQuantity", skip_serializing_if = "is_false")]
    relative_quantity: bool,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@nominal", skip_serializing_if = "Option::is_none")]
    nominal: Option<String>,
    #[serde(rename = "@unbounded", skip_serializing_if = "is_false")]
    unbounded: bool,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none")]
    derivative: Option<u32>,
    #[serde(rename = "@reinit", skip_serializing_if = "is_false")]
    reinit: bool,
}

impl<'a> RealXml<'a> {
    /// The [`RealAttributes`] a variable shares with a SimpleType; `attr` names where an
    /// attribute is, for the error of one that cannot be written.
    fn attributes<F: FnOnce() -> String>(
        a: &'a RealAttributes,
        attr: impl Fn(&'static str) -> F,
    ) -> Result<Self, Error> {
        Ok(RealXml {
            quantity: opt_text(a.quantity.as_ref(), attr("quantity"))?,
            unit: opt_text(a.unit.as_ref(), attr("unit"))?,
            display_unit: opt_text(a.display_unit.as_ref(), attr("displayUnit"))?,
            relative_quantity: a.relative_quantity,
            min: opt_real(a.min, attr("min"))?,
            max: opt_real(a.max, attr("max"))?,
            nominal: opt_real(a.nominal, attr("nominal"))?,
            unbounded: a.unbounded,
            ..RealXml::default()
        })
    }
}

/// `<Integer>` or `<Enumeration>` of a variable, or `<Integer>` of a SimpleType.
#[derive(Serialize, Default)]
struct IntegerXml<'a> {
    #[serde(rename = "@declaredType", skip_serializing_if = "Option::is_none")]
    declared_type: Option<&'a str>,
    #[serde(rename = "@quantity", skip_serializing_if = "Option::is_none")]
    quantity: Option<&'a str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<i32>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<i32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<i32>,
}

#[derive(Serialize, Default)]
struct BooleanXml<'a> {
    #[serde(rename = "@declaredType", skip_serializing_if = "Option::is_none")]
    declared_type: Option<&'a str>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<bool>,
}

#[derive(Serialize, Default)]
struct StringXml<'a> {
    #[serde(rename = "@declaredType", skip_serializing_if = "Option::is_none")]
    declared_type: Option<&'a str>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<&'a str>,
}

impl<'a> ScalarVariableXml<'a> {
    fn new(v: &'a ScalarVariable) -> Result<Self, Error> {
        let attr = |name: &'static str| move || format!("variable \"{}\" attribute {name}", v.name);
        let mut sv = ScalarVariableXml {
            name: text(&v.name, attr("name"))?,
            value_reference: v.value_reference,
            description: opt_text(v.description.as_ref(), attr("description"))?,
            causality: v.causality.as_str(),
            variability: v.variability.as_str(),
            initial: v.initial.map(|i| i.as_str()),
            real: None,
            integer: None,
            boolean: None,
            string: None,
            enumeration: None,
        };
        let declared =
            |declared_type: Option<&'a String>| opt_text(declared_type, attr("declaredType"));
        match &v.kind {
            VariableKind::Real {
                declared_type,
                attributes,
                start,
                derivative,
                reinit,
            } => {
                // In the order of the attributes, so that the first bad one is named.
                let declared_type = declared(declared_type.as_ref())?;
                let mut real = RealXml::attributes(attributes, attr)?;
                real.declared_type = declared_type;
                real.start = opt_real(*start, attr("start"))?;
                real.derivative = *derivative;
                real.reinit = *reinit;
                sv.real = Some(real);
            }
            VariableKind::Integer {
                declared_type,
                quantity,
                min,
                max,
                start,
            } => {
                sv.integer = Some(IntegerXml {
                    declared_type: declared(declared_type.as_ref())?,
                    quantity: opt_text(quantity.as_ref(), attr("quantity"))?,
                    min: *min,
                    max: *max,
                    start: *start,
                });
            }
            VariableKind::Enumeration {
                declared_type,
                quantity,
                min,
                max,
                start,
            } => {
                sv.enumeration = Some(IntegerXml {
                    declared_type: declared(Some(declared_type))?,
                    quantity: opt_text(quantity.as_ref(), attr("quantity"))?,
                    min: *min,
                    max: *max,
                    start: *start,
                });
            }
            VariableKind::Boolean {
                declared_type,
                start,
            } => {
                sv.boolean = Some(BooleanXml {
                    declared_type: declared(declared_type.as_ref())?,
                    start: *start,
                });
            }
            VariableKind::String {
                declared_type,
                start,
            } => {
                sv.string = Some(StringXml {
                    declared_type: declared(declared_type.as_ref())?,
                    start: opt_text(start.as_ref(), attr("start"))?,
                });
            }
        }
        Ok(sv)
    }
}

#[derive(Serialize)]
struct ModelStructureXml {
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none")]
    outputs: Option<UnknownsXml>,
    #[serde(rename = "Derivatives", skip_serializing_if = "Option::is_none")]
    derivatives: Option<UnknownsXml>,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Option::is_none")]
    initial_unknowns: Option<UnknownsXml>,
}

#[derive(Serialize)]
struct UnknownsXml {
    #[serde(rename = "Unknown")]
    unknowns: Vec<UnknownXml>,
}

#[derive(Serialize)]
struct UnknownXml {
    #[serde(rename = "@index")]
    index: u32,
    /// Space-separated; an empty string means "depends on no known".
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

impl ModelStructureXml {
    fn new(ms: &ModelStructure) -> Self {
        let list = |unknowns: &[Unknown]| {
            if unknowns.is_empty() {
                return None;
            }
            let unknowns = unknowns
                .iter()
                .map(|u| UnknownXml {
                    index: u.index,
                    dependencies: u.dependencies.as_ref().map(|deps| {
                        deps.iter()
                            .map(u32::to_string)
                            .collect::<Vec<_>>()
                            .join(" ")
                    }),
                })
                .collect();
            Some(UnknownsXml { unknowns })
        };
        ModelStructureXml {
            outputs: list(&ms.outputs),
            derivatives: list(&ms.derivatives),
            initial_unknowns: list(&ms.initial_unknowns),
        }
    }
}
