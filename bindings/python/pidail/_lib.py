"""Finding libpidail, checking its ABI, and declaring every exported function.

Lookup order (the first that is set decides; nothing else is tried then, so a
wrong setting fails loudly instead of silently loading another copy):

1. ``PIDAIL_LIBRARY``: the path of ``libpidail.so`` itself;
2. ``PIDAIL_LIB_DIR``: a directory holding ``libpidail.so.0.1`` or ``libpidail.so``;
3. the system's search: ``libpidail.so.0.1`` through the dynamic loader
   (``LD_LIBRARY_PATH``, the ld.so cache), then ``ctypes.util.find_library("pidail")``.

The library's ``pidail_abi_version()`` must equal :data:`ABI_VERSION`, the
interface this package was written for; anything else is an ImportError that
says which file was loaded and what it reported.
"""
import ctypes
import ctypes.util
import os
from ctypes import POINTER, c_bool, c_char_p, c_double, c_int32, c_int64, c_size_t, c_uint32, c_uint64, c_void_p

from . import _structs as S

#: pidail_abi_version() of the C API this package binds: (MAJOR << 16) | MINOR before 1.0.
ABI_VERSION = 0 * 65536 + 1
#: The SONAME of that ABI.
SONAME = "libpidail.so.0.1"

_handle_out = POINTER(c_void_p)
_status = c_int32

