//! `schuler export --ssp` and `schuler fly FILE.ssp`: the archive's layout, what the SSD
//! holds, the bound initial state, that flying the SSP flies exactly the default flight, and
//! the errors for broken SSPs.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

use cosim::{Algorithm, Kind, Master, Options};
use runner::scenario::{FmuSource, ParamValue};
use serde_json::Value;

const STATE: [&str; 9] = [
    "lat", "lon", "alt", "v_north", "v_east", "v_down", "roll", "pitch", "yaw",
];

/// A folder with truth.fmu, ins.fmu and flight.ssp, exported once per test binary by the CLI.
fn export_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("ssp-export");
        let _ = std::fs::remove_dir_all(&dir);
        let p = Command::new(env!("CARGO_BIN_EXE_schuler"))
            .args(["export", "--ssp", "--out"])
            .arg(&dir)
            .output()
            .unwrap();
        assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
        let listed = String::from_utf8_lossy(&p.stdout).into_owned();
        for f in ["truth.fmu", "ins.fmu", "flight.ssp"] {
            assert!(listed.contains(&*dir.join(f).to_string_lossy()), "{listed}");
        }
        dir
    })
}

fn ssp_file() -> PathBuf {
    export_dir().join("flight.ssp")
}

fn schuler(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_schuler"))
        .args(args)
        .current_dir(cwd)
        .output()
        .unwrap()
}

fn stderr(p: &Output) -> String {
    String::from_utf8_lossy(&p.stderr).into_owned()
}

fn entry(archive: &Path, name: &str) -> Vec<u8> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(archive).unwrap()).unwrap();
    let mut e = zip.by_name(name).unwrap();
    let mut bytes = Vec::new();
    e.read_to_end(&mut bytes).unwrap();
    bytes
}

