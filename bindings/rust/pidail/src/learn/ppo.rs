//! Proximal policy optimisation.

use super::{trained, Evaluation, Network, Optimizer};
use crate::defs::{default_from_library, library_defaults, shared_fields};
use crate::env::{Env, VecEnv};
use crate::error::{invalid, Result};
use crate::policy::Policy;
use crate::progress::ProgressFn;
use pidail_sys as sys;

/// How a PPO option changes over training.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ScheduleShape {
    /// The value throughout.
    Constant,
    /// From the value at the start to 0 at `total_steps` (rl-baselines3-zoo's `lin_`).
    Linear,
}

impl ScheduleShape {
    fn from_raw(raw: sys::pidail_schedule_shape) -> ScheduleShape {
        if raw == sys::PIDAIL_SCHEDULE_LINEAR {
            ScheduleShape::Linear
        } else {
            ScheduleShape::Constant
        }
    }

    fn to_raw(self) -> sys::pidail_schedule_shape {
        match self {
            ScheduleShape::Constant => sys::PIDAIL_SCHEDULE_CONSTANT,
            ScheduleShape::Linear => sys::PIDAIL_SCHEDULE_LINEAR,
        }
    }
}

/// Options of [`ppo_train`]; `Default` is the library's (stable-baselines3's
/// PPO: 2 x 64 tanh actor and critic, Adam 3e-4 with the gradient norm
/// clipped to 0.5, n_steps 2048, batch 64, 10 epochs, gamma 0.99, GAE lambda
/// 0.95, clip 0.2, advantages normalised, ent_coef 0, vf_coef 0.5; 100,000
/// steps).
///
/// ```no_run
/// # fn main() -> pidail::Result<()> {
/// // rl-baselines3-zoo's CartPole-v1 settings.
/// let mut envs = pidail::VecEnv::make("CartPole-v1", None, 8, 1)?;
/// let ppo = pidail::Ppo {
///     n_steps: 32,
///     batch_size: 256,
///     gae_lambda: 0.8,
///     gamma: 0.98,
///     n_epochs: 20,
///     optimizer: pidail::Optimizer { learning_rate: 1e-3, max_grad_norm: 0.5 },
///     learning_rate_schedule: pidail::ScheduleShape::Linear,
///     clip_range_schedule: pidail::ScheduleShape::Linear,
///     ..Default::default()
/// };
/// let policy = pidail::ppo_train_vec(&mut envs, &ppo)?;
/// # Ok(())
/// # }
/// ```
#[derive(Debug)]
pub struct Ppo<'a> {
    /// The actor's hidden layers.
    pub policy_network: Network,
    /// The critic's hidden layers (a separate network).
    pub value_network: Network,
    /// Adam's step size and the global gradient-norm clip.
    pub optimizer: Optimizer,
    /// How the step size changes.
    pub learning_rate_schedule: ScheduleShape,
    /// Environment steps of all copies, >= 0.
    pub total_steps: i64,
    /// Steps per copy per rollout, >= 1.
    pub n_steps: i32,
    /// Minibatch size, >= 2 (>= 1 without `normalize_advantage`).
    pub batch_size: i32,
    /// Passes over each rollout, >= 1.
    pub n_epochs: i32,
    /// Discount, 0 .. 1.
    pub gamma: f64,
    /// GAE's lambda, 0 .. 1.
    pub gae_lambda: f64,
    /// The surrogate's clip range, > 0.
    pub clip_range: f64,
    /// How the clip range changes.
    pub clip_range_schedule: ScheduleShape,
    /// Clip the value's change to this, >= 0; 0: no clipping.
    pub clip_range_vf: f64,
    /// Standardise advantages per minibatch.
    pub normalize_advantage: bool,
    /// Weight of the entropy bonus, >= 0.
    pub ent_coef: f64,
    /// Weight of the value loss, >= 0.
    pub vf_coef: f64,
    /// > 0: stop a rollout's epochs when the approximate KL passes 1.5 target_kl; 0: never.
    pub target_kl: f64,
    /// Continuous actions: the Gaussian's initial log-std, -20 .. 20.
    pub log_std_init: f64,
    /// Running observation normalisation, its mean and std kept in the policy.
    pub normalize_observations: bool,
    /// Rewards scaled by the std of the discounted return.
    pub normalize_rewards: bool,
    /// Normalised observations clipped to +-this during training, > 0.
    pub clip_observations: f64,
    /// Scaled rewards clipped to +-this, > 0.
    pub clip_rewards: f64,
    /// Weights, sampling, minibatches and the first reset (copy i: seed + i).
    pub seed: u64,
    /// Evaluation each time the steps pass a multiple of `every`; `None`: none.
    pub eval: Option<Evaluation<'a>>,
    /// Called after every rollout's update (stage "ppo").
    pub progress: ProgressFn<'a>,
}

