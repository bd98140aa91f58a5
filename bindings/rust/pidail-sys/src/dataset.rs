//! `pidail/dataset.h`: demonstration datasets.

use crate::base::pidail_status;
use std::os::raw::{c_char, c_void};

crate::opaque_handle!(
    /// Opaque dataset handle; release with `pidail_dataset_free`.
    pidail_dataset
);

/// `enum pidail_action_kind`.
pub type pidail_action_kind = i32;
pub const PIDAIL_ACTION_DISCRETE: pidail_action_kind = 0;
pub const PIDAIL_ACTION_CONTINUOUS: pidail_action_kind = 1;

/// Borrowed, read-only columns of a dataset (the caller sets `struct_size`).
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_dataset_view {
    pub struct_size: u32,
    pub size: i64,
    pub obs_dim: i32,
    pub action_dim: i32,
    pub action_count: i32,
    pub kind: pidail_action_kind,
    pub obs: *const f32,
    pub next_obs: *const f32,
    pub discrete_actions: *const i32,
    pub continuous_actions: *const f32,
    pub rewards: *const f32,
    pub terminated: *const u8,
    pub truncated: *const u8,
    pub episode: *const i64,
    pub step: *const i64,
    pub demonstrator: *const i32,
    pub deviated: *const u8,
    pub episode_count: i64,
}

/// `enum pidail_file_format`.
pub type pidail_file_format = i32;
pub const PIDAIL_FORMAT_AUTO: pidail_file_format = 0;
pub const PIDAIL_FORMAT_NPZ: pidail_file_format = 1;
pub const PIDAIL_FORMAT_MINARI: pidail_file_format = 2;
pub const PIDAIL_FORMAT_D4RL: pidail_file_format = 3;

/// Options of `pidail_dataset_load_ex`; fill with `pidail_dataset_load_def_init`.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_dataset_load_def {
    pub struct_size: u32,
    pub format: pidail_file_format,
    pub memory_limit: u64,
    pub max_episode_steps: i64,
}

extern "C" {
    pub fn pidail_dataset_create(
        out: *mut *mut pidail_dataset,
        obs_dim: i32,
        kind: pidail_action_kind,
        action_dim_or_count: i32,
    ) -> pidail_status;
    pub fn pidail_dataset_add_episode(
        ds: *mut pidail_dataset,
        steps: i64,
        obs: *const f32,
        actions: *const c_void,
        rewards: *const f32,
        terminated: bool,
        demonstrator_id: i32,
        deviated: *const u8,
    ) -> pidail_status;
    pub fn pidail_dataset_view_get(ds: *const pidail_dataset, out: *mut pidail_dataset_view) -> pidail_status;
    pub fn pidail_dataset_select(
        ds: *const pidail_dataset,
        keep: *const u8,
        n: usize,
        out: *mut *mut pidail_dataset,
    ) -> pidail_status;
    pub fn pidail_dataset_append(dst: *mut pidail_dataset, src: *const pidail_dataset) -> pidail_status;
    pub fn pidail_dataset_save(ds: *const pidail_dataset, path: *const c_char) -> pidail_status;
    pub fn pidail_dataset_load_def_init(def: *mut pidail_dataset_load_def, size: usize) -> pidail_status;
    pub fn pidail_dataset_load_ex(
        path: *const c_char,
        def: *const pidail_dataset_load_def,
        out: *mut *mut pidail_dataset,
    ) -> pidail_status;
    pub fn pidail_dataset_load(path: *const c_char, out: *mut *mut pidail_dataset) -> pidail_status;
    pub fn pidail_dataset_free(ds: *mut pidail_dataset);
}
