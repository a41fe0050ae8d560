//! The motion FMU's parameters, read once at initialization into typed values, SI.
//!
//! The FMI layer has checked each Real against its range when it was set; what is left is
//! what ranges alone cannot say: that the legs' limits are in order and hold the neutral pose.

use fmi_export::Values;

use crate::platform::Geometry;
use crate::variables as vr;
use crate::{vestibular, washout};

#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    pub washout: washout::Params,
    pub geometry: Geometry,
    pub vestibular: vestibular::Params,
    /// rad.
    pub leans_threshold: f64,
    /// Hz; 0: every communication step.
    pub frame_rate: f64,
}

impl Config {
    /// Reads the parameters; a geometry whose neutral pose the legs cannot hold is refused,
    /// naming the parameters and the valid range in metres.
    pub fn from_values(values: &Values) -> Result<Config, String> {
        let r = |vr: u32| values.real(vr);
        let washout = washout::Params {
            scale_trans: r(vr::SCALE_TRANS),
            scale_rot: r(vr::SCALE_ROT),
            limit_trans: r(vr::LIMIT_TRANS),
            limit_rot: r(vr::LIMIT_ROT),
            hp_trans_wn: r(vr::HP_TRANS_WN),
            hp_trans_zeta: r(vr::HP_TRANS_ZETA),
            hp_trans_wb: r(vr::HP_TRANS_WB),
            lp_tilt_wn: r(vr::LP_TILT_WN),
            lp_tilt_zeta: r(vr::LP_TILT_ZETA),
            tilt_rate_limit: r(vr::TILT_RATE_LIMIT),
            hp_rot_wn: r(vr::HP_ROT_WN),
            hp_rot_zeta: r(vr::HP_ROT_ZETA),
        };
        let (leg_min, leg_max) = (r(vr::LEG_MIN), r(vr::LEG_MAX));
        if leg_min >= leg_max {
            return Err(format!(
                "parameter \"leg_min\" = {leg_min} m must be below \"leg_max\" = {leg_max} m"
            ));
        }
        let geometry = Geometry::from_circles(
            r(vr::BASE_RADIUS),
            vr::BASE_ANGLE.map(r),
            r(vr::PLATFORM_RADIUS),
            vr::PLATFORM_ANGLE.map(r),
            r(vr::NEUTRAL_HEIGHT),
            (leg_min, leg_max),
            r(vr::TILT_LIMIT),
        );
        let zero = nalgebra::Vector3::zeros();
        for (i, l) in geometry.legs(&zero, &zero).into_iter().enumerate() {
            if !(leg_min..=leg_max).contains(&l) {
                return Err(format!(
                    "the neutral pose needs leg_{} = {l:.4} m, outside [leg_min, leg_max] = \
                     [{leg_min}, {leg_max}] m: change neutral_height, base_radius, \
                     platform_radius, the joint angles or the leg limits",
                    i + 1
                ));
            }
        }
        Ok(Config {
            washout,
            geometry,
            vestibular: vestibular::Params {
                canal_tau: r(vr::CANAL_TAU),
                adaptation_tau: r(vr::ADAPTATION_TAU),
                canal_threshold: r(vr::CANAL_THRESHOLD),
                tilt_tau: r(vr::TILT_TAU),
            },
            leans_threshold: r(vr::LEANS_THRESHOLD),
            frame_rate: r(vr::FRAME_RATE),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_parse_and_legs_that_cannot_hold_neutral_are_refused() {
        let mut values = Values::from_table(vr::VARIABLES);
        let cfg = Config::from_values(&values).unwrap();
        assert_eq!(cfg.washout.tilt_rate_limit, 3f64.to_radians());
        assert_eq!(cfg.vestibular.canal_tau, 5.7);
        assert!((cfg.geometry.base[1].y - 1.6 * 15f64.to_radians().sin()).abs() < 1e-15);
        values.set_real(vr::LEG_MAX, 1.5);
        let e = Config::from_values(&values).unwrap_err();
        assert!(
            e.contains("leg_1 = 1.5377 m, outside [leg_min, leg_max] = [1.2, 1.5] m"),
            "{e}"
        );
        values.set_real(vr::LEG_MIN, 1.6);
        let e = Config::from_values(&values).unwrap_err();
        assert!(
            e.contains("\"leg_min\" = 1.6 m must be below \"leg_max\" = 1.5 m"),
            "{e}"
        );
    }
}
