//! The truth-flight FMU (modelIdentifier `truth`): the true flight over a rotating WGS-84
//! earth — position, NED velocity, attitude — and the signals a perfect strapdown IMU on it
//! would measure: specific force and angular rate in the body frame, and their increments.
//!
//! The mission is flown once at initialization ([`build::build`]); each step then only
//! evaluates the flight at the new time.
//!
//! It must not know the INS, the master or any file format but its own mission files; FMI is
//! the export layer's (`fmi-export`, `fmi2-export`, `fmi3-export`).

pub mod build;
pub mod cheb;
pub mod mission;
pub mod ranges;
pub mod track;
pub mod trajectory;

use std::f64::consts::{FRAC_PI_2, PI};

use fmi_export::{Context, Done, Experiment, Failure, Model, Values, Var, vr_of};
use schuler_nav::gravity::GravityModel;
use serde::{Deserialize, Serialize};

use mission::{LONDON, LONDON_AMSTERDAM, Mission, SEED_ALT, SEED_DURATION};
use trajectory::{Sample, Trajectory, group};

const VARIABLES: &[Var] = &[
    Var::param_string("mission", "london-amsterdam").describe(
        "london-amsterdam, london-glasgow (seed Tables 1-2), long-haul (London-Singapore great \
         circle, 14 h), transpolar (Svalbard across the North Pole, 4 h), custom (the \
         parameters below), the path of a TOML mission file (legs or waypoints), or of a \
         recorded track (.csv: time,lat_deg,lon_deg,alt)",
    ),
    Var::param_string("gravity_model", "wgs84")
        .describe("wgs84 (Somigliana with height terms) or seed (seed eqs. 1-2)"),
    Var::param("lat0", LONDON.0)
        .angle()
        .range(-FRAC_PI_2, FRAC_PI_2)
        .describe("custom mission: start latitude"),
    Var::param("lon0", LONDON.1)
        .angle()
        .range(-PI, PI)
        .describe("custom mission: start longitude"),
    Var::param("alt0", SEED_ALT)
        .unit("m")
        .range(-500.0, 100_000.0)
        .describe("custom mission: start height above the ellipsoid"),
    Var::param("v_north0", LONDON_AMSTERDAM.0)
        .unit("m/s")
        .range(-2000.0, 2000.0)
        .describe("custom mission: constant north velocity"),
    Var::param("v_east0", LONDON_AMSTERDAM.1)
        .unit("m/s")
        .range(-2000.0, 2000.0)
        .describe("custom mission: constant east velocity"),
    Var::param("v_down0", 0.0)
        .unit("m/s")
        .range(-2000.0, 2000.0)
        .describe("custom mission: constant down velocity"),
    Var::param("duration", SEED_DURATION)
        .unit("s")
        .range(0.0, 1e7)
        .describe("custom mission: flight time, > 0"),
    Var::output("lat").angle().describe("Geodetic latitude"),
    Var::output("lon")
        .angle()
        .describe("Longitude, in (-pi, pi]"),
    Var::output("alt")
        .unit("m")
        .describe("Height above the WGS-84 ellipsoid"),
    Var::output("v_north")
        .unit("m/s")
        .describe("Velocity w.r.t. the earth, north"),
    Var::output("v_east")
        .unit("m/s")
        .describe("Velocity w.r.t. the earth, east"),
    Var::output("v_down")
        .unit("m/s")
        .describe("Velocity w.r.t. the earth, down"),
    Var::output("roll")
        .angle()
        .describe("3-2-1 Euler roll of body FRD w.r.t. NED"),
    Var::output("pitch")
        .angle()
        .describe("3-2-1 Euler pitch of body FRD w.r.t. NED"),
    Var::output("yaw")
        .angle()
        .describe("3-2-1 Euler yaw (heading) of body FRD w.r.t. NED"),
    Var::output("f_x")
        .unit("m/s2")
        .describe("True specific force, body x"),
    Var::output("f_y")
        .unit("m/s2")
        .describe("True specific force, body y"),
    Var::output("f_z")
        .unit("m/s2")
        .describe("True specific force, body z"),
    Var::output("w_x")
        .unit("rad/s")
        .describe("True angular rate w.r.t. inertial space, body x"),
    Var::output("w_y")
        .unit("rad/s")
        .describe("True angular rate w.r.t. inertial space, body y"),
    Var::output("w_z")
        .unit("rad/s")
        .describe("True angular rate w.r.t. inertial space, body z"),
    Var::output("dtheta_x")
        .unit("rad")
        .describe("Angle increment since the start: integral of w_x"),
    Var::output("dtheta_y")
        .unit("rad")
        .describe("Angle increment since the start: integral of w_y"),
    Var::output("dtheta_z")
        .unit("rad")
        .describe("Angle increment since the start: integral of w_z"),
    Var::output("dvel_x")
        .unit("m/s")
        .describe("Velocity increment since the start: integral of f_x"),
    Var::output("dvel_y")
        .unit("m/s")
        .describe("Velocity increment since the start: integral of f_y"),
    Var::output("dvel_z")
        .unit("m/s")
        .describe("Velocity increment since the start: integral of f_z"),
    Var::output("lat_rate")
        .unit("rad/s")
        .describe("dlat/dt = v_N/(R_N+h)"),
    Var::output("lon_rate")
        .unit("rad/s")
        .describe("dlon/dt = v_E/((R_E+h) cos lat)"),
    Var::output("w_in_n")
        .unit("rad/s")
        .describe("Angular rate of NED w.r.t. inertial, north"),
    Var::output("w_in_e")
        .unit("rad/s")
        .describe("Angular rate of NED w.r.t. inertial, east"),
    Var::output("w_in_d")
        .unit("rad/s")
        .describe("Angular rate of NED w.r.t. inertial, down"),
    Var::output("gravity")
        .unit("m/s2")
        .describe("Magnitude of local gravity"),
    // Appended after the outputs so that every earlier value reference stays.
    Var::calculated("mission_end")
        .unit("s")
        .describe("When the mission ends: the last time a run can step to (its default stop time)"),
    // Added by issue 16, after everything before it for the same reason.
    Var::output("q0")
        .unit("1")
        .describe("Attitude quaternion of body FRD w.r.t. NED (Hamilton), scalar part"),
    Var::output("q1")
        .unit("1")
        .describe("Attitude quaternion of body FRD w.r.t. NED, x part"),
    Var::output("q2")
        .unit("1")
        .describe("Attitude quaternion of body FRD w.r.t. NED, y part"),
    Var::output("q3")
        .unit("1")
        .describe("Attitude quaternion of body FRD w.r.t. NED, z part"),
    // The recorded track's fit residual (issue 16), appended for the same reason.
    Var::calculated("track_rms_horizontal")
        .unit("m")
        .describe("Recorded track: RMS horizontal distance of the samples from the fitted path at their times (0 for other missions)"),
    Var::calculated("track_max_horizontal")
        .unit("m")
        .describe("Recorded track: largest horizontal distance of a sample from the fitted path (0 for other missions)"),
    Var::calculated("track_rms_vertical")
        .unit("m")
        .describe("Recorded track: RMS vertical distance of the samples from the fitted path (0 for other missions)"),
    Var::calculated("track_max_vertical")
        .unit("m")
        .describe("Recorded track: largest vertical distance of a sample from the fitted path (0 for other missions)"),
];

