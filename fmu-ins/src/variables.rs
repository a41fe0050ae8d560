//! The INS FMU's variable table and the value references the model reads and writes, all
//! by name: a renamed or moved variable fails to compile instead of reading the wrong slot.
//!
//! The table's order is the value references' order and is part of the FMU's interface (its
//! GUID hashes it): new variables go at the end.

use std::f64::consts::{FRAC_PI_2, PI};

use fmi_export::{Group, Var, concat_tables, table_len, vr_of, vrs_of};

macro_rules! triad_params {
    ($p:literal, $unit:literal, $display:literal, $what:literal) => {
        [
            Var::param(concat!($p, "_x"), 0.0)
                .unit($unit)
                .display_unit($display)
                .describe(concat!($what, ", body x")),
            Var::param(concat!($p, "_y"), 0.0)
                .unit($unit)
                .display_unit($display)
                .describe(concat!($what, ", body y")),
            Var::param(concat!($p, "_z"), 0.0)
                .unit($unit)
                .display_unit($display)
                .describe(concat!($what, ", body z")),
        ]
    };
}

const fn nonneg(v: Var) -> Var {
    v.range(0.0, f64::INFINITY)
}

const INPUTS: &[Var] = &[
    Var::input("dtheta_x", 0.0)
        .unit("rad")
        .describe("True angle increment since the start, body x"),
    Var::input("dtheta_y", 0.0)
        .unit("rad")
        .describe("True angle increment since the start, body y"),
    Var::input("dtheta_z", 0.0)
        .unit("rad")
        .describe("True angle increment since the start, body z"),
    Var::input("dvel_x", 0.0)
        .unit("m/s")
        .describe("True velocity increment since the start, body x"),
    Var::input("dvel_y", 0.0)
        .unit("m/s")
        .describe("True velocity increment since the start, body y"),
    Var::input("dvel_z", 0.0)
        .unit("m/s")
        .describe("True velocity increment since the start, body z"),
    Var::input("f_x", 0.0)
        .unit("m/s2")
        .describe("True specific force, body x (imu_input = rates)"),
    Var::input("f_y", 0.0)
        .unit("m/s2")
        .describe("True specific force, body y (imu_input = rates)"),
    Var::input("f_z", 0.0)
        .unit("m/s2")
        .describe("True specific force, body z (imu_input = rates)"),
    Var::input("w_x", 0.0)
        .unit("rad/s")
        .describe("True angular rate, body x (imu_input = rates)"),
    Var::input("w_y", 0.0)
        .unit("rad/s")
        .describe("True angular rate, body y (imu_input = rates)"),
    Var::input("w_z", 0.0)
        .unit("rad/s")
        .describe("True angular rate, body z (imu_input = rates)"),
    Var::input("alt_ref", 0.0)
        .unit("m")
        .describe("Reference altitude for baro aiding"),
];

const SETTINGS: &[Var] = &[
    Var::param_string("imu_grade", "navigation").describe(
        "ideal, seed, navigation, tactical, consumer, or custom (then the *_sigma parameters)",
    ),
    Var::param_int("seed", 1).describe("Seed of the turn-on errors, initial errors and noise"),
    Var::param_string("imu_input", "increments")
        .describe("increments (dtheta/dvel, default) or rates (f/w)"),
    Var::param_string("altitude_aiding", "baro").describe("baro (default) or none"),
    Var::param_string("gravity_model", "wgs84").describe("wgs84 or seed, as the truth uses"),
    Var::param_bool("predict_errors", true).describe("Propagate the error covariance"),
    Var::param_bool("coning_correction", true)
        .describe("Coning and sculling corrections of the increments"),
    nonneg(Var::param("covariance_interval", 10.0).unit("s"))
        .describe("Interval of the covariance propagation"),
];

const INITIAL_STATE: &[Var] = &[
    Var::param("lat0", 0.899016741506)
        .angle()
        .range(-FRAC_PI_2, FRAC_PI_2)
        .describe("Initial latitude"),
    Var::param("lon0", -0.0020610942203)
        .angle()
        .range(-PI, PI)
        .describe("Initial longitude"),
    Var::param("alt0", 10_000.0)
        .unit("m")
        .range(-500.0, 100_000.0)
        .describe("Initial height"),
    Var::param("v_north0", 0.0)
        .unit("m/s")
        .describe("Initial north velocity"),
    Var::param("v_east0", 0.0)
        .unit("m/s")
        .describe("Initial east velocity"),
    Var::param("v_down0", 0.0)
        .unit("m/s")
        .describe("Initial down velocity"),
    Var::param("roll0", 0.0)
        .angle()
        .range(-PI, PI)
        .describe("Initial roll"),
    Var::param("pitch0", 0.0)
        .angle()
        .range(-FRAC_PI_2, FRAC_PI_2)
        .describe("Initial pitch"),
    Var::param("yaw0", 0.0)
        .angle()
        .range(-PI, PI)
        .describe("Initial yaw"),
];

