//! `schuler`: the command line over the `runner` library.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use runner::flight::{self, FlyScenario, Overrides};
use runner::fly;
use runner::master::{Algorithm, Master, Options};
use runner::scenario::{self, Scenario};
use runner::{fmu::Fmu, package, simulate};

#[derive(Parser)]
#[command(
    name = "schuler",
    version,
    about = "Inertial navigation drift on a real flight, as FMI 2.0 co-simulation"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Package the FMUs (one .fmu per FMU crate) into a folder.
    Export {
        /// Output folder.
        #[arg(long, default_value = "target/fmu")]
        out: PathBuf,
        /// Also package the test FMUs of the export layer (decay.fmu).
        #[arg(long)]
        test_fmus: bool,
        /// Also write flight.ssp: the default flight as an SSP 1.0 system of the two FMUs.
        #[arg(long)]
        ssp: bool,
    },
    /// Show an FMU's variables, units and capabilities.
    Info { fmu: PathBuf },
    /// Run one FMU alone at a fixed step and write its outputs as CSV.
    Simulate {
        fmu: PathBuf,
        #[arg(long, default_value_t = 0.0)]
        start_time: f64,
        #[arg(long)]
        stop_time: Option<f64>,
        /// Communication step size (s); default: the FMU's DefaultExperiment stepSize.
        #[arg(long)]
        step: Option<f64>,
        /// NAME=VALUE set before initialization; repeatable.
        #[arg(long = "start-value", value_name = "NAME=VALUE")]
        start_values: Vec<String>,
        /// CSV file to write; default: standard output.
        #[arg(long)]
        output: Option<PathBuf>,
        /// Pass loggingOn = true to the FMU and show its informational messages.
        #[arg(long)]
        log: bool,
    },
    /// Co-simulate coupled FMUs at a fixed communication step and write every output as CSV
    /// (columns `time`, then `NAME.var` for every output of every FMU).
    Run {
        /// An FMU and its instance name; repeatable.
        #[arg(long = "fmu", value_name = "NAME=PATH", required = true)]
        fmus: Vec<String>,
        /// Output A.x feeds input B.u at every step; `A=B` connects every output of A to the
        /// input of the same name of B. Repeatable.
        #[arg(long = "connect", value_name = "A.x=B.u")]
        connections: Vec<String>,
        /// Output A.x sets parameter B.p once, during initialization. Repeatable.
        #[arg(long = "param-connect", value_name = "A.x=B.p")]
        parameter_connections: Vec<String>,
        /// Set a parameter or start value before initialization. Repeatable.
        #[arg(long = "set", value_name = "NAME.var=VALUE")]
        settings: Vec<String>,
        #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
        start_time: f64,
        #[arg(long, allow_negative_numbers = true)]
        stop_time: f64,
        /// Communication step size (s).
        #[arg(long, allow_negative_numbers = true)]
        step: f64,
        /// gauss-seidel (sequential, newest values; no algebraic loops) or jacobi (parallel,
        /// values from the start of the step).
        #[arg(long, default_value = "gauss-seidel")]
        algorithm: Algorithm,
        /// Time between CSV rows, an integer multiple of the step; default: every step.
        #[arg(long, allow_negative_numbers = true)]
        output_interval: Option<f64>,
        /// CSV file to write; default: standard output.
        #[arg(long)]
        output: Option<PathBuf>,
        /// Pass loggingOn = true to the FMUs and show their informational messages.
        #[arg(long)]
        log: bool,
    },
    /// Fly a scenario: the truth FMU flies it, the INS FMU navigates on its IMU signals; writes
    /// trajectory.csv, summary.json, plots/*.svg and report.html.
    Fly {
        /// A built-in scenario (see `schuler scenarios`), a scenario file (TOML) or an SSP
        /// (`.ssp`, as `schuler export --ssp` writes).
        #[arg(default_value = "london-amsterdam")]
        scenario: String,
        /// Output folder; default: out/<scenario name>.
        #[arg(long)]
        out: Option<PathBuf>,
        /// IMU grade: ideal, seed, navigation, tactical, consumer or custom.
        #[arg(long, value_name = "GRADE")]
        imu: Option<String>,
        /// Seed of the IMU errors, the initial errors and the noise (Integer).
        #[arg(long, value_name = "N", allow_negative_numbers = true)]
        seed: Option<i64>,
        /// Communication step (s); default 0.01.
        #[arg(long, value_name = "H", allow_negative_numbers = true)]
        step: Option<f64>,
        /// Stop time (s); default: the truth's default experiment (3600 s).
        #[arg(long, value_name = "T", allow_negative_numbers = true)]
        stop_time: Option<f64>,
        /// Time between rows (s), a multiple of the step; default 1 s.
        #[arg(long, value_name = "DT", allow_negative_numbers = true)]
        output_interval: Option<f64>,
        /// gauss-seidel (default) or jacobi.
        #[arg(long)]
        algorithm: Option<Algorithm>,
        /// No progress bar and no closing summary.
        #[arg(long, short)]
        quiet: bool,
    },
    /// List the built-in scenarios of `schuler fly`.
    Scenarios,
    /// Monte Carlo: fly a scenario N times with different INS seeds on T threads; writes
    /// stats.csv, runs.csv, summary.json, plots/*.svg and report.html (or, with --shard,
    /// partial.json for `schuler merge`).
    Batch(runner::batch::BatchArgs),
    /// Combine the partial results of `schuler batch --shard K/M` into what one unsharded
    /// batch writes.
    Merge(runner::batch::MergeArgs),
}

/// Prints the FMUs' log messages to standard error (errors and warnings always, the rest
/// with `--log`).
struct StderrLog {
    verbose: bool,
}

