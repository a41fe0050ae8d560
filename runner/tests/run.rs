//! `schuler run` as a user types it: every output of every FMU as CSV, bad input refused in one
//! line, and the rows before an FMU error kept. (The engine's own tests are in `cosim/tests`.)

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The FMUs, exported once per test binary from the libraries built next to it. Only those
/// the tests use, so that a half-written FMU elsewhere in the workspace does not fail them.
fn fmu_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("master-fmus");
        for id in ["truth", "decay"] {
            runner::package::export(id, &dir)
                .unwrap()
                .unwrap_or_else(|| panic!("{id} exports no FMU"));
        }
        dir
    })
}

fn schuler(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_schuler"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn the_cli_writes_every_output_of_every_fmu_and_refuses_bad_input_in_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let decay = fmu_dir().join("decay.fmu");
    let truth = fmu_dir().join("truth.fmu");
    let d1 = format!("d1={}", decay.display());
    let d2 = format!("d2={}", decay.display());
    let out = dir.path().join("out.csv");
    let out_s = out.to_str().unwrap();
    let p = schuler(&[
        "run",
        "--fmu",
        &d1,
        "--fmu",
        &d2,
        "--connect",
        "d1.x=d2.u",
        "--set",
        "d1.u=0.5",
        "--stop-time",
        "1",
        "--step",
        "0.1",
        "--output-interval",
        "0.2",
        "--output",
        out_s,
    ]);
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    let csv = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "time,d1.x,d1.der_x,d1.steps,d2.x,d2.der_x,d2.steps"
    );
    assert_eq!(lines.len(), 7);
    assert!(lines[6].starts_with("1,"), "{}", lines[6]);

    let bad: &[&[&str]] = &[
        &["--connect", "d1.xx=d2.u"],
        &["--connect", "d3.x=d2.u"],
        &["--connect", "d1.x"],
        &["--set", "d1.k=abc"],
        &["--step", "0"],
        &["--step", "-0.1"],
        &["--output-interval", "0.15"],
        &["--fmu", "d3=/nonexistent/decay.fmu"],
    ];
    for extra in bad {
        let mut args = vec!["run", "--fmu", &d1, "--fmu", &d2, "--stop-time", "1"];
        if !extra.contains(&"--step") {
            args.extend(["--step", "0.1"]);
        }
        args.extend_from_slice(extra);
        let p = schuler(&args);
        let err = String::from_utf8_lossy(&p.stderr);
        assert!(!p.status.success(), "{extra:?} accepted");
        assert_eq!(err.lines().count(), 1, "{extra:?}: {err}");
        assert!(err.starts_with("error: "), "{extra:?}: {err}");
    }

    // The truth's mission ends at 3600 s: the rows up to there stay in the file.
    let t = format!("truth={}", truth.display());
    let p = schuler(&[
        "run",
        "--fmu",
        &t,
        "--stop-time",
        "3700",
        "--step",
        "100",
        "--output",
        out_s,
    ]);
    assert!(!p.status.success());
    let err = String::from_utf8_lossy(&p.stderr);
    assert!(
        err.contains("truth: fmi2DoStep at t = 3600 (step 100) returned Error"),
        "{err}"
    );
    let csv = std::fs::read_to_string(&out).unwrap();
    assert_eq!(csv.lines().count(), 1 + 37);
    assert!(csv.lines().last().unwrap().starts_with("3600,"));
}

#[test]
fn run_warns_of_inputs_and_initial_states_left_at_their_defaults() {
    let dir = tempfile::tempdir().unwrap();
    let ins = dir.path().join("ins");
    runner::package::export("ins", &ins).unwrap().unwrap();
    let s = |connections: &[&str], params: &[&str], settings: &[&str]| {
        let system = runner::run::Scenario {
            fmus: vec![
                format!("truth={}", fmu_dir().join("truth.fmu").display()),
                format!("ins={}", ins.join("ins.fmu").display()),
            ],
            connections: connections.iter().map(|c| c.to_string()).collect(),
            parameter_connections: params.iter().map(|c| c.to_string()).collect(),
            settings: settings.iter().map(|c| c.to_string()).collect(),
        }
        .system()
        .unwrap();
        runner::run::unwired(&system)
    };
    // Only the altitude connected, yaw0 and gnss_lat set: the 27 other inputs (12 IMU, 6
    // GNSS, 9 truth), and the initial state but
    // yaw0 (the truth feeds the INS, so its lat ... are what lat0 ... mean).
    let w = s(
        &["truth.alt=ins.alt_ref"],
        &[],
        &["ins.yaw0=1.3", "ins.gnss_lat=0.9"],
    );
    assert_eq!(w.len(), 2, "{w:#?}");
    assert!(
        w[0].starts_with("ins: 27 inputs neither connected nor set"),
        "{}",
        w[0]
    );
    assert!(w[0].contains("dtheta_x") && !w[0].contains("alt_ref") && !w[0].contains("gnss_lat,"));
    assert_eq!(
        w[1],
        "ins starts from its defaults lat0 = 0.899016741506, lon0 = -0.0020610942203, \
         alt0 = 10000.0, v_north0 = 0.0, v_east0 = 0.0, v_down0 = 0.0, roll0 = 0.0, \
         pitch0 = 0.0, not from truth's initial lat, lon, alt, v_north, v_east, v_down, roll, \
         pitch: --param-connect 'truth.*=ins.*0' connects them"
    );
    // Wired as docs/fmus.md wires it: the GNSS and NEES inputs alone, and the truth's own
    // lat0 ... (the INS feeds it nothing) never.
    let w = s(
        &["truth.alt=ins.alt_ref", "truth=ins"],
        &["truth.*=ins.*0"],
        &[],
    );
    assert_eq!(w.len(), 1, "{w:#?}");
    assert!(w[0].starts_with("ins: 16 inputs"), "{}", w[0]);
    assert!(w[0].contains("(0): gnss_lat, "), "{}", w[0]);
}
