//! The INS's parameters, read and checked once at initialization into typed values.
//!
//! The FMI layer has already checked each Real against its range when it was set; what is
//! left is the choices among names, refused here with the parameter and the valid names.

use fmi_export::Values;
use nalgebra::{Matrix3, Vector3};
use schuler_nav::attitude::Euler;
use schuler_nav::gravity::GravityModel;
use schuler_nav::{ImuGrade, Llh};

use crate::ekf::Aiding;
use crate::imu::{InitErrors, Spec, TriadErrors, TriadSpec};
use crate::variables::{self as vr, TriadErrorVrs, TriadSpecVrs};

/// What the INS reads from the truth (`imu_input`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImuInput {
    /// Angle and velocity increments since the start, as counters (dtheta, dvel).
    Increments,
    /// Specific force and angular rate (f, w).
    Rates,
}

/// How the vertical channel is held (`altitude_aiding`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AltitudeAiding {
    Baro,
    None,
}

/// The baro altimeter and its loop (m, m, s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Baro {
    pub bias: f64,
    /// White noise, 1σ per step.
    pub noise: f64,
    pub time_constant: f64,
}

/// The true state the INS is aligned to (NED velocity, 3-2-1 Euler angles).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialState {
    pub llh: Llh,
    pub v_n: Vector3<f64>,
    pub euler: Euler,
}

/// Every parameter of the INS, in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    pub grade: ImuGrade,
    /// The grade's spec, or the custom parameters' for `custom`.
    pub spec: Spec,
    /// The fixed sensor errors that add to the drawn ones.
    pub accel: TriadErrors,
    pub gyro: TriadErrors,
    pub seed: u64,
    pub input: ImuInput,
    pub altitude_aiding: AltitudeAiding,
    pub gravity: GravityModel,
    pub predict_errors: bool,
    pub coning_correction: bool,
    /// s.
    pub covariance_interval: f64,
    pub initial: InitialState,
    /// The fixed initialization errors that add to the drawn ones.
    pub init_errors: InitErrors,
    pub baro: Baro,
    pub aiding: Aiding,
    /// The filter's fix 1σ (m, m, m/s) and lever arm (body, m).
    pub gnss_sigma: [f64; 3],
    pub gnss_lever_arm: Vector3<f64>,
}

/// The value of the choice parameter `vr` among `valid`.
fn choice<T: Copy>(values: &Values, vr: u32, name: &str, valid: &[(&str, T)]) -> Result<T, String> {
    let v = values.string(vr);
    valid
        .iter()
        .find(|(n, _)| *n == v)
        .map(|&(_, t)| t)
        .ok_or_else(|| {
            let names: Vec<_> = valid.iter().map(|(n, _)| *n).collect();
            format!(
                "parameter \"{name}\": unknown value \"{v}\" (valid: {})",
                names.join(", ")
            )
        })
}

/// The Reals of a triad of value references, x y z or N E D.
pub fn vec3(values: &Values, vrs: [u32; 3]) -> Vector3<f64> {
    Vector3::new(
        values.real(vrs[0]),
        values.real(vrs[1]),
        values.real(vrs[2]),
    )
}

fn triad_errors(values: &Values, vrs: &TriadErrorVrs) -> TriadErrors {
    let m = |k: usize| values.real(vrs.misalignment[k]);
    TriadErrors {
        bias: vec3(values, vrs.bias),
        scale: vec3(values, vrs.scale),
        // Off-diagonal couplings xy, xz, yx, yz, zx, zy.
        misalignment: Matrix3::new(0.0, m(0), m(1), m(2), 0.0, m(3), m(4), m(5), 0.0),
    }
}

fn triad_spec(values: &Values, vrs: &TriadSpecVrs) -> TriadSpec {
    TriadSpec {
        bias: values.real(vrs.bias),
        scale: values.real(vrs.scale),
        misalignment: values.real(vrs.misalignment),
        instability: values.real(vrs.instability),
        tau: values.real(vrs.tau),
        random_walk: values.real(vrs.random_walk),
    }
}

/// `custom` without any of its error parameters is refused: it would fly as `ideal` while
/// the user believes otherwise.
fn check_custom(values: &Values) -> Result<(), String> {
    if vr::CUSTOM_ERRORS
        .iter()
        .any(|&(_, r)| values.real(r) != 0.0)
    {
        return Ok(());
    }
    let names: Vec<&str> = vr::CUSTOM_ERRORS.iter().map(|&(n, _)| n).collect();
    Err(format!(
        "imu_grade = custom, but none of its error parameters is set (all 0, which is the ideal \
         grade): give at least one of {}",
        names.join(", ")
    ))
}

fn custom_spec(values: &Values) -> Spec {
    let array = |vrs: [u32; 3]| vrs.map(|v| values.real(v));
    Spec {
        accel: triad_spec(values, &vr::ACCEL_SPEC),
        gyro: triad_spec(values, &vr::GYRO_SPEC),
        init_pos: array(vr::POS_SIGMA),
        init_vel: array(vr::VEL_SIGMA),
        init_att: array(vr::ATT_SIGMA),
    }
}

