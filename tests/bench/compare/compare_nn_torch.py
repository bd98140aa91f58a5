"""pidail's network training and inference against PyTorch, one thread each, in one run.

The cases of the learners issue, with the same architecture, batch, loss and
optimiser (Adam, lr 1e-3) on both sides:
  train_ce:  8 -> 64 -> 64 -> 4 tanh, softmax cross-entropy, batch 256;
  train_mse: 27 -> 256 -> 256 -> 8 ReLU, MSE, batch 256;
  act_one:   8 -> 64 -> 64 -> 4 tanh, one observation forward (an action).
pidail runs build/release/tests/bench/bench_nn (Google Benchmark, JSON out);
PyTorch (Debian's python3-torch) runs here with torch.set_num_threads(1) and
OMP_NUM_THREADS=OPENBLAS_NUM_THREADS=1 set before import (Debian's torch
uses OpenBLAS, which set_num_threads does not limit). Both sides are timed
for about --seconds each, best of --repeats.

usage: /usr/bin/python3 tests/bench/compare/compare_nn_torch.py build/release/tests/bench/bench_nn
"""
import argparse
import json
import os
import subprocess
import sys
import time

os.environ["OMP_NUM_THREADS"] = "1"
os.environ["OPENBLAS_NUM_THREADS"] = "1"


def torch_rates(seconds, repeats):
    import torch
    torch.set_num_threads(1)
    torch.manual_seed(0)

    def mlp(sizes, act):
        layers = []
        for i in range(len(sizes) - 1):
            layers.append(torch.nn.Linear(sizes[i], sizes[i + 1]))
            if i + 2 < len(sizes):
                layers.append(act())
        return torch.nn.Sequential(*layers)

    def rate(step):
        best = 0.0
        for _ in range(repeats):
            n, t0 = 0, time.perf_counter()
            while time.perf_counter() - t0 < seconds:
                for _ in range(10):
                    step()
                n += 10
            best = max(best, n / (time.perf_counter() - t0))
        return best

    out = {}
    net = mlp([8, 64, 64, 4], torch.nn.Tanh)
    opt = torch.optim.Adam(net.parameters(), lr=1e-3)
    x = torch.rand(256, 8) * 2 - 1
    y = torch.randint(0, 4, (256,))
    loss_fn = torch.nn.CrossEntropyLoss()

    def step_ce():
        opt.zero_grad(set_to_none=True)
        loss_fn(net(x), y).backward()
        opt.step()
    out["train_ce"] = rate(step_ce)

    net2 = mlp([27, 256, 256, 8], torch.nn.ReLU)
    opt2 = torch.optim.Adam(net2.parameters(), lr=1e-3)
    x2 = torch.rand(256, 27) * 2 - 1
    y2 = torch.rand(256, 8) * 2 - 1
    mse = torch.nn.MSELoss()

    def step_mse():
        opt2.zero_grad(set_to_none=True)
        mse(net2(x2), y2).backward()
        opt2.step()
    out["train_mse"] = rate(step_mse)

    obs = torch.rand(1, 8)

    def act():
        with torch.no_grad():
            net(obs)
    out["act_one"] = rate(act)
    return out, torch.__version__


def pidail_rates(binary, seconds, repeats):
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
    res = subprocess.run([binary, "--benchmark_format=json", f"--benchmark_min_time={seconds}",
                          f"--benchmark_repetitions={repeats}"], capture_output=True, text=True, env=env, check=True)
    data = json.loads(res.stdout)
    best = {}
    names = {"BM_TrainCrossEntropy": "train_ce", "BM_TrainMse": "train_mse", "BM_ActOne": "act_one"}
    for b in data["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        key = names.get(b["run_name"])
        if key:
            best[key] = max(best.get(key, 0.0), b["items_per_second"])
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bench_nn", help="path to the bench_nn binary")
    ap.add_argument("--seconds", type=float, default=1.0)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    mine = pidail_rates(args.bench_nn, args.seconds, args.repeats)
    theirs, version = torch_rates(args.seconds, args.repeats)
    print(f"one thread each; torch {version}; best of {args.repeats}")
    labels = {"train_ce": "8-64-64-4 tanh, cross-entropy, batch 256 (Adam steps/s)",
              "train_mse": "27-256-256-8 ReLU, MSE, batch 256 (Adam steps/s)",
              "act_one": "8-64-64-4 tanh, batch-1 forward (actions/s)"}
    for key, label in labels.items():
        a, b = mine[key], theirs[key]
        print(f"{label}\n  pidail {a:12.0f}  ({1e6 / a:8.2f} us)\n  torch  {b:12.0f}  ({1e6 / b:8.2f} us)\n"
              f"  pidail / torch {a / b:.1f}")


if __name__ == "__main__":
    sys.exit(main())
