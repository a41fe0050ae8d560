//! The GNSS receiver FMU (modelIdentifier `gnss`): from the true position, velocity and
//! attitude of the body it makes the position and velocity fixes of an antenna at a lever arm,
//! with white errors, a first-order Gauss–Markov position error and outages.
//!
//! - Antenna (Groves §2.5.5, lever arm in curvilinear position): `r_a = r_b + C_nb l_b`,
//!   resolved as `L_a = L + (C_nb l_b)_N / (R_N + h)`, `λ_a = λ + (C_nb l_b)_E / ((R_E + h) cos L)`,
//!   `h_a = h − (C_nb l_b)_D`; `v_a = v + C_nb (ω_ib_b × l_b) − ω_ie_n × (C_nb l_b)`.
//! - Errors, NED (m): `e = w + m`, `w ~ N(0, diag(σ_h², σ_h², σ_v²))` white per fix, and
//!   `m_k = φ m_{k−1} + σ_GM √(1 − φ²) u_k`, `φ = e^(−Δt/τ)`, the exact discrete first-order
//!   Gauss–Markov process (Groves §14.2.6); velocity error white, σ_vel per axis.
//! - Fixes fall at `t = k / rate`; a communication step ending between two fix times is an
//!   error at that step (FMI 2.0 gives a co-simulation slave its step only then).
//!
//! Every fix time draws the same numbers whether the fix is valid or in an outage, in a fixed
//! order (Gauss–Markov N E D, white N E D, velocity N E D), from a xoshiro256++ seeded by
//! `seed`, so an outage does not change the errors after it.
//!
//! It knows the truth only through its inputs and must not know the INS or the master.

use fmi_export::{Context, Done, Experiment, Failure, Model, Values, Var, vr_of, vrs_of};
use nalgebra::Vector3;
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use rand_xoshiro::Xoshiro256PlusPlus;
use schuler_nav::attitude::{Euler, c_nb_from_euler};
use schuler_nav::radii::radii;
use schuler_nav::rates::earth_rate_n;
use serde::{Deserialize, Serialize};

const fn nonneg(v: Var) -> Var {
    v.range(0.0, f64::INFINITY)
}

const VARIABLES: &[Var] = &[
    Var::input("lat_true", 0.0)
        .angle()
        .describe("True latitude of the body"),
    Var::input("lon_true", 0.0)
        .angle()
        .describe("True longitude of the body"),
    Var::input("alt_true", 0.0)
        .unit("m")
        .describe("True height of the body"),
    Var::input("v_north_true", 0.0)
        .unit("m/s")
        .describe("True velocity, north"),
    Var::input("v_east_true", 0.0)
        .unit("m/s")
        .describe("True velocity, east"),
    Var::input("v_down_true", 0.0)
        .unit("m/s")
        .describe("True velocity, down"),
    Var::input("roll_true", 0.0)
        .angle()
        .describe("True roll (lever arm)"),
    Var::input("pitch_true", 0.0)
        .angle()
        .describe("True pitch (lever arm)"),
    Var::input("yaw_true", 0.0)
        .angle()
        .describe("True yaw (lever arm)"),
    Var::input("w_x_true", 0.0)
        .unit("rad/s")
        .display_unit("deg/s")
        .describe("True angular rate w_ib_b, body x (lever-arm velocity)"),
    Var::input("w_y_true", 0.0)
        .unit("rad/s")
        .display_unit("deg/s")
        .describe("True angular rate w_ib_b, body y (lever-arm velocity)"),
    Var::input("w_z_true", 0.0)
        .unit("rad/s")
        .display_unit("deg/s")
        .describe("True angular rate w_ib_b, body z (lever-arm velocity)"),
    Var::param("rate", 1.0)
        .unit("1/s")
        .range(1e-3, 1000.0)
        .describe("Fix rate in Hz: fixes at multiples of 1/rate"),
    nonneg(Var::param("sigma_horizontal", 3.0).unit("m"))
        .describe("White position error 1σ on each horizontal axis (north, east)"),
    nonneg(Var::param("sigma_vertical", 3.0).unit("m")).describe("White position error 1σ, down"),
    nonneg(Var::param("sigma_velocity", 0.1).unit("m/s"))
        .describe("White velocity error 1σ on each axis"),
    nonneg(Var::param("gm_sigma", 0.0).unit("m"))
        .describe("Gauss-Markov position error 1σ on each axis"),
    Var::param("gm_tau", 300.0)
        .unit("s")
        .range(1e-3, 1e9)
        .describe("Gauss-Markov correlation time"),
    Var::param("lever_arm_x", 0.0)
        .unit("m")
        .describe("Antenna position in the body frame, x (forward)"),
    Var::param("lever_arm_y", 0.0)
        .unit("m")
        .describe("Antenna position in the body frame, y (right)"),
    Var::param("lever_arm_z", 0.0)
        .unit("m")
        .describe("Antenna position in the body frame, z (down)"),
    nonneg(Var::param("outage_start", 0.0).unit("s")).describe("Start of an outage"),
    nonneg(Var::param("outage_duration", 0.0).unit("s"))
        .describe("Length of that outage (0: none)"),
    Var::param_string("outages", "")
        .describe("More outages: start:duration pairs in s, comma-separated (\"1800:60,2400:30\")"),
    Var::param_int("seed", 1).describe("Seed of the fix errors"),
    Var::output("lat")
        .angle()
        .describe("Fix latitude of the antenna"),
    Var::output("lon")
        .angle()
        .describe("Fix longitude of the antenna"),
    Var::output("alt")
        .unit("m")
        .describe("Fix height of the antenna"),
    Var::output("v_north")
        .unit("m/s")
        .describe("Fix velocity, north"),
    Var::output("v_east")
        .unit("m/s")
        .describe("Fix velocity, east"),
    Var::output("v_down")
        .unit("m/s")
        .describe("Fix velocity, down"),
    Var::output_bool("valid").describe("The last fix time gave a fix (false in an outage)"),
    Var::output_int("fix_count").describe("Number of fixes so far: a new fix increments it"),
];

