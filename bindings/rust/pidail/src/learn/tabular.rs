//! Tabular learners over a discretisation of the observations.

use super::trained;
use crate::cluster::Clustering;
use crate::dataset::Dataset;
use crate::defs::{default_from_library, library_defaults, shared_fields};
use crate::env::Env;
use crate::error::Result;
use crate::policy::Policy;
use crate::progress::ProgressFn;
use pidail_sys as sys;
use std::ptr;

/// Options of [`tabular_train`]; `Default` is the library's (tabular BC over clusters).
#[derive(Debug)]
pub struct Tabular<'a> {
    /// > 0: a uniform grid of this many bins per feature; 0: the clusters passed.
    pub grid_bins: i32,
    /// Q-learning's step, (0, 1].
    pub learning_rate: f64,
    /// Q-learning's discount, 0 .. 1.
    pub gamma: f64,
    /// Q-learning's exploration, 0 .. 1.
    pub epsilon: f64,
    /// 0: tabular BC; > 0: Q-learning with this many environment steps.
    pub q_steps: i64,
    /// Exploration and the first reset.
    pub seed: u64,
    /// Called as Q-learning steps (stage "tabular").
    pub progress: ProgressFn<'a>,
}

shared_fields!(Tabular<'a>, sys::pidail_tabular_def,
    |d| { progress: ProgressFn::none() },
    [grid_bins, learning_rate, gamma, epsilon, q_steps, seed]
);

impl<'a> Tabular<'a> {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<Tabular<'a>> {
        // SAFETY: the def and its own def_init.
        Ok(Tabular::from_def(&unsafe { library_defaults(sys::pidail_tabular_def_init) }?))
    }

    /// Set the progress closure.
    pub fn with_progress<F: FnMut(&crate::Progress<'_>) -> bool + 'a>(mut self, callback: F) -> Tabular<'a> {
        self.progress = ProgressFn::new(callback);
        self
    }

    fn to_def(&self) -> Result<sys::pidail_tabular_def> {
        // SAFETY: the def and its own def_init.
        let mut d = unsafe { library_defaults(sys::pidail_tabular_def_init) }?;
        self.copy_shared(&mut d);
        Ok(d)
    }
}

default_from_library!(Tabular<'a>);

/// Tabular BC (`q_steps` 0: each state's majority or mean action) or
/// Q-learning (`q_steps` > 0, in `env`), over the clusters of `states`
/// (copied into the policy) or a uniform grid (`states` `None`, `grid_bins` > 0).
/// `env` is needed for Q-learning and, with continuous actions, for their bounds.
pub fn tabular_train(
    demos: &Dataset,
    states: Option<&Clustering>,
    options: &Tabular<'_>,
    env: Option<&mut Env>,
) -> Result<Policy> {
    let mut def = options.to_def()?;
    let states = states.map_or(ptr::null(), |c| c.as_ptr());
    let env = env.map_or(ptr::null_mut(), |e| e.as_ptr());
    options.progress.with_raw(|progress, user_data| {
        def.progress = progress;
        def.user_data = user_data;
        // SAFETY: valid handles or NULL, a complete def.
        trained(|out| unsafe { sys::pidail_tabular_train(demos.as_ptr(), states, &def, env, out) })
    })?
}
