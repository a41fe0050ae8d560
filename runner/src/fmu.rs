//! Opening an FMI 2.0 FMU from any exporter: the archive is checked and unpacked here (so that
//! a bad file gets a one-line error naming the problem, and no entry lands outside the
//! temporary folder), then handed to the `fmi` crate.

use std::io::Read;
use std::path::{Component, Path};

use anyhow::{Context, Result, anyhow, bail};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::schema::{Causality, Fmi2ModelDescription, ScalarVariable, ScalarVariableElement};
use fmi::traits::FmiImport;

/// An unpacked FMU; the temporary folder lives as long as this does.
pub struct Fmu {
    pub import: Fmi2Import,
    /// The `modelDescription.xml` text, for what the `fmi` schema does not keep (units).
    pub xml: String,
}

/// Refuses names that would leave the extraction folder: absolute, with a drive or `..`.
fn checked_entry_name(name: &str) -> Result<&Path> {
    let path = Path::new(name);
    let escapes = name.starts_with('/')
        || name.starts_with('\\')
        || name.contains('\\')
        || path.components().any(|c| {
            matches!(
                c,
                Component::ParentDir | Component::RootDir | Component::Prefix(_)
            )
        });
    if escapes {
        bail!("archive entry \"{name}\" would escape the extraction folder");
    }
    Ok(path)
}

impl Fmu {
    pub fn open(path: &Path) -> Result<Fmu> {
        Self::open_inner(path).with_context(|| format!("{}", path.display()))
    }

    fn open_inner(path: &Path) -> Result<Fmu> {
        let file = std::fs::File::open(path).context("cannot open")?;
        let mut archive = zip::ZipArchive::new(file).map_err(|e| match e {
            zip::result::ZipError::InvalidArchive(_)
            | zip::result::ZipError::UnsupportedArchive(_) => {
                anyhow!("not an FMU: not a zip archive")
            }
            e => anyhow!("not an FMU: {e}"),
        })?;
        for i in 0..archive.len() {
            let entry = archive.by_index_raw(i)?;
            checked_entry_name(entry.name())?;
        }
        let xml = {
            let mut entry = archive
                .by_name("modelDescription.xml")
                .map_err(|_| anyhow!("not an FMU: no modelDescription.xml in the archive"))?;
            let mut xml = String::new();
            entry
                .read_to_string(&mut xml)
                .context("modelDescription.xml is not UTF-8 text")?;
            xml
        };
        let dir = tempfile::Builder::new().prefix("schuler-fmu").tempdir()?;
        for i in 0..archive.len() {
            let mut entry = archive.by_index(i)?;
            let rel = checked_entry_name(entry.name())?.to_path_buf();
            let dest = dir.path().join(&rel);
            if entry.is_dir() {
                std::fs::create_dir_all(&dest)?;
                continue;
            }
            if let Some(parent) = dest.parent() {
                std::fs::create_dir_all(parent)?;
            }
            let mut out = std::fs::File::create(&dest)
                .with_context(|| format!("cannot unpack {}", rel.display()))?;
            std::io::copy(&mut entry, &mut out)
                .with_context(|| format!("cannot unpack {}", rel.display()))?;
        }
        std::fs::create_dir_all(dir.path().join("resources"))?;
        let import = <Fmi2Import as FmiImport>::new(dir, &xml)
            .map_err(|e| anyhow!("malformed modelDescription.xml: {e}"))?;
        let md = import.model_description();
        let cs = md
            .co_simulation
            .as_ref()
            .ok_or_else(|| anyhow!("not a Co-Simulation FMU (no <CoSimulation> element)"))?;
        let lib = import.shared_lib_path(&cs.model_identifier)?;
        if !import.archive_path().join(&lib).is_file() {
            bail!(
                "missing binary {} for this platform",
                lib.to_string_lossy().replace('\\', "/")
            );
        }
        Ok(Fmu { import, xml })
    }

    pub fn description(&self) -> &Fmi2ModelDescription {
        self.import.model_description()
    }

    pub fn variable(&self, name: &str) -> Result<&ScalarVariable> {
        let md = self.description();
        md.get_model_variables()
            .find(|v| v.name == name)
            .ok_or_else(|| {
                let close = closest_names(name, md.get_model_variables().map(|v| v.name.as_str()));
                if close.is_empty() {
                    anyhow!("unknown variable \"{name}\"")
                } else {
                    anyhow!(
                        "unknown variable \"{name}\" (did you mean {})",
                        close.join(", ")
                    )
                }
            })
    }

    /// The outputs, in model-description order.
    pub fn outputs(&self) -> Vec<&ScalarVariable> {
        self.description()
            .get_model_variables()
            .filter(|v| v.causality == Causality::Output)
            .collect()
    }

    /// `unit` of each Real variable by name, read from the XML text.
    pub fn units(&self) -> std::collections::HashMap<String, String> {
        units_from_xml(&self.xml)
    }
}

pub fn type_name(v: &ScalarVariable) -> &'static str {
    match v.elem {
        ScalarVariableElement::Real(_) => "Real",
        ScalarVariableElement::Integer(_) => "Integer",
        ScalarVariableElement::Boolean(_) => "Boolean",
        ScalarVariableElement::String => "String",
        ScalarVariableElement::Enumeration => "Enumeration",
    }
}

