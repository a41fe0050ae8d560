//! Recorded tracks: a CSV of `time,lat_deg,lon_deg,alt` (s, degrees, m; optionally
//! `roll_deg,pitch_deg,yaw_deg`), e.g. an ADS-B export, smoothed into a flight the truth can
//! fly.
//!
//! The fit: the ECEF position (relative to the first sample) as a quintic B-spline on uniform
//! knots every [`KNOT_SPACING`] s, by linear least squares over all samples (the normal
//! equations are banded, solved by Cholesky). Quintic, so the position is C⁴: velocity,
//! acceleration (hence the bank of coordinated flight and the specific force) and jerk
//! (hence the angular rate) are continuous. The knot spacing is the smoothing: each knot adds
//! one degree of freedom per axis, so white noise of σ on samples every Δt is reduced to about
//! σ √(Δt / knot spacing) per axis, while manoeuvres that change within a knot interval are
//! rounded off. 7 s is the trade-off measured on a 1-Hz track with 5 m of noise per axis of a
//! flight with 5-s roll-ins to a 47° bank (`fmu-truth/tests/missions.rs`): the fit is 3.3 m RMS
//! and 8.3 m at worst from the true flight (5 s: 3.6 / 10.4 m; 10 s: 4.9 / 17 m), where the raw
//! samples are 8.7 m RMS from it. The residual, the samples minus the fit at their times, is
//! reported (RMS and largest, horizontal and vertical: [`Residual`]); for white noise of σ
//! per axis its RMS is σ √(1 − p/N) per axis, p/N the coefficients per sample (0.15 for 1-Hz
//! samples on 7-s knots): for 5 m of noise 4.6 m vertically and 6.5 m horizontally (measured
//! on that track: 4.7 and 6.7 m). The truth then flies the spline
//! exactly — one phase per knot interval, so that no Chebyshev segment straddles a knot — and
//! its IMU signals are the derivatives of the fitted path, as on every other leg. Attitude
//! comes from coordinated flight (yaw along the track, pitch the flight-path angle, bank from
//! the turn rate), or, when the CSV gives it, from the fitted Euler angles.

use nalgebra::Vector3;
use schuler_nav::ecef::{Llh, c_ne, ecef_to_llh, llh_to_ecef};

/// Knot spacing of the fit, s.
pub const KNOT_SPACING: f64 = 7.0;
const DEGREE: usize = 5;
/// Fewest samples per knot interval.
const MIN_SAMPLES_PER_KNOT: usize = 2;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackSample {
    pub t: f64,
    pub lat: f64,
    pub lon: f64,
    pub alt: f64,
    /// Roll, pitch, yaw, rad, when recorded.
    pub euler: Option<[f64; 3]>,
}

/// A uniform B-spline of degree 5 in each of `D` coordinates on knots `t0 + k·dt`.
#[derive(Debug, Clone, PartialEq)]
pub struct Spline<const D: usize> {
    t0: f64,
    dt: f64,
    /// Knot intervals covered.
    intervals: usize,
    /// Coefficient `i` belongs to the basis function starting at knot `i − 5`.
    coeffs: Vec<[f64; D]>,
}

/// The `p + 1` B-splines of degree `p` not zero on a knot interval, at `u` ∈ [0, 1] in it
/// (Cox–de Boor on integer knots: convex combinations, stable), lowest first.
fn basis<const P1: usize>(u: f64) -> [f64; P1] {
    let mut b = [0.0; P1];
    b[0] = 1.0;
    for d in 1..P1 {
        let df = d as f64;
        for m in (0..=d).rev() {
            let left = if m >= 1 {
                (u + df - m as f64) / df * b[m - 1]
            } else {
                0.0
            };
            let right = if m < d {
                (m as f64 + 1.0 - u) / df * b[m]
            } else {
                0.0
            };
            b[m] = left + right;
        }
    }
    b
}

