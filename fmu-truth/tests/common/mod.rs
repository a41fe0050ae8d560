//! Shared helpers for the truth FMU's integration tests: an FMI instance driven through the safe
//! `fmi_export::Instance` API (so the real parameter checks and initialization run), and the
//! earth model typed fresh, independently of `schuler_nav`, for expected values.

#![allow(dead_code)]

use fmi_export::{Failure, Instance, Model};
use nalgebra::{Matrix3, Vector3};
use truth::Truth;

// WGS-84 defining constants (NIMA TR8350.2 table 3.1), typed here so that the expected values
// do not share the crate's constants.
pub const A: f64 = 6_378_137.0;
pub const F: f64 = 1.0 / 298.257_223_563;
pub const E2: f64 = F * (2.0 - F);
pub const OMEGA: f64 = 7.292_115e-5;

/// Seed Table 1: London (rad).
pub const LONDON: (f64, f64) = (0.899016741506, -0.0020610942203);
/// Seed Table 2: (V_N, V_E) of the two missions, m/s; both at 10 000 m for 3600 s.
pub const SEED_MISSIONS: [(&str, f64, f64); 2] = [
    ("london-amsterdam", 26.78, 94.69),
    ("london-glasgow", 134.3, -71.76),
];

/// The outputs, in the order of the variable table.
pub const OUTPUTS: [&str; 27] = [
    "lat", "lon", "alt", "v_north", "v_east", "v_down", "roll", "pitch", "yaw", "f_x", "f_y",
    "f_z", "w_x", "w_y", "w_z", "dtheta_x", "dtheta_y", "dtheta_z", "dvel_x", "dvel_y", "dvel_z",
    "lat_rate", "lon_rate", "w_in_n", "w_in_e", "w_in_d", "gravity",
];

/// Value reference of a variable, by name.
pub fn vr(name: &str) -> u32 {
    let table = <Truth as Model>::VARIABLES;
    table
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}")) as u32
}

/// All outputs at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Out {
    /// The time the FMU was asked for.
    pub t: f64,
    pub all: [f64; 27],
}

impl Out {
    pub fn get(&self, name: &str) -> f64 {
        let i = OUTPUTS
            .iter()
            .position(|n| *n == name)
            .unwrap_or_else(|| panic!("no output {name}"));
        self.all[i]
    }
    fn v3(&self, i: usize) -> Vector3<f64> {
        Vector3::new(self.all[i], self.all[i + 1], self.all[i + 2])
    }
    pub fn lat(&self) -> f64 {
        self.all[0]
    }
    pub fn lon(&self) -> f64 {
        self.all[1]
    }
    pub fn alt(&self) -> f64 {
        self.all[2]
    }
    pub fn v(&self) -> Vector3<f64> {
        self.v3(3)
    }
    pub fn roll(&self) -> f64 {
        self.all[6]
    }
    pub fn pitch(&self) -> f64 {
        self.all[7]
    }
    pub fn yaw(&self) -> f64 {
        self.all[8]
    }
    pub fn f(&self) -> Vector3<f64> {
        self.v3(9)
    }
    pub fn w(&self) -> Vector3<f64> {
        self.v3(12)
    }
    pub fn dtheta(&self) -> Vector3<f64> {
        self.v3(15)
    }
    pub fn dvel(&self) -> Vector3<f64> {
        self.v3(18)
    }
    pub fn lat_rate(&self) -> f64 {
        self.all[21]
    }
    pub fn lon_rate(&self) -> f64 {
        self.all[22]
    }
    pub fn w_in(&self) -> Vector3<f64> {
        self.v3(23)
    }
    pub fn gravity(&self) -> f64 {
        self.all[26]
    }
    /// ECEF position from the lat/lon/alt outputs.
    pub fn ecef(&self) -> Vector3<f64> {
        ecef(self.lat(), self.lon(), self.alt())
    }
    /// Body-to-NED DCM from the roll/pitch/yaw outputs.
    pub fn c_nb(&self) -> Matrix3<f64> {
        c_bn(self.roll(), self.pitch(), self.yaw()).transpose()
    }
}

