//! Turning an out-parameter the library filled into an owned handle.

use crate::error::{check, Result};
use std::ptr::{self, NonNull};

/// Runs a C call that produces a handle through `*mut *mut T` and returns the
/// handle, or the call's error. The library writes the out-parameter only on
/// success, so on failure nothing needs freeing.
pub(crate) fn out_handle<T>(call: impl FnOnce(*mut *mut T) -> i32) -> Result<NonNull<T>> {
    let mut out: *mut T = ptr::null_mut();
    check(call(&mut out))?;
    // A successful call always sets the out-parameter; treat NULL as the
    // library's internal error rather than trusting it.
    NonNull::new(out).ok_or_else(|| {
        crate::Error::new(crate::Status::Internal, "the library reported success but returned no handle")
    })
}

/// A slice over `len` elements the library owns; empty when `len` is 0
/// (the pointer may then be NULL).
///
/// # Safety
/// When `len > 0`, `data` must point to `len` initialised elements that stay
/// valid and unchanged for `'a`.
pub(crate) unsafe fn borrowed_slice<'a, T>(data: *const T, len: usize) -> &'a [T] {
    if len == 0 || data.is_null() {
        &[]
    } else {
        std::slice::from_raw_parts(data, len)
    }
}

/// An i64 count from the library as a usize (the library's counts are never
/// negative; a negative one reads as 0).
pub(crate) fn to_usize(n: i64) -> usize {
    usize::try_from(n).unwrap_or(0)
}