const INIT_ERRORS: &[[Var; 3]] = &[
    [
        Var::param("pos_err_n", 0.0)
            .unit("m")
            .describe("Initial position error, north (fixed)"),
        Var::param("pos_err_e", 0.0)
            .unit("m")
            .describe("Initial position error, east (fixed)"),
        Var::param("pos_err_d", 0.0)
            .unit("m")
            .describe("Initial position error, down (fixed)"),
    ],
    [
        Var::param("vel_err_n", 0.0)
            .unit("m/s")
            .describe("Initial velocity error, north (fixed)"),
        Var::param("vel_err_e", 0.0)
            .unit("m/s")
            .describe("Initial velocity error, east (fixed)"),
        Var::param("vel_err_d", 0.0)
            .unit("m/s")
            .describe("Initial velocity error, down (fixed)"),
    ],
    [
        Var::param("att_err_roll", 0.0)
            .angle()
            .describe("Initial roll error (fixed)"),
        Var::param("att_err_pitch", 0.0)
            .angle()
            .describe("Initial pitch error (fixed)"),
        Var::param("att_err_yaw", 0.0)
            .angle()
            .describe("Initial yaw error (fixed)"),
    ],
    [
        nonneg(Var::param("pos_sigma_n", 0.0).unit("m"))
            .describe("custom: initial position 1σ, north"),
        nonneg(Var::param("pos_sigma_e", 0.0).unit("m"))
            .describe("custom: initial position 1σ, east"),
        nonneg(Var::param("pos_sigma_d", 0.0).unit("m"))
            .describe("custom: initial position 1σ, down"),
    ],
    [
        nonneg(Var::param("vel_sigma_n", 0.0).unit("m/s"))
            .describe("custom: initial velocity 1σ, north"),
        nonneg(Var::param("vel_sigma_e", 0.0).unit("m/s"))
            .describe("custom: initial velocity 1σ, east"),
        nonneg(Var::param("vel_sigma_d", 0.0).unit("m/s"))
            .describe("custom: initial velocity 1σ, down"),
    ],
    [
        nonneg(Var::param("att_sigma_roll", 0.0).angle()).describe("custom: initial roll 1σ"),
        nonneg(Var::param("att_sigma_pitch", 0.0).angle()).describe("custom: initial pitch 1σ"),
        nonneg(Var::param("att_sigma_yaw", 0.0).angle()).describe("custom: initial yaw 1σ"),
    ],
];

const DETERMINISTIC: &[[Var; 3]] = &[
    triad_params!("accel_bias", "m/s2", "ug", "Fixed accelerometer bias"),
    triad_params!("gyro_bias", "rad/s", "deg/h", "Fixed gyro bias"),
    triad_params!(
        "accel_scale",
        "1",
        "ppm",
        "Fixed accelerometer scale-factor error"
    ),
    triad_params!("gyro_scale", "1", "ppm", "Fixed gyro scale-factor error"),
    [
        Var::param("accel_misalign_xy", 0.0)
            .unit("rad")
            .display_unit("mrad")
            .describe("Fixed accelerometer misalignment: y into x"),
        Var::param("accel_misalign_xz", 0.0)
            .unit("rad")
            .display_unit("mrad")
            .describe("Fixed accelerometer misalignment: z into x"),
        Var::param("accel_misalign_yx", 0.0)
            .unit("rad")
            .display_unit("mrad")
            .describe("Fixed accelerometer misalignment: x into y"),
    ],
    [
        Var::param("accel_misalign_yz", 0.0)
            .unit("rad")
            .display_unit("mrad")
            .describe("Fixed accelerometer misalignment: z into y"),
        Var::param("accel_misalign_zx", 0.0)
            .unit("rad")
            .display_unit("mrad")
            .describe("Fixed accelerometer misalignment: x into z"),
        Var::param("accel_misalign_zy", 0.0)
            .unit("rad")
            .display_unit("mrad")
            .describe("Fixed accelerometer misalignment: y into z"),
    ],
    [
        Var::param("gyro_misalign_xy", 0.0)
            .unit("rad")
            .display_unit("mrad")
            .describe("Fixed gyro misalignment: y into x"),
        Var::param("gyro_misalign_xz", 0.0)
            .unit("rad")
            .display_unit("mrad")
            .describe("Fixed gyro misalignment: z into x"),
        Var::param("gyro_misalign_yx", 0.0)
            .unit("rad")
            .display_unit("mrad")
            .describe("Fixed gyro misalignment: x into y"),
    ],
    [
        Var::param("gyro_misalign_yz", 0.0)
            .unit("rad")
            .display_unit("mrad")
            .describe("Fixed gyro misalignment: z into y"),
        Var::param("gyro_misalign_zx", 0.0)
            .unit("rad")
            .display_unit("mrad")
            .describe("Fixed gyro misalignment: x into z"),
        Var::param("gyro_misalign_zy", 0.0)
            .unit("rad")
            .display_unit("mrad")
            .describe("Fixed gyro misalignment: y into z"),
    ],
];

