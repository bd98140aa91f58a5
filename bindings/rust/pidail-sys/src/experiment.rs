//! `pidail/experiment.h`: the with/without-pruning experiment.

use crate::base::{pidail_progress_fn, pidail_status};
use std::os::raw::c_char;
use std::os::raw::c_void;

extern "C" {
    pub fn pidail_experiment_check(config_json: *const c_char, source: *const c_char) -> pidail_status;
    pub fn pidail_experiment_run(
        config_json: *const c_char,
        source: *const c_char,
        output_dir: *const c_char,
        progress: pidail_progress_fn,
        user_data: *mut c_void,
    ) -> pidail_status;
}
