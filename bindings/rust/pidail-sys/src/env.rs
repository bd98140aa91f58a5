//! `pidail/env.h`: built-in, host-defined and vector environments.

use crate::base::pidail_status;
use std::os::raw::{c_char, c_void};

/// `reset` without reseeding: continue the environment's random stream.
pub const PIDAIL_SEED_NONE: u64 = u64::MAX;

crate::opaque_handle!(
    /// Opaque environment; release with `pidail_env_free`.
    pidail_env
);

/// `enum pidail_space_kind`.
pub type pidail_space_kind = i32;
pub const PIDAIL_SPACE_DISCRETE: pidail_space_kind = 0;
pub const PIDAIL_SPACE_BOX: pidail_space_kind = 1;

/// An observation or action space (the caller sets `struct_size`).
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_space {
    pub struct_size: u32,
    pub kind: pidail_space_kind,
    pub n: i32,
    pub dim: i32,
    pub low: *const f32,
    pub high: *const f32,
}

/// What one step returned besides the observation (the caller sets `struct_size`).
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_step_result {
    pub struct_size: u32,
    pub reward: f64,
    pub terminated: bool,
    pub truncated: bool,
}

/// A host-defined environment's spaces and callbacks, for `pidail_env_create_custom`.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_env_callbacks {
    pub struct_size: u32,
    pub observation_space: pidail_space,
    pub action_space: pidail_space,
    pub max_episode_steps: i32,
    pub reset: Option<unsafe extern "C" fn(user_data: *mut c_void, seed: u64, obs_out: *mut f32) -> pidail_status>,
    pub step: Option<
        unsafe extern "C" fn(
            user_data: *mut c_void,
            action: *const f32,
            obs_out: *mut f32,
            out: *mut pidail_step_result,
        ) -> pidail_status,
    >,
    pub destroy: Option<unsafe extern "C" fn(user_data: *mut c_void)>,
    pub user_data: *mut c_void,
}

crate::opaque_handle!(
    /// n copies of a built-in environment stepped in parallel; release with `pidail_vec_env_free`.
    pidail_vec_env
);

extern "C" {
    pub fn pidail_env_make(id: *const c_char, options: *const c_char, out: *mut *mut pidail_env) -> pidail_status;
    pub fn pidail_env_observation_space(env: *const pidail_env, out: *mut pidail_space) -> pidail_status;
    pub fn pidail_env_action_space(env: *const pidail_env, out: *mut pidail_space) -> pidail_status;
    pub fn pidail_env_reset(env: *mut pidail_env, seed: u64, obs_out: *mut f32, capacity: usize) -> pidail_status;
    pub fn pidail_env_step(
        env: *mut pidail_env,
        action: *const f32,
        action_len: usize,
        obs_out: *mut f32,
        capacity: usize,
        out: *mut pidail_step_result,
    ) -> pidail_status;
    pub fn pidail_env_step_discrete(
        env: *mut pidail_env,
        action: i32,
        obs_out: *mut f32,
        capacity: usize,
        out: *mut pidail_step_result,
    ) -> pidail_status;
    pub fn pidail_env_get_state(
        env: *const pidail_env,
        state_out: *mut f64,
        capacity: usize,
        len_out: *mut usize,
    ) -> pidail_status;
    pub fn pidail_env_set_state(env: *mut pidail_env, state: *const f64, len: usize) -> pidail_status;
    pub fn pidail_env_render(
        env: *const pidail_env,
        rgb_out: *mut u8,
        capacity: usize,
        width: i32,
        height: i32,
    ) -> pidail_status;
    pub fn pidail_env_free(env: *mut pidail_env);
    pub fn pidail_env_create_custom(callbacks: *const pidail_env_callbacks, out: *mut *mut pidail_env)
        -> pidail_status;
    pub fn pidail_vec_env_make(
        id: *const c_char,
        options: *const c_char,
        n: i32,
        threads: i32,
        out: *mut *mut pidail_vec_env,
    ) -> pidail_status;
    pub fn pidail_vec_env_size(v: *const pidail_vec_env) -> i32;
    pub fn pidail_vec_env_observation_space(v: *const pidail_vec_env, out: *mut pidail_space) -> pidail_status;
    pub fn pidail_vec_env_action_space(v: *const pidail_vec_env, out: *mut pidail_space) -> pidail_status;
    pub fn pidail_vec_env_reset(v: *mut pidail_vec_env, seed: u64, obs_out: *mut f32, capacity: usize)
        -> pidail_status;
    pub fn pidail_vec_env_step(
        v: *mut pidail_vec_env,
        actions: *const f32,
        actions_len: usize,
        obs_out: *mut f32,
        obs_capacity: usize,
        rewards: *mut f64,
        terminated: *mut u8,
        truncated: *mut u8,
        n: usize,
    ) -> pidail_status;
    pub fn pidail_vec_env_free(v: *mut pidail_vec_env);
}
