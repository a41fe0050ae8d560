//! The motion FMU's variable table and the value references the model reads and writes, all
//! by name: a renamed or moved variable fails to compile instead of reading the wrong slot.
//!
//! The table's order is the value references' order and is part of the FMU's interface (its
//! GUID hashes it): new variables go at the end.

use fmi_export::{Group, Var, concat_tables, run_of, table_len, vr_of, vrs_of};

use crate::platform::{BASE_ANGLES_DEG, PLATFORM_ANGLES_DEG};
use crate::washout::G0;

const fn positive(v: Var, max: f64) -> Var {
    v.range(1e-6, max)
}

const fn deg(x: f64) -> f64 {
    x * (std::f64::consts::PI / 180.0)
}

/// The six joint angles of one ring, `<ring>_angle_1…6`.
macro_rules! ring {
    ($ring:literal, $defaults:expr, $what:literal) => {
        [
            ring!(@one $ring, "1", $defaults[0], $what),
            ring!(@one $ring, "2", $defaults[1], $what),
            ring!(@one $ring, "3", $defaults[2], $what),
            ring!(@one $ring, "4", $defaults[3], $what),
            ring!(@one $ring, "5", $defaults[4], $what),
            ring!(@one $ring, "6", $defaults[5], $what),
        ]
    };
    (@one $ring:literal, $i:literal, $default:expr, $what:literal) => {
        Var::param(concat!($ring, "_angle_", $i), deg($default))
            .angle()
            .range(-2.0 * std::f64::consts::PI, 2.0 * std::f64::consts::PI)
            .describe(concat!(
                "Angle of the ", $what, " joint of leg ", $i,
                " from x towards y (see the crate docs for the default layout)"
            ))
    };
}

const INPUTS: &[Var] = &[
    Var::input("f_x", 0.0).unit("m/s2").describe("Aircraft specific force at the pilot, body x (the truth's f_x)"),
    Var::input("f_y", 0.0).unit("m/s2").describe("Aircraft specific force at the pilot, body y"),
    Var::input("f_z", -G0).unit("m/s2").describe("Aircraft specific force at the pilot, body z (level: -g)"),
    Var::input("w_x", 0.0).unit("rad/s").display_unit("deg/s").describe("Aircraft angular rate w.r.t. inertial space, body x (the truth's w_x)"),
    Var::input("w_y", 0.0).unit("rad/s").display_unit("deg/s").describe("Aircraft angular rate, body y"),
    Var::input("w_z", 0.0).unit("rad/s").display_unit("deg/s").describe("Aircraft angular rate, body z"),
    Var::input("aircraft_roll", 0.0).angle().describe("True 3-2-1 roll of the aircraft (the truth's roll), the bank the perceived one is compared with"),
    Var::input("aircraft_pitch", 0.0).angle().describe("True 3-2-1 pitch of the aircraft (the truth's pitch)"),
    Var::input("aircraft_yaw", 0.0).angle().describe("True 3-2-1 yaw of the aircraft (the truth's yaw), for comparison only"),
];

const WASHOUT: &[Var] = &[
    Var::param("scale_trans", 0.5).unit("1").range(0.0, 1.0).describe("Classical washout (structure: Schmidt & Conrad 1970; Reid & Nahon 1985): gain on the specific force's departure from level 1 g (default: this project's choice, not a published table; docs/motion.md)"),
    Var::param("scale_rot", 0.5).unit("1").range(0.0, 1.0).describe("Classical washout: gain on the angular rate (default: this project's choice)"),
    positive(Var::param("limit_trans", 5.0).unit("m/s2"), 100.0).describe("Limit of the scaled acceleration cue, per axis (default: this project's choice)"),
    positive(Var::param("limit_rot", 0.5).unit("rad/s").display_unit("deg/s"), 10.0).describe("Limit of the scaled rate cue, per axis (default: this project's choice)"),
    positive(Var::param("hp_trans_wn", 2.5).unit("rad/s"), 100.0).describe("Translational high-pass s^2/(s^2+2 zeta wn s+wn^2) * s/(s+wb) (Reid & Nahon 1985's third-order form): wn (default: this project's choice)"),
    positive(Var::param("hp_trans_zeta", 1.0).unit("1"), 10.0).describe("Translational high-pass: zeta"),
    positive(Var::param("hp_trans_wb", 0.25).unit("rad/s"), 100.0).describe("Translational high-pass: wb of the third-order term"),
    positive(Var::param("lp_tilt_wn", 5.0).unit("rad/s"), 100.0).describe("Tilt-coordination low-pass wn^2/(s^2+2 zeta wn s+wn^2): wn (default: this project's choice)"),
    positive(Var::param("lp_tilt_zeta", 1.0).unit("1"), 10.0).describe("Tilt-coordination low-pass: zeta"),
    positive(Var::param("tilt_rate_limit", deg(3.0)).unit("rad/s").display_unit("deg/s"), 1.0).describe("Largest rate of the tilt coordination: 3 deg/s, the tilt-rate detection threshold of Groen & Bles 2004 (J. Vestibular Research 14(5)), the rate limit commonly used in flight simulation"),
    positive(Var::param("hp_rot_wn", 1.0).unit("rad/s"), 100.0).describe("Rotational high-pass s^2/(s^2+2 zeta wn s+wn^2): wn (default: this project's choice; at 1 rad/s a 3-s roll-out is washed back above the canals' threshold, and below it only for wn under canal_threshold/(2 x the excursion left), e.g. 0.05 rad/s in the leans case: docs/motion.md)"),
    positive(Var::param("hp_rot_zeta", 1.0).unit("1"), 10.0).describe("Rotational high-pass: zeta"),
];

