//! Bad inputs and parameters of the INS FMU through its C ABI (issue "IMU/INS FMU", must-show
//! list): what is refused, where (at fmi2Set*, at fmi2ExitInitializationMode, at fmi2DoStep),
//! with which message, and that a refusal loses nothing.

use schuler_tests::coupled::{P, ins};
use schuler_tests::{ERROR, Instance, status_name};

fn vr(name: &str) -> u32 {
    ins().vr(name)
}

/// A logging instance in initialization mode.
fn in_init() -> Instance {
    let i = Instance::new(&ins().fmu, "ins");
    i.enter_init_at(0.0);
    i
}

fn apply(i: &Instance, params: &[P]) {
    for p in params {
        match *p {
            P::R(n, v) => i.set_real_ok(vr(n), v),
            P::S(n, v) => i.set_string_ok(vr(n), v),
            P::B(n, v) => i.set_boolean_ok(vr(n), v),
            P::I(n, v) => i.set_integer_ok(vr(n), v),
        }
    }
}

/// Initialized with `params`.
fn initialized(params: &[P]) -> Instance {
    let i = in_init();
    apply(&i, params);
    i.ok(i.exit_initialization_mode(), "fmi2ExitInitializationMode");
    i
}

/// Steps `n` times at 0.01 s feeding the counters of a body at rest, level, heading north at
/// London (earth rate and a round 9.809 m/s² reaction to gravity).
fn step_at_rest(i: &Instance, t0: f64, n: usize) -> f64 {
    let (lat, g) = (0.899_016_741_506f64, 9.809);
    let w = [7.292_115e-5 * lat.cos(), 0.0, -7.292_115e-5 * lat.sin()];
    let mut t = t0;
    for _ in 0..n {
        let t1 = t + 0.01;
        let vrs: Vec<u32> = ["dtheta_x", "dtheta_y", "dtheta_z", "dvel_z"]
            .map(vr)
            .to_vec();
        i.ok(
            i.set_real(&vrs, &[w[0] * t1, w[1] * t1, w[2] * t1, -g * t1]),
            "fmi2SetReal of the counters",
        );
        i.step(t, 0.01);
        t = t1;
    }
    t
}

fn outputs(i: &Instance) -> Vec<u64> {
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
        "sigma_north",
        "sigma_east",
        "sigma_down",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    i.get_real(&vrs)
        .unwrap_or_else(|s| i.fail(&format!("fmi2GetReal: {}", status_name(s))))
        .into_iter()
        .map(f64::to_bits)
        .collect()
}

/// NaN and ±Inf inputs are refused by fmi2SetReal (the export layer checks every Real before
/// writing any), the input keeps its last value, and the instance steps on.
#[test]
fn non_finite_inputs_are_refused_at_set_and_change_nothing() {
    let i = initialized(&[P::S("imu_grade", "ideal"), P::S("altitude_aiding", "none")]);
    let t = step_at_rest(&i, 0.0, 10);
    let before = i.real(vr("dtheta_x"));
    for (name, bad) in [
        ("dtheta_x", f64::NAN),
        ("dvel_z", f64::INFINITY),
        ("alt_ref", f64::NEG_INFINITY),
        ("w_y", f64::NAN),
    ] {
        i.mark();
        let s = i.set_real(&[vr(name)], &[bad]);
        i.expect_error(
            s,
            &format!("fmi2SetReal({name} = {bad})"),
            &["fmi2SetReal", name, "not a finite number"],
        );
    }
    // A call with one bad value among good ones writes none of them.
    i.mark();
    let s = i.set_real(&[vr("dtheta_x"), vr("dvel_x")], &[1.0, f64::NAN]);
    i.expect_error(s, "fmi2SetReal(dtheta_x = 1, dvel_x = NaN)", &["dvel_x"]);
    assert_eq!(i.real(vr("dtheta_x")).to_bits(), before.to_bits());
    step_at_rest(&i, t, 10);
    // 0.2 s at rest with a round g: the INS has barely moved.
    let alt = i.real(vr("alt"));
    assert!(
        (alt - 10_000.0).abs() < 1e-2,
        "the INS stays put: alt {alt}"
    );
}

/// Values that are finite but whose step increment overflows (rates mode averages
/// ½(w₀ + w₁)h: two 1e308 rates sum to +Inf) are refused at fmi2DoStep by the INS's own check,
/// with fmi2Error.
#[test]
fn an_overflowing_increment_is_refused_at_the_step() {
    let i = in_init();
    apply(
        &i,
        &[P::S("imu_grade", "ideal"), P::S("imu_input", "rates")],
    );
    i.set_real_ok(vr("w_x"), 1e308);
    i.ok(i.exit_initialization_mode(), "fmi2ExitInitializationMode");
    i.mark();
    let s = i.do_step(0.0, 0.01);
    i.expect_error(
        s,
        "fmi2DoStep",
        &["fmi2DoStep", "the IMU inputs are not finite"],
    );
}

