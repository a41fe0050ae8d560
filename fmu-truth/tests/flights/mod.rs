//! Shared helpers of the tests that fly missions into series (`missions.rs`, `waypoints.rs`):
//! the earth model typed fresh for expected values, and flying and sampling a mission.

#![allow(dead_code)]

use nalgebra::{Matrix3, Vector3};
use schuler_nav::attitude::dcm_from_q;
use schuler_nav::gravity::{GravityModel, gravity_n};
use truth::build::build;
use truth::mission::Mission;
use truth::trajectory::{Sample, Trajectory};

// WGS-84, typed here so the expected values do not share the crate's constants.
pub const A: f64 = 6_378_137.0;
pub const E2: f64 = 0.006_694_379_990_141_317;
pub const OMEGA: f64 = 7.292_115e-5;

pub fn mission_file(name: &str) -> Mission {
    let path = format!(
        "{}/../scenarios/missions/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    Mission::from_toml(&std::fs::read_to_string(path).unwrap()).unwrap()
}

pub fn fly(m: &Mission) -> Trajectory {
    build(m, GravityModel::Wgs84).unwrap_or_else(|e| panic!("{e}"))
}

pub fn radii(lat: f64) -> (f64, f64) {
    let w = 1.0 - E2 * lat.sin().powi(2);
    let r_e = A / w.sqrt();
    (r_e * (1.0 - E2) / w, r_e)
}

pub fn ecef(lat: f64, lon: f64, h: f64) -> Vector3<f64> {
    let (_, r_e) = radii(lat);
    Vector3::new(
        (r_e + h) * lat.cos() * lon.cos(),
        (r_e + h) * lat.cos() * lon.sin(),
        (r_e * (1.0 - E2) + h) * lat.sin(),
    )
}

pub fn c_nb_of(s: &Sample) -> Matrix3<f64> {
    let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        s.q[0], s.q[1], s.q[2], s.q[3],
    ));
    dcm_from_q(&q)
}

/// `ω_ie^n + ω_en^n` and `2 ω_ie^n + ω_en^n` at a sample (Groves eqs. 5.41, 5.44).
pub fn frame_rates(s: &Sample) -> (Vector3<f64>, Vector3<f64>) {
    let (r_n, r_e) = radii(s.lat);
    let w_ie = OMEGA * Vector3::new(s.lat.cos(), 0.0, -s.lat.sin());
    let v = s.v_n;
    let w_en = Vector3::new(
        v[1] / (r_e + s.alt),
        -v[0] / (r_n + s.alt),
        -v[1] * s.lat.tan() / (r_e + s.alt),
    );
    (w_ie + w_en, 2.0 * w_ie + w_en)
}

/// The flight's course: the NED velocity's direction.
pub fn course(s: &Sample) -> f64 {
    s.v_n[1].atan2(s.v_n[0])
}

pub fn wrap(x: f64) -> f64 {
    x.sin().atan2(x.cos())
}

/// Samples every `dt` over [t0, t1].
pub fn samples(t: &mut Trajectory, t0: f64, t1: f64, dt: f64) -> Vec<(f64, Sample)> {
    let n = ((t1 - t0) / dt).round() as usize;
    (0..=n)
        .map(|k| {
            let time = t0 + k as f64 * dt;
            (time, t.sample(time))
        })
        .collect()
}

/// The specific force of a sample from its velocity's NED derivative:
/// `f_n = v̇_n − g_n + (2ω_ie + ω_en) × v_n` (Groves eq. 5.54), in the body by `c_nb`.
pub fn expected_f_b(s: &Sample, v_dot_n: Vector3<f64>, c_nb: &Matrix3<f64>) -> Vector3<f64> {
    let v = Vector3::from(s.v_n);
    let (_, coriolis) = frame_rates(s);
    c_nb.transpose() * (v_dot_n - gravity_n(GravityModel::Wgs84, s.lat, s.alt) + coriolis.cross(&v))
}
