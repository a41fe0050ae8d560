//! The importer's logger: a C shim (`logger.c`) formats each message and hands it, with every
//! argument the FMU passed, to [`sink`], which appends it to one process-wide list. Tests find
//! their instance's lines by the `componentEnvironment` pointer, unique per instantiation.

use std::ffi::{CStr, c_char, c_void};
use std::fmt::Write;
use std::sync::{Mutex, MutexGuard, Once};

use fmi_sys::fmi2::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status, fmi2String};

/// One call of the logger callback.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    /// The `componentEnvironment` pointer, as an address.
    pub env: usize,
    pub instance: Option<String>,
    pub status: fmi2Status,
    pub category: Option<String>,
    /// The format string, before formatting.
    pub format: Option<String>,
    /// The formatted message.
    pub message: Option<String>,
}

impl LogRecord {
    pub fn message(&self) -> &str {
        self.message.as_deref().unwrap_or("")
    }
    pub fn category(&self) -> &str {
        self.category.as_deref().unwrap_or("")
    }
    pub fn instance(&self) -> &str {
        self.instance.as_deref().unwrap_or("")
    }
}

impl std::fmt::Display for LogRecord {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "[{} {:?} {:?} env={:#x} format={:?}] {:?}",
            crate::harness::status_name(self.status),
            self.instance,
            self.category,
            self.env,
            self.format,
            self.message
        )
    }
}

/// The log lines as text, one per line, for failure messages.
pub fn dump(records: &[LogRecord]) -> String {
    if records.is_empty() {
        return "  (no log lines)\n".to_owned();
    }
    let mut s = String::new();
    for r in records {
        let _ = writeln!(s, "  {r}");
    }
    s
}

type Sink = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    fmi2Status,
    *const c_char,
    *const c_char,
    *const c_char,
);

unsafe extern "C" {
    fn schuler_tests_set_sink(sink: Sink);
    /// The `fmi2CallbackLogger` given to the FMU.
    fn schuler_tests_logger(
        env: fmi2ComponentEnvironment,
        instance_name: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        format: fmi2String,
        ...
    );
}

static RECORDS: Mutex<Vec<LogRecord>> = Mutex::new(Vec::new());

fn records() -> MutexGuard<'static, Vec<LogRecord>> {
    // A test that panicked while holding the lock does not spoil the others' logs.
    RECORDS.lock().unwrap_or_else(|e| e.into_inner())
}

/// # Safety
/// Each pointer is NULL or a NUL-terminated string valid for the call.
unsafe fn text(p: *const c_char) -> Option<String> {
    // SAFETY: by this function's contract.
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// Called by `logger.c` for every message. It must not unwind into C, and does nothing that
/// could panic but the allocation of the record.
unsafe extern "C" fn sink(
    env: *mut c_void,
    instance: *const c_char,
    status: fmi2Status,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the FMU passes NUL-terminated strings (or NULL) that live for the call; `message`
    // is the shim's own buffer, freed only after this returns.
    let record = unsafe {
        LogRecord {
            env: env as usize,
            instance: text(instance),
            status,
            category: text(category),
            format: text(format),
            message: text(message),
        }
    };
    records().push(record);
}

/// The logger callback to put into `fmi2CallbackFunctions`.
pub fn callback() -> fmi2CallbackLogger {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        // SAFETY: `sink` has the signature logger.c declares; it is installed once, before any
        // FMU can call the logger (this function hands the logger out only afterwards).
        unsafe { schuler_tests_set_sink(sink) }
    });
    Some(schuler_tests_logger)
}

/// Every line logged so far with this `componentEnvironment`.
pub fn records_for_env(env: usize) -> Vec<LogRecord> {
    records().iter().filter(|r| r.env == env).cloned().collect()
}
