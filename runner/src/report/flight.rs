//! The figures of a flight (the seed's figures 11–18, rebuilt from the run, plus the ground
//! track and the errors inside their predicted envelopes) and the one-page HTML report.
//!
//! Draws [`crate::results::flight`]; knows nothing of FMUs or files.

use std::fmt::Write;

use schuler_nav::error::NM;

use crate::markup::escape;
use crate::report::errors::{navigation_figures, outage_bands, sensor_figures};
use crate::report::page::{figures_html, human, north_east_down, page_head};
use crate::report::plot::{Band, Figure, Line, PALETTE, Panel};
use crate::report::track::map_line;
use crate::results::flight::{Recorded, Summary, TrackFit};

/// The plot files of a flight with a motion platform (a `motion` instance), besides the others.
pub const MOTION_PLOT_FILES: &[&str] = &[
    "platform_pose.svg",
    "legs.svg",
    "felt_specific_force.svg",
    "perceived_bank.svg",
];

/// The plot files of a GNSS-aided flight only, besides the others.
pub const AIDED_PLOT_FILES: &[&str] = &["bias_estimates.svg", "nis.svg"];

/// Every plot file a flight writes, in report order (with a motion platform only,
/// [`MOTION_PLOT_FILES`]; with GNSS aiding only, [`AIDED_PLOT_FILES`]).
pub const PLOT_FILES: &[&str] = &[
    "lat_lon.svg",
    "altitude.svg",
    "lat_lon_rates.svg",
    "nav_frame_rates.svg",
    "body_rates.svg",
    "specific_force.svg",
    "accel_error.svg",
    "gyro_error.svg",
    "ground_track.svg",
    "position_error.svg",
    "velocity_error.svg",
    "attitude_error.svg",
    "horizontal_error.svg",
    "platform_pose.svg",
    "legs.svg",
    "felt_specific_force.svg",
    "perceived_bank.svg",
    "bias_estimates.svg",
    "nis.svg",
];