# name: (restype, argtypes). Handles are opaque c_void_p; data buffers are c_void_p
# addresses from numpy; structs are passed by pointer.
PROTOTYPES = {
    # version.h, errors.h
    "pidail_version_number": (c_uint32, []),
    "pidail_version_string": (c_char_p, []),
    "pidail_abi_version": (c_uint32, []),
    "pidail_last_error_message": (c_char_p, []),
    "pidail_clear_error": (None, []),
    "pidail_status_string": (c_char_p, [_status]),
    # dataset.h
    "pidail_dataset_create": (_status, [_handle_out, c_int32, c_int32, c_int32]),
    "pidail_dataset_add_episode": (
        _status,
        [c_void_p, c_int64, c_void_p, c_void_p, c_void_p, c_bool, c_int32, c_void_p],
    ),
    "pidail_dataset_view_get": (_status, [c_void_p, POINTER(S.DatasetView)]),
    "pidail_dataset_select": (_status, [c_void_p, c_void_p, c_size_t, _handle_out]),
    "pidail_dataset_append": (_status, [c_void_p, c_void_p]),
    "pidail_dataset_save": (_status, [c_void_p, c_char_p]),
    "pidail_dataset_load_def_init": (_status, [POINTER(S.DatasetLoadDef), c_size_t]),
    "pidail_dataset_load_ex": (_status, [c_char_p, POINTER(S.DatasetLoadDef), _handle_out]),
    "pidail_dataset_load": (_status, [c_char_p, _handle_out]),
    "pidail_dataset_free": (None, [c_void_p]),
    # cluster.h
    "pidail_kmeans_def_init": (_status, [POINTER(S.KMeansDef), c_size_t]),
    "pidail_agglomerative_def_init": (_status, [POINTER(S.AgglomerativeDef), c_size_t]),
    "pidail_kmeans_fit": (_status, [POINTER(S.MatrixView), POINTER(S.KMeansDef), _handle_out]),
    "pidail_agglomerative_fit": (_status, [POINTER(S.MatrixView), POINTER(S.AgglomerativeDef), _handle_out]),
    "pidail_clustering_size": (c_int64, [c_void_p]),
    "pidail_clustering_count": (c_int32, [c_void_p]),
    "pidail_clustering_dim": (c_int32, [c_void_p]),
    "pidail_clustering_labels": (c_void_p, [c_void_p]),
    "pidail_clustering_inertia": (c_double, [c_void_p]),
    "pidail_clustering_centers": (_status, [c_void_p, c_void_p, c_size_t]),
    "pidail_clustering_dendrogram": (_status, [c_void_p, c_void_p, c_size_t]),
    "pidail_clustering_cut": (_status, [c_void_p, c_double, c_int32, _handle_out]),
    "pidail_clustering_predict": (_status, [c_void_p, POINTER(S.MatrixView), c_void_p, c_size_t]),
    "pidail_clustering_free": (None, [c_void_p]),
    "pidail_dataset_observations": (_status, [c_void_p, POINTER(S.MatrixView)]),
    # prune.h
    "pidail_prune_def_init": (_status, [POINTER(S.PruneDef), c_size_t]),
    "pidail_prune": (_status, [c_void_p, c_void_p, c_size_t, POINTER(S.PruneDef), _handle_out]),
    "pidail_prune_report_keep": (c_void_p, [c_void_p]),
    "pidail_prune_report_size": (c_int64, [c_void_p]),
    "pidail_prune_report_kept": (c_int64, [c_void_p]),
    "pidail_prune_report_group_count": (c_int32, [c_void_p]),
    "pidail_prune_report_threshold": (c_double, [c_void_p]),
    "pidail_prune_report_group": (_status, [c_void_p, c_int32, POINTER(S.PruneGroup)]),
    "pidail_prune_report_quality": (_status, [c_void_p, c_void_p, POINTER(S.PruneQuality)]),
    "pidail_prune_report_free": (None, [c_void_p]),
    "pidail_prune_with_kmeans": (
        _status,
        [c_void_p, POINTER(S.KMeansDef), POINTER(S.PruneDef), _handle_out, _handle_out],
    ),
    "pidail_prune_with_agglomerative": (
        _status,
        [c_void_p, POINTER(S.AgglomerativeDef), POINTER(S.PruneDef), _handle_out, _handle_out],
    ),
    # env.h
    "pidail_env_make": (_status, [c_char_p, c_char_p, _handle_out]),
    "pidail_env_observation_space": (_status, [c_void_p, POINTER(S.Space)]),
    "pidail_env_action_space": (_status, [c_void_p, POINTER(S.Space)]),
    "pidail_env_reset": (_status, [c_void_p, c_uint64, c_void_p, c_size_t]),
    "pidail_env_step": (_status, [c_void_p, c_void_p, c_size_t, c_void_p, c_size_t, POINTER(S.StepResult)]),
    "pidail_env_step_discrete": (_status, [c_void_p, c_int32, c_void_p, c_size_t, POINTER(S.StepResult)]),
    "pidail_env_get_state": (_status, [c_void_p, c_void_p, c_size_t, POINTER(c_size_t)]),
    "pidail_env_set_state": (_status, [c_void_p, c_void_p, c_size_t]),
    "pidail_env_render": (_status, [c_void_p, c_void_p, c_size_t, c_int32, c_int32]),
    "pidail_env_free": (None, [c_void_p]),
    "pidail_env_create_custom": (_status, [POINTER(S.EnvCallbacks), _handle_out]),
    "pidail_vec_env_make": (_status, [c_char_p, c_char_p, c_int32, c_int32, _handle_out]),
    "pidail_vec_env_size": (c_int32, [c_void_p]),
    "pidail_vec_env_observation_space": (_status, [c_void_p, POINTER(S.Space)]),
    "pidail_vec_env_action_space": (_status, [c_void_p, POINTER(S.Space)]),
    "pidail_vec_env_reset": (_status, [c_void_p, c_uint64, c_void_p, c_size_t]),
    "pidail_vec_env_step": (
        _status,
        [c_void_p, c_void_p, c_size_t, c_void_p, c_size_t, c_void_p, c_void_p, c_void_p, c_size_t],
    ),
    "pidail_vec_env_free": (None, [c_void_p]),
    # learn.h
    "pidail_policy_observation_dim": (c_int32, [c_void_p]),
    "pidail_policy_action_space": (_status, [c_void_p, POINTER(S.Space)]),
    "pidail_policy_act": (_status, [c_void_p, c_void_p, c_size_t, c_void_p, c_size_t]),
    "pidail_policy_act_discrete": (_status, [c_void_p, c_void_p, c_size_t, POINTER(c_int32)]),
    "pidail_policy_act_batch": (_status, [c_void_p, POINTER(S.MatrixView), c_void_p, c_size_t]),
    "pidail_policy_save": (_status, [c_void_p, c_char_p]),
    "pidail_policy_load": (_status, [c_char_p, _handle_out]),
    "pidail_policy_free": (None, [c_void_p]),
    "pidail_policy_create_custom": (_status, [POINTER(S.PolicyCallbacks), _handle_out]),
    "pidail_bc_def_init": (_status, [POINTER(S.BCDef), c_size_t]),
    "pidail_bc_train": (_status, [c_void_p, POINTER(S.BCDef), _handle_out]),
    "pidail_tabular_def_init": (_status, [POINTER(S.TabularDef), c_size_t]),
    "pidail_tabular_train": (_status, [c_void_p, c_void_p, POINTER(S.TabularDef), c_void_p, _handle_out]),
    "pidail_dqfd_def_init": (_status, [POINTER(S.DQfDDef), c_size_t]),
    "pidail_dqfd_train": (_status, [c_void_p, c_void_p, POINTER(S.DQfDDef), _handle_out]),
    "pidail_sqil_def_init": (_status, [POINTER(S.SQILDef), c_size_t]),
    "pidail_sqil_train": (_status, [c_void_p, c_void_p, POINTER(S.SQILDef), _handle_out]),
    "pidail_dqfd_train_vec": (_status, [c_void_p, c_void_p, POINTER(S.DQfDDef), _handle_out]),
    "pidail_sqil_train_vec": (_status, [c_void_p, c_void_p, POINTER(S.SQILDef), _handle_out]),
    "pidail_evaluate": (_status, [c_void_p, c_void_p, c_int32, c_uint64, POINTER(S.EvalResult)]),
    # demo.h
    "pidail_expert_make": (_status, [c_char_p, c_char_p, _handle_out]),
    "pidail_noise_def_init": (_status, [POINTER(S.NoiseDef), c_size_t]),
    "pidail_collect": (_status, [c_void_p, c_void_p, POINTER(S.NoiseDef), c_int32, c_uint64, c_int32, _handle_out]),
    # experiment.h
    "pidail_experiment_check": (_status, [c_char_p, c_char_p]),
    "pidail_experiment_run": (_status, [c_char_p, c_char_p, c_char_p, S.ProgressFn, c_void_p]),
}



