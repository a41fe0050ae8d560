//! The static consistency rules of FMI 2.0.4 §2.2 (those fmpy 0.3.32 checks and the rest of
//! §2.2.7/§2.2.8 that need no model evaluation). Each message names what it concerns.

use std::collections::HashMap;
use std::collections::HashSet;

use crate::initial::invalid_reason;
use crate::names::{
    illegal_xml_char, is_c_identifier, is_date_time, is_normalized_string, is_structured_name,
};
use crate::structure::{is_derivative, is_initial_unknown};
use crate::{
    Causality, Error, Initial, ModelDescription, RealAttributes, ScalarVariable, SimpleTypeKind,
    Unknown, VariableKind, VariableNamingConvention, allowed_initials, is_valid_combination,
};

pub(crate) fn problems(md: &ModelDescription) -> Vec<String> {
    let mut p = Vec::new();
    header(md, &mut p);
    units(md, &mut p);
    type_definitions(md, &mut p);
    log_categories(md, &mut p);
    default_experiment(md, &mut p);
    variables(md, &mut p);
    model_structure(md, &mut p);
    p
}

fn variable_label(v: &ScalarVariable) -> String {
    format!("variable \"{}\"", v.name)
}

fn check_xml_chars(p: &mut Vec<String>, location: &str, s: &str) {
    if let Some(character) = illegal_xml_char(s) {
        p.push(
            Error::IllegalCharacter {
                location: location.to_owned(),
                character,
            }
            .to_string(),
        );
    }
}

/// For attributes of type `xs:normalizedString`, which XML Schema validation checks.
fn check_token(p: &mut Vec<String>, location: &str, s: &str) {
    check_xml_chars(p, location, s);
    if !is_normalized_string(s) {
        p.push(format!(
            "{location}: must not contain tab, line feed or carriage return"
        ));
    }
}

fn check_finite(p: &mut Vec<String>, location: &str, attribute: &str, value: Option<f64>) {
    if let Some(x) = value.filter(|x| !x.is_finite()) {
        p.push(format!(
            "{location}: {attribute}={x} is not a finite number"
        ));
    }
}

fn header(md: &ModelDescription, p: &mut Vec<String>) {
    const ROOT: &str = "fmiModelDescription";
    if md.model_name.is_empty() {
        p.push(format!("{ROOT}: modelName is empty"));
    }
    check_xml_chars(p, &format!("{ROOT} modelName"), &md.model_name);
    if md.guid.is_empty() {
        p.push(format!("{ROOT}: guid is empty"));
    }
    check_token(p, &format!("{ROOT} guid"), &md.guid);
    for (name, value) in [("description", &md.description), ("author", &md.author)] {
        if let Some(s) = value {
            check_xml_chars(p, &format!("{ROOT} {name}"), s);
        }
    }
    for (name, value) in [
        ("version", &md.version),
        ("generationTool", &md.generation_tool),
    ] {
        if let Some(s) = value {
            check_token(p, &format!("{ROOT} {name}"), s);
        }
    }
    if let Some(t) = md
        .generation_date_and_time
        .as_ref()
        .filter(|t| !is_date_time(t))
    {
        p.push(format!(
            "{ROOT}: generationDateAndTime {t:?} is not an xs:dateTime (e.g. 2024-05-01T12:00:00Z)"
        ));
    }
    let id = &md.co_simulation.model_identifier;
    if !is_c_identifier(id) {
        p.push(format!(
            "CoSimulation: modelIdentifier {id:?} is not a C identifier (it prefixes the exported functions and names the binary)"
        ));
    }
    if md.model_variables.is_empty() {
        p.push("ModelVariables: the XSD requires at least one ScalarVariable".to_owned());
    }
}

