#!/usr/bin/env python3
"""gail_hopper: a first try of GAIL on HopperODE-v0, from a demonstrator PPO trains first.

    gail_hopper.py [PPO_STEPS [GAIL_STEPS]]   (defaults: 1000000 2000000)

There is no built-in robot expert yet, so the demonstrator is PPO on the env's
true reward with rl-baselines3-zoo's Hopper-v4 settings (one env, observation
and reward normalisation, batch 32, n_steps 512, gamma 0.999, lr 9.80828e-5,
ent_coef 2.29519e-3, clip 0.2, 5 epochs, GAE 0.99, max_grad_norm 0.7, vf_coef
0.835671, log_std_init -2, 2 x 256 ReLU; not ortho_init=False, which PPO here
lacks), seed 0. Its 25 episodes (reset seeds 20000 ..) are the demonstrations;
GAIL runs the "hopper" preset (imitation's tuned seals Hopper settings) on 8
copies for GAIL_STEPS, seed 0, with an evaluation every fifth of the budget.
Both policies are scored over 20 episodes (reset seeds 1000 ..) on the true
reward.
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

ZOO_HOPPER = dict(normalize_observations=True, normalize_rewards=True, batch_size=32, n_steps=512, gamma=0.999,
                  learning_rate=9.80828e-05, ent_coef=0.00229519, clip_range=0.2, n_epochs=5, gae_lambda=0.99,
                  max_grad_norm=0.7, vf_coef=0.835671, log_std_init=-2.0,
                  policy_network_hidden=(256, 256), policy_network_activation="relu",
                  value_network_hidden=(256, 256), value_network_activation="relu")


def report(r):
    if "eval_return" in r.metrics:
        shown = ("disc_loss", "disc_acc", "gen_reward", "train_return", "eval_return")
        print(r.done, " ".join(f"{k} {r.metrics[k]:.3f}" for k in shown), flush=True)


def main(ppo_steps, gail_steps):
    with pidail.make("HopperODE-v0") as env, pidail.make("HopperODE-v0") as eval_env:
        start = time.perf_counter()
        demonstrator = pidail.ppo(env, total_steps=ppo_steps, seed=0, **ZOO_HOPPER)
        e = pidail.evaluate(demonstrator, eval_env, 20, seed=1000)
        print(f"demonstrator: PPO {ppo_steps} steps in {time.perf_counter() - start:.0f} s, "
              f"{e.mean_return:.1f} +- {e.std_return:.1f} (mean length {e.mean_length:.0f})", flush=True)
        demos = pidail.collect(env, demonstrator, 25, seed=20_000)
    with pidail.VecEnv("HopperODE-v0", 8) as vec, pidail.make("HopperODE-v0") as eval_env:
        start = time.perf_counter()
        policy = pidail.gail(vec, demos, preset="hopper", total_steps=gail_steps, seed=0, eval_env=eval_env,
                             eval_every=gail_steps // 5, eval_episodes=5, progress=report)
        r = pidail.evaluate(policy, eval_env, 20, seed=1000)
        print(f"GAIL: {gail_steps} steps in {time.perf_counter() - start:.0f} s, "
              f"{r.mean_return:.1f} +- {r.std_return:.1f} (mean length {r.mean_length:.0f})", flush=True)


if __name__ == "__main__":
    args = [int(a) for a in sys.argv[1:]]
    main(*(args + [1_000_000, 2_000_000][len(args):]))
