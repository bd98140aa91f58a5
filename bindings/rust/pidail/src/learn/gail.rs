//! Generative adversarial imitation learning (the `imitation` library's GAIL) with a PPO generator.

use super::{Network, Ppo};
use crate::dataset::Dataset;
use crate::defs::{default_from_library, library_defaults, shared_fields};
use crate::env::{Env, VecEnv};
use crate::error::{check, invalid, Result};
use crate::policy::Policy;
use crate::strings::c_string;
use pidail_sys as sys;
use std::mem::size_of;

/// GAIL's discriminator (imitation's BasicRewardNet).
#[derive(Debug, Clone, PartialEq)]
pub struct RewardNet {
    /// Hidden layers (library default 2 x 32 ReLU).
    pub network: Network,
    /// The next observation among the inputs.
    pub use_next_obs: bool,
    /// The episode-end flag among the inputs.
    pub use_done: bool,
    /// A running normalisation of the inputs (imitation's RunningNorm).
    pub normalize_input: bool,
}

/// Options of [`gail_train`]; `Default` is the library's (imitation's
/// AdversarialTrainer on stable-baselines3's PPO: 2 x 32 ReLU discriminator,
/// Adam 1e-3, demo_batch_size 1024, 2 updates a round, a replay of one
/// rollout); [`Gail::preset`] gives imitation's docs example and tuned
/// settings by name.
///
/// ```no_run
/// # fn main() -> pidail::Result<()> {
/// let mut env = pidail::Env::make("CartPole-v1", None)?;
/// let expert = pidail::Policy::expert("CartPole-v1", None)?;
/// let demos = pidail::collect(&mut env, &expert, &pidail::Noise::default(), 20, 0, 0)?;
/// let mut envs = pidail::VecEnv::make("CartPole-v1", None, 8, 1)?;
/// let mut gail = pidail::Gail::preset("docs_cartpole")?;
/// gail.ppo.total_steps = 200_000;
/// let policy = pidail::gail_train_vec(&mut envs, &demos, &gail)?;
/// # Ok(())
/// # }
/// ```
#[derive(Debug)]
pub struct Gail<'a> {
    /// The generator; its total_steps, seed, evaluation and progress are the
    /// whole run's (progress hears stage "gail" once a round).
    pub ppo: Ppo<'a>,
    /// The discriminator.
    pub reward_net: RewardNet,
    /// The discriminator's Adam step, > 0.
    pub disc_learning_rate: f64,
    /// Clip the discriminator's gradient norm to this, >= 0; 0: no clipping.
    pub disc_max_grad_norm: f64,
    /// Demonstrated transitions per discriminator update (as many generator
    /// ones join them), 1 .. the demonstrations' size.
    pub demo_batch_size: i32,
    /// Discriminator updates after each rollout, >= 1.
    pub n_disc_updates_per_round: i32,
    /// The newest generator transitions the discriminator samples from; 0: one rollout.
    pub gen_replay_buffer_capacity: i64,
}

shared_fields!(Gail<'a>, sys::pidail_gail_def,
    |d| {
        ppo: Ppo::from_def(&d.ppo),
        reward_net: RewardNet {
            network: Network::from_raw(&d.reward_net.network),
            use_next_obs: d.reward_net.use_next_obs,
            use_done: d.reward_net.use_done,
            normalize_input: d.reward_net.normalize_input,
        },
    },
    [disc_learning_rate, disc_max_grad_norm, demo_batch_size, n_disc_updates_per_round, gen_replay_buffer_capacity]
);

impl<'a> Gail<'a> {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<Gail<'a>> {
        // SAFETY: the def and its own def_init.
        Ok(Gail::from_def(&unsafe { library_defaults(sys::pidail_gail_def_init) }?))
    }

    /// One of the library's named settings: "default", "docs_cartpole",
    /// "hopper", "walker2d", "halfcheetah", "ant" (learn.h's
    /// pidail_gail_def_preset(); an unknown name is `Status::NotFound`).
    pub fn preset(name: &str) -> Result<Gail<'a>> {
        let name = c_string(name, "name")?;
        let mut d = sys::pidail_gail_def::default();
        // SAFETY: a def of this crate's size, a NUL-terminated name.
        check(unsafe { sys::pidail_gail_def_preset(&mut d, size_of::<sys::pidail_gail_def>(), name.as_ptr()) })?;
        Ok(Gail::from_def(&d))
    }

    /// Set the progress closure (`ppo.progress`).
    pub fn with_progress<F: FnMut(&crate::Progress<'_>) -> bool + 'a>(mut self, callback: F) -> Gail<'a> {
        self.ppo = self.ppo.with_progress(callback);
        self
    }

    fn to_def(&self) -> Result<sys::pidail_gail_def> {
        // SAFETY: the def and its own def_init.
        let mut d = unsafe { library_defaults(sys::pidail_gail_def_init) }?;
        self.copy_shared(&mut d);
        d.ppo = self.ppo.to_raw(d.ppo)?;
        d.reward_net.network =
            self.reward_net.network.to_raw().map_err(|e| invalid(format!("reward_net.{}", e.message)))?;
        d.reward_net.use_next_obs = self.reward_net.use_next_obs;
        d.reward_net.use_done = self.reward_net.use_done;
        d.reward_net.normalize_input = self.reward_net.normalize_input;
        Ok(d)
    }

    fn train(&self, call: impl FnOnce(&sys::pidail_gail_def, *mut *mut sys::pidail_policy) -> i32) -> Result<Policy> {
        let mut def = self.to_def()?;
        self.ppo.progress.with_raw(|progress, user_data| {
            def.ppo.progress = progress;
            def.ppo.user_data = user_data;
            super::trained(|out| call(&def, out))
        })?
    }
}

default_from_library!(Gail<'a>);

/// GAIL in `env` (built-in or a host's) from `demos` (not empty, the env's
/// spaces): the generator's deterministic policy.
pub fn gail_train(env: &mut Env, demos: &Dataset, options: &Gail<'_>) -> Result<Policy> {
    // SAFETY: valid handles, a complete def.
    options.train(|def, out| unsafe { sys::pidail_gail_train(env.as_ptr(), demos.as_ptr(), def, out) })
}

/// [`gail_train`] acting in every copy of a vector environment each step.
pub fn gail_train_vec(env: &mut VecEnv, demos: &Dataset, options: &Gail<'_>) -> Result<Policy> {
    // SAFETY: valid handles, a complete def.
    options.train(|def, out| unsafe { sys::pidail_gail_train_vec(env.as_ptr(), demos.as_ptr(), def, out) })
}
