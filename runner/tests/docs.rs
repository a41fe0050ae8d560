//! The formats' documentation is true: docs/scenarios.md lists every key of the scenario reader
//! and the INS's IMU parameters as the FMU declares them, its complete example is the template
//! `schuler scenarios --template` prints, the template flies as written, and the examples of
//! docs/missions.md fly.

mod common;
use common::{fmu, schuler, stderr};

use std::path::{Path, PathBuf};

use cosim::Value;
use runner::scenario::{
    CONNECTION_KEYS, Flight, FlyScenario, FmuSource, Overrides, TEMPLATE, TOP_KEYS,
};

fn doc(name: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../docs")
        .join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The fenced ```toml blocks of a markdown text.
fn toml_blocks(text: &str) -> Vec<String> {
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in text.lines() {
        match (&mut current, line.trim_end()) {
            (None, "```toml") => current = Some(String::new()),
            (Some(_), "```") => blocks.push(current.take().unwrap()),
            (Some(b), l) => {
                b.push_str(l);
                b.push('\n');
            }
            _ => {}
        }
    }
    blocks
}

/// The rows of the markdown table whose header starts with `header`, as cells.
fn table(text: &str, header: &str) -> Vec<Vec<String>> {
    let mut lines = text.lines().skip_while(|l| !l.starts_with(header));
    assert!(lines.next().is_some(), "no table \"{header}\"");
    lines
        .skip(1)
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            l.trim_matches('|')
                .split(" | ")
                .map(|c| c.trim().to_owned())
                .collect()
        })
        .collect()
}

/// The `code` spans of a cell.
fn codes(cell: &str) -> Vec<String> {
    cell.split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_owned)
        .collect()
}

#[test]
fn the_scenario_reference_lists_every_key_the_reader_takes() {
    let text = doc("scenarios.md");
    let top: Vec<String> = table(&text, "| key | type | unit | default | valid | what |")
        .iter()
        .flat_map(|row| codes(&row[0]))
        .collect();
    assert_eq!(
        top, TOP_KEYS,
        "the top-level table against the reader's keys"
    );
    let connection: Vec<String> = table(&text, "| key | type | default | valid | what |")
        .iter()
        .flat_map(|row| codes(&row[0]))
        .collect();
    assert_eq!(connection, CONNECTION_KEYS);
}

#[test]
fn the_ins_parameter_table_is_what_the_fmu_declares() {
    let text = doc("scenarios.md");
    let ins = cosim::Fmu::open(Path::new(&fmu("ins"))).unwrap();
    let md = ins.description();
    let rows = table(
        &text,
        "| parameter | unit | also accepted | default | range | what |",
    );
    let mut checked = 0;
    for row in &rows {
        for name in codes(&row[0]) {
            let v = ins
                .variable(&name)
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            let start = cosim::fmu::start_of(v).unwrap();
            let default = match &start {
                Value::String(s) => format!("`{s}`"),
                other => other.to_string().trim_end_matches(".0").to_owned(),
            };
            assert_eq!(row[3], default, "{name}: default");
            if let Some(unit) = v.unit() {
                let declared = md.units_for(v);
                assert_eq!(codes(&row[1]), [unit], "{name}: unit");
                assert_eq!(codes(&row[2]), declared[1..], "{name}: the units it takes");
                let (min, max) = match v.kind {
                    cosim::model_description::VariableKind::Real { ref attributes, .. } => {
                        (attributes.min, attributes.max)
                    }
                    _ => unreachable!(),
                };
                let range = match (min, max) {
                    (Some(lo), hi) if lo == 0.0 && hi.is_none_or(|h| h == f64::INFINITY) => "≥ 0",
                    (None, None) => "any",
                    other => panic!("{name}: document the range {other:?}"),
                };
                assert_eq!(row[4], range, "{name}: range");
            } else {
                assert_eq!(row[1], "—", "{name}: unit");
            }
            checked += 1;
        }
    }
    // Every parameter the custom grade reads, and every fixed IMU error, is in the table.
    for v in ins.description().model_variables.iter() {
        let d = v.description.as_deref().unwrap_or("");
        if d.starts_with("custom:") || d.starts_with("Fixed ") {
            assert!(
                rows.iter().any(|r| codes(&r[0]).contains(&v.name)),
                "{} is not in the table",
                v.name
            );
        }
    }
    assert!(checked >= 50, "{checked} parameters checked");
}

#[test]
fn the_complete_example_is_the_template_and_it_flies_as_written() {
    let text = doc("scenarios.md");
    assert!(
        toml_blocks(&text).iter().any(|b| b == TEMPLATE),
        "docs/scenarios.md does not show the template as it is"
    );
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let p = schuler(&["scenarios", "--template"], d);
    assert!(p.status.success(), "{}", stderr(&p));
    assert_eq!(String::from_utf8(p.stdout).unwrap(), TEMPLATE);
    std::fs::write(d.join("my.toml"), TEMPLATE).unwrap();
    let p = schuler(&["fly", "my.toml", "--quiet"], d);
    assert!(p.status.success(), "{}", stderr(&p));
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(d.join("out/my-flight-custom-seed1/summary.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(summary["completed"], true);
    assert_eq!(summary["end_time"], 600.0);
    assert_eq!(summary["grade"], "custom");
    // The datasheet values took effect: a custom IMU drifts.
    assert!(summary["final_horizontal_error_m"].as_f64().unwrap() > 1.0);
}

#[test]
fn the_mission_examples_fly() {
    let blocks = toml_blocks(&doc("missions.md"));
    assert_eq!(blocks.len(), 2, "a legs and a waypoint example");
    let tmp = tempfile::tempdir().unwrap();
    for (i, mission) in blocks.iter().enumerate() {
        let dir = tmp.path().join(format!("m{i}"));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("mission.toml"), mission).unwrap();
        let file: PathBuf = dir.join("scenario.toml");
        let text = "mission = \"mission.toml\"\nimu = \"ideal\"\n";
        let mut s = FlyScenario::parse(&file, text).unwrap();
        for (id, source, _) in &mut s.fmus {
            assert_eq!(*source, FmuSource::Shipped(id.clone()));
            *source = FmuSource::File(fmu(id).into());
        }
        s.apply(&Overrides {
            step: Some(0.1),
            output_interval: Some(10.0),
            ..Overrides::default()
        });
        let flight = Flight::prepare(&s).unwrap_or_else(|e| panic!("example {i}: {e:#}"));
        let flown = runner::fly::fly(&flight, &dir.join("out"), false).unwrap();
        let sum = &flown.summary;
        assert!(sum.completed, "example {i}: {:?}", sum.error);
        assert!(sum.end_time > 600.0, "example {i}: {} s", sum.end_time);
        // An ideal IMU at 10 Hz follows the truth to metres.
        assert!(
            sum.final_error[3] < 50.0,
            "example {i}: {:?}",
            sum.final_error
        );
    }
}
