//! `pidail/version.h`: the headers' version (constants) and the loaded library's (functions).

use std::os::raw::c_char;

pub const PIDAIL_VERSION_MAJOR: u32 = 0;
pub const PIDAIL_VERSION_MINOR: u32 = 1;
pub const PIDAIL_VERSION_PATCH: u32 = 0;
/// `PIDAIL_VERSION_STRING` without the C terminator.
pub const PIDAIL_VERSION_STRING: &str = "0.1.0";
/// MAJOR * 10000 + MINOR * 100 + PATCH.
pub const PIDAIL_VERSION_NUMBER: u32 = PIDAIL_VERSION_MAJOR * 10000 + PIDAIL_VERSION_MINOR * 100 + PIDAIL_VERSION_PATCH;
/// `(MAJOR << 16) | MINOR` before 1.0, `MAJOR << 16` after: changes exactly with the SONAME.
pub const PIDAIL_ABI_VERSION: u32 =
    PIDAIL_VERSION_MAJOR * 65536 + if PIDAIL_VERSION_MAJOR == 0 { PIDAIL_VERSION_MINOR } else { 0 };

extern "C" {
    pub fn pidail_version_number() -> u32;
    pub fn pidail_version_string() -> *const c_char;
    pub fn pidail_abi_version() -> u32;
}
