#!/usr/bin/env python3
"""quickstart: the whole method from Python, in one page (examples/c/quickstart.c, step for step).

    quickstart.py [SEED]

Collects CartPole demonstrations from an indecisive demonstrator (the
built-in expert, acting at random 80% of the time in half of its state
space's regions), prunes them (k-means groups, group dispersion), trains
behavior cloning on all of them and on what pruning kept, from the same
seed, and prints both policies' scores over 50 episodes.

The package is found through PYTHONPATH, or else in this repository's
bindings/python; the library through PIDAIL_LIBRARY, PIDAIL_LIB_DIR or the
system's loader path (docs/quickstart-python.md).
"""
import pathlib
import sys

try:
    import pidail
except ImportError as exc:
    if exc.name != "pidail":
        raise  # the package is there but could not load its library: say so
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "bindings" / "python"))
    import pidail


def train_and_score(demos, env, seed):
    policy = pidail.bc(demos, seed=seed)
    return pidail.evaluate(policy, env, 50, seed=1000)


def main(argv):
    seed = int(argv[1]) if len(argv) > 1 else 0

    # 1. Demonstrations from an indecisive demonstrator.
    env = pidail.make("CartPole-v1")
    expert = pidail.expert("CartPole-v1")
    noise = pidail.Noise("indecisive", epsilon=0.8, seed=seed)
    demos = pidail.collect(env, expert, 20, seed=seed * 1000, noise=noise, demonstrator_id=0)

    # 2. Group similar states and prune the most dispersed groups.
    kept, report = pidail.prune_with_kmeans(
        demos,
        kmeans=dict(k=50, seed=seed, standardize=True),
        method="group_dispersion",
        remove_above_percentile=80.0,
    )
    q = report.quality(demos)

    # 3. Behavior cloning on both, from the same seed; 4. score both.
    everything = train_and_score(demos, env, seed)
    pruned = train_and_score(kept, env, seed)

    print(f"CartPole-v1, indecisive demonstrator, seed {seed}")
    print(f"  {'data':<10} {'transitions':>12} {'BC return (50 episodes)':>22}")
    print(f"  {'all':<10} {len(demos):>12} {everything.mean_return:>14.1f} +- {everything.stderr_return:>5.1f}")
    print(f"  {'pruned':<10} {report.kept:>12} {pruned.mean_return:>14.1f} +- {pruned.stderr_return:>5.1f}")
    print(
        f"pruning removed {len(demos) - report.kept} transitions: "
        f"precision {q.precision:.2f}, recall {q.recall:.2f} against the deviated steps"
    )
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except pidail.Error as exc:
        print(f"quickstart: {exc}", file=sys.stderr)
        sys.exit(1)