const RADII: &[Var] = &[
    positive(Var::param("base_radius", 1.6).unit("m"), 20.0)
        .describe("Radius of the circle of the base joints"),
    positive(Var::param("platform_radius", 1.2).unit("m"), 20.0)
        .describe("Radius of the circle of the platform joints"),
];

const BASE_ANGLES: [Var; 6] = ring!("base", BASE_ANGLES_DEG, "base");
const PLATFORM_ANGLES: [Var; 6] = ring!("platform", PLATFORM_ANGLES_DEG, "platform");

const LIMITS: &[Var] = &[
    positive(Var::param("neutral_height", 1.3).unit("m"), 20.0)
        .describe("Height of the platform joints' plane above the base joints' plane at neutral"),
    positive(Var::param("leg_min", 1.2).unit("m"), 50.0)
        .describe("Shortest leg (actuator retracted)"),
    positive(Var::param("leg_max", 1.9).unit("m"), 50.0)
        .describe("Longest leg (actuator extended)"),
    positive(Var::param("tilt_limit", deg(25.0)).angle(), deg(89.0))
        .describe("Largest platform roll and pitch"),
];

const VESTIBULAR: &[Var] = &[
    positive(Var::param("canal_tau", 5.7).unit("s"), 100.0).describe("Semicircular canal time constant (Rader, Oman & Merfeld 2009: 5.7 s)"),
    positive(Var::param("adaptation_tau", 80.0).unit("s"), 1e4).describe("Canal adaptation time constant (Rader, Oman & Merfeld 2009: 80 s)"),
    positive(Var::param("canal_threshold", deg(2.0)).unit("rad/s").display_unit("deg/s"), 1.0).describe("Canal perception threshold: a smaller canal signal is not felt (of the order of the roll-rate thresholds reported, 1-3 deg/s)"),
    positive(Var::param("tilt_tau", 30.0).unit("s"), 1e4).describe("Time constant with which the perceived vertical follows the otoliths (canal-otolith interaction after Mayne 1974); otoliths: Young & Meiry 1968"),
    positive(Var::param("leans_threshold", deg(5.0)).angle(), deg(90.0)).describe("Perceived minus true bank beyond which, with the canals silent, the leans is flagged"),
];

