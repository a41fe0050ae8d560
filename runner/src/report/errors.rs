//! A flight's error figures: the INS's position, velocity and attitude errors against the
//! ±1σ/±3σ its covariance predicts, and the IMU's measured minus true specific force and
//! angular rate, averaged so that a bias shows through the noise.
//!
//! The navigation errors are vectors in the truth's NED ([`schuler_nav::error`]); over a pole
//! their north and east reverse with the frame, and the lines break there
//! ([`track::frame_turns`]). The GNSS outages are shaded on them (and on the bias estimates
//! of [`crate::report::flight`]) where the receiver's `gnss.valid` is false (`outage_bands`).

use schuler_nav::error::{attitude_error, velocity_error};

use crate::contract::{GNSS_FIX_COUNT, GNSS_VALID};
use crate::report::plot::{Band, Figure, Line, PALETTE, Panel};
use crate::report::track::{broken, frame_turns};
use crate::results::flight::Recorded;

const INS: &str = PALETTE[1];
const AXES: [&str; 3] = ["north", "east", "down"];
/// Standard gravity, m/s² per g.
const G0: f64 = 9.806_65;
/// rad/s in °/h.
pub const DEG_PER_H: f64 = 3600.0 * 180.0 / std::f64::consts::PI;
/// The longest window of the sensor errors' moving mean, s.
pub const SENSOR_WINDOW: f64 = 300.0;

/// The three columns `prefix` + `_x|_y|_z` (or another triple of suffixes) as rows.
fn triad(r: &Recorded, names: [String; 3]) -> Option<Vec<[f64; 3]>> {
    let [a, b, c] = names.map(|n| r.column(&n));
    let (a, b, c) = (a?, b?, c?);
    Some((0..a.len()).map(|i| [a[i], b[i], c[i]]).collect())
}

fn named(prefix: &str, suffixes: [&str; 3]) -> [String; 3] {
    suffixes.map(|s| format!("{prefix}{s}"))
}

/// The predicted σ column, when the INS gives one: all zero means it does not predict it.
fn sigma_column(r: &Recorded, name: &str) -> Option<Vec<f64>> {
    r.column(name)
        .filter(|s| s.iter().any(|x| x.is_finite() && *x > 0.0))
}

/// The outages as bands over `[lo, hi]`, one per outage: where `gnss.valid` is false after
/// the first fix.
pub(crate) fn outage_bands(r: &Recorded, t: &[f64], lo: f64, hi: f64) -> Vec<Band> {
    let (Some(valid), Some(count)) = (r.column(GNSS_VALID), r.column(GNSS_FIX_COUNT)) else {
        return Vec::new();
    };
    let out: Vec<bool> = valid
        .iter()
        .zip(&count)
        .map(|(v, c)| *v == 0.0 && *c > 0.0)
        .collect();
    let mut bands = Vec::new();
    let mut k = 0;
    while k < out.len() {
        if !out[k] {
            k += 1;
            continue;
        }
        let start = k;
        while k < out.len() && out[k] {
            k += 1;
        }
        let x = t[start..k].to_vec();
        let n = x.len();
        let label = if bands.is_empty() { "GNSS outage" } else { "" };
        bands.push(Band::new(label, x, vec![lo; n], vec![hi; n]).color(PALETTE[3], 0.15));
    }
    bands
}

