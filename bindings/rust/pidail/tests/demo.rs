//! Built-in experts, noise models and collecting demonstrations.

mod common;

use pidail::{Env, Noise, NoiseKind, Policy, Status};

#[test]
fn the_cartpole_expert_balances_to_the_limit() {
    let expert = Policy::expert("CartPole-v1", None).unwrap();
    let mut env = Env::make("CartPole-v1", None).unwrap();
    let r = pidail::evaluate(&expert, &mut env, 10, 1000).unwrap();
    assert_eq!((r.episodes, r.mean_return, r.std_return, r.mean_length), (10, 500.0, 0.0, 500.0));
    assert_eq!(expert.save("expert.npz").unwrap_err().status, Status::Unsupported);
}

#[test]
fn an_env_without_an_expert_is_not_found() {
    let e = Policy::expert("Pendulum-v1", None).unwrap_err();
    assert_eq!(e.status, Status::NotFound);
    assert!(e.message.contains("CartPole-v1"), "lists the ids with an expert: {}", e.message);
}

#[test]
fn clean_collection_records_no_deviations() {
    let demos = common::cartpole_demos(3, &Noise::default());
    let v = demos.view().unwrap();
    assert_eq!(v.size, 1500);
    assert_eq!(v.episode_count, 3);
    assert!(v.deviated.unwrap().iter().all(|&d| d == 0));
    assert_eq!(v.truncated.iter().filter(|&&t| t == 1).count(), 3, "each episode hits the time limit");
    assert!(v.demonstrator.iter().all(|&d| d == 0));
}

#[test]
fn epsilon_noise_deviates_about_half_as_often_as_it_acts_at_random() {
    // A uniformly random action out of 2 differs from the expert's half the time.
    let noise = Noise { kind: NoiseKind::Epsilon, epsilon: 0.3, seed: 9, ..Default::default() };
    let mut env = Env::make("CartPole-v1", None).unwrap();
    let expert = Policy::expert("CartPole-v1", None).unwrap();
    let demos = pidail::collect(&mut env, &expert, &noise, 10, 0, 4).unwrap();
    let v = demos.view().unwrap();
    let share = v.deviated.unwrap().iter().filter(|&&d| d == 1).count() as f64 / v.size as f64;
    assert!((share - 0.15).abs() < 0.04, "deviated share {}", share);
    assert!(v.demonstrator.iter().all(|&d| d == 4));
    let again = pidail::collect(&mut env, &expert, &noise, 10, 0, 4).unwrap();
    assert_eq!(again.view().unwrap().actions, v.actions, "the same seeds give the same data");
}

#[test]
fn indecisive_noise_defaults_and_invalid_values() {
    let d = Noise::default();
    assert_eq!(d.kind, NoiseKind::None);
    assert_eq!((d.epsilon, d.sigma, d.region_fraction, d.regions, d.region_episodes), (0.1, 0.1, 0.5, 20, 10));
    let mut env = Env::make("CartPole-v1", None).unwrap();
    let expert = Policy::expert("CartPole-v1", None).unwrap();
    let bad = Noise { kind: NoiseKind::Epsilon, epsilon: 1.5, ..Default::default() };
    let e = pidail::collect(&mut env, &expert, &bad, 1, 0, 0).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("epsilon"), "{}", e.message);
    let lander = Policy::expert("LunarLander-v3", None).unwrap();
    let e = pidail::collect(&mut env, &lander, &Noise::default(), 1, 0, 0).unwrap_err();
    assert_eq!(e.status, Status::Shape, "the expert's spaces must match the env's");
}
