//! Great-circle legs over and near the North Pole, where latitude/longitude coordinates are
//! singular: every output stays a number and the flight stays continuous.

mod common;

use std::f64::consts::{FRAC_PI_2, PI};

use common::*;

const SPEED: f64 = 250.0;
const H: f64 = 10_000.0;

fn polar_mission(to_lon_deg: f64) -> String {
    format!(
        r#"
        [start]
        lat_deg = 80
        lon_deg = 0
        alt = {H}
        [[leg]]
        type = "great_circle"
        to_lat_deg = 80
        to_lon_deg = {to_lon_deg}
        speed = {SPEED}
        "#
    )
}

/// Meridian arc length from the equator, ∫ R_N dL, by 5-point Gauss–Legendre on 64 panels
/// (R_N is analytic and varies by 1 % over the quadrant; panels of ≤ 0.025 rad make the rule's
/// error ~1e-20 relative: exact to rounding, ~1e-9 m).
fn meridian_arc(lat: f64) -> f64 {
    let (x, w) = gauss5();
    let n = 64;
    let hw = 0.5 * lat / n as f64;
    (0..n)
        .map(|i| {
            let mid = (2 * i + 1) as f64 * hw;
            x.iter()
                .zip(&w)
                .map(|(xi, wi)| wi * hw * radii(mid + hw * xi).0)
                .sum::<f64>()
        })
        .sum()
}

/// The latitude whose meridian arc is `m`, by Newton's method (dM/dL = R_N).
fn lat_of_arc(m: f64) -> f64 {
    let mut lat = m / 6_367_449.0;
    for _ in 0..20 {
        let step = (meridian_arc(lat) - m) / radii(lat).0;
        lat -= step;
        if step.abs() < 1e-16 {
            break;
        }
    }
    lat
}

/// Samples every 1 s to `end` (and `end` itself), checking what must hold everywhere; when
/// `exact`, `end` is the end of the mission.
fn fly(to_lon_deg: f64, end: f64, exact: bool) -> Vec<Out> {
    let dir = tempfile::tempdir().unwrap();
    let mut sim = Sim::with_file(&dir, &polar_mission(to_lon_deg), &[]);
    let mut times: Vec<f64> = (0..=end.floor() as usize).map(|k| k as f64).collect();
    if end > end.floor() {
        times.push(end);
    }
    let outs = sim.sample(&times);
    if exact {
        // The end is where the geodesic says: a step past it is refused.
        let err = sim.try_step_to(end + 1e-5).unwrap_err();
        assert!(err.message.contains("the mission ends"), "{}", err.message);
    }

    for o in &outs {
        for (name, x) in OUTPUTS.iter().zip(&o.all) {
            assert!(
                x.is_finite(),
                "to {to_lon_deg}°: {name} = {x} at t = {}",
                o.t
            );
        }
        assert!(o.lat().abs() <= FRAC_PI_2, "t={} lat {}", o.t, o.lat());
        assert!((o.alt() - H).abs() < 1e-6, "t={} alt {}", o.t, o.alt());
        assert!(
            o.roll().abs() < 1e-12 && o.pitch().abs() < 1e-12,
            "t={} level",
            o.t
        );
        // Steady level flight on a geodesic: the body turns at the earth rate plus the
        // transport rate V/R ≈ 4e-5 rad/s, |ω| ≤ 1.2e-4 rad/s; f is gravity's reaction plus
        // Coriolis (2ΩV ≈ 0.04 m/s²) and centripetal (V²/R ≈ 0.01 m/s²) terms.
        assert!(o.w().norm() < 2e-4, "t={} |ω| = {}", o.t, o.w().norm());
        let f = o.f();
        assert!(
            f.x.abs() < 0.06 && f.y.abs() < 0.06 && (f.z + o.gravity()).abs() < 0.06,
            "t={} f = {f}",
            o.t
        );
    }
    // Continuous in ECEF: consecutive points at most speed·Δt apart (the speed at 10 km is
    // (R + h)/R = 1.0016 times the surface speed: 1.01 covers it) and not much less.
    for p in outs.windows(2) {
        let dt = p[1].t - p[0].t;
        let d = (p[1].ecef() - p[0].ecef()).norm();
        assert!(d <= SPEED * dt * 1.01, "jump of {d} m at t = {}", p[1].t);
        assert!(d >= SPEED * dt * 0.99, "stall: {d} m at t = {}", p[1].t);
    }
    outs
}

