//! The increment outputs dtheta / dvel are the integrals of the rate outputs w / f: checked by
//! composite Gauss–Legendre quadrature of the sampled w and f over intervals that cross
//! segment and phase boundaries.

mod common;

use common::*;
use nalgebra::Vector3;
use schuler_nav::gravity::GravityModel;
use truth::build;
use truth::mission::Mission;

/// A manoeuvring flight whose phase boundaries all fall on whole seconds: cruise 0–30 s, a
/// 25° banked turn 30–70 s (roll in/out 30–35, 65–70), a climb 70–100 s (transitions 70–75,
/// 95–100), an acceleration 200 → 220 m/s at 1 m/s² 100–120 s, cruise 120–140 s.
pub const MANOEUVRES: &str = r#"
[start]
lat_deg = 51.5
lon_deg = -0.12
alt = 10000
v_north = 200.0

[[leg]]
type = "cruise"
duration = 30

[[leg]]
type = "turn"
bank_deg = 25
duration = 40
roll_time = 5

[[leg]]
type = "climb"
rate = 10
duration = 30
transition_time = 5

[[leg]]
type = "speed"
to_speed = 220
acceleration = 1

[[leg]]
type = "cruise"
duration = 20
"#;

/// Start times of the FMU's Chebyshev segments, and the end. The rates are polynomials on each
/// segment, continuous across segments only to the series' convergence (measured jumps: up to
/// 7e-11 m/s² in f and 5e-14 rad/s in w in a roll-in, where the segments are 1.25 s long), and
/// f steps by design at the ends of a speed leg. A quadrature panel straddling a boundary
/// would see such a jump as an O(jump × panel) error, so the panels are cut at the boundaries.
/// They come from the public trajectory of the same mission (built as the FMU builds it).
fn boundaries(mission: &Mission) -> Vec<f64> {
    let trajectory = build::build(mission, GravityModel::Wgs84).unwrap();
    let json = serde_json::to_value(&trajectory).unwrap();
    let segments = json["segments"].as_array().expect("segments");
    assert_eq!(segments.len(), trajectory.segment_count());
    let mut t: Vec<f64> = segments.iter().map(|s| s["t0"].as_f64().unwrap()).collect();
    t.push(trajectory.end_time());
    t
}

/// Σ with Neumaier's compensation, so that the test's own sum does not round at 1e-13.
#[derive(Default)]
struct Sum3 {
    s: Vector3<f64>,
    c: Vector3<f64>,
}

impl Sum3 {
    fn add(&mut self, x: Vector3<f64>) {
        for k in 0..3 {
            let t = self.s[k] + x[k];
            self.c[k] += if self.s[k].abs() >= x[k].abs() {
                (self.s[k] - t) + x[k]
            } else {
                (x[k] - t) + self.s[k]
            };
            self.s[k] = t;
        }
    }
    fn total(&self) -> Vector3<f64> {
        self.s + self.c
    }
}

/// (dtheta(b) − dtheta(a) − ∫w, dvel(b) − dvel(a) − ∫f, |dvel(a)| + |dvel(b)|) over [a, b],
/// the integrals by 5-point Gauss–Legendre on panels of at most 0.1 s, cut at `cuts`.
fn increment_errors(
    mut sim: Sim,
    a: f64,
    b: f64,
    cuts: &[f64],
) -> (Vector3<f64>, Vector3<f64>, f64) {
    let start = if a == 0.0 { sim.read() } else { sim.step_to(a) };
    let mut edges = vec![a];
    edges.extend(
        cuts.iter()
            .copied()
            .filter(|&t| t > a + 1e-9 && t < b - 1e-9),
    );
    edges.push(b);
    let (x, wq) = gauss5();
    let (mut iw, mut if_) = (Sum3::default(), Sum3::default());
    for e in edges.windows(2) {
        let panels = ((e[1] - e[0]) / 0.1).ceil() as usize;
        let width = (e[1] - e[0]) / panels as f64;
        for p in 0..panels {
            let half = 0.5 * width;
            let mid = e[0] + width * p as f64 + half;
            for (xi, wi) in x.iter().zip(&wq) {
                let out = sim.step_to(mid + half * xi);
                iw.add(out.w() * (wi * half));
                if_.add(out.f() * (wi * half));
            }
        }
    }
    let end = sim.step_to(b);
    (
        end.dtheta() - start.dtheta() - iw.total(),
        end.dvel() - start.dvel() - if_.total(),
        start.dvel().amax() + end.dvel().amax(),
    )
}
/// Tolerances. Between cuts the rates are polynomials of degree ≤ 17 that vary on time
/// scales ≥ 1.6 s (the 5 s roll-in's cosine blend), and the 5-point rule on panels of ≤ 0.1 s
/// is exact for degree 9: its truncation error is far below rounding. What is left is
/// rounding, the test's sum being compensated:
/// - dtheta: |dtheta| ≤ 0.5 rad here (roll), ulp 5.6e-17; each output and the FMU's
///   per-segment sums of integral coefficients carry a few ulp: 6.3e-16 measured. 5e-15 rad.
/// - dvel: the outputs carry a few ulp of their size, 300–1400 m/s in the first minutes
///   (ulp 5.7e-14 – 2.3e-13), 35 000 m/s after an hour (7.3e-12). Hence 1e-12 m/s — the
///   brief's absolute tolerance — plus 4 ulp of |dvel(a)| + |dvel(b)| for the late intervals.
fn check(
    what: &str,
    a: f64,
    b: f64,
    (dth, dv, size): (Vector3<f64>, Vector3<f64>, f64),
) -> (f64, f64) {
    let tol_v = 1e-12 + 4.0 * f64::EPSILON * size;
    println!(
        "{what} [{a}, {b}]: |Δdtheta − ∫w| = {:e} rad, |Δdvel − ∫f| = {:e} m/s (tol {tol_v:e})",
        dth.amax(),
        dv.amax()
    );
    assert!(dth.amax() < 5e-15, "{what} [{a}, {b}]: dtheta off by {dth}");
    assert!(dv.amax() < tol_v, "{what} [{a}, {b}]: dvel off by {dv}");
    (dth.amax(), dv.amax())
}

#[test]
fn increments_are_the_integrals_of_the_rates_on_a_seed_mission() {
    // Segments of 60 s: [55, 125] crosses two boundaries, [1799.5, 1860.5] one.
    for (a, b) in [
        (0.0, 10.0),
        (55.0, 125.0),
        (1799.5, 1860.5),
        (3540.0, 3600.0),
    ] {
        let sim = Sim::new(&[P::S("mission", "london-glasgow")]);
        let cuts = boundaries(&Mission::built_in("london-glasgow").unwrap());
        check("london-glasgow", a, b, increment_errors(sim, a, b, &cuts));
    }
}

#[test]
fn increments_are_the_integrals_of_the_rates_through_manoeuvres() {
    let dir = tempfile::tempdir().unwrap();
    // Every interval crosses phase boundaries: roll-in and roll-out, climb transitions, the
    // start and end of the acceleration (where f steps by 1 m/s², at a panel edge).
    let cuts = boundaries(&Mission::from_toml(MANOEUVRES).unwrap());
    println!("segments start at {cuts:?}");
    for (a, b) in [(25.0, 75.0), (62.0, 103.5), (99.0, 121.0), (0.0, 140.0)] {
        let sim = Sim::with_file(&dir, MANOEUVRES, &[]);
        check("manoeuvres", a, b, increment_errors(sim, a, b, &cuts));
    }
}
