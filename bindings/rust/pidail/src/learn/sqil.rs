//! SQIL as soft Q-learning: reward 1 for demonstrated transitions, 0 for the agent's.

use super::OffPolicy;
use crate::dataset::Dataset;
use crate::defs::{default_from_library, library_defaults, shared_fields};
use crate::env::{Env, VecEnv};
use crate::error::Result;
use crate::policy::Policy;
use pidail_sys as sys;

/// Options of [`sqil_train`]; `Default` is the library's (the off-policy
/// part as DQfD's: 2 x 256 ReLU, 100,000 steps, batch 64 of which half are
/// demonstrations; temperature 1).
#[derive(Debug)]
pub struct Sqil<'a> {
    /// What every off-policy learner shares: network, optimiser, replay
    /// (the batch is half demonstrations, half agent transitions), target
    /// network, schedule, discount, seed, evaluation and progress.
    pub off_policy: OffPolicy<'a>,
    /// Alpha of the soft value alpha log sum exp(Q / alpha) and of the
    /// Boltzmann exploration, > 0.
    pub temperature: f64,
}

shared_fields!(Sqil<'a>, sys::pidail_sqil_def,
    |d| { off_policy: OffPolicy::from_def(&d.off_policy) },
    [temperature]
);

impl<'a> Sqil<'a> {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<Sqil<'a>> {
        // SAFETY: the def and its own def_init.
        Ok(Sqil::from_def(&unsafe { library_defaults(sys::pidail_sqil_def_init) }?))
    }

    /// Set the progress closure (`off_policy.progress`).
    pub fn with_progress<F: FnMut(&crate::Progress<'_>) -> bool + 'a>(mut self, callback: F) -> Sqil<'a> {
        self.off_policy = self.off_policy.with_progress(callback);
        self
    }

    fn to_def(&self) -> Result<sys::pidail_sqil_def> {
        // SAFETY: the def and its own def_init.
        let mut d = unsafe { library_defaults(sys::pidail_sqil_def_init) }?;
        self.copy_shared(&mut d);
        d.off_policy = self.off_policy.to_raw(d.off_policy)?;
        Ok(d)
    }
}

default_from_library!(Sqil<'a>);

/// SQIL in `env` (discrete actions) from `demos` (not empty).
pub fn sqil_train(env: &mut Env, demos: &Dataset, options: &Sqil<'_>) -> Result<Policy> {
    // SAFETY: valid handles, a complete def.
    options
        .off_policy
        .train(options.to_def()?, |def, out| unsafe { sys::pidail_sqil_train(env.as_ptr(), demos.as_ptr(), def, out) })
}

/// [`sqil_train`] acting in every copy of a vector environment each step.
pub fn sqil_train_vec(env: &mut VecEnv, demos: &Dataset, options: &Sqil<'_>) -> Result<Policy> {
    // SAFETY: valid handles, a complete def.
    options.off_policy.train(options.to_def()?, |def, out| unsafe {
        sys::pidail_sqil_train_vec(env.as_ptr(), demos.as_ptr(), def, out)
    })
}
