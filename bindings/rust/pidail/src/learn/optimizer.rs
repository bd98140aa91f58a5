//! Adam's step and gradient clipping, as the learner defs embed them.

use crate::defs::shared_fields;
use pidail_sys as sys;

/// Adam's step size and gradient clipping: [`Bc::optimizer`](crate::Bc::optimizer)
/// and [`OffPolicy::optimizer`](crate::OffPolicy::optimizer). The defaults are
/// each learner's (its `Default`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Optimizer {
    /// Adam's step size, > 0.
    pub learning_rate: f64,
    /// Clip the gradients' global L2 norm to this, >= 0; 0: no clipping.
    pub max_grad_norm: f64,
}

shared_fields!(pub(super) Optimizer, sys::pidail_optimizer_def, |d| {}, [learning_rate, max_grad_norm]);

impl Optimizer {
    pub(super) fn to_raw(self) -> sys::pidail_optimizer_def {
        let mut raw = sys::pidail_optimizer_def::default();
        self.copy_shared(&mut raw);
        raw
    }
}