impl log::Log for StderrLog {
    fn enabled(&self, m: &log::Metadata) -> bool {
        m.target() != "fmi" && (self.verbose || m.level() <= log::Level::Warn)
    }
    fn log(&self, r: &log::Record) {
        if self.enabled(r.metadata()) && r.module_path() == Some("logger") {
            eprintln!("[{}] {}: {}", r.target(), r.level(), r.args());
        }
    }
    fn flush(&self) {}
}

fn install_logger(verbose: bool) {
    let _ = log::set_boxed_logger(Box::new(StderrLog { verbose }))
        .map(|()| log::set_max_level(log::LevelFilter::Info));
}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Batch(args) => runner::batch::main(&args)?,
        Command::Merge(args) => runner::batch::merge_main(&args)?,
        Command::Fly {
            scenario,
            out,
            imu,
            seed,
            step,
            stop_time,
            output_interval,
            algorithm,
            quiet,
        } => {
            install_logger(false);
            let mut s = FlyScenario::load(&scenario)?;
            s.apply(&Overrides {
                imu,
                seed,
                step,
                stop_time,
                output_interval,
                algorithm,
            });
            let flight = s.prepare()?;
            let dir = out.unwrap_or_else(|| PathBuf::from("out").join(&flight.name));
            let flown = fly::fly(&flight, &dir, fly::progress_wanted(quiet))?;
            let s = &flown.summary;
            if !quiet {
                print!("{}", fly::closing_lines(&flown));
            }
            if !s.completed {
                anyhow::bail!(
                    "{} (the {} rows up to t = {} s are in {}; summary.json says \"completed\": false)",
                    s.error.as_deref().unwrap_or("the run stopped"),
                    s.rows,
                    s.end_time,
                    flown.csv.display()
                );
            }
        }
        Command::Scenarios => {
            let mut lines: Vec<(String, String)> = flight::BUILT_IN
                .iter()
                .map(|(n, d)| (n.to_string(), d.to_string()))
                .collect();
            // The scenario files of the current folder's scenarios/, when there is one.
            let mut files: Vec<PathBuf> = std::fs::read_dir("scenarios")
                .into_iter()
                .flatten()
                .flatten()
                .map(|e| e.path())
                .filter(|p| p.extension().is_some_and(|x| x == "toml"))
                .collect();
            files.sort();
            for f in files {
                let text = std::fs::read_to_string(&f).unwrap_or_default();
                if let Ok(s) = FlyScenario::parse(&f, &text) {
                    lines.push((f.display().to_string(), s.description.unwrap_or_default()));
                }
            }
            let width = lines.iter().map(|(n, _)| n.len()).max().unwrap_or(0);
            for (name, description) in lines {
                println!("{name:<width$}  {description}");
            }
        }
        Command::Run {
            fmus,
            connections,
            parameter_connections,
            settings,
            start_time,
            stop_time,
            step,
            algorithm,
            output_interval,
            output,
            log,
        } => {
            install_logger(log);
            let options = Options {
                start_time,
                stop_time,
                step,
                algorithm,
                output_interval,
                logging: log,
            };
            let system = Scenario {
                fmus,
                connections,
                parameter_connections,
                settings,
            }
            .system()?;
            let mut master = Master::new(&system, options)?;
            match output {
                Some(file) => {
                    let f = std::fs::File::create(&file)
                        .with_context(|| format!("cannot create {}", file.display()))?;
                    let mut w = std::io::BufWriter::new(f);
                    scenario::run_to_csv(&mut master, &mut w).map_err(|e| {
                        anyhow::anyhow!("{e:#} (rows so far kept in {})", file.display())
                    })?;
                }
                None => {
                    let stdout = std::io::stdout();
                    let mut w = std::io::BufWriter::new(stdout.lock());
                    scenario::run_to_csv(&mut master, &mut w)?;
                }
            }
        }
        Command::Export {
            out,
            test_fmus,
            ssp,
        } => {
            let mut written = package::export_all(&out, test_fmus)?;
            if ssp {
                written.push(runner::ssp::export(&out)?);
            }
            if written.is_empty() {
                println!("no FMU crate exports an FMU yet");
            }
            for p in written {
                println!("{}", p.display());
            }
        }
        Command::Info { fmu } => {
            let fmu = Fmu::open(&fmu)?;
            print!("{}", runner::fmu::info(&fmu));
        }
        Command::Simulate {
            fmu,
            start_time,
            stop_time,
            step,
            start_values,
            output,
            log,
        } => {
            install_logger(log);
            let path = fmu;
            let fmu = Fmu::open(&path)?;
            let experiment = fmu.description().default_experiment.as_ref();
            let opts = simulate::Options {
                start_time,
                stop_time: stop_time
                    .or(experiment.and_then(|e| e.stop_time))
                    .unwrap_or(start_time + 1.0),
                step: step
                    .or(experiment.and_then(|e| e.step_size))
                    .unwrap_or(1e-2),
                start_values: start_values
                    .iter()
                    .map(|s| simulate::parse_assignment(s))
                    .collect::<Result<_>>()?,
                logging: log,
            };
            opts.check()?;
            match output {
                Some(file) => {
                    let f = std::fs::File::create(&file)
                        .with_context(|| format!("cannot create {}", file.display()))?;
                    let mut w = std::io::BufWriter::new(f);
                    simulate::simulate(&fmu, &opts, &mut w).with_context(|| {
                        format!(
                            "{} (rows so far kept in {})",
                            path.display(),
                            file.display()
                        )
                    })?;
                }
                None => {
                    let stdout = std::io::stdout();
                    let mut w = std::io::BufWriter::new(stdout.lock());
                    simulate::simulate(&fmu, &opts, &mut w)?;
                    w.flush()?;
                }
            }
        }
    }
    Ok(())
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
