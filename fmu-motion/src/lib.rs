//! The motion-platform FMU (modelIdentifier `motion`): the true flight's specific force and
//! angular rate at the pilot drive a classical washout ([`washout`]) that moves a Stewart
//! platform ([`platform`]), and a vestibular model ([`vestibular`]) tells what a pilot feels
//! and perceives, in the aircraft and on the platform: the seed's flight-simulator part
//! (sustained g that cannot be held, a roll felt though the platform barely rolls, the leans).
//!
//! **Conventions**, written once here. Aircraft body and pilot's head: FRD, the head at the
//! point whose signals are given (the truth's body origin), upright in the seat. Simulator
//! base frame B: fixed to the floor, x forward, y right, z down; platform frame P: FRD, fixed to
//! the cockpit (see [`platform`] for the origins and the legs). Euler angles are 3-2-1
//! (yaw, pitch, roll), `R = Rz(ψ)·Ry(θ)·Rx(φ)` from the moving frame into the fixed one. Inside
//! everything is SI (m, s, rad); the variable table declares deg and deg/s for display.
//!
//! **Causality of a step.** A master steps the truth first and hands this FMU the truth's
//! outputs at the end of the step; the filters take their inputs as linear over the step
//! ([`lti`]), so a step is exact for the signals at its two ends. The pilot on the platform
//! feels the washout's commanded motion; when it has to be clipped (`saturated`), the legs'
//! outputs are those of the clipped pose and what is felt is that of the pose asked for.
//!
//! The state advances on the motion computer's frames ([`frames`]: every step ending on one,
//! by the time since the last); the outputs (pose, legs, perceived angles, flags) are computed
//! when read, so a master reading them at its output interval pays only for those.

pub mod config;
pub mod frames;
pub mod lti;
pub mod platform;
pub mod variables;
pub mod vestibular;
pub mod washout;

use fmi_export::{Context, Done, Experiment, Failure, Model, Values, Var};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use config::Config;
use frames::Frames;
use platform::{Attitude, Geometry};
use variables as vr;
use vestibular::{Pilots, Seat};
use washout::{Command, G0, Washout};

/// The inputs: the aircraft's specific force, its rate and its attitude (one run of the
/// table, [`vr::FIRST_INPUT`]).
#[inline]
fn inputs(values: &Values) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    let [fx, fy, fz, wx, wy, wz, roll, pitch, yaw] = values.real_run(vr::FIRST_INPUT);
    (
        Vector3::new(fx, fy, fz),
        Vector3::new(wx, wy, wz),
        Vector3::new(roll, pitch, yaw),
    )
}

