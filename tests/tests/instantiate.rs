//! fmi2Instantiate: what it refuses (returning NULL and saying why where it can), what it
//! copies, and the forms of fmuResourceLocation it understands.

use std::ffi::CString;

use fmi_sys::fmi2::{self as sys, fmi2CallbackFunctions};
use schuler_tests::{ERROR, Env, Instance, LogRecord, OK, Options, decay, dump, unique_name};

/// Asserts a refusal left exactly the kind of line an importer needs: fmi2Error, category
/// logStatusError, format "%s", the instance name given, and every one of `needles`.
#[track_caller]
fn assert_refusal_logged(logs: &[LogRecord], name: &str, needles: &[&str]) {
    let found = logs.iter().any(|r| {
        r.status == ERROR
            && r.category() == "logStatusError"
            && r.format.as_deref() == Some("%s")
            && r.instance() == name
            && needles.iter().all(|n| r.message().contains(n))
    });
    assert!(
        found,
        "no fmi2Error line for instance {name:?} containing {needles:?}; log:\n{}",
        dump(logs)
    );
}

#[test]
fn a_wrong_guid_is_refused_and_logged() {
    let fmu = decay();
    let mut o = Options::new("wrong-guid");
    let bogus = "{00000000-0000-0000-0000-000000000000}";
    o.guid = Some(bogus.to_owned());
    let name = o.name.clone();
    let logs = Instance::try_with(&fmu, o)
        .err()
        .expect("a wrong GUID must be refused");
    assert_refusal_logged(&logs, &name, &["fmuGUID", bogus, &fmu.guid]);
}

#[test]
fn model_exchange_is_refused_and_logged() {
    let fmu = decay();
    let mut o = Options::new("model-exchange");
    o.fmu_type = sys::fmi2Type_fmi2ModelExchange;
    let name = o.name.clone();
    let logs = Instance::try_with(&fmu, o)
        .err()
        .expect("ModelExchange must be refused");
    assert_refusal_logged(&logs, &name, &["fmi2CoSimulation"]);
}

/// Calls fmi2Instantiate with the given name pointer and callbacks, the right GUID otherwise.
fn instantiate_raw(
    name: *const std::ffi::c_char,
    functions: *const fmi2CallbackFunctions,
) -> sys::fmi2Component {
    let fmu = decay();
    let guid = CString::new(fmu.guid.clone()).unwrap();
    // SAFETY: `name` and `functions` are NULL or valid (the callers' choice, to test NULL);
    // the GUID string outlives the call.
    unsafe {
        (fmu.api.fmi2Instantiate)(
            name,
            sys::fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            functions,
            0,
            1,
        )
    }
}

#[test]
fn a_null_instance_name_is_refused_and_logged() {
    let env = Env::new();
    let c = instantiate_raw(std::ptr::null(), env.functions());
    assert!(c.is_null(), "instanceName NULL was accepted");
    assert_refusal_logged(&env.logs(), "", &["instanceName"]);
}

#[test]
fn an_empty_instance_name_is_refused_and_logged() {
    let env = Env::new();
    let c = instantiate_raw(c"".as_ptr(), env.functions());
    assert!(c.is_null(), "an empty instanceName was accepted");
    assert_refusal_logged(&env.logs(), "", &["instanceName"]);
}

#[test]
fn null_callbacks_are_refused() {
    let name = CString::new(unique_name("null-callbacks")).unwrap();
    let c = instantiate_raw(name.as_ptr(), std::ptr::null());
    assert!(c.is_null(), "functions = NULL was accepted");
}

#[test]
fn a_null_logger_is_refused() {
    let env = Env::new();
    let functions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: env.env(),
    };
    let name = CString::new(unique_name("null-logger")).unwrap();
    let c = instantiate_raw(name.as_ptr(), &functions);
    assert!(c.is_null(), "functions->logger = NULL was accepted");
    assert!(env.logs().is_empty(), "{}", dump(&env.logs()));
}

#[test]
fn the_instance_name_is_copied() {
    let fmu = decay();
    let env = Env::new();
    let name = unique_name("copied-name");
    let mut buffer = CString::new(name.clone()).unwrap().into_bytes_with_nul();
    let c = instantiate_raw(buffer.as_ptr().cast(), env.functions());
    assert!(!c.is_null(), "refused:\n{}", dump(&env.logs()));
    // The importer reuses, then frees its buffer: the FMU must have made its own copy.
    let len = buffer.len();
    buffer[..len - 1].fill(b'X');
    drop(buffer);
    // SAFETY: `c` is the live instance just created with `env`'s callbacks.
    let inst = unsafe { Instance::from_raw(&fmu, c, &name, env) };
    inst.mark();
    // An illegal call, so that the FMU logs with the name it kept.
    let line = inst.expect_error(
        inst.do_step(0.0, 0.1),
        "fmi2DoStep before init",
        &["fmi2DoStep"],
    );
    assert_eq!(line.instance(), name, "{line}");
    assert!(
        inst.logs().iter().all(|r| r.instance() == name),
        "{}",
        dump(&inst.logs())
    );
}

/// The OK-level instantiate line of a successful instantiation, with loggingOn = true.
fn instantiate_message(location: Option<&str>) -> String {
    let fmu = decay();
    let mut o = Options::new("resources");
    o.resource_location = location.map(str::to_owned);
    let inst = Instance::try_with(&fmu, o).unwrap_or_else(|logs| {
        panic!(
            "fmuResourceLocation {location:?} was refused:\n{}",
            dump(&logs)
        )
    });
    let logs = inst.logs();
    logs.iter()
        .find(|r| {
            r.status == OK && r.category() == "logEvents" && r.message().contains("fmi2Instantiate")
        })
        .unwrap_or_else(|| {
            panic!(
                "no OK fmi2Instantiate line for {location:?}:\n{}",
                dump(&logs)
            )
        })
        .message()
        .to_owned()
}

#[test]
fn every_form_of_a_file_uri_is_accepted() {
    for location in [
        "file:/tmp/a%20b/res",
        "file:///tmp/a%20b/res/",
        "file://localhost/tmp/a%20b/res",
        // Importers that forget the empty authority of file:///.
        "file://tmp/a%20b/res",
    ] {
        let message = instantiate_message(Some(location));
        assert!(
            message.ends_with("resources /tmp/a b/res"),
            "{location}: {message:?}"
        );
    }
}

#[test]
fn a_null_resource_location_is_accepted() {
    let message = instantiate_message(None);
    assert!(message.ends_with("resources none"), "{message:?}");
}

#[test]
fn a_non_file_resource_location_is_refused_and_logged() {
    let fmu = decay();
    for location in ["http://example.com/a%20b/res", "file:relative/res"] {
        let mut o = Options::new("non-file-uri");
        o.resource_location = Some(location.to_owned());
        let name = o.name.clone();
        let logs = Instance::try_with(&fmu, o)
            .err()
            .unwrap_or_else(|| panic!("fmuResourceLocation {location:?} was accepted"));
        assert_refusal_logged(&logs, &name, &["fmuResourceLocation", location]);
    }
}