fn units(md: &ModelDescription, p: &mut Vec<String>) {
    let mut names = HashSet::new();
    for u in &md.unit_definitions {
        let label = format!("unit \"{}\"", u.name);
        if u.name.is_empty() {
            p.push("UnitDefinitions: a unit has an empty name".to_owned());
        }
        check_token(p, &label, &u.name);
        if !names.insert(u.name.as_str()) {
            p.push(format!("{label}: defined more than once"));
        }
        if let Some(b) = &u.base_unit {
            if !b.factor.is_finite() || b.factor == 0.0 {
                p.push(format!(
                    "{label}: BaseUnit factor={} must be finite and non-zero",
                    b.factor
                ));
            }
            check_finite(p, &label, "BaseUnit offset", Some(b.offset));
        }
        let mut display_names = HashSet::new();
        for d in &u.display_units {
            let label = format!("{label} display unit \"{}\"", d.name);
            if d.name.is_empty() {
                p.push(format!("{label}: empty name"));
            }
            check_token(p, &label, &d.name);
            if !display_names.insert(d.name.as_str()) {
                p.push(format!("{label}: defined more than once"));
            }
            if !d.factor.is_finite() || d.factor == 0.0 {
                p.push(format!(
                    "{label}: factor={} must be finite and non-zero",
                    d.factor
                ));
            }
            check_finite(p, &label, "offset", Some(d.offset));
        }
    }
}

fn type_definitions(md: &ModelDescription, p: &mut Vec<String>) {
    let mut names = HashSet::new();
    for t in &md.type_definitions {
        let label = format!("SimpleType \"{}\"", t.name);
        if t.name.is_empty() {
            p.push("TypeDefinitions: a SimpleType has an empty name".to_owned());
        }
        check_token(p, &label, &t.name);
        if !names.insert(t.name.as_str()) {
            p.push(format!("{label}: defined more than once"));
        }
        if let SimpleTypeKind::Enumeration { items, .. } = &t.kind
            && items.is_empty()
        {
            p.push(format!("{label}: an Enumeration needs at least one Item"));
        }
    }
}

fn log_categories(md: &ModelDescription, p: &mut Vec<String>) {
    let mut names = HashSet::new();
    for c in &md.log_categories {
        let label = format!("log category \"{}\"", c.name);
        if c.name.is_empty() {
            p.push("LogCategories: a category has an empty name".to_owned());
        }
        check_token(p, &label, &c.name);
        if let Some(d) = &c.description {
            check_xml_chars(p, &label, d);
        }
        if !names.insert(c.name.as_str()) {
            p.push(format!("{label}: defined more than once"));
        }
    }
}

fn default_experiment(md: &ModelDescription, p: &mut Vec<String>) {
    let Some(e) = &md.default_experiment else {
        return;
    };
    const DE: &str = "DefaultExperiment";
    check_finite(p, DE, "startTime", e.start_time);
    check_finite(p, DE, "stopTime", e.stop_time);
    check_finite(p, DE, "tolerance", e.tolerance);
    check_finite(p, DE, "stepSize", e.step_size);
    match (e.start_time, e.stop_time) {
        (Some(start), Some(stop)) if stop <= start => p.push(format!(
            "{DE}: stopTime={stop:?} must be greater than startTime={start:?}"
        )),
        _ => {}
    }
    if let Some(t) = e.tolerance.filter(|t| *t <= 0.0) {
        p.push(format!("{DE}: tolerance={t:?} must be positive"));
    }
    if let Some(h) = e.step_size.filter(|h| *h <= 0.0) {
        p.push(format!("{DE}: stepSize={h:?} must be positive"));
    }
}

