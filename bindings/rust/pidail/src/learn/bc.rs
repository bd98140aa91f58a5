//! Behavior cloning.

use super::{trained, Evaluation, Network, Optimizer};
use crate::dataset::Dataset;
use crate::defs::{default_from_library, library_defaults, shared_fields};
use crate::error::Result;
use crate::policy::Policy;
use crate::progress::ProgressFn;
use pidail_sys as sys;

/// Options of [`bc_train`]; `Default` is the library's (imitation's: 2 x 32
/// tanh, 10 epochs, batch 32, Adam 1e-3, entropy weight 1e-3).
#[derive(Debug)]
pub struct Bc<'a> {
    /// Hidden layers.
    pub network: Network,
    /// Passes over the demonstrations, >= 1.
    pub epochs: i32,
    /// Batch size, >= 1.
    pub batch_size: i32,
    /// Adam's step size (default 1e-3) and gradient clipping (default none).
    pub optimizer: Optimizer,
    /// Weight of the entropy bonus, >= 0.
    pub ent_weight: f64,
    /// Weight of ||theta||^2 / 2, >= 0.
    pub l2_weight: f64,
    /// Standardise inputs with the demonstrations' mean and std.
    pub normalize_observations: bool,
    /// Initial weights and batch order.
    pub seed: u64,
    /// Evaluation every `every` epochs; `None`: none.
    pub eval: Option<Evaluation<'a>>,
    /// Called once per epoch (stage "bc", metrics "loss" and "eval_return").
    pub progress: ProgressFn<'a>,
}

shared_fields!(Bc<'a>, sys::pidail_bc_def,
    |d| {
        network: Network::from_raw(&d.network),
        optimizer: Optimizer::from_def(&d.optimizer),
        eval: None,
        progress: ProgressFn::none(),
    },
    [epochs, batch_size, ent_weight, l2_weight, normalize_observations, seed]
);

impl<'a> Bc<'a> {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<Bc<'a>> {
        // SAFETY: the def and its own def_init.
        Ok(Bc::from_def(&unsafe { library_defaults(sys::pidail_bc_def_init) }?))
    }

    /// Set the progress closure.
    pub fn with_progress<F: FnMut(&crate::Progress<'_>) -> bool + 'a>(mut self, callback: F) -> Bc<'a> {
        self.progress = ProgressFn::new(callback);
        self
    }

    fn to_def(&self) -> Result<sys::pidail_bc_def> {
        // SAFETY: the def and its own def_init.
        let mut d = unsafe { library_defaults(sys::pidail_bc_def_init) }?;
        self.copy_shared(&mut d);
        d.network = self.network.to_raw()?;
        d.optimizer = self.optimizer.to_raw();
        d.eval = Evaluation::raw(&self.eval, d.eval);
        Ok(d)
    }
}

default_from_library!(Bc<'a>);

/// Behavior cloning on `demos`: a categorical policy over the network's
/// logits for discrete actions (acting by argmax), a Gaussian for continuous
/// ones (acting by its mean).
pub fn bc_train(demos: &Dataset, options: &Bc<'_>) -> Result<Policy> {
    let mut def = options.to_def()?;
    options.progress.with_raw(|progress, user_data| {
        def.progress = progress;
        def.user_data = user_data;
        // SAFETY: a valid dataset, a complete def.
        trained(|out| unsafe { sys::pidail_bc_train(demos.as_ptr(), &def, out) })
    })?
}
