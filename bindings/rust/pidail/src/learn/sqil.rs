//! SQIL as soft Q-learning: reward 1 for demonstrated transitions, 0 for the agent's.

use super::{trained, Evaluation, Network};
use crate::dataset::Dataset;
use crate::defs::{default_from_library, library_defaults, shared_fields};
use crate::env::{Env, VecEnv};
use crate::error::Result;
use crate::policy::Policy;
use crate::progress::ProgressFn;
use pidail_sys as sys;

/// Options of [`sqil_train`]; `Default` is the library's (2 x 256 ReLU, 100,000 steps).
#[derive(Debug)]
pub struct Sqil<'a> {
    /// Hidden layers.
    pub network: Network,
    /// Environment steps, >= 0.
    pub total_steps: i64,
    /// Half demonstrations, half agent transitions, 2 .. 65536.
    pub batch_size: i32,
    /// Adam's, > 0.
    pub learning_rate: f64,
    /// Discount, 0 .. 1.
    pub gamma: f64,
    /// Alpha of the soft value and of the Boltzmann exploration, > 0.
    pub temperature: f64,
    /// Gradient steps between target updates, >= 1.
    pub target_update: i64,
    /// (0, 1].
    pub target_tau: f64,
    /// Agent transitions kept, 1 .. 2^32.
    pub buffer_size: i64,
    /// Environment steps per gradient step, >= 1.
    pub train_every: i32,
    /// Weights, sampling, exploration and the first reset.
    pub seed: u64,
    /// Greedy evaluation every `every` environment steps.
    pub eval: Option<Evaluation<'a>>,
    /// Called as training goes (stage "sqil").
    pub progress: ProgressFn<'a>,
    /// >= 0 (0: none).
    pub max_grad_norm: f64,
}

shared_fields!(Sqil<'a>, sys::pidail_sqil_def,
    |d| { network: Network::from_raw(&d.network), eval: None, progress: ProgressFn::none() },
    [
        total_steps, batch_size, learning_rate, gamma, temperature, target_update, target_tau, buffer_size,
        train_every, seed, max_grad_norm,
    ]
);

impl<'a> Sqil<'a> {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<Sqil<'a>> {
        // SAFETY: the def and its own def_init.
        Ok(Sqil::from_def(&unsafe { library_defaults(sys::pidail_sqil_def_init) }?))
    }

    /// Set the progress closure.
    pub fn with_progress<F: FnMut(&crate::Progress<'_>) -> bool + 'a>(mut self, callback: F) -> Sqil<'a> {
        self.progress = ProgressFn::new(callback);
        self
    }

    fn to_def(&self) -> Result<sys::pidail_sqil_def> {
        // SAFETY: the def and its own def_init.
        let mut d = unsafe { library_defaults(sys::pidail_sqil_def_init) }?;
        self.copy_shared(&mut d);
        d.network = self.network.to_raw()?;
        d.eval = Evaluation::raw(&self.eval, d.eval);
        Ok(d)
    }

    /// Runs `call` with the complete def, progress included.
    fn train(&self, call: impl FnOnce(&sys::pidail_sqil_def, *mut *mut sys::pidail_policy) -> i32) -> Result<Policy> {
        let mut def = self.to_def()?;
        self.progress.with_raw(|progress, user_data| {
            def.progress = progress;
            def.user_data = user_data;
            trained(|out| call(&def, out))
        })?
    }
}

default_from_library!(Sqil<'a>);

/// SQIL in `env` (discrete actions) from `demos` (not empty).
pub fn sqil_train(env: &mut Env, demos: &Dataset, options: &Sqil<'_>) -> Result<Policy> {
    // SAFETY: valid handles, a complete def.
    options.train(|def, out| unsafe { sys::pidail_sqil_train(env.as_ptr(), demos.as_ptr(), def, out) })
}

/// [`sqil_train`] acting in every copy of a vector environment each step.
pub fn sqil_train_vec(env: &mut VecEnv, demos: &Dataset, options: &Sqil<'_>) -> Result<Policy> {
    // SAFETY: valid handles, a complete def.
    options.train(|def, out| unsafe { sys::pidail_sqil_train_vec(env.as_ptr(), demos.as_ptr(), def, out) })
}
