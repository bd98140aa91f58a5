//! A network's hidden layers, as the learner defs embed them.

use crate::error::{invalid, Result};
use pidail_sys as sys;

/// Hidden-layer activation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Activation {
    /// tanh (SB3's and imitation's default).
    Tanh,
    /// max(0, x).
    Relu,
}

/// The hidden layers of a learner's network.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Network {
    /// Widths of the hidden layers, 1 to 8 of them, each 1 .. 65536.
    pub hidden: Vec<i32>,
    /// Hidden activation.
    pub activation: Activation,
}

impl Network {
    pub(crate) fn from_raw(raw: &sys::pidail_network_def) -> Network {
        let n = usize::try_from(raw.n_hidden).unwrap_or(0).min(raw.hidden.len());
        Network {
            hidden: raw.hidden[..n].to_vec(),
            activation: if raw.activation == sys::PIDAIL_ACTIVATION_RELU { Activation::Relu } else { Activation::Tanh },
        }
    }

    pub(crate) fn to_raw(&self) -> Result<sys::pidail_network_def> {
        let mut raw = sys::pidail_network_def::default();
        if self.hidden.len() > raw.hidden.len() {
            return Err(invalid(format!(
                "network.hidden has {} layers; at most {}",
                self.hidden.len(),
                raw.hidden.len()
            )));
        }
        raw.n_hidden = self.hidden.len() as i32;
        raw.hidden[..self.hidden.len()].copy_from_slice(&self.hidden);
        raw.activation = match self.activation {
            Activation::Tanh => sys::PIDAIL_ACTIVATION_TANH,
            Activation::Relu => sys::PIDAIL_ACTIVATION_RELU,
        };
        Ok(raw)
    }
}