/// One error panel: the error (gaps where the frame turned round, `breaks`) inside its
/// predicted ±1σ and ±3σ (when given), scaled by `k` for display; outages and pole
/// crossings marked.
fn error_panel(
    r: &Recorded,
    t: &[f64],
    label: String,
    e: Vec<f64>,
    sigma: Option<Vec<f64>>,
    k: f64,
    breaks: &[usize],
) -> Panel {
    let e: Vec<f64> = e.iter().map(|x| x * k).collect();
    let mut p = Panel::new(label);
    let sigma: Option<Vec<f64>> = sigma.map(|s| s.iter().map(|x| x * k).collect());
    let top = sigma
        .iter()
        .flatten()
        .map(|s| 3.0 * s)
        .chain(e.iter().copied())
        .filter(|x| x.is_finite())
        .fold(0.0f64, |m, x| m.max(x.abs()));
    if let Some(s) = &sigma {
        for b in outage_bands(r, t, -top, top) {
            p = p.band(b);
        }
        let scaled = |f: f64| -> (Vec<f64>, Vec<f64>) {
            (
                s.iter().map(|x| -f * x).collect(),
                s.iter().map(|x| f * x).collect(),
            )
        };
        let (lo3, hi3) = scaled(3.0);
        let (lo1, hi1) = scaled(1.0);
        p = p
            .band(Band::new("±3σ predicted", t.to_vec(), lo3, hi3).color(PALETTE[5], 0.18))
            .band(Band::new("±1σ predicted", t.to_vec(), lo1, hi1).color(PALETTE[0], 0.28));
    }
    let (x, y) = broken(t, &e, breaks);
    p = p.line(Line::new("INS − true", x, y).color(INS));
    for (n, &i) in breaks.iter().enumerate() {
        let at = 0.5 * (t[i - 1] + t[i]);
        let label = if n == 0 { "over a pole: reversed" } else { "" };
        p = p.line(
            Line::new(label, vec![at, at], vec![-top, top])
                .color(PALETTE[6])
                .dashed(),
        );
    }
    p
}

/// Position, velocity and attitude errors against their predicted envelopes.
pub fn navigation_figures(r: &Recorded, t: &[f64]) -> Vec<(&'static str, Figure)> {
    let mut out = Vec::new();
    let time = "time (s)";
    let llh = |who: &str| triad(r, named(&format!("{who}."), ["lat", "lon", "alt"]));
    let (truth, ins) = (llh("truth"), llh("ins"));
    let breaks = match &truth {
        Some(p) => {
            let (lat, lon): (Vec<f64>, Vec<f64>) = p.iter().map(|x| (x[0], x[1])).unzip();
            frame_turns(&lat, &lon)
        }
        None => Vec::new(),
    };

    // North and east reverse over a pole; down does not.
    let breaks_of = |k: usize| if k < 2 { &breaks[..] } else { &[] };
    let mut fig = Figure::new("INS position error and predicted envelope", time);
    for (k, axis) in AXES.iter().enumerate() {
        if let Some(e) = r.column(&format!("err.{axis}")) {
            let sigma = sigma_column(r, &format!("ins.sigma_{axis}"));
            let label = format!("{axis} error (m)");
            fig = fig.panel(error_panel(r, t, label, e, sigma, 1.0, breaks_of(k)));
        }
    }
    if !fig.panels.is_empty() {
        out.push(("position_error.svg", fig));
    }
    let (Some(truth), Some(ins)) = (truth, ins) else {
        return out;
    };

    let v = |who: &str| triad(r, named(&format!("{who}.v_"), AXES));
    if let (Some(vt), Some(vi)) = (v("truth"), v("ins")) {
        let errors: Vec<[f64; 3]> = (0..t.len())
            .map(|i| velocity_error(truth[i], ins[i], vt[i], vi[i]))
            .collect();
        let mut fig = Figure::new("INS velocity error and predicted envelope", time);
        for (k, axis) in AXES.iter().enumerate() {
            let e = errors.iter().map(|x| x[k]).collect();
            let sigma = sigma_column(r, &format!("ins.sigma_v_{axis}"));
            let label = format!("{axis} velocity error (m/s)");
            fig = fig.panel(error_panel(r, t, label, e, sigma, 1.0, breaks_of(k)));
        }
        out.push(("velocity_error.svg", fig));
    }

    let euler = |who: &str| triad(r, named(&format!("{who}."), ["roll", "pitch", "yaw"]));
    if let (Some(at), Some(ai)) = (euler("truth"), euler("ins")) {
        let errors: Vec<[f64; 3]> = (0..t.len())
            .map(|i| attitude_error(truth[i], ins[i], at[i], ai[i]))
            .collect();
        let mut fig = Figure::new("INS attitude error and predicted envelope", time);
        let names = ["north tilt", "east tilt", "heading"];
        for (k, (axis, name)) in AXES.iter().zip(names).enumerate() {
            let e = errors.iter().map(|x| x[k]).collect();
            let sigma = sigma_column(r, &format!("ins.sigma_att_{axis}"));
            let label = format!("{name} error (deg)");
            let deg = 180.0 / std::f64::consts::PI;
            fig = fig.panel(error_panel(r, t, label, e, sigma, deg, breaks_of(k)));
        }
        out.push(("attitude_error.svg", fig));
    }
    out
}

