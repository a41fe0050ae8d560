//! Just enough XML reading for `modelDescription.xml`: the tags and their attributes, in order.
//! The tests compare what the binary does with what its own model description declares.

/// A start or empty tag with its attributes (unescaped), or an end tag (`end`).
#[derive(Debug, Clone, PartialEq)]
pub struct Tag {
    pub name: String,
    pub attributes: Vec<(String, String)>,
    pub end: bool,
}

impl Tag {
    pub fn get(&self, name: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }
}

fn unescape(s: &str) -> String {
    s.replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

/// All tags of `xml`, skipping the declaration, comments and text.
pub fn tags(xml: &str) -> Vec<Tag> {
    let mut out = Vec::new();
    let mut rest = xml;
    while let Some(open) = rest.find('<') {
        rest = &rest[open + 1..];
        if let Some(after) = rest.strip_prefix("!--") {
            rest = after.find("-->").map_or("", |i| &after[i + 3..]);
            continue;
        }
        // The tag ends at the first '>' outside quotes.
        let mut quote = None;
        let mut close = rest.len();
        for (i, ch) in rest.char_indices() {
            match (quote, ch) {
                (None, '"' | '\'') => quote = Some(ch),
                (Some(q), _) if ch == q => quote = None,
                (None, '>') => {
                    close = i;
                    break;
                }
                _ => {}
            }
        }
        let body = &rest[..close];
        rest = rest.get(close + 1..).unwrap_or("");
        if body.starts_with('?') || body.starts_with('!') {
            continue;
        }
        let end = body.starts_with('/');
        let body = body.trim_start_matches('/').trim_end_matches('/');
        let name_len = body.find(|c: char| c.is_whitespace()).unwrap_or(body.len());
        let mut attributes = Vec::new();
        let mut attrs = &body[name_len..];
        while let Some(eq) = attrs.find('=') {
            let name = attrs[..eq].trim().to_owned();
            let value = attrs[eq + 1..].trim_start();
            let Some(q) = value.chars().next().filter(|c| *c == '"' || *c == '\'') else {
                break;
            };
            let value = &value[1..];
            let Some(stop) = value.find(q) else { break };
            attributes.push((name, unescape(&value[..stop])));
            attrs = &value[stop + 1..];
        }
        out.push(Tag {
            name: body[..name_len].to_owned(),
            attributes,
            end,
        });
    }
    out
}

/// The value of `attribute` on the first `element` tag.
pub fn attribute(xml: &str, element: &str, attribute: &str) -> Option<String> {
    tags(xml)
        .into_iter()
        .find(|t| !t.end && t.name == element)
        .and_then(|t| t.get(attribute).map(str::to_owned))
}

/// A `ScalarVariable` with its type element.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub causality: String,
    pub variability: String,
    /// `Real`, `Integer`, `Boolean`, `String` or `Enumeration`.
    pub type_name: String,
    pub start: Option<String>,
    pub min: Option<String>,
    pub max: Option<String>,
}

/// The model variables, in document order.
pub fn scalar_variables(xml: &str) -> Vec<ScalarVariable> {
    let tags = tags(xml);
    let mut out = Vec::new();
    for (i, t) in tags.iter().enumerate() {
        if t.end || t.name != "ScalarVariable" {
            continue;
        }
        let ty = tags
            .get(i + 1)
            .filter(|ty| !ty.end)
            .unwrap_or_else(|| panic!("ScalarVariable {:?} has no type element", t.get("name")));
        let attr = |name: &str| t.get(name).map(str::to_owned);
        out.push(ScalarVariable {
            name: attr("name").expect("a name"),
            value_reference: attr("valueReference")
                .expect("a valueReference")
                .parse()
                .expect("a number"),
            causality: attr("causality").unwrap_or_else(|| "local".into()),
            variability: attr("variability").unwrap_or_else(|| "continuous".into()),
            type_name: ty.name.clone(),
            start: ty.get("start").map(str::to_owned),
            min: ty.get("min").map(str::to_owned),
            max: ty.get("max").map(str::to_owned),
        });
    }
    out
}

/// The `name`s of the `LogCategories`.
pub fn log_categories(xml: &str) -> Vec<String> {
    tags(xml)
        .into_iter()
        .filter(|t| !t.end && t.name == "Category")
        .filter_map(|t| t.get("name").map(str::to_owned))
        .collect()
}