const MISSION: u32 = vr_of(VARIABLES, "mission");
const GRAVITY_MODEL: u32 = vr_of(VARIABLES, "gravity_model");
const LAT0: u32 = vr_of(VARIABLES, "lat0");
const LON0: u32 = vr_of(VARIABLES, "lon0");
const ALT0: u32 = vr_of(VARIABLES, "alt0");
const V_NORTH0: u32 = vr_of(VARIABLES, "v_north0");
const V_EAST0: u32 = vr_of(VARIABLES, "v_east0");
const V_DOWN0: u32 = vr_of(VARIABLES, "v_down0");
const DURATION: u32 = vr_of(VARIABLES, "duration");
const MISSION_END: u32 = vr_of(VARIABLES, "mission_end");
/// `track_rms_horizontal`, `track_max_horizontal`, `track_rms_vertical`, `track_max_vertical`.
const TRACK_RESIDUAL: u32 = vr_of(VARIABLES, "track_rms_horizontal");
/// The outputs are contiguous in the table, in the order [`write`] fills them.
const FIRST_OUTPUT: u32 = vr_of(VARIABLES, "lat");

/// Time past the mission end that a master's rounding may ask for.
const END_TOLERANCE: f64 = 1e-6;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Truth {
    trajectory: Trajectory,
    /// The time the outputs are for, and the [`group`]s of them already written there.
    t: f64,
    fresh: u8,
}

