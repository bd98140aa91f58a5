//! Send and Sync where the C API's threading rules allow, and real use from
//! several threads at once.

mod common;

use pidail::{Clustering, Dataset, Env, KMeans, Noise, Policy, PruneReport, VecEnv};

fn assert_send<T: Send>() {}
fn assert_sync<T: Sync>() {}

#[test]
fn every_handle_is_send_and_the_read_only_ones_are_sync() {
    assert_send::<Dataset>();
    assert_send::<Clustering>();
    assert_send::<PruneReport>();
    assert_send::<Env>();
    assert_send::<VecEnv>();
    assert_send::<Policy>();
    assert_sync::<Dataset>();
    assert_sync::<Clustering>();
    assert_sync::<PruneReport>();
    assert_sync::<Policy>();
    assert_send::<pidail::Error>();
    assert_sync::<pidail::Error>();
}

#[test]
fn one_policy_acts_from_several_threads_at_once() {
    let expert = Policy::expert("CartPole-v1", None).unwrap();
    let demos = common::cartpole_demos(2, &Noise::default());
    let policy = pidail::bc_train(&demos, &pidail::Bc { epochs: 2, ..Default::default() }).unwrap();
    let view = demos.view().unwrap();
    let expected: Vec<i32> = (0..200).map(|i| policy.act_discrete(view.observation(i)).unwrap()).collect();
    std::thread::scope(|s| {
        for _ in 0..4 {
            s.spawn(|| {
                for (i, want) in expected.iter().enumerate() {
                    assert_eq!(policy.act_discrete(view.observation(i)).unwrap(), *want);
                }
                // Each thread its own env, the policies shared.
                let mut env = Env::make("CartPole-v1", None).unwrap();
                assert_eq!(pidail::evaluate(&expert, &mut env, 1, 0).unwrap().mean_return, 500.0);
            });
        }
    });
}

#[test]
fn datasets_and_clusterings_are_read_concurrently_and_moved_across_threads() {
    let demos = common::cartpole_demos(2, &Noise::default());
    let clusters = pidail::kmeans(&demos.observations().unwrap(), &KMeans { k: 5, ..Default::default() }).unwrap();
    let counts: Vec<usize> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..3)
            .map(|_| {
                s.spawn(|| {
                    let x = demos.observations().unwrap();
                    let labels = clusters.predict(&x).unwrap();
                    assert_eq!(labels, clusters.labels());
                    demos.select(&vec![1; demos.len()]).unwrap().len()
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert!(counts.iter().all(|&n| n == demos.len()));
    // An environment made on one thread is stepped and dropped on another.
    let mut env = Env::make("CartPole-v1", None).unwrap();
    env.reset(Some(0)).unwrap();
    let moved = std::thread::spawn(move || {
        let s = env.step_discrete(1).unwrap();
        drop(env);
        s.obs.len()
    });
    assert_eq!(moved.join().unwrap(), 4);
    let dataset_on_another_thread = std::thread::spawn(move || demos.len()).join().unwrap();
    assert_eq!(dataset_on_another_thread, 1000);
}

/// `steps` steps of a seeded cheetah under a fixed gait: the last observation and the x reached.
fn cheetah_run(seed: u64, steps: usize) -> (Vec<f32>, Option<f64>) {
    let mut env = Env::make("HalfCheetahODE-v0", None).unwrap();
    let mut obs = env.reset(Some(seed)).unwrap();
    for t in 0..steps {
        let action: Vec<f32> = (0..6).map(|j| (0.1 * t as f32 + j as f32).sin()).collect();
        obs = env.step(&action).unwrap().obs;
    }
    (obs, env.info().unwrap().get("x_position"))
}

#[test]
fn legged_robots_on_distinct_threads_step_at_once_as_they_do_alone() {
    // Each ODE world has its own step scheduler; a shared one fails ODE's
    // internal checks (or crashes) when two worlds step at the same time.
    let alone: Vec<_> = (0..3).map(|seed| cheetah_run(seed, 600)).collect();
    let together: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..3).map(|seed| s.spawn(move || cheetah_run(seed, 600))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(together, alone);
}
