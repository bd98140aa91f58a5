"""ctypes mirrors of every struct in the public headers, and the callback types.

Fields are listed in the headers' order with the headers' names, so that the
layout test can compare each one with what the struct_layout helper reports
for the C compiler's layout. C enums are 4-byte ints, C ``bool`` is one byte
(``c_bool``) and ``size_t`` is ``c_size_t``. Pointers to data the binding
passes from numpy are declared ``c_void_p`` (numpy hands out integer
addresses); pointers the binding reads element by element keep their type.
"""
import ctypes
from ctypes import (
    CFUNCTYPE,
    POINTER,
    Structure,
    c_bool,
    c_char_p,
    c_double,
    c_float,
    c_int32,
    c_int64,
    c_uint32,
    c_uint64,
    c_void_p,
)

# Every C enum of the API travels as a 4-byte int.
c_enum = c_int32
c_status = c_int32


class Progress(Structure):
    """pidail_progress: what a long call reports to its progress callback."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("stage", c_char_p),
        ("done", c_int64),
        ("total", c_int64),
        ("n_metrics", c_int32),
        ("metric_names", POINTER(c_char_p)),
        ("metric_values", POINTER(c_double)),
    ]


ProgressFn = CFUNCTYPE(c_int32, POINTER(Progress), c_void_p)


class DatasetView(Structure):
    """pidail_dataset_view: borrowed columns of a dataset."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("size", c_int64),
        ("obs_dim", c_int32),
        ("action_dim", c_int32),
        ("action_count", c_int32),
        ("kind", c_enum),
        ("obs", c_void_p),
        ("next_obs", c_void_p),
        ("discrete_actions", c_void_p),
        ("continuous_actions", c_void_p),
        ("rewards", c_void_p),
        ("terminated", c_void_p),
        ("truncated", c_void_p),
        ("episode", c_void_p),
        ("step", c_void_p),
        ("demonstrator", c_void_p),
        ("deviated", c_void_p),
        ("episode_count", c_int64),
    ]


class DatasetLoadDef(Structure):
    """pidail_dataset_load_def: options of pidail_dataset_load_ex."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("format", c_enum),
        ("memory_limit", c_uint64),
        ("max_episode_steps", c_int64),
    ]


class MatrixView(Structure):
    """pidail_matrix_view: a borrowed float32 matrix described by element strides."""

    _fields_ = [
        ("data", c_void_p),
        ("rows", c_int64),
        ("cols", c_int64),
        ("row_stride", c_int64),
        ("col_stride", c_int64),
    ]


class KMeansDef(Structure):
    """pidail_kmeans_def."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("k", c_int32),
        ("n_init", c_int32),
        ("max_iter", c_int32),
        ("tol", c_double),
        ("seed", c_uint64),
        ("standardize", c_bool),
        ("threads", c_int32),
        ("progress", ProgressFn),
        ("user_data", c_void_p),
        ("algorithm", c_enum),
        ("init", c_void_p),
    ]


class AgglomerativeDef(Structure):
    """pidail_agglomerative_def."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("metric", c_enum),
        ("linkage", c_enum),
        ("distance_threshold", c_double),
        ("n_clusters", c_int32),
        ("standardize", c_bool),
        ("threads", c_int32),
        ("progress", ProgressFn),
        ("user_data", c_void_p),
        ("memory_limit", c_uint64),
    ]


class PruneDef(Structure):
    """pidail_prune_def."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("method", c_enum),
        ("measure", c_enum),
        ("percentile", c_double),
        ("horizon", c_int32),
        ("min_group_size", c_int32),
        ("value_source", c_enum),
        ("gamma", c_double),
        ("threads", c_int32),
        ("progress", ProgressFn),
        ("user_data", c_void_p),
        ("gate_percentile", c_double),
        ("seed", c_uint64),
        ("fitted_q_steps", c_int64),
    ]


class PruneGroup(Structure):
    """pidail_prune_group: one group's line of a prune report."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("size", c_int64),
        ("kept", c_int64),
        ("score", c_double),
        ("pruned", c_bool),
        ("decision", c_enum),
        ("cut", c_double),
    ]


class PruneQuality(Structure):
    """pidail_prune_quality: removals scored against the deviated flags."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("true_pos", c_int64),
        ("false_pos", c_int64),
        ("true_neg", c_int64),
        ("false_neg", c_int64),
        ("precision", c_double),
        ("recall", c_double),
        ("f1", c_double),
    ]


class Space(Structure):
    """pidail_space: an observation or action space."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("kind", c_enum),
        ("n", c_int32),
        ("dim", c_int32),
        ("low", POINTER(c_float)),
        ("high", POINTER(c_float)),
    ]


class StepResult(Structure):
    """pidail_step_result: reward and flags of one step."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("reward", c_double),
        ("terminated", c_bool),
        ("truncated", c_bool),
    ]


EnvResetFn = CFUNCTYPE(c_status, c_void_p, c_uint64, c_void_p)
EnvStepFn = CFUNCTYPE(c_status, c_void_p, c_void_p, c_void_p, POINTER(StepResult))
DestroyFn = CFUNCTYPE(None, c_void_p)
PolicyActFn = CFUNCTYPE(c_status, c_void_p, c_void_p, c_void_p)


