//! fmi2DoStep's arguments: the step size must be positive and finite, and the communication
//! point must be the instance's time, up to the rounding of a master's `t += h`.

use schuler_tests::{Instance, decay, status_name, vr};

fn initialized(prefix: &str) -> Instance {
    let inst = Instance::new(&decay(), prefix);
    inst.init();
    inst
}

/// Time and step count, which a refused step must leave alone.
fn progress(inst: &Instance) -> (f64, i32) {
    let t = inst
        .last_successful_time()
        .unwrap_or_else(|s| inst.fail(&format!("fmi2GetRealStatus: {}", status_name(s))));
    (t, inst.integer(vr::STEPS))
}

#[test]
fn a_communication_point_drifted_by_1e_12_is_accepted() {
    let inst = initialized("dostep-drift");
    let h = 0.1;
    inst.step(0.0, h);
    inst.step(h + 1e-12, h);
    inst.step(2.0 * h - 1e-12, h);
    assert_eq!(inst.integer(vr::STEPS), 3);
    // The master's accumulated `t += h`, as most masters compute it.
    let mut t = 3.0 * h;
    for _ in 0..1000 {
        inst.step(t, h);
        t += h;
    }
    assert_eq!(inst.integer(vr::STEPS), 1003);
}

#[test]
fn a_zero_step_size_is_refused() {
    let inst = initialized("dostep-zero");
    inst.step(0.0, 0.1);
    let before = progress(&inst);
    inst.expect_error(
        inst.do_step(0.1, 0.0),
        "fmi2DoStep(h = 0)",
        &["fmi2DoStep", "communicationStepSize"],
    );
    assert_eq!(progress(&inst), before);
    // Refused, not broken: the next valid step works.
    inst.step(0.1, 0.1);
}

#[test]
fn a_negative_step_size_is_refused() {
    let inst = initialized("dostep-negative");
    let before = progress(&inst);
    inst.expect_error(
        inst.do_step(0.0, -0.1),
        "fmi2DoStep(h = -0.1)",
        &["communicationStepSize", "-0.1"],
    );
    assert_eq!(progress(&inst), before);
    inst.step(0.0, 0.1);
}

#[test]
fn a_nan_step_size_or_communication_point_is_refused() {
    let inst = initialized("dostep-nan");
    let before = progress(&inst);
    inst.expect_error(
        inst.do_step(0.0, f64::NAN),
        "fmi2DoStep(h = NaN)",
        &["communicationStepSize", "NaN"],
    );
    inst.expect_error(
        inst.do_step(0.0, f64::INFINITY),
        "fmi2DoStep(h = inf)",
        &["communicationStepSize"],
    );
    inst.expect_error(
        inst.do_step(f64::NAN, 0.1),
        "fmi2DoStep(t = NaN)",
        &["currentCommunicationPoint"],
    );
    assert_eq!(progress(&inst), before);
    inst.step(0.0, 0.1);
}

#[test]
fn a_wrong_communication_point_is_refused() {
    let inst = initialized("dostep-wrong-t");
    let h = 0.1;
    inst.step(0.0, h);
    let before = progress(&inst);
    inst.expect_error(
        inst.do_step(h + 0.5, h),
        "fmi2DoStep(t + 0.5)",
        &["currentCommunicationPoint", "0.6"],
    );
    inst.expect_error(
        inst.do_step(0.0, h),
        "fmi2DoStep(t - h)",
        &["currentCommunicationPoint"],
    );
    assert_eq!(progress(&inst), before);
    inst.step(h, h);
}
