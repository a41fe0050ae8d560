//! `schuler export`, `info`, `simulate` and `run`: the arguments, and where their output goes.

use std::io::Write;
use std::path::PathBuf;

use anyhow::{Context, Result};

use cosim::{Algorithm, Fmu, Master, Options};

use crate::console;
use crate::run::{self, Scenario};
use crate::{dist, info, package, platforms, ssp};

/// `schuler export`'s command line.
#[derive(Debug, Clone, clap::Args)]
#[command(after_help = "\
Examples:
  schuler export
  schuler export --test-fmus --ssp --out target/fmu
  schuler export --platforms linux64,win64 --out target/fmu-portable
  schuler export --dist dist")]
pub struct ExportArgs {
    /// Output folder.
    #[arg(long, value_name = "DIR", default_value = "target/fmu")]
    pub out: PathBuf,
    /// Also package the test FMUs of the export layer (decay.fmu).
    #[arg(long)]
    pub test_fmus: bool,
    /// Also write flight.ssp: the default flight as an SSP 1.0 system of the two FMUs.
    #[arg(long)]
    pub ssp: bool,
    /// Package the FMU libraries of this folder instead of those built next to schuler, e.g.
    /// the portable ones of `cargo zigbuild --release --target x86_64-unknown-linux-gnu.2.17`
    /// in `target/x86_64-unknown-linux-gnu/release`; default: the libraries built next to
    /// schuler.
    #[arg(long, value_name = "DIR", conflicts_with = "platforms")]
    pub lib_dir: Option<PathBuf>,
    /// Build the FMU libraries for these platforms from Schuler's source tree and put them all
    /// in each FMU: a comma-separated list of linux64 (glibc 2.17, cargo zigbuild), win64
    /// (MinGW-w64, system DLLs only), darwin64 and aarch64-darwin (cargo zigbuild), or all.
    /// By default the libraries built next to schuler, for this machine alone.
    #[arg(long, value_name = "LIST")]
    pub platforms: Option<String>,
    /// Write the set of files to hand out into DIR: every FMU for every platform, FMI 2.0 and
    /// 3.0, flight.ssp, README.txt and SHA256SUMS; by default no distribution, the FMUs of --out.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["out", "test_fmus", "ssp", "lib_dir", "platforms"])]
    pub dist: Option<PathBuf>,
}

/// `schuler info`'s command line.
#[derive(Debug, Clone, clap::Args)]
#[command(after_help = "\
Examples:
  schuler info target/fmu/ins.fmu
  schuler info some-other-tool.fmu")]
pub struct InfoArgs {
    /// The FMU file (.fmu) to describe: any FMI 2.0 FMU.
    pub fmu: PathBuf,
}

/// `schuler simulate`'s command line.
#[derive(Debug, Clone, clap::Args)]
#[command(after_help = "\
Examples:
  schuler simulate target/fmu/truth.fmu --stop-time 600 --step 0.01 --output truth.csv
  schuler simulate target/fmu/truth.fmu --start-value mission=london-glasgow --output glasgow.csv")]
pub struct SimulateArgs {
    /// The FMU file (.fmu) to run: any FMI 2.0 Co-Simulation FMU.
    pub fmu: PathBuf,
    /// Start time (s).
    #[arg(long, value_name = "T", default_value_t = 0.0)]
    pub start_time: f64,
    /// Stop time (s); default: the FMU's DefaultExperiment stopTime, else the start time + 1 s.
    #[arg(long, value_name = "T")]
    pub stop_time: Option<f64>,
    /// Communication step size (s); default: the FMU's DefaultExperiment stepSize, else 0.01.
    #[arg(long, value_name = "H")]
    pub step: Option<f64>,
    /// NAME=VALUE set before initialization (a Real may carry a unit the FMU declares for it:
    /// "k=0.5 1/s"); repeatable.
    #[arg(long = "start-value", value_name = "NAME=VALUE")]
    pub start_values: Vec<String>,
    /// Time between CSV rows (s), an integer multiple of the step; default: every step.
    #[arg(long, value_name = "DT", allow_negative_numbers = true)]
    pub output_interval: Option<f64>,
    /// The variables to write, in this order (comma-separated or repeated: lat,lon,alt);
    /// default: every output.
    #[arg(long, value_name = "NAME,...", value_delimiter = ',')]
    pub output_variables: Vec<String>,
    /// CSV file to write; default: standard output.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Pass loggingOn = true to the FMU and show its informational messages.
    #[arg(long)]
    pub log: bool,
}

