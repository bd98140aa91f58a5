//! Version numbers: of the headers these bindings follow (constants) and of
//! the library loaded at run time (functions). A mismatch in the ABI version
//! means the bindings and the library disagree on struct layouts.

use pidail_sys as sys;
use std::ffi::CStr;

/// The headers' version, "MAJOR.MINOR.PATCH".
pub const VERSION_STRING: &str = c_literal(sys::PIDAIL_VERSION_STRING);
/// The headers' MAJOR * 10000 + MINOR * 100 + PATCH.
pub const VERSION_NUMBER: u32 = sys::PIDAIL_VERSION_NUMBER;
/// The headers' binary interface generation.
pub const ABI_VERSION: u32 = sys::PIDAIL_ABI_VERSION;

/// The loaded library's MAJOR * 10000 + MINOR * 100 + PATCH.
pub fn version_number() -> u32 {
    // SAFETY: no arguments, no preconditions.
    unsafe { sys::pidail_version_number() }
}

/// The loaded library's "MAJOR.MINOR.PATCH".
pub fn version_string() -> &'static str {
    // SAFETY: a static NUL-terminated string.
    unsafe { CStr::from_ptr(sys::pidail_version_string()) }.to_str().unwrap_or("")
}

/// The loaded library's binary interface generation; equal to
/// [`ABI_VERSION`] when the bindings and the library agree.
pub fn abi_version() -> u32 {
    // SAFETY: no arguments, no preconditions.
    unsafe { sys::pidail_abi_version() }
}

/// The text of a C string macro, which pidail-sys has as NUL-terminated bytes.
/// A `const fn`, so that the constant stays one (`str::from_utf8` is const
/// from Rust 1.63; slice patterns strip the terminator).
const fn c_literal(bytes: &'static [u8]) -> &'static str {
    let text = match bytes {
        [text @ .., 0] => text,
        _ => panic!("a C string macro ends with its NUL"),
    };
    match std::str::from_utf8(text) {
        Ok(text) => text,
        Err(_) => panic!("a C string macro is ASCII"),
    }
}