/// A parameter value to set before initialization.
#[derive(Debug, Clone, Copy)]
pub enum P<'a> {
    S(&'a str, &'a str),
    R(&'a str, f64),
}

pub fn set(inst: &mut Instance<Truth>, p: P) -> Result<(), Failure> {
    match p {
        P::S(n, v) => inst.set_string(&[vr(n)], &[v]),
        P::R(n, v) => inst.set_real(&[vr(n)], &[v]),
    }
}

/// An instance in initialization mode (setup done, nothing set yet).
pub fn instance() -> Instance<Truth> {
    let mut inst = Instance::<Truth>::new("test".into(), None, false, fmi2_export::NAMES);
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst
}

/// An initialized FMU at t = 0 and the time it has reached.
pub struct Sim {
    pub inst: Instance<Truth>,
    pub t: f64,
}

impl Sim {
    pub fn try_new(params: &[P]) -> Result<Sim, Failure> {
        let mut inst = instance();
        for p in params {
            set(&mut inst, *p)?;
        }
        inst.exit_initialization_mode()?;
        Ok(Sim { inst, t: 0.0 })
    }

    pub fn new(params: &[P]) -> Sim {
        Sim::try_new(params).unwrap_or_else(|e| panic!("initialization failed: {}", e.message))
    }

    /// A mission file from TOML text, written to `dir`.
    pub fn with_file(dir: &tempfile::TempDir, toml: &str, extra: &[P]) -> Sim {
        let path = write_mission(dir, "mission.toml", toml);
        let mut params = vec![P::S("mission", &path)];
        params.extend_from_slice(extra);
        Sim::new(&params)
    }

    /// The outputs now.
    pub fn read(&mut self) -> Out {
        let vrs: Vec<u32> = OUTPUTS.iter().map(|n| vr(n)).collect();
        let mut all = [0.0; 27];
        self.inst.get_real(&vrs, &mut all).unwrap();
        Out { t: self.t, all }
    }

    /// One step to `t` (> current time), then the outputs.
    pub fn try_step_to(&mut self, t: f64) -> Result<Out, Failure> {
        assert!(t > self.t, "steps go forward: {} -> {t}", self.t);
        let h = t - self.t;
        self.inst.do_step(self.t, h)?;
        self.t += h;
        Ok(self.read())
    }

    pub fn step_to(&mut self, t: f64) -> Out {
        self.try_step_to(t)
            .unwrap_or_else(|e| panic!("step to {t} failed: {}", e.message))
    }

    /// Outputs at each of `times` (increasing; the current time is read without a step).
    pub fn sample(&mut self, times: &[f64]) -> Vec<Out> {
        times
            .iter()
            .map(|&t| {
                if t == self.t {
                    self.read()
                } else {
                    self.step_to(t)
                }
            })
            .collect()
    }
}

pub fn write_mission(dir: &tempfile::TempDir, name: &str, toml: &str) -> String {
    let path = dir.path().join(name);
    std::fs::write(&path, toml).unwrap();
    path.to_str().unwrap().to_owned()
}

/// Meridian and transverse radii of curvature, (R_N, R_E) (Groves eqs. 2.105–2.106).
pub fn radii(lat: f64) -> (f64, f64) {
    let w2 = 1.0 - E2 * lat.sin().powi(2);
    (A * (1.0 - E2) / w2.powf(1.5), A / w2.sqrt())
}

/// Geodetic to ECEF (Groves eq. 2.112).
pub fn ecef(lat: f64, lon: f64, h: f64) -> Vector3<f64> {
    let (_, re) = radii(lat);
    Vector3::new(
        (re + h) * lat.cos() * lon.cos(),
        (re + h) * lat.cos() * lon.sin(),
        (re * (1.0 - E2) + h) * lat.sin(),
    )
}

