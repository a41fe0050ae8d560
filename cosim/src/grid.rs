//! The time grid of a run, computed once: the communication points `start + i·h` (computed,
//! not summed, so a long run stays on the grid; the last one clipped to the stop time) and the
//! output points among them. Everything that needs the output times asks [`Grid`].

use crate::error::GridError;

/// A checked time grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    start: f64,
    stop: f64,
    step: f64,
    steps: usize,
    every: usize,
}

impl Grid {
    /// Checks the times: a positive finite step, a finite start, a stop after it, an output
    /// interval that is a whole number of steps (to 1e-9 of itself).
    pub fn new(
        start: f64,
        stop: f64,
        step: f64,
        output_interval: Option<f64>,
    ) -> Result<Grid, GridError> {
        let h = step;
        if !(h > 0.0 && h.is_finite()) {
            return Err(GridError::Step(h));
        }
        if !start.is_finite() {
            return Err(GridError::StartTime(start));
        }
        if !(stop > start && stop.is_finite()) {
            return Err(GridError::StopTime { start, stop });
        }
        let steps = (((stop - start) / h) - 1e-9).ceil().max(1.0);
        if steps > 1e15 {
            return Err(GridError::TooManySteps { steps, step: h });
        }
        let every = match output_interval {
            None => 1,
            Some(dt) => {
                let k = (dt / h).round();
                if !(dt > 0.0 && dt.is_finite() && k >= 1.0 && (k * h - dt).abs() <= 1e-9 * dt) {
                    return Err(GridError::OutputInterval {
                        interval: dt,
                        step: h,
                    });
                }
                k as usize
            }
        };
        Ok(Grid {
            start,
            stop,
            step: h,
            steps: steps as usize,
            every,
        })
    }

    /// The number of communication steps.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// The number of steps between two outputs.
    pub fn every(&self) -> usize {
        self.every
    }

    /// The start time (s).
    pub fn start(&self) -> f64 {
        self.start
    }

    /// The stop time (s).
    pub fn stop(&self) -> f64 {
        self.stop
    }

    /// The communication step (s).
    pub fn step(&self) -> f64 {
        self.step
    }

    /// The communication point after step `i` (0: the start; [`Grid::steps`]: the stop).
    #[inline]
    pub fn time(&self, i: usize) -> f64 {
        if i >= self.steps {
            self.stop
        } else {
            self.start + i as f64 * self.step
        }
    }

    /// Whether the point after step `i` is an output point.
    #[inline]
    pub fn is_output(&self, i: usize) -> bool {
        i.is_multiple_of(self.every) || i == self.steps
    }

    /// The output times, in order: the start, every output interval, the stop.
    pub fn output_times(&self) -> impl Iterator<Item = f64> + '_ {
        (0..=self.steps)
            .filter(|&i| self.is_output(i))
            .map(|i| self.time(i))
    }

    /// The number of output points.
    pub fn outputs(&self) -> usize {
        self.steps / self.every + 1 + usize::from(!self.steps.is_multiple_of(self.every))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn output_times_are_the_start_every_interval_and_the_stop() {
        let g = Grid::new(0.0, 1.05, 0.1, Some(0.5)).unwrap();
        let t: Vec<f64> = g.output_times().collect();
        assert_eq!(t, [0.0, 0.5, 1.0, 1.05]);
        assert_eq!(g.outputs(), t.len());
        let g = Grid::new(0.0, 1.0, 0.1, Some(0.5)).unwrap();
        assert_eq!(g.output_times().count(), 3);
        assert_eq!(g.outputs(), 3);
        // Computed, not summed: the 10⁶th point is exactly 10⁶·h.
        let g = Grid::new(0.0, 1e4, 0.01, None).unwrap();
        assert_eq!(g.time(1_000_000), 1e4);
        assert_eq!(g.time(123_457), 123_457.0 * 0.01);
    }
}
