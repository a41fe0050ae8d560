//! The WGS-84 geometry the construction shares: n-vectors, and the NED velocity and course of
//! a flight along a surface geodesic.
//!
//! It must not know phases, legs or segments.

use nalgebra::Vector3;
use schuler_nav::ecef::wrap_pi;
use schuler_nav::geodesic;
use schuler_nav::radii::radii;

/// NED velocity at height `h` above a point moving along the surface geodesic at `speed`:
/// the surface arc element is R_N dL north and R_E cos L dλ east, and the aircraft at height
/// h covers (R + h)/R times as much.
pub(super) fn geodesic_velocity(lat: f64, h: f64, azi: f64, speed: f64) -> Vector3<f64> {
    let (r_n, r_e) = radii(lat);
    Vector3::new(
        speed * azi.cos() * (r_n + h) / r_n,
        speed * azi.sin() * (r_e + h) / r_e,
        0.0,
    )
}

pub(super) fn n_vector(lat: f64, lon: f64) -> Vector3<f64> {
    Vector3::new(lat.cos() * lon.cos(), lat.cos() * lon.sin(), lat.sin())
}

pub(super) fn lat_lon(n: &Vector3<f64>) -> (f64, f64) {
    (n.z.atan2(n.x.hypot(n.y)), n.y.atan2(n.x))
}

/// The NED course at height `h` of a flight leaving (`lat`, `lon`) along the geodesic to
/// `to`, with the geodesic's length and azimuth: `(course, s12, azi1)`. The course differs
/// from the azimuth by the height's unequal scaling of north and east, (R + h)/R.
pub(super) fn geodesic_course(
    lat: f64,
    lon: f64,
    h: f64,
    to: (f64, f64),
) -> Result<(f64, f64, f64), String> {
    let (s12, azi1, _) = geodesic::inverse(lat, lon, to.0, to.1)?;
    let v = geodesic_velocity(lat, h, azi1, 1.0);
    Ok((v.y.atan2(v.x), s12, azi1))
}

/// The rate of the NED course (as [`geodesic_course`] gives it) along the geodesic leaving
/// (`lat`, `lon`) at azimuth `azi` at surface speed `speed` and height `h`: the central
/// difference over ±1 s (its truncation error is χ‴/6 s², below 1e-15 rad/s for any flight
/// away from the poles).
pub(super) fn geodesic_course_rate(lat: f64, lon: f64, azi: f64, speed: f64, h: f64) -> f64 {
    let course = |s: f64| {
        let (l, _, a) = geodesic::direct(lat, lon, azi, s);
        let v = geodesic_velocity(l, h, a, 1.0);
        v.y.atan2(v.x)
    };
    wrap_pi(course(speed) - course(-speed)) / 2.0
}
