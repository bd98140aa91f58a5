//! `pidail/errors.h`: status codes and the thread-local message of the last failure.

use crate::base::pidail_status;
use std::os::raw::c_char;

/// `enum pidail_status_code`: values are pinned forever; new codes are only appended.
pub type pidail_status_code = i32;
pub const PIDAIL_OK: pidail_status_code = 0;
pub const PIDAIL_ERROR: pidail_status_code = -1;
pub const PIDAIL_EINVAL: pidail_status_code = -2;
pub const PIDAIL_EDEF: pidail_status_code = -3;
pub const PIDAIL_ENOMEM: pidail_status_code = -4;
pub const PIDAIL_ESHAPE: pidail_status_code = -5;
pub const PIDAIL_ESTATE: pidail_status_code = -6;
pub const PIDAIL_EIO: pidail_status_code = -7;
pub const PIDAIL_EFORMAT: pidail_status_code = -8;
pub const PIDAIL_ENOTFOUND: pidail_status_code = -9;
pub const PIDAIL_EUNSUPPORTED: pidail_status_code = -10;
pub const PIDAIL_ECANCELLED: pidail_status_code = -11;
pub const PIDAIL_ENUMERIC: pidail_status_code = -12;
pub const PIDAIL_EINTERNAL: pidail_status_code = -13;

extern "C" {
    pub fn pidail_last_error_message() -> *const c_char;
    pub fn pidail_clear_error();
    pub fn pidail_status_string(status: pidail_status) -> *const c_char;
}
