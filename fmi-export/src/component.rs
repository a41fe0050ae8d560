//! What an `fmi2Component` or `fmi3Instance` points to: one [`Component`] for both versions,
//! with the [`Version`] supplying what differs (status codes, the importer's logger, the
//! function names of the messages, the salt of the magic tag). It owns the component's
//! lifetime (creation, lookup behind a C pointer, free), the mapping of a [`Failure`] to a
//! status and a log message, and panic containment. It must not know any C signature of a
//! version: those are `fmi2-export`'s and `fmi3-export`'s ABI files.

use std::ffi::{CString, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use crate::instance::{CAT_ERROR, CAT_FATAL, CAT_WARNING, Instance, Names};
use crate::model::Model;
use crate::ptr::panic_message;
use crate::serialize::fnv64_salted;
use crate::status::{Failure, Result, Severity};

/// What differs between FMI 2.0 and FMI 3.0 in a component; implemented by a zero-sized type
/// in each version's crate.
pub trait Version: 'static {
    /// `fmi2Status` or `fmi3Status`.
    type Status: Copy + PartialEq;
    /// The importer's logging callback, bound to one instance.
    type Logger;
    const OK: Self::Status;
    const WARNING: Self::Status;
    const DISCARD: Self::Status;
    const ERROR: Self::Status;
    const FATAL: Self::Status;
    /// Mixed into the magic tag of a component, so that a component of the other version is
    /// refused, not used.
    const MAGIC_SALT: u64;
    /// The C functions' names in the messages of an [`Instance`].
    const NAMES: &'static Names;

    /// Sends one message to the importer's logger; `category` indexes
    /// [`crate::LOG_CATEGORIES`].
    fn log(logger: &Self::Logger, status: Self::Status, category: usize, message: &str);
}

/// What the component pointer of version `V` points to.
pub struct Component<M: Model, V: Version> {
    magic: u64,
    logger: V::Logger,
    pub instance: Instance<M>,
    /// Keeps the strings of the last `fmi2GetString`/`fmi3GetString` alive, as FMI 2.0.4
    /// §2.1.7 requires, until the next call.
    pub strings: Vec<CString>,
}

/// Tags a component with its model and FMI version so that a foreign pointer (another model's,
/// or this model's component of the other version) is refused, not used.
const fn magic<M: Model, V: Version>() -> u64 {
    fnv64_salted(V::MAGIC_SALT, M::MODEL_IDENTIFIER.as_bytes())
}

impl<M: Model, V: Version> Component<M, V> {
    /// A component of a new [`Instance`] whose messages name the functions of `V`.
    pub fn new(
        logger: V::Logger,
        name: String,
        resources: Option<PathBuf>,
        logging_on: bool,
    ) -> Component<M, V> {
        Component {
            magic: magic::<M, V>(),
            logger,
            instance: Instance::new(name, resources, logging_on, V::NAMES),
            strings: Vec::new(),
        }
    }

    /// Logs `message` when the instance's logging lets its category through.
    pub fn log(&self, status: V::Status, category: usize, message: &str) {
        if self.instance.logs(category) {
            V::log(&self.logger, status, category, message);
        }
    }

    /// Logs `failure` and returns its status; a fatal one leaves the instance unusable.
    fn fail(&mut self, failure: &Failure) -> V::Status {
        let (status, category) = match failure.severity {
            Severity::Discard | Severity::Terminate => (V::DISCARD, CAT_WARNING),
            Severity::Error => (V::ERROR, CAT_ERROR),
            Severity::Fatal => {
                self.instance.set_fatal();
                (V::FATAL, CAT_FATAL)
            }
        };
        self.log(status, category, &failure.message);
        status
    }
}

/// Runs `f` on the component behind `c`, logging failures and containing panics.
///
/// # Safety
/// `c` must be NULL or a pointer to a `Box<Component<M, V>>` made by the version's instantiate
/// and not yet freed.
pub unsafe fn with<M: Model, V: Version>(
    c: *mut c_void,
    function: &str,
    f: impl FnOnce(&mut Component<M, V>) -> Result<()>,
) -> V::Status {
    if c.is_null() {
        return V::ERROR;
    }
    // SAFETY: by this function's contract `c` is a live `Box<Component<M, V>>`; the magic check
    // catches a component of another model or version passed by mistake.
    let comp = unsafe { &mut *(c as *mut Component<M, V>) };
    if comp.magic != magic::<M, V>() {
        return V::ERROR;
    }
    match catch_unwind(AssertUnwindSafe(|| f(&mut *comp))) {
        Ok(Ok(())) => V::OK,
        Ok(Err(failure)) => comp.fail(&failure),
        Err(payload) => {
            comp.instance.set_fatal();
            let msg = format!("{function}: internal error: {}", panic_message(&*payload));
            V::log(&comp.logger, V::FATAL, CAT_FATAL, &msg);
            V::FATAL
        }
    }
}

/// `fmi2FreeInstance` and `fmi3FreeInstance`.
///
/// # Safety
/// `c` must be NULL or a live component of `M` and `V`; it is invalid afterwards.
pub unsafe fn free_instance<M: Model, V: Version>(c: *mut c_void) {
    if c.is_null() {
        return;
    }
    // SAFETY: `c` came from `Box::into_raw` in the version's instantiate and is freed once, by
    // contract.
    let comp = unsafe { &mut *(c as *mut Component<M, V>) };
    if comp.magic != magic::<M, V>() {
        return;
    }
    comp.magic = 0;
    // SAFETY: as above; the magic was cleared so a second free is refused rather than repeated
    // while the memory has not been reused.
    let boxed = unsafe { Box::from_raw(c as *mut Component<M, V>) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
}