#[test]
fn a_great_circle_exactly_over_the_pole() {
    // (80°N, 0°) to (80°N, 180°) is the meridian through the pole: the geodesic is the
    // meridian arc, computed here by quadrature, independently of Vincenty's formulae.
    let m80 = meridian_arc(80f64.to_radians());
    let quarter = meridian_arc(FRAC_PI_2);
    let s12 = 2.0 * (quarter - m80);
    let end = s12 / SPEED;
    let outs = fly(180.0, end, true);
    let mut worst = 0.0f64;
    for o in &outs {
        let s = SPEED * o.t;
        let (lat, lon) = if s <= 0.5 * s12 {
            (lat_of_arc(m80 + s), 0.0)
        } else {
            (lat_of_arc(quarter - (s - 0.5 * s12)), PI)
        };
        // Vincenty's solution is good to 0.1 mm: 1 mm.
        let d = (o.ecef() - ecef(lat, lon, H)).norm();
        assert!(d < 1e-3, "t={}: {d} m from the meridian", o.t);
        worst = worst.max(d);
    }
    let last = outs.last().unwrap();
    assert!((last.lat() - 80f64.to_radians()).abs() * 6.4e6 < 1e-3);
    assert!(
        wrap_pi(last.lon() - PI).abs() * 1.1e6 < 1e-3,
        "lon {}",
        last.lon()
    );
    let top = outs.iter().map(|o| o.lat()).fold(f64::MIN, f64::max);
    println!(
        "over the pole: {end:.3} s, {} samples, max {worst:e} m from the meridian arc, \
         closest {:e} rad to the pole",
        outs.len(),
        FRAC_PI_2 - top
    );
}

/// On a polar map the two ends lie 10° from the pole, 178.854° apart in longitude: the chord
/// passes 10° · cos(89.427°) = 0.1° from the pole.
const NEAR_POLE_LON: f64 = 178.854;

// The near-pole bug (fmu-truth/src/trajectory.rs, `Builder::converged` / `Builder::segment`):
// near a pole the geodesic leg's NED velocity v_n (from Vincenty's azimuth) and hence
// v_e = C_en(lat, lon) v_n carry rounding noise ~ε/colatitude, up to 2e-13 of |v| at 0.1° from
// the pole. No segment length brings the tail of their fits below CONVERGED = 1e-14, so every
// segment within ~0.6° of the pole is bisected down to MIN_SEGMENT (1.8 ms): 121 210 segments
// (527 MB resident, ~90–115 s to initialize in a debug build), and the rates come from
// derivatives of 1.8 ms fits of noisy data (f off by up to 2.6e-7 m/s² against a finite
// difference of the ECEF velocity, against ~1e-12 elsewhere).

#[test]
fn a_great_circle_passing_a_tenth_of_a_degree_from_the_pole() {
    // The end from nav's Vincenty inverse, the solution the FMU flies: used only to know where
    // to stop sampling (the exact-pole test checks the geodesic independently, and the Python
    // tests check great circles against geographiclib).
    let lat = 80f64.to_radians();
    let (s12, _, _) =
        schuler_nav::geodesic::inverse(lat, 0.0, lat, NEAR_POLE_LON.to_radians()).unwrap();
    // Shorter than over the pole (2 233 652 m), longer than the chord.
    assert!(s12 > 2.2e6 && s12 < 2_233_651.0, "s12 {s12}");
    let outs = fly(NEAR_POLE_LON, s12 / SPEED, true);
    let top = outs.iter().map(|o| o.lat()).fold(f64::MIN, f64::max);
    let miss = (FRAC_PI_2 - top).to_degrees();
    println!("near the pole: closest sample {miss:.4}° from it");
    assert!(miss > 0.08 && miss < 0.12, "closest approach {miss}°");
}

/// A flight of 8935 s needs ~150 segments of ≤ 60 s; bisecting around the one place where the
/// NED frame is singular adds a few dozen. The exact crossing of the pole takes 1237; 5000 is
/// a generous bound.
#[test]
fn a_great_circle_near_the_pole_needs_few_segments() {
    use schuler_nav::gravity::GravityModel;
    let m = truth::mission::Mission::from_toml(&polar_mission(NEAR_POLE_LON)).unwrap();
    let t = truth::build::build(&m, GravityModel::Wgs84).unwrap();
    assert!(t.segment_count() < 5000, "{} segments", t.segment_count());
}

/// A `cruise` leg (constant north/east velocity) flown at a pole is refused with the reason
/// and the leg type that does cross it (issue 11), not a bare "does not converge".
#[test]
fn a_cruise_leg_into_the_pole_is_refused_naming_the_pole_and_great_circle() {
    use schuler_nav::gravity::GravityModel;
    let m = truth::mission::Mission::from_toml(
        r#"
        [start]
        lat_deg = 89
        lon_deg = 0
        alt = 9000
        v_north = 250
        v_east = 0
        [[leg]]
        type = "cruise"
        duration = 1200
        "#,
    )
    .unwrap();
    let e = truth::build::build(&m, GravityModel::Wgs84).unwrap_err();
    assert!(
        e.starts_with("leg 1: reaches the north pole near t = "),
        "{e}"
    );
    assert!(e.contains("great_circle"), "{e}");
    // 111.7 km to the pole at 250 m/s: about 447 s; the refusal comes within the last 0.5°.
    let t: f64 = e["leg 1: reaches the north pole near t = ".len()..]
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((380.0..=450.0).contains(&t), "{e}");
}
