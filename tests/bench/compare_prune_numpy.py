"""pidail's pruners against the same pruning written in numpy, in one run.

The anchor is what a Python user writes today for PIDAIL's pruning: numpy
over the dataset's columns, vectorised where numpy allows it (group sums with
np.bincount) and a loop over groups where it does not (per-group percentiles,
covariances and log-determinants) — the research code's structure with
pidail's documented semantics (docs/pruning.md), so both must keep the same
transitions. pidail runs through this checkout's Python package
(bindings/python: cffi over the cdef generated from the headers) on the built
libpidail.so given on the command line, 2 threads; what the package adds to
the C call (filling the def, checking the labels, wrapping the report) is
about 0.1 ms a call, 3 % of the fastest case here (discrete group dispersion).

Data (the case of tests/bench/prune_bench.cpp): 1,000 episodes of 1,000
steps, observations 27-d and actions 8-d (or 4 discrete) uniform in [-1, 1),
rewards in [0, 1), labels uniform over 1,000 groups; min_group_size 10.

Per case: the best of --repeats runs of each, their ratio numpy/pidail, and
the share of transitions on whose keep flag the two agree (must be 1.0).

usage: /usr/bin/python3 tests/bench/compare_prune_numpy.py build/release/src/libpidail.so [--repeats N]
"""
import argparse
import os
import pathlib
import sys
import time

os.environ.setdefault("OMP_NUM_THREADS", "2")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "2")
import numpy as np  # noqa: E402

EPISODES, STEPS, OBS, ACT, ACTIONS, GROUPS = 1000, 1000, 27, 8, 4, 1000
MIN_GROUP, THREADS, HORIZON = 10, 2, 10
PACKAGE = pathlib.Path(__file__).resolve().parents[2] / "bindings" / "python"


def load(path):
    """The pidail package of this checkout, on the library at `path` (whatever PIDAIL_LIBRARY says)."""
    os.environ["PIDAIL_LIBRARY"] = os.path.abspath(path)
    sys.path.insert(0, str(PACKAGE))
    import pidail

    return pidail


def make_data(discrete):
    rng = np.random.default_rng(7 if discrete else 8)
    obs = rng.uniform(-1, 1, size=(EPISODES, STEPS + 1, OBS)).astype(np.float32)
    if discrete:
        act = rng.integers(0, ACTIONS, size=(EPISODES, STEPS), dtype=np.int32)
    else:
        act = rng.uniform(-1, 1, size=(EPISODES, STEPS, ACT)).astype(np.float32)
    rew = rng.uniform(0, 1, size=(EPISODES, STEPS)).astype(np.float32)
    labels = rng.integers(0, GROUPS, size=EPISODES * STEPS, dtype=np.int32)
    return obs, act, rew, labels


def pidail_dataset(pidail, discrete, obs, act, rew):
    ds = pidail.Dataset(OBS, discrete=discrete, actions=ACTIONS if discrete else ACT)
    for e in range(EPISODES):
        ds.add_episode(obs[e], act[e], rew[e], True)
    return ds


def pidail_prune(pidail, ds, labels, options):
    """pidail_prune over the library's defaults and `options`: the keep flags as uint8 (a copy)."""
    report = pidail.prune(ds, labels, horizon=HORIZON, min_group_size=MIN_GROUP, threads=THREADS, **options)
    return report.keep.astype(np.uint8)


# --- the numpy anchor -------------------------------------------------------

def scored_groups(labels):
    sizes = np.bincount(labels, minlength=GROUPS)
    return sizes, sizes >= MIN_GROUP


def remove_groups(labels, scores, scored, percentile):
    threshold = np.percentile(scores[scored], percentile)
    removed = scored & (scores > threshold)
    return (~removed[labels]).astype(np.uint8)


def numpy_group_variance(labels, act, discrete, percentile=80.0):
    sizes, scored = scored_groups(labels)
    if discrete:
        counts = np.bincount(labels * ACTIONS + act, minlength=GROUPS * ACTIONS).reshape(GROUPS, ACTIONS)
        p = counts / np.maximum(sizes, 1)[:, None]
        scores = 1.0 - np.sum(p * p, axis=1)
    else:
        a = act.astype(np.float64)
        n = np.maximum(sizes, 1)
        scores = np.zeros(GROUPS)
        for j in range(a.shape[1]):
            mean = np.bincount(labels, weights=a[:, j], minlength=GROUPS) / n
            scores += np.bincount(labels, weights=(a[:, j] - mean[labels]) ** 2, minlength=GROUPS) / n
        scores /= a.shape[1]
    return remove_groups(labels, scores, scored, percentile)