#[test]
fn the_archive_holds_the_ssd_at_its_root_and_the_fmus_under_resources() {
    let path = ssp_file();
    let zip = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
    let mut names: Vec<&str> = zip.file_names().collect();
    names.sort();
    assert_eq!(
        names,
        [
            "SystemStructure.ssd",
            "resources/ins.fmu",
            "resources/truth.fmu"
        ]
    );
    for id in ["truth", "ins"] {
        assert!(
            entry(&path, &format!("resources/{id}.fmu"))
                == std::fs::read(export_dir().join(format!("{id}.fmu"))).unwrap(),
            "resources/{id}.fmu is not the exported {id}.fmu"
        );
    }
    let ssd = String::from_utf8(entry(&path, "SystemStructure.ssd")).unwrap();
    assert!(ssd.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"));
    for want in [
        "<ssd:Component name=\"truth\" type=\"application/x-fmu-sharedlibrary\" \
         source=\"resources/truth.fmu\"",
        "<ssd:Component name=\"ins\" type=\"application/x-fmu-sharedlibrary\" \
         source=\"resources/ins.fmu\"",
        "<ssd:Connector name=\"alt_ref\" kind=\"input\"><ssc:Real unit=\"m\"/></ssd:Connector>",
        "<ssd:Connector name=\"lat0\" kind=\"parameter\"><ssc:Real unit=\"rad\"/>",
        "<ssc:Unit name=\"m/s2\"><ssc:BaseUnit m=\"1\" s=\"-2\"/></ssc:Unit>",
        "<ssd:DefaultExperiment startTime=\"0.0\" stopTime=\"3600.0\"/>",
    ] {
        assert!(ssd.contains(want), "no {want}");
    }
}

#[test]
fn the_ssd_reads_back_as_the_default_flight() {
    let s = runner::load::scenario(&ssp_file().to_string_lossy()).unwrap();
    assert_eq!(s.name, "flight");
    assert!(
        s.description
            .as_deref()
            .unwrap()
            .contains("London -> Amsterdam")
    );
    let instances: Vec<(&str, &FmuSource)> =
        s.fmus.iter().map(|(n, src, _)| (n.as_str(), src)).collect();
    assert_eq!(
        instances,
        [
            (
                "truth",
                &FmuSource::Archive {
                    archive: ssp_file(),
                    entry: "resources/truth.fmu".into()
                }
            ),
            (
                "ins",
                &FmuSource::Archive {
                    archive: ssp_file(),
                    entry: "resources/ins.fmu".into()
                }
            ),
        ]
    );
    let c = s.connections.as_ref().unwrap();
    // The default flight reads increments, so only those and the altitude are wired.
    let mut want = vec![("truth.alt".to_owned(), "ins.alt_ref".to_owned())];
    for q in ["dtheta", "dvel"] {
        for a in ["x", "y", "z"] {
            want.push((format!("truth.{q}_{a}"), format!("ins.{q}_{a}")));
        }
    }
    want.sort();
    let mut got: Vec<(String, String)> = c.iter().map(|c| (c.from.clone(), c.to.clone())).collect();
    got.sort();
    assert_eq!(got, want);
    assert!(c.iter().all(|c| c.kind == Kind::Input));
    let p = |inst: &str, var: &str| {
        s.parameters
            .iter()
            .find(|p| p.instance == inst && p.var == var)
            .map(|p| p.value.clone())
    };
    assert_eq!(
        p("truth", "mission"),
        Some(ParamValue::Str("london-amsterdam".into()))
    );
    assert_eq!(
        p("ins", "imu_grade"),
        Some(ParamValue::Str("navigation".into()))
    );
    assert_eq!(p("ins", "seed"), Some(ParamValue::Integer(1)));
    assert_eq!(s.parameters.len(), 3 + STATE.len());
    assert_eq!(s.stop_time.as_ref().unwrap().0, 3600.0);
    assert_eq!(s.step.as_ref().unwrap().0, 0.01);
    assert_eq!(s.output_interval.as_ref().unwrap().0, 1.0);
    assert_eq!(s.algorithm, Some(Algorithm::GaussSeidel));
}

#[test]
fn the_bound_initial_state_is_exactly_the_truths_at_t0() {
    let s = runner::load::scenario(&ssp_file().to_string_lossy()).unwrap();
    let bound = |var: &str| match s
        .parameters
        .iter()
        .find(|p| p.instance == "ins" && p.var == var)
        .map(|p| &p.value)
    {
        Some(ParamValue::Float(x)) => *x,
        other => panic!("ins.{var} is bound to {other:?}"),
    };
    // The truth alone, as the default flight sets it up.
    let mut system = cosim::System::new();
    let truth = cosim::Fmu::open(&export_dir().join("truth.fmu")).unwrap();
    system.add_fmu("truth", truth).unwrap();
    system.set("truth.mission", "london-amsterdam").unwrap();
    let mut master = Master::new(&system, Options::new(0.01, 0.01)).unwrap();
    let mut first = None;
    master
        .run(|t, o| {
            if t == 0.0 {
                first = Some(STATE.map(|v| o.real(&format!("truth.{v}")).unwrap()));
            }
            Ok(())
        })
        .unwrap();
    let first = first.unwrap();
    for (v, x) in STATE.iter().zip(first) {
        assert_eq!(bound(&format!("{v}0")).to_bits(), x.to_bits(), "ins.{v}0");
    }
    // Not the truth's own mission parameters: those are rounder than what it computes.
    assert_ne!(bound("lat0"), 0.899016741506);
}

#[test]
fn flying_the_ssp_flies_exactly_the_default_flight() {
    let tmp = tempfile::tempdir().unwrap();
    let scenario = tmp.path().join("same.toml");
    std::fs::write(
        &scenario,
        format!(
            "mission = \"london-amsterdam\"\n[fmus]\ntruth = \"{}\"\nins = \"{}\"\n",
            export_dir().join("truth.fmu").display(),
            export_dir().join("ins.fmu").display()
        ),
    )
    .unwrap();
    let common = [
        "--stop-time",
        "30",
        "--seed",
        "3",
        "--imu",
        "tactical",
        "--quiet",
    ];
    let run = |what: &Path, out: &str| {
        let mut args = vec!["fly", what.to_str().unwrap(), "--out", out];
        args.extend(common);
        let p = schuler(&args, tmp.path());
        assert!(p.status.success(), "{}", stderr(&p));
        tmp.path().join(out)
    };
    let a = run(&ssp_file(), "ssp");
    let b = run(&scenario, "toml");
    let csv = |d: &Path| std::fs::read_to_string(d.join("trajectory.csv")).unwrap();
    assert!(csv(&a) == csv(&b), "the trajectories differ");
    assert_eq!(csv(&a).lines().count(), 32);
    let summary = |d: &Path| -> Value {
        serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap()).unwrap()
    };
    let (sa, sb) = (summary(&a), summary(&b));
    assert_eq!(sa["scenario"], "flight");
    for key in [
        "grade",
        "seed",
        "steps",
        "final_horizontal_error_m",
        "algorithm",
    ] {
        assert_eq!(sa[key], sb[key], "{key}");
    }
    assert_eq!(sa["grade"], "tactical");
    assert_eq!(sa["seed"], 3);
}