/// The value references `first..end` of each [`group`]'s outputs, in table order: contiguous
/// within a group; between the navigation group and the quaternion sits `mission_end`.
const GROUPS: [(u32, u32); group::COUNT] = [
    (FIRST_OUTPUT, vr_of(VARIABLES, "alt")),
    (vr_of(VARIABLES, "alt"), vr_of(VARIABLES, "v_north")),
    (vr_of(VARIABLES, "v_north"), vr_of(VARIABLES, "roll")),
    (vr_of(VARIABLES, "roll"), vr_of(VARIABLES, "f_x")),
    (vr_of(VARIABLES, "f_x"), vr_of(VARIABLES, "dtheta_x")),
    (vr_of(VARIABLES, "dtheta_x"), vr_of(VARIABLES, "lat_rate")),
    (
        vr_of(VARIABLES, "lat_rate"),
        vr_of(VARIABLES, "gravity") + 1,
    ),
    (vr_of(VARIABLES, "q0"), vr_of(VARIABLES, "q3") + 1),
];
/// The value references from the first output to the last (`mission_end` among them).
const OUTPUT_COUNT: usize = (GROUPS[group::COUNT - 1].1 - FIRST_OUTPUT) as usize;

/// Resolves the `mission` parameter.
pub fn mission_from(values: &Values, ctx: &Context) -> Result<Mission, String> {
    let name = values.string(MISSION);
    if let Some(m) = Mission::built_in(name) {
        return Ok(m);
    }
    if name == "custom" {
        let duration = values.real(DURATION);
        if duration.is_nan() || duration <= 0.0 {
            return Err(format!(
                "parameter \"duration\" = {duration} s: must be > 0 (valid range (0, 1e7] s)"
            ));
        }
        return Ok(Mission::constant_velocity(
            values.real(LAT0),
            values.real(LON0),
            values.real(ALT0),
            [
                values.real(V_NORTH0),
                values.real(V_EAST0),
                values.real(V_DOWN0),
            ],
            duration,
        ));
    }
    let path = std::path::Path::new(name);
    let candidates = [
        Some(path.to_path_buf()),
        ctx.resources.map(|r| r.join(path)),
    ];
    let Some(file) = candidates.into_iter().flatten().find(|p| p.is_file()) else {
        return Err(format!(
            "parameter \"mission\": unknown mission \"{name}\" (valid: {}, the path of a \
             TOML mission file, or of a recorded track .csv)",
            mission::BUILT_IN.join(", ")
        ));
    };
    let text = std::fs::read_to_string(&file)
        .map_err(|e| format!("parameter \"mission\": cannot read {}: {e}", file.display()))?;
    if file
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("csv"))
    {
        return Mission::from_track_csv(&text)
            .map_err(|e| format!("recorded track {}: {e}", file.display()));
    }
    Mission::from_toml(&text).map_err(|e| format!("mission file {}: {e}", file.display()))
}

/// The [`group`] bit of each output, counted from `lat`.
const GROUP_OF: [u8; OUTPUT_COUNT] = {
    let mut t = [0; OUTPUT_COUNT];
    let mut g = 0;
    while g < group::COUNT {
        let mut vr = GROUPS[g].0;
        while vr < GROUPS[g].1 {
            t[(vr - FIRST_OUTPUT) as usize] = 1 << g;
            vr += 1;
        }
        g += 1;
    }
    t
};

