//! Built-in and vector environments: spaces, seeding, stepping, state,
//! rendering, and the order the library enforces.

use pidail::{Env, Info, Policy, Space, Status, VecEnv, MAX_RENDER_SIZE};

#[test]
fn cartpole_spaces() {
    let env = Env::make("CartPole-v1", None).unwrap();
    assert_eq!(env.observation_dim(), 4);
    assert_eq!(env.action_size(), 1);
    assert_eq!(env.action_space().unwrap(), Space::discrete(2));
    match env.observation_space().unwrap() {
        Space::Box { low, high } => {
            assert_eq!(low.len(), 4);
            assert_eq!(high[0], 4.8);
            assert!(high[1].is_infinite());
            assert!((high[2] - 0.418_879).abs() < 1e-5, "{}", high[2]);
            assert_eq!(low[0], -4.8);
        }
        other => panic!("CartPole observes a box, not {:?}", other),
    }
    let lander = Env::make("LunarLander-v3", Some("continuous=1")).unwrap();
    assert_eq!(lander.observation_dim(), 8);
    assert_eq!(lander.action_space().unwrap(), Space::bounded(vec![-1.0, -1.0], vec![1.0, 1.0]));
}

#[test]
fn a_seed_gives_the_same_episode_and_none_continues_the_stream() {
    let mut a = Env::make("CartPole-v1", None).unwrap();
    let mut b = Env::make("CartPole-v1", None).unwrap();
    let first = a.reset(Some(42)).unwrap();
    assert_eq!(first, b.reset(Some(42)).unwrap());
    assert!(first.iter().all(|v| v.abs() <= 0.05), "Gymnasium's uniform(-0.05, 0.05): {:?}", first);
    let next = a.reset(None).unwrap();
    assert_ne!(next, first);
    assert_eq!(next, b.reset(None).unwrap());
    assert_ne!(a.reset(Some(43)).unwrap(), first);
}

#[test]
fn stepping_follows_gymnasium_s_rules() {
    let mut env = Env::make("CartPole-v1", None).unwrap();
    let e = env.step_discrete(0).unwrap_err();
    assert_eq!(e.status, Status::State, "step before reset: {}", e.message);
    env.reset(Some(0)).unwrap();
    assert_eq!(env.step_discrete(2).unwrap_err().status, Status::InvalidArgument);
    assert_eq!(env.step(&[0.5]).unwrap_err().status, Status::InvalidArgument);
    // Always pushing right tips the pole over well before the time limit.
    let mut steps = 0;
    loop {
        let s = env.step(&[1.0]).unwrap();
        steps += 1;
        assert_eq!(s.obs.len(), 4);
        assert_eq!(s.reward, 1.0);
        if s.done() {
            assert!(s.terminated && !s.truncated);
            break;
        }
    }
    assert!(steps < 100, "{} steps", steps);
    assert_eq!(env.step_discrete(0).unwrap_err().status, Status::State, "step after the end");
    let mut obs = [0.0f32; 3];
    assert_eq!(env.reset_into(Some(0), &mut obs).unwrap_err().status, Status::Shape);
}

#[test]
fn the_time_limit_truncates() {
    let mut env = Env::make("CartPole-v1", Some("max_episode_steps=5")).unwrap();
    let expert = Policy::expert("CartPole-v1", None).unwrap();
    let mut obs = env.reset(Some(1)).unwrap();
    for t in 1..=5 {
        let a = expert.act_discrete(&obs).unwrap();
        let mut next = [0.0f32; 4];
        let r = env.step_discrete_into(a, &mut next).unwrap();
        obs = next.to_vec();
        assert_eq!(r.truncated, t == 5);
        assert!(!r.terminated);
    }
}

#[test]
fn state_round_trips() {
    let mut env = Env::make("CartPole-v1", None).unwrap();
    env.reset(Some(5)).unwrap();
    env.step_discrete(1).unwrap();
    let saved = env.state().unwrap();
    let after = env.step_discrete(0).unwrap();
    env.set_state(&saved).unwrap();
    assert_eq!(env.step_discrete(0).unwrap(), after);
    let mut other = Env::make("CartPole-v1", None).unwrap();
    other.set_state(&saved).unwrap();
    assert_eq!(other.step_discrete(0).unwrap(), after);
    assert_eq!(env.set_state(&saved[..2]).unwrap_err().status, Status::Shape);
}

