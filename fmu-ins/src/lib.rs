//! The IMU/INS FMU (modelIdentifier `ins`): an IMU of a given grade corrupts the true
//! increments or rates (seed eqs. 9–10, [`imu`]), a strapdown INS on the rotating ellipsoid
//! integrates them ([`schuler_nav::strapdown`]), a baro-inertial loop holds the vertical
//! channel ([`vertical`]), and a linear error model predicts the position error's 1σ
//! ([`covariance`]); or, with `gnss_aiding`, a 15-state error-state Kalman filter corrects it
//! with GNSS fixes ([`ekf`]), the baro loop and the free-inertial prediction then off. The variable table is in [`variables`]; [`config`] reads the parameters
//! once at initialization.
//!
//! It knows the truth only through its inputs, and must not know the master or the app; FMI
//! is the export layer's (`fmi-export`, `fmi2-export`, `fmi3-export`).

pub mod config;
pub mod covariance;
pub mod ekf;
pub mod imu;
pub mod variables;
pub mod vertical;

use fmi_export::{Context, Done, Experiment, Failure, Model, Values, Var};
use nalgebra::{Matrix3, Vector3};
use schuler_nav::Llh;
use schuler_nav::attitude::{Euler, c_nb_from_euler};
use schuler_nav::gravity::{gravity_magnitude, gravity_n};
use schuler_nav::radii::radii;
use schuler_nav::rates::earth_rate_n;
use schuler_nav::strapdown::Strapdown;
use serde::{Deserialize, Serialize};

use config::{AltitudeAiding, Config, ImuInput, vec3};
use covariance::{Covariance, Frame, Noise, Operating, Vect};
use ekf::{Aiding, Filter, Fix};
use imu::{Imu, InitErrors, TriadErrors, TriadSpec};
use variables as vr;
use vertical::{BaroLoop, Gains};