impl<const D: usize> Spline<D> {
    /// The knot interval of `t` and the position in it.
    fn locate(&self, t: f64) -> (usize, f64) {
        let x = ((t - self.t0) / self.dt).clamp(0.0, self.intervals as f64);
        let k = (x.floor() as usize).min(self.intervals - 1);
        (k, x - k as f64)
    }

    /// Value, first and second derivative at `t`.
    pub fn eval(&self, t: f64) -> [[f64; D]; 3] {
        let (k, u) = self.locate(t);
        let c = &self.coeffs[k..k + DEGREE + 1];
        let (b5, b4, b3) = (basis::<6>(u), basis::<5>(u), basis::<4>(u));
        let mut out = [[0.0; D]; 3];
        for a in 0..D {
            out[0][a] = (0..6).map(|m| c[m][a] * b5[m]).sum();
            // d/dx Σ c_j N_j,5 = Σ (c_j − c_{j−1}) N_j,4 on integer knots.
            out[1][a] = (0..5).map(|m| (c[m + 1][a] - c[m][a]) * b4[m]).sum::<f64>() / self.dt;
            out[2][a] = (0..4)
                .map(|m| (c[m + 2][a] - 2.0 * c[m + 1][a] + c[m][a]) * b3[m])
                .sum::<f64>()
                / (self.dt * self.dt);
        }
        out
    }

    /// The least-squares spline through `(t, value)` on [t0, t_end].
    fn fit(points: &[(f64, [f64; D])], dt: f64) -> Result<Spline<D>, String> {
        let (t0, t_end) = (points[0].0, points[points.len() - 1].0);
        let intervals = ((t_end - t0) / dt).ceil().max(1.0) as usize;
        let n = intervals + DEGREE;
        let mut spline = Spline {
            t0,
            dt,
            intervals,
            coeffs: vec![[0.0; D]; n],
        };
        let mut count = vec![0usize; intervals];
        // Normal equations AᵀA c = Aᵀy in band storage: band[i][d] = (AᵀA)[i][i + d].
        let mut band = vec![[0.0f64; DEGREE + 1]; n];
        let mut rhs = vec![[0.0f64; D]; n];
        for &(t, y) in points {
            let (k, u) = spline.locate(t);
            count[k] += 1;
            let b = basis::<6>(u);
            for m in 0..=DEGREE {
                for l in m..=DEGREE {
                    band[k + m][l - m] += b[m] * b[l];
                }
                for a in 0..D {
                    rhs[k + m][a] += b[m] * y[a];
                }
            }
        }
        if let Some(k) = count.iter().position(|&c| c < MIN_SAMPLES_PER_KNOT) {
            return Err(format!(
                "the track has {} sample(s) between t = {:.1} s and {:.1} s: at least \
                 {MIN_SAMPLES_PER_KNOT} are needed every {dt} s",
                count[k],
                t0 + k as f64 * dt,
                t0 + (k + 1) as f64 * dt
            ));
        }
        // Banded Cholesky, L stored in place of the band: band[i][d] = L[i + d][i].
        for i in 0..n {
            let mut diag = band[i][0];
            for d in 1..=DEGREE.min(i) {
                diag -= band[i - d][d] * band[i - d][d];
            }
            if diag <= 1e-12 * band[i][0].max(f64::MIN_POSITIVE) {
                return Err(format!(
                    "the track cannot be fitted near t = {:.1} s (too few samples around it)",
                    t0 + (i as f64 - DEGREE as f64 / 2.0).max(0.0) * dt
                ));
            }
            let l_ii = diag.sqrt();
            band[i][0] = l_ii;
            for d in 1..=DEGREE.min(n - 1 - i) {
                let mut s = band[i][d];
                for e in 1..=DEGREE.min(i) {
                    if d + e <= DEGREE {
                        s -= band[i - e][e] * band[i - e][d + e];
                    }
                }
                band[i][d] = s / l_ii;
            }
        }
        // Forward and back substitution, row i at a time: z[i] −= l · z[j], then z[i] /= L_ii.
        fn axpy<const D: usize>(zi: &mut [f64; D], l: f64, zj: &[f64; D]) {
            for (x, y) in zi.iter_mut().zip(zj) {
                *x -= l * y;
            }
        }
        let mut z = rhs;
        for i in 0..n {
            for d in 1..=DEGREE.min(i) {
                let zj = z[i - d];
                axpy(&mut z[i], band[i - d][d], &zj);
            }
            z[i].iter_mut().for_each(|x| *x /= band[i][0]);
        }
        for i in (0..n).rev() {
            for d in 1..=DEGREE.min(n - 1 - i) {
                let zj = z[i + d];
                axpy(&mut z[i], band[i][d], &zj);
            }
            z[i].iter_mut().for_each(|x| *x /= band[i][0]);
        }
        spline.coeffs = z;
        Ok(spline)
    }
}

