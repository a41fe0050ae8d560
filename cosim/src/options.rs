//! How a system is run: the [`Options`] of a run (times, step, output interval, logging) and
//! the [`Algorithm`] that advances the FMUs over a step.
//!
//! It must not know FMUs or systems; the grid the times make is [`Grid`]'s.

use std::fmt;

use crate::error::GridError;
use crate::grid::Grid;

/// How the FMUs are advanced over one communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// Sequential: each FMU sees the outputs its sources have just computed for the end of the
    /// step. Exact for feed-forward chains; algebraic loops are refused.
    #[default]
    GaussSeidel,
    /// Parallel: every FMU sees its sources' outputs from the start of the step (one step of
    /// lag on every connection); loops are allowed.
    Jacobi,
}

impl std::str::FromStr for Algorithm {
    type Err = String;
    fn from_str(s: &str) -> Result<Algorithm, String> {
        match s {
            "gauss-seidel" => Ok(Algorithm::GaussSeidel),
            "jacobi" => Ok(Algorithm::Jacobi),
            _ => Err(format!(
                "unknown algorithm \"{s}\" (valid: gauss-seidel, jacobi)"
            )),
        }
    }
}

impl fmt::Display for Algorithm {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(match self {
            Algorithm::GaussSeidel => "gauss-seidel",
            Algorithm::Jacobi => "jacobi",
        })
    }
}

/// How a system is run.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Start time (s).
    pub start_time: f64,
    /// Stop time (s).
    pub stop_time: f64,
    /// Communication step h (s).
    pub step: f64,
    /// Gauss–Seidel or Jacobi.
    pub algorithm: Algorithm,
    /// Time between two outputs, an integer multiple of `step`; `None`: every step. The start
    /// and the stop time are always output.
    pub output_interval: Option<f64>,
    /// `loggingOn` passed to every FMU.
    pub logging: bool,
}

impl Options {
    /// From 0 to `stop_time` at `step`, Gauss–Seidel, every step output, no logging.
    pub fn new(stop_time: f64, step: f64) -> Options {
        Options {
            start_time: 0.0,
            stop_time,
            step,
            algorithm: Algorithm::GaussSeidel,
            output_interval: None,
            logging: false,
        }
    }

    /// The grid these options describe, or what is wrong with them.
    pub fn grid(&self) -> Result<Grid, GridError> {
        Grid::new(
            self.start_time,
            self.stop_time,
            self.step,
            self.output_interval,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_needs_a_positive_step_and_a_whole_output_interval() {
        let mut o = Options::new(1.0, 0.1);
        let g = o.grid().unwrap();
        assert_eq!((g.steps(), g.every()), (10, 1));
        o.output_interval = Some(0.5);
        let g = o.grid().unwrap();
        assert_eq!((g.steps(), g.every()), (10, 5));
        o.output_interval = Some(0.25);
        assert!(matches!(o.grid(), Err(GridError::OutputInterval { .. })));
        o.output_interval = None;
        o.step = 0.0;
        assert!(matches!(o.grid(), Err(GridError::Step(_))));
        o.step = -1.0;
        assert!(matches!(o.grid(), Err(GridError::Step(_))));
        o.step = f64::INFINITY;
        assert!(matches!(o.grid(), Err(GridError::Step(_))));
        o.step = 0.3;
        assert_eq!(o.grid().unwrap().steps(), 4);
        o.stop_time = -1.0;
        assert!(matches!(o.grid(), Err(GridError::StopTime { .. })));
    }
}