/// What each figure shows, for the report.
fn caption(file: &str) -> &'static str {
    match file {
        "lat_lon.svg" => {
            "Latitude and longitude against time, true and as the INS computes them (seed \
             figures 11 and 15; figure 18 for the London–Glasgow flight)."
        }
        "altitude.svg" => {
            "Height above the WGS-84 ellipsoid, true and INS (seed figures 12 and 16); the \
             INS's vertical channel is held by the baro loop."
        }
        "lat_lon_rates.svg" => {
            "Rates of change of latitude and longitude along the true flight (seed figure 13): \
             dlat/dt = v_N/(R_N+h), dlon/dt = v_E/((R_E+h) cos lat)."
        }
        "nav_frame_rates.svg" => {
            "Angular rate of the NED frame with respect to inertial space, earth rate plus \
             transport rate, resolved in NED (seed figure 14)."
        }
        "body_rates.svg" => {
            "Body angular rate with respect to inertial space: true, and as the gyros measure \
             it over the last step (seed figures 14 and 17)."
        }
        "specific_force.svg" => {
            "Specific force in the body frame: true, and as the accelerometers measure it over \
             the last step."
        }
        "accel_error.svg" => {
            "Accelerometer error per body axis: measured minus true specific force (mg), as a \
             centred moving mean over 300 s (a tenth of the flight when that is shorter; the \
             title says) of the rows' samples, each the INS's measurement over one step, so that \
             the bias shows through their noise (the mean of n rows has 1/√n of one sample's \
             noise). Dashed: the IMU's true bias (turn-on and instability); shaded: ±2σ of one \
             window mean's noise about it (σ from the samples' spread). Beyond that band is the \
             scale-factor and misalignment error times the specific force (on z: 1 g times the \
             scale-factor error)."
        }
        "gyro_error.svg" => {
            "Gyro error per body axis: measured minus true angular rate (°/h), as a centred \
             moving mean over 300 s (a tenth of the flight when that is shorter; the title \
             says) of the rows' one-step samples. Dashed: the IMU's true bias; shaded: ±2σ of \
             one window mean's noise about it. A navigation-grade gyro's 0.01 °/h bias is below \
             that noise: with one 0.01-s sample per second the angle random walk still leaves \
             about 0.07 °/h on a 300-s mean."
        }
        "ground_track.svg" => {
            "Ground track: latitude against longitude, true and INS. A line that crosses ±180° \
             runs to the edge and comes in from the other; over a pole it breaks."
        }
        "position_error.svg" => {
            "INS position error (INS minus truth as a vector in the truth's NED: north and east \
             from the ECEF difference at the true height, down the height difference), with \
             the ±1σ and ±3σ envelopes the INS's error covariance predicts. Over a pole north and \
             east reverse with the frame: their lines break there (dashed)."
        }
        "velocity_error.svg" => {
            "INS velocity error (the INS's velocity vector minus the true, in the truth's NED), \
             with the ±1σ and ±3σ envelopes the INS's error covariance predicts (free-inertial, \
             or the filter's when GNSS-aided; none drawn when the INS predicts no σ); over a \
             pole north and east reverse with the frame and their lines break (dashed)."
        }
        "attitude_error.svg" => {
            "INS attitude error: the small rotation φ from the true body attitude to the INS's, \
             C_INS = exp([φ×]) C_true, both in the truth's NED; its north and east components \
             are the tilts, its down component the heading error (INS minus true yaw in level \
             flight), with the ±1σ and ±3σ envelopes the INS's error covariance predicts \
             (free-inertial, or the filter's when GNSS-aided; none drawn when the INS predicts \
             no σ); over a pole the tilts reverse with the frame and their lines break \
             (dashed)."
        }
        "bias_estimates.svg" => {
            "GNSS aiding: the filter's accelerometer (mg) and gyro (°/h) bias estimates against \
             the true biases, per body axis, with the estimate ±3σ; shaded: GNSS outages."
        }
        "nis.svg" => {
            "GNSS aiding: normalized innovation squared of each update, with the two-sided 95 % \
             band of χ²(3) it falls in 95 % of the time when a position-aided filter is consistent \
             (with velocity aiding the NIS has 6 degrees of freedom: band [1.24, 14.45])."
        }
        "horizontal_error.svg" => {
            "Horizontal position error against time, with the predicted √(σN²+σE²) and three \
             times it."
        }
        "platform_pose.svg" => {
            "Motion platform pose the classical washout commands (and the legs can reach): \
             displacement of the platform from neutral in the base frame (x forward, y right, z \
             down) and its 3-2-1 Euler angles."
        }
        "legs.svg" => {
            "The six actuator lengths of the Stewart platform against their limits (dashed): a \
             leg at a limit means the washout's pose was clipped (saturated)."
        }
        "felt_specific_force.svg" => {
            "Specific force: the aircraft's, as the pilot's otoliths signal it in the aircraft, \
             and as the pilot on the platform feels it (Young–Meiry otolith model): sustained g \
             is washed out on the platform, sustained horizontal force held by tilt."
        }
        "perceived_bank.svg" => {
            "True bank against the bank the pilot perceives, in the aircraft and on the \
             platform (canals with adaptation and threshold, otoliths, perceived vertical); \
             shaded where the pilot in the aircraft, or on the platform, has the leans: \
             perceived and true bank apart by more than the threshold while the canals signal \
             no rotation."
        }
        _ => "",
    }
}

const TRUE: &str = PALETTE[0];
const INS: &str = PALETTE[1];

fn deg(v: Vec<f64>) -> Vec<f64> {
    v.into_iter().map(f64::to_degrees).collect()
}

/// Measured values describe the step that ended at a row: the first row has none.
fn from_second(mut v: Vec<f64>) -> Vec<f64> {
    if let Some(x) = v.first_mut() {
        *x = f64::NAN;
    }
    v
}

