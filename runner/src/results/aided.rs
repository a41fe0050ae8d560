//! The scores of a GNSS-aided flight for `summary.json`: over the output times t ≥
//! [`SCORE_FROM`] outside the outages, the horizontal RMS error, the position ANEES (the mean
//! over those times of `eᵀ P⁻¹ e`, P the filter's 3×3 position covariance; 3 for a consistent
//! filter) and the mean NIS of the updates at those times (3 for position aiding, 6 with
//! velocity), with their two-sided 95 % χ² bands; and the error and σ at the end of each
//! outage. The bands are those of a mean of independent samples: right for the NIS of a
//! consistent filter (its innovations are white), indicative only for one run's ANEES, whose
//! rows are correlated (the batch's ANEES over runs, in `stats.csv`, is the proper test).

use serde_json::{Value as Json, json};

use crate::results::num;

/// Scores start once the filter has converged (s).
pub const SCORE_FROM: f64 = 300.0;

/// The p = 0.025 and 0.975 quantiles of χ²(k), Wilson–Hilferty (against tables: 0.5 % low
/// and 0.05 % high at k = 12, below 1e-4 at k = 100).
pub fn chi2_band(k: f64) -> (f64, f64) {
    const Z: f64 = 1.959_963_984_540_054;
    let a = 2.0 / (9.0 * k);
    let q = |z: f64| k * (1.0 - a + z * a.sqrt()).powi(3);
    (q(-Z), q(Z))
}

/// eᵀ P⁻¹ e of a position error (N, E, D) and covariance (NN, EE, DD, NE, ND, ED).
pub fn position_nees(e: [f64; 3], c: [f64; 6]) -> f64 {
    let [a, b, d, x, y, z] = c;
    // The inverse by cofactors of the symmetric [[a x y] [x b z] [y z d]].
    let det = a * (b * d - z * z) - x * (x * d - z * y) + y * (x * z - b * y);
    let inv = [
        b * d - z * z,
        a * d - y * y,
        a * b - x * x,
        y * z - x * d,
        x * z - b * y,
        x * y - a * z,
    ];
    let [n, ea, dn] = e;
    (inv[0] * n * n
        + inv[1] * ea * ea
        + inv[2] * dn * dn
        + 2.0 * (inv[3] * n * ea + inv[4] * n * dn + inv[5] * ea * dn))
        / det
}

/// The running scores of one flight.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AidedScore {
    pub outages: Vec<(f64, f64)>,
    /// Degrees of freedom of one update (3 or 6).
    pub nis_dof: f64,
    sum_h2: f64,
    sum_nees: f64,
    sum_nis: f64,
    n: usize,
    /// Per outage: its end (s), the error N/E/D (m) and the filter's σ N/E/D (m) there.
    pub at_outage_end: Vec<(f64, [f64; 3], [f64; 3])>,
    /// The last row: its time, error and σ, for an outage still open at the end.
    last: Option<(f64, [f64; 3], [f64; 3])>,
}

impl AidedScore {
    pub fn new(outages: Vec<(f64, f64)>, nis_dof: f64) -> AidedScore {
        AidedScore {
            outages,
            nis_dof,
            ..AidedScore::default()
        }
    }

    fn in_outage(&self, t: f64) -> bool {
        self.outages.iter().any(|&(s, d)| t >= s && t < s + d)
    }

    /// One output row: time, error N/E/D, position covariance, the last NIS.
    pub fn add(&mut self, t: f64, e: [f64; 3], c: [f64; 6], nis: f64) {
        let sigma = [c[0].sqrt(), c[1].sqrt(), c[2].sqrt()];
        self.last = Some((t, e, sigma));
        for &(s, d) in &self.outages {
            if (t - (s + d)).abs() < 1e-9 {
                self.at_outage_end.push((t, e, sigma));
            }
        }
        if t < SCORE_FROM || self.in_outage(t) {
            return;
        }
        self.sum_h2 += e[0] * e[0] + e[1] * e[1];
        self.sum_nees += position_nees(e, c);
        self.sum_nis += nis;
        self.n += 1;
    }

