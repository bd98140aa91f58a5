"""Round trip of a dataset between pidail and numpy, both directions.

1. pidail (examples/c/dataset_roundtrip.c) writes an .npz; numpy loads it and
   every key, dtype, shape and value is compared with the contents computed
   here from the same definition, independently of pidail.
2. numpy re-saves that file in the ways numpy users do (float64 observations
   and int64 actions by default, np.savez_compressed, Fortran order, big-endian,
   no demonstrator column) and writes one from scratch; pidail must load each
   back to exactly the same contents.

CMake registers this test only when Python is found (elsewhere it is reported
as skipped); with Python present, a missing numpy is a failure, because
scripts/install-deps.sh installs it.
"""
import argparse
import os
import subprocess
import sys

try:
    import numpy as np
except ImportError:
    sys.exit("numpy is not installed for this Python: run scripts/install-deps.sh")

EPISODES, OBS_DIM, ACTION_DIM, ACTION_COUNT = 5, 3, 2, 3


def expected(continuous):
    """The arrays pidail must hold, from the definition in dataset_roundtrip.c."""
    cols = {k: [] for k in ("obs", "next_obs", "actions", "rewards", "terminated", "truncated",
                            "episode", "step", "demonstrator", "deviated")}
    for e in range(EPISODES):
        steps = 3 + e
        for t in range(steps):
            cols["obs"].append([e + 0.25 * t + 0.125 * j for j in range(OBS_DIM)])
            cols["next_obs"].append([e + 0.25 * (t + 1) + 0.125 * j for j in range(OBS_DIM)])
            if continuous:
                cols["actions"].append([0.5 * t - e, 0.25 * t])
            else:
                cols["actions"].append((e + t) % ACTION_COUNT)
            cols["rewards"].append(1 - 0.5 * t)
            last = t == steps - 1
            cols["terminated"].append(last and e % 2 == 0)
            cols["truncated"].append(last and e % 2 == 1)
            cols["episode"].append(e)
            cols["step"].append(t)
            cols["demonstrator"].append(e % 2)
            cols["deviated"].append((7 * e + t) % 4 == 0)
    types = {"obs": np.float32, "next_obs": np.float32, "rewards": np.float32,
             "actions": np.float32 if continuous else np.int32, "terminated": np.bool_,
             "truncated": np.bool_, "episode": np.int64, "step": np.int64,
             "demonstrator": np.int32, "deviated": np.bool_}
    out = {k: np.array(v, dtype=types[k]) for k, v in cols.items()}
    out["format_version"] = np.array(1, dtype=np.int32)
    out["action_count"] = np.array(0 if continuous else ACTION_COUNT, dtype=np.int32)
    return out


def check_numpy_reads_ours(path, continuous):
    want = expected(continuous)
    with np.load(path) as z:
        assert sorted(z.files) == sorted(want), f"keys {sorted(z.files)} != {sorted(want)}"
        for key, value in want.items():
            got = z[key]
            assert got.dtype == value.dtype, f"{key}: dtype {got.dtype}, expected {value.dtype}"
            assert got.shape == value.shape, f"{key}: shape {got.shape}, expected {value.shape}"
            assert np.array_equal(got, value), f"{key}: values differ"


def numpy_variants(src, continuous, workdir, kind):
    """Files numpy users would write with the same contents; returns their paths."""
    with np.load(src) as z:
        arrays = {k: z[k] for k in z.files}
    variants = {}
    # numpy's defaults: Python floats become float64 and ints int64.
    wide = dict(arrays)
    wide["obs"] = arrays["obs"].astype(np.float64)
    wide["next_obs"] = arrays["next_obs"].astype(np.float64)
    wide["rewards"] = arrays["rewards"].astype(np.float64)
    wide["actions"] = arrays["actions"].astype(np.float64 if continuous else np.int64)
    wide["demonstrator"] = arrays["demonstrator"].astype(np.int64)
    wide["format_version"] = np.array(1)
    wide["action_count"] = np.array(int(arrays["action_count"]))
    variants["numpy-defaults"] = (np.savez, wide)
    variants["compressed"] = (np.savez_compressed, arrays)
    variants["fortran"] = (np.savez, {**arrays, "obs": np.asfortranarray(arrays["obs"]),
                                      "next_obs": np.asfortranarray(arrays["next_obs"])})
    variants["big-endian"] = (np.savez, {k: v.astype(v.dtype.newbyteorder(">")) if v.dtype.itemsize > 1 else v
                                         for k, v in arrays.items()})
    # Written from the definition alone, never having seen a pidail file.
    variants["from-scratch"] = (np.savez, expected(continuous))
    paths = []
    for name, (save, data) in variants.items():
        path = os.path.join(workdir, f"numpy-{kind}-{name}.npz")
        save(path, **data)
        paths.append(path)
    return paths


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--example", required=True, help="path of the dataset_roundtrip program")
    parser.add_argument("--workdir", required=True)
    args = parser.parse_args()
    os.makedirs(args.workdir, exist_ok=True)
    checked = 0
    for kind in ("discrete", "continuous"):
        continuous = kind == "continuous"
        ours = os.path.join(args.workdir, f"pidail-{kind}.npz")
        subprocess.run([args.example, "write", kind, ours], check=True)
        check_numpy_reads_ours(ours, continuous)
        print(f"numpy read pidail's {kind} file: every key, dtype, shape and value as expected")
        for path in numpy_variants(ours, continuous, args.workdir, kind):
            subprocess.run([args.example, "check", kind, path], check=True)
            checked += 1
    print(f"pidail loaded {checked} numpy-written files back to identical contents")


if __name__ == "__main__":
    main()