/// The custom grade's statistics, declared in SI and shown in datasheet units.
const CUSTOM_SPEC: &[[Var; 3]] = &[
    [
        nonneg(
            Var::param("accel_bias_sigma", 0.0)
                .unit("m/s2")
                .display_unit("ug"),
        )
        .describe("custom: accelerometer turn-on bias 1σ"),
        nonneg(
            Var::param("accel_scale_sigma", 0.0)
                .unit("1")
                .display_unit("ppm"),
        )
        .describe("custom: accelerometer scale-factor 1σ"),
        nonneg(
            Var::param("accel_misalign_sigma", 0.0)
                .unit("rad")
                .display_unit("mrad"),
        )
        .describe("custom: accelerometer misalignment 1σ"),
    ],
    [
        nonneg(
            Var::param("gyro_bias_sigma", 0.0)
                .unit("rad/s")
                .display_unit("deg/h"),
        )
        .describe("custom: gyro turn-on bias 1σ"),
        nonneg(
            Var::param("gyro_scale_sigma", 0.0)
                .unit("1")
                .display_unit("ppm"),
        )
        .describe("custom: gyro scale-factor 1σ"),
        nonneg(
            Var::param("gyro_misalign_sigma", 0.0)
                .unit("rad")
                .display_unit("mrad"),
        )
        .describe("custom: gyro misalignment 1σ"),
    ],
    [
        nonneg(
            Var::param("accel_instability", 0.0)
                .unit("m/s2")
                .display_unit("ug"),
        )
        .describe("custom: accelerometer Gauss-Markov bias 1σ"),
        nonneg(Var::param("accel_tau", 3600.0).unit("s").display_unit("h"))
            .describe("custom: accelerometer Gauss-Markov correlation time"),
        nonneg(
            Var::param("vrw", 0.0)
                .unit("m/s/sqrt(s)")
                .display_unit("m/s/sqrt(h)"),
        )
        .describe(
            "custom: velocity random walk, the density of the white accelerometer noise: the 1σ \
             velocity error it causes grows as vrw·√t",
        ),
    ],
    [
        nonneg(
            Var::param("gyro_instability", 0.0)
                .unit("rad/s")
                .display_unit("deg/h"),
        )
        .describe("custom: gyro Gauss-Markov bias 1σ"),
        nonneg(Var::param("gyro_tau", 3600.0).unit("s").display_unit("h"))
            .describe("custom: gyro Gauss-Markov correlation time"),
        nonneg(
            Var::param("arw", 0.0)
                .unit("rad/sqrt(s)")
                .display_unit("deg/sqrt(h)"),
        )
        .describe(
            "custom: angle random walk, the density of the white gyro noise: the 1σ angle error \
             it causes grows as arw·√t",
        ),
    ],
];

const BARO: &[Var] = &[
    Var::param("baro_bias", 0.0)
        .unit("m")
        .describe("Baro altitude bias"),
    nonneg(Var::param("baro_noise", 0.0).unit("m"))
        .describe("Baro altitude white noise, 1σ per step"),
    Var::param("baro_time_constant", 100.0)
        .unit("s")
        .range(1.0, 1e5)
        .describe("Time constant of the baro-inertial loop"),
];

