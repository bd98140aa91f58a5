"""A SAC policy file crosses to numpy: the train_sac example trains and saves a
short Pendulum-v1 run; numpy recomputes its actions from the arrays in the
.npz as docs/formats.md describes them (ReLU layers, linear head, then
action_squash 1: low + (tanh(out) + 1) / 2 (high - low)), and they must equal
what pidail's own pidail_policy_act returns (through ctypes) within float
rounding.

usage: sac_policy_numpy.py --example PATH/train_sac --lib PATH/libpidail.so --workdir DIR
"""
import argparse
import ctypes as C
import os
import subprocess
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--example", required=True)
    ap.add_argument("--lib", required=True)
    ap.add_argument("--workdir", required=True)
    args = ap.parse_args()
    os.makedirs(args.workdir, exist_ok=True)
    path = os.path.join(args.workdir, "pendulum-sac.npz")
    subprocess.run([args.example, "Pendulum-v1", "400", "1e-3", "16", "0", path], check=True,
                   stdout=subprocess.DEVNULL, env=dict(os.environ, OPENBLAS_NUM_THREADS="1"))

    z = np.load(path)
    assert int(z["policy_format_version"]) == 2 and int(z["kind"]) == 0
    assert int(z["action_kind"]) == 1 and int(z["activation"]) == 1 and int(z["action_squash"]) == 1
    assert "log_std" not in z.files and "obs_mean" not in z.files
    low, high = z["action_low"].astype(np.float64), z["action_high"].astype(np.float64)
    assert low.tolist() == [-2.0] and high.tolist() == [2.0]
    sizes = z["sizes"].tolist()
    params = z["params"].astype(np.float64)
    layers, at = [], 0
    for i in range(len(sizes) - 1):
        n_out, n_in = sizes[i + 1], sizes[i]
        w = params[at:at + n_out * n_in].reshape(n_in, n_out).T  # stored column-major (out x in)
        at += n_out * n_in
        b = params[at:at + n_out]
        at += n_out
        layers.append((w, b))
    assert at == params.size, "params holds more than the layers"

    rng = np.random.default_rng(4)
    obs = rng.uniform(-8, 8, size=(50, sizes[0])).astype(np.float32)
    x = obs.astype(np.float64)
    for i, (w, b) in enumerate(layers):
        x = x @ w.T + b
        if i + 1 < len(layers):
            x = np.maximum(x, 0.0)
    expected = np.clip(low + (np.tanh(x) + 1.0) / 2.0 * (high - low), low, high)

    lib = C.CDLL(args.lib)
    lib.pidail_policy_load.argtypes = [C.c_char_p, C.POINTER(C.c_void_p)]
    lib.pidail_policy_act.argtypes = [C.c_void_p, C.c_void_p, C.c_size_t, C.c_void_p, C.c_size_t]
    lib.pidail_policy_free.argtypes = [C.c_void_p]
    p = C.c_void_p()
    assert lib.pidail_policy_load(path.encode(), C.byref(p)) == 0
    got = np.zeros((len(obs), sizes[-1]), dtype=np.float32)
    for i in range(len(obs)):
        row = np.ascontiguousarray(obs[i])
        out = np.zeros(sizes[-1], dtype=np.float32)
        assert lib.pidail_policy_act(p, row.ctypes.data, row.size, out.ctypes.data, out.size) == 0
        got[i] = out
    lib.pidail_policy_free(p)
    worst = float(np.max(np.abs(got - expected)))
    print(f"numpy recomputed {len(obs)} actions of a {sizes} ReLU tanh-squashed policy: largest difference "
          f"{worst:.2e}; actions span {got.min():.2f} .. {got.max():.2f}")
    if worst > 1e-4:
        print("FAILED: pidail's actions differ from numpy's", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
