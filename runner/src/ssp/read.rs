//! Reading SSP: `SystemStructure.ssd` text into an [`Ssd`] (every refusal naming its line),
//! and an [`Ssd`] into the [`FlyScenario`] `fly` flies.
//!
//! Knows the scenario types ([`crate::scenario::spec`]); not the TOML reader nor the writer.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow, bail};
use quick_xml::events::Event;

use crate::scenario::spec::{
    ConnectionSpec, FlyScenario, FmuSource, Location, ParamSpec, ParamValue, Wiring, located,
};
use crate::ssp::ssd::*;
use cosim::Kind;

/// An element: local name, attributes by local name, children, byte offset of its `<`.
#[derive(Debug)]
struct Node {
    name: String,
    attrs: Vec<(String, String)>,
    children: Vec<Node>,
    at: usize,
}

impl Node {
    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    fn all<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Node> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }

    fn first(&self, name: &str) -> Option<&Node> {
        self.children.iter().find(|c| c.name == name)
    }
}

fn parse_xml(text: &str) -> std::result::Result<Node, (usize, String)> {
    let mut reader = quick_xml::Reader::from_str(text);
    let mut stack: Vec<Node> = Vec::new();
    let mut root = None;
    loop {
        // The reader's position may fall inside a character (it skips a byte-order mark
        // byte by byte): search from the next character boundary.
        let before = (reader.buffer_position() as usize..=text.len())
            .find(|&i| text.is_char_boundary(i))
            .unwrap_or(text.len());
        let at = text[before..].find('<').map_or(before, |i| before + i);
        let event = reader
            .read_event()
            .map_err(|e| (reader.error_position() as usize, e.to_string()))?;
        let open =
            |e: &quick_xml::events::BytesStart| -> std::result::Result<Node, (usize, String)> {
                let name = e.local_name().as_ref().to_owned();
                let mut attrs = Vec::new();
                for a in e.attributes() {
                    let a = a.map_err(|err| (at, err.to_string()))?;
                    let key = a.key;
                    if key.as_ref() == "xmlns"
                        || key.prefix().is_some_and(|p| p.as_ref() == "xmlns")
                    {
                        continue;
                    }
                    let value = a
                        .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                        .map_err(|err| (at, err.to_string()))?
                        .into_owned();
                    attrs.push((key.local_name().as_ref().to_owned(), value));
                }
                Ok(Node {
                    name,
                    attrs,
                    children: Vec::new(),
                    at,
                })
            };
        match event {
            Event::Start(e) => stack.push(open(&e)?),
            Event::Empty(e) => {
                let node = open(&e)?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(node),
                    None => root = Some(node),
                }
            }
            Event::End(_) => {
                let node = stack.pop().ok_or((at, "unexpected end tag".to_owned()))?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(node),
                    None => root = Some(node),
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if !stack.is_empty() {
        return Err((text.len(), "the document ends inside an element".into()));
    }
    root.ok_or((0, "no root element".into()))
}

/// Positions in one XML text, for errors `file:line:column: message`.
struct Source<'t> {
    file: PathBuf,
    text: &'t str,
}

impl Source<'_> {
    fn at(&self, offset: usize) -> Location {
        Location::at(&self.file, self.text, offset)
    }

    fn error(&self, node: &Node, message: impl std::fmt::Display) -> anyhow::Error {
        anyhow!("{}: {message}", self.at(node.at))
    }

    fn need<'n>(&self, node: &'n Node, key: &str) -> Result<&'n str> {
        node.attr(key)
            .ok_or_else(|| self.error(node, format!("{} needs the attribute {key}", node.name)))
    }

    fn number(&self, node: &Node, key: &str) -> Result<Option<f64>> {
        node.attr(key)
            .map(|v| {
                v.trim().parse::<f64>().map_err(|_| {
                    self.error(
                        node,
                        format!("{key}=\"{v}\" of {} is not a number", node.name),
                    )
                })
            })
            .transpose()
    }

    /// Refuses child elements other than those listed.
    fn only(&self, node: &Node, allowed: &[&str]) -> Result<()> {
        if let Some(c) = node
            .children
            .iter()
            .find(|c| !allowed.contains(&c.name.as_str()))
        {
            bail!(self.error(
                c,
                format!(
                    "{} in {} is not supported by schuler fly",
                    c.name, node.name
                )
            ));
        }
        Ok(())
    }
}

