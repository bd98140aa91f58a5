//! Demonstrators: built-in experts, noise, and collecting demonstrations.

use crate::dataset::Dataset;
use crate::defs::{default_from_library, library_defaults, shared_fields};
use crate::env::Env;
use crate::error::Result;
use crate::handle::out_handle;
use crate::policy::Policy;
use crate::strings::{c_string, c_string_opt, ptr_or_null};
use pidail_sys as sys;

impl Policy {
    /// The built-in expert for an environment id ("CartPole-v1": a
    /// state-feedback controller that balances to the 500-step limit;
    /// "LunarLander-v3": Gymnasium's heuristic, option `continuous=1`).
    pub fn expert(env_id: &str, options: Option<&str>) -> Result<Policy> {
        let id = c_string(env_id, "env_id")?;
        let options = c_string_opt(options, "options")?;
        // SAFETY: NUL-terminated strings (options may be NULL), valid out-parameter.
        let raw = out_handle(|out| unsafe { sys::pidail_expert_make(id.as_ptr(), ptr_or_null(&options), out) })?;
        Policy::from_raw(raw)
    }
}

/// Which noise makes the demonstrator inconsistent (docs/demonstrators.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NoiseKind {
    /// The demonstrator's own actions.
    None,
    /// With probability epsilon, a uniformly random action.
    Epsilon,
    /// Continuous actions: a = clip(a* + N(0, sigma^2)) per dimension.
    Gaussian,
    /// The paper's indecisive demonstrator: random actions with probability
    /// epsilon, but only in a fraction of the state space's regions.
    Indecisive,
}

/// The noise of [`collect`]; `Default` is the library's (no noise).
#[derive(Debug, Clone, PartialEq)]
pub struct Noise {
    /// Which noise.
    pub kind: NoiseKind,
    /// Epsilon and indecisive: probability of a random action, 0 .. 1.
    pub epsilon: f64,
    /// Gaussian: the noise's standard deviation, > 0.
    pub sigma: f64,
    /// Indecisive: share of the regions where the demonstrator is unsure, 0 .. 1.
    pub region_fraction: f64,
    /// Indecisive: k-means regions over the clean demonstrator's own states.
    pub regions: i32,
    /// The noise's random streams and regions.
    pub seed: u64,
    /// Gaussian: a step counts as deviated when ||a - a*|| exceeds this; 0: sigma * sqrt(action dim).
    pub deviation_norm: f64,
    /// Indecisive: clean episodes whose states define the regions.
    pub region_episodes: i32,
}

shared_fields!(Noise, sys::pidail_noise_def,
    |d| {
        kind: match d.kind {
            sys::PIDAIL_NOISE_EPSILON => NoiseKind::Epsilon,
            sys::PIDAIL_NOISE_GAUSSIAN => NoiseKind::Gaussian,
            sys::PIDAIL_NOISE_INDECISIVE => NoiseKind::Indecisive,
            _ => NoiseKind::None,
        },
    },
    [epsilon, sigma, region_fraction, regions, seed, deviation_norm, region_episodes]
);

impl Noise {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<Noise> {
        // SAFETY: the def and its own def_init.
        Ok(Noise::from_def(&unsafe { library_defaults(sys::pidail_noise_def_init) }?))
    }

    fn to_def(&self) -> Result<sys::pidail_noise_def> {
        // SAFETY: the def and its own def_init.
        let mut d = unsafe { library_defaults(sys::pidail_noise_def_init) }?;
        self.copy_shared(&mut d);
        d.kind = match self.kind {
            NoiseKind::None => sys::PIDAIL_NOISE_NONE,
            NoiseKind::Epsilon => sys::PIDAIL_NOISE_EPSILON,
            NoiseKind::Gaussian => sys::PIDAIL_NOISE_GAUSSIAN,
            NoiseKind::Indecisive => sys::PIDAIL_NOISE_INDECISIVE,
        };
        Ok(d)
    }
}

default_from_library!(Noise);

/// Roll `demonstrator` out in `env` for `episodes` episodes (episode e from
/// `reset(seed + e)`) with `noise`, into a dataset whose deviated flags mark
/// the steps the noise changed. The env needs a time limit, and the policy's
/// spaces must match it.
pub fn collect(
    env: &mut Env,
    demonstrator: &Policy,
    noise: &Noise,
    episodes: i32,
    seed: u64,
    demonstrator_id: i32,
) -> Result<Dataset> {
    let def = noise.to_def()?;
    // SAFETY: valid handles, a complete def, a valid out-parameter.
    out_handle(|out| unsafe {
        sys::pidail_collect(env.as_ptr(), demonstrator.as_ptr(), &def, episodes, seed, demonstrator_id, out)
    })
    .map(Dataset::from_raw)
}