/// Small rotation (NED) of a change of 3-2-1 Euler angles at `e`.
fn euler_to_rotation(e: Euler) -> Matrix3<f64> {
    let (sy, cy) = e.yaw.sin_cos();
    let (sp, cp) = e.pitch.sin_cos();
    Matrix3::new(cy * cp, -sy, 0.0, sy * cp, cy, 0.0, -sp, 0.0, 1.0)
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
enum Input {
    Increments {
        dtheta: Vector3<f64>,
        dvel: Vector3<f64>,
    },
    Rates {
        f: Vector3<f64>,
        w: Vector3<f64>,
    },
}

impl Input {
    fn kind(&self) -> ImuInput {
        match self {
            Input::Increments { .. } => ImuInput::Increments,
            Input::Rates { .. } => ImuInput::Rates,
        }
    }
}

/// The INS aligned to the true initial state with the fixed and drawn errors added.
fn initial_nav(cfg: &Config, drawn: &InitErrors) -> Strapdown {
    let truth = &cfg.initial;
    let dpos = cfg.init_errors.pos + drawn.pos;
    let dvel = cfg.init_errors.vel + drawn.vel;
    let datt = cfg.init_errors.att + drawn.att;
    let (r_n, r_e) = radii(truth.llh.lat);
    let llh = Llh::new(
        truth.llh.lat + dpos.x / (r_n + truth.llh.h),
        truth.llh.lon + dpos.y / ((r_e + truth.llh.h) * truth.llh.lat.cos()),
        truth.llh.h - dpos.z,
    );
    let euler = Euler::new(
        truth.euler.roll + datt.x,
        truth.euler.pitch + datt.y,
        truth.euler.yaw + datt.z,
    );
    let mut nav = Strapdown::new(llh, truth.v_n + dvel, euler, cfg.gravity);
    nav.coning = cfg.coning_correction;
    nav
}

/// The baro-inertial loop, its gains from the gravity and the mean radius at the start.
fn baro_loop(cfg: &Config) -> Option<BaroLoop> {
    let llh = cfg.initial.llh;
    let g = gravity_magnitude(cfg.gravity, llh.lat, llh.h);
    let (r_n, r_e) = radii(llh.lat);
    let r = (r_n * r_e).sqrt() + llh.h;
    (cfg.altitude_aiding == AltitudeAiding::Baro).then(|| BaroLoop {
        gains: Gains::new(cfg.baro.time_constant, g, r),
        a_hat: 0.0,
    })
}

/// The error covariance at the start, from the spreads and the fixed errors of this very
/// setup; `input` gives the IMU signals the sensor errors act on.
fn initial_covariance(cfg: &Config, input: &Input, baro: Option<Gains>) -> Covariance {
    let (spec, truth) = (&cfg.spec, &cfg.initial);
    let c_nb = c_nb_from_euler(truth.euler);
    // The IMU signals at the start: given as rates, or those of the aircraft at rest.
    let (f_b, w_b) = match input {
        Input::Rates { f, w } => (*f, *w),
        Input::Increments { .. } => (
            c_nb.transpose() * -gravity_n(cfg.gravity, truth.llh.lat, truth.llh.h),
            c_nb.transpose() * earth_rate_n(truth.llh.lat),
        ),
    };
    let att = euler_to_rotation(truth.euler);
    let mut sigma = Vect::zeros();
    let mut fixed = Vect::zeros();
    for k in 0..3 {
        sigma[covariance::POS + k] = spec.init_pos[k];
        sigma[covariance::VEL + k] = spec.init_vel[k];
        // The equivalent bias (S + M) f of axis k: its scale factor sees f_k, its two
        // misalignments the other two components.
        let equivalent = |t: &TriadSpec, x: &Vector3<f64>| {
            let across = x.norm_squared() - x[k] * x[k];
            (t.bias.powi(2) + (t.scale * x[k]).powi(2) + t.misalignment.powi(2) * across).sqrt()
        };
        sigma[covariance::BA + k] = equivalent(&spec.accel, &f_b);
        sigma[covariance::BG + k] = equivalent(&spec.gyro, &w_b);
        sigma[covariance::MA + k] = spec.accel.instability;
        sigma[covariance::MG + k] = spec.gyro.instability;
    }
    let att_sigma = att * Matrix3::from_diagonal(&Vector3::from(spec.init_att));
    let fixed_att = -(att * cfg.init_errors.att);
    // The fixed errors as the equivalent biases b + (S + M) x of the signal x they see.
    let equivalent = |e: &TriadErrors, x: &Vector3<f64>| {
        e.bias + (Matrix3::from_diagonal(&e.scale) + e.misalignment) * x
    };
    fixed
        .fixed_rows_mut::<3>(covariance::POS)
        .copy_from(&cfg.init_errors.pos);
    fixed
        .fixed_rows_mut::<3>(covariance::VEL)
        .copy_from(&cfg.init_errors.vel);
    fixed
        .fixed_rows_mut::<3>(covariance::ATT)
        .copy_from(&fixed_att);
    fixed
        .fixed_rows_mut::<3>(covariance::BA)
        .copy_from(&equivalent(&cfg.accel, &f_b));
    fixed
        .fixed_rows_mut::<3>(covariance::BG)
        .copy_from(&equivalent(&cfg.gyro, &w_b));
    let noise = Noise {
        vrw: spec.accel.random_walk,
        arw: spec.gyro.random_walk,
        accel_markov: (spec.accel.instability, spec.accel.tau),
        gyro_markov: (spec.gyro.instability, spec.gyro.tau),
        baro: cfg.baro.noise,
    };
    sigma[covariance::BARO] = 0.0;
    fixed[covariance::BARO] = cfg.baro.bias;
    let mut cov = Covariance::new(&sigma, &fixed, noise, baro);
    cov.add_attitude(&att_sigma);
    cov
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Ins {
    nav: Strapdown,
    imu: Imu,
    /// The previous inputs, to difference counters or average rates.
    input: Input,
    /// The loop, the altimeter's bias and noise (m).
    baro: Option<(BaroLoop, f64, f64)>,
    baro_rng: rand_xoshiro::Xoshiro256PlusPlus,
    /// The covariance, its propagation interval and the time since it last propagated (s).
    covariance: Option<(Covariance, f64, f64)>,
    f_meas: Vector3<f64>,
    w_meas: Vector3<f64>,
    sigma: [f64; 3],
    /// GNSS aiding: the filter, the last fix count seen, the longest propagation (s).
    filter: Option<(Filter, i32, f64)>,
}

/// The filter of `gnss_aiding`, its initial covariance the first 15 states of the
/// free-inertial model's (the Gauss–Markov instability folded into the bias states).
fn gnss_filter(cfg: &Config, input: &Input) -> Filter {
    let cov = initial_covariance(cfg, input, None);
    let mut p0: ekf::Mat = cov
        .matrix()
        .fixed_view::<{ ekf::N }, { ekf::N }>(0, 0)
        .into_owned();
    let (a, g) = (&cfg.spec.accel, &cfg.spec.gyro);
    let walk = |s: f64, tau: f64| if tau > 0.0 { 2.0 * s * s / tau } else { 0.0 };
    for k in 0..3 {
        p0[(covariance::BA + k, covariance::BA + k)] += a.instability.powi(2);
        p0[(covariance::BG + k, covariance::BG + k)] += g.instability.powi(2);
    }
    let model = ekf::Model {
        vrw: a.random_walk,
        arw: g.random_walk,
        accel_bias_walk: walk(a.instability, a.tau),
        gyro_bias_walk: walk(g.instability, g.tau),
        sigma_horizontal: cfg.gnss_sigma[0],
        sigma_vertical: cfg.gnss_sigma[1],
        sigma_velocity: cfg.gnss_sigma[2],
        lever_arm_b: cfg.gnss_lever_arm,
    };
    Filter::new(p0, model, cfg.aiding)
}

impl Ins {
    fn read_input(values: &Values, kind: ImuInput) -> Input {
        match kind {
            ImuInput::Rates => Input::Rates {
                f: vec3(values, vr::F_IN),
                w: vec3(values, vr::W_IN),
            },
            ImuInput::Increments => Input::Increments {
                dtheta: vec3(values, vr::DTHETA),
                dvel: vec3(values, vr::DVEL),
            },
        }
    }

    fn operating(&self) -> Operating {
        let llh = self.nav.llh();
        let c_nb = self.nav.pos.c_nw() * self.nav.q_wb.to_rotation_matrix().into_inner();
        Operating {
            lat: llh.lat,
            h: llh.h,
            v_n: self.nav.v_n(),
            f_n: c_nb * self.f_meas,
            c_nb,
            g: gravity_magnitude(self.nav.gravity, llh.lat, llh.h),
        }
    }

    /// The operating point in the strapdown's free-azimuth frame `w`, which the free-inertial
    /// prediction is resolved in (pole-safe: `covariance` module docs), and `C_nw`.
    fn operating_w(&self) -> (Frame, Matrix3<f64>) {
        let pos = &self.nav.pos;
        let transport = pos.transport();
        let c_wb = self.nav.q_wb.to_rotation_matrix().into_inner();
        let c_nw = pos.c_nw();
        let llh = pos.to_llh();
        let g = gravity_magnitude(self.nav.gravity, llh.lat, llh.h);
        let gravity_n = covariance::gravity_gradient_n(llh.lat, llh.h, g);
        let frame = Frame {
            w_ie: pos.earth_rate_w(),
            w_et: transport.rate(&self.nav.v_w),
            f: c_wb * self.f_meas,
            c_tb: c_wb,
            gravity: c_nw.transpose() * gravity_n * c_nw,
        };
        (frame, c_nw)
    }

    fn write(&self, values: &mut Values) {
        let llh = self.nav.llh();
        let v = self.nav.v_n();
        let e = self.nav.euler();
        let triads = [
            (vr::V_NED, [v.x, v.y, v.z]),
            (vr::EULER, [e.roll, e.pitch, e.yaw]),
            (vr::F_MEAS, self.f_meas.into()),
            (vr::W_MEAS, self.w_meas.into()),
            (vr::SIGMA, self.sigma),
            (
                vr::ACCEL_BIAS_TRUE,
                (self.imu.accel.bias + self.imu.accel.markov).into(),
            ),
            (
                vr::GYRO_BIAS_TRUE,
                (self.imu.gyro.bias + self.imu.gyro.markov).into(),
            ),
        ];
        values.set_real(vr::LAT, llh.lat);
        values.set_real(vr::LON, llh.lon);
        values.set_real(vr::ALT, llh.h);
        for (vrs, x) in triads {
            for (r, x) in vrs.into_iter().zip(x) {
                values.set_real(r, x);
            }
        }
        // The free-inertial prediction's velocity and attitude σ and position correlations,
        // as the filter gives them when aided (one covariance or the other exists, not both).
        if let Some((cov, _, _)) = &self.covariance {
            for (vrs, x) in [
                (vr::SIGMA_V, cov.sigma(covariance::VEL)),
                (vr::SIGMA_ATT, cov.sigma(covariance::ATT)),
            ] {
                for (r, x) in vrs.into_iter().zip(x) {
                    values.set_real(r, x);
                }
            }
            let p = cov.block_n(covariance::POS);
            for (r, (i, j)) in vr::COV_POS.into_iter().zip([(0, 1), (0, 2), (1, 2)]) {
                values.set_real(r, p[(i, j)]);
            }
        }
        if let Some((f, _, _)) = &self.filter {
            let triads = [
                (vr::SIGMA_V, f.sigma(covariance::VEL)),
                (vr::SIGMA_ATT, f.sigma(covariance::ATT)),
                (vr::ACCEL_BIAS_EST, f.accel_bias.into()),
                (vr::GYRO_BIAS_EST, f.gyro_bias.into()),
                (vr::SIGMA_ACCEL_BIAS, f.sigma(covariance::BA)),
                (vr::SIGMA_GYRO_BIAS, f.sigma(covariance::BG)),
            ];
            for (vrs, x) in triads {
                for (r, x) in vrs.into_iter().zip(x) {
                    values.set_real(r, x);
                }
            }
            values.set_real(vr::NIS, f.nis);
            values.set_real(vr::NEES, f.nees(&self.true_error(values, f)));
            let p = f.covariance();
            let pos = covariance::POS;
            for (r, (i, j)) in vr::COV_POS.into_iter().zip([(0, 1), (0, 2), (1, 2)]) {
                values.set_real(r, p[(pos + i, pos + j)]);
            }
        }
    }

    /// The filter's state as it truly is, from the `truth_*` inputs and the IMU's own true
    /// biases: δr NED (m), δv NED, ψ from `C_nb,ins C_nbᵀ = exp(−[ψ×])`, `b − b̂`.
    fn true_error(&self, values: &Values, f: &Filter) -> nalgebra::SVector<f64, { ekf::N }> {
        let t = vec3(values, vr::TRUTH_LLH);
        let dr = schuler_nav::error::position_error([t.x, t.y, t.z], {
            let l = self.nav.llh();
            [l.lat, l.lon, l.h]
        });
        let e = vec3(values, vr::TRUTH_EULER);
        let c_true = c_nb_from_euler(Euler::new(e.x, e.y, e.z));
        let c_ins = self.nav.pos.c_nw() * self.nav.q_wb.to_rotation_matrix().into_inner();
        let psi = -schuler_nav::attitude::rotvec_from_dcm(&(c_ins * c_true.transpose()));
        let mut x = nalgebra::SVector::<f64, { ekf::N }>::zeros();
        x.fixed_rows_mut::<3>(covariance::POS)
            .copy_from(&Vector3::new(dr[0], dr[1], dr[2]));
        x.fixed_rows_mut::<3>(covariance::VEL)
            .copy_from(&(self.nav.v_n() - vec3(values, vr::TRUTH_V)));
        x.fixed_rows_mut::<3>(covariance::ATT).copy_from(&psi);
        x.fixed_rows_mut::<3>(covariance::BA)
            .copy_from(&(self.imu.accel.bias + self.imu.accel.markov - f.accel_bias));
        x.fixed_rows_mut::<3>(covariance::BG)
            .copy_from(&(self.imu.gyro.bias + self.imu.gyro.markov - f.gyro_bias));
        x
    }

    /// The fix on the inputs.
    fn read_fix(values: &Values) -> Fix {
        Fix {
            llh: vec3(values, vr::GNSS_LLH).into(),
            v_n: vec3(values, vr::GNSS_V),
        }
    }

    /// The aided step after the strapdown update: propagate the filter when a fix came or
    /// the longest propagation interval passed, and process the fix.
    fn aid(&mut self, values: &Values, w_ib_b: &Vector3<f64>) -> Result<(), String> {
        let count = values.integer(vr::GNSS_FIX_COUNT);
        let Some((f, last, interval)) = &self.filter else {
            return Ok(());
        };
        let new = count != *last;
        if !new && f.pending() < *interval - 1e-12 {
            return Ok(());
        }
        let op = self.operating();
        let c_nb = op.c_nb;
        let Some((f, last, _)) = &mut self.filter else {
            return Ok(());
        };
        f.propagate(&self.nav, op);
        if new {
            *last = count;
            f.fix(&mut self.nav, &c_nb, w_ib_b, &Ins::read_fix(values))?;
        }
        self.sigma = f.sigma(covariance::POS);
        Ok(())
    }
}

impl Model for Ins {
    const MODEL_NAME: &'static str = "SchulerIns";
    const MODEL_IDENTIFIER: &'static str = "ins";
    const DESCRIPTION: &'static str =
        "IMU error model and strapdown INS on a rotating WGS-84 earth, with error prediction";
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const VARIABLES: &'static [Var] = vr::VARIABLES;
    const DEFAULT_EXPERIMENT: Experiment = Experiment {
        start_time: 0.0,
        stop_time: 3600.0,
        step_size: 0.01,
    };
    /// Outputs are the navigator's state after the step, written from it alone.
    const DIRECT_FEEDTHROUGH: bool = false;
    const SOURCES: &'static [&'static str] = &[
        "Seed report (../shared/seed/): IMU error model eqs. 9-10, strapdown equations 11-20, IMU grades Table 3",
        "Groves, Principles of GNSS, Inertial, and Multisensor Integrated Navigation Systems, 2nd ed.: §5.4 (local-navigation-frame mechanization), eq. 5.44 (transport rate), §2.4 (gravity)",
        "Savage, Strapdown Analytics, §4; Titterton & Weston, Strapdown Inertial Navigation Technology, §3.5 (position as an orientation, wander azimuth)",
        "Titterton & Weston §12.3 and Benson (1975): the ψ-angle error model of the predicted covariance",
        "Widnall & Sinha (1980); Titterton & Weston §15.2: the baro-inertial vertical loop",
        "WGS-84 (NIMA TR8350.2): ellipsoid and normal gravity",
    ];

    fn initialize(_ctx: &Context, values: &mut Values) -> Result<Self, Failure> {
        let cfg = Config::from_values(values)?;
        let (imu, drawn) = Imu::realize(&cfg.spec, &cfg.accel, &cfg.gyro, cfg.seed);
        let nav = initial_nav(&cfg, &drawn);
        let aided = cfg.aiding != Aiding::None;
        // Aided, the fixes hold the vertical channel: the baro loop, which the filter does not
        // model, is off, and the filter's covariance replaces the free-inertial prediction.
        let baro = if aided { None } else { baro_loop(&cfg) };
        let input = Ins::read_input(values, cfg.input);
        let filter = aided.then(|| {
            (
                gnss_filter(&cfg, &input),
                values.integer(vr::GNSS_FIX_COUNT),
                cfg.covariance_interval.max(1e-3),
            )
        });
        let covariance = (cfg.predict_errors && !aided).then(|| {
            let cov = initial_covariance(&cfg, &input, baro.map(|b| b.gains));
            (cov, cfg.covariance_interval.max(1e-3), 0.0)
        });
        let mut ins = Ins {
            nav,
            imu,
            input,
            baro: baro.map(|lp| (lp, cfg.baro.bias, cfg.baro.noise)),
            baro_rng: rand::SeedableRng::seed_from_u64(cfg.seed ^ 0xba50),
            covariance,
            f_meas: Vector3::zeros(),
            w_meas: Vector3::zeros(),
            sigma: [0.0; 3],
            filter,
        };
        if let Some((cov, _, _)) = &ins.covariance {
            ins.sigma = cov.sigma_position();
        }
        if let Some((f, _, _)) = &ins.filter {
            ins.sigma = f.sigma(covariance::POS);
        }
        ins.write(values);
        Ok(ins)
    }

    fn do_step(&mut self, values: &mut Values, _t: f64, h: f64) -> Result<Done, Failure> {
        let now = Ins::read_input(values, self.input.kind());
        let (dtheta, dvel) = match (&self.input, &now) {
            (
                Input::Increments { dtheta: a, dvel: b },
                Input::Increments { dtheta: c, dvel: d },
            ) => (c - a, d - b),
            (Input::Rates { f: f0, w: w0 }, Input::Rates { f: f1, w: w1 }) => {
                (0.5 * (w0 + w1) * h, 0.5 * (f0 + f1) * h)
            }
            _ => unreachable!("the input kind is fixed at initialization"),
        };
        if !(dtheta.sum() + dvel.sum()).is_finite() {
            return Err("the IMU inputs are not finite".into());
        }
        self.input = now;
        let (dth_m, dv_m) = self.imu.measure(&dtheta, &dvel, h);
        let per_second = 1.0 / h;
        self.f_meas = dv_m * per_second;
        self.w_meas = dth_m * per_second;
        match &mut self.filter {
            None => self.nav.update(&dth_m, &dv_m, h),
            Some((f, _, _)) => {
                let (dth_c, dv_c) = f.correct_increments(&dth_m, &dv_m, h);
                f.accumulate(&self.nav, &dv_c, h);
                self.nav.update(&dth_c, &dv_c, h);
            }
        }

        if let Some((lp, bias, noise)) = &mut self.baro {
            let n: f64 = if *noise > 0.0 {
                rand_distr::Distribution::sample(&rand_distr::StandardNormal, &mut self.baro_rng)
            } else {
                0.0
            };
            let h_baro = values.real(vr::ALT_REF) + *bias + *noise * n;
            let (dh, dv_down) = lp.correct(self.nav.pos.h() - h_baro, h);
            self.nav.pos.set_h(self.nav.pos.h() + dh);
            self.nav.v_w.z += dv_down;
        }

        // One NaN or infinity anywhere makes the sum non-finite; the sum of a sane state is
        // nowhere near overflowing.
        let sum = self.nav.v_w.sum()
            + self.f_meas.sum()
            + self.w_meas.sum()
            + self.nav.pos.h()
            + self.nav.pos.c_ew().sum()
            + self.nav.q_wb.coords.sum();
        if !sum.is_finite() {
            return Err(format!(
                "the navigation solution is no longer finite (increments Δθ = {dtheta:?} rad, \
                 Δv = {dvel:?} m/s over {h} s)"
            )
            .into());
        }
        if self.filter.is_some() {
            let w_ib_b = self.w_meas
                - self
                    .filter
                    .as_ref()
                    .map_or(Vector3::zeros(), |f| f.0.gyro_bias);
            self.aid(values, &w_ib_b)?;
        }
        let due = match &mut self.covariance {
            Some((_, interval, pending)) => {
                *pending += h;
                *pending >= *interval - 1e-12
            }
            None => false,
        };
        if due {
            let (frame, c_nw) = self.operating_w();
            if let Some((cov, _, pending)) = &mut self.covariance {
                cov.propagate(&frame, c_nw, *pending, h);
                *pending = 0.0;
                self.sigma = cov.sigma_position();
            }
        }
        Ok(Done::Ok)
    }

    fn refresh_outputs(&mut self, values: &mut Values, _groups: u32) -> bool {
        self.write(values);
        true
    }
}

fmi2_export::export_fmu!(Ins);
fmi3_export::export_fmu3!(Ins);

#[cfg(test)]
mod tests {
    #[test]
    fn the_model_description_is_valid() {
        fmi2_export::model_description_xml::<super::Ins>().unwrap();
    }
}
