//! Learners: behavior cloning, tabular, DQfD, SQIL, SAC and continuous SQIL
//! (with their vector forms), evaluation, and what a trained policy can do.

mod common;

use pidail::{
    Activation, Bc, Dqfd, Env, Evaluation, HostEnv, KMeans, Matrix, Network, Noise, Optimizer, Policy, Replay, Sac,
    Schedule, Space, Sqil, SqilSac, Status, StepResult, Tabular, TargetNetwork, VecEnv,
};

fn expert_demos(episodes: i32) -> pidail::Dataset {
    common::cartpole_demos(episodes, &Noise::default())
}

#[test]
fn bc_defaults_are_imitation_s() {
    let d = Bc::default();
    assert_eq!(d.network, Network { hidden: vec![32, 32], activation: Activation::Tanh });
    assert_eq!((d.epochs, d.batch_size, d.ent_weight), (10, 32, 1e-3));
    assert_eq!(d.optimizer, Optimizer { learning_rate: 1e-3, max_grad_norm: 0.0 });
    assert!(d.normalize_observations);
    assert!(d.eval.is_none() && !d.progress.is_set());
}

#[test]
fn bc_clones_the_cartpole_expert() {
    let demos = expert_demos(4);
    let mut losses = Vec::new();
    let bc = Bc { epochs: 4, ..Default::default() }.with_progress(|p| {
        assert_eq!(p.stage(), "bc");
        assert_eq!(p.total(), 4);
        losses.push(p.metric("loss").unwrap());
        true
    });
    let policy = pidail::bc_train(&demos, &bc).unwrap();
    drop(bc);
    assert_eq!(losses.len(), 4);
    assert!(losses.iter().all(|l| l.is_finite()));
    assert!(losses[3] < losses[0], "the loss falls: {:?}", losses);
    let mut env = Env::make("CartPole-v1", None).unwrap();
    let r = pidail::evaluate(&policy, &mut env, 10, 1000).unwrap();
    assert!(r.mean_return > 450.0, "BC from the expert scores {}", r.mean_return);
    assert_eq!(policy.observation_dim(), 4);
    assert_eq!(policy.action_space().unwrap(), Space::discrete(2));
}

#[test]
fn bc_evaluates_during_training_and_can_be_cancelled() {
    let demos = expert_demos(2);
    let mut eval_env = Env::make("CartPole-v1", None).unwrap();
    let mut eval_returns = Vec::new();
    let bc = Bc {
        epochs: 2,
        eval: Some(Evaluation { env: &mut eval_env, episodes: 2, every: 1, seed: 0 }),
        ..Default::default()
    }
    .with_progress(|p| {
        eval_returns.push(p.metric("eval_return"));
        true
    });
    pidail::bc_train(&demos, &bc).unwrap();
    drop(bc);
    assert_eq!(eval_returns.len(), 2);
    assert!(eval_returns.iter().all(|r| r.map_or(false, |v| v > 0.0)), "{:?}", eval_returns);
    // The evaluation env is usable again once the options are gone.
    eval_env.reset(Some(0)).unwrap();

    let bc = Bc { epochs: 5, ..Default::default() }.with_progress(|p| p.done() < 2);
    let e = pidail::bc_train(&demos, &bc).unwrap_err();
    assert_eq!(e.status, Status::Cancelled);
    assert!(e.message.contains("2 of 5"), "{}", e.message);
}

#[test]
fn bad_options_are_named() {
    let demos = expert_demos(1);
    let e = pidail::bc_train(&demos, &Bc { epochs: 0, ..Default::default() }).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("epochs"), "{}", e.message);
    let deep = Network { hidden: vec![4; 9], activation: Activation::Relu };
    let e = pidail::bc_train(&demos, &Bc { network: deep, ..Default::default() }).unwrap_err();
    assert!(e.message.contains("network.hidden has 9 layers"), "{}", e.message);
    let empty = pidail::Dataset::new(4, pidail::ActionKind::Discrete, 2).unwrap();
    assert!(pidail::bc_train(&empty, &Bc::default()).is_err());
}

