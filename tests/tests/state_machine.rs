//! The FMI 2.0 Co-Simulation state machine (FMI 2.0.4 §4.2.4): each illegal call returns
//! fmi2Error and says so in the log; the legal sequence works from start to end.

use schuler_tests::{Instance, OK, decay, dump, status_name, vr};

const H: f64 = 0.01;

#[test]
fn do_step_before_initialization_is_refused() {
    let inst = Instance::new(&decay(), "dostep-before-init");
    inst.expect_error(
        inst.do_step(0.0, H),
        "fmi2DoStep in Instantiated",
        &["fmi2DoStep", "Instantiated"],
    );
    inst.enter_init_at(0.0);
    inst.expect_error(
        inst.do_step(0.0, H),
        "fmi2DoStep in InitializationMode",
        &["fmi2DoStep", "InitializationMode"],
    );
}

#[test]
fn exit_initialization_mode_before_enter_is_refused() {
    let inst = Instance::new(&decay(), "exit-before-enter");
    inst.ok(inst.setup_experiment(0.0, None), "fmi2SetupExperiment");
    inst.expect_error(
        inst.exit_initialization_mode(),
        "fmi2ExitInitializationMode in Instantiated",
        &["fmi2ExitInitializationMode"],
    );
}

#[test]
fn enter_initialization_mode_twice_is_refused() {
    let inst = Instance::new(&decay(), "enter-twice");
    inst.enter_init_at(0.0);
    inst.expect_error(
        inst.enter_initialization_mode(),
        "second fmi2EnterInitializationMode",
        &["fmi2EnterInitializationMode", "InitializationMode"],
    );
    // Still in initialization mode: exiting works.
    inst.ok(
        inst.exit_initialization_mode(),
        "fmi2ExitInitializationMode",
    );
}

#[test]
fn setup_experiment_after_enter_initialization_mode_is_refused() {
    let inst = Instance::new(&decay(), "setup-after-enter");
    inst.enter_init_at(0.0);
    inst.expect_error(
        inst.setup_experiment(0.0, None),
        "fmi2SetupExperiment in InitializationMode",
        &["fmi2SetupExperiment"],
    );
    inst.ok(
        inst.exit_initialization_mode(),
        "fmi2ExitInitializationMode",
    );
    inst.expect_error(
        inst.setup_experiment(0.0, None),
        "fmi2SetupExperiment in StepComplete",
        &["fmi2SetupExperiment"],
    );
}

#[test]
fn get_real_in_instantiated_is_refused() {
    let inst = Instance::new(&decay(), "getreal-instantiated");
    let status = inst.get_real(&[vr::K]).err().unwrap_or(OK);
    inst.expect_error(
        status,
        "fmi2GetReal in Instantiated",
        &["fmi2GetReal", "Instantiated"],
    );
}

#[test]
fn set_real_of_a_fixed_parameter_after_initialization_is_refused() {
    let inst = Instance::new(&decay(), "set-fixed-after-init");
    inst.init();
    inst.expect_error(
        inst.set_real(&[vr::K], &[0.5]),
        "fmi2SetReal(k) in StepComplete",
        &["fmi2SetReal", "\"k\""],
    );
    assert_eq!(inst.real(vr::K), 1.0, "the refused value was written");
    // An input and a tunable parameter may be set.
    inst.set_real_ok(vr::U, 0.5);
    inst.set_boolean_ok(vr::FROZEN, true);
}

#[test]
fn terminate_before_initialization_is_refused() {
    let inst = Instance::new(&decay(), "terminate-before-init");
    inst.expect_error(
        inst.terminate(),
        "fmi2Terminate in Instantiated",
        &["fmi2Terminate"],
    );
}

#[test]
fn do_step_after_terminate_is_refused() {
    let inst = Instance::new(&decay(), "dostep-after-terminate");
    inst.init();
    inst.step(0.0, H);
    inst.ok(inst.terminate(), "fmi2Terminate");
    inst.expect_error(
        inst.do_step(H, H),
        "fmi2DoStep in Terminated",
        &["fmi2DoStep", "Terminated"],
    );
    // Outputs stay readable after terminate.
    assert_eq!(inst.integer(vr::STEPS), 1);
}

#[test]
fn the_legal_sequence_works() {
    let inst = Instance::new(&decay(), "legal-sequence");
    inst.ok(inst.setup_experiment(0.0, Some(1.0)), "fmi2SetupExperiment");
    // Parameters and inputs may be set before and in initialization mode.
    inst.set_real_ok(vr::K, 2.0);
    inst.ok(
        inst.enter_initialization_mode(),
        "fmi2EnterInitializationMode",
    );
    inst.set_real_ok(vr::X0, 3.0);
    // Outputs read in initialization mode follow the parameters set so far.
    assert_eq!(inst.real(vr::X), 3.0);
    inst.ok(
        inst.exit_initialization_mode(),
        "fmi2ExitInitializationMode",
    );
    let mut t = 0.0;
    for i in 0..100 {
        inst.step(t, H);
        t = f64::from(i + 1) * H;
    }
    assert_eq!(inst.integer(vr::STEPS), 100);
    let t_last = inst
        .last_successful_time()
        .unwrap_or_else(|s| inst.fail(status_name(s)));
    assert!((t_last - 1.0).abs() < 1e-12, "{t_last}");
    inst.ok(inst.terminate(), "fmi2Terminate");
    let errors: Vec<_> = inst.logs().into_iter().filter(|r| r.status != OK).collect();
    assert!(errors.is_empty(), "{}", dump(&errors));
    // Freed by Drop: fmi2FreeInstance after fmi2Terminate.
}