fn variables(md: &ModelDescription, p: &mut Vec<String>) {
    let mut names: HashMap<&str, usize> = HashMap::new();
    let mut references: HashMap<(&str, u32), &str> = HashMap::new();
    let mut independent: Option<&str> = None;

    for (i, v) in md.model_variables.iter().enumerate() {
        let label = variable_label(v);
        if v.name.is_empty() {
            p.push(format!(
                "variable #{} (valueReference {}): name is empty",
                i + 1,
                v.value_reference
            ));
        } else if md.variable_naming_convention == VariableNamingConvention::Structured
            && !is_structured_name(&v.name)
        {
            p.push(format!(
                "{label}: not a legal name under variableNamingConvention=\"structured\""
            ));
        }
        check_xml_chars(p, &label, &v.name);
        if let Some(d) = &v.description {
            check_xml_chars(p, &format!("{label} description"), d);
        }
        if let Some(first) = names.insert(&v.name, i + 1) {
            p.push(format!(
                "{label}: name is not unique (also variable #{first})"
            ));
        }
        let type_name = v.kind.value_type_name();
        if let Some(other) = references.insert((type_name, v.value_reference), &v.name) {
            p.push(format!(
                "{label}: valueReference {} is already used by {type_name} variable \"{other}\"",
                v.value_reference
            ));
        }
        if v.causality == Causality::Independent {
            if let Some(first) = independent {
                p.push(format!(
                    "{label}: only one variable may be independent (\"{first}\" already is)"
                ));
            }
            independent = Some(&v.name);
        }
        causality_variability_initial(v, &label, p);
        kind(md, v, &label, p);
    }
}

fn causality_variability_initial(v: &ScalarVariable, label: &str, p: &mut Vec<String>) {
    let (c, var) = (v.causality, v.variability);
    if let Some(reason) = invalid_reason(c, var) {
        p.push(format!(
            "{label}: causality=\"{c}\" with variability=\"{var}\" is not allowed ({reason})"
        ));
    }

    let allowed = allowed_initials(c, var);
    let misplaced = v
        .initial
        .filter(|i| is_valid_combination(c, var) && !allowed.contains(i));
    if let Some(initial) = misplaced {
        if allowed.is_empty() {
            p.push(format!(
                "{label}: initial=\"{initial}\" given, but causality=\"{c}\" takes no initial attribute"
            ));
        } else {
            let allowed: Vec<_> = allowed.iter().map(|i| i.as_str()).collect();
            p.push(format!(
                "{label}: initial=\"{initial}\" is not allowed for causality=\"{c}\", variability=\"{var}\" (allowed: {})",
                allowed.join(", ")
            ));
        }
    }

    let has_start = v.kind.has_start();
    let initial = v.effective_initial();
    match (c, initial) {
        (Causality::Independent, _) if has_start => p.push(format!(
            "{label}: causality=\"independent\" must not have a start value"
        )),
        (Causality::Independent, _) => {}
        (Causality::Input | Causality::Parameter, _) if !has_start => {
            p.push(format!("{label}: causality=\"{c}\" requires a start value"))
        }
        (_, Some(i @ (Initial::Exact | Initial::Approx))) if !has_start => {
            p.push(format!("{label}: initial=\"{i}\" requires a start value"))
        }
        (_, Some(Initial::Calculated)) if has_start => p.push(format!(
            "{label}: initial=\"calculated\"{} must not have a start value",
            if v.initial.is_none() {
                " (the default)"
            } else {
                ""
            }
        )),
        _ => {}
    }
}