/// `schuler run`'s command line.
#[derive(Debug, Clone, clap::Args)]
#[command(after_help = "\
Examples:
  schuler run --fmu truth=target/fmu/truth.fmu --fmu ins=target/fmu/ins.fmu \\
      --connect truth=ins --connect truth.alt=ins.alt_ref \\
      --param-connect truth.lat=ins.lat0 --param-connect truth.lon=ins.lon0 \\
      --set ins.imu_grade=tactical --stop-time 600 --step 0.01 --output-interval 1 --output run.csv
  schuler run --fmu a=target/fmu/decay.fmu --fmu b=target/fmu/decay.fmu --connect a.x=b.u \\
      --stop-time 10 --step 0.1 --algorithm jacobi")]
pub struct RunArgs {
    /// An FMU and its instance name; repeatable.
    #[arg(long = "fmu", value_name = "NAME=PATH", required = true)]
    pub fmus: Vec<String>,
    /// Output A.x feeds input B.u at every step; `A=B` connects every output of A to the
    /// input of the same name of B, `A.*=B.*SUFFIX` each output x to the input x + SUFFIX.
    /// Repeatable.
    #[arg(long = "connect", value_name = "A.x=B.u")]
    pub connections: Vec<String>,
    /// Output A.x sets parameter B.p once, during initialization; `A=B` and `A.*=B.*SUFFIX`
    /// by name, as for --connect (`truth.*=ins.*0`: lat -> lat0 ...). Repeatable.
    #[arg(long = "param-connect", value_name = "A.x=B.p")]
    pub parameter_connections: Vec<String>,
    /// Set a parameter or start value before initialization (a Real may carry a unit its FMU
    /// declares for it: "ins.gyro_bias_x=0.01 deg/h"). Repeatable.
    #[arg(long = "set", value_name = "NAME.var=VALUE")]
    pub settings: Vec<String>,
    /// Start time (s).
    #[arg(
        long,
        value_name = "T",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    pub start_time: f64,
    /// Stop time (s).
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    pub stop_time: f64,
    /// Communication step size (s).
    #[arg(long, value_name = "H", allow_negative_numbers = true)]
    pub step: f64,
    /// gauss-seidel (sequential, newest values; no algebraic loops) or jacobi (parallel,
    /// values from the start of the step).
    #[arg(long, default_value = "gauss-seidel")]
    pub algorithm: Algorithm,
    /// Time between CSV rows (s), an integer multiple of the step; default: every step.
    #[arg(long, value_name = "DT", allow_negative_numbers = true)]
    pub output_interval: Option<f64>,
    /// CSV file to write; default: standard output.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Pass loggingOn = true to the FMUs and show their informational messages.
    #[arg(long)]
    pub log: bool,
}