const LLH_TRUE: [u32; 3] = vrs_of(VARIABLES, ["lat_true", "lon_true", "alt_true"]);
const V_TRUE: [u32; 3] = vrs_of(VARIABLES, ["v_north_true", "v_east_true", "v_down_true"]);
const EULER_TRUE: [u32; 3] = vrs_of(VARIABLES, ["roll_true", "pitch_true", "yaw_true"]);
const W_TRUE: [u32; 3] = vrs_of(VARIABLES, ["w_x_true", "w_y_true", "w_z_true"]);
const RATE: u32 = vr_of(VARIABLES, "rate");
const SIGMA_H: u32 = vr_of(VARIABLES, "sigma_horizontal");
const SIGMA_V: u32 = vr_of(VARIABLES, "sigma_vertical");
const SIGMA_VEL: u32 = vr_of(VARIABLES, "sigma_velocity");
const GM_SIGMA: u32 = vr_of(VARIABLES, "gm_sigma");
const GM_TAU: u32 = vr_of(VARIABLES, "gm_tau");
const LEVER_ARM: [u32; 3] = vrs_of(VARIABLES, ["lever_arm_x", "lever_arm_y", "lever_arm_z"]);
const OUTAGE_START: u32 = vr_of(VARIABLES, "outage_start");
const OUTAGE_DURATION: u32 = vr_of(VARIABLES, "outage_duration");
const OUTAGES: u32 = vr_of(VARIABLES, "outages");
const SEED: u32 = vr_of(VARIABLES, "seed");
const FIX_LLH: [u32; 3] = vrs_of(VARIABLES, ["lat", "lon", "alt"]);
const FIX_V: [u32; 3] = vrs_of(VARIABLES, ["v_north", "v_east", "v_down"]);
const VALID: u32 = vr_of(VARIABLES, "valid");
const FIX_COUNT: u32 = vr_of(VARIABLES, "fix_count");

/// Mixed into the seed, so that a GNSS and an INS given the same seed (as a batch does) draw
/// unrelated streams.
const SEED_SALT: u64 = 0x676e_7373_0000_0000;

/// A fix time k/rate counts as hit when the step ends within this fraction of 1/rate of it:
/// far above the rounding of t = i·h, far below any step.
const HIT_TOLERANCE: f64 = 1e-6;