const OUTPUTS: &[Var] = &[
    Var::output("lat").angle().describe("INS latitude"),
    Var::output("lon").angle().describe("INS longitude"),
    Var::output("alt").unit("m").describe("INS height"),
    Var::output("v_north")
        .unit("m/s")
        .describe("INS velocity, north"),
    Var::output("v_east")
        .unit("m/s")
        .describe("INS velocity, east"),
    Var::output("v_down")
        .unit("m/s")
        .describe("INS velocity, down"),
    Var::output("roll").angle().describe("INS roll"),
    Var::output("pitch").angle().describe("INS pitch"),
    Var::output("yaw").angle().describe("INS yaw"),
    Var::output("f_meas_x")
        .unit("m/s2")
        .describe("Measured specific force, body x"),
    Var::output("f_meas_y")
        .unit("m/s2")
        .describe("Measured specific force, body y"),
    Var::output("f_meas_z")
        .unit("m/s2")
        .describe("Measured specific force, body z"),
    Var::output("w_meas_x")
        .unit("rad/s")
        .describe("Measured angular rate, body x"),
    Var::output("w_meas_y")
        .unit("rad/s")
        .describe("Measured angular rate, body y"),
    Var::output("w_meas_z")
        .unit("rad/s")
        .describe("Measured angular rate, body z"),
    Var::output("sigma_north")
        .unit("m")
        .describe("Predicted 1σ of the north position error"),
    Var::output("sigma_east")
        .unit("m")
        .describe("Predicted 1σ of the east position error"),
    Var::output("sigma_down")
        .unit("m")
        .describe("Predicted 1σ of the down position error"),
];