/// The parameters of an `ssv:ParameterSet` element, each name with `prefix` prepended.
fn parameter_set(src: &Source, set: &Node, prefix: &str) -> Result<Vec<Parameter>> {
    if set.name != "ParameterSet" {
        bail!(src.error(
            set,
            format!("expected ssv:ParameterSet, found {}", set.name)
        ));
    }
    let mut out = Vec::new();
    for ps in set.all("Parameters") {
        for p in ps.all("Parameter") {
            let name = src.need(p, "name")?;
            let Some(v) = p.children.iter().find(|c| c.name != "Annotations") else {
                bail!(src.error(p, format!("parameter {name} has no value")));
            };
            let text = src.need(v, "value")?;
            let bad =
                |what: &str| src.error(v, format!("parameter {name}: \"{text}\" is not {what}"));
            let value = match v.name.as_str() {
                "Real" => ParamValue::Float(text.trim().parse().map_err(|_| bad("a number"))?),
                "Integer" => {
                    ParamValue::Integer(text.trim().parse().map_err(|_| bad("an integer"))?)
                }
                "Boolean" => ParamValue::Bool(match text.trim() {
                    "true" | "1" => true,
                    "false" | "0" => false,
                    _ => return Err(bad("a boolean")),
                }),
                "String" => ParamValue::Str(text.to_owned()),
                other => bail!(src.error(
                    v,
                    format!("parameter {name}: {other} values are not supported by schuler fly")
                )),
            };
            out.push(Parameter {
                name: format!("{prefix}{name}"),
                value,
                note: None,
                at: Some(src.at(p.at)),
            });
        }
    }
    Ok(out)
}

/// The parameters of an element's `ssd:ParameterBindings`, in order.
fn bindings(
    src: &Source,
    element: &Node,
    resource: &mut dyn FnMut(&str) -> Result<String>,
) -> Result<Vec<Parameter>> {
    let mut out = Vec::new();
    for bs in element.all("ParameterBindings") {
        for b in bs.all("ParameterBinding") {
            src.only(b, &["ParameterValues", "Annotations"])?;
            if let Some(t) = b.attr("type")
                && t != PARAMETER_SET_TYPE
            {
                bail!(src.error(
                    b,
                    format!("parameter bindings of type {t} are not supported")
                ));
            }
            if b.attr("sourceBase") == Some("component") {
                bail!(src.error(b, "sourceBase=\"component\" is not supported"));
            }
            let prefix = b.attr("prefix").unwrap_or("");
            if let Some(file) = b.attr("source") {
                let entry = file.trim_start_matches("./");
                let text = resource(entry).map_err(|e| src.error(b, format!("{e:#}")))?;
                let ssv = Source {
                    file: src.file.with_file_name(entry),
                    text: &text,
                };
                let root = parse_xml(&text).map_err(|(at, e)| anyhow!("{}: {e}", ssv.at(at)))?;
                out.extend(parameter_set(&ssv, &root, prefix)?);
            }
            for values in b.all("ParameterValues") {
                for set in &values.children {
                    out.extend(parameter_set(src, set, prefix)?);
                }
            }
        }
    }
    Ok(out)
}