#[test]
fn rendering() {
    let mut env = Env::make("CartPole-v1", None).unwrap();
    assert_eq!(env.render(60, 40).unwrap_err().status, Status::State);
    env.reset(Some(0)).unwrap();
    let rgb = env.render(60, 40).unwrap();
    assert_eq!(rgb.len(), 60 * 40 * 3);
    assert!(rgb.contains(&255), "a white background");
    assert!(rgb.iter().any(|&b| b < 100), "a dark cart");
    assert_eq!(env.render(0, 40).unwrap_err().status, Status::InvalidArgument);
    assert_eq!(env.render(MAX_RENDER_SIZE + 1, 1).unwrap_err().status, Status::InvalidArgument);
}

/// The legged robots: id, action size, observation size.
const ROBOTS: [(&str, usize, usize); 4] =
    [("HopperODE-v0", 3, 11), ("Walker2dODE-v0", 6, 17), ("HalfCheetahODE-v0", 6, 17), ("AntODE-v0", 8, 27)];

/// Uniform actions in [-1, 1) from a small deterministic generator (xorshift64*).
struct Actions(u64);

impl Actions {
    fn next(&mut self, size: usize) -> Vec<f32> {
        (0..size)
            .map(|_| {
                self.0 ^= self.0 >> 12;
                self.0 ^= self.0 << 25;
                self.0 ^= self.0 >> 27;
                let bits = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 40; // 24 random bits
                bits as f32 / (1u32 << 23) as f32 - 1.0
            })
            .collect()
    }
}

/// The sum of the info values whose names start with "reward_".
fn reward_terms(info: &Info) -> f64 {
    info.iter().filter(|(name, _)| name.starts_with("reward_")).map(|(_, value)| value).sum()
}

#[test]
fn legged_robots_step_and_their_reward_is_the_sum_of_the_reward_terms() {
    let mut actions = Actions(0x9e37_79b9_7f4a_7c15);
    for &(id, action_size, obs_dim) in ROBOTS.iter() {
        let mut env = Env::make(id, None).unwrap();
        assert_eq!(env.action_size(), action_size, "{}", id);
        assert_eq!(env.observation_dim(), obs_dim, "{}", id);
        assert_eq!(env.action_space().unwrap(), Space::bounded(vec![-1.0; action_size], vec![1.0; action_size]));
        let names = env.info_names().to_vec();
        for name in ["x_position", "x_velocity", "reward_forward", "reward_ctrl"] {
            assert!(names.iter().any(|n| n == name), "{} has no {}: {:?}", id, name, names);
        }
        assert_eq!(env.reset(Some(3)).unwrap().len(), obs_dim);
        let info = env.info().unwrap();
        assert_eq!(info.names(), &names[..]);
        assert_eq!(info.len(), names.len());
        assert_eq!(info.get("reward_forward"), Some(0.0), "{}: a reset reports 0 for the reward terms", id);
        assert_eq!(info.get("no_such_value"), None);
        for _ in 0..5 {
            let step = env.step(&actions.next(action_size)).unwrap();
            assert_eq!(step.obs.len(), obs_dim);
            assert!(step.obs.iter().all(|v| v.is_finite()), "{}: {:?}", id, step.obs);
            let info = env.info().unwrap();
            let terms = reward_terms(&info);
            assert!(
                (step.reward - terms).abs() <= 1e-9 * step.reward.abs().max(1.0),
                "{}: {} vs {}",
                id,
                step.reward,
                terms
            );
            assert_ne!(info.get("x_velocity"), Some(0.0), "{}", id);
            let mut values = vec![0.0; names.len()];
            assert_eq!(env.info_into(&mut values).unwrap(), names.len());
            assert_eq!(values, info.values());
            if step.done() {
                break;
            }
        }
    }
}