const OUTPUTS: &[Var] = &[
    Var::output("surge").unit("m").describe("Platform displacement from neutral, base x (forward)"),
    Var::output("sway").unit("m").describe("Platform displacement from neutral, base y (right)"),
    Var::output("heave").unit("m").describe("Platform displacement from neutral, base z (down)"),
    Var::output("roll").angle().describe("Platform 3-2-1 roll w.r.t. the base"),
    Var::output("pitch").angle().describe("Platform 3-2-1 pitch w.r.t. the base"),
    Var::output("yaw").angle().describe("Platform 3-2-1 yaw w.r.t. the base"),
    Var::output("leg_1").unit("m").describe("Length of leg 1: |T0 + T + R p_1 - b_1|"),
    Var::output("leg_2").unit("m").describe("Length of leg 2"),
    Var::output("leg_3").unit("m").describe("Length of leg 3"),
    Var::output("leg_4").unit("m").describe("Length of leg 4"),
    Var::output("leg_5").unit("m").describe("Length of leg 5"),
    Var::output("leg_6").unit("m").describe("Length of leg 6"),
    Var::output("leg_rate_1").unit("m/s").describe("Rate of leg 1"),
    Var::output("leg_rate_2").unit("m/s").describe("Rate of leg 2"),
    Var::output("leg_rate_3").unit("m/s").describe("Rate of leg 3"),
    Var::output("leg_rate_4").unit("m/s").describe("Rate of leg 4"),
    Var::output("leg_rate_5").unit("m/s").describe("Rate of leg 5"),
    Var::output("leg_rate_6").unit("m/s").describe("Rate of leg 6"),
    Var::output_bool("saturated").describe("The washout's pose was clipped to the tilt limit or the legs' reach"),
    Var::output("perceived_roll").angle().describe("Roll perceived by the pilot on the platform (canals: Rader, Oman & Merfeld 2009; otoliths: Young & Meiry 1968)"),
    Var::output("perceived_pitch").angle().describe("Pitch perceived by the pilot on the platform"),
    Var::output("perceived_roll_aircraft").angle().describe("Roll perceived by the pilot in the aircraft"),
    Var::output("perceived_pitch_aircraft").angle().describe("Pitch perceived by the pilot in the aircraft"),
    Var::output("felt_f_x").unit("m/s2").describe("Specific force felt on the platform (otolith signal, Young & Meiry 1968), head x"),
    Var::output("felt_f_y").unit("m/s2").describe("Specific force felt on the platform, head y"),
    Var::output("felt_f_z").unit("m/s2").describe("Specific force felt on the platform, head z"),
    Var::output("felt_w_x").unit("rad/s").display_unit("deg/s").describe("Rate felt on the platform (canal signal above threshold, else 0), head x"),
    Var::output("felt_w_y").unit("rad/s").display_unit("deg/s").describe("Rate felt on the platform, head y"),
    Var::output("felt_w_z").unit("rad/s").display_unit("deg/s").describe("Rate felt on the platform, head z"),
    Var::output_bool("leans").describe("Pilot in the aircraft: perceived bank off the true one by more than leans_threshold while the canals signal no rotation (Type 1 disorientation)"),
    Var::output("felt_f_aircraft_x").unit("m/s2").describe("Specific force felt in the aircraft (otolith signal, Young & Meiry 1968), head x"),
    Var::output("felt_f_aircraft_y").unit("m/s2").describe("Specific force felt in the aircraft, head y"),
    Var::output("felt_f_aircraft_z").unit("m/s2").describe("Specific force felt in the aircraft, head z"),
    Var::output("felt_w_aircraft_x").unit("rad/s").display_unit("deg/s").describe("Rate felt in the aircraft (canal signal above threshold, else 0), head x"),
    Var::output("felt_w_aircraft_y").unit("rad/s").display_unit("deg/s").describe("Rate felt in the aircraft, head y"),
    Var::output("felt_w_aircraft_z").unit("rad/s").display_unit("deg/s").describe("Rate felt in the aircraft, head z"),
    Var::output_bool("leans_platform").describe("Pilot on the platform: perceived bank off the aircraft's true one by more than leans_threshold while the canals signal no rotation"),
];

/// After the outputs: a variable added later (the table's order is its interface).
const COMPUTER: &[Var] = &[
    Var::param("frame_rate", 50.0).unit("1/s").range(0.0, 1e4).describe("Frame rate of the motion computer in Hz: the washout, the platform and the pilots advance on frames every 1/frame_rate s from the start, inputs taken at each frame, outputs held between (the host's frame rate, as simulator motion-drive software runs; 0: on every communication step). A communication step must end on each frame or span whole frames; one spanning several advances them as one, from the inputs at its end (docs/motion.md)"),
];

const GROUPS: [Group; 9] = [
    Group::Singles(INPUTS),
    Group::Singles(WASHOUT),
    Group::Singles(RADII),
    Group::Singles(&BASE_ANGLES),
    Group::Singles(&PLATFORM_ANGLES),
    Group::Singles(LIMITS),
    Group::Singles(VESTIBULAR),
    Group::Singles(OUTPUTS),
    Group::Singles(COMPUTER),
];

const TABLE_LEN: usize = table_len(&GROUPS);

const ALL: [Var; TABLE_LEN] = concat_tables(&GROUPS);
static TABLE: [Var; TABLE_LEN] = ALL;
pub const VARIABLES: &[Var] = &TABLE;

/// Six value references `<prefix>1…6`.
macro_rules! six {
    ($p:literal) => {
        vrs_of(
            &ALL,
            [
                concat!($p, "1"),
                concat!($p, "2"),
                concat!($p, "3"),
                concat!($p, "4"),
                concat!($p, "5"),
                concat!($p, "6"),
            ],
        )
    };
}

// --- inputs
pub const F_IN: [u32; 3] = vrs_of(&ALL, ["f_x", "f_y", "f_z"]);
pub const W_IN: [u32; 3] = vrs_of(&ALL, ["w_x", "w_y", "w_z"]);
pub const AIRCRAFT_EULER: [u32; 3] =
    vrs_of(&ALL, ["aircraft_roll", "aircraft_pitch", "aircraft_yaw"]);