/// Writes the outputs of `groups`.
fn write(values: &mut Values, s: &Sample, groups: u8) {
    let mut put = |group: u8, xs: &[f64]| {
        if groups & group != 0 {
            let g = group.trailing_zeros() as usize;
            debug_assert_eq!(xs.len() as u32, GROUPS[g].1 - GROUPS[g].0);
            values.set_real_run(GROUPS[g].0, xs);
        }
    };
    let ([f1, f2, f3], [w1, w2, w3]) = (s.f_b, s.w_b);
    let ([a1, a2, a3], [v1, v2, v3]) = (s.dtheta, s.dvel);
    let [n, e, d] = s.w_in_n;
    put(group::POSITION, &[s.lat, s.lon]);
    put(group::ALTITUDE, &[s.alt]);
    put(group::VELOCITY, &s.v_n);
    put(group::ATTITUDE, &s.euler);
    put(group::RATES, &[f1, f2, f3, w1, w2, w3]);
    put(group::INCREMENTS, &[a1, a2, a3, v1, v2, v3]);
    put(
        group::NAVIGATION,
        &[s.lat_rate, s.lon_rate, n, e, d, s.gravity],
    );
    put(group::QUATERNION, &s.q);
}

impl Model for Truth {
    const MODEL_NAME: &'static str = "SchulerTruth";
    const MODEL_IDENTIFIER: &'static str = "truth";
    const DESCRIPTION: &'static str =
        "True flight over a rotating WGS-84 earth and the exact signals of a perfect strapdown IMU";
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const VARIABLES: &'static [Var] = VARIABLES;
    const DEFAULT_EXPERIMENT: Experiment = Experiment {
        start_time: 0.0,
        stop_time: SEED_DURATION,
        step_size: 0.01,
    };
    /// No inputs.
    const DIRECT_FEEDTHROUGH: bool = false;
    const SOURCES: &'static [&'static str] = &[
        "Seed report (../shared/seed/): missions of Tables 1-2; gravity_model = \"seed\": eqs. 1-2",
        "WGS-84 (NIMA TR8350.2): ellipsoid, Somigliana normal gravity with height terms",
        "Vincenty (1975), Direct and inverse solutions of geodesics on the ellipsoid, Survey Review 23(176): great-circle legs",
        "Groves, Principles of GNSS, Inertial, and Multisensor Integrated Navigation Systems, 2nd ed.: eqs. 2.56, 5.36 (IMU signals), §2.4 (gravity), §5.4 (position rates)",
        "Flight attitude: yaw along the ground track, pitch the flight-path angle, roll tan φ = V ψ̇ / g (coordinated turn)",
    ];

    fn initialize(ctx: &Context, values: &mut Values) -> Result<Self, Failure> {
        let gravity: GravityModel = values
            .string(GRAVITY_MODEL)
            .parse()
            .map_err(|e| format!("parameter \"gravity_model\": {e}"))?;
        let mission = mission_from(values, ctx)?;
        let mut trajectory = build::build(&mission, gravity)
            .map_err(|e| format!("mission \"{}\": {e}", values.string(MISSION)))?;
        if ctx.start_time != 0.0 {
            return Err(format!(
                "the mission starts at t = 0; startTime {} is not supported",
                ctx.start_time
            )
            .into());
        }
        write(values, &trajectory.sample(0.0), group::ALL);
        values.set_real(MISSION_END, trajectory.end_time());
        let r = mission
            .track
            .as_ref()
            .map(|t| t.residual)
            .unwrap_or_default();
        for (k, x) in [
            r.rms_horizontal,
            r.max_horizontal,
            r.rms_vertical,
            r.max_vertical,
        ]
        .into_iter()
        .enumerate()
        {
            values.set_real(TRACK_RESIDUAL + k as u32, x);
        }
        Ok(Truth {
            trajectory,
            t: 0.0,
            fresh: group::ALL,
        })
    }

    fn do_step(&mut self, _values: &mut Values, t: f64, h: f64) -> Result<Done, Failure> {
        let end = self.trajectory.end_time();
        let t1 = t + h;
        if t1 > end + END_TOLERANCE {
            return Err(format!("the mission ends at t = {end} s; cannot step to {t1} s").into());
        }
        self.t = t1.min(end);
        self.fresh = 0;
        Ok(Done::Ok)
    }

    /// The trajectory's [`group`] of an output (see `GROUPS`).
    fn output_group(vr: u32) -> u32 {
        GROUP_OF
            .get(vr.wrapping_sub(FIRST_OUTPUT) as usize)
            .map_or(0, |&g| u32::from(g))
    }

    /// Only the groups read are evaluated: a master feeding an INS reads the increments and
    /// the altitude, seven of the 28 series.
    fn refresh_outputs(&mut self, values: &mut Values, groups: u32) -> bool {
        // Every group fits in the bits of a u8 (`group::ALL`).
        let due = groups as u8 & !self.fresh;
        if due != 0 {
            let mut sample = Sample::default();
            self.trajectory.sample_groups(self.t, due, &mut sample);
            write(values, &sample, due);
            self.fresh |= due;
        }
        self.fresh == group::ALL
    }
}