/// The centred moving mean of the finite `y` over `window` seconds of `t`, at the rows whose
/// whole window lies inside the finite samples (NaN elsewhere), and the number of samples
/// each mean holds.
pub fn moving_mean(t: &[f64], y: &[f64], window: f64) -> (Vec<f64>, Vec<usize>) {
    let n = t.len().min(y.len());
    let ok: Vec<usize> = (0..n)
        .filter(|&i| t[i].is_finite() && y[i].is_finite())
        .collect();
    let (mut mean, mut count) = (vec![f64::NAN; n], vec![0usize; n]);
    let (Some(&first), Some(&last)) = (ok.first(), ok.last()) else {
        return (mean, count);
    };
    let half = 0.5 * window;
    // Running sums over `ok`: sum[j] of the first j samples.
    let mut sum = vec![0.0; ok.len() + 1];
    for (j, &i) in ok.iter().enumerate() {
        sum[j + 1] = sum[j] + y[i];
    }
    let (mut lo, mut hi) = (0, 0);
    for &i in &ok {
        if t[i] - half < t[first] - 1e-9 || t[i] + half > t[last] + 1e-9 {
            continue;
        }
        while t[ok[lo]] < t[i] - half - 1e-9 {
            lo += 1;
        }
        while hi < ok.len() && t[ok[hi]] <= t[i] + half + 1e-9 {
            hi += 1;
        }
        count[i] = hi - lo;
        mean[i] = (sum[hi] - sum[lo]) / count[i] as f64;
    }
    (mean, count)
}

/// The moving-mean window for a flight of `span` seconds: [`SENSOR_WINDOW`], or a tenth of
/// the flight when that is shorter.
pub fn sensor_window(span: f64) -> f64 {
    SENSOR_WINDOW.min(0.1 * span)
}

