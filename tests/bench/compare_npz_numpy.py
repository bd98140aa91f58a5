"""pidail's .npz save and load against numpy's, in the same run.

The anchor is what a Python user does today: np.savez of the dataset's columns
and np.load of every array. pidail's numbers come from the Google Benchmark
program bench_dataset (BM_NpzSave / BM_NpzLoad, 1,000,000 transitions of
8 floats, discrete actions, ground-truth flags). pidail's save is atomic
(temporary file, fsync, rename), so numpy's save is timed both plain and
followed by os.fsync, the fair comparison.

usage: /usr/bin/python3 tests/bench/compare_npz_numpy.py build/release/tests/bench/bench_dataset
"""
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

N, OBS_DIM, EPISODE = 1_000_000, 8, 500
REPEATS = 5


def columns():
    """The same columns bench_dataset builds, with the same dtypes."""
    step = np.arange(N, dtype=np.int64) % EPISODE
    base = (np.arange((EPISODE + 1) * OBS_DIM) % 97).astype(np.float32) * np.float32(0.01)
    rows = base.reshape(EPISODE + 1, OBS_DIM)
    last = step == EPISODE - 1
    return {
        "format_version": np.array(1, dtype=np.int32),
        "action_count": np.array(4, dtype=np.int32),
        "obs": rows[step], "next_obs": rows[step + 1],
        "actions": (step % 4).astype(np.int32), "rewards": np.ones(N, dtype=np.float32),
        "terminated": np.zeros(N, dtype=bool), "truncated": last,
        "episode": np.arange(N, dtype=np.int64) // EPISODE, "step": step,
        "demonstrator": np.zeros(N, dtype=np.int32), "deviated": step % 7 == 0,
    }


def best_of(fn):
    times = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times) * 1e3


def numpy_times(arrays, path):
    def save():
        np.savez(path, **arrays)

    def save_fsync():
        np.savez(path, **arrays)
        fd = os.open(path, os.O_RDONLY)
        os.fsync(fd)
        os.close(fd)

    def load():
        with np.load(path) as z:
            for key in z.files:
                z[key]

    return best_of(save), best_of(save_fsync), best_of(load)


def pidail_times(bench):
    out = subprocess.run([bench, "--benchmark_filter=BM_Npz(Save|Load)/1000000/",
                          f"--benchmark_repetitions={REPEATS}", "--benchmark_format=json"],
                         check=True, capture_output=True, text=True).stdout
    runs = json.loads(out)["benchmarks"]

    def fastest(name):
        ms = [r["real_time"] for r in runs if r["run_name"] == name and r.get("run_type") == "iteration"]
        return min(ms)

    return fastest("BM_NpzSave/1000000/real_time"), fastest("BM_NpzLoad/1000000/real_time")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    arrays = columns()
    with tempfile.TemporaryDirectory() as tmp:
        np_save, np_save_fsync, np_load = numpy_times(arrays, os.path.join(tmp, "numpy.npz"))
    pd_save, pd_load = pidail_times(sys.argv[1])
    print(f"{N} transitions x {OBS_DIM} floats, best of {REPEATS} (ms)")
    print(f"{'case':<28}{'numpy':>10}{'pidail':>10}{'numpy/pidail':>14}")
    print(f"{'save (numpy + fsync)':<28}{np_save_fsync:>10.1f}{pd_save:>10.1f}{np_save_fsync / pd_save:>14.2f}")
    print(f"{'save (numpy, no fsync)':<28}{np_save:>10.1f}{pd_save:>10.1f}{np_save / pd_save:>14.2f}")
    print(f"{'load every column':<28}{np_load:>10.1f}{pd_load:>10.1f}{np_load / pd_load:>14.2f}")


if __name__ == "__main__":
    main()
