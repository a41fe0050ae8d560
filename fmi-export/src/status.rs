//! What a call ends with when it is not a plain fmi2OK, as a model and the layer report it.
//!
//! A model's [`crate::Model::do_step`] returns `Result<Done, Failure>`: [`Done::Warning`] when
//! the step was taken but the master should hear about something, a [`Failure`] when it was
//! not. The layer maps each to the FMI 2.0.4 status (§2.1.3) and to the state that follows it
//! (§4.2.4):
//!
//! | model returns | status | state afterwards |
//! |---|---|---|
//! | `Done::Ok` | fmi2OK | stepComplete, time `t + h` |
//! | `Done::Warning` | fmi2Warning, message logged | stepComplete, time `t + h` |
//! | [`Severity::Discard`] | fmi2Discard, message logged | stepFailed, time `t` |
//! | [`Severity::Terminate`] | fmi2Discard, message logged, `fmi2Terminated` true | stepFailed, time `t` |
//! | [`Severity::Error`] | fmi2Error, message logged | error |
//! | [`Severity::Fatal`] | fmi2Fatal, message logged | fatal: only fmi2FreeInstance is left |
//!
//! FMI 3.0 has the same statuses (`fmi3OK` … `fmi3Fatal`); each version's crate supplies its
//! codes (`crate::Version`). This module must not know the codes nor the logger.

/// How bad a [`Failure`] is, in the terms of the FMI 2.0.4 statuses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Severity {
    /// fmi2Discard: the step could not be taken, but the instance is sound. The master may
    /// read values and `fmi2LastSuccessfulTime`, restore an FMU state and retry with a smaller
    /// step, or terminate.
    Discard,
    /// fmi2Discard with `fmi2Terminated` true: the model cannot go beyond `t` (its data ends,
    /// say); the master should stop at `fmi2LastSuccessfulTime`.
    Terminate,
    /// fmi2Error: this instance cannot go on; values can still be read, the instance reset or
    /// restored.
    Error,
    /// fmi2Fatal: the instance is corrupted; every call but fmi2FreeInstance is refused.
    Fatal,
}

/// Why a call failed; the message goes to the logger, the status back to the caller.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    pub severity: Severity,
    pub message: String,
}

impl Failure {
    pub fn new(severity: Severity, message: impl Into<String>) -> Failure {
        Failure {
            severity,
            message: message.into(),
        }
    }
    pub fn discard(message: impl Into<String>) -> Failure {
        Failure::new(Severity::Discard, message)
    }
    pub fn terminate(message: impl Into<String>) -> Failure {
        Failure::new(Severity::Terminate, message)
    }
    pub fn error(message: impl Into<String>) -> Failure {
        Failure::new(Severity::Error, message)
    }
    pub fn fatal(message: impl Into<String>) -> Failure {
        Failure::new(Severity::Fatal, message)
    }

    /// The same failure with `context: ` before its message.
    pub fn context(self, context: impl std::fmt::Display) -> Failure {
        Failure::new(self.severity, format!("{context}: {}", self.message))
    }
}

/// A plain message is an error, so that model code can keep `Err(format!(..))?` and
/// `.map_err(..)?` on `String` errors.
impl From<String> for Failure {
    fn from(message: String) -> Failure {
        Failure::error(message)
    }
}

impl From<&str> for Failure {
    fn from(message: &str) -> Failure {
        Failure::error(message)
    }
}

/// What every call of the layer returns: done, or why not.
pub type Result<T> = std::result::Result<T, Failure>;

/// A step that was taken: cleanly, or with a warning for the master's log.
#[derive(Debug, Clone, PartialEq, Default)]
#[must_use]
pub enum Done {
    #[default]
    Ok,
    Warning(String),
}