#[test]
fn a_trained_policy_acts_in_batches_and_survives_save_and_load() {
    let demos = expert_demos(2);
    let bc =
        Bc { epochs: 2, network: Network { hidden: vec![16], activation: Activation::Relu }, ..Default::default() };
    let policy = pidail::bc_train(&demos, &bc).unwrap();
    let view = demos.view().unwrap();
    let rows = 50;
    let x = Matrix::row_major(&view.obs[..rows * 4], rows, 4).unwrap();
    let batch = policy.act_batch(&x).unwrap();
    assert_eq!(batch.len(), rows);
    for (i, a) in batch.iter().enumerate() {
        assert_eq!(*a, policy.act(view.observation(i)).unwrap()[0]);
        assert_eq!(*a as i32, policy.act_discrete(view.observation(i)).unwrap());
    }
    let values = x.to_row_major();
    let columns = Matrix::column_major(&values, 4, rows).unwrap();
    assert_eq!(policy.act_batch(&columns).unwrap_err().status, Status::Shape, "4 columns wanted, not 50");

    let dir = common::scratch_dir("policy-roundtrip");
    let path = dir.join("bc.npz");
    policy.save(&path).unwrap();
    let loaded = Policy::load(&path).unwrap();
    assert_eq!(loaded.act_batch(&x).unwrap(), batch);
    assert_eq!(Policy::load(dir.join("nothing.npz")).unwrap_err().status, Status::NotFound);
    std::fs::write(dir.join("junk.npz"), b"not a zip").unwrap();
    assert_eq!(Policy::load(dir.join("junk.npz")).unwrap_err().status, Status::Format);
}

#[test]
fn bc_with_continuous_actions() {
    let mut env = Env::make("LunarLander-v3", Some("continuous=1")).unwrap();
    let expert = Policy::expert("LunarLander-v3", Some("continuous=1")).unwrap();
    let demos = pidail::collect(&mut env, &expert, &Noise::default(), 2, 0, 0).unwrap();
    let policy = pidail::bc_train(&demos, &Bc { epochs: 2, ..Default::default() }).unwrap();
    let action = policy.act(demos.view().unwrap().observation(0)).unwrap();
    assert_eq!(action.len(), 2);
    assert_eq!(policy.act_discrete(&[0.0; 8]).unwrap_err().status, Status::Unsupported);
}

#[test]
fn tabular_learners_over_clusters_and_grids() {
    let demos = expert_demos(3);
    let states =
        pidail::kmeans(&demos.observations().unwrap(), &KMeans { k: 30, standardize: true, ..Default::default() })
            .unwrap();
    let mut env = Env::make("CartPole-v1", None).unwrap();
    let from_clusters = pidail::tabular_train(&demos, Some(&states), &Tabular::default(), None).unwrap();
    drop(states); // copied into the policy
    let r = pidail::evaluate(&from_clusters, &mut env, 5, 0).unwrap();
    // Random play lasts about 22 steps.
    assert!(r.mean_return > 50.0, "tabular BC over 30 clusters scores {}", r.mean_return);

    let grid = Tabular { grid_bins: 4, ..Default::default() };
    let from_grid = pidail::tabular_train(&demos, None, &grid, None).unwrap();
    assert!(pidail::evaluate(&from_grid, &mut env, 2, 0).is_ok());

    let mut steps = 0;
    let q = Tabular { grid_bins: 4, q_steps: 300, ..Default::default() }.with_progress(|p| {
        steps = p.done();
        true
    });
    let learned = pidail::tabular_train(&demos, None, &q, Some(&mut env)).unwrap();
    drop(q);
    assert_eq!(steps, 300);
    let dir = common::scratch_dir("tabular");
    learned.save(dir.join("table.npz")).unwrap();
    assert!(Policy::load(dir.join("table.npz")).is_ok());
    let e = pidail::tabular_train(&demos, None, &Tabular::default(), None).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument, "neither clusters nor a grid: {}", e.message);
}

