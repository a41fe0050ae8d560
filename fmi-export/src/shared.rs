//! The bodies of the C functions that FMI 2.0 and FMI 3.0 share word for word: debug logging
//! and the FMU state calls, with the boxed [`Snapshot`]s that an `fmi2FMUstate` or
//! `fmi3FMUState` points to. Each works on the [`Instance`] behind a component and the raw
//! arguments, and is called inside [`crate::component::with`] (component lookup, logging, panic
//! containment). `f` is the C function's name, for the messages. It must not know the C
//! signatures of either version.

use std::ffi::{c_char, c_void};

use crate::instance::{Instance, Snapshot};
use crate::model::Model;
use crate::ptr::{slice, slice_mut, strings};
use crate::status::{Failure, Result};
use crate::{serialize, state};

/// Stores `snapshot` into `*state`: a new one for a NULL state, otherwise, as FMI 2.0.4 §2.1.8
/// requires, the state given is overwritten in place.
///
/// # Safety
/// `*state` NULL or a state this FMU returned for `M` and not yet freed.
pub unsafe fn store_snapshot<M: Model>(state: &mut *mut c_void, snapshot: Snapshot<M>) {
    if state.is_null() {
        *state = Box::into_raw(Box::new(snapshot)) as *mut c_void;
    } else {
        // SAFETY: by contract a live `Box<Snapshot<M>>` made by this module, so the old
        // snapshot is dropped and the new one written in its place.
        unsafe { *(*state as *mut Snapshot<M>) = snapshot };
    }
}

/// # Safety
/// `state` NULL or a state this FMU returned for `M` and not yet freed.
pub unsafe fn snapshot_ref<'a, M: Model>(state: *mut c_void, f: &str) -> Result<&'a Snapshot<M>> {
    if state.is_null() {
        Err(Failure::error(format!("{f}: FMUstate is NULL")))
    } else {
        // SAFETY: by contract a live `Box<Snapshot<M>>` made by this module.
        Ok(unsafe { &*(state as *const Snapshot<M>) })
    }
}

/// # Safety
/// `categories` NULL or `n` C strings.
pub unsafe fn set_debug_logging<M: Model>(
    inst: &mut Instance<M>,
    on: bool,
    n: usize,
    categories: *const *const c_char,
    f: &str,
) -> Result<()> {
    // SAFETY: forwarded contract.
    let names = unsafe { strings(categories, n, f, "categories")? };
    inst.set_debug_logging(on, &names)
}

/// # Safety
/// `state` NULL or valid, pointing to NULL or a state of `M` this FMU returned.
pub unsafe fn get_fmu_state<M: Model>(
    inst: &mut Instance<M>,
    state: *mut *mut c_void,
    f: &str,
) -> Result<()> {
    // SAFETY: forwarded contract.
    let out = unsafe { slice_mut(state, 1, f, "FMUstate")? };
    let snapshot = inst.snapshot()?;
    // SAFETY: forwarded contract.
    unsafe { store_snapshot::<M>(&mut out[0], snapshot) };
    Ok(())
}

/// # Safety
/// `state` NULL or a state of `M` this FMU returned and not yet freed.
pub unsafe fn set_fmu_state<M: Model>(
    inst: &mut Instance<M>,
    state: *mut c_void,
    f: &str,
) -> Result<()> {
    // SAFETY: forwarded contract.
    let snapshot = unsafe { snapshot_ref::<M>(state, f)? };
    inst.restore(snapshot)
}

/// # Safety
/// `state` NULL or valid, pointing to NULL or a state of `M` this FMU returned.
pub unsafe fn free_fmu_state<M: Model>(
    inst: &mut Instance<M>,
    state: *mut *mut c_void,
    f: &str,
) -> Result<()> {
    inst.check(f, state::fmu_state())?;
    // SAFETY: forwarded contract: a live `Box<Snapshot<M>>` made by `store_snapshot`.
    unsafe {
        if state.is_null() || (*state).is_null() {
            return Ok(());
        }
        drop(Box::from_raw(*state as *mut Snapshot<M>));
        *state = std::ptr::null_mut();
    }
    Ok(())
}

/// # Safety
/// As [`set_fmu_state`]; `size` valid for writing.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    inst: &mut Instance<M>,
    state: *mut c_void,
    size: *mut usize,
    f: &str,
) -> Result<()> {
    inst.check(f, state::fmu_state())?;
    // SAFETY: forwarded contract.
    let (out, snapshot) = unsafe { (slice_mut(size, 1, f, "size")?, snapshot_ref::<M>(state, f)?) };
    out[0] = serialize::serialize(snapshot)
        .map_err(Failure::error)?
        .len();
    Ok(())
}

/// # Safety
/// As [`set_fmu_state`]; `buffer` valid for writing `size` bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    inst: &mut Instance<M>,
    state: *mut c_void,
    buffer: *mut u8,
    size: usize,
    f: &str,
) -> Result<()> {
    inst.check(f, state::fmu_state())?;
    // SAFETY: forwarded contract.
    let bytes =
        serialize::serialize(unsafe { snapshot_ref::<M>(state, f)? }).map_err(Failure::error)?;
    if size < bytes.len() {
        return Err(Failure::error(format!(
            "{f}: buffer of {size} bytes is smaller than the state ({} bytes)",
            bytes.len()
        )));
    }
    // SAFETY: forwarded contract; `bytes.len() <= size`.
    unsafe { slice_mut(buffer, bytes.len(), f, "serializedState")? }.copy_from_slice(&bytes);
    Ok(())
}

/// # Safety
/// `buffer` valid for `size` bytes; `state` as in [`get_fmu_state`].
pub unsafe fn deserialize_fmu_state<M: Model>(
    inst: &mut Instance<M>,
    buffer: *const u8,
    size: usize,
    state: *mut *mut c_void,
    f: &str,
) -> Result<()> {
    inst.check(f, state::fmu_state())?;
    // SAFETY: forwarded contract.
    let (bytes, out) = unsafe {
        (
            slice(buffer, size, f, "serializedState")?,
            slice_mut(state, 1, f, "FMUstate")?,
        )
    };
    let snapshot =
        serialize::deserialize::<M>(bytes).map_err(|e| Failure::error(format!("{f}: {e}")))?;
    // SAFETY: forwarded contract.
    unsafe { store_snapshot::<M>(&mut out[0], snapshot) };
    Ok(())
}