/// GNSS aiding (issue 13): after every variable of the free-inertial INS, so that their value
/// references stay.
const AIDING: &[Var] = &[
    Var::param_string("gnss_aiding", "none").describe(
        "none (default: free inertial), position, or position-velocity: a 15-state error-state \
         Kalman filter corrects the INS with the gnss_* fixes",
    ),
    Var::param("gnss_sigma_horizontal", 3.0)
        .unit("m")
        .range(1e-3, 1e6)
        .describe("Filter: fix position 1σ on each horizontal axis"),
    Var::param("gnss_sigma_vertical", 3.0)
        .unit("m")
        .range(1e-3, 1e6)
        .describe("Filter: fix position 1σ, down"),
    Var::param("gnss_sigma_velocity", 0.1)
        .unit("m/s")
        .range(1e-4, 1e4)
        .describe("Filter: fix velocity 1σ on each axis"),
    Var::param("gnss_lever_arm_x", 0.0)
        .unit("m")
        .describe("Filter: antenna in the body frame, x (forward)"),
    Var::param("gnss_lever_arm_y", 0.0)
        .unit("m")
        .describe("Filter: antenna in the body frame, y (right)"),
    Var::param("gnss_lever_arm_z", 0.0)
        .unit("m")
        .describe("Filter: antenna in the body frame, z (down)"),
    Var::input("gnss_lat", 0.0).angle().describe("GNSS fix latitude"),
    Var::input("gnss_lon", 0.0).angle().describe("GNSS fix longitude"),
    Var::input("gnss_alt", 0.0).unit("m").describe("GNSS fix height"),
    Var::input("gnss_v_north", 0.0)
        .unit("m/s")
        .describe("GNSS fix velocity, north"),
    Var::input("gnss_v_east", 0.0)
        .unit("m/s")
        .describe("GNSS fix velocity, east"),
    Var::input("gnss_v_down", 0.0)
        .unit("m/s")
        .describe("GNSS fix velocity, down"),
    Var::input_int("gnss_fix_count", 0)
        .describe("GNSS fix counter: a new value is a new fix at the end of this step"),
    Var::output("sigma_v_north")
        .unit("m/s")
        .describe("Predicted 1σ of the north velocity error (the filter's when aided)"),
    Var::output("sigma_v_east")
        .unit("m/s")
        .describe("Predicted 1σ of the east velocity error (the filter's when aided)"),
    Var::output("sigma_v_down")
        .unit("m/s")
        .describe("Predicted 1σ of the down velocity error (the filter's when aided)"),
    Var::output("sigma_att_north")
        .angle()
        .describe("Predicted 1σ of the attitude error about north (the filter's when aided)"),
    Var::output("sigma_att_east")
        .angle()
        .describe("Predicted 1σ of the attitude error about east (the filter's when aided)"),
    Var::output("sigma_att_down")
        .angle()
        .describe("Predicted 1σ of the attitude error about down (heading) (the filter's when aided)"),
    Var::output("accel_bias_est_x")
        .unit("m/s2")
        .display_unit("ug")
        .describe("Estimated accelerometer bias, body x"),
    Var::output("accel_bias_est_y")
        .unit("m/s2")
        .display_unit("ug")
        .describe("Estimated accelerometer bias, body y"),
    Var::output("accel_bias_est_z")
        .unit("m/s2")
        .display_unit("ug")
        .describe("Estimated accelerometer bias, body z"),
    Var::output("gyro_bias_est_x")
        .unit("rad/s")
        .display_unit("deg/h")
        .describe("Estimated gyro bias, body x"),
    Var::output("gyro_bias_est_y")
        .unit("rad/s")
        .display_unit("deg/h")
        .describe("Estimated gyro bias, body y"),
    Var::output("gyro_bias_est_z")
        .unit("rad/s")
        .display_unit("deg/h")
        .describe("Estimated gyro bias, body z"),
    Var::output("accel_bias_true_x")
        .unit("m/s2")
        .display_unit("ug")
        .describe("True accelerometer bias (turn-on + Gauss-Markov), body x"),
    Var::output("accel_bias_true_y")
        .unit("m/s2")
        .display_unit("ug")
        .describe("True accelerometer bias (turn-on + Gauss-Markov), body y"),
    Var::output("accel_bias_true_z")
        .unit("m/s2")
        .display_unit("ug")
        .describe("True accelerometer bias (turn-on + Gauss-Markov), body z"),
    Var::output("gyro_bias_true_x")
        .unit("rad/s")
        .display_unit("deg/h")
        .describe("True gyro bias (turn-on + Gauss-Markov), body x"),
    Var::output("gyro_bias_true_y")
        .unit("rad/s")
        .display_unit("deg/h")
        .describe("True gyro bias (turn-on + Gauss-Markov), body y"),
    Var::output("gyro_bias_true_z")
        .unit("rad/s")
        .display_unit("deg/h")
        .describe("True gyro bias (turn-on + Gauss-Markov), body z"),
    Var::output("sigma_accel_bias_x")
        .unit("m/s2")
        .display_unit("ug")
        .describe("Filter 1σ of the accelerometer bias, body x"),
    Var::output("sigma_accel_bias_y")
        .unit("m/s2")
        .display_unit("ug")
        .describe("Filter 1σ of the accelerometer bias, body y"),
    Var::output("sigma_accel_bias_z")
        .unit("m/s2")
        .display_unit("ug")
        .describe("Filter 1σ of the accelerometer bias, body z"),
    Var::output("sigma_gyro_bias_x")
        .unit("rad/s")
        .display_unit("deg/h")
        .describe("Filter 1σ of the gyro bias, body x"),
    Var::output("sigma_gyro_bias_y")
        .unit("rad/s")
        .display_unit("deg/h")
        .describe("Filter 1σ of the gyro bias, body y"),
    Var::output("sigma_gyro_bias_z")
        .unit("rad/s")
        .display_unit("deg/h")
        .describe("Filter 1σ of the gyro bias, body z"),
    Var::output("nis")
        .unit("1")
        .describe("Normalized innovation squared of the last GNSS update"),
    Var::output("cov_pos_ne")
        .unit("m2")
        .describe("Predicted covariance of the north and east position errors (the filter's when aided)"),
    Var::output("cov_pos_nd")
        .unit("m2")
        .describe("Predicted covariance of the north and down position errors (the filter's when aided)"),
    Var::input("truth_lat", 0.0).angle()
        .describe("True latitude, for the NEES output only"),
    Var::input("truth_lon", 0.0).angle()
        .describe("True longitude, for the NEES output only"),
    Var::input("truth_alt", 0.0).unit("m")
        .describe("True height, for the NEES output only"),
    Var::input("truth_v_north", 0.0).unit("m/s")
        .describe("True north velocity, for the NEES output only"),
    Var::input("truth_v_east", 0.0).unit("m/s")
        .describe("True east velocity, for the NEES output only"),
    Var::input("truth_v_down", 0.0).unit("m/s")
        .describe("True down velocity, for the NEES output only"),
    Var::input("truth_roll", 0.0).angle()
        .describe("True roll, for the NEES output only"),
    Var::input("truth_pitch", 0.0).angle()
        .describe("True pitch, for the NEES output only"),
    Var::input("truth_yaw", 0.0).angle()
        .describe("True yaw, for the NEES output only"),
    Var::output("nees")
        .unit("1")
        .describe("15-state NEES of the filter against the truth_* inputs and the true biases (meaningful when they are connected)"),
    Var::output("cov_pos_ed")
        .unit("m2")
        .describe("Predicted covariance of the east and down position errors (the filter's when aided)"),
];

