//! `schuler fly` and `schuler scenarios`: the arguments, and printing what the library did.

use std::path::PathBuf;

use anyhow::{Result, bail};
use cosim::FmiVersion;

use crate::cli::flags::{ForceFlag, ImuFlag, RunFlags};
use crate::console;
use crate::fly;
use crate::load;
use crate::scenario::{BUILT_IN, Flight, FlyScenario, TEMPLATE};

/// `schuler fly`'s command line.
#[derive(Debug, Clone, clap::Args)]
#[command(after_help = "\
Examples:
  schuler fly london-glasgow --imu tactical --seed 7
  schuler fly --imu custom --set \"ins.gyro_bias_sigma=0.01 deg/h\" --set \"ins.arw=0.002 deg/sqrt(h)\"
  schuler fly my-scenario.toml --stop-time 600 --out out/try

Scenario files: docs/scenarios.md (every key, unit, default and range); mission files:
docs/missions.md; `schuler scenarios --template` prints an annotated scenario file.")]
pub struct FlyArgs {
    /// A built-in scenario (see `schuler scenarios`), a scenario file (TOML) or an SSP
    /// (`.ssp`, as `schuler export --ssp` writes).
    #[arg(default_value = "london-amsterdam")]
    pub scenario: String,
    /// Output folder; default: out/<scenario>-<grade>-seed<N> (-gnss when aided).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub imu: ImuFlag,
    /// Seed of the IMU errors, the initial errors and the noise (Integer); default: the
    /// scenario's seed, else 1.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub seed: Option<i64>,
    /// FMI version of the shipped FMUs: 2 (target/fmu/*.fmu) or 3 (target/fmu/fmi3/*.fmu);
    /// both fly the same numbers. FMU files a scenario names fly as the version they are.
    #[arg(long, value_name = "VERSION", default_value = "2")]
    pub fmi: FmiVersion,
    /// The columns of trajectory.csv after time, in this order (comma-separated or repeated:
    /// truth.lat,ins.lat,err.horizontal): any output of the flight's FMUs as INSTANCE.NAME, or
    /// err.north, err.east, err.down, err.horizontal; default: all of them. The summary, plots
    /// and report are the same either way.
    #[arg(long, value_name = "NAME,...", value_delimiter = ',')]
    pub output_variables: Vec<String>,
    #[command(flatten)]
    pub force: ForceFlag,
    #[command(flatten)]
    pub run: RunFlags,
}

/// `schuler fly`: flies, prints the closing lines unless quiet; a run an FMU stopped is an
/// error (after its files are written).
pub fn fly(a: FlyArgs) -> Result<()> {
    console::install_logger(false);
    let mut s = load::scenario(&a.scenario)?;
    s.apply(&a.run.overrides(&a.imu, a.seed)?);
    let flight = Flight::prepare_as(&s, a.fmi)?;
    // What will be written, checked before the first step.
    let trajectory = fly::Trajectory::of(&flight, &a.output_variables)?;
    if let Some(note) = fly::output::check_size(&flight, &trajectory, a.force.force)? {
        eprintln!("note: {note}");
    }
    let dir = a.out.unwrap_or_else(|| fly::default_dir(&flight));
    let quiet = a.run.quiet;
    let asked = fly::Asked {
        output_variables: a.output_variables.clone(),
    };
    let flown = fly::fly_asked(&flight, &dir, console::progress_wanted(quiet), &asked)?;
    if let Some(w) = &flown.summary.step_warning {
        eprintln!("warning: {w}");
    }
    if let Some(r) = &flown.replaced {
        eprintln!(
            "note: replaced the results of another setup in {}: {r}",
            dir.display()
        );
    }
    let s = &flown.summary;
    if !quiet {
        print!("{}", fly::closing_lines(&flown));
    }
    if !s.completed {
        bail!(
            "{} (the {} rows up to t = {} s are in {}; summary.json says \"completed\": false)",
            s.error.as_deref().unwrap_or("the run stopped"),
            s.rows,
            s.end_time,
            flown.csv.display()
        );
    }
    Ok(())
}

/// `schuler scenarios`'s command line.
#[derive(Debug, Clone, clap::Args)]
#[command(after_help = "\
Examples:
  schuler scenarios
  schuler scenarios --template > my.toml && schuler fly my.toml")]
pub struct ScenariosArgs {
    /// Print an annotated scenario file that flies as written (every key, its unit and
    /// default; docs/scenarios.md has the full reference) instead of the list.
    #[arg(long)]
    pub template: bool,
}

/// `schuler scenarios`: the built-in scenarios, then the scenario files of the current
/// folder's `scenarios/`, of the installation's `share/schuler/scenarios/` and of the source
/// tree of the build ([`crate::places::scenario_dirs`]), each as an absolute path; or, with
/// `--template`, the annotated template.
pub fn scenarios(a: ScenariosArgs) -> Result<()> {
    if a.template {
        print!("{}", TEMPLATE);
        return Ok(());
    }
    let mut lines: Vec<(String, String)> = BUILT_IN
        .iter()
        .map(|(n, d)| (n.to_string(), d.to_string()))
        .collect();
    for dir in crate::places::scenario_dirs() {
        let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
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
    }
    let width = lines.iter().map(|(n, _)| n.len()).max().unwrap_or(0);
    for (name, description) in lines {
        println!("{name:<width$}  {description}");
    }
    Ok(())
}
