//! Soft Actor-Critic for box actions, with stable-baselines3's defaults.

use super::OffPolicy;
use crate::defs::{default_from_library, library_defaults, shared_fields};
use crate::env::{Env, VecEnv};
use crate::error::Result;
use crate::policy::Policy;
use pidail_sys as sys;

/// Options of [`sac_train`]; `Default` is the library's, stable-baselines3's
/// SAC: the off-policy part with 2 x 256 ReLU for the actor and each critic,
/// Adam 3e-4 (actor, critics and temperature), buffer 1,000,000, batch 256,
/// targets Polyak-averaged with tau 0.005 after every gradient step, 100,000
/// environment steps, gamma 0.99; 100 random steps first, one gradient step
/// per environment step, the temperature learned from 1 towards -dim(A).
///
/// ```no_run
/// # fn main() -> pidail::Result<()> {
/// let mut env = pidail::Env::make("Pendulum-v1", None)?;
/// let mut sac = pidail::Sac::default();
/// sac.off_policy.schedule.total_steps = 20_000;
/// sac.off_policy.optimizer.learning_rate = 1e-3;
/// let policy = pidail::sac_train(&mut env, &sac)?;
/// # Ok(())
/// # }
/// ```
#[derive(Debug)]
pub struct Sac<'a> {
    /// What every off-policy learner shares: the networks' hidden layers
    /// (the actor's and each critic's), optimiser, replay, target networks,
    /// schedule, discount, seed, evaluation and progress (stage "sac";
    /// metrics "loss", "actor_loss", "ent_coef" and, after an evaluation,
    /// "eval_return").
    pub off_policy: OffPolicy<'a>,
    /// Uniformly random actions and no training for this many environment steps first, >= 0.
    pub learning_starts: i64,
    /// Gradient steps each time training is due (every `train_every` steps), 1 .. 10000.
    pub gradient_steps: i32,
    /// Learn the entropy temperature alpha (SB3's "auto"), starting from `ent_coef`.
    pub learn_ent_coef: bool,
    /// The temperature: its start when learned, else its value, (0, 1e6].
    pub ent_coef: f64,
    /// Steer the policy's entropy towards -dim(A) (SB3's "auto"); false: towards `target_entropy`.
    pub auto_target_entropy: bool,
    /// The target entropy when `auto_target_entropy` is false, finite.
    pub target_entropy: f64,
}

shared_fields!(pub(super) Sac<'a>, sys::pidail_sac_def,
    |d| { off_policy: OffPolicy::from_def(&d.off_policy) },
    [learning_starts, gradient_steps, learn_ent_coef, ent_coef, auto_target_entropy, target_entropy]
);

impl<'a> Sac<'a> {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<Sac<'a>> {
        // SAFETY: the def and its own def_init.
        Ok(Sac::from_def(&unsafe { library_defaults(sys::pidail_sac_def_init) }?))
    }

    /// Set the progress closure (`off_policy.progress`).
    pub fn with_progress<F: FnMut(&crate::Progress<'_>) -> bool + 'a>(mut self, callback: F) -> Sac<'a> {
        self.off_policy = self.off_policy.with_progress(callback);
        self
    }

    fn to_def(&self) -> Result<sys::pidail_sac_def> {
        // SAFETY: the def and its own def_init.
        self.to_raw(unsafe { library_defaults(sys::pidail_sac_def_init) }?)
    }

    /// These options written over `defaults` (a def_init's: SAC's own, or
    /// the `sac` part continuous SQIL's fills), all but the progress
    /// callback, which [`OffPolicy::train`] sets for the call.
    pub(super) fn to_raw(&self, defaults: sys::pidail_sac_def) -> Result<sys::pidail_sac_def> {
        let mut d = defaults;
        self.copy_shared(&mut d);
        d.off_policy = self.off_policy.to_raw(d.off_policy)?;
        Ok(d)
    }
}

default_from_library!(Sac<'a>);

/// SAC in `env` (built-in or a host's; box actions with finite bounds). The
/// policy acts deterministically: tanh of the Gaussian's mean, on the bounds.
pub fn sac_train(env: &mut Env, options: &Sac<'_>) -> Result<Policy> {
    // SAFETY: a valid handle, a complete def.
    options.off_policy.train(options.to_def()?, |def, out| unsafe { sys::pidail_sac_train(env.as_ptr(), def, out) })
}

/// [`sac_train`] acting in every copy of a vector environment each step.
pub fn sac_train_vec(env: &mut VecEnv, options: &Sac<'_>) -> Result<Policy> {
    // SAFETY: a valid handle, a complete def.
    options.off_policy.train(options.to_def()?, |def, out| unsafe { sys::pidail_sac_train_vec(env.as_ptr(), def, out) })
}