def _candidates():
    """(description, path or name) pairs to try, in the documented order."""
    path = os.environ.get("PIDAIL_LIBRARY")
    if path:
        return [("PIDAIL_LIBRARY", path)]
    directory = os.environ.get("PIDAIL_LIB_DIR")
    if directory:
        return [("PIDAIL_LIB_DIR", os.path.join(directory, name)) for name in (SONAME, "libpidail.so")]
    found = [("the dynamic loader's search path", SONAME)]
    name = ctypes.util.find_library("pidail")
    if name:
        found.append(("ctypes.util.find_library('pidail')", name))
    return found


def _open():
    tried = []
    for origin, target in _candidates():
        try:
            return ctypes.CDLL(target), target
        except OSError as exc:
            tried.append(f"{target} (from {origin}): {exc}")
    raise ImportError(
        "pidail: cannot load libpidail. Set PIDAIL_LIBRARY to the path of libpidail.so, "
        "PIDAIL_LIB_DIR to the directory holding it, or install it where the dynamic loader "
        "finds it (an installed prefix's lib/ on LD_LIBRARY_PATH or in ld.so.conf). Tried: "
        + "; ".join(tried)
    )


def _declare(lib, path):
    for name, (restype, argtypes) in PROTOTYPES.items():
        try:
            fn = getattr(lib, name)
        except AttributeError:
            raise ImportError(f"pidail: {path} does not export {name}; it is not the pidail 0.1 library") from None
        fn.restype = restype
        fn.argtypes = argtypes


def _load():
    lib, path = _open()
    try:
        abi = lib.pidail_abi_version
    except AttributeError:
        raise ImportError(f"pidail: {path} has no pidail_abi_version(); it is not libpidail") from None
    abi.restype, abi.argtypes = c_uint32, []
    found = abi()
    if found != ABI_VERSION:
        raise ImportError(
            f"pidail: {path} has ABI version {found} ({found >> 16}.{found & 0xFFFF}), but this "
            f"package was written for ABI {ABI_VERSION} (pidail 0.1, {SONAME}); install the "
            "matching library or the matching Python package"
        )
    _declare(lib, path)
    return lib, path


lib, path = _load()
