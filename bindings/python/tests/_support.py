"""Shared helpers of the binding tests: repository paths, the header parser, small fixtures."""
import functools
import importlib.util
import os
import pathlib

import numpy as np

import pidail

PACKAGE_ROOT = pathlib.Path(__file__).resolve().parents[1]  # bindings/python
REPO = PACKAGE_ROOT.parents[1]


@functools.lru_cache(maxsize=None)
def c_api():
    """tests/bindings/c_api.py of the repository (the header parser), or None outside a checkout."""
    path = REPO / "tests" / "bindings" / "c_api.py"
    if not path.exists():
        return None
    spec = importlib.util.spec_from_file_location("pidail_c_api", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def reference_file(name):
    """A reference recording: the repository's fixture copy, else shared/reference beside it."""
    candidates = [
        REPO / "tests" / "fixtures" / "env" / name,
        REPO.parent / "shared" / "reference" / name,
        pathlib.Path("/work/shared/reference") / name,
    ]
    if os.environ.get("PIDAIL_REFERENCE_DIR"):
        candidates.insert(0, pathlib.Path(os.environ["PIDAIL_REFERENCE_DIR"]) / name)
    for path in candidates:
        if path.exists():
            return path
    return None


@functools.lru_cache(maxsize=None)
def noisy_cartpole(episodes=10, epsilon=0.8, seed=0):
    """Indecisive-expert CartPole demonstrations (cached: several tests read them, none change them)."""
    with pidail.make("CartPole-v1") as env:
        noise = pidail.Noise("indecisive", epsilon=epsilon, seed=seed)
        return pidail.collect(env, pidail.expert("CartPole-v1"), episodes, seed=seed, noise=noise)


def blobs(n_per=40, seed=0):
    """Three well-separated 2-D groups of float32 points, and their true group."""
    rng = np.random.default_rng(seed)
    centres = np.array([[0.0, 0.0], [10.0, 0.0], [0.0, 10.0]])
    points = np.concatenate([c + rng.normal(scale=0.5, size=(n_per, 2)) for c in centres]).astype(np.float32)
    truth = np.repeat(np.arange(3), n_per)
    return points, truth


def same_partition(a, b):
    """Whether two labelings group the points identically (labels may be renamed)."""
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape:
        return False
    pairs = set(zip(a.tolist(), b.tolist()))
    return len(pairs) == len(set(a.tolist())) == len(set(b.tolist()))
