//! Every way the engine can refuse or fail, as variants a program (and a test) can match.
//!
//! The messages are one line, name the thing (file, instance, variable, connection) and, for a
//! failed FMI call, the call, the time and the status, so a CLI can print them as they are.

use std::path::PathBuf;

use model_description::VarType;

use crate::names::VarRef;

/// The engine's result.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Why an FMU archive could not be opened.
#[derive(Debug, thiserror::Error)]
pub enum ArchiveError {
    /// The file could not be read.
    #[error("cannot open: {0}")]
    Open(std::io::Error),
    /// Not a zip archive at all.
    #[error("not an FMU: not a zip archive")]
    NotZip,
    /// A zip archive the reader could not use.
    #[error("not an FMU: {0}")]
    Zip(String),
    /// No `modelDescription.xml` at the archive's root.
    #[error("not an FMU: no modelDescription.xml in the archive")]
    NoModelDescription,
    /// `modelDescription.xml` is not UTF-8.
    #[error("modelDescription.xml is not UTF-8 text")]
    NotUtf8,
    /// An entry whose name is absolute, has a drive, or climbs out with `..`.
    #[error("archive entry \"{0}\" would escape the extraction folder")]
    Escapes(String),
    /// Unpacking to the temporary folder failed.
    #[error("cannot unpack {entry}: {source}")]
    Unpack {
        /// The entry, or the folder, being written.
        entry: String,
        /// What the file system said.
        source: std::io::Error,
    },
    /// The model description could not be read.
    #[error("malformed modelDescription.xml: {0}")]
    ModelDescription(#[from] model_description::Error),
    /// Not a Co-Simulation FMU.
    #[error("not a Co-Simulation FMU (no <CoSimulation> element)")]
    NotCoSimulation,
    /// No binary for the machine we run on; `present` names the platform folders it has.
    #[error(
        "missing binary {entry} for this platform ({}); {}",
        crate::archive::running_platform(),
        holds(present)
    )]
    MissingBinary {
        /// The entry looked for, `binaries/<platform>/<id><suffix>`.
        entry: String,
        /// The platform folders under `binaries/` that hold a file.
        present: Vec<String>,
    },
    /// The importer refused the unpacked FMU.
    #[error("cannot load: {0}")]
    Load(String),
}

/// What an FMU without the running platform's binary holds instead.
fn holds(present: &[String]) -> String {
    if present.is_empty() {
        "the FMU holds no binary at all".to_owned()
    } else {
        format!("the FMU holds binaries for {}", present.join(", "))
    }
}

/// What an FMI call returned when it did not succeed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CallStatus {
    /// `fmi2Discard`, `fmi3Discard`.
    Discard,
    /// `fmi2Error`, `fmi3Error`.
    Error,
    /// `fmi2Fatal`, `fmi3Fatal`.
    Fatal,
    /// `fmi2Pending`: asynchronous steps are not supported.
    Pending,
    /// `fmi3DoStep` succeeded but set `terminateSimulation`: the FMU asks to end the run.
    Terminated,
    /// `fmi3DoStep` returned early, which the master does not allow at instantiation.
    EarlyReturn,
}

impl std::fmt::Display for CallStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            CallStatus::Discard => "Discard",
            CallStatus::Error => "Error",
            CallStatus::Fatal => "Fatal",
            CallStatus::Pending => "Pending (asynchronous steps are not supported)",
            CallStatus::Terminated => "terminateSimulation (the FMU asks to end the simulation)",
            CallStatus::EarlyReturn => "earlyReturn, which the master does not allow",
        })
    }
}

/// What a call returns: `Ok` for OK and Warning.
pub(crate) type Status = std::result::Result<(), CallStatus>;

/// A problem of the time grid, found before anything runs.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GridError {
    /// The step is not a positive finite number.
    #[error("the step must be > 0, got {0}")]
    Step(f64),
    /// The start time is not finite.
    #[error("the start time must be finite, got {0}")]
    StartTime(f64),
    /// The stop time is not after the start time, or not finite.
    #[error("the stop time must be > the start time {start}, got {stop}")]
    StopTime {
        /// The start time (s).
        start: f64,
        /// The stop time given (s).
        stop: f64,
    },
    /// More steps than a run can count.
    #[error("{steps} steps of {step} are too many")]
    TooManySteps {
        /// The number of steps the span needs.
        steps: f64,
        /// The step (s).
        step: f64,
    },
    /// The output interval is not a whole number of steps.
    #[error("the output interval {interval} is not an integer multiple of the step {step}")]
    OutputInterval {
        /// The output interval given (s).
        interval: f64,
        /// The step (s).
        step: f64,
    },
}

