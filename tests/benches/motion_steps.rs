//! Steps per second of the motion FMU through its C ABI, and what it costs a coupled flight.
//!
//! 1. The motion FMU alone: 360 000 doSteps of 0.01 s, each after one SetReal of its nine
//!    inputs (a 30° roll-in, turn and roll-out, repeated), reading its outputs never, every
//!    100th step (a 1 s output interval) or every step. Target: at least 5 M steps/s with
//!    the outputs read at the output interval.
//! 2. truth → motion → INS against truth → INS, London→Amsterdam, one hour at 100 Hz, best of
//!    3 each, measured in the same run. Target: the first within 1.3× the time of the second.
//! 3. Instructions (load-independent; when `valgrind` is on PATH and `MOTION_STEPS_CALLGRIND`
//!    is not `0`): the bench runs itself under `valgrind --tool=callgrind`, counting only inside
//!    [`counted`], for the motion alone (36 000 steps, outputs read every 100th) and for both
//!    coupled flights (the first 360 s): instructions per motion step and the coupled ratio.
//! 4. The same two flights as `schuler fly` flies them (the built `target/release/schuler`, or
//!    `$SCHULER_BIN`; skipped when absent), London→Amsterdam for the hour, output every hour:
//!    the master loop's `wall_time_s` (summary.json), best of 3 each, and with valgrind the
//!    instructions of `cosim::master::Master::run` less those of a one-step run (instantiation
//!    and initialization), per step.
//!
//! The motion FMU runs at its default 50 Hz frames; the harness steps it on its frames only,
//! as `schuler`'s master does, and reads the truth's outputs it takes only then.
//!
//! `cargo bench -p schuler-tests --bench motion_steps`

use std::time::Instant;

use schuler_tests::Instance;
use schuler_tests::coupled::{Coupled, MOTION_INPUTS, P, TRUTH_TO_MOTION, motion};

const STEPS: usize = 360_000;
const H: f64 = 0.01;
const G0: f64 = 9.806_65;

/// One period of the inputs: level, a 1°/s roll-in to 30°, a hold, a 10°/s roll-out.
fn signals() -> Vec<[f64; 9]> {
    let mut out = Vec::new();
    let mut phi: f64 = 0.0;
    for k in 0..12_000 {
        let t = k as f64 * H;
        let p = match t {
            t if (10.0..40.0).contains(&t) => 1f64.to_radians(),
            t if (100.0..103.0).contains(&t) => -10f64.to_radians(),
            _ => 0.0,
        };
        phi = (phi + p * H).clamp(0.0, 30f64.to_radians());
        let r = G0 * phi.tan() / 200.0;
        out.push([
            0.0,
            0.0,
            -G0 / phi.cos(),
            p,
            r * phi.sin(),
            r * phi.cos(),
            phi,
            0.0,
            0.0,
        ]);
    }
    out
}

/// The motion FMU initialized, its input and Real output value references.
fn alone_setup() -> (Instance, Vec<u32>, Vec<u32>) {
    let m = motion();
    let inst = Instance::quiet(&m.fmu, "bench");
    inst.init();
    let inputs: Vec<u32> = MOTION_INPUTS.iter().map(|n| m.vr(n)).collect();
    let outputs: Vec<u32> = schuler_tests::xml::scalar_variables(&m.fmu.xml)
        .into_iter()
        .filter(|v| v.causality == "output" && v.type_name == "Real")
        .map(|v| v.value_reference)
        .collect();
    (inst, inputs, outputs)
}

fn alone(every: usize) -> f64 {
    let (inst, inputs, outputs) = alone_setup();
    let signals = signals();
    let start = Instant::now();
    alone_steps(&inst, &inputs, &outputs, &signals, STEPS, every);
    STEPS as f64 / start.elapsed().as_secs_f64()
}

