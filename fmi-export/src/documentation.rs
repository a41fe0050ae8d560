//! `documentation/index.html`: what the FMU is, every variable of its table with causality,
//! variability, type, unit, range, start and description, and the sources of its equations.
//! Generated from the same model description as `modelDescription.xml`, so the two agree. It
//! must not know XML nor any C interface.

use model_description as md;

use crate::model::Model;

/// Escapes text for HTML element content and attribute values.
fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(c),
        }
    }
    out
}

fn range(kind: &md::VariableKind) -> String {
    let bound = |b: Option<f64>, open: &str| b.map_or_else(|| open.to_owned(), |x| format!("{x}"));
    match (kind.min(), kind.max()) {
        (None, None) => String::new(),
        (lo, hi) => format!("[{}, {}]", bound(lo, "−∞"), bound(hi, "∞")),
    }
}

fn start(kind: &md::VariableKind) -> String {
    match kind {
        md::VariableKind::Real { start, .. } => start.map(|x| format!("{x}")),
        md::VariableKind::Integer { start, .. } | md::VariableKind::Enumeration { start, .. } => {
            start.map(|x| format!("{x}"))
        }
        md::VariableKind::Boolean { start, .. } => start.map(|x| format!("{x}")),
        md::VariableKind::String { start, .. } => start.as_ref().map(|s| format!("\"{s}\"")),
    }
    .unwrap_or_default()
}

/// The page for model `M`, whose description is `description`.
pub fn documentation_html<M: Model>(description: &md::ModelDescription) -> String {
    let mut h = String::new();
    let title = esc(M::MODEL_NAME);
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    h.push_str(&format!("<title>{title}</title>\n"));
    h.push_str(
        "<style>body{font-family:sans-serif;max-width:80em;margin:1em auto}\
         table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 6px;\
         text-align:left;vertical-align:top}</style>\n</head>\n<body>\n",
    );
    h.push_str(&format!(
        "<h1>{title}</h1>\n<p>{}</p>\n",
        esc(M::DESCRIPTION)
    ));
    let e = M::DEFAULT_EXPERIMENT;
    h.push_str(&format!(
        "<p>modelIdentifier <code>{}</code>, version {}, instantiation token / GUID <code>{}</code>. \
         Co-Simulation; default experiment from {} s to {} s at a step of {} s. \
         No output depends directly on an input: {}.</p>\n",
        esc(M::MODEL_IDENTIFIER),
        esc(M::VERSION),
        esc(&description.guid),
        e.start_time,
        e.stop_time,
        e.step_size,
        if M::DIRECT_FEEDTHROUGH { "no" } else { "yes" },
    ));
    h.push_str(&format!(
        "<h2>Variables</h2>\n<p>{} variables; the value reference is the row number from 0.</p>\n",
        description.model_variables.len()
    ));
    h.push_str(
        "<table>\n<tr><th>vr</th><th>name</th><th>causality</th><th>variability</th>\
         <th>type</th><th>unit</th><th>display unit</th><th>range</th><th>start</th>\
         <th>description</th></tr>\n",
    );
    for v in &description.model_variables {
        h.push_str(&format!(
            "<tr><td>{}</td><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.value_reference,
            esc(&v.name),
            v.causality,
            v.variability,
            v.kind.type_name(),
            esc(v.unit().unwrap_or("")),
            esc(v.display_unit().unwrap_or("")),
            esc(&range(&v.kind)),
            esc(&start(&v.kind)),
            esc(v.description.as_deref().unwrap_or("")),
        ));
    }
    h.push_str("</table>\n<h2>Sources of the equations</h2>\n<ul>\n");
    for s in M::SOURCES {
        h.push_str(&format!("<li>{}</li>\n", esc(s)));
    }
    h.push_str("</ul>\n</body>\n</html>\n");
    h
}