/// The figures, by file name; a figure whose columns are missing is left out.
pub fn figures(r: &Recorded) -> Vec<(&'static str, Figure)> {
    let Some(t) = r.column("time") else {
        return Vec::new();
    };
    let col = |n: &str| r.column(n);
    let time = "time (s)";
    let mut out = Vec::new();
    let pair = |label: &str, truth: &str, ins: &str, f: &dyn Fn(Vec<f64>) -> Vec<f64>| {
        let mut p = Panel::new(label);
        if let Some(v) = col(truth) {
            p = p.line(Line::new("true", t.clone(), f(v)).color(TRUE));
        }
        if let Some(v) = col(ins) {
            p = p.line(Line::new("INS", t.clone(), f(v)).color(INS).dashed());
        }
        p
    };
    let id = |v: Vec<f64>| v;

    out.push((
        "lat_lon.svg",
        Figure::new("Latitude and longitude", time)
            .panel(pair("latitude (deg)", "truth.lat", "ins.lat", &deg))
            .panel(pair("longitude (deg)", "truth.lon", "ins.lon", &deg)),
    ));
    out.push((
        "altitude.svg",
        Figure::new("Altitude", time).panel(pair("height (m)", "truth.alt", "ins.alt", &id)),
    ));
    if let (Some(lat_rate), Some(lon_rate)) = (col("truth.lat_rate"), col("truth.lon_rate")) {
        out.push((
            "lat_lon_rates.svg",
            Figure::new("Rates of change of latitude and longitude", time)
                .panel(
                    Panel::new("dlat/dt (rad/s)")
                        .line(Line::new("latitude rate", t.clone(), lat_rate).color(TRUE)),
                )
                .panel(
                    Panel::new("dlon/dt (rad/s)")
                        .line(Line::new("longitude rate", t.clone(), lon_rate).color(PALETTE[2])),
                ),
        ));
    }
    let mut nav = Panel::new("ω_in (rad/s)");
    for (name, label, c) in [
        ("truth.w_in_n", "north", PALETTE[0]),
        ("truth.w_in_e", "east", PALETTE[1]),
        ("truth.w_in_d", "down", PALETTE[2]),
    ] {
        if let Some(v) = col(name) {
            nav = nav.line(Line::new(label, t.clone(), v).color(c));
        }
    }
    if !nav.lines.is_empty() {
        out.push((
            "nav_frame_rates.svg",
            Figure::new("Angular rate of the NED frame w.r.t. inertial space", time).panel(nav),
        ));
    }
    let measured = |title: &str, unit: &str, truth: &str, meas: &str| {
        let mut f = Figure::new(title, time);
        for axis in ["x", "y", "z"] {
            let mut p = Panel::new(format!("{axis} ({unit})"));
            if let Some(v) = col(&format!("ins.{meas}_{axis}")) {
                p = p.line(Line::new("measured", t.clone(), from_second(v)).color(INS));
            }
            if let Some(v) = col(&format!("truth.{truth}_{axis}")) {
                p = p.line(Line::new("true", t.clone(), v).color(TRUE));
            }
            if !p.lines.is_empty() {
                f = f.panel(p);
            }
        }
        f
    };
    out.push((
        "body_rates.svg",
        measured(
            "Body angular rate, true and measured",
            "rad/s",
            "w",
            "w_meas",
        ),
    ));
    out.push((
        "specific_force.svg",
        measured("Specific force, true and measured", "m/s²", "f", "f_meas"),
    ));
    out.extend(sensor_figures(r, &t));
    let mut track = Figure::new("Ground track", "longitude (deg)");
    let mut p = Panel::new("latitude (deg)");
    for (who, label, c, dashed) in [("truth", "true", TRUE, false), ("ins", "INS", INS, true)] {
        if let (Some(lat), Some(lon)) = (col(&format!("{who}.lat")), col(&format!("{who}.lon"))) {
            let (x, y) = map_line(&lat, &lon);
            let l = Line::new(label, x, y).color(c);
            p = p.line(if dashed { l.dashed() } else { l });
        }
    }
    track.panel_height = 420.0;
    out.push(("ground_track.svg", track.panel(p)));
    out.extend(navigation_figures(r, &t));
    motion_figures(r, &t, &mut out);
    out.extend(aided_figures(r, &t));
    if let Some(h) = col("err.horizontal") {
        let mut p = Panel::new("horizontal error (m)")
            .line(Line::new("INS − true", t.clone(), h).color(INS));
        if let (Some(n), Some(e)) = (col("ins.sigma_north"), col("ins.sigma_east")) {
            let s: Vec<f64> = n.iter().zip(&e).map(|(a, b)| a.hypot(*b)).collect();
            let s3: Vec<f64> = s.iter().map(|x| 3.0 * x).collect();
            p = p
                .line(
                    Line::new("predicted √(σN²+σE²)", t.clone(), s)
                        .color(PALETTE[0])
                        .dashed(),
                )
                .line(
                    Line::new("3 × predicted", t.clone(), s3)
                        .color(PALETTE[5])
                        .dashed(),
                );
        }
        out.push((
            "horizontal_error.svg",
            Figure::new("Horizontal position error", time).panel(p),
        ));
    }
    out
}