    /// The outage still open at the last row, if one is: (start, planned end), s.
    pub fn open_at_end(&self) -> Option<(f64, f64)> {
        let (t, ..) = self.last?;
        self.outages
            .iter()
            .find(|&&(s, d)| s <= t && t < s + d - 1e-9)
            .map(|&(s, d)| (s, s + d))
    }

    pub fn to_json(&self) -> Json {
        let n = self.n as f64;
        let band = |dof: f64| {
            let (lo, hi) = chi2_band(dof * n);
            json!([num(lo / n), num(hi / n)])
        };
        json!({
            "scored_from_s": SCORE_FROM,
            "scored_rows": self.n,
            "horizontal_rms_m": num((self.sum_h2 / n).sqrt()),
            "position_anees": num(self.sum_nees / n),
            "position_anees_band_95": band(3.0),
            "mean_nis": num(self.sum_nis / n),
            "mean_nis_band_95": band(self.nis_dof),
            "outages": self.outages_json(),
        })
    }

    /// Per outage that ended, its end and the error and σ there; then, for one still open at
    /// the end of the flight, the same at the last row with `open_at_end` and when it would
    /// have ended.
    fn outages_json(&self) -> Vec<Json> {
        let entry = |t: &f64, e: &[f64; 3], s: &[f64; 3]| {
            json!({
                "end_s": t,
                "error_m": {"north": num(e[0]), "east": num(e[1]), "down": num(e[2])},
                "sigma_m": {"north": num(s[0]), "east": num(s[1]), "down": num(s[2])},
            })
        };
        let mut v: Vec<Json> = self
            .at_outage_end
            .iter()
            .map(|(t, e, s)| entry(t, e, s))
            .collect();
        if let (Some((start, planned)), Some((t, e, s))) = (self.open_at_end(), &self.last) {
            let mut open = entry(t, e, s);
            let o = open.as_object_mut().expect("an object");
            o.insert("open_at_end".into(), json!(true));
            o.insert("start_s".into(), json!(start));
            o.insert("planned_end_s".into(), json!(planned));
            v.push(open);
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nees_of_a_diagonal_covariance_is_the_sum_of_squared_ratios() {
        let c = [4.0, 9.0, 1.0, 0.0, 0.0, 0.0];
        assert!((position_nees([2.0, 3.0, 1.0], c) - 3.0).abs() < 1e-12);
        // Correlated: [[2 1 0] [1 2 0] [0 0 1]], e = (1, 1, 0): eᵀP⁻¹e = 2/3.
        let c = [2.0, 2.0, 1.0, 1.0, 0.0, 0.0];
        assert!((position_nees([1.0, 1.0, 0.0], c) - 2.0 / 3.0).abs() < 1e-12);
    }

    /// An outage past the last row is reported at that row as still open; one that ended on a
    /// row is reported there, as before.
    #[test]
    fn an_outage_open_at_the_end_is_reported_as_such() {
        let mut a = AidedScore::new(vec![(10.0, 5.0), (100.0, 1000.0)], 3.0);
        let c = [4.0, 9.0, 1.0, 0.0, 0.0, 0.0];
        for t in [0.0, 15.0, 600.0] {
            a.add(t, [t, 0.0, 0.0], c, 3.0);
        }
        assert_eq!(a.open_at_end(), Some((100.0, 1100.0)));
        let j = a.to_json();
        let o = j["outages"].as_array().unwrap();
        assert_eq!(o.len(), 2);
        assert_eq!(
            (o[0]["end_s"].as_f64(), o[0].get("open_at_end")),
            (Some(15.0), None)
        );
        assert_eq!(o[1]["open_at_end"], true);
        assert_eq!(o[1]["end_s"], 600.0);
        assert_eq!(o[1]["planned_end_s"], 1100.0);
        assert_eq!(o[1]["sigma_m"]["east"], 3.0);
    }

    /// χ²(100): 74.22 and 129.56 (tables).
    #[test]
    fn the_chi2_band_matches_the_tables() {
        let (lo, hi) = chi2_band(100.0);
        assert!(
            (lo - 74.22).abs() < 0.05 && (hi - 129.56).abs() < 0.05,
            "{lo} {hi}"
        );
    }
}
