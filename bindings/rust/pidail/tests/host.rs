//! Host-defined environments and policies: the library drives Rust code
//! through callbacks, errors and panics come back, and the Rust objects are
//! dropped with their handles.

use pidail::{
    Bc, Env, Error, HostEnv, HostPolicy, KMeans, Noise, NoiseKind, Policy, Prune, PruneMethod, Space, Status,
    StepResult,
};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// examples/c/host_environment.c's corridor: positions 0 .. 20 from 10;
/// action 0 steps left, 1 right; reaching 0 pays 1 and ends the episode, 20
/// ends it with nothing.
struct Corridor {
    position: i32,
    /// Counts this value's drops, to see the destroy callback run.
    drops: Arc<AtomicUsize>,
    /// Makes `step` fail at this position, to see errors come back.
    fail_at: Option<i32>,
    /// Makes `step` panic at this position.
    panic_at: Option<i32>,
}

impl Corridor {
    fn new(drops: &Arc<AtomicUsize>) -> Corridor {
        Corridor { position: 10, drops: drops.clone(), fail_at: None, panic_at: None }
    }

    fn failing_at(mut self, position: i32) -> Corridor {
        self.fail_at = Some(position);
        self
    }

    fn panicking_at(mut self, position: i32) -> Corridor {
        self.panic_at = Some(position);
        self
    }
}

impl HostEnv for Corridor {
    fn observation_space(&self) -> Space {
        Space::bounded(vec![0.0], vec![1.0])
    }

    fn action_space(&self) -> Space {
        Space::discrete(2)
    }

    fn max_episode_steps(&self) -> i32 {
        100
    }

    fn reset(&mut self, _seed: Option<u64>, obs: &mut [f32]) -> pidail::Result<()> {
        self.position = 10;
        obs[0] = 0.5;
        Ok(())
    }

    fn step(&mut self, action: &[f32], obs: &mut [f32]) -> pidail::Result<StepResult> {
        self.position += if action[0] > 0.5 { 1 } else { -1 };
        if self.fail_at == Some(self.position) {
            return Err(Error::new(Status::Io, format!("the corridor's sensor failed at {}", self.position)));
        }
        if self.panic_at == Some(self.position) {
            panic!("the corridor collapsed at {}", self.position);
        }
        obs[0] = self.position as f32 / 20.0;
        Ok(StepResult {
            reward: if self.position == 0 { 1.0 } else { 0.0 },
            terminated: self.position == 0 || self.position == 20,
            truncated: false,
        })
    }
}

impl Drop for Corridor {
    fn drop(&mut self) {
        self.drops.fetch_add(1, Ordering::SeqCst);
    }
}

fn walk_left() -> Policy {
    Policy::custom(1, &Space::discrete(2), |_obs: &[f32], action: &mut [f32]| {
        action[0] = 0.0;
        Ok(())
    })
    .unwrap()
}

#[test]
fn the_host_corridor_through_the_whole_pipeline() {
    let drops = Arc::new(AtomicUsize::new(0));
    let mut env = Env::custom(Corridor::new(&drops)).unwrap();
    let demonstrator = walk_left();
    assert_eq!(pidail::evaluate(&demonstrator, &mut env, 3, 0).unwrap().mean_return, 1.0);
    let noise = Noise { kind: NoiseKind::Epsilon, epsilon: 0.45, ..Default::default() };
    let demos = pidail::collect(&mut env, &demonstrator, &noise, 100, 0, 0).unwrap();
    let km = KMeans { k: 19, ..Default::default() };
    let pd = Prune { method: PruneMethod::ActionFrequency, keep_percent: 60.0, ..Default::default() };
    let (kept, report) = pidail::prune_with_kmeans(&demos, Some(&km), Some(&pd)).unwrap();
    let q = report.quality(&demos).unwrap();
    // Action frequency removes minority actions: mostly the random ones.
    assert!(q.precision > 0.5, "{:?}", q);
    let bc = Bc { epochs: 5, ..Default::default() };
    let policy = pidail::bc_train(&kept, &bc).unwrap();
    let score = pidail::evaluate(&policy, &mut env, 20, 0).unwrap();
    assert_eq!(score.mean_return, 1.0, "BC from the pruned demonstrations walks left");
    assert_eq!(env.state().unwrap_err().status, Status::Unsupported);
    assert_eq!(env.render(10, 10).unwrap_err().status, Status::Unsupported);
    assert_eq!(demonstrator.save("never-written.npz").unwrap_err().status, Status::Unsupported);
    assert_eq!(drops.load(Ordering::SeqCst), 0);
    drop(env);
    assert_eq!(drops.load(Ordering::SeqCst), 1, "freeing the env dropped the corridor once");
}

#[test]
fn stepping_a_host_env_directly() {
    let drops = Arc::new(AtomicUsize::new(0));
    let mut env = Env::custom(Corridor::new(&drops)).unwrap();
    assert_eq!(env.observation_space().unwrap(), Space::bounded(vec![0.0], vec![1.0]));
    assert_eq!(env.step_discrete(0).unwrap_err().status, Status::State, "the library enforces reset first");
    assert_eq!(env.reset(Some(3)).unwrap(), vec![0.5]);
    let s = env.step_discrete(1).unwrap();
    assert_eq!((s.obs[0], s.reward, s.done()), (11.0 / 20.0, 0.0, false));
    assert!(env.info_names().is_empty() && env.info().unwrap().is_empty(), "a host env reports no info");
    assert_eq!(env.step_discrete(2).unwrap_err().status, Status::InvalidArgument, "checked against the space");
}

