"""One SAC gradient step in pidail against the same step in PyTorch, one thread each, in one run.

The step is stable-baselines3's SAC.train() body for one gradient step, with
SB3's default networks and settings on both sides: an actor obs -> 256 -> 256
-> (mean, log_std) ReLU with the log-std clamped to [-20, 2] and the tanh
squash, twin critics (obs, action) -> 256 -> 256 -> 1 ReLU and their target
copies, Adam 3e-4 for the actor, the critics and log(alpha), batch 256,
gamma 0.99, tau 0.005, target entropy -dim(A). Per step: sample the actor at
s (reparameterised) and at s' (no gradient), the temperature's loss and
step, the soft targets through the target critics, the critics' loss,
backward and step, the actor's loss through the updated critics, backward
and step, the Polyak update.

The PyTorch side is written here from SB3's algorithm (not imported: SB3 is
not installed), in two forms:
  sb3:    as SB3 runs it, the actor's loss also backpropagating into the
          critics' parameters (gradients SB3 computes and then zeroes);
  frozen: the critics' parameters frozen during the actor's loss (as
          Spinning Up does), the least work PyTorch can do for this step.
pidail runs build/release/tests/bench/bench_sac (Google Benchmark, JSON out).
Both sides run on one thread (torch.set_num_threads(1), and
OMP_NUM_THREADS=OPENBLAS_NUM_THREADS=1 before import: Debian's torch uses
OpenBLAS), the same batch every step, best of --repeats runs of about
--seconds each; with --rounds > 1 the two sides take turns that many times
and each keeps its best (on a shared machine, other work slows whichever side
runs beside it; turns spread that over both). Steps are timed in the
process's CPU time (Google Benchmark's cpu_time, Python's process_time): with
one thread a side, that is the work done, whatever else shares the cores;
--wall times them by the clock instead.

usage: /usr/bin/python3 tests/bench/compare/compare_sac_torch.py build/release/tests/bench/bench_sac
"""
import argparse
import copy
import json
import math
import os
import subprocess
import sys
import time

os.environ["OMP_NUM_THREADS"] = "1"
os.environ["OPENBLAS_NUM_THREADS"] = "1"

SIZES = [(17, 6), (3, 1)]  # HalfCheetah's observation and action sizes, and Pendulum's


def torch_rates(obs_dim, act_dim, seconds, repeats, frozen, wall):
    import torch
    from torch import nn

    torch.set_num_threads(1)
    torch.manual_seed(0)
    batch, gamma, tau, lr = 256, 0.99, 0.005, 3e-4

    def mlp(sizes):
        layers = []
        for i in range(len(sizes) - 1):
            layers.append(nn.Linear(sizes[i], sizes[i + 1]))
            if i + 2 < len(sizes):
                layers.append(nn.ReLU())
        return nn.Sequential(*layers)

    class Actor(nn.Module):
        def __init__(self):
            super().__init__()
            self.latent = nn.Sequential(mlp([obs_dim, 256, 256]), nn.ReLU())
            self.mu = nn.Linear(256, act_dim)
            self.log_std = nn.Linear(256, act_dim)

        def action_log_prob(self, obs):
            latent = self.latent(obs)
            mean = self.mu(latent)
            log_std = torch.clamp(self.log_std(latent), -20, 2)
            std = log_std.exp()
            u = mean + std * torch.randn_like(mean)
            action = torch.tanh(u)
            # SB3's SquashedDiagGaussianDistribution: the Gaussian's log-prob, minus log(1 - a^2 + 1e-6).
            gauss = -((u - mean) ** 2) / (2 * std**2) - log_std - math.log(math.sqrt(2 * math.pi))
            log_prob = gauss.sum(dim=1) - torch.log(1 - action**2 + 1e-6).sum(dim=1)
            return action, log_prob

    class Critic(nn.Module):
        def __init__(self):
            super().__init__()
            self.qs = nn.ModuleList([mlp([obs_dim + act_dim, 256, 256, 1]) for _ in range(2)])

        def forward(self, obs, action):
            x = torch.cat([obs, action], dim=1)
            return [q(x) for q in self.qs]

    actor, critic = Actor(), Critic()
    target = copy.deepcopy(critic)
    target.requires_grad_(False)
    actor_opt = torch.optim.Adam(actor.parameters(), lr=lr)
    critic_opt = torch.optim.Adam(critic.parameters(), lr=lr)
    log_alpha = torch.zeros(1, requires_grad=True)
    alpha_opt = torch.optim.Adam([log_alpha], lr=lr)
    target_entropy = -float(act_dim)
    obs = torch.rand(batch, obs_dim) * 2 - 1
    next_obs = torch.rand(batch, obs_dim) * 2 - 1
    actions = torch.rand(batch, act_dim) * 2 - 1
    rewards = torch.rand(batch, 1) - 0.5
    dones = torch.zeros(batch, 1)

    def step():
        actions_pi, log_prob = actor.action_log_prob(obs)
        log_prob = log_prob.reshape(-1, 1)
        alpha = torch.exp(log_alpha.detach())
        alpha_loss = -(log_alpha * (log_prob + target_entropy).detach()).mean()
        alpha_opt.zero_grad()
        alpha_loss.backward()
        alpha_opt.step()
        with torch.no_grad():
            next_actions, next_log_prob = actor.action_log_prob(next_obs)
            next_q = torch.min(torch.cat(target(next_obs, next_actions), dim=1), dim=1, keepdim=True)[0]
            next_q = next_q - alpha * next_log_prob.reshape(-1, 1)
            y = rewards + (1 - dones) * gamma * next_q
        critic_loss = 0.5 * sum(nn.functional.mse_loss(q, y) for q in critic(obs, actions))
        critic_opt.zero_grad()
        critic_loss.backward()
        critic_opt.step()
        if frozen:
            critic.requires_grad_(False)
        q_pi = torch.min(torch.cat(critic(obs, actions_pi), dim=1), dim=1, keepdim=True)[0]
        actor_loss = (alpha * log_prob - q_pi).mean()
        actor_opt.zero_grad()
        actor_loss.backward()
        actor_opt.step()
        if frozen:
            critic.requires_grad_(True)
        with torch.no_grad():
            for p, tp in zip(critic.parameters(), target.parameters()):
                tp.mul_(1 - tau)
                tp.add_(p, alpha=tau)

    for _ in range(5):
        step()
    clock = time.perf_counter if wall else time.process_time
    best = 0.0
    for _ in range(repeats):
        n, t0 = 0, clock()
        while clock() - t0 < seconds:
            step()
            n += 1
        best = max(best, n / (clock() - t0))
    return best, torch.__version__


