#!/usr/bin/python3
"""Plots of a `pidail experiment` results folder in the paper's style: for every clusterer /
pruner setting, the learning curve without pruning (blue) and with it (orange), the mean over
seeds with a band of one standard error. Writes DIR/plots/<setting>.png and DIR/plots/all.png.

usage: plot_experiment.py DIR
"""
import csv
import json
import os
import re
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

BLUE, ORANGE = "tab:blue", "tab:orange"


def read_curves(path):
    """setting -> seed -> [(step, return)]"""
    curves = defaultdict(lambda: defaultdict(list))
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            curves[row["setting"]][row["seed"]].append((int(row["step"]), float(row["mean_return"])))
    return curves


def band(runs, seeds):
    """Mean and standard error over the given seeds, on the steps they all have."""
    seeds = [s for s in seeds if s in runs]
    if not seeds:
        return None
    steps = sorted(set.intersection(*(set(t for t, _ in runs[s]) for s in seeds)))
    if not steps:
        return None
    values = np.array([[dict(runs[s])[t] for t in steps] for s in seeds])
    mean = values.mean(axis=0)
    se = values.std(axis=0, ddof=1) / np.sqrt(len(seeds)) if len(seeds) > 1 else np.zeros_like(mean)
    return np.array(steps), mean, se, len(seeds)


def draw(ax, curves, setting, xlabel):
    pruned = curves[setting]
    seeds = sorted(pruned)
    for runs, colour, label in ((curves["unpruned"], BLUE, "unpruned"), (pruned, ORANGE, "pruned")):
        b = band(runs, seeds)
        if b is None:
            continue
        steps, mean, se, n = b
        ax.plot(steps, mean, color=colour, label=f"{label} ({n} seeds)")
        ax.fill_between(steps, mean - se, mean + se, color=colour, alpha=0.25)
    ax.set_title(setting, fontsize=9)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("mean return")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    folder = argv[1]
    curves = read_curves(os.path.join(folder, "curves.csv"))
    settings = [s for s in curves if s != "unpruned"]
    if not settings:
        print("no pruned runs to plot", file=sys.stderr)
        return 1
    xlabel = "epoch"
    try:
        with open(os.path.join(folder, "config.json")) as f:
            if json.load(f)["learner"]["kind"] != "bc":
                xlabel = "environment steps"
    except (OSError, KeyError, ValueError):
        xlabel = "epoch or environment step"
    out = os.path.join(folder, "plots")
    os.makedirs(out, exist_ok=True)
    for setting in settings:
        fig, ax = plt.subplots(figsize=(5, 3.6))
        draw(ax, curves, setting, xlabel)
        fig.tight_layout()
        fig.savefig(os.path.join(out, re.sub(r"[^A-Za-z0-9.=-]+", "_", setting).strip("_") + ".png"), dpi=100)
        plt.close(fig)
    cols = min(4, len(settings))
    rows = (len(settings) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
    for ax, setting in zip(axes.flat, settings):
        draw(ax, curves, setting, xlabel)
    for ax in list(axes.flat)[len(settings):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "all.png"), dpi=90)
    print(f"wrote {len(settings) + 1} plots to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
