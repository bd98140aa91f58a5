//! Deep Q-learning from demonstrations (and double DQN without them).

use super::{trained, Evaluation, Network};
use crate::dataset::Dataset;
use crate::defs::{default_from_library, library_defaults, shared_fields};
use crate::env::{Env, VecEnv};
use crate::error::Result;
use crate::policy::Policy;
use crate::progress::ProgressFn;
use pidail_sys as sys;
use std::ptr;

/// Options of [`dqfd_train`]; `Default` is the library's (Hester et al.'s
/// losses on a 2 x 256 ReLU dueling network, 100,000 steps).
#[derive(Debug)]
pub struct Dqfd<'a> {
    /// Hidden layers.
    pub network: Network,
    /// A dueling head, Q = V + A - mean(A).
    pub dueling: bool,
    /// Environment steps, >= 0.
    pub total_steps: i64,
    /// Gradient steps on the demonstrations alone first, >= 0.
    pub pretrain_steps: i64,
    /// 2 .. 65536.
    pub batch_size: i32,
    /// Adam's, > 0.
    pub learning_rate: f64,
    /// Discount, 0 .. 1.
    pub gamma: f64,
    /// n of the n-step return, 1 .. 1000.
    pub n_step: i32,
    /// Large-margin loss's margin, >= 0.
    pub margin: f64,
    /// Weight of the n-step loss, >= 0.
    pub lambda_n: f64,
    /// Weight of the large-margin loss, >= 0.
    pub lambda_e: f64,
    /// L2 on the weights, 0 .. 1.
    pub lambda_l2: f64,
    /// Gradient steps between target updates, >= 1.
    pub target_update: i64,
    /// target <- tau online + (1 - tau) target, (0, 1].
    pub target_tau: f64,
    /// Agent transitions kept, 1 .. 2^32.
    pub buffer_size: i64,
    /// Priority exponent, 0 .. 1 (0: uniform replay).
    pub per_alpha: f64,
    /// Importance-weight exponent at the start, annealed to 1.
    pub per_beta0: f64,
    /// Priority floor, > 0.
    pub per_eps: f64,
    /// Priority bonus of demonstrations, >= 0.
    pub demo_bonus: f64,
    /// Epsilon-greedy exploration at the first step, 0 .. 1.
    pub epsilon_start: f64,
    /// ... and after `epsilon_decay_steps` (linear).
    pub epsilon_end: f64,
    /// >= 0.
    pub epsilon_decay_steps: i64,
    /// Environment steps per gradient step, >= 1.
    pub train_every: i32,
    /// Weights, sampling, exploration and the first reset.
    pub seed: u64,
    /// Greedy evaluation every `every` environment steps (not in the training env).
    pub eval: Option<Evaluation<'a>>,
    /// Called as training goes (stage "dqfd", metrics "loss" and "eval_return").
    pub progress: ProgressFn<'a>,
    /// Clip the gradients' global L2 norm, >= 0 (0: none).
    pub max_grad_norm: f64,
}

shared_fields!(Dqfd<'a>, sys::pidail_dqfd_def,
    |d| { network: Network::from_raw(&d.network), eval: None, progress: ProgressFn::none() },
    [
        dueling, total_steps, pretrain_steps, batch_size, learning_rate, gamma, n_step, margin, lambda_n, lambda_e,
        lambda_l2, target_update, target_tau, buffer_size, per_alpha, per_beta0, per_eps, demo_bonus, epsilon_start,
        epsilon_end, epsilon_decay_steps, train_every, seed, max_grad_norm,
    ]
);

impl<'a> Dqfd<'a> {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<Dqfd<'a>> {
        // SAFETY: the def and its own def_init.
        Ok(Dqfd::from_def(&unsafe { library_defaults(sys::pidail_dqfd_def_init) }?))
    }

    /// Set the progress closure.
    pub fn with_progress<F: FnMut(&crate::Progress<'_>) -> bool + 'a>(mut self, callback: F) -> Dqfd<'a> {
        self.progress = ProgressFn::new(callback);
        self
    }

    fn to_def(&self) -> Result<sys::pidail_dqfd_def> {
        // SAFETY: the def and its own def_init.
        let mut d = unsafe { library_defaults(sys::pidail_dqfd_def_init) }?;
        self.copy_shared(&mut d);
        d.network = self.network.to_raw()?;
        d.eval = Evaluation::raw(&self.eval, d.eval);
        Ok(d)
    }

    /// Runs `call` with the complete def, progress included.
    fn train(&self, call: impl FnOnce(&sys::pidail_dqfd_def, *mut *mut sys::pidail_policy) -> i32) -> Result<Policy> {
        let mut def = self.to_def()?;
        self.progress.with_raw(|progress, user_data| {
            def.progress = progress;
            def.user_data = user_data;
            trained(|out| call(&def, out))
        })?
    }
}

default_from_library!(Dqfd<'a>);

/// DQfD in `env` (discrete actions) from `demos`; with `demos` `None` (or
/// empty) this is double DQN with the same options.
pub fn dqfd_train(env: &mut Env, demos: Option<&Dataset>, options: &Dqfd<'_>) -> Result<Policy> {
    let demos = demos.map_or(ptr::null(), |d| d.as_ptr() as *const _);
    // SAFETY: valid handles or NULL, a complete def.
    options.train(|def, out| unsafe { sys::pidail_dqfd_train(env.as_ptr(), demos, def, out) })
}

/// [`dqfd_train`] acting in every copy of a vector environment each step;
/// `total_steps` counts the stored transitions of all copies.
pub fn dqfd_train_vec(env: &mut VecEnv, demos: Option<&Dataset>, options: &Dqfd<'_>) -> Result<Policy> {
    let demos = demos.map_or(ptr::null(), |d| d.as_ptr() as *const _);
    // SAFETY: valid handles or NULL, a complete def.
    options.train(|def, out| unsafe { sys::pidail_dqfd_train_vec(env.as_ptr(), demos, def, out) })
}