/// Measured minus true specific force (mg) and angular rate (°/h), body axes, as a moving
/// mean; with the IMU's true bias, ±2σ of the noise of one window's mean around it.
pub fn sensor_figures(r: &Recorded, t: &[f64]) -> Vec<(&'static str, Figure)> {
    let mut out = Vec::new();
    let (Some(&t0), Some(&t1)) = (t.first(), t.last()) else {
        return out;
    };
    let window = sensor_window(t1 - t0);
    let w = crate::report::page::human(window);
    let w = w.trim_end_matches('0').trim_end_matches('.');
    for (file, title, truth, meas, bias, unit, k) in [
        (
            "accel_error.svg",
            "Accelerometer error: measured − true specific force",
            "truth.f_",
            "ins.f_meas_",
            "ins.accel_bias_true_",
            "mg",
            1e3 / G0,
        ),
        (
            "gyro_error.svg",
            "Gyro error: measured − true angular rate",
            "truth.w_",
            "ins.w_meas_",
            "ins.gyro_bias_true_",
            "°/h",
            DEG_PER_H,
        ),
    ] {
        let mut fig = Figure::new(format!("{title}, {w}-s moving mean"), "time (s)");
        for axis in ["x", "y", "z"] {
            let (Some(m), Some(tr)) = (
                r.column(&format!("{meas}{axis}")),
                r.column(&format!("{truth}{axis}")),
            ) else {
                continue;
            };
            // The first row's measurement is of no step (the INS writes 0 there).
            let d: Vec<f64> = (0..t.len())
                .map(|i| if i == 0 { f64::NAN } else { (m[i] - tr[i]) * k })
                .collect();
            let (mean, count) = moving_mean(t, &d, window);
            let mut p = Panel::new(format!("{axis} ({unit})"));
            if let Some(b) = r.column(&format!("{bias}{axis}")) {
                let b: Vec<f64> = b.iter().map(|x| x * k).collect();
                // The samples' spread about their mean, and so the noise of a window's mean.
                let resid: Vec<f64> = d
                    .iter()
                    .zip(&mean)
                    .filter(|(a, m)| a.is_finite() && m.is_finite())
                    .map(|(a, m)| a - m)
                    .collect();
                if resid.len() > 1 {
                    let sd = (resid.iter().map(|x| x * x).sum::<f64>() / (resid.len() - 1) as f64)
                        .sqrt();
                    let half: Vec<f64> = count
                        .iter()
                        .map(|&c| {
                            if c > 0 {
                                2.0 * sd / (c as f64).sqrt()
                            } else {
                                f64::NAN
                            }
                        })
                        .collect();
                    let lo = b.iter().zip(&half).map(|(b, h)| b - h).collect();
                    let hi = b.iter().zip(&half).map(|(b, h)| b + h).collect();
                    p = p.band(
                        Band::new("true bias ± 2σ noise", t.to_vec(), lo, hi)
                            .color(PALETTE[0], 0.2),
                    );
                }
                p = p.line(
                    Line::new("true bias", t.to_vec(), b)
                        .color(PALETTE[0])
                        .dashed(),
                );
            }
            p = p.line(Line::new("measured − true, mean", t.to_vec(), mean).color(INS));
            fig = fig.panel(p);
        }
        if !fig.panels.is_empty() {
            out.push((file, fig));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_moving_mean_is_centred_and_only_where_its_window_fits() {
        let t: Vec<f64> = (0..11).map(f64::from).collect();
        let mut y: Vec<f64> = t.iter().map(|x| x * x).collect();
        y[0] = f64::NAN;
        let (m, n) = moving_mean(&t, &y, 4.0);
        // t = 3: (1 + 4 + 9 + 16 + 25) / 5; rows 1, 2, 9, 10 have no whole window.
        assert_eq!(m[3], 11.0);
        assert_eq!(n[3], 5);
        assert!(m[2].is_nan() && m[9].is_nan() && m[10].is_nan() && m[0].is_nan());
        assert_eq!(m[8], (36.0 + 49.0 + 64.0 + 81.0 + 100.0) / 5.0);
    }

    /// A constant bias under white noise: the moving mean finds the bias to within the noise
    /// of a mean of n samples (σ/√n; 4σ/√n allowed, a 6e-5 chance per row of 3601), and the
    /// band around the true bias is ±2σ/√n with σ estimated from the samples (to 2 %: the
    /// estimate of σ from 3000 samples has a relative σ of 1.3 %).
    #[test]
    fn a_bias_shows_through_the_noise() {
        let n = 3601;
        let t: Vec<f64> = (0..n).map(|i| i as f64).collect();
        let (bias, sigma) = (25e-6 * G0, 50e-6 * G0);
        // A seeded xorshift and Box–Muller: independent of the INS's generator.
        let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut u = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let noise: Vec<f64> = (0..n)
            .map(|_| {
                let (a, b) = (u().max(1e-300), u());
                (-2.0 * a.ln()).sqrt() * (std::f64::consts::TAU * b).cos()
            })
            .collect();
        let cols = ["time", "truth.f_x", "ins.f_meas_x", "ins.accel_bias_true_x"];
        let r = Recorded {
            columns: cols.map(String::from).to_vec(),
            rows: (0..n)
                .map(|i| vec![t[i], 1.0, 1.0 + bias + sigma * noise[i], bias])
                .collect(),
            parameters: Vec::new(),
        };
        let figs = sensor_figures(&r, &t);
        assert_eq!(figs.len(), 1);
        let (file, fig) = &figs[0];
        assert_eq!(*file, "accel_error.svg");
        assert!(fig.title.ends_with(", 300-s moving mean"), "{}", fig.title);
        let p = &fig.panels[0];
        let mean = &p.lines[1].y;
        let k = 1e3 / G0;
        let per_window = sigma * k / 301f64.sqrt();
        let mut seen = 0;
        for (i, m) in mean.iter().enumerate() {
            if m.is_finite() {
                seen += 1;
                assert!((m - bias * k).abs() < 4.0 * per_window, "row {i}: {m}");
                let half = p.bands[0].hi[i] - bias * k;
                assert!((half / (2.0 * per_window) - 1.0).abs() < 0.02, "{half}");
            }
        }
        assert_eq!(seen, n - 300 - 1);
    }

    /// Ten rows over the North Pole along a meridian, the INS on the truth but 0.01 m/s
    /// faster north and 1 mrad off in heading; σ given for velocity, zero for attitude (as
    /// the free-inertial INS writes it).
    fn over_the_pole() -> Recorded {
        let deg = std::f64::consts::PI / 180.0;
        let cols = [
            "time",
            "truth.lat",
            "truth.lon",
            "truth.alt",
            "ins.lat",
            "ins.lon",
            "ins.alt",
            "truth.v_north",
            "truth.v_east",
            "truth.v_down",
            "ins.v_north",
            "ins.v_east",
            "ins.v_down",
            "truth.roll",
            "truth.pitch",
            "truth.yaw",
            "ins.roll",
            "ins.pitch",
            "ins.yaw",
            "err.north",
            "err.east",
            "err.down",
            "ins.sigma_v_north",
            "ins.sigma_v_east",
            "ins.sigma_v_down",
            "ins.sigma_att_north",
            "ins.sigma_att_east",
            "ins.sigma_att_down",
        ];
        let rows = (0..10)
            .map(|k| {
                let before = k < 5;
                let lat = (90.0 - (f64::from(k) - 4.5).abs() * 0.01) * deg;
                let lon = if before { 15.0 * deg } else { -165.0 * deg };
                let yaw = if before { 0.0 } else { std::f64::consts::PI };
                let s = if before { 1.0 } else { -1.0 };
                vec![
                    f64::from(k),
                    lat,
                    lon,
                    1e4,
                    lat,
                    lon,
                    1e4,
                    s * 250.0,
                    0.0,
                    0.0,
                    s * 250.01,
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    yaw,
                    0.0,
                    0.0,
                    yaw + 1e-3,
                    s * 100.0,
                    s * 50.0,
                    1.0,
                    0.02,
                    0.02,
                    0.01,
                    0.0,
                    0.0,
                    0.0,
                ]
            })
            .collect();
        Recorded {
            columns: cols.map(String::from).to_vec(),
            rows,
            parameters: Vec::new(),
        }
    }

    /// Over the pole the north/east lines break once, between the rows either side, and a
    /// marker says why (down, which does not reverse, goes on); the errors themselves are the INS's (0.01 m/s along the track,
    /// 1 mrad of heading) on both sides, with the σ bands where the INS gives σ.
    #[test]
    fn error_lines_break_over_a_pole_and_bands_need_a_sigma() {
        let r = over_the_pole();
        let t = r.column("time").unwrap();
        let figs = navigation_figures(&r, &t);
        let names: Vec<&str> = figs.iter().map(|(n, _)| *n).collect();
        assert_eq!(
            names,
            [
                "position_error.svg",
                "velocity_error.svg",
                "attitude_error.svg"
            ]
        );
        for (_, f) in &figs {
            for (k, p) in f.panels.iter().enumerate() {
                let e = &p.lines[0];
                let gaps: Vec<usize> = (0..e.y.len()).filter(|&i| e.y[i].is_nan()).collect();
                if k < 2 {
                    assert_eq!(gaps, [5], "{}", p.y_label);
                    assert_eq!(p.lines[1].label, "over a pole: reversed");
                    assert_eq!(p.lines[1].x, [4.5, 4.5]);
                } else {
                    assert!(gaps.is_empty() && p.lines.len() == 1, "{}", p.y_label);
                }
            }
        }
        let v = &figs[1].1.panels[0];
        // The INS 0.01 m/s faster along the track: +0.01 north, then −0.01 (heading south).
        assert!((v.lines[0].y[0] - 0.01).abs() < 1e-9 && (v.lines[0].y[10] + 0.01).abs() < 1e-9);
        let band = v.bands.iter().find(|b| b.label == "±1σ predicted").unwrap();
        assert_eq!(band.hi[0], 0.02);
        let a = &figs[2].1.panels[2];
        assert!(a.bands.is_empty(), "attitude σ of zero is no σ");
        let heading = &a.lines[0].y;
        assert!(
            heading
                .iter()
                .filter(|x| x.is_finite())
                .all(|x| (x - 1e-3f64.to_degrees()).abs() < 1e-9)
        );
        // Same rows, same bytes.
        let again = navigation_figures(&r, &t);
        for ((_, a), (_, b)) in figs.iter().zip(&again) {
            assert_eq!(a.svg(), b.svg());
        }
    }
}