/// Negative spreads and time constants are refused at fmi2SetReal with the valid range, and
/// the parameter keeps its value.
#[test]
fn negative_sigmas_and_time_constants_are_refused_with_the_range() {
    let i = in_init();
    for (name, bad, range) in [
        ("accel_bias_sigma", -1.0, "[0, inf]"),
        ("gyro_bias_sigma", -1e-6, "[0, inf]"),
        ("vrw", -0.1, "[0, inf]"),
        ("arw", -0.1, "[0, inf]"),
        ("pos_sigma_n", -1.0, "[0, inf]"),
        ("baro_noise", -1.0, "[0, inf]"),
        ("accel_tau", -1.0, "[0, inf]"),
        ("gyro_tau", -600.0, "[0, inf]"),
        ("covariance_interval", -1.0, "[0, inf]"),
        ("baro_time_constant", 0.5, "[1, 100000]"),
    ] {
        let old = i.real(vr(name));
        i.mark();
        let s = i.set_real(&[vr(name)], &[bad]);
        let line = i.expect_error(
            s,
            &format!("fmi2SetReal({name} = {bad})"),
            &[
                name,
                &format!("value {bad}"),
                "outside the valid range",
                range,
            ],
        );
        eprintln!("{name} = {bad}: {}", line.message());
        assert_eq!(i.real(vr(name)).to_bits(), old.to_bits(), "{name} changed");
    }
    // Still initializes, with the defaults.
    i.ok(i.exit_initialization_mode(), "fmi2ExitInitializationMode");
}

/// An unknown choice is accepted by fmi2SetString (any string is a string) and refused at
/// fmi2ExitInitializationMode with the valid names; after the fix the instance initializes
/// with every other parameter set before the refusal, exactly as if it had been right from
/// the start.
#[test]
fn an_unknown_choice_is_refused_at_initialization_and_the_fix_loses_nothing() {
    let others = [
        P::I("seed", 7),
        P::R("accel_bias_x", 1e-3),
        P::R("gyro_bias_z", 1e-7),
        P::R("att_err_pitch", 2e-4),
        P::R("alt0", 500.0),
        P::R("covariance_interval", 1.0),
    ];
    for (param, bad, good, valid) in [
        (
            "imu_grade",
            "military",
            "tactical",
            "ideal, seed, navigation, tactical, consumer, custom",
        ),
        ("imu_input", "samples", "increments", "increments, rates"),
        ("altitude_aiding", "gps", "none", "baro, none"),
        ("gravity_model", "egm2008", "seed", "wgs84, seed"),
    ] {
        let i = in_init();
        apply(&i, &others);
        i.set_string_ok(vr(param), bad);
        i.mark();
        let s = i.exit_initialization_mode();
        let line = i.expect_error(
            s,
            &format!("fmi2ExitInitializationMode with {param} = {bad:?}"),
            &[param, bad, valid],
        );
        eprintln!("{param} = {bad:?}: {}", line.message());
        // Reading an output would build the model: refused the same way, still in
        // initialization mode.
        i.mark();
        let got = i.get_real(&[vr("lat")]);
        assert_eq!(got, Err(ERROR), "fmi2GetReal(lat) with a bad {param}");
        i.set_string_ok(vr(param), good);
        i.ok(
            i.exit_initialization_mode(),
            "fmi2ExitInitializationMode after the fix",
        );
        let reference = initialized(&[&others[..], &[P::S(param, good)]].concat());
        assert_eq!(outputs(&i), outputs(&reference), "{param}: initial outputs");
        step_at_rest(&i, 0.0, 100);
        step_at_rest(&reference, 0.0, 100);
        assert_eq!(outputs(&i), outputs(&reference), "{param}: after 1 s");
        assert_eq!(i.integer(vr("seed")), 7);
        assert_eq!(i.real(vr("accel_bias_x")), 1e-3);
    }
}

/// Bad parameters are refused in initialization mode too: a NaN latitude at fmi2SetReal, an
/// out-of-range one with its range; neither leaves a trace.
#[test]
fn non_finite_and_out_of_range_initial_states_are_refused_at_set() {
    let i = in_init();
    for (name, bad, needle) in [
        ("lat0", f64::NAN, "not a finite number"),
        ("lat0", 2.0, "outside the valid range"),
        ("alt0", -1000.0, "[-500, 100000]"),
        ("pitch0", f64::INFINITY, "not a finite number"),
    ] {
        i.mark();
        let s = i.set_real(&[vr(name)], &[bad]);
        i.expect_error(s, &format!("fmi2SetReal({name} = {bad})"), &[name, needle]);
    }
    i.ok(i.exit_initialization_mode(), "fmi2ExitInitializationMode");
    assert_eq!(i.real(vr("lat")), 0.899_016_741_506);
}

/// A finite counter whose increment is absurd (1e308 rad in one step: no IMU reports that)
/// passes the export layer's and the INS's finiteness checks, and the mechanization turns it
/// into NaN: today the INS then returns fmi2OK with NaN outputs from that step on. It should
/// refuse the step (fmi2Error, as for a non-finite increment) or at least never report a
/// non-finite state with fmi2OK.
#[test]
fn an_absurd_finite_increment_does_not_give_nan_outputs_with_ok() {
    for (name, bad) in [("dtheta_x", 1e308), ("dvel_x", 1e308)] {
        let i = initialized(&[P::S("imu_grade", "ideal")]);
        i.set_real_ok(vr(name), bad);
        i.mark();
        let mut refused = false;
        for k in 0..2 {
            let s = i.do_step(0.01 * k as f64, 0.01);
            if s != schuler_tests::OK {
                i.expect_error(
                    s,
                    &format!("fmi2DoStep after {name} = {bad:e}"),
                    &["fmi2DoStep"],
                );
                refused = true;
                break;
            }
            let out: Vec<f64> = outputs(&i).into_iter().map(f64::from_bits).collect();
            assert!(
                out.iter().all(|x| x.is_finite()),
                "{name} = {bad:e}: step {k} returned fmi2OK with outputs {out:?}"
            );
        }
        eprintln!("{name} = {bad:e}: refused = {refused}");
    }
}