#[test]
fn a_seed_gives_the_same_info() {
    let mut a = Env::make("HalfCheetahODE-v0", None).unwrap();
    let mut b = Env::make("HalfCheetahODE-v0", None).unwrap();
    a.reset(Some(11)).unwrap();
    b.reset(Some(11)).unwrap();
    let action = [-1.0, -0.6, -0.2, 0.2, 0.6, 1.0];
    assert_eq!(a.step(&action).unwrap(), b.step(&action).unwrap());
    assert_eq!(a.info().unwrap(), b.info().unwrap());
}

#[test]
fn ant_with_contact_forces_observes_105_values() {
    let mut env = Env::make("AntODE-v0", Some("include_cfrc_ext_in_observation=1")).unwrap();
    assert_eq!(env.observation_dim(), 105);
    assert_eq!(env.reset(Some(0)).unwrap().len(), 105);
    env.step(&[0.0; 8]).unwrap();
    assert!(env.info().unwrap().get("reward_contact").is_some());
}

#[test]
fn robot_options_are_checked_by_name() {
    let mut env = Env::make("HopperODE-v0", Some("terminate_when_unhealthy=0 max_episode_steps=0")).unwrap();
    env.reset(Some(0)).unwrap();
    for _ in 0..3 {
        env.step(&[1.0; 3]).unwrap();
    }
    let e = Env::make("Walker2dODE-v0", Some("bogus_weight=1")).unwrap_err();
    assert_eq!(e.status, Status::NotFound);
    assert!(e.message.contains("bogus_weight"), "{}", e.message);
    // The cheetah is never unhealthy, so it has no healthy_reward.
    let e = Env::make("HalfCheetahODE-v0", Some("healthy_reward=1")).unwrap_err();
    assert_eq!(e.status, Status::NotFound);
    assert!(e.message.contains("healthy_reward"), "{}", e.message);
}

#[test]
fn environments_without_info_report_none() {
    let mut env = Env::make("CartPole-v1", None).unwrap();
    assert!(env.info_names().is_empty());
    env.reset(Some(0)).unwrap();
    assert!(env.info().unwrap().is_empty());
    env.step_discrete(0).unwrap();
    assert_eq!(env.info().unwrap(), Info::default());
    assert_eq!(env.info_into(&mut []).unwrap(), 0);
    assert!(Env::make("LunarLander-v3", None).unwrap().info_names().is_empty());
}

#[test]
fn vector_environments_describe_their_copies_spaces() {
    let v = VecEnv::make("LunarLander-v3", Some("continuous=1"), 2, 1).unwrap();
    let single = Env::make("LunarLander-v3", Some("continuous=1")).unwrap();
    assert_eq!(v.observation_space(), &single.observation_space().unwrap());
    assert_eq!(v.action_space(), &single.action_space().unwrap());
    assert_eq!(v.action_space().size(), 2);
}

#[test]
fn vector_environments_seed_each_copy_and_reset_themselves() {
    let mut v = VecEnv::make("CartPole-v1", None, 3, 1).unwrap();
    assert_eq!(v.len(), 3);
    assert_eq!(v.action_space(), &Space::discrete(2));
    assert_eq!(v.observation_space().size(), 4);
    let obs = v.reset(Some(10)).unwrap();
    assert_eq!(obs.len(), 12);
    for i in 0..3 {
        let mut single = Env::make("CartPole-v1", None).unwrap();
        assert_eq!(&obs[i * 4..i * 4 + 4], &single.reset(Some(10 + i as u64)).unwrap()[..]);
    }
    // Push copy 0 right until it falls; the others alternate and survive longer.
    let mut step = pidail::VecStep::default();
    let mut t = 0;
    loop {
        let other = (t % 2) as f32;
        v.step_into(&[1.0, other, other], &mut step).unwrap();
        t += 1;
        if step.terminated[0] == 1 {
            break;
        }
        assert!(t < 200);
    }
    let next = v.step(&[1.0, 0.0, 1.0]).unwrap();
    assert_eq!(next.rewards[0], 0.0, "the reset step pays nothing");
    assert_eq!((next.terminated[0], next.truncated[0]), (0, 0));
    assert!(next.obs[..4].iter().all(|x| x.abs() <= 0.05), "a fresh start: {:?}", &next.obs[..4]);
    assert_eq!(v.step(&[1.0]).unwrap_err().status, Status::Shape);
    assert!(VecEnv::make("NoSuch-v0", None, 2, 1).is_err());
}