fn tiny_dqfd<'a>() -> Dqfd<'a> {
    let mut dqfd = Dqfd { pretrain_steps: 100, ..Default::default() };
    dqfd.off_policy.network = Network { hidden: vec![32], activation: Activation::Relu };
    dqfd.off_policy.schedule.total_steps = 500;
    dqfd.off_policy.replay.buffer_size = 1000;
    dqfd
}

fn tiny_sqil<'a>() -> Sqil<'a> {
    let mut sqil = Sqil::default();
    sqil.off_policy.network = Network { hidden: vec![32], activation: Activation::Relu };
    sqil.off_policy.schedule.total_steps = 500;
    sqil
}

#[test]
fn dqfd_and_sqil_share_the_off_policy_defaults() {
    let (dqfd, sqil) = (Dqfd::default(), Sqil::default());
    for part in [&dqfd.off_policy, &sqil.off_policy] {
        assert_eq!(part.network, Network { hidden: vec![256, 256], activation: Activation::Relu });
        assert_eq!(part.optimizer, Optimizer { learning_rate: 5e-4, max_grad_norm: 10.0 });
        assert_eq!(part.replay, Replay { buffer_size: 100_000, batch_size: 64 });
        assert_eq!(part.target, TargetNetwork { update_every: 500, tau: 1.0 });
        assert_eq!(part.schedule, Schedule { total_steps: 100_000, train_every: 1 });
        assert_eq!((part.gamma, part.seed), (0.99, 0));
        assert!(part.eval.is_none() && !part.progress.is_set());
    }
    assert_eq!((dqfd.pretrain_steps, dqfd.n_step, dqfd.margin), (10_000, 10, 0.8));
    assert_eq!((dqfd.lambda_n, dqfd.lambda_e, dqfd.lambda_l2), (1.0, 1.0, 1e-5));
    assert!(dqfd.dueling);
    assert_eq!(sqil.temperature, 1.0);
    assert!(Dqfd::default().with_progress(|_| true).off_policy.progress.is_set());
}

#[test]
fn bad_off_policy_options_are_named_by_their_path() {
    let demos = expert_demos(1);
    let mut env = Env::make("CartPole-v1", None).unwrap();
    let mut dqfd = tiny_dqfd();
    dqfd.off_policy.replay.batch_size = 1;
    let e = pidail::dqfd_train(&mut env, Some(&demos), &dqfd).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("def.off_policy.replay.batch_size is 1"), "{}", e.message);
    let mut sqil = tiny_sqil();
    sqil.off_policy.optimizer.learning_rate = 0.0;
    let e = pidail::sqil_train(&mut env, &demos, &sqil).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("def.off_policy.optimizer.learning_rate"), "{}", e.message);
    let mut sqil = tiny_sqil();
    sqil.off_policy.target.tau = 0.0;
    let e = pidail::sqil_train(&mut env, &demos, &sqil).unwrap_err();
    assert!(e.message.contains("def.off_policy.target.tau"), "{}", e.message);
    let bc = Bc { optimizer: Optimizer { learning_rate: 1e-3, max_grad_norm: -1.0 }, ..Default::default() };
    let e = pidail::bc_train(&demos, &bc).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("def.optimizer.max_grad_norm"), "{}", e.message);
}

