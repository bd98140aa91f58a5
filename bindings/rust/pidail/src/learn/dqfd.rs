//! Deep Q-learning from demonstrations (and double DQN without them).

use super::OffPolicy;
use crate::dataset::Dataset;
use crate::defs::{default_from_library, library_defaults, shared_fields};
use crate::env::{Env, VecEnv};
use crate::error::Result;
use crate::policy::Policy;
use pidail_sys as sys;
use std::ptr;

/// Options of [`dqfd_train`]; `Default` is the library's (Hester et al.'s
/// losses on a 2 x 256 ReLU dueling network; Adam 5e-4 with gradients
/// clipped to 10; buffer 100,000, batch 64; target copied every 500 steps;
/// 100,000 environment steps, one gradient step each; gamma 0.99).
///
/// ```no_run
/// # fn main() -> pidail::Result<()> {
/// let mut env = pidail::Env::make("CartPole-v1", None)?;
/// let mut dqfd = pidail::Dqfd { pretrain_steps: 1000, ..Default::default() };
/// dqfd.off_policy.schedule.total_steps = 20_000;
/// let policy = pidail::dqfd_train(&mut env, None, &dqfd)?;
/// # Ok(())
/// # }
/// ```
#[derive(Debug)]
pub struct Dqfd<'a> {
    /// What every off-policy learner shares: network, optimiser, replay,
    /// target network, schedule, discount, seed, evaluation and progress.
    pub off_policy: OffPolicy<'a>,
    /// A dueling head, Q = V + A - mean(A).
    pub dueling: bool,
    /// Gradient steps on the demonstrations alone first, >= 0.
    pub pretrain_steps: i64,
    /// n of the n-step return, 1 .. 1000.
    pub n_step: i32,
    /// Large-margin loss's margin, >= 0.
    pub margin: f64,
    /// Weight of the n-step loss, >= 0.
    pub lambda_n: f64,
    /// Weight of the large-margin loss, >= 0.
    pub lambda_e: f64,
    /// L2 on the weights (Adam's weight decay), 0 .. 1.
    pub lambda_l2: f64,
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
}

shared_fields!(Dqfd<'a>, sys::pidail_dqfd_def,
    |d| { off_policy: OffPolicy::from_def(&d.off_policy) },
    [
        dueling, pretrain_steps, n_step, margin, lambda_n, lambda_e, lambda_l2, per_alpha, per_beta0, per_eps,
        demo_bonus, epsilon_start, epsilon_end, epsilon_decay_steps,
    ]
);

impl<'a> Dqfd<'a> {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<Dqfd<'a>> {
        // SAFETY: the def and its own def_init.
        Ok(Dqfd::from_def(&unsafe { library_defaults(sys::pidail_dqfd_def_init) }?))
    }

    /// Set the progress closure (`off_policy.progress`).
    pub fn with_progress<F: FnMut(&crate::Progress<'_>) -> bool + 'a>(mut self, callback: F) -> Dqfd<'a> {
        self.off_policy = self.off_policy.with_progress(callback);
        self
    }

    fn to_def(&self) -> Result<sys::pidail_dqfd_def> {
        // SAFETY: the def and its own def_init.
        let mut d = unsafe { library_defaults(sys::pidail_dqfd_def_init) }?;
        self.copy_shared(&mut d);
        d.off_policy = self.off_policy.to_raw(d.off_policy)?;
        Ok(d)
    }
}

default_from_library!(Dqfd<'a>);

/// DQfD in `env` (discrete actions) from `demos`; with `demos` `None` (or
/// empty) this is double DQN with the same options.
pub fn dqfd_train(env: &mut Env, demos: Option<&Dataset>, options: &Dqfd<'_>) -> Result<Policy> {
    let demos = demos.map_or(ptr::null(), |d| d.as_ptr() as *const _);
    // SAFETY: valid handles or NULL, a complete def.
    options
        .off_policy
        .train(options.to_def()?, |def, out| unsafe { sys::pidail_dqfd_train(env.as_ptr(), demos, def, out) })
}

/// [`dqfd_train`] acting in every copy of a vector environment each step;
/// `off_policy.schedule.total_steps` counts the stored transitions of all copies.
pub fn dqfd_train_vec(env: &mut VecEnv, demos: Option<&Dataset>, options: &Dqfd<'_>) -> Result<Policy> {
    let demos = demos.map_or(ptr::null(), |d| d.as_ptr() as *const _);
    // SAFETY: valid handles or NULL, a complete def.
    options
        .off_policy
        .train(options.to_def()?, |def, out| unsafe { sys::pidail_dqfd_train_vec(env.as_ptr(), demos, def, out) })
}
