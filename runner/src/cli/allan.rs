//! `schuler allan`: the arguments, and printing what the library did.

use std::path::PathBuf;

use anyhow::Result;

use crate::allan::{
    self, DEFAULT_DURATION, DEFAULT_GRADE, DEFAULT_PER_DECADE, DEFAULT_STEP, Setup,
};
use crate::console;
use crate::scenario::Set;

/// `schuler allan`'s command line.
#[derive(Debug, Clone, clap::Args)]
#[command(after_help = "Examples:
  schuler allan --imu tactical
      6 h of a tactical-grade IMU at 100 Hz; writes out/allan-tactical-seed1/
  schuler allan --imu custom --set \"ins.arw=0.1 deg/sqrt(h)\" --set \"ins.gyro_instability=1 deg/h\" \\
      --set \"ins.gyro_tau=600 s\" --step 0.1
      a custom gyro at 10 Hz: 0.1 deg/sqrt(h) white noise and a Gauss-Markov bias of
      1 deg/h with a correlation time of 600 s")]
pub struct AllanArgs {
    /// IMU grade: ideal, seed, navigation, tactical, consumer or custom (its parameters then
    /// given with --set ins.NAME=VALUE, as `schuler info target/fmu/ins.fmu` lists them).
    #[arg(long, value_name = "GRADE", default_value = DEFAULT_GRADE)]
    pub imu: String,
    /// Seed of the IMU's turn-on errors and noise (Integer).
    #[arg(
        long,
        value_name = "N",
        default_value_t = 1,
        allow_negative_numbers = true
    )]
    pub seed: i64,
    /// Length of the stationary record (s); 21600 is 6 h.
    #[arg(long, value_name = "T", default_value_t = DEFAULT_DURATION, allow_negative_numbers = true)]
    pub duration: f64,
    /// Sample interval (s): the communication step, one IMU output a step.
    #[arg(long, value_name = "H", default_value_t = DEFAULT_STEP, allow_negative_numbers = true)]
    pub step: f64,
    /// Cluster times a decade, log-spaced from one step to half the record.
    #[arg(long, value_name = "K", default_value_t = DEFAULT_PER_DECADE)]
    pub per_decade: usize,
    /// Sets any parameter of either FMU: --set "ins.vrw=0.03 m/s/sqrt(h)" --set truth.lat0=0.9
    /// (a number in the variable's unit, which `schuler info` lists, or a number and a unit
    /// the FMU declares for it; repeatable; after everything else).
    #[arg(long = "set", value_name = "FMU.NAME=VALUE")]
    pub sets: Vec<String>,
    /// Output folder; default: out/allan-<grade>-seed<N>.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Folder searched first for the shipped FMUs (truth.fmu, ins.fmu); default: none, so
    /// $SCHULER_FMU_DIR, beside the binary, PREFIX/share/schuler/fmu, the build's target/fmu.
    #[arg(long, value_name = "DIR")]
    pub fmu_dir: Option<PathBuf>,
    /// No progress bar and no table of N, B, K.
    #[arg(long, short)]
    pub quiet: bool,
}

impl AllanArgs {
    /// What the library records and analyses; each `--set` parsed here, once.
    pub fn setup(&self) -> Result<Setup> {
        Ok(Setup {
            imu: self.imu.clone(),
            seed: self.seed,
            duration: self.duration,
            step: self.step,
            per_decade: self.per_decade,
            sets: Set::parse_all(&self.sets)?,
            fmu_dir: self.fmu_dir.clone(),
        })
    }
}

/// `schuler allan`: records, writes, prints N, B, K unless quiet.
pub fn allan(a: AllanArgs) -> Result<()> {
    console::install_logger(false);
    let setup = a.setup()?;
    let dir = a.out.clone().unwrap_or_else(|| allan::default_dir(&setup));
    let written = allan::allan(&setup, &dir, console::progress_wanted(a.quiet))?;
    if !a.quiet {
        print!("{}", allan::closing_lines(&written));
    }
    Ok(())
}
