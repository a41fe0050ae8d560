//! Helpers shared by the cross-tool tests.
//!
//! The tests in `tests/tests/` drive the test FMU `libdecay.so` through its real C ABI:
//! [`fmu`] loads the shared library with libloading and resolves every FMI 2.0 function,
//! [`logger`] records what the FMU sends to the importer's logger callback, and [`harness`]
//! wraps an instance in a small safe-ish API whose failures print the instance's log lines.

pub mod coupled;
pub mod fmu;
pub mod harness;
pub mod logger;
pub mod xml;

pub use fmu::{Api, FMI2_FUNCTIONS, Fmu, decay, decay_library_path, library_path};
pub use harness::{
    DISCARD, ERROR, Env, FATAL, FmuState, Instance, OK, Options, WARNING, status_name, unique_name,
    vr,
};
pub use logger::{LogRecord, dump};
