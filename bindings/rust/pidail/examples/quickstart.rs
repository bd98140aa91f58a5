//! quickstart: the whole method from Rust, in one page.
//!
//!     cargo run --example quickstart [-- SEED]
//!
//! Collects CartPole demonstrations from an indecisive demonstrator (the
//! built-in expert, acting at random 80% of the time in half of its state
//! space's regions), prunes them (k-means groups, group dispersion), trains
//! behavior cloning on all of them and on what pruning kept, from the same
//! seed, and prints both policies' scores over 50 episodes. The same steps
//! and numbers as examples/c/quickstart.c, so both print the same table.

use pidail::{Bc, Dataset, Env, EvalResult, KMeans, Noise, NoiseKind, Policy, Prune, PruneMethod};
use std::process::ExitCode;

fn train_and_score(demos: &Dataset, env: &mut Env, seed: u64) -> pidail::Result<EvalResult> {
    let policy = pidail::bc_train(demos, &Bc { seed, ..Default::default() })?;
    pidail::evaluate(&policy, env, 50, 1000)
}

fn run(seed: u64) -> pidail::Result<()> {
    // 1. Demonstrations from an indecisive demonstrator.
    let mut env = Env::make("CartPole-v1", None)?;
    let expert = Policy::expert("CartPole-v1", None)?;
    let noise = Noise { kind: NoiseKind::Indecisive, epsilon: 0.8, seed, ..Default::default() };
    let demos = pidail::collect(&mut env, &expert, &noise, 20, seed * 1000, 0)?;

    // 2. Group similar states and prune the most dispersed groups.
    let km = KMeans { k: 50, seed, standardize: true, ..Default::default() };
    let pd = Prune { method: PruneMethod::GroupDispersion, remove_above_percentile: 80.0, ..Default::default() };
    let (kept, report) = pidail::prune_with_kmeans(&demos, Some(&km), Some(&pd))?;
    let q = report.quality(&demos)?;

    // 3. Behavior cloning on both, from the same seed; 4. score both.
    let all = train_and_score(&demos, &mut env, seed)?;
    let pruned = train_and_score(&kept, &mut env, seed)?;

    let size = demos.len();
    println!("CartPole-v1, indecisive demonstrator, seed {}", seed);
    println!("  {:<10} {:>12} {:>22}", "data", "transitions", "BC return (50 episodes)");
    println!("  {:<10} {:>12} {:>14.1} +- {:>5.1}", "all", size, all.mean_return, all.stderr_return);
    println!("  {:<10} {:>12} {:>14.1} +- {:>5.1}", "pruned", report.kept(), pruned.mean_return, pruned.stderr_return);
    println!(
        "pruning removed {} transitions: precision {:.2}, recall {:.2} against the deviated steps",
        size - report.kept(),
        q.precision,
        q.recall
    );
    Ok(())
}

fn main() -> ExitCode {
    let seed = match std::env::args().nth(1).map(|s| s.parse::<u64>()) {
        None => 0,
        Some(Ok(seed)) => seed,
        Some(Err(e)) => {
            eprintln!("quickstart: SEED must be a non-negative integer ({})", e);
            return ExitCode::from(2);
        }
    };
    match run(seed) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("quickstart: {}", e);
            ExitCode::FAILURE
        }
    }
}