/// Earth rate in NED: Ω [cos L, 0, −sin L].
pub fn w_ie_n(lat: f64) -> Vector3<f64> {
    Vector3::new(OMEGA * lat.cos(), 0.0, -OMEGA * lat.sin())
}

/// Transport rate in NED: [v_E/(R_E+h), −v_N/(R_N+h), −v_E tan L/(R_E+h)].
pub fn w_en_n(lat: f64, h: f64, v: &Vector3<f64>) -> Vector3<f64> {
    let (rn, re) = radii(lat);
    Vector3::new(v.y / (re + h), -v.x / (rn + h), -v.y * lat.tan() / (re + h))
}

/// NED-to-body DCM of the 3-2-1 Euler angles, C_bn = R_x(φ) R_y(θ) R_z(ψ).
pub fn c_bn(roll: f64, pitch: f64, yaw: f64) -> Matrix3<f64> {
    let (sf, cf) = roll.sin_cos();
    let (st, ct) = pitch.sin_cos();
    let (sp, cp) = yaw.sin_cos();
    Matrix3::new(
        ct * cp,
        ct * sp,
        -st,
        sf * st * cp - cf * sp,
        sf * st * sp + cf * cp,
        sf * ct,
        cf * st * cp + sf * sp,
        cf * st * sp - sf * cp,
        cf * ct,
    )
}

/// The IMU signals a body at `out`'s position, velocity and attitude measures when its NED
/// velocity changes at `v_dot` and its attitude is fixed w.r.t. NED rotated by `w_nb_b`:
/// ω_ib^b = C_bn (ω_ie^n + ω_en^n) + ω_nb^b,
/// f^b = C_bn (v̇ + (2 ω_ie^n + ω_en^n) × v − g^n)  (Groves eq. 5.54 solved for f).
/// `g_n` is the gravity vector the caller takes for the model.
pub fn expected_imu(
    out: &Out,
    v_dot: &Vector3<f64>,
    w_nb_b: &Vector3<f64>,
    g_n: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let c = c_bn(out.roll(), out.pitch(), out.yaw());
    let v = out.v();
    let wie = w_ie_n(out.lat());
    let wen = w_en_n(out.lat(), out.alt(), &v);
    let w = c * (wie + wen) + w_nb_b;
    let f = c * (v_dot + (2.0 * wie + wen).cross(&v) - g_n);
    (w, f)
}

/// Horizontal distance (m) between two latitude/longitude pairs close together, at height h.
pub fn horizontal_m(lat1: f64, lon1: f64, lat2: f64, lon2: f64, h: f64) -> f64 {
    let (rn, re) = radii(lat1);
    let dlon = (lon2 - lon1 + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI)
        - std::f64::consts::PI;
    ((lat2 - lat1) * (rn + h)).hypot(dlon * (re + h) * lat1.cos())
}

/// 5-point Gauss–Legendre rule on [−1, 1] (exact for degree 9): nodes and weights.
pub fn gauss5() -> ([f64; 5], [f64; 5]) {
    let a = (5.0f64 - 2.0 * (10.0f64 / 7.0).sqrt()).sqrt() / 3.0;
    let b = (5.0f64 + 2.0 * (10.0f64 / 7.0).sqrt()).sqrt() / 3.0;
    let wa = (322.0 + 13.0 * 70.0f64.sqrt()) / 900.0;
    let wb = (322.0 - 13.0 * 70.0f64.sqrt()) / 900.0;
    ([-b, -a, 0.0, a, b], [wb, wa, 128.0 / 225.0, wa, wb])
}

pub fn wrap_pi(x: f64) -> f64 {
    let two_pi = 2.0 * std::f64::consts::PI;
    let y = (x + std::f64::consts::PI).rem_euclid(two_pi) - std::f64::consts::PI;
    if y == -std::f64::consts::PI {
        std::f64::consts::PI
    } else {
        y
    }
}
