//! Flies truth → gnss → ins (GNSS-aided) and truth → motion with the engine alone, and prints
//! every output of every FMU at each second as CSV, each number in its shortest round-trip
//! form: two runs print the same text exactly when they computed the same bits.
//!
//! The platform test flies it twice, once on Linux and once cross-compiled for Windows under
//! Wine with the FMUs' Windows binaries, and compares the two (`tests/python/test_windows.py`).
//!
//! ```sh
//! cargo run --release -p runner -- export          # writes target/fmu/*.fmu
//! cargo run --release -p cosim --example fly_record [FMU_DIR] [STOP_TIME_S] > flight.csv
//! ```

use std::io::Write;
use std::path::PathBuf;

use cosim::{Fmu, Kind, Master, Options, System, Value};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().unwrap_or_else(|| "target/fmu".into()));
    let stop: f64 = args.next().map(|s| s.parse()).transpose()?.unwrap_or(600.0);

    let mut s = System::new();
    for id in ["truth", "gnss", "ins", "motion"] {
        let path = dir.join(format!("{id}.fmu"));
        let fmu = Fmu::open(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        s.add_fmu(id, fmu)?;
    }
    // The IMU increments by name, the baro reference, the initial state (lat → lat0, …).
    s.connect_by_name("truth", "ins", Kind::Input, "")?;
    s.connect("truth.alt", "ins.alt_ref")?;
    s.connect_by_name("truth", "ins", Kind::Parameter, "0")?;
    // The receiver sees the true flight (lat → lat_true, …); the INS its fixes.
    s.connect_by_name("truth", "gnss", Kind::Input, "_true")?;
    for v in [
        "lat",
        "lon",
        "alt",
        "v_north",
        "v_east",
        "v_down",
        "fix_count",
    ] {
        s.connect(&format!("gnss.{v}"), &format!("ins.gnss_{v}"))?;
    }
    // The filter's errors against the truth.
    for v in [
        "lat", "lon", "alt", "v_north", "v_east", "v_down", "roll", "pitch", "yaw",
    ] {
        s.connect(&format!("truth.{v}"), &format!("ins.truth_{v}"))?;
    }
    // The motion platform under the aircraft's specific force, rates and attitude.
    for v in ["f_x", "f_y", "f_z", "w_x", "w_y", "w_z"] {
        s.connect(&format!("truth.{v}"), &format!("motion.{v}"))?;
    }
    for v in ["roll", "pitch", "yaw"] {
        s.connect(&format!("truth.{v}"), &format!("motion.aircraft_{v}"))?;
    }
    s.set("ins.imu_grade", "tactical")?;
    s.set("ins.seed", 7)?;
    s.set("gnss.seed", 1007)?;
    s.set("ins.gnss_aiding", "position")?;
    s.set("gnss.outage_start", 300.0)?;
    s.set("gnss.outage_duration", 60.0)?;

    let mut options = Options::new(stop, 0.01);
    options.output_interval = Some(1.0);
    let mut master = Master::new(&s, options)?;
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    writeln!(out, "time,{}", master.columns().join(","))?;
    let mut failed = None;
    let summary = master.run(|t, o| {
        let mut line = format!("{t:?}");
        for v in o.values() {
            match v {
                Value::Real(x) => line.push_str(&format!(",{x:?}")),
                other => line.push_str(&format!(",{other}")),
            }
        }
        if let Err(e) = writeln!(out, "{line}") {
            failed = Some(e);
        }
        Ok(())
    })?;
    if let Some(e) = failed {
        return Err(e.into());
    }
    out.flush()?;
    eprintln!(
        "{} coupled steps in {:.2} s",
        summary.steps,
        summary.elapsed.as_secs_f64()
    );
    Ok(())
}