/// The specific force and rate in P of a pilot whose platform moves as `cmd`:
/// `f_P = Rᵀ(a − (0, 0, g0))` (a the centroid's acceleration in B, z down) and the body rate of
/// the Euler rates.
fn on_platform(cmd: &Command) -> (Vector3<f64>, Vector3<f64>) {
    let a = Attitude::of(&cmd.euler);
    let f = a.to_moving(&(cmd.acc - Vector3::new(0.0, 0.0, G0)));
    (f, a.body_rate(&cmd.euler_rate))
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Motion {
    geometry: Geometry,
    washout: Washout,
    /// The pilot in the aircraft and the pilot on the platform.
    pilots: Pilots,
    /// The aircraft's true roll, pitch, yaw at the last step.
    aircraft_euler: Vector3<f64>,
    /// rad.
    leans_threshold: f64,
    /// Whether the outputs are those of the current state.
    fresh: bool,
    /// When the filters run ([`frames`]).
    frames: Frames,
}

impl Motion {
    fn write(&self, values: &mut Values) {
        let cmd = self.washout.command();
        let reached = self
            .geometry
            .reach(cmd.pos, cmd.euler, cmd.vel, cmd.euler_rate);
        let put = |values: &mut Values, vrs: &[u32], xs: &[f64]| {
            for (&vr, &x) in vrs.iter().zip(xs) {
                values.set_real(vr, x);
            }
        };
        put(values, &vr::POSITION, reached.pos.as_slice());
        put(values, &vr::EULER, reached.euler.as_slice());
        put(values, &vr::LEG, &reached.legs);
        put(values, &vr::LEG_RATE, &reached.leg_rates);
        values.set_boolean(vr::SATURATED, reached.saturated);
        let (pr, pp) = self.pilots.tilt(Seat::Platform);
        let (ar, ap) = self.pilots.tilt(Seat::Aircraft);
        put(values, &vr::PERCEIVED, &[pr, pp]);
        put(values, &vr::PERCEIVED_AIRCRAFT, &[ar, ap]);
        put(
            values,
            &vr::FELT_F,
            self.pilots.felt_f(Seat::Platform).as_slice(),
        );
        put(
            values,
            &vr::FELT_W,
            self.pilots.felt_w(Seat::Platform).as_slice(),
        );
        put(
            values,
            &vr::FELT_F_AIRCRAFT,
            self.pilots.felt_f(Seat::Aircraft).as_slice(),
        );
        put(
            values,
            &vr::FELT_W_AIRCRAFT,
            self.pilots.felt_w(Seat::Aircraft).as_slice(),
        );
        let bank = self.aircraft_euler.x;
        let leans = |seat: Seat, perceived: f64| {
            let off = perceived - bank;
            self.pilots.still(seat) && off.sin().atan2(off.cos()).abs() > self.leans_threshold
        };
        values.set_boolean(vr::LEANS, leans(Seat::Aircraft, ar));
        values.set_boolean(vr::LEANS_PLATFORM, leans(Seat::Platform, pr));
    }
}

impl Model for Motion {
    const MODEL_NAME: &'static str = "SchulerMotion";
    const MODEL_IDENTIFIER: &'static str = "motion";
    const DESCRIPTION: &'static str = "Classical washout, Stewart-platform kinematics and the \
        pilot's vestibular perception, in the aircraft and on the platform";
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const VARIABLES: &'static [Var] = vr::VARIABLES;
    const DEFAULT_EXPERIMENT: Experiment = Experiment {
        start_time: 0.0,
        stop_time: 3600.0,
        step_size: 0.01,
    };
    /// Every output is the filters' and the platform's state after the step.
    const DIRECT_FEEDTHROUGH: bool = false;
    const SOURCES: &'static [&'static str] = &[
        "Seed report (../shared/seed/): the F-16 flight simulator on a Stewart platform, Type 1 disorientation (the leans)",
        "Schmidt & Conrad (1970); Reid & Nahon (1985): the classical washout (third-order translational high-pass, tilt coordination, rotational high-pass)",
        "Stewart (1965); the inverse kinematics l_i = |T + R p_i - b_i|",
        "Young & Meiry (1968): otolith dynamics; Rader, Oman & Merfeld (2009): semicircular canals with adaptation",
    ];

    fn initialize(ctx: &Context, values: &mut Values) -> Result<Self, Failure> {
        let cfg = Config::from_values(values)?;
        let (f, w, aircraft_euler) = inputs(values);
        let washout = Washout::new(cfg.washout, f, w);
        let (fp, wp) = on_platform(&washout.command());
        let motion = Motion {
            geometry: cfg.geometry,
            pilots: Pilots::new(cfg.vestibular, &[(f, w), (fp, wp)]),
            washout,
            aircraft_euler,
            leans_threshold: cfg.leans_threshold,
            fresh: true,
            frames: Frames::new(cfg.frame_rate, ctx.start_time),
        };
        motion.write(values);
        Ok(motion)
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<Done, Failure> {
        let Some(h) = self.frames.advance(t, h).map_err(Failure::error)? else {
            return Ok(Done::Ok);
        };
        let (f, w, aircraft_euler) = inputs(values);
        self.washout.step(f, w, h);
        let on = on_platform(&self.washout.command());
        self.pilots.step(&[(f, w), on], h);
        self.aircraft_euler = aircraft_euler;
        self.fresh = false;
        Ok(Done::Ok)
    }

    fn refresh_outputs(&mut self, values: &mut Values, _groups: u32) -> bool {
        if !self.fresh {
            self.write(values);
            self.fresh = true;
        }
        true
    }
}

fmi2_export::export_fmu!(Motion);
fmi3_export::export_fmu3!(Motion);

#[cfg(test)]
mod tests {
    #[test]
    fn the_model_description_is_valid() {
        fmi2_export::model_description_xml::<super::Motion>().unwrap();
    }
}
