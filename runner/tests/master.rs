//! The co-simulation master against closed forms: two decay FMUs chained or in a loop have
//! a known step-by-step answer under zero-order hold, for Gauss–Seidel and for Jacobi; and
//! the truth FMU for parameter connections and for an FMU failing mid-run.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use runner::fmu::Fmu;
use runner::master::{Algorithm, Kind, Master, Options, Outputs, System};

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

fn open(id: &str) -> Fmu {
    Fmu::open(&fmu_dir().join(format!("{id}.fmu"))).unwrap()
}

/// decay1 (k 0.7, x0 2, u 0.5) and decay2 (k 1.3, x0 −1).
fn two_decays() -> System {
    let mut s = System::new();
    s.add_fmu("decay1", open("decay")).unwrap();
    s.add_fmu("decay2", open("decay")).unwrap();
    for (var, value) in [
        ("decay1.k", "0.7"),
        ("decay1.x0", "2"),
        ("decay1.u", "0.5"),
        ("decay2.k", "1.3"),
        ("decay2.x0", "-1"),
    ] {
        s.set(var, value).unwrap();
    }
    s
}

const K1: f64 = 0.7;
const K2: f64 = 1.3;

/// The exact step of dx/dt = −k x + u over h with u held: what the decay FMU computes.
fn zoh(x: f64, u: f64, k: f64, h: f64) -> f64 {
    x * (-k * h).exp() - u * (-k * h).exp_m1() / k
}

/// Runs and returns (t, the named Reals) at every report.
fn run(system: &System, options: Options, names: &[&str]) -> anyhow::Result<Vec<(f64, Vec<f64>)>> {
    let mut rows = Vec::new();
    let mut master = Master::new(system, options)?;
    master.run(|t, o: &Outputs| {
        rows.push((t, names.iter().map(|n| o.real(n).unwrap()).collect()));
        Ok(())
    })?;
    Ok(rows)
}

fn error_of(system: &System, options: Options) -> String {
    match Master::new(system, options) {
        Ok(_) => panic!("accepted"),
        Err(e) => format!("{e:#}"),
    }
}

fn assert_close(got: f64, want: f64, what: &str) {
    let tol = 1e-12 * want.abs().max(1e-300);
    assert!((got - want).abs() <= tol, "{what}: {got} vs {want}");
}

/// The communication points as the master computes them, start + i·h.
fn grid(h: f64, n: usize) -> Vec<f64> {
    (0..=n).map(|i| i as f64 * h).collect()
}

#[test]
fn gauss_seidel_chain_is_the_zero_order_hold_recursion_with_newest_values() {
    let mut s = two_decays();
    s.connect("decay1.x", "decay2.u").unwrap();
    let (h, n) = (0.01, 200);
    let rows = run(
        &s,
        Options::new(2.0, h),
        &["decay1.x", "decay2.x", "decay2.der_x"],
    )
    .unwrap();
    assert_eq!(rows.len(), n + 1);
    let t = grid(h, n);
    let (mut x1, mut x2) = (2.0, -1.0);
    for (i, (ti, v)) in rows.iter().enumerate() {
        assert_eq!(*ti, if i == n { 2.0 } else { t[i] });
        assert_close(v[0], x1, &format!("x1 at step {i}"));
        assert_close(v[1], x2, &format!("x2 at step {i}"));
        // The input decay2 saw over the step that ended here is x1 here: no lag.
        assert_close(v[2], -K2 * x2 + x1, &format!("der_x2 at step {i}"));
        if i < n {
            let dt = rows[i + 1].0 - ti;
            x1 = zoh(x1, 0.5, K1, dt);
            x2 = zoh(x2, x1, K2, dt);
        }
    }
}

#[test]
fn jacobi_chain_lags_one_step() {
    let mut s = two_decays();
    s.connect("decay1.x", "decay2.u").unwrap();
    let mut o = Options::new(2.0, 0.01);
    o.algorithm = Algorithm::Jacobi;
    let rows = run(&s, o, &["decay1.x", "decay2.x"]).unwrap();
    assert_eq!(rows.len(), 201);
    let (mut x1, mut x2) = (2.0, -1.0);
    for (i, (ti, v)) in rows.iter().enumerate() {
        assert_close(v[0], x1, &format!("x1 at step {i}"));
        assert_close(v[1], x2, &format!("x2 at step {i}"));
        if let Some((t1, _)) = rows.get(i + 1) {
            let dt = t1 - ti;
            (x1, x2) = (zoh(x1, 0.5, K1, dt), zoh(x2, x1, K2, dt));
        }
    }
}

