//! Learners (behavior cloning, tabular, DQfD, SQIL, SAC, continuous SQIL, PPO, GAIL) and evaluation.

mod bc;
mod dqfd;
mod evaluation;
mod gail;
mod network;
mod off_policy;
mod optimizer;
mod ppo;
mod sac;
mod sqil;
mod sqil_sac;
mod tabular;

pub use bc::{bc_train, Bc};
pub use dqfd::{dqfd_train, dqfd_train_vec, Dqfd};
pub use evaluation::{evaluate, EvalResult, Evaluation};
pub use gail::{gail_train, gail_train_vec, Gail, RewardNet};
pub use network::{Activation, Network};
pub use off_policy::{OffPolicy, Replay, Schedule, TargetNetwork};
pub use optimizer::Optimizer;
pub use ppo::{ppo_train, ppo_train_vec, Ppo, ScheduleShape};
pub use sac::{sac_train, sac_train_vec, Sac};
pub use sqil::{sqil_train, sqil_train_vec, Sqil};
pub use sqil_sac::{sqil_sac_train, sqil_sac_train_vec, SqilSac};
pub use tabular::{tabular_train, Tabular};

use crate::error::Result;
use crate::handle::out_handle;
use crate::policy::Policy;
use pidail_sys as sys;

/// Runs a learner's C call and wraps the policy it produces.
fn trained(call: impl FnOnce(*mut *mut sys::pidail_policy) -> i32) -> Result<Policy> {
    Policy::from_raw(out_handle(call)?)
}