/// `steps` SetReal + doStep, the outputs read every `every`th step (never if 0).
fn alone_steps(
    inst: &Instance,
    inputs: &[u32],
    outputs: &[u32],
    signals: &[[f64; 9]],
    steps: usize,
    every: usize,
) {
    let m = motion();
    let mut values = vec![0.0; outputs.len()];
    for i in 0..steps {
        let t = i as f64 * H;
        let u = &signals[i % signals.len()];
        // SAFETY: `inst.c` is a live, initialized instance of the motion FMU; the arrays hold
        // one slot per value reference.
        unsafe {
            let s = (m.fmu.api.fmi2SetReal)(inst.c, inputs.as_ptr(), inputs.len(), u.as_ptr());
            assert_eq!(s, 0, "fmi2SetReal at {t}");
            let s = (m.fmu.api.fmi2DoStep)(inst.c, t, H, 1);
            assert_eq!(s, 0, "fmi2DoStep at {t}");
            if every > 0 && i % every == 0 {
                let s = (m.fmu.api.fmi2GetReal)(
                    inst.c,
                    outputs.as_ptr(),
                    outputs.len(),
                    values.as_mut_ptr(),
                );
                assert_eq!(s, 0, "fmi2GetReal at {t}");
            }
        }
    }
    std::hint::black_box(&values);
}

/// What truth → INS flies with: nothing more, the truth's outputs the motion FMU reads read
/// and dropped, or the motion FMU.
#[derive(Clone, Copy)]
enum Extra {
    None,
    TruthReads,
    Motion,
}

fn coupled_setup(extra: Extra) -> Coupled {
    let truth = [P::S("mission", "london-amsterdam")];
    let ins = [P::S("imu_grade", "navigation")];
    let mut c = match extra {
        Extra::Motion => Coupled::with_motion(&truth, &ins, &[]),
        _ => Coupled::new(&truth, &ins),
    };
    if let Extra::TruthReads = extra {
        let t = schuler_tests::coupled::truth();
        c.read_too(&TRUTH_TO_MOTION.map(|n| t.vr(n)));
    }
    c
}

fn coupled(extra: Extra) -> f64 {
    let mut c = coupled_setup(extra);
    let start = Instant::now();
    c.run(3600.0, H);
    start.elapsed().as_secs_f64()
}

/// What the callgrind child counts (`MOTION_STEPS_PART`).
const PART: &str = "MOTION_STEPS_PART";
/// Motion steps counted alone, and the coupled flight's length counted, s.
const COUNTED_STEPS: usize = 36_000;
const COUNTED_FLIGHT: f64 = 360.0;

/// The only code callgrind counts (`--toggle-collect`): the stepping, not the set-up.
#[inline(never)]
fn counted(work: &mut dyn FnMut()) {
    work();
}

/// In the callgrind child: runs one part inside [`counted`].
fn child(part: &str) {
    match part {
        "alone" => {
            let (inst, inputs, outputs) = alone_setup();
            let signals = signals();
            counted(&mut || alone_steps(&inst, &inputs, &outputs, &signals, COUNTED_STEPS, 100));
        }
        "ins" | "motion" => {
            let extra = if part == "ins" {
                Extra::None
            } else {
                Extra::Motion
            };
            let mut c = coupled_setup(extra);
            counted(&mut || c.run(COUNTED_FLIGHT, H));
        }
        _ => panic!("{PART}={part}: not alone, ins or motion"),
    }
}

/// The instructions callgrind counted in [`counted`] for `part`, or why there are none.
fn instructions(part: &str) -> Result<u64, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
    let out = dir.path().join("callgrind.out");
    let status = std::process::Command::new("valgrind")
        .arg("--tool=callgrind")
        .arg("--toggle-collect=*motion_steps::counted*")
        .arg(format!("--callgrind-out-file={}", out.display()))
        .arg(&exe)
        .env(PART, part)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .map_err(|e| format!("valgrind: {e}"))?;
    if !status.success() {
        return Err(format!(
            "valgrind {} with {PART}={part}: {status}",
            exe.display()
        ));
    }
    let text = std::fs::read_to_string(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let total = totals(&text).ok_or_else(|| format!("{}: no totals line", out.display()))?;
    if total == 0 {
        return Err(format!(
            "callgrind counted nothing in motion_steps::counted ({part})"
        ));
    }
    Ok(total)
}

