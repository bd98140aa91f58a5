//! Helpers shared by the test files (each file is its own crate and uses a
//! different subset, hence the dead_code allowance).
#![allow(dead_code)]

use pidail::{Dataset, Env, Noise, NoiseKind, Policy};
use std::path::PathBuf;

/// A fresh, empty directory for one test's files, under Cargo's temp dir.
pub fn scratch_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("pidail-tests").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create a scratch directory");
    dir
}

/// `episodes` CartPole episodes from the built-in expert with `noise`.
pub fn cartpole_demos(episodes: i32, noise: &Noise) -> Dataset {
    let mut env = Env::make("CartPole-v1", None).unwrap();
    let expert = Policy::expert("CartPole-v1", None).unwrap();
    pidail::collect(&mut env, &expert, noise, episodes, 0, 0).unwrap()
}

/// The quickstart's indecisive demonstrator: random 80% of the time in half of the regions.
pub fn indecisive(seed: u64) -> Noise {
    Noise { kind: NoiseKind::Indecisive, epsilon: 0.8, seed, ..Default::default() }
}

/// Three well-separated 2-D blobs of `per_blob` points each, row-major, with
/// the blob of each point.
pub fn three_blobs(per_blob: usize) -> (Vec<f32>, Vec<usize>) {
    let centres = [(0.0f32, 0.0f32), (10.0, 0.0), (0.0, 10.0)];
    let mut points = Vec::new();
    let mut blob = Vec::new();
    for (b, (cx, cy)) in centres.iter().enumerate() {
        for i in 0..per_blob {
            // A small deterministic spread around the centre.
            let angle = i as f32 * 2.399;
            let radius = 0.1 + 0.5 * (i as f32 / per_blob as f32);
            points.push(cx + radius * angle.cos());
            points.push(cy + radius * angle.sin());
            blob.push(b);
        }
    }
    (points, blob)
}

/// Whether two labelings group the points the same way (labels may be permuted).
pub fn same_partition(a: &[i32], b: &[usize]) -> bool {
    use std::collections::HashMap;
    let mut forward = HashMap::new();
    let mut backward = HashMap::new();
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| *forward.entry(*x).or_insert(*y) == *y && *backward.entry(*y).or_insert(*x) == *x)
}
