//! The flags `schuler fly` and `schuler batch` share, defined once and flattened into both:
//! the IMU grade, and the grid (`--step`, `--stop-time`, `--output-interval`), the algorithm
//! and `--quiet`. `batch` words two of the helps its own way (see [`super::batch`]).
//!
//! What they set over a scenario is one [`Overrides`]
//! ([`RunFlags::overrides`]), each `--set` parsed there, once, into a [`Set`]: the library
//! never splits one again.
//!
//! (`--seed` is not among them: `fly`'s is the INS's seed, any Integer, `batch`'s the batch
//! seed S from which every run's is drawn, 0 … 2³²−1 with a default.)

use anyhow::Result;

use crate::scenario::{Overrides, Set};
use cosim::Algorithm;

/// `--imu`.
#[derive(Debug, Clone, clap::Args)]
pub struct ImuFlag {
    /// IMU grade: ideal, seed, navigation, tactical, consumer or custom (then give its error
    /// parameters with --set, e.g. --set "ins.arw=0.1 deg/sqrt(h)"); default: the scenario's
    /// imu, else navigation.
    #[arg(long, value_name = "GRADE")]
    pub imu: Option<String>,
}

/// `--force`: "I accept": go ahead with what is refused by default as most likely a mistake.
#[derive(Debug, Clone, clap::Args)]
pub struct ForceFlag {
    /// Go ahead with what is refused by default as most likely a mistake, saying so (fly: a
    /// trajectory.csv estimated above 1 GiB).
    #[arg(long)]
    pub force: bool,
}

/// The grid, the algorithm and `--quiet`.
#[derive(Debug, Clone, clap::Args)]
pub struct RunFlags {
    /// Communication step (s); default 0.01.
    #[arg(long, value_name = "H", allow_negative_numbers = true)]
    pub step: Option<f64>,
    /// Stop time (s), at most the end of the mission; default: the end of the mission.
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    pub stop_time: Option<f64>,
    /// Time between rows (s), a multiple of the step; default 1 s.
    #[arg(long, value_name = "DT", allow_negative_numbers = true)]
    pub output_interval: Option<f64>,
    /// gauss-seidel (default) or jacobi.
    #[arg(long)]
    pub algorithm: Option<Algorithm>,
    /// none (default) or gnss: a GNSS receiver FMU feeds fixes to the INS's Kalman filter
    /// (truth -> gnss -> ins; the INS's gnss_aiding becomes position unless set).
    #[arg(long, value_name = "AIDING")]
    pub aiding: Option<String>,
    /// Sets any parameter of any FMU: --set gnss.rate=5 --set ins.gnss_aiding=position-velocity
    /// (repeatable; the value is typed by the variable's type, after everything else; a Real
    /// may carry a unit the FMU declares for it: --set "ins.gyro_bias_sigma=0.01 deg/h").
    #[arg(long = "set", value_name = "FMU.NAME=VALUE")]
    pub sets: Vec<String>,
    /// Folder searched first for the shipped FMUs (truth.fmu, ins.fmu, ...); default: none,
    /// so $SCHULER_FMU_DIR, beside the binary, PREFIX/share/schuler/fmu, the build's target/fmu.
    #[arg(long, value_name = "DIR")]
    pub fmu_dir: Option<std::path::PathBuf>,
    /// No progress bar and no closing summary.
    #[arg(long, short)]
    pub quiet: bool,
}

impl RunFlags {
    /// What these flags set over a scenario, with the IMU grade and the INS seed; each
    /// `--set` parsed here, once ([`Set`]).
    pub fn overrides(&self, imu: &ImuFlag, seed: Option<i64>) -> Result<Overrides> {
        Ok(Overrides {
            imu: imu.imu.clone(),
            seed,
            step: self.step,
            stop_time: self.stop_time,
            output_interval: self.output_interval,
            algorithm: self.algorithm,
            aiding: self.aiding.clone(),
            sets: Set::parse_all(&self.sets)?,
            fmu_dir: self.fmu_dir.clone(),
        })
    }
}
