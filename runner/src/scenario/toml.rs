//! The scenario file reader: TOML (the format is in [`crate::scenario`]'s documentation)
//! into a [`FlyScenario`], every mistake reported as `file:line:column: message`.
//!
//! Knows the TOML format and [`crate::scenario::spec`]; not the SSP reader, nor the FMUs.

use std::collections::HashMap;
use std::ops::Range;
use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow, bail};
use toml::Value as Toml;

use crate::package;
use crate::scenario::builtin::shipped_fmus;
use crate::scenario::spec::{
    ConnectionSpec, FlyScenario, FmuSource, Location, ParamSpec, ParamValue, Wiring, located,
};
use cosim::fmu::did_you_mean;
use cosim::{Algorithm, Kind};

/// The top-level keys of a scenario file (docs/scenarios.md lists each).
pub const TOP_KEYS: &[&str] = &[
    "name",
    "description",
    "mission",
    "imu",
    "seed",
    "step",
    "stop_time",
    "output_interval",
    "algorithm",
    "aiding",
    "fmus",
    "wiring",
    "connection",
];

/// The keys of a `[[connection]]` (docs/scenarios.md lists each).
pub const CONNECTION_KEYS: &[&str] = &["from", "to", "kind", "suffix"];

/// Key and value spans of every entry of a TOML document, by path (`a.b`, `connection[1].to`).
struct Spans {
    file: PathBuf,
    text: String,
    entries: HashMap<String, (Range<usize>, Range<usize>)>,
}

impl Spans {
    fn new(file: &Path, text: &str) -> Spans {
        let mut entries = HashMap::new();
        if let Ok(doc) = toml::de::DeTable::parse(text) {
            index_table("", doc.get_ref(), &mut entries);
        }
        Spans {
            file: file.to_path_buf(),
            text: text.to_owned(),
            entries,
        }
    }

    fn at(&self, offset: usize) -> Location {
        Location::at(&self.file, &self.text, offset)
    }

    fn key(&self, path: &str) -> Option<Location> {
        self.entries.get(path).map(|(k, _)| self.at(k.start))
    }

    fn value(&self, path: &str) -> Option<Location> {
        self.entries.get(path).map(|(_, v)| self.at(v.start))
    }
}

fn index_table(
    prefix: &str,
    table: &toml::de::DeTable,
    out: &mut HashMap<String, (Range<usize>, Range<usize>)>,
) {
    for (k, v) in table.iter() {
        let path = if prefix.is_empty() {
            k.get_ref().to_string()
        } else {
            format!("{prefix}.{}", k.get_ref())
        };
        index_value(&path, v, out);
        out.insert(path, (k.span(), v.span()));
    }
}

fn index_value(
    path: &str,
    v: &toml::Spanned<toml::de::DeValue>,
    out: &mut HashMap<String, (Range<usize>, Range<usize>)>,
) {
    match v.get_ref() {
        toml::de::DeValue::Table(t) => index_table(path, t, out),
        toml::de::DeValue::Array(a) => {
            for (i, item) in a.iter().enumerate() {
                let p = format!("{path}[{i}]");
                index_value(&p, item, out);
                out.insert(p, (item.span(), item.span()));
            }
        }
        _ => {}
    }
}