/// Reads an SSD text; `file` names it in errors (`x.ssp/SystemStructure.ssd`), `resource`
/// gives the text of other files of the archive (`.ssv` parameter sets).
pub fn parse_ssd(
    text: &str,
    file: &Path,
    resource: &mut dyn FnMut(&str) -> Result<String>,
) -> Result<Ssd> {
    let src = Source {
        file: file.to_path_buf(),
        text,
    };
    let root = parse_xml(text).map_err(|(at, e)| anyhow!("{}: {e}", src.at(at)))?;
    if root.name != "SystemStructureDescription" {
        bail!(src.error(
            &root,
            format!(
                "the root element is {}, not ssd:SystemStructureDescription",
                root.name
            )
        ));
    }
    let version = src.need(&root, "version")?;
    if !version.starts_with("1.") {
        bail!(src.error(
            &root,
            format!("SSP version {version} is not supported (1.x is)")
        ));
    }
    let name = src.need(&root, "name")?.to_owned();
    let system = root
        .first("System")
        .ok_or_else(|| src.error(&root, "no ssd:System"))?;
    src.only(
        system,
        &[
            "Connectors",
            "ElementGeometry",
            "ParameterBindings",
            "Elements",
            "Connections",
            "SystemGeometry",
            "GraphicalElements",
            "Annotations",
        ],
    )?;

    let mut components = Vec::new();
    if let Some(elements) = system.first("Elements") {
        for e in &elements.children {
            if e.name != "Component" {
                bail!(src.error(
                    e,
                    format!(
                        "{} elements are not supported by schuler fly (FMU components only)",
                        e.name
                    )
                ));
            }
            let cname = src.need(e, "name")?.to_owned();
            if let Some(t) = e.attr("type")
                && t != FMU_TYPE
            {
                bail!(src.error(
                    e,
                    format!("component {cname}: type {t} is not an FMU ({FMU_TYPE})")
                ));
            }
            if e.attr("implementation") == Some("ModelExchange") {
                bail!(src.error(
                    e,
                    format!("component {cname}: schuler co-simulates, not ModelExchange")
                ));
            }
            let source = src.need(e, "source")?;
            if source.contains(':') || source.starts_with('/') {
                bail!(src.error(
                    e,
                    format!("component {cname}: source {source} must be a file of the archive")
                ));
            }
            let mut connectors = Vec::new();
            for cs in e.all("Connectors") {
                for k in cs.all("Connector") {
                    let kname = src.need(k, "name")?.to_owned();
                    let kind_text = src.need(k, "kind")?;
                    let kind = ConnectorKind::parse(kind_text).ok_or_else(|| {
                        src.error(
                            k,
                            format!("connector {cname}.{kname}: unknown kind {kind_text}"),
                        )
                    })?;
                    let ty = k.children.iter().find_map(|t| match t.name.as_str() {
                        "Real" => Some(ConnectorType::Real(t.attr("unit").map(str::to_owned))),
                        "Integer" | "Enumeration" => Some(ConnectorType::Integer),
                        "Boolean" => Some(ConnectorType::Boolean),
                        "String" => Some(ConnectorType::String),
                        _ => None,
                    });
                    connectors.push(Connector {
                        name: kname,
                        kind,
                        ty,
                    });
                }
            }
            let parameters = bindings(&src, e, resource)?;
            components.push(Component {
                name: cname,
                source: source.trim_start_matches("./").to_owned(),
                connectors,
                parameters,
                at: Some(src.at(e.at)),
            });
        }
    }

    let mut connections = Vec::new();
    if let Some(cs) = system.first("Connections") {
        for c in cs.all("Connection") {
            src.only(c, &["ConnectionGeometry", "Annotations"])?;
            let (Some(se), Some(ee)) = (c.attr("startElement"), c.attr("endElement")) else {
                bail!(src.error(
                    c,
                    "connections to the system's own connectors are not supported by schuler fly"
                ));
            };
            connections.push(Connection {
                start: (se.to_owned(), src.need(c, "startConnector")?.to_owned()),
                end: (ee.to_owned(), src.need(c, "endConnector")?.to_owned()),
                at: Some(src.at(c.at)),
            });
        }
    }
    let system_parameters = bindings(&src, system, resource)?;

    let (mut start_time, mut stop_time) = (None, None);
    if let Some(d) = root.first("DefaultExperiment") {
        start_time = src.number(d, "startTime")?;
        stop_time = src.number(d, "stopTime")?;
    }
    let mut fly = FlyAnnotation::default();
    for a in root
        .all("Annotations")
        .flat_map(|a| a.all("Annotation"))
        .filter(|a| a.attr("type") == Some(ANNOTATION_TYPE))
    {
        for f in a.all("Fly") {
            fly.step = src.number(f, "step")?.or(fly.step);
            fly.output_interval = src.number(f, "outputInterval")?.or(fly.output_interval);
            if let Some(alg) = f.attr("algorithm") {
                fly.algorithm = Some(alg.parse().map_err(|e| src.error(f, e))?);
            }
        }
    }
    Ok(Ssd {
        name,
        description: root
            .attr("description")
            .or(system.attr("description"))
            .map(str::to_owned),
        system: src.need(system, "name")?.to_owned(),
        components,
        connections,
        system_parameters,
        start_time,
        stop_time,
        fly,
        at: Some(src.at(root.at)),
    })
}