impl Config {
    /// Reads the parameters; an unknown choice is refused with the parameter and the valid
    /// names (the layer checked the ranges when they were set).
    pub fn from_values(values: &Values) -> Result<Config, String> {
        let grades = ImuGrade::ALL.map(|g| (g.name(), g));
        let grade = choice(values, vr::IMU_GRADE, "imu_grade", &grades)?;
        let input = choice(
            values,
            vr::IMU_INPUT,
            "imu_input",
            &[
                ("increments", ImuInput::Increments),
                ("rates", ImuInput::Rates),
            ],
        )?;
        let altitude_aiding = choice(
            values,
            vr::ALTITUDE_AIDING,
            "altitude_aiding",
            &[
                ("baro", AltitudeAiding::Baro),
                ("none", AltitudeAiding::None),
            ],
        )?;
        let gravity = values
            .string(vr::GRAVITY_MODEL)
            .parse()
            .map_err(|e| format!("parameter \"gravity_model\": {e}"))?;
        let aiding = choice(
            values,
            vr::GNSS_AIDING,
            "gnss_aiding",
            &[
                ("none", Aiding::None),
                ("position", Aiding::Position),
                ("position-velocity", Aiding::PositionVelocity),
            ],
        )?;
        if grade == ImuGrade::Custom {
            check_custom(values)?;
        }
        let e0 = vec3(values, vr::EULER0);
        Ok(Config {
            grade,
            spec: grade.spec().unwrap_or_else(|| custom_spec(values)),
            accel: triad_errors(values, &vr::ACCEL_ERRORS),
            gyro: triad_errors(values, &vr::GYRO_ERRORS),
            // The Integer's bits, so that a negative seed is a seed too.
            seed: values.integer(vr::SEED) as u32 as u64,
            input,
            altitude_aiding,
            gravity,
            predict_errors: values.boolean(vr::PREDICT_ERRORS),
            coning_correction: values.boolean(vr::CONING_CORRECTION),
            covariance_interval: values.real(vr::COVARIANCE_INTERVAL),
            initial: InitialState {
                llh: Llh::new(
                    values.real(vr::LAT0),
                    values.real(vr::LON0),
                    values.real(vr::ALT0),
                ),
                v_n: vec3(values, vr::V0),
                euler: Euler::new(e0.x, e0.y, e0.z),
            },
            init_errors: InitErrors {
                pos: vec3(values, vr::POS_ERR),
                vel: vec3(values, vr::VEL_ERR),
                att: vec3(values, vr::ATT_ERR),
            },
            baro: Baro {
                bias: values.real(vr::BARO_BIAS),
                noise: values.real(vr::BARO_NOISE),
                time_constant: values.real(vr::BARO_TIME_CONSTANT),
            },
            aiding,
            gnss_sigma: [
                values.real(vr::GNSS_SIGMA_HORIZONTAL),
                values.real(vr::GNSS_SIGMA_VERTICAL),
                values.real(vr::GNSS_SIGMA_VELOCITY),
            ],
            gnss_lever_arm: vec3(values, vr::GNSS_LEVER_ARM),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_start_values_parse_and_an_unknown_choice_names_the_parameter_and_the_choices() {
        let mut values = Values::from_table(vr::VARIABLES);
        let cfg = Config::from_values(&values).unwrap();
        assert_eq!(cfg.grade, ImuGrade::Navigation);
        assert_eq!(cfg.spec, ImuGrade::Navigation.spec().unwrap());
        assert_eq!(cfg.input, ImuInput::Increments);
        assert_eq!(cfg.altitude_aiding, AltitudeAiding::Baro);
        assert_eq!(cfg.gravity, GravityModel::Wgs84);
        assert_eq!((cfg.seed, cfg.covariance_interval), (1, 10.0));
        assert_eq!(cfg.baro.time_constant, 100.0);
        values.set_integer(vr::SEED, -1);
        values.set_real(vr::ACCEL_ERRORS.misalignment[3], 2e-4);
        let cfg = Config::from_values(&values).unwrap();
        assert_eq!(cfg.seed, u64::from(u32::MAX));
        // yz: z into y.
        assert_eq!(cfg.accel.misalignment[(1, 2)], 2e-4);
        values.set_string(vr::IMU_INPUT, "samples");
        assert_eq!(
            Config::from_values(&values),
            Err(
                "parameter \"imu_input\": unknown value \"samples\" (valid: increments, rates)"
                    .to_owned()
            )
        );
    }

    #[test]
    fn custom_without_any_error_parameter_is_refused_naming_them() {
        let mut values = Values::from_table(vr::VARIABLES);
        values.set_string(vr::IMU_GRADE, "custom");
        let e = Config::from_values(&values).unwrap_err();
        assert!(
            e.starts_with("imu_grade = custom, but none of its error parameters is set"),
            "{e}"
        );
        for name in [
            "accel_bias_sigma",
            "vrw",
            "arw",
            "gyro_instability",
            "att_sigma_yaw",
        ] {
            assert!(e.contains(name), "{name} missing from {e}");
        }
        // One of them is enough, and is read in SI: arw in rad/√s, as declared.
        values.set_real(vr::GYRO_SPEC.random_walk, 1e-6);
        let cfg = Config::from_values(&values).unwrap();
        assert_eq!(cfg.spec.gyro.random_walk, 1e-6);
        assert_eq!(cfg.spec.accel.random_walk, 0.0);
    }
}