#[test]
fn dqfd_and_double_dqn_with_tiny_budgets() {
    let demos = expert_demos(2);
    let mut env = Env::make("CartPole-v1", None).unwrap();
    let mut last = (String::new(), 0);
    let dqfd = tiny_dqfd().with_progress(|p| {
        last = (p.stage().to_string(), p.done());
        true
    });
    let policy = pidail::dqfd_train(&mut env, Some(&demos), &dqfd).unwrap();
    drop(dqfd);
    assert_eq!(last.0, "dqfd");
    assert!(last.1 > 0);
    let r = pidail::evaluate(&policy, &mut env, 2, 0).unwrap();
    assert!(r.mean_return >= 8.0, "{}", r.mean_return);
    let dqn = pidail::dqfd_train(&mut env, None, &tiny_dqfd()).unwrap();
    assert_eq!(dqn.action_space().unwrap(), Space::discrete(2));
    let mut lander = Env::make("LunarLander-v3", Some("continuous=1")).unwrap();
    assert!(pidail::dqfd_train(&mut lander, None, &tiny_dqfd()).is_err(), "DQfD needs discrete actions");
}

#[test]
fn sqil_with_a_tiny_budget() {
    let demos = expert_demos(2);
    let mut env = Env::make("CartPole-v1", None).unwrap();
    let policy = pidail::sqil_train(&mut env, &demos, &tiny_sqil()).unwrap();
    assert!(pidail::evaluate(&policy, &mut env, 2, 0).is_ok());
    let empty = pidail::Dataset::new(4, pidail::ActionKind::Discrete, 2).unwrap();
    assert!(pidail::sqil_train(&mut env, &empty, &tiny_sqil()).is_err());
}

#[test]
fn the_vector_forms_train_in_every_copy() {
    let demos = expert_demos(1);
    let mut v = VecEnv::make("CartPole-v1", None, 4, 1).unwrap();
    let mut eval_env = Env::make("CartPole-v1", None).unwrap();
    let mut dqfd = tiny_dqfd();
    dqfd.off_policy.eval = Some(Evaluation { env: &mut eval_env, episodes: 1, every: 250, seed: 0 });
    let policy = pidail::dqfd_train_vec(&mut v, Some(&demos), &dqfd).unwrap();
    drop(dqfd);
    assert!(pidail::evaluate(&policy, &mut eval_env, 1, 0).is_ok());
    let policy = pidail::sqil_train_vec(&mut v, &demos, &tiny_sqil()).unwrap();
    assert_eq!(policy.observation_dim(), 4);
    let mut small_buffer = tiny_dqfd();
    small_buffer.off_policy.replay = Replay { buffer_size: 4, ..small_buffer.off_policy.replay };
    let e = pidail::dqfd_train_vec(&mut v, Some(&demos), &small_buffer).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument, "the buffer must exceed the copies: {}", e.message);
}

#[test]
fn sac_defaults_are_stable_baselines3_s() {
    let sac = Sac::default();
    let part = &sac.off_policy;
    assert_eq!(part.network, Network { hidden: vec![256, 256], activation: Activation::Relu });
    assert_eq!(part.optimizer, Optimizer { learning_rate: 3e-4, max_grad_norm: 0.0 });
    assert_eq!(part.replay, Replay { buffer_size: 1_000_000, batch_size: 256 });
    assert_eq!(part.target, TargetNetwork { update_every: 1, tau: 0.005 });
    assert_eq!(part.schedule, Schedule { total_steps: 100_000, train_every: 1 });
    assert_eq!((part.gamma, part.seed), (0.99, 0));
    assert_eq!((sac.learning_starts, sac.gradient_steps), (100, 1));
    assert!(sac.learn_ent_coef && sac.auto_target_entropy);
    assert_eq!((sac.ent_coef, sac.target_entropy), (1.0, 0.0));
}

fn small_sac<'a>(steps: i64, width: i32) -> Sac<'a> {
    let mut sac = Sac::default();
    sac.off_policy.network = Network { hidden: vec![width, width], activation: Activation::Relu };
    sac.off_policy.optimizer.learning_rate = 1e-3;
    sac.off_policy.schedule.total_steps = steps;
    sac
}

