//! The axes of a plot: a linear axis with nice round ticks ([`Axis`]) or a log10 axis over
//! whole decades ([`Decades`]), and [`Scaled`], either of them as the drawing sees it: where a
//! value falls along the axis, which values it can show, its grid lines and their labels.
//! Owns the numbers of an axis (ranges, tick steps, labels); knows nothing of SVG, lines or
//! panels.

use std::fmt::Write;

/// The kind of a figure's axes: linear, or log10 (both axes, as the Allan deviation is drawn).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scale {
    #[default]
    Linear,
    Log10,
}

/// An axis: its range, tick positions and their labels; `note` tells a common scale or offset
/// (`×1e-6`, `+10000`) taken out of the labels.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    pub lo: f64,
    pub hi: f64,
    pub ticks: Vec<f64>,
    pub labels: Vec<String>,
    pub note: String,
}

/// 1, 2, 2.5 or 5 times a power of ten, near `x`.
fn nice_step(x: f64) -> f64 {
    let p = 10f64.powf(x.log10().floor());
    let f = x / p;
    let m = if f < 1.5 {
        1.0
    } else if f < 2.25 {
        2.0
    } else if f < 3.5 {
        2.5
    } else if f < 7.5 {
        5.0
    } else {
        10.0
    };
    m * p
}

/// Decimals that write `step` exactly.
fn decimals(step: f64) -> usize {
    (0..12)
        .find(|&d| {
            let s = step * 10f64.powi(d as i32);
            (s - s.round()).abs() < 1e-6 * s.abs().max(1e-300)
        })
        .unwrap_or(12)
}

/// The range of the finite values, or `None`.
pub fn finite_range<'a>(values: impl Iterator<Item = &'a f64>) -> Option<(f64, f64)> {
    values
        .filter(|v| v.is_finite())
        .fold(None, |r, &v| match r {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

impl Axis {
    /// About `n` ticks over [lo, hi]; `pad` widens the range by that fraction on each side.
    pub fn new(lo: f64, hi: f64, n: usize, pad: f64) -> Axis {
        Axis::make(lo, hi, n, pad, false)
    }

    /// As [`Axis::new`], with ticks on whole numbers only (a step of at least 1, and 2 for
    /// 2.5).
    pub fn integer(lo: f64, hi: f64, n: usize, pad: f64) -> Axis {
        Axis::make(lo, hi, n, pad, true)
    }

    fn make(lo: f64, hi: f64, n: usize, pad: f64, integer: bool) -> Axis {
        let (mut lo, mut hi) = if lo.is_finite() && hi.is_finite() {
            (lo.min(hi), lo.max(hi))
        } else {
            (0.0, 1.0)
        };
        let mag = lo.abs().max(hi.abs());
        if hi - lo <= mag * 1e-12 || hi - lo < 1e-300 {
            let d = if mag > 0.0 { mag * 1e-3 } else { 1.0 };
            lo -= d;
            hi += d;
        }
        let span = hi - lo;
        lo -= pad * span;
        hi += pad * span;
        let mut step = nice_step((hi - lo) / n.max(1) as f64);
        if integer {
            step = if step < 1.0 {
                1.0
            } else if step == 2.5 {
                2.0
            } else {
                step
            };
        }
        let first = (lo / step).ceil() as i64;
        let last = (hi / step).floor() as i64;
        let ticks: Vec<f64> = (first..=last).map(|k| k as f64 * step).collect();

        // Take out a common offset when the span is tiny against the values, and a power of
        // ten when the labels would be very long or very short numbers.
        let mut note = String::new();
        let p = 10f64.powf((hi - lo).log10().ceil() + 1.0);
        let mid = 0.5 * (lo + hi);
        let offset = if (hi - lo) < 1e-3 * mag {
            (mid / p).round() * p
        } else {
            0.0
        };
        let max_abs = ticks
            .iter()
            .map(|t| (t - offset).abs())
            .fold(0.0f64, f64::max);
        let exponent = if max_abs > 0.0 && !(1e-3..1e5).contains(&max_abs) {
            max_abs.log10().floor() as i32
        } else {
            0
        };
        let scale = 10f64.powi(exponent);
        if exponent != 0 {
            let _ = write!(note, "×1e{exponent}");
        }
        if offset != 0.0 {
            if !note.is_empty() {
                note.push_str(", ");
            }
            let _ = write!(
                note,
                "offset {}{}",
                if offset > 0.0 { "+" } else { "−" },
                compact(offset.abs(), p)
            );
        }
        let d = decimals(step / scale);
        let labels = ticks
            .iter()
            .map(|t| {
                let v = (t - offset) / scale;
                let s = format!("{v:.d$}");
                // No "-0".
                if s.chars().all(|c| matches!(c, '0' | '.' | '-')) {
                    "0".to_owned()
                } else {
                    s.replace('-', "−")
                }
            })
            .collect();
        Axis {
            lo,
            hi,
            ticks,
            labels,
            note,
        }
    }
}

/// `x` written to the precision `p` (a power of ten), in exponent form when it is very small
/// or very large: 10000, 51.5, 4.19e-6.
fn compact(x: f64, p: f64) -> String {
    let trim = |t: String| {
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            t
        }
    };
    if (1e-3..1e6).contains(&x) {
        return trim(format!("{x:.*}", decimals(p)));
    }
    let e = x.log10().floor();
    let digits = (e - p.log10().round()).clamp(0.0, 12.0) as usize;
    format!("{}e{e}", trim(format!("{:.digits$}", x / 10f64.powf(e))))
}

/// A log axis over whole decades: 10^lo … 10^hi.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decades {
    pub lo: i32,
    pub hi: i32,
}

impl Decades {
    /// The decades around the positive finite values (at least one); 10⁰ … 10¹ without any.
    pub fn around<'a>(values: impl Iterator<Item = &'a f64>) -> Decades {
        let (lo, hi) = values
            .filter(|v| v.is_finite() && **v > 0.0)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(*v), hi.max(*v))
            });
        if !lo.is_finite() {
            return Decades { lo: 0, hi: 1 };
        }
        // Rounding that puts 10^k a hair below k must not add a decade.
        let lo = (lo.log10() + 1e-9).floor() as i32;
        let hi = ((hi.log10() - 1e-9).ceil() as i32).max(lo + 1);
        Decades { lo, hi }
    }

    /// Where `v` is along the axis, 0 at 10^lo and 1 at 10^hi.
    pub fn fraction(&self, v: f64) -> f64 {
        (v.log10() - f64::from(self.lo)) / f64::from(self.hi - self.lo)
    }
}