impl Ssd {
    /// The scenario `fly` flies: the components from `archive` (whose entries are `entries`),
    /// the connections with their direction and kind from the connectors, the bindings.
    pub fn scenario(&self, archive: &Path, entries: &HashSet<String>) -> Result<FlyScenario> {
        let mut fmus = Vec::new();
        for c in &self.components {
            if !entries.contains(&c.source) {
                bail!(located(
                    &c.at,
                    format!("component {}: the archive has no {}", c.name, c.source)
                ));
            }
            fmus.push((
                c.name.clone(),
                FmuSource::Archive {
                    archive: archive.to_path_buf(),
                    entry: c.source.clone(),
                },
                c.at.clone(),
            ));
        }
        let connector = |(element, name): &(String, String), at: &Option<Location>| {
            let comp = self
                .components
                .iter()
                .find(|c| c.name == *element)
                .ok_or_else(|| located(at, format!("no component {element}")))?;
            comp.connectors
                .iter()
                .find(|k| k.name == *name)
                .ok_or_else(|| {
                    located(
                        at,
                        format!("component {element} declares no connector {name}"),
                    )
                })
        };
        let mut connections = Vec::new();
        for c in &self.connections {
            let (a, b) = (connector(&c.start, &c.at)?, connector(&c.end, &c.at)?);
            use ConnectorKind::*;
            let (from, to, kind) = match (a.kind, b.kind) {
                (Output, Input) => (&c.start, &c.end, Kind::Input),
                (Input, Output) => (&c.end, &c.start, Kind::Input),
                (Output | CalculatedParameter | Parameter, Parameter) => {
                    (&c.start, &c.end, Kind::Parameter)
                }
                (Parameter, Output | CalculatedParameter) => (&c.end, &c.start, Kind::Parameter),
                (x, y) => bail!(located(
                    &c.at,
                    format!(
                        "connection {}.{} -> {}.{}: {} to {} is not supported by schuler fly \
                         (output to input, or output to parameter)",
                        c.start.0,
                        c.start.1,
                        c.end.0,
                        c.end.1,
                        x.as_str(),
                        y.as_str()
                    )
                )),
            };
            connections.push(ConnectionSpec {
                from: format!("{}.{}", from.0, from.1),
                to: format!("{}.{}", to.0, to.1),
                kind,
                suffix: String::new(),
                at: c.at.clone(),
            });
        }

        // Component bindings in order, then the system's: a later value replaces an earlier.
        let mut parameters: Vec<ParamSpec> = Vec::new();
        let mut bind = |instance: &str, var: &str, p: &Parameter| {
            parameters.retain(|q| !(q.instance == instance && q.var == var));
            parameters.push(ParamSpec {
                instance: instance.to_owned(),
                var: var.to_owned(),
                value: p.value.clone(),
                at: p.at.clone(),
            });
        };
        for c in &self.components {
            for p in &c.parameters {
                bind(&c.name, &p.name, p);
            }
        }
        for p in &self.system_parameters {
            let Some((instance, var)) = p.name.split_once('.') else {
                bail!(located(
                    &p.at,
                    format!(
                        "system parameter {}: name it component.variable (schuler fly has no \
                         system connectors)",
                        p.name
                    )
                ));
            };
            bind(instance, var, p);
        }

        if let Some(t) = self.start_time
            && t != 0.0
        {
            bail!(located(
                &self.at,
                format!("DefaultExperiment startTime {t}: schuler fly starts at 0")
            ));
        }
        let stem = archive
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "ssp".into());
        let usable = |n: &str| !n.is_empty() && !n.contains(['/', '\\']) && !n.starts_with('.');
        Ok(FlyScenario {
            name: if usable(&self.name) {
                self.name.clone()
            } else {
                stem
            },
            description: self.description.clone(),
            file: Some(archive.to_path_buf()),
            fmus,
            // An SSP holds its whole wiring.
            connections: Some(connections),
            wiring: Wiring::Replace,
            parameters,
            imu: None,
            seed: None,
            step: self.fly.step.map(|h| (h, self.at.clone())),
            stop_time: self.stop_time.map(|t| (t, self.at.clone())),
            output_interval: self.fly.output_interval.map(|dt| (dt, self.at.clone())),
            algorithm: self.fly.algorithm,
            aiding: None,
            sets: Vec::new(),
            fmu_dir: None,
        })
    }
}
