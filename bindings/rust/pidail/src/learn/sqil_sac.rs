//! SQIL for box actions: SAC on batches of demonstrations rewarded 1 and the
//! agent's own transitions rewarded 0.

use super::Sac;
use crate::dataset::Dataset;
use crate::defs::{default_from_library, library_defaults, shared_fields};
use crate::env::{Env, VecEnv};
use crate::error::Result;
use crate::policy::Policy;
use pidail_sys as sys;

/// Options of [`sqil_sac_train`]; `Default` is the library's: SAC's defaults
/// in `sac` (as [`Sac::default`]), half of every batch demonstrations.
///
/// ```no_run
/// # fn main() -> pidail::Result<()> {
/// let mut env = pidail::Env::make("Pendulum-v1", None)?;
/// let demonstrator = pidail::Policy::load("pendulum_sac.npz")?;
/// let demos = pidail::collect(&mut env, &demonstrator, &pidail::Noise::default(), 10, 0, 0)?;
/// let mut sqil = pidail::SqilSac::default();
/// sqil.sac.off_policy.schedule.total_steps = 20_000;
/// sqil.sac.off_policy.optimizer.learning_rate = 1e-3;
/// let policy = pidail::sqil_sac_train(&mut env, &demos, &sqil)?;
/// # Ok(())
/// # }
/// ```
#[derive(Debug)]
pub struct SqilSac<'a> {
    /// The SAC underneath, with SAC's defaults; its `off_policy.progress`
    /// hears stage "sqil_sac" (SAC's metrics). The library's messages name
    /// its fields by their path, `def.sac.off_policy.replay.batch_size`.
    pub sac: Sac<'a>,
    /// The share of every batch drawn from the demonstrations, strictly
    /// between 0 and 1 (at least one sample from each side); 0.5, imitation's.
    pub demo_fraction: f64,
}

shared_fields!(SqilSac<'a>, sys::pidail_sqil_sac_def,
    |d| { sac: Sac::from_def(&d.sac) },
    [demo_fraction]
);

impl<'a> SqilSac<'a> {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<SqilSac<'a>> {
        // SAFETY: the def and its own def_init.
        Ok(SqilSac::from_def(&unsafe { library_defaults(sys::pidail_sqil_sac_def_init) }?))
    }

    /// Set the progress closure (`sac.off_policy.progress`).
    pub fn with_progress<F: FnMut(&crate::Progress<'_>) -> bool + 'a>(mut self, callback: F) -> SqilSac<'a> {
        self.sac = self.sac.with_progress(callback);
        self
    }

    fn to_def(&self) -> Result<sys::pidail_sqil_sac_def> {
        // SAFETY: the def and its own def_init, which also fills the `sac`
        // part (its struct_size included, which stays as the library set it).
        let mut d = unsafe { library_defaults(sys::pidail_sqil_sac_def_init) }?;
        self.copy_shared(&mut d);
        d.sac = self.sac.to_raw(d.sac)?;
        Ok(d)
    }
}

default_from_library!(SqilSac<'a>);

/// SQIL for box actions, as the `imitation` library runs it with SAC:
/// [`sac_train`](crate::sac_train) except that every batch is
/// `demo_fraction` demonstrated transitions from `demos`, rewarded 1, and the
/// rest the agent's own, rewarded 0 whatever `env` paid. `env` has box actions
/// with finite bounds; `demos` (not empty) its spaces, with continuous
/// actions inside its bounds. The policy acts deterministically.
pub fn sqil_sac_train(env: &mut Env, demos: &Dataset, options: &SqilSac<'_>) -> Result<Policy> {
    // SAFETY: valid handles, a complete def.
    options.sac.off_policy.train(options.to_def()?, |def, out| unsafe {
        sys::pidail_sqil_sac_train(env.as_ptr(), demos.as_ptr(), def, out)
    })
}

/// [`sqil_sac_train`] acting in every copy of a vector environment each step.
pub fn sqil_sac_train_vec(env: &mut VecEnv, demos: &Dataset, options: &SqilSac<'_>) -> Result<Policy> {
    // SAFETY: valid handles, a complete def.
    options.sac.off_policy.train(options.to_def()?, |def, out| unsafe {
        sys::pidail_sqil_sac_train_vec(env.as_ptr(), demos.as_ptr(), def, out)
    })
}
