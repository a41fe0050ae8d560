//! Bad parameters and impossible missions are refused with a message that says what is wrong,
//! and the instance loses nothing: fixing the parameter initializes it as if it had been
//! right from the start.

mod common;

use common::*;
use fmi_export::state::State;

/// A custom mission with every parameter away from its default.
const CUSTOM: [P<'static>; 8] = [
    P::S("mission", "custom"),
    P::S("gravity_model", "seed"),
    P::R("lat0", 0.5),
    P::R("lon0", 0.1),
    P::R("alt0", 5000.0),
    P::R("v_north0", 100.0),
    P::R("v_east0", 50.0),
    P::R("duration", 100.0),
];

/// Outputs at 0 and 60 s of an instance initialized from `params`.
fn outputs_of(params: &[P]) -> (Out, Out) {
    let mut sim = Sim::new(params);
    (sim.read(), sim.step_to(60.0))
}

fn assert_mentions(message: &str, words: &[&str]) {
    for w in words {
        assert!(
            message.contains(w),
            "message {message:?} does not mention {w:?}"
        );
    }
}

/// `bad` is refused by the set call itself; the instance then initializes exactly as one
/// given `setup` alone.
fn refused_on_set(setup: &[P], bad: &[P], words: &[&str]) {
    let mut inst = instance();
    for p in setup {
        set(&mut inst, *p).unwrap();
    }
    let values_before: Vec<f64> = [
        "lat0", "lon0", "alt0", "v_north0", "v_east0", "v_down0", "duration",
    ]
    .iter()
    .map(|n| inst.values().real(vr(n)))
    .collect();
    let err = match bad {
        [P::R(n, v)] => inst.set_real(&[vr(n)], &[*v]),
        // Several reals in one call: all checked before any is written.
        _ => {
            let names: Vec<u32> = bad
                .iter()
                .map(|p| match p {
                    P::R(n, _) => vr(n),
                    P::S(n, _) => vr(n),
                })
                .collect();
            let vals: Vec<f64> = bad
                .iter()
                .map(|p| if let P::R(_, v) = p { *v } else { 0.0 })
                .collect();
            inst.set_real(&names, &vals)
        }
    }
    .expect_err("the bad value was accepted");
    assert_mentions(&err.message, words);
    let values_after: Vec<f64> = [
        "lat0", "lon0", "alt0", "v_north0", "v_east0", "v_down0", "duration",
    ]
    .iter()
    .map(|n| inst.values().real(vr(n)))
    .collect();
    assert_eq!(values_before, values_after, "a refused set changed a value");
    assert_eq!(inst.state(), State::InitializationMode);
    inst.exit_initialization_mode().unwrap();
    let mut sim = Sim { inst, t: 0.0 };
    let got = (sim.read(), sim.step_to(60.0));
    assert_eq!(got, outputs_of(setup), "the refusal changed the instance");
}

/// `bad` is accepted by the set calls and refused at the end of initialization, which leaves
/// the instance in initialization mode; after `fix` it initializes exactly as one given the
/// fixed parameters from the start.
fn refused_on_exit(setup: &[P], bad: &[P], fix: &[P], words: &[&str]) -> String {
    let mut inst = instance();
    for p in setup.iter().chain(bad) {
        set(&mut inst, *p).unwrap();
    }
    let err = inst
        .exit_initialization_mode()
        .expect_err("the impossible mission was accepted");
    assert_mentions(&err.message, words);
    assert_eq!(inst.state(), State::InitializationMode);
    for p in fix {
        set(&mut inst, *p).unwrap();
    }
    inst.exit_initialization_mode()
        .unwrap_or_else(|e| panic!("still refused after the fix: {}", e.message));
    let mut sim = Sim { inst, t: 0.0 };
    let got = (sim.read(), sim.step_to(60.0));
    let all: Vec<P> = setup.iter().chain(bad).chain(fix).copied().collect();
    assert_eq!(got, outputs_of(&all), "the refusal changed the instance");
    err.message
}