/// The groups in value-reference order.
const GROUPS: [Group; 9] = [
    Group::Singles(INPUTS),
    Group::Singles(SETTINGS),
    Group::Singles(INITIAL_STATE),
    Group::Triads(INIT_ERRORS),
    Group::Triads(DETERMINISTIC),
    Group::Triads(CUSTOM_SPEC),
    Group::Singles(BARO),
    Group::Singles(OUTPUTS),
    Group::Singles(AIDING),
];

const TABLE_LEN: usize = table_len(&GROUPS);

const ALL: [Var; TABLE_LEN] = concat_tables(&GROUPS);
static TABLE: [Var; TABLE_LEN] = ALL;
pub const VARIABLES: &[Var] = &TABLE;

// --- inputs
pub const DTHETA: [u32; 3] = vrs_of(&ALL, ["dtheta_x", "dtheta_y", "dtheta_z"]);
pub const DVEL: [u32; 3] = vrs_of(&ALL, ["dvel_x", "dvel_y", "dvel_z"]);
pub const F_IN: [u32; 3] = vrs_of(&ALL, ["f_x", "f_y", "f_z"]);
pub const W_IN: [u32; 3] = vrs_of(&ALL, ["w_x", "w_y", "w_z"]);
pub const ALT_REF: u32 = vr_of(&ALL, "alt_ref");

// --- settings
pub const IMU_GRADE: u32 = vr_of(&ALL, "imu_grade");
pub const SEED: u32 = vr_of(&ALL, "seed");
pub const IMU_INPUT: u32 = vr_of(&ALL, "imu_input");
pub const ALTITUDE_AIDING: u32 = vr_of(&ALL, "altitude_aiding");
pub const GRAVITY_MODEL: u32 = vr_of(&ALL, "gravity_model");
pub const PREDICT_ERRORS: u32 = vr_of(&ALL, "predict_errors");
pub const CONING_CORRECTION: u32 = vr_of(&ALL, "coning_correction");
pub const COVARIANCE_INTERVAL: u32 = vr_of(&ALL, "covariance_interval");

// --- initial state
pub const LAT0: u32 = vr_of(&ALL, "lat0");
pub const LON0: u32 = vr_of(&ALL, "lon0");
pub const ALT0: u32 = vr_of(&ALL, "alt0");
pub const V0: [u32; 3] = vrs_of(&ALL, ["v_north0", "v_east0", "v_down0"]);
pub const EULER0: [u32; 3] = vrs_of(&ALL, ["roll0", "pitch0", "yaw0"]);

// --- initial errors: fixed, and the custom grade's 1σ
pub const POS_ERR: [u32; 3] = vrs_of(&ALL, ["pos_err_n", "pos_err_e", "pos_err_d"]);
pub const VEL_ERR: [u32; 3] = vrs_of(&ALL, ["vel_err_n", "vel_err_e", "vel_err_d"]);
pub const ATT_ERR: [u32; 3] = vrs_of(&ALL, ["att_err_roll", "att_err_pitch", "att_err_yaw"]);
pub const POS_SIGMA: [u32; 3] = vrs_of(&ALL, ["pos_sigma_n", "pos_sigma_e", "pos_sigma_d"]);
pub const VEL_SIGMA: [u32; 3] = vrs_of(&ALL, ["vel_sigma_n", "vel_sigma_e", "vel_sigma_d"]);
pub const ATT_SIGMA: [u32; 3] =
    vrs_of(&ALL, ["att_sigma_roll", "att_sigma_pitch", "att_sigma_yaw"]);

/// The fixed errors of one sensor triad; `misalignment` in the order xy, xz, yx, yz, zx, zy.
pub struct TriadErrorVrs {
    pub bias: [u32; 3],
    pub scale: [u32; 3],
    pub misalignment: [u32; 6],
}