#[test]
fn sac_learns_pendulum_in_a_short_run() {
    let mut env = Env::make("Pendulum-v1", None).unwrap();
    let mut eval_env = Env::make("Pendulum-v1", None).unwrap();
    let mut names = Vec::new();
    let mut stages = Vec::new();
    let sac = small_sac(4000, 32).with_progress(|p| {
        stages.push(p.stage().to_string());
        names = p.metrics().map(|(name, _)| name.to_string()).collect();
        true
    });
    let policy = pidail::sac_train(&mut env, &sac).unwrap();
    drop(sac);
    assert!(stages.iter().all(|s| s == "sac"));
    assert_eq!(names[..3], ["loss", "actor_loss", "ent_coef"]);
    let r = pidail::evaluate(&policy, &mut eval_env, 10, 1000).unwrap();
    assert!(r.mean_return > -600.0, "random play scores about -1200: {}", r.mean_return);
    assert_eq!(policy.action_space().unwrap(), Space::bounded(vec![-2.0], vec![2.0]));
    let a = policy.act(&[1.0, 0.0, 3.0]).unwrap();
    assert!(a.len() == 1 && (-2.0..=2.0).contains(&a[0]));
}

/// A point on [-1, 1] from -0.5 moves by the action (a box of [-0.5, 0.5]);
/// the reward is minus its distance to 0.5. Only the time limit ends an
/// episode (tests/capi/test_sac.c's task).
struct Reach {
    x: f32,
}

impl HostEnv for Reach {
    fn observation_space(&self) -> Space {
        Space::bounded(vec![-1.0], vec![1.0])
    }

    fn action_space(&self) -> Space {
        Space::bounded(vec![-0.5], vec![0.5])
    }

    fn max_episode_steps(&self) -> i32 {
        10
    }

    fn reset(&mut self, _seed: Option<u64>, obs: &mut [f32]) -> pidail::Result<()> {
        self.x = -0.5;
        obs[0] = self.x;
        Ok(())
    }

    fn step(&mut self, action: &[f32], obs: &mut [f32]) -> pidail::Result<StepResult> {
        self.x = (self.x + action[0]).clamp(-1.0, 1.0);
        obs[0] = self.x;
        Ok(StepResult { reward: -f64::from((self.x - 0.5).abs()), terminated: false, truncated: false })
    }
}

#[test]
fn sac_in_a_host_env_and_every_copy_of_a_vector_env() {
    let mut host = Env::custom(Reach { x: 0.0 }).unwrap();
    let mut sac = small_sac(2000, 32);
    sac.off_policy.replay.batch_size = 64;
    sac.off_policy.seed = 7;
    let policy = pidail::sac_train(&mut host, &sac).unwrap();
    assert!(policy.act(&[-0.6]).unwrap()[0] > 0.25, "left of the goal it moves right");
    assert!(policy.act(&[0.95]).unwrap()[0] < -0.2, "right of the goal it moves left");
    let mut v = VecEnv::make("LunarLander-v3", Some("continuous=1"), 2, 1).unwrap();
    let mut tiny = small_sac(200, 8);
    tiny.off_policy.replay.batch_size = 32;
    assert_eq!(pidail::sac_train_vec(&mut v, &tiny).unwrap().observation_dim(), 8);
}

#[test]
fn bad_sac_options_are_named() {
    let mut env = Env::make("Pendulum-v1", None).unwrap();
    let mut sac = small_sac(100, 8);
    sac.learning_starts = -1;
    let e = pidail::sac_train(&mut env, &sac).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("def.learning_starts is -1"), "{}", e.message);
    let mut sac = small_sac(100, 8);
    sac.ent_coef = 0.0;
    let e = pidail::sac_train(&mut env, &sac).unwrap_err();
    assert!(e.message.contains("def.ent_coef is 0"), "{}", e.message);
    let mut sac = small_sac(100, 8);
    sac.off_policy.target.tau = 0.0;
    let e = pidail::sac_train(&mut env, &sac).unwrap_err();
    assert!(e.message.contains("def.off_policy.target.tau is 0"), "{}", e.message);
    let mut cartpole = Env::make("CartPole-v1", None).unwrap();
    let e = pidail::sac_train(&mut cartpole, &small_sac(100, 8)).unwrap_err();
    assert_eq!(e.status, Status::Shape);
    assert!(e.message.contains("SAC needs box actions"), "{}", e.message);
    let cancel = small_sac(500, 8).with_progress(|_| false);
    assert_eq!(pidail::sac_train(&mut env, &cancel).unwrap_err().status, Status::Cancelled);
}

