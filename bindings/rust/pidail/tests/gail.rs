//! GAIL: the library's defaults and presets, CartPole from the expert on a vector env with
//! progress, bit-for-bit repetition, bad options and demonstrations.

use pidail::{
    Activation, Env, Evaluation, Gail, Network, Noise, Optimizer, Policy, Ppo, ScheduleShape, Status, VecEnv,
};

fn cartpole_demos(episodes: i32) -> pidail::Dataset {
    let mut env = Env::make("CartPole-v1", None).unwrap();
    let expert = Policy::expert("CartPole-v1", None).unwrap();
    pidail::collect(&mut env, &expert, &Noise::default(), episodes, 500, 0).unwrap()
}

#[test]
fn gail_defaults_and_presets_are_imitation_s() {
    let d = Gail::default();
    assert_eq!(d.reward_net.network, Network { hidden: vec![32, 32], activation: Activation::Relu });
    assert!(!d.reward_net.use_next_obs && !d.reward_net.use_done && !d.reward_net.normalize_input);
    assert_eq!((d.disc_learning_rate, d.disc_max_grad_norm), (1e-3, 0.0));
    assert_eq!((d.demo_batch_size, d.n_disc_updates_per_round, d.gen_replay_buffer_capacity), (1024, 2, 0));
    assert_eq!((d.ppo.n_steps, d.ppo.batch_size), (2048, 64));
    let docs = Gail::preset("docs_cartpole").unwrap();
    assert_eq!((docs.ppo.batch_size, docs.ppo.n_epochs, docs.ppo.gamma), (64, 5, 0.95));
    assert_eq!(docs.ppo.optimizer.learning_rate, 4e-4);
    assert!(docs.reward_net.normalize_input);
    assert_eq!((docs.demo_batch_size, docs.gen_replay_buffer_capacity, docs.n_disc_updates_per_round), (1024, 512, 8));
    let hopper = Gail::preset("hopper").unwrap();
    assert_eq!((hopper.demo_batch_size, hopper.ppo.n_steps), (128, 512));
    assert_eq!(hopper.ppo.policy_network.activation, Activation::Relu);
    let e = Gail::preset("humanoid").unwrap_err();
    assert_eq!(e.status, Status::NotFound);
    assert!(e.message.contains("docs_cartpole"), "{}", e.message);
}

#[test]
fn gail_learns_cartpole_from_the_expert_and_reports_progress() {
    let demos = cartpole_demos(10);
    let mut envs = VecEnv::make("CartPole-v1", None, 8, 1).unwrap();
    let mut eval_env = Env::make("CartPole-v1", None).unwrap();
    let mut evaluations = 0;
    let mut last_done = 0;
    {
        let gail = Gail {
            ppo: Ppo {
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
            },
            demo_batch_size: 256,
            ..Default::default()
        }
        .with_progress(|p| {
            assert_eq!(p.stage(), "gail");
            assert!(p.metric("disc_loss").unwrap().is_finite());
            assert!(p.metric("gen_reward").unwrap() > 0.0);
            if p.metric("eval_return").is_some() {
                evaluations += 1;
            }
            last_done = p.done();
            true
        });
        let mut gail = gail;
        gail.reward_net.normalize_input = true;
        let policy = pidail::gail_train_vec(&mut envs, &demos, &gail).unwrap();
        drop(gail);
        let r = pidail::evaluate(&policy, &mut eval_env, 10, 1000).unwrap();
        assert!(r.mean_return > 150.0, "CartPole after 30k steps: {}", r.mean_return);
    }
    assert_eq!((evaluations, last_done), (3, 30_000));
}

#[test]
fn gail_repeats_itself_and_refuses_bad_options() {
    let demos = cartpole_demos(2);
    let run = |seed| {
        let mut env = Env::make("CartPole-v1", None).unwrap();
        let mut gail = Gail { demo_batch_size: 64, ..Default::default() };
        gail.ppo = Ppo { total_steps: 256, n_steps: 64, batch_size: 32, n_epochs: 2, seed, ..Default::default() };
        gail.reward_net.network = Network { hidden: vec![8], activation: Activation::Tanh };
        gail.reward_net.use_next_obs = true;
        let policy = pidail::gail_train(&mut env, &demos, &gail).unwrap();
        (0..20)
            .map(|i| {
                let obs = [0.01 * i as f32, 0.1, -0.02 * i as f32, -0.3];
                policy.act_discrete(&obs).unwrap()
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(run(3), run(3));

    let mut env = Env::make("CartPole-v1", None).unwrap();
    let bad = Gail { demo_batch_size: 0, ..Default::default() };
    let e = pidail::gail_train(&mut env, &demos, &bad).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("def.demo_batch_size is 0"), "{}", e.message);
    let mut pendulum = Env::make("Pendulum-v1", None).unwrap();
    let e = pidail::gail_train(&mut pendulum, &demos, &Gail { demo_batch_size: 64, ..Default::default() }).unwrap_err();
    assert_eq!(e.status, Status::Shape);
    assert!(e.message.contains("do not match the env's"), "{}", e.message);
}
