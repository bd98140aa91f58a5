//! Errors: the library's status code and its message, as one Rust value.

use crate::callback;
use pidail_sys as sys;
use std::ffi::CStr;
use std::fmt;

/// What kind of failure a call met: the codes of `errors.h` other than
/// `PIDAIL_OK`. The library only ever appends codes, so one this crate does
/// not know yet comes back as [`Status::Unknown`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Status {
    /// `PIDAIL_ERROR`: a failure with no more specific code.
    Failed,
    /// `PIDAIL_EINVAL`: an invalid argument (NULL, out of range, NaN or Inf).
    InvalidArgument,
    /// `PIDAIL_EDEF`: a def struct not initialised or of an unknown size.
    BadDef,
    /// `PIDAIL_ENOMEM`: out of memory, or a request above a memory limit.
    OutOfMemory,
    /// `PIDAIL_ESHAPE`: a dimension mismatch or a buffer too small.
    Shape,
    /// `PIDAIL_ESTATE`: a call made in the wrong order, or on a poisoned object.
    State,
    /// `PIDAIL_EIO`: the operating system refused a read or a write.
    Io,
    /// `PIDAIL_EFORMAT`: malformed or unsupported file contents.
    Format,
    /// `PIDAIL_ENOTFOUND`: an unknown id, key or file.
    NotFound,
    /// `PIDAIL_EUNSUPPORTED`: a valid request this object cannot serve.
    Unsupported,
    /// `PIDAIL_ECANCELLED`: a progress callback stopped the work.
    Cancelled,
    /// `PIDAIL_ENUMERIC`: a numerical failure (divergence, NaN loss).
    Numeric,
    /// `PIDAIL_EINTERNAL`: a bug in pidail.
    Internal,
    /// A negative code newer than this crate.
    Unknown(i32),
}

impl Status {
    /// The status of a C return code; `None` for `PIDAIL_OK`.
    pub fn from_code(code: i32) -> Option<Status> {
        Some(match code {
            sys::PIDAIL_OK => return None,
            sys::PIDAIL_ERROR => Status::Failed,
            sys::PIDAIL_EINVAL => Status::InvalidArgument,
            sys::PIDAIL_EDEF => Status::BadDef,
            sys::PIDAIL_ENOMEM => Status::OutOfMemory,
            sys::PIDAIL_ESHAPE => Status::Shape,
            sys::PIDAIL_ESTATE => Status::State,
            sys::PIDAIL_EIO => Status::Io,
            sys::PIDAIL_EFORMAT => Status::Format,
            sys::PIDAIL_ENOTFOUND => Status::NotFound,
            sys::PIDAIL_EUNSUPPORTED => Status::Unsupported,
            sys::PIDAIL_ECANCELLED => Status::Cancelled,
            sys::PIDAIL_ENUMERIC => Status::Numeric,
            sys::PIDAIL_EINTERNAL => Status::Internal,
            other => Status::Unknown(other),
        })
    }

    /// The C code, e.g. -2 for [`Status::InvalidArgument`].
    pub fn code(self) -> i32 {
        match self {
            Status::Failed => sys::PIDAIL_ERROR,
            Status::InvalidArgument => sys::PIDAIL_EINVAL,
            Status::BadDef => sys::PIDAIL_EDEF,
            Status::OutOfMemory => sys::PIDAIL_ENOMEM,
            Status::Shape => sys::PIDAIL_ESHAPE,
            Status::State => sys::PIDAIL_ESTATE,
            Status::Io => sys::PIDAIL_EIO,
            Status::Format => sys::PIDAIL_EFORMAT,
            Status::NotFound => sys::PIDAIL_ENOTFOUND,
            Status::Unsupported => sys::PIDAIL_EUNSUPPORTED,
            Status::Cancelled => sys::PIDAIL_ECANCELLED,
            Status::Numeric => sys::PIDAIL_ENUMERIC,
            Status::Internal => sys::PIDAIL_EINTERNAL,
            Status::Unknown(code) => code,
        }
    }

    /// The library's short description, e.g. "invalid argument".
    pub fn description(self) -> &'static str {
        // SAFETY: pidail_status_string never returns NULL and its strings are
        // static constants.
        let text = unsafe { CStr::from_ptr(sys::pidail_status_string(self.code())) };
        text.to_str().unwrap_or("unknown status")
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.description())
    }
}

/// A failed call: the library's status and the message that names the
/// argument and the value that was wrong.
///
/// Errors this crate finds itself before calling the library (a slice of the
/// wrong length, a string with a NUL byte) carry the status the library would
/// give and a message in the same style.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Error {
    /// The kind of failure.
    pub status: Status,
    /// What went wrong, e.g. "pidail_kmeans_fit: def->k is 0; it must be 1 .. the number of points (10)".
    pub message: String,
}

impl Error {
    /// An error with this status and message; host callbacks return these to
    /// the library.
    pub fn new(status: Status, message: impl Into<String>) -> Error {
        Error { status, message: message.into() }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.message.is_empty() {
            write!(f, "{} ({})", self.status, self.status.code())
        } else {
            write!(f, "{} ({}, {})", self.message, self.status, self.status.code())
        }
    }
}

impl std::error::Error for Error {}

/// `Result` with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// The message of the last failed call on this thread ("" when none failed
/// since the thread started or since [`clear_error`]). Every [`Error`]
/// already carries it; this is for callers mixing in raw `sys` calls.
pub fn last_error_message() -> String {
    // SAFETY: never NULL; valid until the next pidail call on this thread,
    // and copied before any.
    unsafe { CStr::from_ptr(sys::pidail_last_error_message()) }.to_string_lossy().into_owned()
}

/// Forget this thread's last error message.
pub fn clear_error() {
    // SAFETY: no arguments, no preconditions.
    unsafe { sys::pidail_clear_error() }
}

/// Turns a C status into a `Result`, after resuming a panic a callback caught
/// during the call. The message of a host callback's own error is appended to
/// the library's, which only knows the callback's status code.
pub(crate) fn check(status: i32) -> Result<()> {
    callback::resume_pending_panic();
    let host_message = callback::take_host_message();
    let status = match Status::from_code(status) {
        None => return Ok(()),
        Some(status) => status,
    };
    let mut message = last_error_message();
    if let Some(host) = host_message {
        message.push_str(": ");
        message.push_str(&host);
    }
    Err(Error { status, message })
}

/// An error this crate found before calling the library.
pub(crate) fn invalid(message: impl Into<String>) -> Error {
    Error::new(Status::InvalidArgument, message)
}

/// A shape error this crate found before calling the library.
pub(crate) fn shape(message: impl Into<String>) -> Error {
    Error::new(Status::Shape, message)
}