#[test]
fn out_of_range_parameters_are_refused_when_set() {
    // The message names the variable and its declared range.
    refused_on_set(
        &CUSTOM,
        &[P::R("lat0", 2.0)],
        &["lat0", "2", "[-1.5707963267948966, 1.5707963267948966]"],
    );
    refused_on_set(
        &CUSTOM,
        &[P::R("alt0", 200_000.0)],
        &["alt0", "200000", "[-500, 100000]", "m"],
    );
    refused_on_set(
        &CUSTOM,
        &[P::R("v_north0", f64::NAN)],
        &["v_north0", "NaN", "not a finite number"],
    );
    refused_on_set(
        &CUSTOM,
        &[P::R("lon0", -4.0)],
        &["lon0", "[-3.141592653589793, 3.141592653589793]"],
    );
    refused_on_set(
        &CUSTOM,
        &[P::R("duration", -1.0)],
        &["duration", "[0, 10000000]"],
    );
    // One good and one bad value in a single call: neither is written.
    refused_on_set(&CUSTOM, &[P::R("lat0", 0.3), P::R("alt0", 2e5)], &["alt0"]);
}

#[test]
fn a_zero_duration_is_refused_at_initialization() {
    let msg = refused_on_exit(
        &CUSTOM,
        &[P::R("duration", 0.0)],
        &[P::R("duration", 100.0)],
        &["duration", "> 0"],
    );
    println!("{msg}");
}

#[test]
fn unknown_names_are_refused_with_the_valid_ones() {
    let msg = refused_on_exit(
        &CUSTOM,
        &[P::S("mission", "london-paris")],
        &[P::S("mission", "london-glasgow")],
        &[
            "london-paris",
            "london-amsterdam",
            "london-glasgow",
            "custom",
        ],
    );
    println!("{msg}");
    let msg = refused_on_exit(
        &CUSTOM,
        &[P::S("gravity_model", "egm96")],
        &[P::S("gravity_model", "wgs84")],
        &["gravity_model", "egm96", "wgs84", "seed"],
    );
    println!("{msg}");
}

const START: &str = "[start]\nlat_deg = 51.5\nlon_deg = -0.12\nalt = 10000\nv_north = 200\n";

/// Writes `text` as a mission file and checks that initializing with it is refused with
/// `words`, and that the instance then initializes with a good file.
fn refused_file(text: &str, words: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let bad = write_mission(&dir, "bad.toml", text);
    let good = write_mission(
        &dir,
        "good.toml",
        &format!("{START}[[leg]]\ntype = \"cruise\"\nduration = 100\n"),
    );
    let msg = refused_on_exit(
        &CUSTOM,
        &[P::S("mission", &bad)],
        &[P::S("mission", &good)],
        words,
    );
    println!("{msg}");
    msg
}

#[test]
fn a_mission_file_with_a_syntax_error_is_refused_with_line_and_column() {
    // Line 3, "lon_deg = = 2": the second '=' is the 11th character.
    // Errors found while reading the file name it.
    refused_file(
        "[start]\nlat_deg = 51.5\nlon_deg = = 2\nalt = 100\n",
        &["bad.toml", "line 3, column 11"],
    );
    // An unknown key names itself and its place.
    refused_file(
        &format!("{START}[[leg]]\ntype = \"cruise\"\nduratoin = 10\n"),
        &["line 8, column 1", "duratoin"],
    );
}

