//! Curves worth drawing that are geometry, not data: the kσ ellipse of a 2-D covariance.
//! Plain numbers; knows nothing of figures or SVG.

/// The closed curve of the points at Mahalanobis distance `k` of a 2-D Gaussian centred at
/// the origin with covariance `[[c[0], c[2]], [c[2], c[1]]]` (the kσ ellipse: semi-axes
/// k√λ along the eigenvectors), as `n + 1` points, the last the first again.
pub fn ellipse(c: [f64; 3], k: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
    let [a, b, ab] = c;
    let mid = 0.5 * (a + b);
    let r = (0.5 * (a - b)).hypot(ab);
    let (major, minor) = ((mid + r).max(0.0).sqrt(), (mid - r).max(0.0).sqrt());
    let (sin, cos) = (0.5 * (2.0 * ab).atan2(a - b)).sin_cos();
    (0..=n)
        .map(|i| {
            let t = std::f64::consts::TAU * (i % n.max(1)) as f64 / n.max(1) as f64;
            let (u, v) = (k * major * t.cos(), k * minor * t.sin());
            (u * cos - v * sin, u * sin + v * cos)
        })
        .unzip()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The kσ ellipse of [[4, 1.5], [1.5, 2]]: every point at Mahalanobis distance k
    /// (pᵀC⁻¹p = k², from the inverse, not the eigenvectors), the farthest at k√λ₁ and the
    /// nearest at k√λ₂ with λ from the characteristic polynomial (λ² − 6λ + 5.75 = 0:
    /// 3 ± √3.25), to 1e-12; 3600 points sample the radius finely enough for 1e-5.
    #[test]
    fn the_ellipse_radii_are_k_times_the_root_eigenvalues() {
        let c = [4.0, 2.0, 1.5];
        let det = c[0] * c[1] - c[2] * c[2];
        let (l1, l2) = (3.0 + 3.25f64.sqrt(), 3.0 - 3.25f64.sqrt());
        for k in [1.0, 2.0, 3.0] {
            let (x, y) = ellipse(c, k, 3600);
            assert_eq!(x.len(), 3601);
            assert_eq!((x[0], y[0]), (x[3600], y[3600]));
            let mut r = (f64::INFINITY, 0.0f64);
            for (&a, &b) in x.iter().zip(&y) {
                let m = (c[1] * a * a - 2.0 * c[2] * a * b + c[0] * b * b) / det;
                assert!((m - k * k).abs() < 1e-12 * k * k, "{m}");
                let d = a.hypot(b);
                r = (r.0.min(d), r.1.max(d));
            }
            assert!((r.1 - k * l1.sqrt()).abs() < 1e-5, "{r:?}");
            assert!((r.0 - k * l2.sqrt()).abs() < 1e-5, "{r:?}");
        }
        // Uncorrelated: the semi-axes lie on x and y.
        let (x, y) = ellipse([9.0, 1.0, 0.0], 2.0, 4);
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
        assert!(close(x[0], 6.0) && close(y[0], 0.0) && close(x[1], 0.0) && close(y[1], 2.0));
    }
}
