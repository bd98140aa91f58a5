//! `pidail/learn.h`: policies, behavior cloning, tabular learners, DQfD, SQIL, evaluation.

use crate::base::{pidail_progress_fn, pidail_status};
use crate::cluster::{pidail_clustering, pidail_matrix_view};
use crate::dataset::pidail_dataset;
use crate::env::{pidail_env, pidail_space, pidail_vec_env};
use std::os::raw::{c_char, c_void};

crate::opaque_handle!(
    /// Opaque policy; release with `pidail_policy_free`.
    pidail_policy
);

/// A host's policy, for `pidail_policy_create_custom`.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_policy_callbacks {
    pub struct_size: u32,
    pub obs_dim: i32,
    pub action_space: pidail_space,
    pub act:
        Option<unsafe extern "C" fn(user_data: *mut c_void, obs: *const f32, action_out: *mut f32) -> pidail_status>,
    pub destroy: Option<unsafe extern "C" fn(user_data: *mut c_void)>,
    pub user_data: *mut c_void,
}

/// `enum pidail_activation`.
pub type pidail_activation = i32;
pub const PIDAIL_ACTIVATION_TANH: pidail_activation = 0;
pub const PIDAIL_ACTIVATION_RELU: pidail_activation = 1;

/// A network's hidden layers, embedded in learner defs.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_network_def {
    pub n_hidden: i32,
    pub hidden: [i32; 8],
    pub activation: pidail_activation,
}

/// Optional evaluation during training.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_eval_def {
    pub env: *mut pidail_env,
    pub episodes: i32,
    pub every: i64,
    pub seed: u64,
}

/// Options of `pidail_bc_train`; fill with `pidail_bc_def_init`.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_bc_def {
    pub struct_size: u32,
    pub network: pidail_network_def,
    pub epochs: i32,
    pub batch_size: i32,
    pub learning_rate: f64,
    pub ent_weight: f64,
    pub l2_weight: f64,
    pub normalize_observations: bool,
    pub seed: u64,
    pub eval: pidail_eval_def,
    pub progress: pidail_progress_fn,
    pub user_data: *mut c_void,
    pub max_grad_norm: f64,
}

/// Options of `pidail_tabular_train`; fill with `pidail_tabular_def_init`.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_tabular_def {
    pub struct_size: u32,
    pub grid_bins: i32,
    pub learning_rate: f64,
    pub gamma: f64,
    pub epsilon: f64,
    pub q_steps: i64,
    pub seed: u64,
    pub progress: pidail_progress_fn,
    pub user_data: *mut c_void,
}

/// Options of `pidail_dqfd_train`; fill with `pidail_dqfd_def_init`.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_dqfd_def {
    pub struct_size: u32,
    pub network: pidail_network_def,
    pub dueling: bool,
    pub total_steps: i64,
    pub pretrain_steps: i64,
    pub batch_size: i32,
    pub learning_rate: f64,
    pub gamma: f64,
    pub n_step: i32,
    pub margin: f64,
    pub lambda_n: f64,
    pub lambda_e: f64,
    pub lambda_l2: f64,
    pub target_update: i64,
    pub target_tau: f64,
    pub buffer_size: i64,
    pub per_alpha: f64,
    pub per_beta0: f64,
    pub per_eps: f64,
    pub demo_bonus: f64,
    pub epsilon_start: f64,
    pub epsilon_end: f64,
    pub epsilon_decay_steps: i64,
    pub train_every: i32,
    pub seed: u64,
    pub eval: pidail_eval_def,
    pub progress: pidail_progress_fn,
    pub user_data: *mut c_void,
    pub max_grad_norm: f64,
}