/// `schuler export`: the FMUs (and the SSP), one written path a line.
pub fn export(a: ExportArgs) -> Result<()> {
    // The toolchains are checked before the output folder is made.
    if let Some(dir) = &a.dist {
        let tools = platforms::check(&dist::platforms())?;
        let _owned = crate::files::OutputLock::take(dir)?;
        for p in dist::write(dir, &tools)? {
            println!("{}", p.display());
        }
        return Ok(());
    }
    let platforms = match a.platforms.as_deref() {
        Some(list) => {
            let p = platforms::parse_list(list)?;
            Some((platforms::check(&p)?, p))
        }
        None => None,
    };
    let _owned = crate::files::OutputLock::take(&a.out)?;
    let mut written = match platforms {
        Some((tools, p)) => {
            package::export_platforms(&a.out, &package::identifiers(a.test_fmus), &p, &tools)?
        }
        None => package::export_all(&a.out, a.test_fmus, a.lib_dir.as_deref())?,
    };
    if a.ssp {
        written.push(ssp::export(&a.out)?);
    }
    if written.is_empty() {
        println!("no FMU crate exports an FMU yet");
    }
    for p in written {
        println!("{}", p.display());
    }
    Ok(())
}

/// `schuler info`.
pub fn info(a: InfoArgs) -> Result<()> {
    let fmu = Fmu::open(&a.fmu)?;
    print!("{}", info::info(&fmu));
    Ok(())
}

/// Opens `output` (or standard output) and hands it to `write`; a failure writing a file
/// names what was kept there (`kept` turns the error into the message).
fn to_csv<T>(
    output: Option<&PathBuf>,
    write: impl FnOnce(&mut dyn Write) -> Result<T>,
    kept: impl FnOnce(anyhow::Error, &PathBuf) -> anyhow::Error,
) -> Result<()> {
    match output {
        Some(file) => {
            let f = std::fs::File::create(file)
                .with_context(|| format!("cannot create {}", file.display()))?;
            let mut w = std::io::BufWriter::new(f);
            write(&mut w).map_err(|e| kept(e, file))?;
        }
        None => {
            let stdout = std::io::stdout();
            let mut w = std::io::BufWriter::new(stdout.lock());
            write(&mut w)?;
            w.flush()?;
        }
    }
    Ok(())
}

/// `schuler simulate`.
pub fn simulate(a: SimulateArgs) -> Result<()> {
    console::install_logger(a.log);
    let path = a.fmu;
    let fmu = Fmu::open(&path)?;
    let experiment = fmu.description().default_experiment;
    let options = Options {
        start_time: a.start_time,
        stop_time: a
            .stop_time
            .or(experiment.and_then(|e| e.stop_time))
            .unwrap_or(a.start_time + 1.0),
        step: a
            .step
            .or(experiment.and_then(|e| e.step_size))
            .unwrap_or(1e-2),
        output_interval: a.output_interval,
        logging: a.log,
        ..Options::new(0.0, 0.0)
    };
    options.grid()?;
    let record = (!a.output_variables.is_empty()).then_some(a.output_variables.as_slice());
    // Everything is checked before the file is created: a refused run writes nothing.
    let (system, names) = run::simulation(fmu, &a.start_values, record)?;
    let mut master = Master::new(&system, options)?;
    to_csv(
        a.output.as_ref(),
        |w| run::simulate_to_csv(&mut master, &names, w),
        |e, file| {
            e.context(format!(
                "{} (rows so far kept in {})",
                path.display(),
                file.display()
            ))
        },
    )
}

/// `schuler run`.
pub fn run(a: RunArgs) -> Result<()> {
    console::install_logger(a.log);
    let options = Options {
        start_time: a.start_time,
        stop_time: a.stop_time,
        step: a.step,
        algorithm: a.algorithm,
        output_interval: a.output_interval,
        logging: a.log,
    };
    let system = Scenario {
        fmus: a.fmus,
        connections: a.connections,
        parameter_connections: a.parameter_connections,
        settings: a.settings,
    }
    .system()?;
    let mut master = Master::new(&system, options)?;
    for w in run::unwired(&system) {
        eprintln!("warning: {w}");
    }
    to_csv(
        a.output.as_ref(),
        |w| run::run_to_csv(&mut master, w),
        |e, file| anyhow::anyhow!("{e:#} (rows so far kept in {})", file.display()),
    )
}