fn vec3(values: &Values, vrs: [u32; 3]) -> Vector3<f64> {
    Vector3::new(
        values.real(vrs[0]),
        values.real(vrs[1]),
        values.real(vrs[2]),
    )
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Config {
    rate: f64,
    sigma_h: f64,
    sigma_v: f64,
    sigma_vel: f64,
    gm_sigma: f64,
    gm_tau: f64,
    lever_arm_b: Vector3<f64>,
    outages: Vec<(f64, f64)>,
}

impl Config {
    fn from_values(values: &Values) -> Result<Config, String> {
        // Checked as the app checks them ([`schuler_nav::outages`]): no empty item, none
        // overlapping another.
        let outages = schuler_nav::outages::all(
            values.real(OUTAGE_START),
            values.real(OUTAGE_DURATION),
            values.string(OUTAGES),
        )?;
        Ok(Config {
            rate: values.real(RATE),
            sigma_h: values.real(SIGMA_H),
            sigma_v: values.real(SIGMA_V),
            sigma_vel: values.real(SIGMA_VEL),
            gm_sigma: values.real(GM_SIGMA),
            gm_tau: values.real(GM_TAU),
            lever_arm_b: vec3(values, LEVER_ARM),
            outages,
        })
    }

    fn in_outage(&self, t: f64) -> bool {
        self.outages.iter().any(|&(s, d)| t >= s && t < s + d)
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Gnss {
    cfg: Config,
    rng: Xoshiro256PlusPlus,
    /// The Gauss–Markov position error, NED (m), and the time it was last drawn at.
    gm_n: Vector3<f64>,
    gm_time: Option<f64>,
    /// Index k of the last fix time handled (t = k / rate).
    last_k: i64,
    fix_count: i32,
}

/// The antenna's true position and velocity from the body's (Groves §2.5.5 lever arm, see the
/// module docs): returns `(lat, lon, h)` and `v_n`.
pub fn antenna(
    llh: [f64; 3],
    v_n: Vector3<f64>,
    euler: Euler,
    w_ib_b: Vector3<f64>,
    lever_arm_b: Vector3<f64>,
) -> ([f64; 3], Vector3<f64>) {
    if lever_arm_b == Vector3::zeros() {
        return (llh, v_n);
    }
    let c_nb = c_nb_from_euler(euler);
    let l_n = c_nb * lever_arm_b;
    let (r_n, r_e) = radii(llh[0]);
    let pos = [
        llh[0] + l_n.x / (r_n + llh[2]),
        llh[1] + l_n.y / ((r_e + llh[2]) * llh[0].cos()),
        llh[2] - l_n.z,
    ];
    let v = v_n + c_nb * w_ib_b.cross(&lever_arm_b) - earth_rate_n(llh[0]).cross(&l_n);
    (pos, v)
}

impl Gnss {
    /// Draws the errors of one fix time `t`: position NED (m) and velocity NED (m/s).
    fn draw(&mut self, t: f64) -> (Vector3<f64>, Vector3<f64>) {
        let mut n = || -> f64 { StandardNormal.sample(&mut self.rng) };
        let c = &self.cfg;
        let phi = match self.gm_time {
            Some(t0) => (-(t - t0) / c.gm_tau).exp(),
            None => 0.0,
        };
        let q = c.gm_sigma * (1.0 - phi * phi).sqrt();
        let u = Vector3::new(n(), n(), n());
        let w = Vector3::new(c.sigma_h * n(), c.sigma_h * n(), c.sigma_v * n());
        let v = Vector3::new(n(), n(), n()) * c.sigma_vel;
        self.gm_n = phi * self.gm_n + q * u;
        self.gm_time = Some(t);
        (w + self.gm_n, v)
    }

    /// The antenna's true position and velocity from the inputs.
    fn true_antenna(&self, values: &Values) -> ([f64; 3], Vector3<f64>) {
        let e = vec3(values, EULER_TRUE);
        antenna(
            vec3(values, LLH_TRUE).into(),
            vec3(values, V_TRUE),
            Euler::new(e.x, e.y, e.z),
            vec3(values, W_TRUE),
            self.cfg.lever_arm_b,
        )
    }

    /// The fix at time `t` from the true state in `values`, written to the outputs, or, in an
    /// outage, `valid` false and the outputs held.
    fn fix(&mut self, values: &mut Values, t: f64) {
        let (dp_n, dv_n) = self.draw(t);
        if self.cfg.in_outage(t) {
            values.set_boolean(VALID, false);
            return;
        }
        let (pos, v) = self.true_antenna(values);
        let (r_n, r_e) = radii(pos[0]);
        let lat = pos[0] + dp_n.x / (r_n + pos[2]);
        let lon = pos[1] + dp_n.y / ((r_e + pos[2]) * pos[0].cos());
        let out = [lat, lon, pos[2] - dp_n.z];
        for (r, x) in FIX_LLH.into_iter().zip(out) {
            values.set_real(r, x);
        }
        for (r, x) in FIX_V.into_iter().zip((v + dv_n).iter()) {
            values.set_real(r, *x);
        }
        self.fix_count = self.fix_count.wrapping_add(1);
        values.set_boolean(VALID, true);
        values.set_integer(FIX_COUNT, self.fix_count);
    }

    /// The index k of the fix time k/rate that `t` hits, if it hits one.
    fn hit(&self, t: f64) -> Option<i64> {
        let x = t * self.cfg.rate;
        let k = x.round();
        ((x - k).abs() <= HIT_TOLERANCE).then_some(k as i64)
    }
}

impl Model for Gnss {
    const MODEL_NAME: &'static str = "SchulerGnss";
    const MODEL_IDENTIFIER: &'static str = "gnss";
    const DESCRIPTION: &'static str = "GNSS receiver: position and velocity fixes of an antenna with white and Gauss-Markov errors and outages";
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const VARIABLES: &'static [Var] = VARIABLES;
    const DEFAULT_EXPERIMENT: Experiment = Experiment {
        start_time: 0.0,
        stop_time: 3600.0,
        step_size: 0.01,
    };
    /// The fixes are taken in the step, from the inputs held over it: none is computed from an
    /// input without a step.
    const DIRECT_FEEDTHROUGH: bool = false;
    const SOURCES: &'static [&'static str] = &[
        "Groves, Principles of GNSS, Inertial, and Multisensor Integrated Navigation Systems, 2nd ed.: §9.4 (receiver errors), eq. 14.24 (lever arm), §3.2 (first-order Gauss-Markov processes)",
        "WGS-84 (NIMA TR8350.2): the ellipsoid of the fix",
    ];

    fn initialize(ctx: &Context, values: &mut Values) -> Result<Self, Failure> {
        let cfg = Config::from_values(values)?;
        let seed = values.integer(SEED) as u32 as u64;
        let mut gnss = Gnss {
            cfg,
            rng: Xoshiro256PlusPlus::seed_from_u64(seed ^ SEED_SALT),
            gm_n: Vector3::zeros(),
            gm_time: None,
            last_k: i64::MIN,
            fix_count: 0,
        };
        // Until the first fix, the outputs are the antenna's true state with no error.
        let (pos, v) = gnss.true_antenna(values);
        for (r, x) in FIX_LLH.into_iter().zip(pos) {
            values.set_real(r, x);
        }
        for (r, x) in FIX_V.into_iter().zip(v.iter()) {
            values.set_real(r, *x);
        }
        values.set_boolean(VALID, false);
        values.set_integer(FIX_COUNT, 0);
        let t0 = ctx.start_time;
        match gnss.hit(t0) {
            Some(k) => {
                gnss.last_k = k;
                gnss.fix(values, t0);
            }
            None => gnss.last_k = (t0 * gnss.cfg.rate).floor() as i64,
        }
        Ok(gnss)
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<Done, Failure> {
        let t1 = t + h;
        let next = self.last_k + 1;
        let t_next = next as f64 / self.cfg.rate;
        if t_next > t1 + HIT_TOLERANCE / self.cfg.rate {
            return Ok(Done::Ok);
        }
        match self.hit(t1) {
            Some(k) if k == next => {}
            _ => {
                return Err(Failure::error(format!(
                    "parameter \"rate\" = {} Hz: the communication step from {t} s to {t1} s \
                     passes the fix time {t_next} s without ending on it; fixes fall on \
                     multiples of 1/rate = {} s, so the step must divide 1/rate \
                     (or be a multiple of it that lands on each fix time)",
                    self.cfg.rate,
                    1.0 / self.cfg.rate
                )));
            }
        }
        self.last_k = next;
        self.fix(values, t1);
        Ok(Done::Ok)
    }
}

fmi2_export::export_fmu!(Gnss);
fmi3_export::export_fmu3!(Gnss);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_model_description_is_valid() {
        fmi2_export::model_description_xml::<Gnss>().unwrap();
    }

    /// A 10 m forward lever arm, heading east, level: the antenna is 10 m east of the body, at
    /// the same height; yawing at 0.1 rad/s it moves 1 m/s south.
    #[test]
    fn the_lever_arm_moves_the_antenna_as_the_geometry_says() {
        let llh = [0.9, 0.0, 1000.0];
        let e = Euler::new(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        let (pos, v) = antenna(
            llh,
            Vector3::zeros(),
            e,
            Vector3::new(0.0, 0.0, 0.1),
            Vector3::new(10.0, 0.0, 0.0),
        );
        let (r_n, r_e) = radii(0.9);
        assert!((pos[0] - 0.9).abs() * (r_n + 1000.0) < 1e-9);
        assert!((pos[1] * (r_e + 1000.0) * 0.9f64.cos() - 10.0).abs() < 1e-9);
        assert!((pos[2] - 1000.0).abs() < 1e-9);
        // ω × l = 0.1 ẑ × 10 x̂ = 1 ŷ (body right) = south when heading east; earth rate adds
        // ω_ie × (10 m east), 7.3e-4 m/s.
        assert!((v.x + 1.0).abs() < 1e-3, "{v}");
    }
}