/// The motion platform's figures, when the flight had a `motion` instance.
fn motion_figures(r: &Recorded, t: &[f64], out: &mut Vec<(&'static str, Figure)>) {
    let col = |n: &str| r.column(&format!("motion.{n}"));
    let Some(surge) = col("surge") else {
        return;
    };
    let time = "time (s)";
    let line = |label: &str, v: Vec<f64>, c: &str| Line::new(label, t.to_vec(), v).color(c);
    let mut translation = Panel::new("displacement (m)").line(line("surge", surge, PALETTE[0]));
    let mut rotation = Panel::new("angle (deg)");
    for (k, (lin, ang)) in [("sway", "roll"), ("heave", "pitch"), ("", "yaw")]
        .iter()
        .enumerate()
    {
        if let Some(v) = col(lin) {
            translation = translation.line(line(lin, v, PALETTE[k + 1]));
        }
        if let Some(v) = col(ang) {
            rotation = rotation.line(line(ang, deg(v), PALETTE[k]));
        }
    }
    out.push((
        "platform_pose.svg",
        Figure::new("Motion platform pose", time)
            .panel(translation)
            .panel(rotation),
    ));

    let mut legs = Panel::new("leg length (m)");
    for k in 1..=6 {
        if let Some(v) = col(&format!("leg_{k}")) {
            legs = legs.line(line(
                &format!("leg {k}"),
                v,
                PALETTE[(k - 1) % PALETTE.len()],
            ));
        }
    }
    for (name, label) in [("motion.leg_min", "leg_min"), ("motion.leg_max", "leg_max")] {
        if let Some(&(_, x)) = r.parameters.iter().find(|(n, _)| n == name) {
            legs = legs.line(line(label, vec![x; t.len()], "#000000").dashed());
        }
    }
    out.push((
        "legs.svg",
        Figure::new("Stewart platform legs and their limits", time).panel(legs),
    ));

    let mut felt = Figure::new("Specific force: aircraft and felt", time);
    for axis in ["x", "y", "z"] {
        let mut p = Panel::new(format!("{axis} (m/s²)"));
        if let Some(v) = r.column(&format!("truth.f_{axis}")) {
            p = p.line(line("aircraft", v, TRUE));
        }
        if let Some(v) = col(&format!("felt_f_aircraft_{axis}")) {
            p = p.line(line("felt in the aircraft", v, PALETTE[2]).dashed());
        }
        if let Some(v) = col(&format!("felt_f_{axis}")) {
            p = p.line(line("felt on the platform", v, PALETTE[1]));
        }
        felt = felt.panel(p);
    }
    out.push(("felt_specific_force.svg", felt));

    let mut bank = Panel::new("bank (deg)");
    let mut lines = Vec::new();
    if let Some(v) = r.column("truth.roll") {
        lines.push(line("true", deg(v), TRUE));
    }
    if let Some(v) = col("perceived_roll_aircraft") {
        lines.push(line("perceived in the aircraft", deg(v), PALETTE[1]));
    }
    if let Some(v) = col("perceived_roll") {
        lines.push(line("perceived on the platform", deg(v), PALETTE[2]).dashed());
    }
    let reach = lines
        .iter()
        .flat_map(|l| l.y.iter())
        .filter(|y| y.is_finite())
        .fold(1.0f64, |m, y| m.max(y.abs()));
    for (flag, label, color) in [
        ("leans", "leans in the aircraft", PALETTE[5]),
        ("leans_platform", "leans on the platform", PALETTE[3]),
    ] {
        if let Some(leans) = col(flag) {
            let (lo, hi): (Vec<f64>, Vec<f64>) = leans
                .iter()
                .map(|&x| if x > 0.5 { (-reach, reach) } else { (0.0, 0.0) })
                .unzip();
            bank = bank.band(Band::new(label, t.to_vec(), lo, hi).color(color, 0.2));
        }
    }
    for l in lines {
        bank = bank.line(l);
    }
    out.push((
        "perceived_bank.svg",
        Figure::new("True and perceived bank; the leans shaded", time).panel(bank),
    ));
}

/// Bias estimates against the truth, and the NIS, when the INS filters GNSS fixes.
fn aided_figures(r: &Recorded, t: &[f64]) -> Vec<(&'static str, Figure)> {
    let mut out = Vec::new();
    let time = "time (s)";
    let col = |n: &str| r.column(n);
    if col("ins.accel_bias_est_x").is_none() || col("gnss.fix_count").is_none() {
        return out;
    }
    let mut fig = Figure::new("Sensor bias estimates", time);
    let mg = 1e3 / 9.80665;
    let deg_h = 3600.0 * 180.0 / std::f64::consts::PI;
    for (sensor, unit, k) in [("accel", "mg", mg), ("gyro", "°/h", deg_h)] {
        for axis in ["x", "y", "z"] {
            let (Some(est), Some(truth), Some(s)) = (
                col(&format!("ins.{sensor}_bias_est_{axis}")),
                col(&format!("ins.{sensor}_bias_true_{axis}")),
                col(&format!("ins.sigma_{sensor}_bias_{axis}")),
            ) else {
                continue;
            };
            let scale = |v: &[f64]| v.iter().map(|x| x * k).collect::<Vec<f64>>();
            let lo: Vec<f64> = est.iter().zip(&s).map(|(e, s)| (e - 3.0 * s) * k).collect();
            let hi: Vec<f64> = est.iter().zip(&s).map(|(e, s)| (e + 3.0 * s) * k).collect();
            let (mn, mx) = lo
                .iter()
                .chain(&hi)
                .filter(|x| x.is_finite())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                    (a.min(*x), b.max(*x))
                });
            let mut p = Panel::new(format!("{sensor} {axis} ({unit})"));
            for b in outage_bands(r, t, mn, mx) {
                p = p.band(b);
            }
            p = p
                .band(Band::new("estimate ±3σ", t.to_vec(), lo, hi).color(PALETTE[0], 0.2))
                .line(Line::new("true", t.to_vec(), scale(&truth)).color(TRUE))
                .line(Line::new("estimate", t.to_vec(), scale(&est)).color(INS));
            fig = fig.panel(p);
        }
    }
    out.push(("bias_estimates.svg", fig));
    if let Some(nis) = col("ins.nis") {
        let (lo, hi) = (0.215_795, 9.348_404); // χ²(3) at 0.025 and 0.975
        let n = t.len();
        let p = Panel::new("NIS")
            .band(
                Band::new("95 % band of χ²(3)", t.to_vec(), vec![lo; n], vec![hi; n])
                    .color(PALETTE[0], 0.2),
            )
            .line(Line::new("NIS", t.to_vec(), nis).color(INS));
        out.push((
            "nis.svg",
            Figure::new("Normalized innovation squared", time).panel(p),
        ));
    }
    out
}

