//! Rust strings and paths as the C strings the library takes.

use crate::error::{invalid, Result};
use std::ffi::CString;
use std::os::raw::c_char;
use std::path::Path;

/// `text` as a C string; `what` names the argument when it holds a NUL byte.
pub(crate) fn c_string(text: &str, what: &str) -> Result<CString> {
    CString::new(text).map_err(|e| invalid(format!("{} has a NUL byte at {}", what, e.nul_position())))
}

/// An optional argument: `None` becomes NULL (through [`ptr_or_null`]).
pub(crate) fn c_string_opt(text: Option<&str>, what: &str) -> Result<Option<CString>> {
    text.map(|t| c_string(t, what)).transpose()
}

pub(crate) fn ptr_or_null(text: &Option<CString>) -> *const c_char {
    text.as_ref().map_or(std::ptr::null(), |t| t.as_ptr())
}

/// A path as the library's `const char*`: its bytes as they are on Unix.
pub(crate) fn c_path(path: &Path, what: &str) -> Result<CString> {
    #[cfg(unix)]
    let bytes = {
        use std::os::unix::ffi::OsStrExt;
        path.as_os_str().as_bytes().to_vec()
    };
    #[cfg(not(unix))]
    let bytes = match path.to_str() {
        Some(text) => text.as_bytes().to_vec(),
        None => return Err(invalid(format!("{} is not valid Unicode: {}", what, path.display()))),
    };
    CString::new(bytes).map_err(|e| invalid(format!("{} has a NUL byte at {}", what, e.nul_position())))
}
