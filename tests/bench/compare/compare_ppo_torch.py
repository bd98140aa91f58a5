"""One PPO minibatch update, pidail against PyTorch, one thread each, in one run.

The update is stable-baselines3's (PPO.train's inner loop): actor and critic
forward on a batch of 64, log-probabilities and entropies from the policy's
distribution (categorical, or diagonal Gaussian with a state-independent
log-std), advantages standardised, the clipped surrogate (clip 0.2), the
value's MSE (vf_coef 0.5), the entropy term (ent_coef 0), the approximate
KL and clip fraction SB3 computes per minibatch, backward, the global
gradient-norm clip (0.5) over every parameter, and Adam (lr 3e-4, eps 1e-5).
Cases, as in tests/bench/ppo_bench.cpp:
  discrete_64:    4 observations, 2 actions, pi/vf 64x64 tanh;
  continuous_64:  17 observations, 6-dim Gaussian, pi/vf 64x64 tanh;
  continuous_256: the same with pi/vf 256x256 ReLU.
pidail runs build/release/tests/bench/bench_ppo (Google Benchmark, JSON out);
PyTorch (Debian's python3-torch, CPU) runs here with torch.set_num_threads(1)
and OMP_NUM_THREADS=OPENBLAS_NUM_THREADS=1 set before import. Both sides are
timed for about --seconds each, best of --repeats, by the wall clock and by
CPU time (the steadier figure when other work shares the cores).

usage: /usr/bin/python3 tests/bench/compare/compare_ppo_torch.py build/release/tests/bench/bench_ppo
"""
import argparse
import json
import os
import subprocess
import sys
import time

os.environ["OMP_NUM_THREADS"] = "1"
os.environ["OPENBLAS_NUM_THREADS"] = "1"

CASES = {
    "discrete_64": (4, 2, True, 64, "tanh"),
    "continuous_64": (17, 6, False, 64, "tanh"),
    "continuous_256": (17, 6, False, 256, "relu"),
}


def torch_rates(seconds, repeats):
    import torch
    from torch.distributions import Categorical, Normal

    torch.set_num_threads(1)
    torch.manual_seed(0)

    def mlp(sizes, act):
        layers = []
        for i in range(len(sizes) - 1):
            layers.append(torch.nn.Linear(sizes[i], sizes[i + 1]))
            if i + 2 < len(sizes):
                layers.append(torch.nn.Tanh() if act == "tanh" else torch.nn.ReLU())
        return torch.nn.Sequential(*layers)

    def rate(step):
        """(updates per wall-clock second, per CPU second), each the best of the repeats."""
        wall, cpu = 0.0, 0.0
        for _ in range(repeats):
            n, t0, c0 = 0, time.perf_counter(), time.process_time()
            while time.perf_counter() - t0 < seconds:
                for _ in range(10):
                    step()
                n += 10
            wall = max(wall, n / (time.perf_counter() - t0))
            cpu = max(cpu, n / (time.process_time() - c0))
        return wall, cpu

    out = {}
    for name, (obs_dim, n_act, discrete, width, act) in CASES.items():
        actor = mlp([obs_dim, width, width, n_act], act)
        critic = mlp([obs_dim, width, width, 1], act)
        params = list(actor.parameters()) + list(critic.parameters())
        log_std = None
        if not discrete:
            log_std = torch.nn.Parameter(torch.zeros(n_act))
            params.append(log_std)
        opt = torch.optim.Adam(params, lr=3e-4, eps=1e-5)
        b = 64
        obs = torch.rand(b, obs_dim) * 2 - 1
        actions = torch.randint(0, n_act, (b,)) if discrete else torch.rand(b, n_act) * 2 - 1
        old_log_prob = torch.full((b,), -0.69) if discrete else -1.5 * n_act + 0.3 * torch.rand(b)
        old_values = torch.rand(b)
        advantages = torch.rand(b) * 2 - 1
        returns = torch.rand(b)

        def step(actor=actor, critic=critic, log_std=log_std, opt=opt, params=params, discrete=discrete,
                 obs=obs, actions=actions, old_log_prob=old_log_prob, advantages=advantages, returns=returns):
            logits_or_mean = actor(obs)
            values = critic(obs).flatten()
            if discrete:
                dist = Categorical(logits=logits_or_mean)
                log_prob, entropy = dist.log_prob(actions), dist.entropy()
            else:
                dist = Normal(logits_or_mean, torch.ones_like(logits_or_mean) * log_std.exp())
                log_prob, entropy = dist.log_prob(actions).sum(dim=1), dist.entropy().sum(dim=1)
            adv = (advantages - advantages.mean()) / (advantages.std() + 1e-8)
            ratio = torch.exp(log_prob - old_log_prob)
            policy_loss = -torch.min(adv * ratio, adv * torch.clamp(ratio, 0.8, 1.2)).mean()
            clip_fraction = torch.mean((torch.abs(ratio - 1) > 0.2).float()).item()
            value_loss = torch.nn.functional.mse_loss(returns, values)
            entropy_loss = -torch.mean(entropy)
            loss = policy_loss + 0.0 * entropy_loss + 0.5 * value_loss
            with torch.no_grad():
                log_ratio = log_prob - old_log_prob
                approx_kl = torch.mean((torch.exp(log_ratio) - 1) - log_ratio).cpu().numpy()
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(params, 0.5)
            opt.step()
            return clip_fraction, approx_kl

        out[name] = rate(step)
    return out, torch.__version__


def pidail_rates(binary, seconds, repeats):
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
    res = subprocess.run([binary, "--benchmark_format=json", f"--benchmark_min_time={seconds}",
                          f"--benchmark_repetitions={repeats}"], capture_output=True, text=True, env=env, check=True)
    best = {}
    for b in json.loads(res.stdout)["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        key = b["run_name"].replace("BM_PpoUpdate_", "")
        if key in CASES:
            assert b["time_unit"] == "ns"
            wall, cpu = best.get(key, (0.0, 0.0))
            best[key] = (max(wall, 1e9 / b["real_time"]), max(cpu, 1e9 / b["cpu_time"]))
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bench_ppo", help="path to the bench_ppo binary")
    ap.add_argument("--seconds", type=float, default=1.0)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    mine = pidail_rates(args.bench_ppo, args.seconds, args.repeats)
    theirs, version = torch_rates(args.seconds, args.repeats)
    print(f"one PPO minibatch update (batch 64), one thread each; torch {version}; best of {args.repeats}")
    print("rates per wall-clock second, and per CPU second (steadier on a busy machine)")
    for key, (obs_dim, n_act, discrete, width, act) in CASES.items():
        (aw, ac), (bw, bc) = mine[key], theirs[key]
        label = f"{key}: {obs_dim} obs, {'Discrete' if discrete else 'Box'}({n_act}), pi/vf {width}x{width} {act}"
        print(f"{label}\n  pidail {aw:10.0f} updates/s ({1e6 / aw:8.2f} us); CPU {ac:10.0f}/s ({1e6 / ac:8.2f} us)\n"
              f"  torch  {bw:10.0f} updates/s ({1e6 / bw:8.2f} us); CPU {bc:10.0f}/s ({1e6 / bc:8.2f} us)\n"
              f"  pidail / torch {aw / bw:.1f} (wall), {ac / bc:.1f} (CPU)")


if __name__ == "__main__":
    sys.exit(main())