fmi2_export::export_fmu!(Truth);
fmi3_export::export_fmu3!(Truth);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_outputs_are_contiguous_in_write_order() {
        // In table order from `lat`: the seed's outputs, the mission's end (computed at
        // initialization, no output), the quaternion appended by issue 16.
        let names = [
            "lat",
            "lon",
            "alt",
            "v_north",
            "v_east",
            "v_down",
            "roll",
            "pitch",
            "yaw",
            "f_x",
            "f_y",
            "f_z",
            "w_x",
            "w_y",
            "w_z",
            "dtheta_x",
            "dtheta_y",
            "dtheta_z",
            "dvel_x",
            "dvel_y",
            "dvel_z",
            "lat_rate",
            "lon_rate",
            "w_in_n",
            "w_in_e",
            "w_in_d",
            "gravity",
            "mission_end",
            "q0",
            "q1",
            "q2",
            "q3",
        ];
        for (i, n) in names.iter().enumerate() {
            assert_eq!(VARIABLES[FIRST_OUTPUT as usize + i].name, *n);
        }
        assert_eq!(OUTPUT_COUNT, names.len());
        // After them the track's residual, in the order `initialize` writes it.
        let residual = [
            "track_rms_horizontal",
            "track_max_horizontal",
            "track_rms_vertical",
            "track_max_vertical",
        ];
        for (k, n) in residual.iter().enumerate() {
            assert_eq!(VARIABLES[(TRACK_RESIDUAL as usize) + k].name, *n);
        }
        assert_eq!(TRACK_RESIDUAL as usize, FIRST_OUTPUT as usize + names.len());
        assert_eq!(VARIABLES.len(), TRACK_RESIDUAL as usize + residual.len());
        let group = |name: &str| GROUP_OF[names.iter().position(|n| *n == name).unwrap()];
        assert_eq!(group("lon"), group::POSITION);
        assert_eq!(group("alt"), group::ALTITUDE);
        assert_eq!(group("v_north"), group::VELOCITY);
        assert_eq!(group("yaw"), group::ATTITUDE);
        assert_eq!(group("w_z"), group::RATES);
        assert_eq!(group("dtheta_x"), group::INCREMENTS);
        assert_eq!(group("dvel_z"), group::INCREMENTS);
        assert_eq!(group("lat_rate"), group::NAVIGATION);
        assert_eq!(group("gravity"), group::NAVIGATION);
        assert_eq!(group("mission_end"), 0);
        assert_eq!(group("q0"), group::QUATERNION);
        assert_eq!(group("q3"), group::QUATERNION);
    }
}

#[cfg(test)]
mod description {
    #[test]
    fn the_model_description_is_valid() {
        fmi2_export::model_description_xml::<super::Truth>().unwrap();
    }
}