/// A recorded track fitted: the splines and how far the samples are from them.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    origin: Vector3<f64>,
    position: Spline<3>,
    /// Roll, pitch, yaw (unwrapped), when the CSV gives them.
    attitude: Option<Spline<3>>,
    /// The samples' time span, s: the flight starts at 0 and lasts `duration`.
    pub duration: f64,
    /// The fit residual: RMS and largest distance of the samples from the fitted path, m.
    pub rms: f64,
    pub max: f64,
    /// The same split at each sample into its horizontal part and its part along the
    /// ellipsoid's normal: what the truth FMU reports.
    pub residual: Residual,
    pub samples: usize,
}

/// A fit's residual, the samples minus the fitted path at their times, m.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Residual {
    pub rms_horizontal: f64,
    pub max_horizontal: f64,
    pub rms_vertical: f64,
    pub max_vertical: f64,
}

/// Where a fitted track is at a time (from its start).
pub struct TrackPoint {
    pub llh: (f64, f64, f64),
    pub v_n: Vector3<f64>,
    /// NED acceleration (the derivative of `v_n`'s components).
    pub a_n: Vector3<f64>,
    pub euler: Option<[f64; 3]>,
}

impl Track {
    pub fn fit(samples: &[TrackSample]) -> Result<Track, String> {
        if samples.len() < 2 * DEGREE {
            return Err(format!(
                "a track needs at least {} samples, got {}",
                2 * DEGREE,
                samples.len()
            ));
        }
        let llh = |s: &TrackSample| Llh {
            lat: s.lat,
            lon: s.lon,
            h: s.alt,
        };
        let origin = llh_to_ecef(llh(&samples[0]));
        let t0 = samples[0].t;
        let points: Vec<(f64, [f64; 3])> = samples
            .iter()
            .map(|s| {
                let r = llh_to_ecef(llh(s)) - origin;
                (s.t - t0, [r.x, r.y, r.z])
            })
            .collect();
        let position = Spline::fit(&points, KNOT_SPACING)?;
        let attitude = match samples.iter().all(|s| s.euler.is_some()) {
            false if samples.iter().any(|s| s.euler.is_some()) => {
                return Err(
                    "roll_deg, pitch_deg, yaw_deg must be given on every row or none".into(),
                );
            }
            false => None,
            true => {
                // Roll and yaw unwrapped from sample to sample.
                let mut prev = samples[0].euler.expect("all given");
                let pts: Vec<(f64, [f64; 3])> = samples
                    .iter()
                    .map(|s| {
                        let mut e = s.euler.expect("all given");
                        for k in [0, 2] {
                            e[k] = prev[k] + schuler_nav::ecef::wrap_pi(e[k] - prev[k]);
                        }
                        prev = e;
                        (s.t - t0, e)
                    })
                    .collect();
                Some(Spline::fit(&pts, KNOT_SPACING)?)
            }
        };
        let (mut sum, mut max) = (0.0f64, 0.0f64);
        let (mut sum_h, mut sum_v) = (0.0f64, 0.0f64);
        let mut residual = Residual::default();
        for (&(t, y), s) in points.iter().zip(samples) {
            let [p, ..] = position.eval(t);
            let r = Vector3::from(y) - Vector3::from(p);
            let d = r.norm();
            sum += d * d;
            max = max.max(d);
            // Up: the ellipsoid's normal at the sample.
            let up = Vector3::new(
                s.lat.cos() * s.lon.cos(),
                s.lat.cos() * s.lon.sin(),
                s.lat.sin(),
            );
            let v = r.dot(&up);
            let h = (r - v * up).norm();
            sum_h += h * h;
            sum_v += v * v;
            residual.max_horizontal = residual.max_horizontal.max(h);
            residual.max_vertical = residual.max_vertical.max(v.abs());
        }
        let n = points.len() as f64;
        residual.rms_horizontal = (sum_h / n).sqrt();
        residual.rms_vertical = (sum_v / n).sqrt();
        Ok(Track {
            origin,
            position,
            attitude,
            duration: points[points.len() - 1].0,
            rms: (sum / n).sqrt(),
            max,
            residual,
            samples: points.len(),
        })
    }