pub const ACCEL_ERRORS: TriadErrorVrs = TriadErrorVrs {
    bias: vrs_of(&ALL, ["accel_bias_x", "accel_bias_y", "accel_bias_z"]),
    scale: vrs_of(&ALL, ["accel_scale_x", "accel_scale_y", "accel_scale_z"]),
    misalignment: vrs_of(
        &ALL,
        [
            "accel_misalign_xy",
            "accel_misalign_xz",
            "accel_misalign_yx",
            "accel_misalign_yz",
            "accel_misalign_zx",
            "accel_misalign_zy",
        ],
    ),
};

pub const GYRO_ERRORS: TriadErrorVrs = TriadErrorVrs {
    bias: vrs_of(&ALL, ["gyro_bias_x", "gyro_bias_y", "gyro_bias_z"]),
    scale: vrs_of(&ALL, ["gyro_scale_x", "gyro_scale_y", "gyro_scale_z"]),
    misalignment: vrs_of(
        &ALL,
        [
            "gyro_misalign_xy",
            "gyro_misalign_xz",
            "gyro_misalign_yx",
            "gyro_misalign_yz",
            "gyro_misalign_zx",
            "gyro_misalign_zy",
        ],
    ),
};

/// The custom grade's statistics of one sensor triad (the fields of `imu::TriadSpec`).
pub struct TriadSpecVrs {
    pub bias: u32,
    pub scale: u32,
    pub misalignment: u32,
    pub instability: u32,
    pub tau: u32,
    /// A density per √s (SI).
    pub random_walk: u32,
}

pub const ACCEL_SPEC: TriadSpecVrs = TriadSpecVrs {
    bias: vr_of(&ALL, "accel_bias_sigma"),
    scale: vr_of(&ALL, "accel_scale_sigma"),
    misalignment: vr_of(&ALL, "accel_misalign_sigma"),
    instability: vr_of(&ALL, "accel_instability"),
    tau: vr_of(&ALL, "accel_tau"),
    random_walk: vr_of(&ALL, "vrw"),
};

pub const GYRO_SPEC: TriadSpecVrs = TriadSpecVrs {
    bias: vr_of(&ALL, "gyro_bias_sigma"),
    scale: vr_of(&ALL, "gyro_scale_sigma"),
    misalignment: vr_of(&ALL, "gyro_misalign_sigma"),
    instability: vr_of(&ALL, "gyro_instability"),
    tau: vr_of(&ALL, "gyro_tau"),
    random_walk: vr_of(&ALL, "arw"),
};

/// The custom grade's error parameters (its statistics and the initial-error σ), by name;
/// with every one of them 0 the grade would be `ideal`.
pub const CUSTOM_ERRORS: &[(&str, u32)] = &[
    ("accel_bias_sigma", vr_of(&ALL, "accel_bias_sigma")),
    ("accel_scale_sigma", vr_of(&ALL, "accel_scale_sigma")),
    ("accel_misalign_sigma", vr_of(&ALL, "accel_misalign_sigma")),
    ("accel_instability", vr_of(&ALL, "accel_instability")),
    ("vrw", vr_of(&ALL, "vrw")),
    ("gyro_bias_sigma", vr_of(&ALL, "gyro_bias_sigma")),
    ("gyro_scale_sigma", vr_of(&ALL, "gyro_scale_sigma")),
    ("gyro_misalign_sigma", vr_of(&ALL, "gyro_misalign_sigma")),
    ("gyro_instability", vr_of(&ALL, "gyro_instability")),
    ("arw", vr_of(&ALL, "arw")),
    ("pos_sigma_n", vr_of(&ALL, "pos_sigma_n")),
    ("pos_sigma_e", vr_of(&ALL, "pos_sigma_e")),
    ("pos_sigma_d", vr_of(&ALL, "pos_sigma_d")),
    ("vel_sigma_n", vr_of(&ALL, "vel_sigma_n")),
    ("vel_sigma_e", vr_of(&ALL, "vel_sigma_e")),
    ("vel_sigma_d", vr_of(&ALL, "vel_sigma_d")),
    ("att_sigma_roll", vr_of(&ALL, "att_sigma_roll")),
    ("att_sigma_pitch", vr_of(&ALL, "att_sigma_pitch")),
    ("att_sigma_yaw", vr_of(&ALL, "att_sigma_yaw")),
];

// --- baro
pub const BARO_BIAS: u32 = vr_of(&ALL, "baro_bias");
pub const BARO_NOISE: u32 = vr_of(&ALL, "baro_noise");
pub const BARO_TIME_CONSTANT: u32 = vr_of(&ALL, "baro_time_constant");