/// Options of `pidail_sqil_train`; fill with `pidail_sqil_def_init`.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_sqil_def {
    pub struct_size: u32,
    pub network: pidail_network_def,
    pub total_steps: i64,
    pub batch_size: i32,
    pub learning_rate: f64,
    pub gamma: f64,
    pub temperature: f64,
    pub target_update: i64,
    pub target_tau: f64,
    pub buffer_size: i64,
    pub train_every: i32,
    pub seed: u64,
    pub eval: pidail_eval_def,
    pub progress: pidail_progress_fn,
    pub user_data: *mut c_void,
    pub max_grad_norm: f64,
}

/// What `pidail_evaluate` measured (the caller sets `struct_size`).
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_eval_result {
    pub struct_size: u32,
    pub episodes: i32,
    pub mean_return: f64,
    pub std_return: f64,
    pub stderr_return: f64,
    pub mean_length: f64,
}

extern "C" {
    pub fn pidail_policy_observation_dim(p: *const pidail_policy) -> i32;
    pub fn pidail_policy_action_space(p: *const pidail_policy, out: *mut pidail_space) -> pidail_status;
    pub fn pidail_policy_act(
        p: *const pidail_policy,
        obs: *const f32,
        obs_len: usize,
        action_out: *mut f32,
        capacity: usize,
    ) -> pidail_status;
    pub fn pidail_policy_act_discrete(
        p: *const pidail_policy,
        obs: *const f32,
        obs_len: usize,
        action_out: *mut i32,
    ) -> pidail_status;
    pub fn pidail_policy_act_batch(
        p: *const pidail_policy,
        obs: *const pidail_matrix_view,
        actions_out: *mut f32,
        capacity: usize,
    ) -> pidail_status;
    pub fn pidail_policy_save(p: *const pidail_policy, path: *const c_char) -> pidail_status;
    pub fn pidail_policy_load(path: *const c_char, out: *mut *mut pidail_policy) -> pidail_status;
    pub fn pidail_policy_free(p: *mut pidail_policy);
    pub fn pidail_policy_create_custom(
        callbacks: *const pidail_policy_callbacks,
        out: *mut *mut pidail_policy,
    ) -> pidail_status;
    pub fn pidail_bc_def_init(def: *mut pidail_bc_def, size: usize) -> pidail_status;
    pub fn pidail_bc_train(
        demos: *const pidail_dataset,
        def: *const pidail_bc_def,
        out: *mut *mut pidail_policy,
    ) -> pidail_status;
    pub fn pidail_tabular_def_init(def: *mut pidail_tabular_def, size: usize) -> pidail_status;
    pub fn pidail_tabular_train(
        demos: *const pidail_dataset,
        states: *const pidail_clustering,
        def: *const pidail_tabular_def,
        env: *mut pidail_env,
        out: *mut *mut pidail_policy,
    ) -> pidail_status;
    pub fn pidail_dqfd_def_init(def: *mut pidail_dqfd_def, size: usize) -> pidail_status;
    pub fn pidail_dqfd_train(
        env: *mut pidail_env,
        demos: *const pidail_dataset,
        def: *const pidail_dqfd_def,
        out: *mut *mut pidail_policy,
    ) -> pidail_status;
    pub fn pidail_sqil_def_init(def: *mut pidail_sqil_def, size: usize) -> pidail_status;
    pub fn pidail_sqil_train(
        env: *mut pidail_env,
        demos: *const pidail_dataset,
        def: *const pidail_sqil_def,
        out: *mut *mut pidail_policy,
    ) -> pidail_status;
    pub fn pidail_dqfd_train_vec(
        env: *mut pidail_vec_env,
        demos: *const pidail_dataset,
        def: *const pidail_dqfd_def,
        out: *mut *mut pidail_policy,
    ) -> pidail_status;
    pub fn pidail_sqil_train_vec(
        env: *mut pidail_vec_env,
        demos: *const pidail_dataset,
        def: *const pidail_sqil_def,
        out: *mut *mut pidail_policy,
    ) -> pidail_status;
    pub fn pidail_evaluate(
        p: *const pidail_policy,
        env: *mut pidail_env,
        episodes: i32,
        seed: u64,
        out: *mut pidail_eval_result,
    ) -> pidail_status;
}