/// The first of the nine inputs, which follow each other in the table in this order (checked
/// by [`run_of`]): `f`, `w`, the aircraft's attitude.
pub const FIRST_INPUT: u32 = run_of(
    &ALL,
    [
        "f_x",
        "f_y",
        "f_z",
        "w_x",
        "w_y",
        "w_z",
        "aircraft_roll",
        "aircraft_pitch",
        "aircraft_yaw",
    ],
);

// --- washout
pub const SCALE_TRANS: u32 = vr_of(&ALL, "scale_trans");
pub const SCALE_ROT: u32 = vr_of(&ALL, "scale_rot");
pub const LIMIT_TRANS: u32 = vr_of(&ALL, "limit_trans");
pub const LIMIT_ROT: u32 = vr_of(&ALL, "limit_rot");
pub const HP_TRANS_WN: u32 = vr_of(&ALL, "hp_trans_wn");
pub const HP_TRANS_ZETA: u32 = vr_of(&ALL, "hp_trans_zeta");
pub const HP_TRANS_WB: u32 = vr_of(&ALL, "hp_trans_wb");
pub const LP_TILT_WN: u32 = vr_of(&ALL, "lp_tilt_wn");
pub const LP_TILT_ZETA: u32 = vr_of(&ALL, "lp_tilt_zeta");
pub const TILT_RATE_LIMIT: u32 = vr_of(&ALL, "tilt_rate_limit");
pub const HP_ROT_WN: u32 = vr_of(&ALL, "hp_rot_wn");
pub const HP_ROT_ZETA: u32 = vr_of(&ALL, "hp_rot_zeta");

// --- platform
pub const BASE_RADIUS: u32 = vr_of(&ALL, "base_radius");
pub const PLATFORM_RADIUS: u32 = vr_of(&ALL, "platform_radius");
pub const BASE_ANGLE: [u32; 6] = six!("base_angle_");
pub const PLATFORM_ANGLE: [u32; 6] = six!("platform_angle_");
pub const NEUTRAL_HEIGHT: u32 = vr_of(&ALL, "neutral_height");
pub const LEG_MIN: u32 = vr_of(&ALL, "leg_min");
pub const LEG_MAX: u32 = vr_of(&ALL, "leg_max");
pub const TILT_LIMIT: u32 = vr_of(&ALL, "tilt_limit");

// --- vestibular
pub const CANAL_TAU: u32 = vr_of(&ALL, "canal_tau");
pub const ADAPTATION_TAU: u32 = vr_of(&ALL, "adaptation_tau");
pub const CANAL_THRESHOLD: u32 = vr_of(&ALL, "canal_threshold");
pub const TILT_TAU: u32 = vr_of(&ALL, "tilt_tau");
pub const LEANS_THRESHOLD: u32 = vr_of(&ALL, "leans_threshold");

// --- outputs
pub const POSITION: [u32; 3] = vrs_of(&ALL, ["surge", "sway", "heave"]);
pub const EULER: [u32; 3] = vrs_of(&ALL, ["roll", "pitch", "yaw"]);
pub const LEG: [u32; 6] = six!("leg_");
pub const LEG_RATE: [u32; 6] = six!("leg_rate_");
pub const SATURATED: u32 = vr_of(&ALL, "saturated");
pub const PERCEIVED: [u32; 2] = vrs_of(&ALL, ["perceived_roll", "perceived_pitch"]);
pub const PERCEIVED_AIRCRAFT: [u32; 2] = vrs_of(
    &ALL,
    ["perceived_roll_aircraft", "perceived_pitch_aircraft"],
);
pub const FELT_F: [u32; 3] = vrs_of(&ALL, ["felt_f_x", "felt_f_y", "felt_f_z"]);
pub const FELT_W: [u32; 3] = vrs_of(&ALL, ["felt_w_x", "felt_w_y", "felt_w_z"]);
pub const FELT_F_AIRCRAFT: [u32; 3] = vrs_of(
    &ALL,
    [
        "felt_f_aircraft_x",
        "felt_f_aircraft_y",
        "felt_f_aircraft_z",
    ],
);
pub const FELT_W_AIRCRAFT: [u32; 3] = vrs_of(
    &ALL,
    [
        "felt_w_aircraft_x",
        "felt_w_aircraft_y",
        "felt_w_aircraft_z",
    ],
);
pub const LEANS: u32 = vr_of(&ALL, "leans");
pub const LEANS_PLATFORM: u32 = vr_of(&ALL, "leans_platform");

// --- the motion computer
pub const FRAME_RATE: u32 = vr_of(&ALL, "frame_rate");
