//! The C pointers of either FMI version as safe Rust: arrays as slices, strings as `&str`,
//! texts copied into a caller's buffer, panic payloads as messages. It owns the NULL and UTF-8
//! checks and their messages; it must not know instances, models or which version calls it.

use std::ffi::{CStr, CString, c_char};
use std::panic::catch_unwind;

use crate::status::{Failure, Result};

pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_owned())
}

/// A C array as a slice; NULL is allowed only for an empty array.
///
/// # Safety
/// A non-NULL `p` must point to `n` valid, initialized elements that outlive `'a`.
pub unsafe fn slice<'a, T>(p: *const T, n: usize, function: &str, what: &str) -> Result<&'a [T]> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(Failure::error(format!(
            "{function}: {what} is NULL but n = {n}"
        )))
    } else {
        // SAFETY: non-NULL and, by this function's contract, valid for `n` elements.
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// # Safety
/// As [`slice`], for writing.
pub unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    function: &str,
    what: &str,
) -> Result<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(Failure::error(format!(
            "{function}: {what} is NULL but n = {n}"
        )))
    } else {
        // SAFETY: non-NULL and, by this function's contract, valid for writing `n` elements.
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// # Safety
/// A non-NULL `p` must be a NUL-terminated string.
pub unsafe fn string<'a>(p: *const c_char, function: &str, what: &str) -> Result<&'a str> {
    if p.is_null() {
        return Err(Failure::error(format!("{function}: {what} is NULL")));
    }
    // SAFETY: non-NULL and NUL-terminated by this function's contract.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| Failure::error(format!("{function}: {what} is not valid UTF-8")))
}

/// `n` C strings as `&str`s; NULL only for `n = 0`.
///
/// # Safety
/// `p` NULL or valid for `n` pointers, each NULL or NUL-terminated.
pub unsafe fn strings<'a>(
    p: *const *const c_char,
    n: usize,
    f: &str,
    what: &str,
) -> Result<Vec<&'a str>> {
    let mut out = Vec::with_capacity(n);
    // SAFETY: forwarded contract.
    for &s in unsafe { slice(p, n, f, what)? } {
        // SAFETY: forwarded contract.
        out.push(unsafe { string(s, f, "a string")? });
    }
    Ok(out)
}

/// The C copies of `fmi*GetString`'s values, kept by the component until its next call.
pub fn c_strings(values: Vec<&str>) -> Vec<CString> {
    values
        .into_iter()
        .map(|s| CString::new(s.replace('\0', " ")).expect("NULs replaced"))
        .collect()
}

/// Copies the text `make` generates into `buffer` when it fits with its NUL; returns its length,
/// 0 when it cannot be generated.
///
/// # Safety
/// `buffer` NULL or valid for writing `capacity` bytes.
pub unsafe fn copy_text(
    make: fn() -> std::result::Result<String, String>,
    buffer: *mut c_char,
    capacity: usize,
) -> usize {
    let Ok(Ok(text)) = catch_unwind(make) else {
        return 0;
    };
    if !buffer.is_null() && capacity > text.len() {
        // SAFETY: `buffer` holds at least `capacity > text.len()` bytes by contract.
        unsafe {
            std::ptr::copy_nonoverlapping(text.as_ptr(), buffer as *mut u8, text.len());
            *buffer.add(text.len()) = 0;
        }
    }
    text.len()
}
