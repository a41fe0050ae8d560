//! The logger callback: what the FMU passes it, and when OK-level messages are sent.

use schuler_tests::{ERROR, Instance, LogRecord, OK, decay, dump, vr, xml};

fn ok_lines(logs: &[LogRecord]) -> Vec<LogRecord> {
    logs.iter().filter(|r| r.status == OK).cloned().collect()
}

#[test]
fn every_line_carries_the_environment_the_name_a_declared_category_and_format_percent_s() {
    let fmu = decay();
    let categories = xml::log_categories(&fmu.xml);
    assert_eq!(
        categories,
        [
            "logEvents",
            "logStatusWarning",
            "logStatusError",
            "logStatusFatal"
        ]
    );
    let inst = Instance::new(&fmu, "logger-arguments");
    inst.init();
    inst.step(0.0, 0.1);
    inst.expect_error(
        inst.set_real(&[vr::K], &[2.0]),
        "fmi2SetReal(k) after init",
        &["\"k\""],
    );
    inst.ok(inst.terminate(), "fmi2Terminate");
    let logs = inst.logs();
    assert!(
        logs.iter().any(|r| r.status == OK),
        "no OK line:\n{}",
        dump(&logs)
    );
    assert!(
        logs.iter().any(|r| r.status == ERROR),
        "no error line:\n{}",
        dump(&logs)
    );
    for r in &logs {
        let fine = r.env == inst.env.env_addr()
            && r.instance.as_deref() == Some(inst.name.as_str())
            && r.format.as_deref() == Some("%s")
            && categories.iter().any(|c| c == r.category())
            && match r.status {
                OK => r.category() == "logEvents",
                ERROR => r.category() == "logStatusError",
                _ => false,
            };
        assert!(
            fine,
            "line {r}\nexpected env {:#x}, instance {:?}, format \"%s\", the category of its \
             status; whole log:\n{}",
            inst.env.env_addr(),
            inst.name,
            dump(&logs)
        );
    }
}

/// The message is an argument of "%s", never a format: a '%' in it arrives unchanged.
#[test]
fn a_percent_sign_in_a_message_is_not_interpreted() {
    let inst = Instance::new(&decay(), "logger-percent");
    inst.enter_init_at(0.0);
    inst.set_string_ok(vr::METHOD, "100%% %d");
    inst.expect_error(
        inst.exit_initialization_mode(),
        "fmi2ExitInitializationMode with method = \"100%% %d\"",
        &["\"100%% %d\""],
    );
}

#[test]
fn ok_messages_are_sent_only_while_logging_is_on() {
    let inst = Instance::quiet(&decay(), "logger-quiet");
    inst.enter_init_at(0.0);
    // Errors reach the importer whatever the setting.
    inst.expect_error(
        inst.terminate(),
        "fmi2Terminate in InitializationMode",
        &["fmi2Terminate"],
    );
    assert!(
        ok_lines(&inst.logs()).is_empty(),
        "OK lines with loggingOn = false:\n{}",
        dump(&inst.logs())
    );
    inst.ok(
        inst.set_debug_logging(true, &[]),
        "fmi2SetDebugLogging(true, 0, NULL)",
    );
    inst.ok(
        inst.exit_initialization_mode(),
        "fmi2ExitInitializationMode",
    );
    let new = inst.new_logs();
    assert!(
        new.iter().any(|r| r.status == OK
            && r.category() == "logEvents"
            && r.message().contains("fmi2ExitInitializationMode")),
        "no OK line after fmi2SetDebugLogging(true):\n{}",
        dump(&new)
    );
    inst.ok(
        inst.set_debug_logging(false, &[]),
        "fmi2SetDebugLogging(false, 0, NULL)",
    );
    inst.step(0.0, 0.1);
    inst.ok(inst.terminate(), "fmi2Terminate");
    let new = inst.new_logs();
    assert!(
        ok_lines(&new).is_empty(),
        "OK lines after logging was switched off:\n{}",
        dump(&new)
    );
}

#[test]
fn instantiating_with_logging_off_sends_no_ok_message() {
    let inst = Instance::quiet(&decay(), "logger-quiet-instantiate");
    inst.init();
    inst.step(0.0, 0.1);
    assert!(inst.logs().is_empty(), "{}", dump(&inst.logs()));
}

#[test]
fn every_declared_category_is_accepted() {
    let fmu = decay();
    let inst = Instance::quiet(&fmu, "logger-categories");
    let categories = xml::log_categories(&fmu.xml);
    let names: Vec<&str> = categories.iter().map(String::as_str).collect();
    for c in &names {
        inst.ok(
            inst.set_debug_logging(true, &[c]),
            &format!("fmi2SetDebugLogging(true, {c})"),
        );
    }
    // Each call above enabled only its own category; naming them all enables them all.
    inst.ok(
        inst.set_debug_logging(true, &names),
        "fmi2SetDebugLogging(true, all)",
    );
    inst.enter_init_at(0.0);
    assert!(
        inst.logs()
            .iter()
            .any(|r| r.status == OK && r.message().contains("fmi2EnterInitializationMode")),
        "logEvents was enabled but no OK line:\n{}",
        dump(&inst.logs())
    );
}

#[test]
fn an_unknown_category_is_refused_and_changes_nothing() {
    let inst = Instance::quiet(&decay(), "logger-unknown-category");
    let s = inst.set_debug_logging(true, &["logEvents", "logNonsense"]);
    inst.expect_error(
        s,
        "fmi2SetDebugLogging(true, logNonsense)",
        &["logNonsense", "logEvents", "logStatusError"],
    );
    // The refused call did not switch logging on, not even for the valid category before it.
    inst.init();
    let new = inst.new_logs();
    assert!(ok_lines(&new).is_empty(), "{}", dump(&new));
}

/// FMI 2.0.4 §2.1.5: "If loggingOn = fmi2True and nCategories > 0, then only debug messages
/// according to the categories argument shall be output."
#[test]
fn logging_on_with_categories_outputs_only_those_categories() {
    let inst = Instance::quiet(&decay(), "logger-only-errors");
    inst.ok(
        inst.set_debug_logging(true, &["logStatusError"]),
        "fmi2SetDebugLogging(true, logStatusError)",
    );
    inst.init();
    let new = inst.new_logs();
    assert!(
        ok_lines(&new).is_empty(),
        "logEvents lines though only logStatusError is on:\n{}",
        dump(&new)
    );
    // The enabled category still gets through.
    inst.expect_error(
        inst.set_real(&[vr::K], &[2.0]),
        "fmi2SetReal(k) after init",
        &["\"k\""],
    );
}

/// FMI 2.0.4 §2.1.5: "If loggingOn = fmi2False and nCategories > 0, then debug messages
/// according to the categories argument shall not be output": the others are unaffected.
#[test]
fn logging_off_for_one_category_keeps_the_others() {
    let inst = Instance::new(&decay(), "logger-off-one");
    inst.ok(
        inst.set_debug_logging(false, &["logStatusWarning"]),
        "fmi2SetDebugLogging(false, logStatusWarning)",
    );
    inst.mark();
    inst.init();
    let new = inst.new_logs();
    assert!(
        new.iter()
            .any(|r| r.status == OK && r.category() == "logEvents"),
        "logEvents went silent though only logStatusWarning was switched off:\n{}",
        dump(&new)
    );
}