impl FlyScenario {
    /// Reads a scenario file's text; `file` names it in errors and anchors relative paths.
    pub fn parse(file: &Path, text: &str) -> Result<FlyScenario> {
        let table: toml::Table = toml::from_str(text).map_err(|e| {
            let message = e.message().replace('\n', " ");
            match e.span() {
                Some(span) => {
                    anyhow!("{}: {message}", Location::at(file, text, span.start))
                }
                None => anyhow!("{}: {message}", file.display()),
            }
        })?;
        let spans = Spans::new(file, text);
        let dir = file.parent().unwrap_or(Path::new("")).to_path_buf();
        let relative = |p: &str| -> PathBuf {
            let p = Path::new(p);
            if p.is_absolute() {
                p.to_path_buf()
            } else {
                dir.join(p)
            }
        };
        let wrong_type = |path: &str, want: &str, got: &Toml| {
            located(
                &spans.value(path),
                format!("{path} must be {want}, not {}", toml_type(got)),
            )
        };
        let string = |key: &str| -> Result<Option<(String, Option<Location>)>> {
            match table.get(key) {
                None => Ok(None),
                Some(Toml::String(s)) => Ok(Some((s.clone(), spans.value(key)))),
                Some(v) => Err(wrong_type(key, "a string", v)),
            }
        };
        let number = |key: &str| -> Result<Option<(f64, Option<Location>)>> {
            match table.get(key) {
                None => Ok(None),
                Some(Toml::Float(x)) => Ok(Some((*x, spans.value(key)))),
                Some(Toml::Integer(i)) => Ok(Some((*i as f64, spans.value(key)))),
                Some(v) => Err(wrong_type(key, "a number", v)),
            }
        };

        let stem = file
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scenario".into());
        let name = string("name")?.map_or(stem, |(n, _)| n);
        if name.is_empty() || name.contains(['/', '\\']) || name.starts_with('.') {
            bail!(located(
                &spans.value("name"),
                format!("name \"{name}\" must be usable as a folder name")
            ));
        }
        let description = string("description")?.map(|(d, _)| d);

        let aiding = string("aiding")?;
        if let Some((a, at)) = &aiding
            && a != "none"
            && a != "gnss"
        {
            bail!(located(at, format!("aiding \"{a}\": valid are none, gnss")));
        }
        let gnss = matches!(&aiding, Some((a, _)) if a == "gnss");
        let mut fmus = Vec::new();
        match table.get("fmus") {
            None => {
                fmus = shipped_fmus();
                // A [motion] section flies the shipped motion platform along.
                if table.contains_key("motion") {
                    let at = spans.key("motion");
                    fmus.push(("motion".into(), FmuSource::Shipped("motion".into()), at));
                }
                if gnss {
                    fmus.push(("gnss".into(), FmuSource::Shipped("gnss".into()), None));
                }
            }
            Some(Toml::Table(t)) => {
                for (instance, v) in t {
                    let path = format!("fmus.{instance}");
                    let Toml::String(s) = v else {
                        return Err(wrong_type(&path, "a string (an FMU file)", v));
                    };
                    let source = if package::FMUS.contains(&s.as_str()) {
                        FmuSource::Shipped(s.clone())
                    } else {
                        FmuSource::File(relative(s))
                    };
                    fmus.push((instance.clone(), source, spans.key(&path)));
                }
                // In the order written (the table is sorted by name).
                fmus.sort_by_key(|(_, _, at)| at.as_ref().map(|l| (l.line, l.column)));
            }
            Some(v) => return Err(wrong_type("fmus", "a table", v)),
        }

        let connections = match table.get("connection") {
            None => None,
            Some(Toml::Array(items)) => {
                let mut list = Vec::new();
                for (i, item) in items.iter().enumerate() {
                    let path = format!("connection[{i}]");
                    let Toml::Table(c) = item else {
                        return Err(wrong_type(&path, "a table ([[connection]])", item));
                    };
                    let at = spans.value(&path);
                    for key in c.keys() {
                        if !CONNECTION_KEYS.contains(&key.as_str()) {
                            bail!(located(
                                &spans.key(&format!("{path}.{key}")),
                                format!(
                                    "unknown key \"{key}\" in [[connection]] (valid: from, to, \
                                     kind, suffix)"
                                )
                            ));
                        }
                    }
                    let field = |key: &str| -> Result<Option<String>> {
                        match c.get(key) {
                            None => Ok(None),
                            Some(Toml::String(s)) => Ok(Some(s.clone())),
                            Some(v) => Err(wrong_type(&format!("{path}.{key}"), "a string", v)),
                        }
                    };
                    let need = |key: &str| -> Result<String> {
                        field(key)?
                            .ok_or_else(|| located(&at, format!("[[connection]] needs \"{key}\"")))
                    };
                    let (from, to) = (need("from")?, need("to")?);
                    let kind = match field("kind")?.as_deref() {
                        None | Some("input") => Kind::Input,
                        Some("parameter") => Kind::Parameter,
                        Some(k) => bail!(located(
                            &spans.value(&format!("{path}.kind")),
                            format!("unknown connection kind \"{k}\" (valid: input, parameter)")
                        )),
                    };
                    let suffix = field("suffix")?.unwrap_or_default();
                    let by_name = !from.contains('.') && !to.contains('.');
                    if !by_name && !suffix.is_empty() {
                        bail!(located(
                            &spans.value(&format!("{path}.suffix")),
                            "a suffix is for instance-to-instance connections only"
                        ));
                    }
                    if !by_name && (!from.contains('.') || !to.contains('.')) {
                        bail!(located(
                            &at,
                            format!(
                                "connection {from} -> {to}: connect INSTANCE.VARIABLE to \
                                 INSTANCE.VARIABLE, or INSTANCE to INSTANCE"
                            )
                        ));
                    }
                    list.push(ConnectionSpec {
                        from,
                        to,
                        kind,
                        suffix,
                        at,
                    });
                }
                Some(list)
            }
            Some(v) => return Err(wrong_type("connection", "an array of tables", v)),
        };

        let wiring = match string("wiring")? {
            None => Wiring::Add,
            Some((w, at)) => match Wiring::parse(&w) {
                Some(Wiring::Replace) if connections.is_none() => bail!(located(
                    &at,
                    "wiring = \"replace\" needs the [[connection]]s that replace the default \
                     wiring"
                )),
                Some(w) => w,
                None => bail!(located(
                    &at,
                    format!(
                        "wiring \"{w}\": valid are {} (the [[connection]]s add to the default \
                         wiring, or replace it)",
                        Wiring::NAMES.join(", ")
                    )
                )),
            },
        };

        let mut parameters = Vec::new();
        for (key, v) in &table {
            if TOP_KEYS.contains(&key.as_str()) {
                continue;
            }
            let Toml::Table(t) = v else {
                let hint = did_you_mean(key, TOP_KEYS.iter().copied());
                bail!(located(
                    &spans.key(key),
                    format!(
                        "unknown key \"{key}\" ({hint}valid: {}, or a [table] of an FMU \
                         instance's parameters)",
                        TOP_KEYS.join(", ")
                    )
                ));
            };
            if !fmus.iter().any(|(n, _, _)| n == key) {
                let names: Vec<&str> = fmus.iter().map(|(n, _, _)| n.as_str()).collect();
                if key == "gnss" && !gnss {
                    bail!(located(
                        &spans.key(key),
                        format!(
                            "[gnss]: the receiver flies only with aiding = \"gnss\": add it at \
                             the top of the file (instances now: {})",
                            names.join(", ")
                        )
                    ));
                }
                let hint = did_you_mean(key, names.iter().copied());
                bail!(located(
                    &spans.key(key),
                    format!(
                        "[{key}]: no FMU instance \"{key}\" ({hint}instances: {})",
                        names.join(", ")
                    )
                ));
            }
            for (var, value) in t {
                let path = format!("{key}.{var}");
                let at = spans.value(&path);
                let value = match value {
                    Toml::Integer(i) => ParamValue::Integer(*i),
                    Toml::Float(x) => ParamValue::Float(*x),
                    Toml::Boolean(b) => ParamValue::Bool(*b),
                    Toml::String(s) if s.ends_with(".toml") => {
                        ParamValue::Str(existing(&relative(s), &path, &at)?)
                    }
                    Toml::String(s) => ParamValue::Str(s.clone()),
                    Toml::Table(p)
                        if p.len() == 1 && matches!(p.get("path"), Some(Toml::String(_))) =>
                    {
                        let Some(Toml::String(s)) = p.get("path") else {
                            unreachable!()
                        };
                        ParamValue::Str(relative(s).to_string_lossy().into_owned())
                    }
                    other => {
                        return Err(wrong_type(
                            &path,
                            "a string, number, boolean or { path = \"...\" }",
                            other,
                        ));
                    }
                };
                parameters.push(ParamSpec {
                    instance: key.clone(),
                    var: var.clone(),
                    value,
                    at: at.clone(),
                });
            }
        }
        parameters.sort_by_key(|p| p.at.as_ref().map(|l| (l.line, l.column)));
        if let Some((mission, at)) = string("mission")? {
            let value = if mission.ends_with(".toml") {
                existing(&relative(&mission), "mission", &at)?
            } else {
                mission
            };
            parameters.push(ParamSpec {
                instance: "truth".into(),
                var: "mission".into(),
                value: ParamValue::Str(value),
                at,
            });
        }

        let seed = match table.get("seed") {
            None => None,
            Some(Toml::Integer(i)) => Some((*i, spans.value("seed"))),
            Some(v) => return Err(wrong_type("seed", "an integer", v)),
        };
        let algorithm = match string("algorithm")? {
            None => None,
            Some((a, at)) => Some(a.parse::<Algorithm>().map_err(|e| located(&at, e))?),
        };
        let scenario = FlyScenario {
            name,
            description,
            file: Some(file.to_path_buf()),
            fmus,
            connections,
            wiring,
            parameters,
            imu: string("imu")?,
            seed,
            step: number("step")?,
            stop_time: number("stop_time")?,
            output_interval: number("output_interval")?,
            algorithm,
            aiding,
            sets: Vec::new(),
            fmu_dir: None,
        };
        scenario.check_duplicates()?;
        Ok(scenario)
    }
}