fn kind(md: &ModelDescription, v: &ScalarVariable, label: &str, p: &mut Vec<String>) {
    let type_name = v.kind.type_name();
    if v.variability == crate::Variability::Continuous
        && !matches!(v.kind, VariableKind::Real { .. })
    {
        p.push(format!(
            "{label}: {type_name} variables cannot be continuous (use discrete)"
        ));
    }
    if v.causality == Causality::Independent && !matches!(v.kind, VariableKind::Real { .. }) {
        p.push(format!(
            "{label}: the independent variable must be Real, not {type_name}"
        ));
    }
    if let Some(d) = v.kind.declared_type() {
        match md.simple_type(d) {
            None => p.push(format!(
                "{label}: declaredType \"{d}\" is not defined in TypeDefinitions"
            )),
            Some(t) if t.kind.type_name() != type_name => p.push(format!(
                "{label}: declaredType \"{d}\" is a {} type, not {type_name}",
                t.kind.type_name()
            )),
            Some(_) => {}
        }
    }
    match &v.kind {
        VariableKind::Real {
            attributes:
                RealAttributes {
                    unit,
                    display_unit,
                    min,
                    max,
                    nominal,
                    ..
                },
            start,
            derivative,
            ..
        } => {
            for (name, value) in [
                ("min", min),
                ("max", max),
                ("nominal", nominal),
                ("start", start),
            ] {
                check_finite(p, label, name, *value);
            }
            bounds(label, *min, *max, *start, p);
            if let Some(n) = nominal.filter(|n| *n <= 0.0) {
                p.push(format!("{label}: nominal={n:?} must be positive"));
            }
            real_units(md, label, unit.as_deref(), display_unit.as_deref(), p);
            if let Some(d) = *derivative {
                match lookup(&md.model_variables, d) {
                    None => p.push(format!(
                        "{label}: derivative={d} is out of range 1..={}",
                        md.model_variables.len()
                    )),
                    Some(state) if !matches!(state.kind, VariableKind::Real { .. }) => p.push(
                        format!("{label}: derivative={d} refers to a non-Real variable"),
                    ),
                    Some(_) => {}
                }
            }
        }
        VariableKind::Integer {
            min, max, start, ..
        }
        | VariableKind::Enumeration {
            min, max, start, ..
        } => bounds(label, *min, *max, *start, p),
        VariableKind::Boolean { .. } => {}
        VariableKind::String { start, .. } => {
            if let Some(s) = start {
                check_xml_chars(p, &format!("{label} start"), s);
            }
        }
    }
}

fn bounds<T: PartialOrd + std::fmt::Debug + Copy>(
    label: &str,
    min: Option<T>,
    max: Option<T>,
    start: Option<T>,
    p: &mut Vec<String>,
) {
    match (min, max) {
        (Some(lo), Some(hi)) if lo > hi => {
            p.push(format!("{label}: min={lo:?} is greater than max={hi:?}"));
        }
        _ => {}
    }
    if let Some(s) = start {
        if let Some(lo) = min.filter(|lo| s < *lo) {
            p.push(format!("{label}: start={s:?} is below min={lo:?}"));
        }
        if let Some(hi) = max.filter(|hi| s > *hi) {
            p.push(format!("{label}: start={s:?} is above max={hi:?}"));
        }
    }
}

fn real_units(
    md: &ModelDescription,
    label: &str,
    unit: Option<&str>,
    display_unit: Option<&str>,
    p: &mut Vec<String>,
) {
    if let Some(u) = unit {
        check_token(p, &format!("{label} unit"), u);
    }
    if let Some(d) = display_unit {
        check_token(p, &format!("{label} displayUnit"), d);
    }
    match (unit, display_unit) {
        (None, Some(d)) => p.push(format!("{label}: displayUnit=\"{d}\" requires a unit")),
        (None, None) => {}
        (Some(u), d) => match md.unit_definitions.iter().find(|def| def.name == u) {
            None => p.push(format!(
                "{label}: unit \"{u}\" is not defined in UnitDefinitions"
            )),
            Some(def) => {
                let known = |d: &&str| def.display_units.iter().any(|du| du.name == *d);
                if let Some(d) = d.filter(|d| !known(d)) {
                    p.push(format!(
                        "{label}: display unit \"{d}\" is not a display unit of unit \"{u}\""
                    ));
                }
            }
        },
    }
}

/// What one `<Outputs>`/`<InitialUnknowns>` list must contain and may depend on.
struct ListRule {
    list: &'static str,
    /// Given all variables, the 1-based index and the variable.
    belongs: fn(&[ScalarVariable], u32, &ScalarVariable) -> bool,
    belongs_text: &'static str,
    sorted: bool,
    is_known: fn(&ScalarVariable) -> bool,
    known_text: &'static str,
}