shared_fields!(pub(crate) Ppo<'a>, sys::pidail_ppo_def,
    |d| {
        policy_network: Network::from_raw(&d.policy_network),
        value_network: Network::from_raw(&d.value_network),
        optimizer: Optimizer::from_def(&d.optimizer),
        learning_rate_schedule: ScheduleShape::from_raw(d.learning_rate_schedule),
        clip_range_schedule: ScheduleShape::from_raw(d.clip_range_schedule),
        eval: None,
        progress: ProgressFn::none(),
    },
    [
        total_steps, n_steps, batch_size, n_epochs, gamma, gae_lambda, clip_range, clip_range_vf,
        normalize_advantage, ent_coef, vf_coef, target_kl, log_std_init, normalize_observations, normalize_rewards,
        clip_observations, clip_rewards, seed,
    ]
);

impl<'a> Ppo<'a> {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<Ppo<'a>> {
        // SAFETY: the def and its own def_init.
        Ok(Ppo::from_def(&unsafe { library_defaults(sys::pidail_ppo_def_init) }?))
    }

    /// Set the progress closure.
    pub fn with_progress<F: FnMut(&crate::Progress<'_>) -> bool + 'a>(mut self, callback: F) -> Ppo<'a> {
        self.progress = ProgressFn::new(callback);
        self
    }

    fn to_def(&self) -> Result<sys::pidail_ppo_def> {
        // SAFETY: the def and its own def_init.
        self.to_raw(unsafe { library_defaults(sys::pidail_ppo_def_init) }?)
    }

    /// `d` (a filled def: the defaults, or GAIL's embedded one) with these
    /// options written over it, the progress left as it was.
    pub(crate) fn to_raw(&self, mut d: sys::pidail_ppo_def) -> Result<sys::pidail_ppo_def> {
        self.copy_shared(&mut d);
        d.policy_network = self.policy_network.to_raw().map_err(|e| invalid(format!("policy_{}", e.message)))?;
        d.value_network = self.value_network.to_raw().map_err(|e| invalid(format!("value_{}", e.message)))?;
        d.optimizer = self.optimizer.to_raw();
        d.learning_rate_schedule = self.learning_rate_schedule.to_raw();
        d.clip_range_schedule = self.clip_range_schedule.to_raw();
        d.eval = Evaluation::raw(&self.eval, d.eval);
        Ok(d)
    }

    fn train(&self, call: impl FnOnce(&sys::pidail_ppo_def, *mut *mut sys::pidail_policy) -> i32) -> Result<Policy> {
        let mut def = self.to_def()?;
        self.progress.with_raw(|progress, user_data| {
            def.progress = progress;
            def.user_data = user_data;
            trained(|out| call(&def, out))
        })?
    }
}

default_from_library!(Ppo<'a>);

/// PPO in `env` (built-in or a host's): a categorical policy for discrete
/// actions (acting by argmax), a diagonal Gaussian with a state-independent
/// log-std for continuous ones (acting by its mean).
pub fn ppo_train(env: &mut Env, options: &Ppo<'_>) -> Result<Policy> {
    // SAFETY: a valid handle, a complete def.
    options.train(|def, out| unsafe { sys::pidail_ppo_train(env.as_ptr(), def, out) })
}

/// [`ppo_train`] acting in every copy of a vector environment each step
/// (`n_steps` per copy per rollout); the result does not depend on its threads.
pub fn ppo_train_vec(env: &mut VecEnv, options: &Ppo<'_>) -> Result<Policy> {
    // SAFETY: a valid handle, a complete def.
    options.train(|def, out| unsafe { sys::pidail_ppo_train_vec(env.as_ptr(), def, out) })
}