/// Variable name → unit, from `<ScalarVariable name=..><Real unit=..>`.
fn units_from_xml(xml: &str) -> std::collections::HashMap<String, String> {
    let mut units = std::collections::HashMap::new();
    let mut current: Option<String> = None;
    let attr = |tag: &str, key: &str| -> Option<String> {
        let pat = format!(" {key}=\"");
        let start = tag.find(&pat)? + pat.len();
        let end = tag[start..].find('"')? + start;
        Some(tag[start..end].to_owned())
    };
    for tag in xml.split('<').skip(1) {
        let tag = tag.split('>').next().unwrap_or("");
        if tag.starts_with("ScalarVariable ") {
            current = attr(tag, "name");
        } else if tag.starts_with("Real ")
            && let (Some(name), Some(unit)) = (&current, attr(tag, "unit"))
        {
            units.insert(name.clone(), unit);
        }
    }
    units
}

/// Names within a small edit distance of `name`, best first, for "did you mean".
pub fn closest_names<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> Vec<String> {
    let mut scored: Vec<(usize, &str)> = candidates
        .map(|c| (edit_distance(name, c), c))
        .filter(|(d, c)| *d <= (name.len().max(c.len()) / 3).max(2))
        .collect();
    scored.sort();
    scored
        .into_iter()
        .take(3)
        .map(|(_, c)| c.to_owned())
        .collect()
}

/// `did you mean A, B? ` for a message's parenthesis, or nothing when no name is close.
pub fn did_you_mean<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> String {
    let close = closest_names(name, candidates);
    if close.is_empty() {
        String::new()
    } else {
        format!("did you mean {}? ", close.join(", "))
    }
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, &cb) in b.iter().enumerate() {
            cur[j + 1] = (prev[j] + usize::from(ca != cb))
                .min(prev[j + 1] + 1)
                .min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// The text of `schuler info`: what `fmpy info` shows, plus units and capabilities.
pub fn info(fmu: &Fmu) -> String {
    use std::fmt::Write;
    let md = fmu.description();
    let units = fmu.units();
    let mut s = String::new();
    let _ = writeln!(s, "Model name     {}", md.model_name);
    let _ = writeln!(s, "FMI version    {}", md.fmi_version);
    let _ = writeln!(s, "GUID           {}", md.guid);
    if let Some(d) = &md.description {
        let _ = writeln!(s, "Description    {d}");
    }
    if let Some(t) = &md.generation_tool {
        let _ = writeln!(s, "Generated by   {t}");
    }
    if let Some(cs) = &md.co_simulation {
        let flag = |b: Option<bool>| if b.unwrap_or(false) { "yes" } else { "no" };
        let _ = writeln!(s, "Co-Simulation  modelIdentifier {}", cs.model_identifier);
        let _ = writeln!(
            s,
            "  variable step {}, get/set state {}, serialize state {}",
            flag(cs.can_handle_variable_communication_step_size),
            flag(cs.can_get_and_set_fmu_state),
            flag(cs.can_serialize_fmu_state)
        );
    }
    if md.model_exchange.is_some() {
        let _ = writeln!(s, "Model Exchange yes");
    }
    if let Some(e) = &md.default_experiment {
        let _ = writeln!(
            s,
            "Default experiment  start {}, stop {}, step {}",
            e.start_time.map_or("-".into(), |x| x.to_string()),
            e.stop_time.map_or("-".into(), |x| x.to_string()),
            e.step_size.map_or("-".into(), |x| x.to_string())
        );
    }
    let _ = writeln!(s, "\nVariables ({})", md.num_variables());
    let _ = writeln!(
        s,
        "{:<24} {:>4} {:<8} {:<20} {:<10} {:<14} description",
        "name", "vr", "type", "causality", "unit", "start"
    );
    for v in md.get_model_variables() {
        let start = match &v.elem {
            ScalarVariableElement::Real(r) => r.start.map(|x| x.to_string()),
            ScalarVariableElement::Integer(i) => i.start.map(|x| x.to_string()),
            ScalarVariableElement::Boolean(b) => b.start.map(|x| x.to_string()),
            _ => None,
        };
        let _ = writeln!(
            s,
            "{:<24} {:>4} {:<8} {:<20} {:<10} {:<14} {}",
            v.name,
            v.value_reference,
            type_name(v),
            format!("{}", v.causality),
            units.get(&v.name).map_or("", String::as_str),
            start.unwrap_or_default(),
            v.description.as_deref().unwrap_or("")
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaping_entry_names_are_refused() {
        for bad in ["../x", "a/../../x", "/etc/passwd", "..\\x", "C:\\x"] {
            assert!(checked_entry_name(bad).is_err(), "{bad}");
        }
        for ok in [
            "modelDescription.xml",
            "binaries/linux64/a.so",
            "resources/a..b",
        ] {
            assert!(checked_entry_name(ok).is_ok(), "{ok}");
        }
    }

    #[test]
    fn close_names_are_suggested() {
        let names = ["v_north", "v_east", "lat", "lon"];
        assert_eq!(closest_names("v_nort", names.into_iter()), ["v_north"]);
        assert!(closest_names("zzzzzzzz", names.into_iter()).is_empty());
    }

    #[test]
    fn units_are_read_per_variable() {
        let xml = r#"<ModelVariables><ScalarVariable name="a" valueReference="0"><Real unit="m" start="1"/></ScalarVariable><ScalarVariable name="b" valueReference="1"><Real/></ScalarVariable></ModelVariables>"#;
        let u = units_from_xml(xml);
        assert_eq!(u.get("a").map(String::as_str), Some("m"));
        assert!(!u.contains_key("b"));
    }
}
