"""pidail: prune inconsistent demonstrations before imitation learning.

Python bindings of libpidail's C API on cffi (ABI mode, over a cdef generated
from the headers) and numpy. The shared library is found through
``PIDAIL_LIBRARY`` (its path), ``PIDAIL_LIB_DIR`` (its directory) or the
system's loader search; see :mod:`pidail._lib`.

The pipeline::

    import pidail
    env = pidail.make("CartPole-v1")
    demos = pidail.collect(env, pidail.expert("CartPole-v1"), 20,
                           noise=pidail.Noise("indecisive", epsilon=0.8))
    kept, report = pidail.prune_with_kmeans(demos, kmeans=dict(k=50, standardize=True),
                                            method="group_dispersion", remove_above_percentile=80)
    policy = pidail.bc(kept)
    print(pidail.evaluate(policy, env, 50, seed=1000).mean_return)
"""
from . import _cdef, _enums
from ._cdata import string as _string
from ._lib import ABI_VERSION
from ._lib import lib as _clib
from .cluster import Clustering, agglomerative, kmeans
from .dataset import Dataset
from .demo import Noise, collect
from .env import SEED_NONE, Env, VecEnv, make
from .errors import (
    CancelledError,
    DefError,
    Error,
    FormatError,
    InputOutputError,
    InternalError,
    InvalidArgumentError,
    MissingFileError,
    NoMemoryError,
    NotFoundError,
    NumericError,
    ShapeError,
    StateError,
    UnsupportedError,
)
from .experiment import check_experiment, run_experiment  # the experimental tier: see pidail.experiment
from .learn import EvalResult, bc, dqfd, evaluate, sac, sqil, sqil_sac, tabular
from .on_policy import GAIL_PRESETS, gail, ppo
from .policy import Policy, expert
from .progress import Progress
from .pruning import PruneGroup, PruneQuality, PruneReport, prune, prune_with_agglomerative, prune_with_kmeans
from .spaces import Box, Discrete

# Every C enum as an IntEnum (Metric, Linkage, Status, ...; see _enums): an enum added to the
# headers is exported here once the cdef is regenerated.
globals().update(_enums.BY_PYTHON_NAME)

#: The version of this package (the C API version it was written for).
__version__ = _cdef.PIDAIL_VERSION_STRING


def version():
    """The loaded library's version string, e.g. "0.2.0"."""
    return _string(_clib.pidail_version_string())


def version_number():
    """The loaded library's MAJOR * 10000 + MINOR * 100 + PATCH."""
    return int(_clib.pidail_version_number())


def abi_version():
    """The loaded library's ABI generation (equal to ABI_VERSION, or the import would have failed)."""
    return int(_clib.pidail_abi_version())


def library_path():
    """The path or name the library was loaded from."""
    from ._lib import path

    return path


def status_string(status):
    """The library's short description of a status code, e.g. "invalid argument"."""
    return _string(_clib.pidail_status_string(int(status)))


__all__ = [
    "ABI_VERSION",
    "Box",
    "CancelledError",
    "Clustering",
    "Dataset",
    "DefError",
    "Discrete",
    "Env",
    "Error",
    "EvalResult",
    "FormatError",
    "GAIL_PRESETS",
    "InputOutputError",
    "InternalError",
    "InvalidArgumentError",
    "MissingFileError",
    "NoMemoryError",
    "Noise",
    "NotFoundError",
    "NumericError",
    "Policy",
    "Progress",
    "PruneGroup",
    "PruneQuality",
    "PruneReport",
    "SEED_NONE",
    "ShapeError",
    "StateError",
    "UnsupportedError",
    "VecEnv",
    "__version__",
    "abi_version",
    "agglomerative",
    "bc",
    "check_experiment",
    "collect",
    "dqfd",
    "evaluate",
    "expert",
    "gail",
    "kmeans",
    "library_path",
    "make",
    "ppo",
    "prune",
    "prune_with_agglomerative",
    "prune_with_kmeans",
    "run_experiment",
    "sac",
    "sqil",
    "sqil_sac",
    "status_string",
    "tabular",
    "version",
    "version_number",
]
__all__ += sorted(_enums.BY_PYTHON_NAME)