    /// The fitted flight at `t` s from its start.
    pub fn at(&self, t: f64) -> TrackPoint {
        let [p, v, a] = self.position.eval(t);
        let r = self.origin + Vector3::from(p);
        let llh = ecef_to_llh(&r);
        let c = c_ne(llh.lat, llh.lon);
        let v_n = c * Vector3::from(v);
        // d/dt (C_ne v_e) = C_ne a_e − ω_en × (C_ne v_e), ω_en the transport rate.
        let w_en = schuler_nav::rates::transport_rate_n(llh.lat, llh.h, &v_n);
        let a_n = c * Vector3::from(a) - w_en.cross(&v_n);
        TrackPoint {
            llh: (llh.lat, llh.lon, llh.h),
            v_n,
            a_n,
            euler: self.attitude.as_ref().map(|s| s.eval(t)[0]),
        }
    }

    /// The knot intervals, as the phases to fly: `(start, duration)`.
    pub fn intervals(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        let dt = self.position.dt;
        (0..self.position.intervals).map(move |k| {
            let start = k as f64 * dt;
            (start, dt.min(self.duration - start))
        })
    }
}

/// Parses a track CSV: the header names the columns (`time,lat_deg,lon_deg,alt`, and
/// optionally `roll_deg,pitch_deg,yaw_deg`, in any order); errors name the line.
pub fn parse_csv(text: &str) -> Result<Vec<TrackSample>, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (_, header) = lines.next().ok_or("the track file is empty")?;
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let col = |name: &str| names.iter().position(|n| *n == name);
    let need = |name: &str| {
        col(name).ok_or_else(|| {
            format!(
                "the track's header \"{header}\" has no column {name} (needed: time, lat_deg, \
                 lon_deg, alt; optional: roll_deg, pitch_deg, yaw_deg)"
            )
        })
    };
    let (ct, cla, clo, ch) = (
        need("time")?,
        need("lat_deg")?,
        need("lon_deg")?,
        need("alt")?,
    );
    let att = [col("roll_deg"), col("pitch_deg"), col("yaw_deg")];
    let att = match att {
        [Some(r), Some(p), Some(y)] => Some([r, p, y]),
        [None, None, None] => None,
        _ => return Err("give all of roll_deg, pitch_deg, yaw_deg, or none".into()),
    };
    let mut out: Vec<TrackSample> = Vec::new();
    for (i, line) in lines {
        let line_no = i + 1;
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let num = |c: usize, what: &str| -> Result<f64, String> {
            let f = fields
                .get(c)
                .ok_or_else(|| format!("line {line_no}: no {what}"))?;
            f.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("line {line_no}: {what} \"{f}\" is not a number"))
        };
        let t = num(ct, "time")?;
        let lat = num(cla, "lat_deg")?;
        let lon = num(clo, "lon_deg")?;
        let alt = num(ch, "alt")?;
        if lat.abs() > 90.0 || lon.abs() > 180.0 {
            return Err(format!(
                "line {line_no}: ({lat}°, {lon}°) is outside latitude [-90°, 90°], longitude \
                 [-180°, 180°]"
            ));
        }
        crate::ranges::check_alt(&format!("line {line_no}: alt"), alt)?;
        if let Some(prev) = out.last()
            && t <= prev.t
        {
            return Err(format!(
                "line {line_no}: time {t} s is not after the previous {} s",
                prev.t
            ));
        }
        let euler = match att {
            Some([r, p, y]) => Some([
                num(r, "roll_deg")?.to_radians(),
                num(p, "pitch_deg")?.to_radians(),
                num(y, "yaw_deg")?.to_radians(),
            ]),
            None => None,
        };
        out.push(TrackSample {
            t,
            lat: lat.to_radians(),
            lon: lon.to_radians(),
            alt,
            euler,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_basis_is_a_partition_of_unity_and_fits_a_quintic_exactly() {
        for u in [0.0, 0.3, 0.999] {
            let b = basis::<6>(u);
            assert!((b.iter().sum::<f64>() - 1.0).abs() < 1e-15);
            assert!(b.iter().all(|x| *x >= 0.0));
        }
        // A quintic lies in the spline space: least squares reproduces it and its derivatives.
        let f = |t: f64| 3.0 + 0.5 * t - 0.02 * t * t + 1e-5 * t.powi(5);
        let df = |t: f64| 0.5 - 0.04 * t + 5e-5 * t.powi(4);
        let d2f = |t: f64| -0.04 + 2e-4 * t.powi(3);
        let pts: Vec<(f64, [f64; 1])> = (0..=60).map(|i| (i as f64, [f(i as f64)])).collect();
        let s = Spline::fit(&pts, 10.0).unwrap();
        for t in [0.0, 7.3, 33.3, 60.0] {
            let [v, d, d2] = s.eval(t);
            assert!(
                (v[0] - f(t)).abs() < 1e-12 * f(t).abs(),
                "{t}: {} {}",
                v[0],
                f(t)
            );
            // Relative to the values (up to 650 and 43 at t = 60): rounding of the solve.
            assert!(
                (d[0] - df(t)).abs() < 1e-12 * df(t).abs().max(1.0),
                "{t}: {} {}",
                d[0],
                df(t)
            );
            assert!(
                (d2[0] - d2f(t)).abs() < 1e-12 * d2f(t).abs().max(1.0),
                "{t}: {}",
                d2[0]
            );
        }
    }

    #[test]
    fn bad_tracks_are_named() {
        let e = parse_csv("time,lat_deg,lon\n0,1,2\n").unwrap_err();
        assert!(e.contains("no column lon_deg"), "{e}");
        let e = parse_csv("time,lat_deg,lon_deg,alt\n0,1,2,100\n0,1,2,100\n").unwrap_err();
        assert!(e.contains("line 3") && e.contains("not after"), "{e}");
        let e = parse_csv("time,lat_deg,lon_deg,alt\n0,91,2,100\n").unwrap_err();
        assert!(e.contains("line 2") && e.contains("latitude"), "{e}");
        let rows: String = (0..40)
            .map(|i| format!("{},1,2,100\n", if i < 20 { i } else { i + 30 }))
            .collect();
        let s = parse_csv(&format!("time,lat_deg,lon_deg,alt\n{rows}")).unwrap();
        let e = Track::fit(&s).unwrap_err();
        assert!(
            e.contains("0 sample(s) between t = 21.0 s and 28.0 s"),
            "{e}"
        );
    }
}