def numpy_outcome_entropy(labels, obs, percentile=80.0):
    # Outcome of step t: s_{min(t + H, T)} of the same episode.
    t = np.minimum(np.arange(STEPS) + HORIZON, STEPS)
    outcome = obs[:, t, :].reshape(-1, OBS).astype(np.float64)
    sizes, scored = scored_groups(labels)
    order = np.argsort(labels, kind="stable")
    bounds = np.concatenate([[0], np.cumsum(sizes)])
    scores = np.zeros(GROUPS)
    for g in np.flatnonzero(scored):
        x = outcome[order[bounds[g]:bounds[g + 1]]]
        s = np.cov(x, rowvar=False, bias=True)
        ridge = 1e-6 * np.trace(s) / OBS + 1e-12
        scores[g] = 0.5 * np.linalg.slogdet(2 * np.pi * np.e * (s + ridge * np.eye(OBS)))[1]
    return remove_groups(labels, scores, scored, percentile)


def numpy_frequency_continuous(labels, act, percentile=80.0):
    a = act.astype(np.float64)
    sizes, scored = scored_groups(labels)
    order = np.argsort(labels, kind="stable")
    bounds = np.concatenate([[0], np.cumsum(sizes)])
    keep = np.ones(labels.size, dtype=np.uint8)
    for g in np.flatnonzero(scored):
        members = order[bounds[g]:bounds[g + 1]]
        x = a[members]
        dist = np.sqrt(np.sum((x - x.mean(axis=0)) ** 2, axis=1))
        keep[members[dist > np.percentile(dist, percentile)]] = 0
    return keep


def best_of(repeats, fn):
    best, out = float("inf"), None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("lib", help="path to libpidail.so")
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    pidail = load(args.lib)
    print(f"numpy {np.__version__}, {EPISODES * STEPS:,} transitions in {GROUPS} groups, pidail threads={THREADS}, "
          f"best of {args.repeats}; pidail {pidail.version()} from {pidail.library_path()}")
    failures = 0
    for discrete in (False, True):
        obs, act, rew, labels = make_data(discrete)
        flat_obs = obs[:, :STEPS, :].reshape(-1, OBS)
        flat_act = act.reshape(-1) if discrete else act.reshape(-1, ACT)
        ds = pidail_dataset(pidail, discrete, obs, act, rew)
        kind = "discrete 4" if discrete else "continuous 8-d"
        # The numpy anchors' 80 is the removal percentile of the group pruners and the percent kept of
        # each group by action frequency: pidail's remove_above_percentile and keep_percent.
        cases = [(f"group dispersion, variance, {kind}",
                  lambda: numpy_group_variance(labels, flat_act, discrete),
                  dict(method="group_dispersion", measure="variance", remove_above_percentile=80.0)),
                 (f"outcome dispersion, entropy, {kind}",
                  lambda: numpy_outcome_entropy(labels, obs),
                  dict(method="outcome_dispersion", measure="entropy", remove_above_percentile=80.0))]
        if not discrete:
            cases.append((f"action frequency, {kind}", lambda: numpy_frequency_continuous(labels, flat_act),
                          dict(method="action_frequency", measure="variance", keep_percent=80.0)))
        del flat_obs
        for name, anchor, options in cases:
            t_np, keep_np = best_of(args.repeats, anchor)
            t_pd, keep_pd = best_of(args.repeats, lambda: pidail_prune(pidail, ds, labels, options))
            agree = float(np.mean(keep_np == keep_pd))
            failures += agree != 1.0
            print(f"{name}\n  numpy  {t_np * 1e3:9.1f} ms   kept {keep_np.mean():.4f}\n"
                  f"  pidail {t_pd * 1e3:9.1f} ms   kept {keep_pd.mean():.4f}   agreement {agree:.6f}\n"
                  f"  numpy / pidail {t_np / t_pd:.1f}")
        del ds
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
