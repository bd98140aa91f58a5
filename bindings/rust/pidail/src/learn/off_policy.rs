//! What every learner that learns from a replay of transitions shares
//! (DQfD, SQIL and SAC; continuous SQIL to come): one option part,
//! embedded as `off_policy` in their options as `pidail_off_policy_def` is in
//! their C defs.

use super::{trained, Evaluation, Network, Optimizer};
use crate::defs::shared_fields;
use crate::error::Result;
use crate::policy::Policy;
use crate::progress::ProgressFn;
use pidail_sys as sys;

/// The replay of the agent's transitions and the batches drawn from it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Replay {
    /// The agent's transitions kept (demonstrations are kept apart), 1 .. 2^32.
    pub buffer_size: i64,
    /// Transitions per gradient step, 2 .. 65536 (SQIL: half demonstrations,
    /// half agent transitions).
    pub batch_size: i32,
}

shared_fields!(pub(super) Replay, sys::pidail_replay_def, |d| {}, [buffer_size, batch_size]);

/// The target network that trails the online one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TargetNetwork {
    /// Gradient steps between target updates, >= 1.
    pub update_every: i64,
    /// target <- tau online + (1 - tau) target, (0, 1]; 1: a copy.
    pub tau: f64,
}

shared_fields!(pub(super) TargetNetwork, sys::pidail_target_def, |d| {}, [update_every, tau]);

/// How long a learner interacts and how often it learns.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Schedule {
    /// Environment steps, >= 0 (the vector forms count the stored
    /// transitions of all copies).
    pub total_steps: i64,
    /// Environment steps per gradient step, >= 1.
    pub train_every: i32,
}

shared_fields!(pub(super) Schedule, sys::pidail_schedule_def, |d| {}, [total_steps, train_every]);

/// The options every off-policy learner shares, as [`Dqfd::off_policy`](crate::Dqfd::off_policy),
/// [`Sqil::off_policy`](crate::Sqil::off_policy) and [`Sac::off_policy`](crate::Sac::off_policy). It has no `Default` of
/// its own: each learner's `Default` fills it with that learner's defaults
/// (`Dqfd::default().off_policy`), so start from those.
///
/// ```no_run
/// use pidail::{Dqfd, Schedule};
///
/// let mut dqfd = Dqfd { pretrain_steps: 1000, ..Default::default() };
/// dqfd.off_policy.schedule = Schedule { total_steps: 20_000, ..dqfd.off_policy.schedule };
/// dqfd.off_policy.replay.batch_size = 128;
/// ```
#[derive(Debug)]
pub struct OffPolicy<'a> {
    /// The hidden layers: of the Q network (DQfD, SQIL), of the actor and
    /// each critic (SAC).
    pub network: Network,
    /// Adam.
    pub optimizer: Optimizer,
    /// The agent's buffer and the batch size.
    pub replay: Replay,
    /// The target network.
    pub target: TargetNetwork,
    /// Interaction budget and training frequency.
    pub schedule: Schedule,
    /// Discount, 0 .. 1.
    pub gamma: f64,
    /// Weights, sampling, exploration and the first reset.
    pub seed: u64,
    /// Evaluation of the deterministic (greedy) policy every `every` environment steps and at the
    /// end (not in the training env); `None`: none.
    pub eval: Option<Evaluation<'a>>,
    /// Called as training goes (stage "dqfd", "sqil", "sac" or "sqil_sac";
    /// done counts environment steps, DQfD's pretraining updates first;
    /// metrics "loss" (SAC: then "actor_loss" and "ent_coef") and, after an
    /// evaluation, "eval_return", with the policy evaluated
    /// ([`Progress::policy`](crate::Progress::policy))).
    pub progress: ProgressFn<'a>,
}

shared_fields!(pub(super) OffPolicy<'a>, sys::pidail_off_policy_def,
    |d| {
        network: Network::from_raw(&d.network),
        optimizer: Optimizer::from_def(&d.optimizer),
        replay: Replay::from_def(&d.replay),
        target: TargetNetwork::from_def(&d.target),
        schedule: Schedule::from_def(&d.schedule),
        eval: None,
        progress: ProgressFn::none(),
    },
    [gamma, seed]
);

impl<'a> OffPolicy<'a> {
    /// Set the progress closure.
    pub fn with_progress<F: FnMut(&crate::Progress<'_>) -> bool + 'a>(mut self, callback: F) -> OffPolicy<'a> {
        self.progress = ProgressFn::new(callback);
        self
    }

    /// This part written over `defaults` (the learner's def_init's), all but
    /// the progress callback, which [`OffPolicy::train`] sets for the call.
    pub(super) fn to_raw(&self, defaults: sys::pidail_off_policy_def) -> Result<sys::pidail_off_policy_def> {
        let mut d = defaults;
        self.copy_shared(&mut d);
        d.network = self.network.to_raw()?;
        d.optimizer = self.optimizer.to_raw();
        self.replay.copy_shared(&mut d.replay);
        self.target.copy_shared(&mut d.target);
        self.schedule.copy_shared(&mut d.schedule);
        d.eval = Evaluation::raw(&self.eval, d.eval);
        Ok(d)
    }

    /// Runs a learner's C call with its complete def, this part's progress
    /// closure in the def's off-policy part for the call.
    pub(super) fn train<D: OffPolicyDef>(
        &self,
        mut def: D,
        call: impl FnOnce(&D, *mut *mut sys::pidail_policy) -> i32,
    ) -> Result<Policy> {
        self.progress.with_raw(|progress, user_data| {
            let part = def.off_policy_mut();
            part.progress = progress;
            part.user_data = user_data;
            trained(|out| call(&def, out))
        })?
    }
}

/// A learner def that embeds `pidail_off_policy_def` as `off_policy` (continuous
/// SQIL's in its `sac` part).
pub(super) trait OffPolicyDef {
    fn off_policy_mut(&mut self) -> &mut sys::pidail_off_policy_def;
}

impl OffPolicyDef for sys::pidail_dqfd_def {
    fn off_policy_mut(&mut self) -> &mut sys::pidail_off_policy_def {
        &mut self.off_policy
    }
}

impl OffPolicyDef for sys::pidail_sqil_def {
    fn off_policy_mut(&mut self) -> &mut sys::pidail_off_policy_def {
        &mut self.off_policy
    }
}

impl OffPolicyDef for sys::pidail_sac_def {
    fn off_policy_mut(&mut self) -> &mut sys::pidail_off_policy_def {
        &mut self.off_policy
    }
}

impl OffPolicyDef for sys::pidail_sqil_sac_def {
    fn off_policy_mut(&mut self) -> &mut sys::pidail_off_policy_def {
        &mut self.sac.off_policy
    }
}
