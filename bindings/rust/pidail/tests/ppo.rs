//! PPO: the library's defaults, CartPole on a vector env with rl-baselines3-zoo's
//! settings, continuous actions, progress with evaluation and cancel, bad options.

use pidail::{Activation, Env, Evaluation, Network, Optimizer, Ppo, ScheduleShape, Status, VecEnv};

#[test]
fn ppo_defaults_are_stable_baselines3_s() {
    let d = Ppo::default();
    let net = Network { hidden: vec![64, 64], activation: Activation::Tanh };
    assert_eq!((d.policy_network.clone(), d.value_network.clone()), (net.clone(), net));
    assert_eq!(d.optimizer, Optimizer { learning_rate: 3e-4, max_grad_norm: 0.5 });
    assert_eq!((d.n_steps, d.batch_size, d.n_epochs), (2048, 64, 10));
    assert_eq!((d.gamma, d.gae_lambda, d.clip_range, d.vf_coef, d.ent_coef), (0.99, 0.95, 0.2, 0.5, 0.0));
    assert_eq!(d.learning_rate_schedule, ScheduleShape::Constant);
    assert!(d.normalize_advantage && !d.normalize_observations && d.eval.is_none() && !d.progress.is_set());
}

#[test]
fn ppo_learns_cartpole_on_a_vector_env_and_reports_progress() {
    let mut envs = VecEnv::make("CartPole-v1", None, 8, 1).unwrap();
    let mut eval_env = Env::make("CartPole-v1", None).unwrap();
    let mut evaluations = 0;
    let mut last_done = 0;
    {
        let ppo = Ppo {
            total_steps: 30_000,
            n_steps: 32,
            batch_size: 256,
            gae_lambda: 0.8,
            gamma: 0.98,
            n_epochs: 20,
            optimizer: Optimizer { learning_rate: 1e-3, max_grad_norm: 0.5 },
            learning_rate_schedule: ScheduleShape::Linear,
            clip_range_schedule: ScheduleShape::Linear,
            seed: 2,
            eval: Some(Evaluation { env: &mut eval_env, episodes: 2, every: 10_000, seed: 0 }),
            ..Default::default()
        }
        .with_progress(|p| {
            assert_eq!(p.stage(), "ppo");
            assert!(p.metric("approx_kl").is_some());
            if p.metric("eval_return").is_some() {
                evaluations += 1;
            }
            last_done = p.done();
            true
        });
        let policy = pidail::ppo_train_vec(&mut envs, &ppo).unwrap();
        drop(ppo);
        let r = pidail::evaluate(&policy, &mut eval_env, 10, 1000).unwrap();
        assert!(r.mean_return > 150.0, "CartPole after 30k steps: {}", r.mean_return);
    }
    assert_eq!((evaluations, last_done), (3, 30_000));
}

#[test]
fn ppo_trains_a_gaussian_policy_with_normalisation_and_repeats_itself() {
    let run = |seed| {
        let mut env = Env::make("Pendulum-v1", None).unwrap();
        let ppo = Ppo {
            total_steps: 512,
            n_steps: 128,
            batch_size: 32,
            n_epochs: 2,
            normalize_observations: true,
            normalize_rewards: true,
            log_std_init: -0.5,
            policy_network: Network { hidden: vec![16], activation: Activation::Relu },
            seed,
            ..Default::default()
        };
        let policy = pidail::ppo_train(&mut env, &ppo).unwrap();
        policy.act(&[0.5, -0.5, 1.0]).unwrap()
    };
    assert_eq!(run(3), run(3));
    assert_ne!(run(3), run(4));
}

#[test]
fn ppo_refuses_bad_options_and_stops_when_cancelled() {
    let mut env = Env::make("CartPole-v1", None).unwrap();
    let e = pidail::ppo_train(&mut env, &Ppo { n_steps: 0, ..Default::default() }).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("def.n_steps is 0"), "{}", e.message);
    let e = pidail::ppo_train(&mut env, &Ppo { gamma: 1.5, ..Default::default() }).unwrap_err();
    assert!(e.message.contains("def.gamma is 1.5"), "{}", e.message);
    let wide = Network { hidden: vec![8; 9], activation: Activation::Tanh };
    let e = pidail::ppo_train(&mut env, &Ppo { value_network: wide, ..Default::default() }).unwrap_err();
    assert!(e.message.contains("value_network.hidden has 9 layers"), "{}", e.message);
    let mut calls = 0;
    let cancelling = Ppo { total_steps: 1000, n_steps: 100, ..Default::default() }.with_progress(|_| {
        calls += 1;
        calls < 2
    });
    let e = pidail::ppo_train(&mut env, &cancelling).unwrap_err();
    assert_eq!(e.status, Status::Cancelled);
    drop(cancelling);
    assert_eq!(calls, 2);
}