/// Two Pendulum episodes of a quickly trained SAC policy (1000 steps, 32 wide).
fn pendulum_demos() -> pidail::Dataset {
    let mut env = Env::make("Pendulum-v1", None).unwrap();
    let mut sac = small_sac(1000, 32);
    sac.off_policy.network.hidden = vec![32];
    let demonstrator = pidail::sac_train(&mut env, &sac).unwrap();
    pidail::collect(&mut env, &demonstrator, &Noise::default(), 2, 0, 0).unwrap()
}

fn small_sqil_sac<'a>() -> SqilSac<'a> {
    let mut sqil = SqilSac::default();
    sqil.sac.off_policy.network = Network { hidden: vec![32, 32], activation: Activation::Relu };
    sqil.sac.off_policy.schedule.total_steps = 800;
    sqil.sac.off_policy.replay.batch_size = 64;
    sqil.sac.off_policy.seed = 3;
    sqil.sac.learning_starts = 200;
    sqil
}

#[test]
fn sqil_sac_defaults_are_sac_s_and_imitation_s() {
    let sqil = SqilSac::default();
    let sac = Sac::default();
    assert_eq!(sqil.demo_fraction, 0.5);
    assert_eq!(sqil.sac.off_policy.network, sac.off_policy.network);
    assert_eq!(sqil.sac.off_policy.replay, sac.off_policy.replay);
    assert_eq!(sqil.sac.off_policy.target, sac.off_policy.target);
    assert_eq!(sqil.sac.off_policy.schedule, sac.off_policy.schedule);
    assert_eq!((sqil.sac.learning_starts, sqil.sac.gradient_steps, sqil.sac.ent_coef), (100, 1, 1.0));
    assert!(sqil.sac.off_policy.eval.is_none() && !sqil.sac.off_policy.progress.is_set());
}

#[test]
fn sqil_sac_same_seed_same_actions_and_every_copy_of_a_vector_env() {
    let demos = pendulum_demos();
    let mut env = Env::make("Pendulum-v1", None).unwrap();
    let mut stages = Vec::new();
    let sqil = small_sqil_sac().with_progress(|p| {
        stages.push(p.stage().to_string());
        true
    });
    let policy = pidail::sqil_sac_train(&mut env, &demos, &sqil).unwrap();
    drop(sqil);
    assert!(!stages.is_empty() && stages.iter().all(|s| s == "sqil_sac"), "{:?}", stages);
    let again = pidail::sqil_sac_train(&mut env, &demos, &small_sqil_sac()).unwrap();
    let other = pidail::sqil_sac_train(&mut env, &demos, &SqilSac { demo_fraction: 0.25, ..small_sqil_sac() }).unwrap();
    let obs: Vec<f32> = (0..30).map(|i| ((i * 7) % 13) as f32 / 6.5 - 1.0).collect();
    let m = Matrix::row_major(&obs, 10, 3).unwrap();
    let actions = policy.act_batch(&m).unwrap();
    assert!(actions.iter().all(|a| (-2.0..=2.0).contains(a)), "{:?}", actions);
    assert_eq!(again.act_batch(&m).unwrap(), actions, "the same seed, the same policy");
    assert_ne!(other.act_batch(&m).unwrap(), actions);
    assert_eq!(policy.action_space().unwrap(), Space::bounded(vec![-2.0], vec![2.0]));
    let mut v = VecEnv::make("Pendulum-v1", None, 2, 1).unwrap();
    let mut tiny = small_sqil_sac();
    tiny.sac.off_policy.schedule.total_steps = 200;
    tiny.sac.learning_starts = 50;
    assert_eq!(pidail::sqil_sac_train_vec(&mut v, &demos, &tiny).unwrap().observation_dim(), 3);
}