const OUTPUTS: ListRule = ListRule {
    list: "Outputs",
    belongs: |_, _, v| v.causality == Causality::Output,
    belongs_text: "causality=\"output\"",
    sorted: false,
    is_known: |v| matches!(v.causality, Causality::Input | Causality::Independent),
    known_text: "an input or the independent variable",
};

const INITIAL_UNKNOWNS: ListRule = ListRule {
    list: "InitialUnknowns",
    belongs: is_initial_unknown,
    belongs_text: "an output, state or state derivative with initial approx/calculated or a calculatedParameter",
    sorted: true,
    is_known: |v| {
        matches!(v.causality, Causality::Input | Causality::Independent)
            || v.effective_initial() == Some(Initial::Exact)
    },
    known_text: "an input, the independent variable or a variable with initial=\"exact\"",
};

/// The states a derivative may depend on cannot be told from the variable alone, so only the
/// range and order of its dependencies are checked.
const DERIVATIVES: ListRule = ListRule {
    list: "Derivatives",
    belongs: |_, _, v| is_derivative(v),
    belongs_text: "a Real with a derivative attribute",
    sorted: false,
    is_known: |_| true,
    known_text: "",
};

fn model_structure(md: &ModelDescription, p: &mut Vec<String>) {
    let ms = &md.model_structure;
    OUTPUTS.check(&md.model_variables, &ms.outputs, p);
    DERIVATIVES.check(&md.model_variables, &ms.derivatives, p);
    INITIAL_UNKNOWNS.check(&md.model_variables, &ms.initial_unknowns, p);
}

impl ListRule {
    fn check(&self, vars: &[ScalarVariable], unknowns: &[Unknown], p: &mut Vec<String>) {
        let section = format!("ModelStructure/{}", self.list);
        let mut listed = HashSet::new();
        let mut previous = 0;
        for u in unknowns {
            let Some(v) = lookup(vars, u.index) else {
                p.push(format!(
                    "{section}: index {} is out of range 1..={}",
                    u.index,
                    vars.len()
                ));
                continue;
            };
            let label = variable_label(v);
            if !listed.insert(u.index) {
                p.push(format!("{label}: listed more than once in {section}"));
            } else if !(self.belongs)(vars, u.index, v) {
                p.push(format!(
                    "{label}: listed in {section} but is not {}",
                    self.belongs_text
                ));
            }
            if self.sorted && u.index < previous {
                p.push(format!(
                    "{label}: {section} must be sorted by index, but index {} follows {previous}",
                    u.index
                ));
            }
            previous = previous.max(u.index);
            if let Some(deps) = &u.dependencies {
                self.check_dependencies(vars, &section, &label, deps, p);
            }
        }
        for (index, v) in (1u32..).zip(vars) {
            if (self.belongs)(vars, index, v) && !listed.contains(&index) {
                p.push(format!(
                    "{}: is {} but missing from {section}",
                    variable_label(v),
                    self.belongs_text
                ));
            }
        }
    }

    fn check_dependencies(
        &self,
        vars: &[ScalarVariable],
        section: &str,
        label: &str,
        deps: &[u32],
        p: &mut Vec<String>,
    ) {
        let mut previous = 0;
        for &d in deps {
            if d <= previous {
                p.push(format!(
                    "{label}: dependencies in {section} must be strictly increasing ({d} after {previous})"
                ));
            }
            previous = previous.max(d);
            match lookup(vars, d) {
                None => p.push(format!(
                    "{label}: dependency index {d} in {section} is out of range 1..={}",
                    vars.len()
                )),
                Some(k) if !(self.is_known)(k) => p.push(format!(
                    "{label}: depends on \"{}\" in {section}, which is not {}",
                    k.name, self.known_text
                )),
                Some(_) => {}
            }
        }
    }
}

/// The variable a 1-based ModelStructure index refers to.
fn lookup(vars: &[ScalarVariable], index: u32) -> Option<&ScalarVariable> {
    usize::try_from(index)
        .ok()
        .and_then(|i| i.checked_sub(1))
        .and_then(|i| vars.get(i))
}
