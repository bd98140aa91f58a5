#!/usr/bin/python3
"""A noise sweep from several `pidail experiment` results folders that differ only in the
demonstrator's noise probability p: the final return without pruning (blue) and with each pruner,
mean ± one standard error over seeds, and each pruner's precision and recall, against p.

usage: plot_sweep.py OUT.png P=DIR [P=DIR ...]
"""
import json
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    out = argv[1]
    points = []
    for arg in argv[2:]:
        p, folder = arg.split("=", 1)
        with open(os.path.join(folder, "results.json")) as f:
            points.append((float(p), json.load(f)))
    points.sort(key=lambda t: t[0])
    unpruned = []  # (p, mean, se)
    pruned = defaultdict(list)  # name -> [(p, mean, se, precision, recall)]
    for p, results in points:
        for s in results.get("summary", []):
            name = f'{s["clusterer"]} / {s["pruner"]}'
            pruned[name].append((p, s["pruned_final"]["mean"], s["pruned_final"]["se"], s["precision"], s["recall"]))
        first = results["summary"][0]
        unpruned.append((p, first["unpruned_final"]["mean"], first["unpruned_final"]["se"]))
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4))
    ax.errorbar([u[0] for u in unpruned], [u[1] for u in unpruned], yerr=[u[2] for u in unpruned],
                color="tab:blue", marker="o", capsize=3, label="unpruned")
    colours = ["tab:orange", "tab:red", "tab:brown", "tab:purple"]
    for (name, rows), colour in zip(sorted(pruned.items()), colours):
        ax.errorbar([r[0] for r in rows], [r[1] for r in rows], yerr=[r[2] for r in rows], color=colour,
                    marker="s", capsize=3, label=name)
        bx.plot([r[0] for r in rows], [r[3] for r in rows], color=colour, marker="s", label=f"{name}: precision")
        bx.plot([r[0] for r in rows], [r[4] for r in rows], color=colour, marker="^", linestyle="--",
                label=f"{name}: recall")
    ax.set_xlabel("noise probability p in the indecisive regions")
    ax.set_ylabel("final return (mean ± s.e. over seeds)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    bx.set_xlabel("noise probability p in the indecisive regions")
    bx.set_ylabel("of the removed transitions")
    bx.set_ylim(0, 1)
    bx.grid(alpha=0.3)
    bx.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