#[test]
fn impossible_legs_are_refused() {
    // A climb whose rate points away from its target.
    refused_file(
        &format!("{START}[[leg]]\ntype = \"climb\"\nrate = -10\nto_alt = 11000\n"),
        &["leg 1", "to_alt 11000", "other sign", "-10"],
    );
    // A turn shorter than its roll-in plus roll-out.
    refused_file(
        &format!("{START}[[leg]]\ntype = \"turn\"\nbank_deg = 20\nduration = 8\nroll_time = 5\n"),
        &["leg 1", "turn", "shorter", "5 s"],
    );
    // A great circle that does not start along the current course (north, but the
    // destination is due east).
    refused_file(
        &format!("{START}[[leg]]\ntype = \"great_circle\"\nto_lat_deg = 51.5\nto_lon_deg = 3\n"),
        &["leg 1", "does not point along the geodesic"],
    );
    // The same destination after a cruise is as wrong on leg 2.
    refused_file(
        &format!(
            "{START}[[leg]]\ntype = \"cruise\"\nduration = 10\n[[leg]]\ntype = \"great_circle\"\nto_lat_deg = 51.5\nto_lon_deg = 3\n"
        ),
        &["leg 2", "geodesic"],
    );
    // Climbing out of the valid altitudes [-500, 100000] m: by a target, by a duration, and
    // descending through the bottom.
    refused_file(
        &format!("{START}[[leg]]\ntype = \"climb\"\nrate = 50\nto_alt = 150000\n"),
        &["to_alt", "150000", "[-500, 100000]"],
    );
    refused_file(
        &format!("{START}[[leg]]\ntype = \"climb\"\nrate = 100\nduration = 1000\n"),
        &["leg 1", "leaves the valid altitude range"],
    );
    refused_file(
        &format!("{START}[[leg]]\ntype = \"climb\"\nrate = -50\nduration = 300\n"),
        &["leg 1", "leaves the valid altitude range"],
    );
    refused_file(
        "[start]\nlat_deg = 51.5\nlon_deg = 0\nalt = 200000\nv_north = 200\n[[leg]]\ntype = \"cruise\"\nduration = 10\n",
        &["start altitude", "200000", "[-500, 100000]"],
    );
    // A bank beyond 80°, and a mission with no legs.
    refused_file(
        &format!("{START}[[leg]]\ntype = \"turn\"\nbank_deg = 85\nheading_change_deg = 90\n"),
        &["leg 1", "bank"],
    );
    refused_file(START, &["at least one [[leg]]"]);
}

#[test]
fn a_missing_mission_file_is_an_unknown_mission() {
    let msg = refused_on_exit(
        &CUSTOM,
        &[P::S("mission", "/nonexistent/flight.toml")],
        &[P::S("mission", "custom")],
        &["/nonexistent/flight.toml", "london-amsterdam"],
    );
    println!("{msg}");
}

/// A turn right (bank +25°) asked to change the heading by −90° (to the left) is
/// contradictory: either refuse it, naming heading_change, or turn left by 90°. Today the
/// sign of heading_change is dropped (`change.abs()` in trajectory.rs `phases`, Leg::Turn)
/// and the flight turns right to 090°.
#[test]
fn a_heading_change_against_the_bank_is_not_silently_reversed() {
    let dir = tempfile::tempdir().unwrap();
    let path = write_mission(
        &dir,
        "turn.toml",
        &format!("{START}[[leg]]\ntype = \"turn\"\nbank_deg = 25\nheading_change_deg = -90\n"),
    );
    let mut inst = instance();
    set(&mut inst, P::S("mission", &path)).unwrap();
    match inst.exit_initialization_mode() {
        Err(e) => assert_mentions(&e.message, &["heading_change"]),
        Ok(()) => {
            let mut sim = Sim { inst, t: 0.0 };
            let mut last = sim.read();
            while let Ok(o) = sim.try_step_to(sim.t + 1.0) {
                last = o;
            }
            // Started north (0°): a 90° turn to the left ends at −90°. The last whole second
            // may fall before the end of the roll-out, which turns by < 1e-3 rad in its final
            // second (the rate is blended to 0 by a cosine).
            assert!(
                (last.yaw() + std::f64::consts::FRAC_PI_2).abs() < 1e-3,
                "final heading {}°",
                last.yaw().to_degrees()
            );
        }
    }
}