#[test]
fn bad_sqil_sac_options_are_named() {
    let demos = pendulum_demos();
    let mut env = Env::make("Pendulum-v1", None).unwrap();
    for fraction in [0.0, 1.0, f64::NAN] {
        let e = pidail::sqil_sac_train(&mut env, &demos, &SqilSac { demo_fraction: fraction, ..small_sqil_sac() })
            .unwrap_err();
        assert_eq!(e.status, Status::InvalidArgument);
        assert!(e.message.contains("def.demo_fraction is"), "{}", e.message);
    }
    let mut sqil = small_sqil_sac();
    sqil.sac.learning_starts = -1;
    let e = pidail::sqil_sac_train(&mut env, &demos, &sqil).unwrap_err();
    assert!(e.message.contains("def.sac.learning_starts is -1"), "{}", e.message);
    let mut sqil = small_sqil_sac();
    sqil.sac.off_policy.replay.batch_size = 1;
    let e = pidail::sqil_sac_train(&mut env, &demos, &sqil).unwrap_err();
    assert!(e.message.contains("def.sac.off_policy.replay.batch_size is 1"), "{}", e.message);
    let mut cartpole = Env::make("CartPole-v1", None).unwrap();
    let e = pidail::sqil_sac_train(&mut cartpole, &demos, &small_sqil_sac()).unwrap_err();
    assert_eq!(e.status, Status::Shape);
    let cancel = small_sqil_sac().with_progress(|_| false);
    assert_eq!(pidail::sqil_sac_train(&mut env, &demos, &cancel).unwrap_err().status, Status::Cancelled);
}

#[test]
fn progress_lends_the_evaluated_policy_and_a_kept_one_outlives_the_call() {
    let demos = pendulum_demos();
    let mut env = Env::make("Pendulum-v1", None).unwrap();
    let mut eval_env = Env::make("Pendulum-v1", None).unwrap();
    let mut kept: Vec<(i64, Policy)> = Vec::new();
    let mut lent_without_eval = 0;
    let mut sqil = small_sqil_sac().with_progress(|p| {
        match (p.metric("eval_return"), p.policy().unwrap()) {
            (Some(_), Some(policy)) => kept.push((p.done(), policy)),
            (None, Some(_)) => lent_without_eval += 1,
            (Some(_), None) => panic!("a report with eval_return lent no policy"),
            (None, None) => {}
        }
        true
    });
    sqil.sac.off_policy.eval = Some(Evaluation { env: &mut eval_env, episodes: 1, every: 400, seed: 0 });
    let policy = pidail::sqil_sac_train(&mut env, &demos, &sqil).unwrap();
    drop(sqil);
    assert_eq!(lent_without_eval, 0);
    assert_eq!(kept.iter().map(|(done, _)| *done).collect::<Vec<_>>(), [400, 800]);
    let obs = [0.5f32, -0.5, 1.0];
    // Every kept policy still acts after training; the last is the policy returned.
    for (_, p) in &kept {
        let a = p.act(&obs).unwrap();
        assert!(a.len() == 1 && (-2.0..=2.0).contains(&a[0]));
    }
    assert_eq!(kept[1].1.act(&obs).unwrap(), policy.act(&obs).unwrap());
    drop(policy);
    let (_, first) = kept.remove(0);
    drop(kept);
    assert_eq!(pidail::evaluate(&first, &mut eval_env, 1, 0).unwrap().episodes, 1);
    let path = common::scratch_dir("sqil_sac_checkpoint").join("first.npz");
    first.save(&path).unwrap();
    assert_eq!(Policy::load(&path).unwrap().act(&obs).unwrap(), first.act(&obs).unwrap());
}
