//! `pidail/demo.h`: built-in experts, noise, and collecting demonstrations.

use crate::base::pidail_status;
use crate::dataset::pidail_dataset;
use crate::env::pidail_env;
use crate::learn::pidail_policy;
use std::os::raw::c_char;

/// `enum pidail_noise_kind`.
pub type pidail_noise_kind = i32;
pub const PIDAIL_NOISE_NONE: pidail_noise_kind = 0;
pub const PIDAIL_NOISE_EPSILON: pidail_noise_kind = 1;
pub const PIDAIL_NOISE_GAUSSIAN: pidail_noise_kind = 2;
pub const PIDAIL_NOISE_INDECISIVE: pidail_noise_kind = 3;

/// Options of `pidail_collect`'s noise; fill with `pidail_noise_def_init`.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_noise_def {
    pub struct_size: u32,
    pub kind: pidail_noise_kind,
    pub epsilon: f64,
    pub sigma: f64,
    pub region_fraction: f64,
    pub regions: i32,
    pub seed: u64,
    pub deviation_norm: f64,
    pub region_episodes: i32,
}

extern "C" {
    pub fn pidail_expert_make(
        env_id: *const c_char,
        options: *const c_char,
        out: *mut *mut pidail_policy,
    ) -> pidail_status;
    pub fn pidail_noise_def_init(def: *mut pidail_noise_def, size: usize) -> pidail_status;
    pub fn pidail_collect(
        env: *mut pidail_env,
        demonstrator: *const pidail_policy,
        noise: *const pidail_noise_def,
        episodes: i32,
        seed: u64,
        demonstrator_id: i32,
        out: *mut *mut pidail_dataset,
    ) -> pidail_status;
}