/// An error of the engine: one pointer wide, so that the step loop's `Result<()>` stays in a
/// register; [`Error::kind`] is what to match.
#[derive(Debug)]
pub struct Error(Box<ErrorKind>);

impl Error {
    /// What went wrong.
    pub fn kind(&self) -> &ErrorKind {
        &self.0
    }

    /// What went wrong, by value.
    pub fn into_kind(self) -> ErrorKind {
        *self.0
    }
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        std::error::Error::source(&*self.0)
    }
}

impl From<ErrorKind> for Error {
    #[cold]
    fn from(kind: ErrorKind) -> Error {
        Error(Box::new(kind))
    }
}

impl From<GridError> for Error {
    fn from(e: GridError) -> Error {
        ErrorKind::Grid(e).into()
    }
}

/// The kinds of [`Error`].
#[derive(Debug, thiserror::Error)]
pub enum ErrorKind {
    /// An FMU file could not be opened.
    #[error("{}: {source}", path.display())]
    Archive {
        /// The `.fmu` file.
        path: PathBuf,
        /// Why.
        source: ArchiveError,
    },
    /// An instance name that is empty or holds a dot or a space.
    #[error("instance name \"{0}\" must be non-empty, without dots or spaces")]
    InstanceName(String),
    /// Two FMUs under one instance name.
    #[error("two FMUs are named \"{0}\"")]
    DuplicateInstance(String),
    /// No FMU of that instance name.
    #[error("unknown FMU instance \"{name}\" ({})", hint(suggestions, known))]
    UnknownInstance {
        /// The name asked for.
        name: String,
        /// Close names, best first.
        suggestions: Vec<String>,
        /// Every instance of the system.
        known: Vec<String>,
    },
    /// No variable of that name in the FMU.
    #[error(
        "{}unknown variable \"{name}\"{}",
        at(instance, name),
        maybe(suggestions)
    )]
    UnknownVariable {
        /// The instance, when the variable was named as `instance.variable`.
        instance: Option<String>,
        /// The variable asked for.
        name: String,
        /// Close names, best first.
        suggestions: Vec<String>,
    },
    /// Text that should be `INSTANCE.VARIABLE`.
    #[error("\"{0}\" is not of the form INSTANCE.VARIABLE")]
    NotAVarRef(String),
    /// A connection whose source cannot feed it.
    #[error("{from} -> {to}: {from} is not an output (causality {causality})")]
    NotAnOutput {
        /// The source.
        from: VarRef,
        /// The target.
        to: VarRef,
        /// The source's causality.
        causality: model_description::Causality,
    },
    /// An input connection whose target is no input.
    #[error("{from} -> {to}: {to} is not an input (causality {causality})")]
    NotAnInput {
        /// The source.
        from: VarRef,
        /// The target.
        to: VarRef,
        /// The target's causality.
        causality: model_description::Causality,
    },
    /// A parameter connection whose target is no settable parameter.
    #[error("{from} -> {to}: {to} is not a settable parameter (causality {causality})")]
    NotAParameter {
        /// The source.
        from: VarRef,
        /// The target.
        to: VarRef,
        /// The target's causality.
        causality: model_description::Causality,
    },
    /// A connection between variables of two types.
    #[error("{from} -> {to}: {from} is {from_type} but {to} is {to_type}")]
    TypeMismatch {
        /// The source.
        from: VarRef,
        /// The target.
        to: VarRef,
        /// The source's type.
        from_type: VarType,
        /// The target's type.
        to_type: VarType,
    },
    /// String inputs cannot be fed every step.
    #[error("{from} -> {to}: String inputs cannot be connected")]
    StringInput {
        /// The source.
        from: VarRef,
        /// The target.
        to: VarRef,
    },
    /// One target with two sources.
    #[error("{to} is connected twice: from {first} and from {second}")]
    ConnectedTwice {
        /// The target.
        to: VarRef,
        /// The first source.
        first: VarRef,
        /// The second source.
        second: VarRef,
    },
    /// Connecting by name found nothing to connect.
    #[error("no output x of {from} has a matching {what} x{suffix} in {to}")]
    NothingToConnect {
        /// The source instance.
        from: String,
        /// The target instance.
        to: String,
        /// `input` or `parameter`.
        what: &'static str,
        /// The suffix added to each output's name.
        suffix: String,
    },
    /// A value set on a variable that cannot take one.
    #[error("{var} cannot be set (causality {causality})")]
    NotSettable {
        /// The variable.
        var: VarRef,
        /// Its causality.
        causality: model_description::Causality,
    },
    /// A variable both set and connected.
    #[error("{var} is both set and connected from {from}")]
    SetAndConnected {
        /// The variable.
        var: VarRef,
        /// Its source.
        from: VarRef,
    },
    /// A value of another type than the variable's.
    #[error("{var} is {expected}, not {given}")]
    ValueType {
        /// The variable.
        var: VarRef,
        /// The variable's type.
        expected: VarType,
        /// The value's type.
        given: VarType,
    },
    /// Text that does not parse as the variable's type.
    #[error("{}", bad_value(text, *expected))]
    BadValue {
        /// The text given.
        text: String,
        /// The type it should have been.
        expected: VarType,
    },
    /// A Real written in a unit its FMU does not declare for the variable.
    #[error("{0}")]
    Unit(model_description::Error),
    /// A value set on a variable, refused (the variable named).
    #[error("{var} = {text}: {source}")]
    Setting {
        /// The variable.
        var: VarRef,
        /// The text as given.
        text: String,
        /// Why.
        source: Error,
    },
    /// A connection could not carry its value at initialization.
    #[error("cannot initialize {connection}: {source}")]
    Initializing {
        /// `a.x -> b.u`.
        connection: String,
        /// The failed call.
        source: Error,
    },
    /// Gauss–Seidel needs a feed-forward order.
    #[error(
        "algebraic loop: {0} (Gauss–Seidel needs an order in which every FMU comes after its \
         sources; use the Jacobi algorithm or break the loop)"
    )]
    AlgebraicLoop(String),
    /// Parameter connections that depend on each other.
    #[error("parameter connections form a cycle: {0}")]
    ParameterCycle(String),
    /// A system without FMUs.
    #[error("the system has no FMU")]
    NoFmu,
    /// A bad time grid.
    #[error(transparent)]
    Grid(GridError),
    /// `fmi2Instantiate` or `fmi3InstantiateCoSimulation` failed.
    #[error("{fmu}: {call} failed: {message}")]
    Instantiate {
        /// The instance.
        fmu: String,
        /// The FMI function.
        call: &'static str,
        /// What the importer said.
        message: String,
    },
    /// An FMI call that did not return OK or Warning.
    #[error("{fmu}: {call} at t = {time}{} returned {status}", step.map_or(String::new(), |h| format!(" (step {h})")))]
    Call {
        /// The instance.
        fmu: String,
        /// The FMI function.
        call: &'static str,
        /// The communication point.
        time: f64,
        /// The step size, for `fmi2DoStep` and `fmi3DoStep`.
        step: Option<f64>,
        /// What it returned.
        status: CallStatus,
    },
    /// A String value with a NUL, which C cannot carry.
    #[error("{0}: a string cannot hold NUL")]
    Nul(String),
    /// The caller's output callback stopped the run.
    #[error(transparent)]
    Stopped(Box<dyn std::error::Error + Send + Sync>),
    /// Packing an FMU failed.
    #[error("{}: {message}", path.display())]
    Package {
        /// The file or library concerned.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
}

