#!/usr/bin/python3
"""Learning curves from the CSV files examples/c/learn_with_demonstrations writes
(columns algo, env, seed, step, mean_return): one panel per environment, one line per
algorithm, the mean over seeds with a band of one standard error (the paper's style).

usage: plot_learning_curves.py OUT.png CSV [CSV ...]
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLOURS = {"dqfd": "tab:orange", "sqil": "tab:green", "dqn": "tab:blue"}
NAMES = {"dqfd": "DQfD", "sqil": "SQIL", "dqn": "DQN"}


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    out, paths = argv[1], argv[2:]
    # (env, algo) -> seed -> {step: mean return}
    runs = defaultdict(lambda: defaultdict(dict))
    for path in paths:
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                runs[(row["env"], row["algo"])][row["seed"]][int(row["step"])] = float(row["mean_return"])
    envs = sorted({env for env, _ in runs})
    fig, axes = plt.subplots(1, len(envs), figsize=(5.5 * len(envs), 4), squeeze=False)
    for ax, env in zip(axes[0], envs):
        for (e, algo), seeds in sorted(runs.items()):
            if e != env:
                continue
            steps = sorted(set.intersection(*(set(s) for s in seeds.values())))
            values = np.array([[seeds[s][t] for t in steps] for s in seeds])
            mean = values.mean(axis=0)
            se = values.std(axis=0, ddof=1) / np.sqrt(len(values)) if len(values) > 1 else 0 * mean
            colour = COLOURS.get(algo)
            ax.plot(steps, mean, label=f"{NAMES.get(algo, algo)} ({len(values)} seeds)", color=colour)
            ax.fill_between(steps, mean - se, mean + se, alpha=0.25, color=colour)
        ax.set_title(env)
        ax.set_xlabel("environment steps")
        ax.set_ylabel("mean return (10 greedy episodes)")
        ax.grid(alpha=0.3)
        ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
