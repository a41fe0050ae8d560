//! The figure of `schuler allan`: per sensor, the Allan deviation of each axis in datasheet
//! units (deg/h, µg) against the cluster time, log-log, with the IEEE Std 952 lines fitted to
//! it (dashed, in the axis's colour) and the points they are read at (N at 1 s, the minimum
//! for B, K at 3 s).

use schuler_nav::allan::Reading;
use schuler_nav::allan::theory::FLICKER_FLOOR;

use crate::report::page::human;
use crate::report::plot::{Figure, Line, Mark, PALETTE, Panel};
use crate::results::allan::{Analysis, Sensor};

/// The figure's file under `plots/`.
pub const PLOT_FILE: &str = "allan.svg";

/// A number as it is when that is short (600, 0.5), else to four digits.
fn plain(x: f64) -> String {
    let s = format!("{x}");
    if s.len() <= 7 { s } else { human(x) }
}

/// The record's length for people: hours when whole, else seconds.
pub fn duration_words(seconds: f64) -> String {
    if seconds >= 3600.0 && (seconds / 3600.0).fract() == 0.0 {
        format!("{} h", seconds / 3600.0)
    } else {
        format!("{} s", plain(seconds))
    }
}

/// The sample rate of a step for people: `100 Hz`, `0.5 Hz`, `3.333 Hz`.
pub fn rate_words(step: f64) -> String {
    let rate = 1.0 / step;
    if (rate - rate.round()).abs() < 1e-9 * rate {
        format!("{} Hz", plain(rate.round()))
    } else {
        format!("{} Hz", plain(rate))
    }
}

/// The lines of one reading across `tau` (s), scaled by `scale`: N/√τ, 0.664 B, K√(τ/3).
fn fitted_line(which: usize, value: f64, tau: &[f64], scale: f64) -> Vec<f64> {
    tau.iter()
        .map(|t| {
            scale
                * match which {
                    0 => value / t.sqrt(),
                    1 => value * FLICKER_FLOOR,
                    _ => value * (t / 3.0).sqrt(),
                }
        })
        .collect()
}

/// A fitted line's look: dashed, thinner than the curves, and inside the range they set.
fn fitted(line: Line) -> Line {
    line.dashed().width(1.2).guide()
}

fn panel(a: &Analysis, sensor: Sensor) -> Panel {
    let unit = sensor.rate_unit();
    let what = match sensor {
        Sensor::Gyro => "gyro",
        Sensor::Accel => "accelerometer",
    };
    let mut p = Panel::new(format!("{what} σ ({})", unit.name));
    let axes = a.sensor(sensor);
    for (i, (name, axis)) in ["x", "y", "z"].iter().zip(axes).enumerate() {
        let tau: Vec<f64> = axis.points.iter().map(|q| q.tau).collect();
        let adev: Vec<f64> = axis.points.iter().map(|q| q.adev() * unit.per_si).collect();
        p = p.line(Line::new(*name, tau, adev).color(PALETTE[i]));
    }
    // The fitted lines across the whole curve, and where each is read (labelled once).
    for (i, axis) in axes.iter().enumerate() {
        let Some(fits) = &axis.fits else { continue };
        let span: Vec<f64> = match (axis.points.first(), axis.points.last()) {
            (Some(lo), Some(hi)) => vec![lo.tau, hi.tau],
            _ => continue,
        };
        for (which, (reading, letter)) in [(&fits.n, "N"), (&fits.b, "B"), (&fits.k, "K")]
            .into_iter()
            .enumerate()
        {
            let Reading::Fitted { value, from, .. } = *reading else {
                continue;
            };
            let y = fitted_line(which, value, &span, unit.per_si);
            p = p.line(fitted(Line::new("", span.clone(), y).color(PALETTE[i])));
            let at = match which {
                0 => 1.0,
                1 => from,
                _ => 3.0,
            };
            p = p.mark(Mark {
                x: at,
                y: fitted_line(which, value, &[at], unit.per_si)[0],
                color: PALETTE[i].to_owned(),
                label: if i == 0 {
                    letter.to_owned()
                } else {
                    String::new()
                },
            });
        }
    }
    p.line(fitted(
        Line::new("fitted N, B, K", Vec::new(), Vec::new()).color("#666"),
    ))
}

/// The figure of an analysis.
pub fn figure(a: &Analysis) -> Figure {
    let mut f = Figure::new(
        format!(
            "Allan deviation: {} IMU, seed {}, {} standing still at {}",
            a.grade,
            a.seed,
            duration_words(a.duration),
            rate_words(a.step)
        ),
        "cluster time τ (s)",
    )
    .log_log();
    f.panel_height = 300.0;
    f.panel(panel(a, Sensor::Gyro))
        .panel(panel(a, Sensor::Accel))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lengths_and_rates_read_as_people_write_them() {
        assert_eq!(duration_words(21_600.0), "6 h");
        assert_eq!(duration_words(600.0), "600 s");
        assert_eq!(duration_words(5400.0), "5400 s");
        assert_eq!(rate_words(0.01), "100 Hz");
        assert_eq!(rate_words(2.0), "0.5 Hz");
        assert_eq!(rate_words(0.3), "3.333 Hz");
    }
}
