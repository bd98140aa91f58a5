//! `pidail/base.h`: the status type, progress reports and their callback.

use std::os::raw::c_char;
use std::os::raw::c_void;

/// Result of every fallible call: `PIDAIL_OK` (0) or a negative code from `errors.h`.
pub type pidail_status = i32;

/// What a long-running call reports to its progress callback; valid only during the callback.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_progress {
    pub struct_size: u32,
    pub stage: *const c_char,
    pub done: i64,
    pub total: i64,
    pub n_metrics: i32,
    pub metric_names: *const *const c_char,
    pub metric_values: *const f64,
}

/// Progress callback of long calls: return 0 to continue, anything else to cancel.
pub type pidail_progress_fn =
    Option<unsafe extern "C" fn(progress: *const pidail_progress, user_data: *mut c_void) -> pidail_status>;