#[test]
fn an_algebraic_loop_is_refused_by_gauss_seidel_and_run_by_jacobi() {
    let mut s = two_decays();
    s.parameters.retain(|(r, _)| r.var != "u");
    s.connect("decay1.x", "decay2.u").unwrap();
    s.connect("decay2.x", "decay1.u").unwrap();
    let e = error_of(&s, Options::new(1.0, 0.1));
    assert!(
        e.contains("algebraic loop: decay1.x -> decay2.u -> decay2.x -> decay1.u"),
        "{e}"
    );
    let mut o = Options::new(1.0, 0.1);
    o.algorithm = Algorithm::Jacobi;
    let rows = run(&s, o, &["decay1.x", "decay2.x", "decay1.der_x"]).unwrap();
    assert_eq!(rows.len(), 11);
    let (mut x1, mut x2) = (2.0, -1.0);
    // At initialization the loop's inputs are already propagated, so der_x is consistent.
    assert_close(rows[0].1[2], -K1 * x1 + x2, "der_x1 at the start");
    for (i, (ti, v)) in rows.iter().enumerate() {
        assert_close(v[0], x1, &format!("x1 at step {i}"));
        assert_close(v[1], x2, &format!("x2 at step {i}"));
        if let Some((t1, _)) = rows.get(i + 1) {
            let dt = t1 - ti;
            (x1, x2) = (zoh(x1, x2, K1, dt), zoh(x2, x1, K2, dt));
        }
    }
}

#[test]
fn a_parameter_connection_starts_the_target_from_the_sources_initial_output() {
    // The target comes first in the system: the initialization order must still put the
    // truth first.
    let mut s = System::new();
    s.add_fmu("decay", open("decay")).unwrap();
    s.add_fmu("truth", open("truth")).unwrap();
    s.connect_parameter("truth.alt", "decay.x0").unwrap();
    s.set("decay.k", "0").unwrap();
    let rows = run(&s, Options::new(10.0, 1.0), &["truth.alt", "decay.x"]).unwrap();
    let alt0 = rows[0].1[0];
    assert!((alt0 - 10000.0).abs() < 1e-6, "{alt0}");
    for (t, v) in &rows {
        assert_eq!(v[1], alt0, "decay.x at t = {t}");
    }
}

#[test]
fn parameters_connect_by_name_with_a_suffix() {
    let mut s = two_decays();
    let n = s
        .connect_by_name("decay1", "decay2", Kind::Parameter, "0")
        .unwrap();
    assert_eq!(n, 1, "x → x0");
    s.parameters.retain(|(r, _)| r.to_string() != "decay2.x0");
    let rows = run(&s, Options::new(0.1, 0.1), &["decay2.x"]).unwrap();
    assert_eq!(rows[0].1[0], 2.0);
    let e = s
        .connect_by_name("decay1", "decay2", Kind::Input, "")
        .unwrap_err();
    assert!(e.to_string().contains("no output"), "{e}");
}

#[test]
fn an_fmu_error_stops_the_run_and_keeps_the_rows_before_it() {
    let mut s = System::new();
    s.add_fmu("truth", open("truth")).unwrap();
    s.add_fmu("decay", open("decay")).unwrap();
    s.connect("truth.alt", "decay.u").unwrap();
    let mut times = Vec::new();
    let mut master = Master::new(&s, Options::new(3700.0, 50.0)).unwrap();
    let e = master
        .run(|t, _| {
            times.push(t);
            Ok(())
        })
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("truth") && e.contains("3600") && e.contains("Error"),
        "{e}"
    );
    assert_eq!(times.len(), 73);
    assert_eq!(times.last(), Some(&3600.0));
}