pub fn html(s: &Summary, figures: &[(&str, Figure)]) -> String {
    let mut h = String::new();
    let title = format!("Schuler flight: {}", s.scenario);
    page_head(&mut h, &title, s.description.as_deref());
    if s.completed {
        let _ = writeln!(
            h,
            "<div class=\"status ok\">Completed: {} s flown in {} steps of {} s.</div>",
            human(s.end_time),
            s.steps,
            s.step
        );
    } else {
        let _ = writeln!(
            h,
            "<div class=\"status failed\">Incomplete: the run stopped at t = {} s of {} s: {}. \
             The table and figures show the rows up to there.</div>",
            human(s.end_time),
            human(s.stop_time),
            escape(s.error.as_deref().unwrap_or("unknown error"))
        );
        if let Some(f) = &s.failure {
            let _ = writeln!(
                h,
                "<div class=\"status failed\">{} returned {} from {} at t = {} s and said: \
                 <code>{}</code></div>",
                escape(&f.fmu),
                escape(&f.status),
                escape(&f.call),
                human(f.time),
                escape(&f.message)
            );
        }
    }
    let mut rows: Vec<(&str, String)> = vec![
        ("IMU grade", s.grade.clone()),
        ("seed", s.seed.to_string()),
        ("algorithm", s.algorithm.clone()),
        ("communication step", format!("{} s", s.step)),
        ("output interval", format!("{} s", s.output_interval)),
        ("stop time", format!("{} s", human(s.stop_time))),
        ("end time", format!("{} s", human(s.end_time))),
        ("steps", s.steps.to_string()),
        (
            "final horizontal error",
            format!(
                "{} m = {} NM",
                human(s.final_error[3]),
                human(s.final_error[3] / NM)
            ),
        ),
        (
            "maximum horizontal error",
            format!(
                "{} m = {} NM (at t = {} s)",
                human(s.max_horizontal_error),
                human(s.max_horizontal_error / NM),
                human(s.max_horizontal_error_time)
            ),
        ),
        (
            "drift rate",
            s.drift_rate().map_or_else(
                || "– (needs one Schuler period)".into(),
                |r| format!("{} NM/h", human(r)),
            ),
        ),
        (
            "final error north / east / down",
            format!("{} m", north_east_down(&s.final_error)),
        ),
        (
            "final predicted 1σ north / east / down",
            format!("{} m", north_east_down(&s.final_sigma)),
        ),
        ("wall time", format!("{} s", human(s.wall_time))),
        (
            "coupled steps per second",
            s.steps_per_second().map_or("–".into(), human),
        ),
    ];
    if let Some(fit) = &s.track_fit {
        // With the flight's figures, before the wall time and speed.
        rows.insert(
            rows.len() - 2,
            ("recorded track fit residual", track_fit_text(fit)),
        );
    }
    h.push_str("<table>\n");
    for (k, v) in rows {
        let _ = writeln!(h, "<tr><th>{}</th><td>{}</td></tr>", escape(k), escape(&v));
    }
    h.push_str("</table>\n");
    figures_html(&mut h, figures, caption);
    let _ = writeln!(
        h,
        "<p class=\"foot\">Data: <a href=\"trajectory.csv\">trajectory.csv</a> (every output \
         at every output interval), <a href=\"summary.json\">summary.json</a>. Made by schuler \
         {}.</p>\n</body>\n</html>",
        env!("CARGO_PKG_VERSION")
    );
    h
}

/// A recorded track's fit residual in one line, for the report and the console.
pub fn track_fit_text(fit: &TrackFit) -> String {
    format!(
        "RMS {} m horizontal, {} m vertical; largest {} m, {} m",
        human(fit.rms_horizontal),
        human(fit.rms_vertical),
        human(fit.max_horizontal),
        human(fit.max_vertical)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_figure_has_a_file_name_listed_and_a_caption() {
        let mut r = Recorded {
            columns: ["time", "truth.lat", "ins.lat", "err.north"]
                .map(String::from)
                .to_vec(),
            rows: vec![vec![0.0, 0.9, 0.9, 0.0], vec![1.0, 0.9, 0.9, 1.0]],
            parameters: Vec::new(),
        };
        let f = figures(&r);
        assert!(
            f.iter()
                .all(|(n, _)| PLOT_FILES.contains(n) && !caption(n).is_empty())
        );
        r.rows.clear();
        for (_, fig) in figures(&r) {
            assert!(fig.svg().ends_with("</svg>\n"));
        }
    }
}