#[test]
fn the_ssps_defaults_come_from_its_annotation_and_default_experiment() {
    let tmp = tempfile::tempdir().unwrap();
    let text = String::from_utf8(entry(&ssp_file(), "SystemStructure.ssd"))
        .unwrap()
        .replace("stopTime=\"3600.0\"", "stopTime=\"2.5\"")
        .replace("step=\"0.01\"", "step=\"0.05\"")
        .replace("outputInterval=\"1.0\"", "outputInterval=\"0.5\"")
        .replace("algorithm=\"gauss-seidel\"", "algorithm=\"jacobi\"");
    let path = rewrite(tmp.path(), "short.ssp", &text, true);
    let p = schuler(
        &["fly", path.to_str().unwrap(), "--out", "o", "--quiet"],
        tmp.path(),
    );
    assert!(p.status.success(), "{}", stderr(&p));
    let s: Value =
        serde_json::from_str(&std::fs::read_to_string(tmp.path().join("o/summary.json")).unwrap())
            .unwrap();
    assert_eq!(s["stop_time"], 2.5);
    assert_eq!(s["step"], 0.05);
    assert_eq!(s["steps"], 50);
    assert_eq!(s["rows"], 6);
    assert_eq!(s["algorithm"], "jacobi");
}

/// An SSP with this SSD text and (when `fmus`) the exported FMUs.
fn rewrite(dir: &Path, name: &str, ssd: &str, fmus: bool) -> PathBuf {
    let path = dir.join(name);
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let o = zip::write::SimpleFileOptions::default();
    zip.start_file("SystemStructure.ssd", o).unwrap();
    zip.write_all(ssd.as_bytes()).unwrap();
    if fmus {
        for id in ["truth", "ins"] {
            zip.start_file(format!("resources/{id}.fmu"), o).unwrap();
            zip.write_all(&std::fs::read(export_dir().join(format!("{id}.fmu"))).unwrap())
                .unwrap();
        }
    }
    zip.finish().unwrap();
    path
}

#[test]
fn broken_ssps_are_one_line_naming_the_place_and_write_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let good = String::from_utf8(entry(&ssp_file(), "SystemStructure.ssd")).unwrap();
    let line_of = |text: &str, pat: &str| text[..text.find(pat).unwrap()].matches('\n').count() + 1;
    let alt = "startConnector=\"alt\"";
    let cases: Vec<(PathBuf, String)> = vec![
        (
            rewrite(
                tmp.path(),
                "a.ssp",
                &good.replace(alt, "startConnector=\"altt\""),
                true,
            ),
            format!(
                "a.ssp/SystemStructure.ssd:{}:7: component truth declares no connector altt",
                line_of(&good, alt)
            ),
        ),
        (
            rewrite(tmp.path(), "b.ssp", &good, false),
            format!(
                "b.ssp/SystemStructure.ssd:{}:7: component truth: the archive has no \
                 resources/truth.fmu",
                line_of(&good, "<ssd:Component name=\"truth\"")
            ),
        ),
        (
            rewrite(
                tmp.path(),
                "c.ssp",
                &good.replace("name=\"seed\"><ssv:Integer", "name=\"sed\"><ssv:Integer"),
                true,
            ),
            format!(
                "c.ssp/SystemStructure.ssd:{}:19: ins.sed: unknown variable \"sed\" (did you \
                 mean seed",
                line_of(&good, "name=\"seed\"><ssv:Integer")
            ),
        ),
        (
            rewrite(
                tmp.path(),
                "d.ssp",
                &good.replace("<ssd:Elements>", "<ssd:Elements"),
                true,
            ),
            "d.ssp/SystemStructure.ssd:".into(),
        ),
        (
            {
                let p = tmp.path().join("e.ssp");
                std::fs::write(&p, "not a zip").unwrap();
                p
            },
            "e.ssp: not an SSP (not a zip archive".into(),
        ),
    ];
    for (path, want) in cases {
        let p = schuler(
            &["fly", path.to_str().unwrap(), "--out", "o", "--quiet"],
            tmp.path(),
        );
        assert!(!p.status.success());
        let e = stderr(&p);
        let e = e
            .trim_end()
            .replace(&format!("{}/", tmp.path().display()), "");
        assert!(
            e.starts_with(&format!("error: {want}")),
            "want {want}\n got {e}"
        );
        assert!(!e.contains('\n'), "{e}");
        assert!(!tmp.path().join("o").exists());
    }
}