#[test]
fn reports_come_every_output_interval_and_at_the_stop_time() {
    let mut s = two_decays();
    s.connect("decay1.x", "decay2.u").unwrap();
    let mut o = Options::new(1.05, 0.1);
    o.output_interval = Some(0.5);
    let rows = run(&s, o, &["decay1.x"]).unwrap();
    let times: Vec<f64> = rows.iter().map(|r| r.0).collect();
    assert_eq!(times, [0.0, 0.5, 1.0, 1.05]);
    // Constant input: the exact solution, whatever the (last, shorter) step.
    for (t, v) in &rows {
        let exact = 0.5 / K1 + (2.0 - 0.5 / K1) * (-K1 * t).exp();
        assert!(
            (v[0] - exact).abs() <= 1e-12 * exact,
            "{t}: {} vs {exact}",
            v[0]
        );
    }
}

#[test]
fn bad_systems_are_refused_before_running() {
    let base = Options::new(1.0, 0.1);
    let with = |f: &dyn Fn(&mut System)| {
        let mut s = two_decays();
        f(&mut s);
        error_of(&s, base.clone())
    };
    let cases: Vec<(String, &str)> = vec![
        (
            with(&|s| s.connect("decay1.xx", "decay2.u").unwrap()),
            "decay1.xx: unknown variable \"xx\" (did you mean x",
        ),
        (
            with(&|s| s.connect("decay3.x", "decay2.u").unwrap()),
            "unknown FMU instance \"decay3\" (did you mean decay1, decay2)",
        ),
        (
            with(&|s| s.connect("decay1.x", "decay2.x").unwrap()),
            "decay2.x is not an input (causality output)",
        ),
        (
            with(&|s| s.connect("decay1.u", "decay2.u").unwrap()),
            "not an output",
        ),
        (
            with(&|s| s.connect("decay1.steps", "decay2.u").unwrap()),
            "decay1.steps is Integer but decay2.u is Real",
        ),
        (
            with(&|s| {
                s.connect("decay1.x", "decay2.u").unwrap();
                s.connect("decay1.der_x", "decay2.u").unwrap();
            }),
            "decay2.u is connected twice",
        ),
        (
            with(&|s| s.connect_parameter("decay1.x", "decay2.u").unwrap()),
            "decay2.u is not a settable parameter",
        ),
        (
            with(&|s| {
                s.connect_parameter("decay1.x", "decay2.x0").unwrap();
            }),
            "decay2.x0 is both set and connected from decay1.x",
        ),
        (
            with(&|s| s.set("decay1.k", "fast").unwrap()),
            "decay1.k = fast: \"fast\" is not a number",
        ),
        (
            with(&|s| s.set("decay1.x", "1").unwrap()),
            "decay1.x cannot be set (causality output)",
        ),
    ];
    for (got, want) in cases {
        assert!(got.contains(want), "{got:?} lacks {want:?}");
    }
    let s = two_decays();
    for (o, want) in [
        (Options::new(1.0, 0.0), "step must be > 0"),
        (Options::new(1.0, -0.1), "step must be > 0"),
        (Options::new(0.0, 0.1), "stop time must be >"),
        (
            Options {
                output_interval: Some(0.15),
                ..Options::new(1.0, 0.1)
            },
            "not an integer multiple of the step",
        ),
    ] {
        let e = error_of(&s, o);
        assert!(e.contains(want), "{e}");
    }
    let mut s = System::new();
    s.add_fmu("a", open("decay")).unwrap();
    assert!(s.add_fmu("a", open("decay")).is_err());
    assert!(s.add_fmu("a.b", open("decay")).is_err());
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

/// Coupled steps per second of the truth feeding a decay FMU, for the lean-loop target
/// (≥ 3 M/s for truth → ins): `cargo test --release -p runner --test master -- --ignored
/// --nocapture`.
#[test]
#[ignore = "a measurement, meaningful in release builds only"]
fn throughput_of_truth_into_decay() {
    let mut s = System::new();
    s.add_fmu("truth", open("truth")).unwrap();
    s.add_fmu("decay", open("decay")).unwrap();
    s.connect("truth.alt", "decay.u").unwrap();
    s.record = Some(vec![runner::master::VarRef::new("decay", "x")]);
    let mut o = Options::new(3600.0, 0.001);
    o.output_interval = Some(1.0);
    let mut master = Master::new(&s, o).unwrap();
    let summary = master.run(|_, _| Ok(())).unwrap();
    let rate = summary.steps as f64 / summary.elapsed.as_secs_f64();
    println!(
        "{} coupled steps in {:.3} s: {:.2} M steps/s",
        summary.steps,
        summary.elapsed.as_secs_f64(),
        rate / 1e6
    );
}