/// The label of 10^k: plain from 0.001 to 100 000, else `1e-6`.
pub fn decade_label(k: i32) -> String {
    match k {
        -3..=-1 => format!("{:.*}", (-k) as usize, 10f64.powi(k)),
        0..=5 => format!("{}", 10i64.pow(k as u32)),
        _ => format!("1e{k}").replace('-', "−"),
    }
}

/// One grid line of an axis: where it is, its colour, and its label (`None`: unlabelled).
#[derive(Debug, Clone, PartialEq)]
pub struct Tick {
    pub at: f64,
    pub stroke: &'static str,
    pub label: Option<String>,
}

/// An axis as a figure draws it: linear or log10.
#[derive(Debug, Clone, PartialEq)]
pub enum Scaled {
    Linear(Axis),
    Log10(Decades),
}

impl Scaled {
    /// Where `v` is along the axis, 0 at its low end and 1 at its high end.
    pub fn fraction(&self, v: f64) -> f64 {
        match self {
            Scaled::Linear(a) => (v - a.lo) / (a.hi - a.lo),
            Scaled::Log10(d) => d.fraction(v),
        }
    }

    /// Whether the axis can show `v`: finite, and positive on a log axis.
    pub fn shows(&self, v: f64) -> bool {
        match self {
            Scaled::Linear(_) => v.is_finite(),
            Scaled::Log10(_) => v > 0.0 && v.is_finite(),
        }
    }

    /// The grid lines, low to high: a linear axis's ticks, each labelled; a log axis's
    /// decades (darker, labelled) with 2 … 9 of each between them (light).
    pub fn grid(&self) -> Vec<Tick> {
        match self {
            Scaled::Linear(a) => a
                .ticks
                .iter()
                .zip(&a.labels)
                .map(|(&at, label)| Tick {
                    at,
                    stroke: "#e4e4e4",
                    label: Some(label.clone()),
                })
                .collect(),
            Scaled::Log10(d) => {
                let mut out = Vec::new();
                for k in d.lo..=d.hi {
                    for m in 1..10 {
                        if k == d.hi && m > 1 {
                            break;
                        }
                        out.push(Tick {
                            at: f64::from(m) * 10f64.powi(k),
                            stroke: if m == 1 { "#d8d8d8" } else { "#efefef" },
                            label: (m == 1).then(|| decade_label(k)),
                        });
                    }
                }
                out
            }
        }
    }

