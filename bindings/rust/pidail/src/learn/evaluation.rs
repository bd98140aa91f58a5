//! Scoring a policy over seeded episodes, after or during training.

use crate::env::Env;
use crate::error::{check, Result};
use crate::policy::Policy;
use pidail_sys as sys;
use std::mem::size_of;

/// Evaluation during training: `episodes` greedy episodes in `env` every
/// `every` epochs (BC) or environment steps (DQfD, SQIL), episode i of each
/// from `reset(seed + i)`. The results reach the progress callback as the
/// "eval_return" metric.
#[derive(Debug)]
pub struct Evaluation<'a> {
    /// Where to evaluate; not the training environment.
    pub env: &'a mut Env,
    /// Episodes per evaluation, >= 1.
    pub episodes: i32,
    /// Evaluate every this many epochs or steps, >= 1.
    pub every: i64,
    /// Episode i starts from reset(seed + i).
    pub seed: u64,
}

impl Evaluation<'_> {
    /// The C eval def: `eval`'s, or `none` (the def_init default) without one.
    pub(crate) fn raw(eval: &Option<Evaluation<'_>>, none: sys::pidail_eval_def) -> sys::pidail_eval_def {
        match eval {
            // The env stays exclusively borrowed by the option struct for the
            // whole call, so the library may step it.
            Some(e) => sys::pidail_eval_def { env: e.env.as_ptr(), episodes: e.episodes, every: e.every, seed: e.seed },
            None => none,
        }
    }
}

/// What [`evaluate`] measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EvalResult {
    /// Episodes played.
    pub episodes: i32,
    /// Mean undiscounted return.
    pub mean_return: f64,
    /// Population standard deviation of the returns.
    pub std_return: f64,
    /// std_return / sqrt(episodes).
    pub stderr_return: f64,
    /// Mean episode length in steps.
    pub mean_length: f64,
}

/// Play `episodes` episodes of `policy` in `env`, episode i from
/// `reset(seed + i)`, acting deterministically.
pub fn evaluate(policy: &Policy, env: &mut Env, episodes: i32, seed: u64) -> Result<EvalResult> {
    let mut raw =
        sys::pidail_eval_result { struct_size: size_of::<sys::pidail_eval_result>() as u32, ..Default::default() };
    // SAFETY: valid handles; raw has its struct_size set.
    check(unsafe { sys::pidail_evaluate(policy.as_ptr(), env.as_ptr(), episodes, seed, &mut raw) })?;
    Ok(EvalResult {
        episodes: raw.episodes,
        mean_return: raw.mean_return,
        std_return: raw.std_return,
        stderr_return: raw.stderr_return,
        mean_length: raw.mean_length,
    })
}
