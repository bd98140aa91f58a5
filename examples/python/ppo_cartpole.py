#!/usr/bin/env python3
"""ppo_cartpole: PPO on CartPole-v1 with rl-baselines3-zoo's tuned settings, seed by seed.

    ppo_cartpole.py [SEED ...]   (default: 0 1 2)

8 CartPole copies, 100,000 steps, n_steps 32, batch 256, GAE lambda 0.8,
gamma 0.98, 20 epochs, learning rate linear from 1e-3, clip range linear
from 0.2 (hyperparams/ppo.yml). For each seed it prints the training's
wall time and the deterministic policy's mean return over 100 episodes
(reset seeds 1000 .. 1099); the target is 500, the episode limit.

The package is found through PYTHONPATH, or else in this repository's
bindings/python; the library through PIDAIL_LIBRARY, PIDAIL_LIB_DIR or the
system's loader path.
"""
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

ZOO = dict(total_steps=100_000, n_steps=32, batch_size=256, gae_lambda=0.8, gamma=0.98, n_epochs=20, ent_coef=0.0,
           learning_rate=1e-3, learning_rate_schedule="linear", clip_range=0.2, clip_range_schedule="linear")


def main(seeds):
    for seed in seeds:
        with pidail.VecEnv("CartPole-v1", 8) as vec, pidail.make("CartPole-v1") as env:
            start = time.perf_counter()
            policy = pidail.ppo(vec, seed=seed, **ZOO)
            seconds = time.perf_counter() - start
            r = pidail.evaluate(policy, env, 100, seed=1000)
            print(f"seed {seed}: {seconds:.1f} s, mean return {r.mean_return:.1f} +- {r.std_return:.1f} "
                  f"over {r.episodes} episodes (mean length {r.mean_length:.1f})")


if __name__ == "__main__":
    main([int(s) for s in sys.argv[1:]] or [0, 1, 2])