#[test]
fn a_host_error_fails_the_call_with_its_status_and_message() {
    let drops = Arc::new(AtomicUsize::new(0));
    let mut env = Env::custom(Corridor::new(&drops).failing_at(8)).unwrap();
    env.reset(None).unwrap();
    env.step_discrete(0).unwrap();
    let e = env.step_discrete(0).unwrap_err();
    assert_eq!(e.status, Status::Io);
    assert!(e.message.contains("step callback"), "the library names the callback: {}", e.message);
    assert!(e.message.ends_with("the corridor's sensor failed at 8"), "the host's message follows: {}", e.message);
    assert_eq!(env.step_discrete(0).unwrap_err().status, Status::State, "the failure ended the episode");
    // Through a longer call too.
    let e = pidail::collect(&mut env, &walk_left(), &Noise::default(), 2, 0, 0).unwrap_err();
    assert_eq!(e.status, Status::Io);
}

#[test]
fn a_panic_in_a_host_env_resumes_after_the_call() {
    let drops = Arc::new(AtomicUsize::new(0));
    let mut env = Env::custom(Corridor::new(&drops).panicking_at(7)).unwrap();
    let policy = walk_left();
    let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| pidail::evaluate(&policy, &mut env, 1, 0)));
    let payload = caught.expect_err("the panic propagates out of evaluate");
    assert_eq!(payload.downcast_ref::<String>().map(String::as_str), Some("the corridor collapsed at 7"));
    // The env is still usable, and the next call reports nothing stale.
    env.reset(None).unwrap();
    assert!(env.step_discrete(1).is_ok());
    drop(env);
    assert_eq!(drops.load(Ordering::SeqCst), 1);
}

/// A host policy as a trait object with state: counts its calls.
struct CountingPolicy {
    calls: AtomicUsize,
    drops: Arc<AtomicUsize>,
}

impl HostPolicy for CountingPolicy {
    fn act(&self, obs: &[f32], action: &mut [f32]) -> pidail::Result<()> {
        self.calls.fetch_add(1, Ordering::SeqCst);
        // Balance CartPole with the expert's rule: push right when the pole falls right.
        let push = obs[0] + 1.6 * obs[1] + 18.0 * obs[2] + 3.0 * obs[3] > 0.0;
        action[0] = if push { 1.0 } else { 0.0 };
        Ok(())
    }
}

impl Drop for CountingPolicy {
    fn drop(&mut self) {
        self.drops.fetch_add(1, Ordering::SeqCst);
    }
}

#[test]
fn a_host_policy_acts_in_a_built_in_env() {
    let drops = Arc::new(AtomicUsize::new(0));
    let policy =
        Policy::custom(4, &Space::discrete(2), CountingPolicy { calls: AtomicUsize::new(0), drops: drops.clone() })
            .unwrap();
    assert_eq!(policy.observation_dim(), 4);
    let mut env = Env::make("CartPole-v1", None).unwrap();
    let r = pidail::evaluate(&policy, &mut env, 2, 0).unwrap();
    assert_eq!(r.mean_return, 500.0, "the expert's rule balances to the limit");
    assert_eq!(policy.act(&[0.0, 0.0, 0.1, 0.0]).unwrap(), vec![1.0]);
    assert_eq!(policy.act_discrete(&[0.0, 0.0, -0.1, 0.0]).unwrap(), 0);
    assert_eq!(policy.act(&[0.0; 3]).unwrap_err().status, Status::Shape);
    drop(policy);
    assert_eq!(drops.load(Ordering::SeqCst), 1);
}

#[test]
fn a_host_policy_writing_an_invalid_action_is_caught() {
    let bad = Policy::custom(1, &Space::discrete(2), |_: &[f32], a: &mut [f32]| {
        a[0] = 5.0;
        Ok(())
    })
    .unwrap();
    let e = bad.act(&[0.0]).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("act callback"), "{}", e.message);
    let refusing = Policy::custom(1, &Space::discrete(2), |_: &[f32], _: &mut [f32]| {
        Err(Error::new(Status::Unsupported, "no opinion"))
    })
    .unwrap();
    let e = refusing.act(&[0.0]).unwrap_err();
    assert_eq!(e.status, Status::Unsupported);
    assert!(e.message.ends_with(": no opinion"), "{}", e.message);
}

#[test]
fn invalid_host_spaces_are_refused_and_the_object_dropped() {
    struct DiscreteObservations(Arc<AtomicUsize>);
    impl HostEnv for DiscreteObservations {
        fn observation_space(&self) -> Space {
            Space::discrete(3)
        }
        fn action_space(&self) -> Space {
            Space::discrete(2)
        }
        fn reset(&mut self, _: Option<u64>, _: &mut [f32]) -> pidail::Result<()> {
            Ok(())
        }
        fn step(&mut self, _: &[f32], _: &mut [f32]) -> pidail::Result<StepResult> {
            Ok(StepResult::default())
        }
    }
    impl Drop for DiscreteObservations {
        fn drop(&mut self) {
            self.0.fetch_add(1, Ordering::SeqCst);
        }
    }
    let drops = Arc::new(AtomicUsize::new(0));
    let e = Env::custom(DiscreteObservations(drops.clone())).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("observation_space"), "{}", e.message);
    assert_eq!(drops.load(Ordering::SeqCst), 1, "dropped exactly once, by Rust");
    let e = Policy::custom(0, &Space::discrete(2), |_: &[f32], _: &mut [f32]| Ok(())).unwrap_err();
    assert!(e.message.contains("obs_dim"), "{}", e.message);
    let e = Policy::custom(1, &Space::bounded(vec![0.0], vec![]), |_: &[f32], _: &mut [f32]| Ok(())).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
}