impl Error {
    /// The error with what the user set named in front: `A.p = TEXT: …`.
    pub fn setting(self, var: &VarRef, text: impl Into<String>) -> Error {
        ErrorKind::Setting {
            var: var.clone(),
            text: text.into(),
            source: self,
        }
        .into()
    }

    /// The FMI call that failed, for a run stopped by an FMU: instance, call, time, status.
    pub fn failed_call(&self) -> Option<(&str, &'static str, f64, CallStatus)> {
        match self.kind() {
            ErrorKind::Initializing { source, .. } => source.failed_call(),
            ErrorKind::Call {
                fmu,
                call,
                time,
                status,
                ..
            } => Some((fmu.as_str(), call, *time, *status)),
            _ => None,
        }
    }
}

/// What a value of the type is, for messages: "a number", "an integer".
/// Why `text` is not a value of `ty`: an integer outside the 32 bits of an FMI Integer says so,
/// with the range; anything else is not of the type.
fn bad_value(text: &str, ty: VarType) -> String {
    if ty == VarType::Integer && text.trim().parse::<i128>().is_ok() {
        return format!(
            "{} is outside the Integer range {} … {}",
            text.trim(),
            i32::MIN,
            i32::MAX
        );
    }
    format!("\"{text}\" is not {}", article(ty))
}

fn article(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "a number",
        VarType::Integer => "an integer",
        VarType::Boolean => "true or false",
        VarType::String => "a string",
    }
}

fn at(instance: &Option<String>, name: &str) -> String {
    instance
        .as_ref()
        .map_or(String::new(), |i| format!("{i}.{name}: "))
}

fn maybe(suggestions: &[String]) -> String {
    if suggestions.is_empty() {
        String::new()
    } else {
        format!(" (did you mean {})", suggestions.join(", "))
    }
}

fn hint(suggestions: &[String], known: &[String]) -> String {
    if suggestions.is_empty() {
        format!("instances: {}", known.join(", "))
    } else {
        format!("did you mean {}", suggestions.join(", "))
    }
}