    /// The common scale or offset taken out of the labels (none on a log axis).
    pub fn note(&self) -> &str {
        match self {
            Scaled::Linear(a) => &a.note,
            Scaled::Log10(_) => "",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_numbers_inside_the_range() {
        let a = Axis::new(0.0, 3600.0, 8, 0.0);
        assert_eq!(
            a.ticks,
            [0.0, 500.0, 1000.0, 1500.0, 2000.0, 2500.0, 3000.0, 3500.0]
        );
        assert_eq!(a.labels[1], "500");
        assert_eq!(a.note, "");
        let a = Axis::new(-0.12, 1.3, 6, 0.0);
        assert_eq!(a.labels, ["0", "0.25", "0.50", "0.75", "1.00", "1.25"]);
        let a = Axis::new(-1.0, 1.0, 4, 0.0);
        assert_eq!(a.labels, ["−1.0", "−0.5", "0", "0.5", "1.0"]);
    }

    #[test]
    fn tiny_and_huge_numbers_get_a_common_scale_or_offset() {
        let a = Axis::new(4.1e-6, 4.3e-6, 5, 0.0);
        assert_eq!(a.note, "×1e-6");
        assert!(
            a.labels.iter().all(|l| l.starts_with('4')),
            "{:?}",
            a.labels
        );
        let a = Axis::new(9999.9996, 10000.0004, 4, 0.0);
        assert!(a.note.contains("+10000"), "{}", a.note);
        assert!(a.labels.iter().all(|l| l.len() <= 6), "{:?}", a.labels);
        let a = Axis::new(4.19e-6 - 5e-11, 4.19e-6 + 5e-11, 4, 0.0);
        assert!(a.note.ends_with(" +4.19e-6"), "{}", a.note);
        assert_eq!(compact(10000.000000001, 0.01), "10000");
        assert_eq!(compact(51.5, 0.01), "51.5");
        // A constant gets a range around it.
        let a = Axis::new(0.0, 0.0, 4, 0.0);
        assert!(a.lo < 0.0 && a.hi > 0.0);
        let a = Axis::new(10000.0, 10000.0, 4, 0.0);
        assert!(a.lo < 10000.0 && a.hi > 10000.0 && !a.ticks.is_empty());
    }

    #[test]
    fn count_axes_tick_whole_numbers() {
        let a = Axis::integer(0.0, 3.0, 6, 0.05);
        assert_eq!(a.labels, ["0", "1", "2", "3"]);
        let a = Axis::integer(0.0, 15.0, 6, 0.0);
        assert!(a.ticks.iter().all(|t| t.fract() == 0.0), "{:?}", a.ticks);
        assert_eq!(a.ticks[1], 2.0);
        // The plain axis would have put halves there.
        assert!(
            Axis::new(0.0, 3.0, 6, 0.05)
                .labels
                .contains(&"0.5".to_owned())
        );
    }

    #[test]
    fn decades_enclose_the_values_and_label_as_people_write_them() {
        let v = [0.01, 3.0, 2160.0];
        assert_eq!(Decades::around(v.iter()), Decades { lo: -2, hi: 4 });
        // A value on a decade stays on it, and one decade is the least.
        assert_eq!(
            Decades::around([1.0, 10.0].iter()),
            Decades { lo: 0, hi: 1 }
        );
        assert_eq!(Decades::around([5.0].iter()), Decades { lo: 0, hi: 1 });
        assert_eq!(
            Decades::around([f64::NAN, -1.0].iter()),
            Decades { lo: 0, hi: 1 }
        );
        let d = Decades { lo: -2, hi: 2 };
        assert!((d.fraction(1.0) - 0.5).abs() < 1e-12);
        assert_eq!(decade_label(-3), "0.001");
        assert_eq!(decade_label(0), "1");
        assert_eq!(decade_label(4), "10000");
        assert_eq!(decade_label(-7), "1e−7");
        assert_eq!(decade_label(9), "1e9");
    }

    /// Either axis as drawn: a linear one's labelled ticks and offset note; a log one's nine
    /// lines a decade, the decades labelled, and only positive values shown.
    #[test]
    fn scaled_axes_give_their_grid_and_what_they_show() {
        let lin = Scaled::Linear(Axis::new(0.0, 3600.0, 8, 0.0));
        let grid = lin.grid();
        assert_eq!(grid.len(), 8);
        assert!(
            grid.iter()
                .all(|t| t.label.is_some() && t.stroke == "#e4e4e4")
        );
        assert_eq!((lin.fraction(1800.0), lin.note()), (0.5, ""));
        assert!(lin.shows(-1.0) && !lin.shows(f64::NAN));
        let log = Scaled::Log10(Decades { lo: -1, hi: 1 });
        let grid = log.grid();
        assert_eq!(grid.len(), 19);
        let labels: Vec<&str> = grid.iter().filter_map(|t| t.label.as_deref()).collect();
        assert_eq!(labels, ["0.1", "1", "10"]);
        assert!((grid[1].at - 0.2).abs() < 1e-15);
        assert!(log.shows(1e-9) && !log.shows(0.0) && !log.shows(f64::INFINITY));
        assert_eq!((log.fraction(1.0), log.note()), (0.5, ""));
    }
}