fn callgrind_wanted() -> bool {
    std::env::var("MOTION_STEPS_CALLGRIND").as_deref() != Ok("0")
        && std::process::Command::new("valgrind")
            .arg("--version")
            .stdout(std::process::Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
}

/// The `schuler` binary, if built.
fn schuler_bin() -> Option<std::path::PathBuf> {
    let bin = std::env::var_os("SCHULER_BIN")
        .map(Into::into)
        .unwrap_or_else(|| {
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/release/schuler")
        });
    bin.is_file().then_some(bin)
}

/// `schuler fly` of London→Amsterdam to `stop` s (with the motion platform when `motion`),
/// output every hour, in `dir`: the master loop's wall time (summary.json's `wall_time_s`),
/// or under callgrind the instructions of `Master::run`.
fn schuler_fly(
    bin: &std::path::Path,
    dir: &std::path::Path,
    motion: bool,
    stop: f64,
    cg: bool,
) -> f64 {
    let scenario = dir.join(if motion { "motion.toml" } else { "plain.toml" });
    let mut text = "mission = \"london-amsterdam\"\nimu = \"navigation\"\n".to_owned();
    if motion {
        text.push_str("[motion]\n");
    }
    std::fs::write(&scenario, text).expect("scenario file");
    let out = dir.join(if motion { "out-motion" } else { "out-plain" });
    let cg_out = dir.join("callgrind.out");
    let mut cmd = if cg {
        let mut c = std::process::Command::new("valgrind");
        c.arg("--tool=callgrind")
            .arg("--toggle-collect=*cosim::master::Master::run*")
            .arg(format!("--callgrind-out-file={}", cg_out.display()))
            .arg(bin);
        c
    } else {
        std::process::Command::new(bin)
    };
    let status = cmd
        .arg("fly")
        .arg(&scenario)
        .args(["--quiet", "--output-interval", "3600", "--stop-time"])
        .arg(stop.to_string())
        .arg("--out")
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .expect("schuler fly");
    assert!(
        status.success(),
        "schuler fly {}: {status}",
        scenario.display()
    );
    if cg {
        let text = std::fs::read_to_string(&cg_out).expect("callgrind output");
        return totals(&text).expect("callgrind totals") as f64;
    }
    let summary = std::fs::read_to_string(out.join("summary.json")).expect("summary.json");
    let summary: serde_json::Value = serde_json::from_str(&summary).expect("summary.json is JSON");
    summary["wall_time_s"]
        .as_f64()
        .expect("wall_time_s a number in summary.json")
}

/// The total a callgrind output file counted.
fn totals(text: &str) -> Option<u64> {
    text.lines()
        .find_map(|l| {
            l.strip_prefix("totals:")
                .or_else(|| l.strip_prefix("summary:"))
        })
        .and_then(|v| v.split_whitespace().next()?.parse::<u64>().ok())
}

/// Part 4: the flights as `schuler fly` flies them.
fn product(callgrind: bool) {
    let Some(bin) = schuler_bin() else {
        println!(
            "schuler fly: skipped (no target/release/schuler; cargo build --release -p runner)"
        );
        return;
    };
    // The binary as built last: say which, and when, so that a stale one is seen.
    let built = std::fs::metadata(&bin)
        .and_then(|m| m.modified())
        .ok()
        .and_then(|m| std::time::SystemTime::now().duration_since(m).ok())
        .map_or("?".to_owned(), |d| {
            format!("{:.0} min ago", d.as_secs_f64() / 60.0)
        });
    println!("{} (built {built}):", bin.display());
    let dir = tempfile::tempdir().expect("temporary folder");
    let best = |motion: bool| {
        (0..3)
            .map(|_| schuler_fly(&bin, dir.path(), motion, 3600.0, false))
            .fold(f64::MAX, f64::min)
    };
    let (plain, motion) = (best(false), best(true));
    println!("schuler fly London-Amsterdam, 1 h, master loop (wall_time_s), best of 3:");
    println!("  truth -> ins:           {plain:.3} s");
    println!(
        "  truth -> motion -> ins: {motion:.3} s; ratio {:.3} (target <= 1.3)",
        motion / plain
    );
    if !callgrind {
        return;
    }
    let per_step = |motion: bool| {
        let hour = schuler_fly(&bin, dir.path(), motion, 3600.0, true);
        let one = schuler_fly(&bin, dir.path(), motion, H, true);
        (hour - one) / (3600.0 / H - 1.0)
    };
    let (plain, motion) = (per_step(false), per_step(true));
    println!(
        "  instructions a step of Master::run (less a one-step run): {plain:.0} and {motion:.0}; ratio {:.3} (target <= 1.3)",
        motion / plain
    );
}

fn main() {
    if let Ok(part) = std::env::var(PART) {
        child(&part);
        return;
    }
    let best = |f: &dyn Fn() -> f64| (0..5).map(|_| f()).fold(0.0f64, f64::max);
    println!("motion alone: {STEPS} doSteps of {H} s after a SetReal of its 9 inputs, best of 5");
    let never = best(&|| alone(0));
    let interval = best(&|| alone(100));
    let every = best(&|| alone(1));
    println!(
        "  outputs never read:            {:>6.2} M steps/s",
        never / 1e6
    );
    println!(
        "  outputs read every 100th step: {:>6.2} M steps/s (target >= 5)",
        interval / 1e6
    );
    println!(
        "  all outputs read every step:   {:>6.2} M steps/s",
        every / 1e6
    );
    let fastest = |m: Extra| (0..3).map(|_| coupled(m)).fold(f64::MAX, f64::min);
    let base = fastest(Extra::None);
    let reads = fastest(Extra::TruthReads);
    let with = fastest(Extra::Motion);
    println!("London-Amsterdam, 360000 coupled steps, navigation grade, best of 3:");
    println!(
        "  truth -> ins:           {base:.3} s ({:.2} M coupled steps/s)",
        0.36 / base
    );
    println!(
        "  truth -> ins, reading the motion's 9 truth outputs too: {reads:.3} s ({:.3}x)",
        reads / base
    );
    println!(
        "  truth -> motion -> ins: {with:.3} s ({:.2} M coupled steps/s)",
        0.36 / with
    );
    println!("  ratio {:.3} (target <= 1.3)", with / base);
    if !callgrind_wanted() {
        println!("instructions: skipped (no valgrind on PATH, or MOTION_STEPS_CALLGRIND=0)");
        product(false);
        return;
    }
    let count = |part: &str| instructions(part).unwrap_or_else(|e| panic!("{e}"));
    let (alone, ins, with) = (count("alone"), count("ins"), count("motion"));
    let flight = (COUNTED_FLIGHT / H).round();
    println!("instructions (callgrind, load-independent):");
    println!(
        "  motion alone, {COUNTED_STEPS} steps, outputs read every 100th: {:.0} a step \
         (SetReal + doStep through the C ABI)",
        alone as f64 / COUNTED_STEPS as f64
    );
    println!(
        "  truth -> ins, {flight} coupled steps: {:.0} a step",
        ins as f64 / flight
    );
    println!(
        "  truth -> motion -> ins: {:.0} a step; ratio {:.3} (target <= 1.3)",
        with as f64 / flight,
        with as f64 / ins as f64
    );
    product(true);
}