/// A file a value names, which must be there.
fn existing(file: &Path, what: &str, at: &Option<Location>) -> Result<String> {
    if file.is_file() {
        Ok(file.to_string_lossy().into_owned())
    } else {
        Err(located(at, format!("{what}: no file {}", file.display())))
    }
}

fn toml_type(v: &Toml) -> &'static str {
    match v {
        Toml::String(_) => "a string",
        Toml::Integer(_) => "an integer",
        Toml::Float(_) => "a float",
        Toml::Boolean(_) => "a boolean",
        Toml::Datetime(_) => "a date",
        Toml::Array(_) => "an array",
        Toml::Table(_) => "a table",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cosim::{Value, VarType};

    fn parse(text: &str) -> Result<FlyScenario> {
        FlyScenario::parse(Path::new("dir/s.toml"), text)
    }

    #[test]
    fn a_motion_section_adds_the_shipped_motion_fmu_and_sets_its_parameters() {
        let s = parse("mission = \"leans\"\n[motion]\nscale_rot = 0.6\n").unwrap();
        let names: Vec<&str> = s.fmus.iter().map(|(n, _, _)| n.as_str()).collect();
        assert_eq!(names, ["truth", "ins", "motion"]);
        assert_eq!(s.fmus[2].1, FmuSource::Shipped("motion".into()));
        let p = s
            .parameters
            .iter()
            .find(|p| p.instance == "motion")
            .unwrap();
        assert_eq!(
            (p.var.as_str(), &p.value),
            ("scale_rot", &ParamValue::Float(0.6))
        );
        // Without it, no motion platform.
        let s = parse("mission = \"leans\"\n").unwrap();
        assert_eq!(s.fmus.len(), 2);
    }

    #[test]
    fn a_full_file_parses() {
        let s = parse(
            r#"
            name = "x"
            mission = "london-glasgow"
            imu = "tactical"
            seed = 3
            step = 0.02
            stop_time = 60
            algorithm = "jacobi"
            [fmus]
            truth = "truth"
            ins = "../ins.fmu"
            [[connection]]
            from = "truth"
            to = "ins"
            kind = "parameter"
            suffix = "0"
            [truth]
            gravity_model = "seed"
            [ins]
            baro_noise = 0.5
            predict_errors = false
            f = { path = "d/f.txt" }
            "#,
        )
        .unwrap();
        assert_eq!(s.name, "x");
        assert_eq!(s.step.as_ref().unwrap().0, 0.02);
        assert_eq!(s.stop_time.as_ref().unwrap().0, 60.0);
        assert_eq!(s.algorithm, Some(Algorithm::Jacobi));
        assert_eq!(
            s.fmus[1].1,
            FmuSource::File(PathBuf::from("dir/../ins.fmu"))
        );
        assert_eq!(s.fmus[0].1, FmuSource::Shipped("truth".into()));
        let c = &s.connections.as_ref().unwrap()[0];
        assert_eq!((c.kind, c.suffix.as_str()), (Kind::Parameter, "0"));
        let p = |inst: &str, var: &str| {
            s.parameters
                .iter()
                .find(|p| p.instance == inst && p.var == var)
                .map(|p| p.value.clone())
        };
        assert_eq!(
            p("truth", "mission"),
            Some(ParamValue::Str("london-glasgow".into()))
        );
        assert_eq!(p("ins", "f"), Some(ParamValue::Str("dir/d/f.txt".into())));
        assert_eq!(p("ins", "baro_noise"), Some(ParamValue::Float(0.5)));
        assert_eq!(p("ins", "predict_errors"), Some(ParamValue::Bool(false)));
        assert_eq!(
            p("truth", "gravity_model")
                .unwrap()
                .to_value(VarType::String),
            Ok(Value::String("seed".into()))
        );
        assert_eq!(
            ParamValue::Float(1e-7).to_value(VarType::Real),
            Ok(Value::Real(1e-7))
        );
    }

    #[test]
    fn mistakes_name_the_line_and_column() {
        let cases = [
            ("step = = 1\n", "dir/s.toml:1:8: "),
            (
                "stepp = 0.1\n",
                "dir/s.toml:1:1: unknown key \"stepp\" (did you mean step",
            ),
            (
                "\n\nstep = \"a\"\n",
                "dir/s.toml:3:8: step must be a number, not a string",
            ),
            (
                "[[connection]]\nfrom = \"truth\"\n",
                "dir/s.toml:1:1: [[connection]] needs \"to\"",
            ),
            (
                "[[connection]]\nfrom = \"a.x\"\nto = \"b.y\"\nsuffix = \"0\"\n",
                "dir/s.toml:4:10: a suffix is for",
            ),
            (
                "imu = \"ideal\"\n[ins]\nimu_grade = \"seed\"\n",
                "dir/s.toml:1:7: give imu or [ins] imu_grade, not both",
            ),
            (
                "mission = \"london-glasgow\"\n[truth]\nmission = \"custom\"\n",
                "dir/s.toml:3:11: truth.mission is given twice (also at line 1)",
            ),
            (
                "algorithm = \"newton\"\n",
                "dir/s.toml:1:13: unknown algorithm",
            ),
        ];
        for (text, want) in cases {
            let e = format!("{:#}", parse(text).unwrap_err());
            assert!(e.starts_with(want), "{text:?}: {e}");
            assert!(!e.contains('\n'), "{e}");
        }
    }
}
