//! `schuler`: the command line over the `runner` library.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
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

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Export { out, test_fmus } => {
            let written = package::export_all(&out, test_fmus)?;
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
            let _ = log::set_boxed_logger(Box::new(StderrLog { verbose: log }))
                .map(|()| log::set_max_level(log::LevelFilter::Info));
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