class EnvCallbacks(Structure):
    """pidail_env_callbacks: a host-defined environment."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("observation_space", Space),
        ("action_space", Space),
        ("max_episode_steps", c_int32),
        ("reset", EnvResetFn),
        ("step", EnvStepFn),
        ("destroy", DestroyFn),
        ("user_data", c_void_p),
    ]


class PolicyCallbacks(Structure):
    """pidail_policy_callbacks: a host's policy."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("obs_dim", c_int32),
        ("action_space", Space),
        ("act", PolicyActFn),
        ("destroy", DestroyFn),
        ("user_data", c_void_p),
    ]


class NoiseDef(Structure):
    """pidail_noise_def."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("kind", c_enum),
        ("epsilon", c_double),
        ("sigma", c_double),
        ("region_fraction", c_double),
        ("regions", c_int32),
        ("seed", c_uint64),
        ("deviation_norm", c_double),
        ("region_episodes", c_int32),
    ]


class NetworkDef(Structure):
    """pidail_network_def: hidden layers embedded in learner defs."""

    _fields_ = [
        ("n_hidden", c_int32),
        ("hidden", c_int32 * 8),
        ("activation", c_enum),
    ]


class EvalDef(Structure):
    """pidail_eval_def: optional evaluation during training."""

    _fields_ = [
        ("env", c_void_p),
        ("episodes", c_int32),
        ("every", c_int64),
        ("seed", c_uint64),
    ]


class BCDef(Structure):
    """pidail_bc_def."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("network", NetworkDef),
        ("epochs", c_int32),
        ("batch_size", c_int32),
        ("learning_rate", c_double),
        ("ent_weight", c_double),
        ("l2_weight", c_double),
        ("normalize_observations", c_bool),
        ("seed", c_uint64),
        ("eval", EvalDef),
        ("progress", ProgressFn),
        ("user_data", c_void_p),
        ("max_grad_norm", c_double),
    ]


class TabularDef(Structure):
    """pidail_tabular_def."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("grid_bins", c_int32),
        ("learning_rate", c_double),
        ("gamma", c_double),
        ("epsilon", c_double),
        ("q_steps", c_int64),
        ("seed", c_uint64),
        ("progress", ProgressFn),
        ("user_data", c_void_p),
    ]


class DQfDDef(Structure):
    """pidail_dqfd_def."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("network", NetworkDef),
        ("dueling", c_bool),
        ("total_steps", c_int64),
        ("pretrain_steps", c_int64),
        ("batch_size", c_int32),
        ("learning_rate", c_double),
        ("gamma", c_double),
        ("n_step", c_int32),
        ("margin", c_double),
        ("lambda_n", c_double),
        ("lambda_e", c_double),
        ("lambda_l2", c_double),
        ("target_update", c_int64),
        ("target_tau", c_double),
        ("buffer_size", c_int64),
        ("per_alpha", c_double),
        ("per_beta0", c_double),
        ("per_eps", c_double),
        ("demo_bonus", c_double),
        ("epsilon_start", c_double),
        ("epsilon_end", c_double),
        ("epsilon_decay_steps", c_int64),
        ("train_every", c_int32),
        ("seed", c_uint64),
        ("eval", EvalDef),
        ("progress", ProgressFn),
        ("user_data", c_void_p),
        ("max_grad_norm", c_double),
    ]


class SQILDef(Structure):
    """pidail_sqil_def."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("network", NetworkDef),
        ("total_steps", c_int64),
        ("batch_size", c_int32),
        ("learning_rate", c_double),
        ("gamma", c_double),
        ("temperature", c_double),
        ("target_update", c_int64),
        ("target_tau", c_double),
        ("buffer_size", c_int64),
        ("train_every", c_int32),
        ("seed", c_uint64),
        ("eval", EvalDef),
        ("progress", ProgressFn),
        ("user_data", c_void_p),
        ("max_grad_norm", c_double),
    ]


class EvalResult(Structure):
    """pidail_eval_result: what pidail_evaluate measured."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("episodes", c_int32),
        ("mean_return", c_double),
        ("std_return", c_double),
        ("stderr_return", c_double),
        ("mean_length", c_double),
    ]


#: Every public struct by its C name (the layout test walks this table).
STRUCTS = {
    "pidail_progress": Progress,
    "pidail_dataset_view": DatasetView,
    "pidail_dataset_load_def": DatasetLoadDef,
    "pidail_matrix_view": MatrixView,
    "pidail_kmeans_def": KMeansDef,
    "pidail_agglomerative_def": AgglomerativeDef,
    "pidail_prune_def": PruneDef,
    "pidail_prune_group": PruneGroup,
    "pidail_prune_quality": PruneQuality,
    "pidail_space": Space,
    "pidail_step_result": StepResult,
    "pidail_env_callbacks": EnvCallbacks,
    "pidail_policy_callbacks": PolicyCallbacks,
    "pidail_noise_def": NoiseDef,
    "pidail_network_def": NetworkDef,
    "pidail_eval_def": EvalDef,
    "pidail_bc_def": BCDef,
    "pidail_tabular_def": TabularDef,
    "pidail_dqfd_def": DQfDDef,
    "pidail_sqil_def": SQILDef,
    "pidail_eval_result": EvalResult,
}


def sized(struct_type):
    """A zeroed instance of an output struct with struct_size set, as the API requires."""
    value = struct_type()
    value.struct_size = ctypes.sizeof(struct_type)
    return value

