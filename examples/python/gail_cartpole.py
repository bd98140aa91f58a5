#!/usr/bin/env python3
"""gail_cartpole: GAIL on CartPole-v1 with the `imitation` library's documentation example, seed by seed.

    gail_cartpole.py [--steps N] [--episodes E] [SEED ...]   (defaults: 800000 steps, 20 episodes, seeds 0 1 2)

The demonstrations are E episodes of the built-in CartPole expert (500 steps
each, reset seeds 10000 ..). The learner is pidail.gail with the preset
"docs_cartpole" (imitation's docs/algorithms/gail.rst: PPO batch 64, ent_coef
0, lr 4e-4, gamma 0.95, 5 epochs, n_steps 2048 on 8 copies; a RunningNorm
reward net; demo_batch_size 1024, a replay of 512 generator transitions, 8
discriminator updates a round) for N steps; the example's comment says
800,000 steps match the expert. For each seed it prints the training's wall
time and the generator's deterministic mean return over 100 episodes (reset
seeds 1000 .. 1099) on the env's true reward; the expert scores 500.

The package is found through PYTHONPATH, or else in this repository's
bindings/python; the library through PIDAIL_LIBRARY, PIDAIL_LIB_DIR or the
system's loader path.
"""
import argparse
import pathlib
import sys
import time

try:
    import pidail
except ImportError as exc:
    if exc.name != "pidail":
        raise
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "bindings" / "python"))
    import pidail


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=800_000)
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("seeds", type=int, nargs="*", default=[0, 1, 2])
    args = parser.parse_args()
    with pidail.make("CartPole-v1") as env:
        demos = pidail.collect(env, pidail.expert("CartPole-v1"), args.episodes, seed=10_000)
    for seed in args.seeds:
        with pidail.VecEnv("CartPole-v1", 8) as vec, pidail.make("CartPole-v1") as env:
            start = time.perf_counter()
            policy = pidail.gail(vec, demos, preset="docs_cartpole", total_steps=args.steps, seed=seed)
            seconds = time.perf_counter() - start
            r = pidail.evaluate(policy, env, 100, seed=1000)
            print(f"seed {seed}: {seconds:.1f} s, mean return {r.mean_return:.1f} +- {r.std_return:.1f} "
                  f"over {r.episodes} episodes (mean length {r.mean_length:.1f})", flush=True)


if __name__ == "__main__":
    main()