def pidail_rates(binary, seconds, repeats, wall):
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
    res = subprocess.run([binary, "--benchmark_filter=BM_SacUpdate", "--benchmark_format=json",
                          f"--benchmark_min_time={seconds}", f"--benchmark_repetitions={repeats}"],
                         capture_output=True, text=True, env=env, check=True)
    best = {}
    for b in json.loads(res.stdout)["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        obs_dim, act_dim = (int(v) for v in b["run_name"].split("/")[1:3])
        assert b["time_unit"] == "ms"
        rate = 1e3 / (b["real_time"] if wall else b["cpu_time"])
        best[(obs_dim, act_dim)] = max(best.get((obs_dim, act_dim), 0.0), rate)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bench_sac", help="path to the bench_sac binary")
    ap.add_argument("--seconds", type=float, default=2.0)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--rounds", type=int, default=1)
    ap.add_argument("--wall", action="store_true", help="time by the clock, not the process's CPU time")
    args = ap.parse_args()
    best = {}
    version = ""

    def keep(key, rate):
        best[key] = max(best.get(key, 0.0), rate)

    for r in range(args.rounds):
        for size, rate in pidail_rates(args.bench_sac, args.seconds, args.repeats, args.wall).items():
            keep(("pidail",) + size, rate)
        for obs_dim, act_dim in SIZES:
            for frozen in (False, True):
                rate, version = torch_rates(obs_dim, act_dim, args.seconds, args.repeats, frozen, args.wall)
                keep(("frozen" if frozen else "sb3", obs_dim, act_dim), rate)
        if args.rounds > 1:
            print(f"round {r + 1}: " + ", ".join(f"{k[0]} {k[1]}/{k[2]} {1e3 / v:.2f} ms" for k, v in best.items()),
                  flush=True)
    print(f"one SAC gradient step, batch 256, 2 x 256 ReLU actor and twin critics; one thread each; torch {version}; "
          f"{'wall-clock' if args.wall else 'CPU'} time, best of {args.repeats} x {args.rounds}")
    for obs_dim, act_dim in SIZES:
        a, sb3, frozen = (best[(k, obs_dim, act_dim)] for k in ("pidail", "sb3", "frozen"))
        print(f"obs {obs_dim}, actions {act_dim}\n"
              f"  pidail                  {a:8.1f} steps/s ({1e3 / a:6.2f} ms)\n"
              f"  torch, as SB3           {sb3:8.1f} steps/s ({1e3 / sb3:6.2f} ms)   pidail / torch {a / sb3:.2f}\n"
              f"  torch, critics frozen   {frozen:8.1f} steps/s ({1e3 / frozen:6.2f} ms)   "
              f"pidail / torch {a / frozen:.2f}")


if __name__ == "__main__":
    sys.exit(main())