// --- outputs
pub const LAT: u32 = vr_of(&ALL, "lat");
pub const LON: u32 = vr_of(&ALL, "lon");
pub const ALT: u32 = vr_of(&ALL, "alt");
pub const V_NED: [u32; 3] = vrs_of(&ALL, ["v_north", "v_east", "v_down"]);
pub const EULER: [u32; 3] = vrs_of(&ALL, ["roll", "pitch", "yaw"]);
pub const F_MEAS: [u32; 3] = vrs_of(&ALL, ["f_meas_x", "f_meas_y", "f_meas_z"]);
pub const W_MEAS: [u32; 3] = vrs_of(&ALL, ["w_meas_x", "w_meas_y", "w_meas_z"]);
pub const SIGMA: [u32; 3] = vrs_of(&ALL, ["sigma_north", "sigma_east", "sigma_down"]);

// --- GNSS aiding
pub const GNSS_AIDING: u32 = vr_of(&ALL, "gnss_aiding");
pub const GNSS_SIGMA_HORIZONTAL: u32 = vr_of(&ALL, "gnss_sigma_horizontal");
pub const GNSS_SIGMA_VERTICAL: u32 = vr_of(&ALL, "gnss_sigma_vertical");
pub const GNSS_SIGMA_VELOCITY: u32 = vr_of(&ALL, "gnss_sigma_velocity");
pub const GNSS_LEVER_ARM: [u32; 3] = vrs_of(
    &ALL,
    ["gnss_lever_arm_x", "gnss_lever_arm_y", "gnss_lever_arm_z"],
);
pub const GNSS_LLH: [u32; 3] = vrs_of(&ALL, ["gnss_lat", "gnss_lon", "gnss_alt"]);
pub const GNSS_V: [u32; 3] = vrs_of(&ALL, ["gnss_v_north", "gnss_v_east", "gnss_v_down"]);
pub const GNSS_FIX_COUNT: u32 = vr_of(&ALL, "gnss_fix_count");
pub const SIGMA_V: [u32; 3] = vrs_of(&ALL, ["sigma_v_north", "sigma_v_east", "sigma_v_down"]);
pub const SIGMA_ATT: [u32; 3] = vrs_of(
    &ALL,
    ["sigma_att_north", "sigma_att_east", "sigma_att_down"],
);
pub const ACCEL_BIAS_EST: [u32; 3] = vrs_of(
    &ALL,
    ["accel_bias_est_x", "accel_bias_est_y", "accel_bias_est_z"],
);
pub const GYRO_BIAS_EST: [u32; 3] = vrs_of(
    &ALL,
    ["gyro_bias_est_x", "gyro_bias_est_y", "gyro_bias_est_z"],
);
pub const ACCEL_BIAS_TRUE: [u32; 3] = vrs_of(
    &ALL,
    [
        "accel_bias_true_x",
        "accel_bias_true_y",
        "accel_bias_true_z",
    ],
);
pub const GYRO_BIAS_TRUE: [u32; 3] = vrs_of(
    &ALL,
    ["gyro_bias_true_x", "gyro_bias_true_y", "gyro_bias_true_z"],
);
pub const SIGMA_ACCEL_BIAS: [u32; 3] = vrs_of(
    &ALL,
    [
        "sigma_accel_bias_x",
        "sigma_accel_bias_y",
        "sigma_accel_bias_z",
    ],
);
pub const SIGMA_GYRO_BIAS: [u32; 3] = vrs_of(
    &ALL,
    [
        "sigma_gyro_bias_x",
        "sigma_gyro_bias_y",
        "sigma_gyro_bias_z",
    ],
);
pub const NIS: u32 = vr_of(&ALL, "nis");
pub const COV_POS: [u32; 3] = vrs_of(&ALL, ["cov_pos_ne", "cov_pos_nd", "cov_pos_ed"]);
pub const TRUTH_LLH: [u32; 3] = vrs_of(&ALL, ["truth_lat", "truth_lon", "truth_alt"]);
pub const TRUTH_V: [u32; 3] = vrs_of(&ALL, ["truth_v_north", "truth_v_east", "truth_v_down"]);
pub const TRUTH_EULER: [u32; 3] = vrs_of(&ALL, ["truth_roll", "truth_pitch", "truth_yaw"]);
pub const NEES: u32 = vr_of(&ALL, "nees");
