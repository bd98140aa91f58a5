"""The C API's enums as IntEnums, and the parser of their string spellings.

Every option that takes an enum accepts the member (``Metric.COSINE``), its
value, or its name in any case with ``-`` or ``_`` (``"cosine"``,
``"group-dispersion"``); anything else is an InvalidArgumentError naming the
option, the bad value and the valid spellings.
"""
import enum
import operator


class Status(enum.IntEnum):
    """Status codes of errors.h; values are pinned by the C API."""

    OK = 0
    ERROR = -1
    EINVAL = -2
    EDEF = -3
    ENOMEM = -4
    ESHAPE = -5
    ESTATE = -6
    EIO = -7
    EFORMAT = -8
    ENOTFOUND = -9
    EUNSUPPORTED = -10
    ECANCELLED = -11
    ENUMERIC = -12
    EINTERNAL = -13


class ActionKind(enum.IntEnum):
    """pidail_action_kind."""

    DISCRETE = 0
    CONTINUOUS = 1


class FileFormat(enum.IntEnum):
    """pidail_file_format: what Dataset.load reads."""

    AUTO = 0
    NPZ = 1
    MINARI = 2
    D4RL = 3


class Metric(enum.IntEnum):
    """pidail_metric: distances of agglomerative clustering."""

    L2 = 0
    L1 = 1
    COSINE = 2


class Linkage(enum.IntEnum):
    """pidail_linkage."""

    SINGLE = 0
    COMPLETE = 1
    AVERAGE = 2
    WARD = 3


class KMeansAlgorithm(enum.IntEnum):
    """pidail_kmeans_algorithm."""

    AUTO = 0
    LLOYD = 1
    HAMERLY = 2


class PruneMethod(enum.IntEnum):
    """pidail_prune_method: the four pruners."""

    GROUP_DISPERSION = 0
    OUTCOME_DISPERSION = 1
    ACTION_VALUE = 2
    ACTION_FREQUENCY = 3


class Dispersion(enum.IntEnum):
    """pidail_dispersion: how a group's spread is measured."""

    VARIANCE = 0
    ENTROPY = 1


class ValueSource(enum.IntEnum):
    """pidail_value_source: where the action value pruner's Q comes from."""

    RETURNS = 0
    FITTED_Q = 1


class GroupDecision(enum.IntEnum):
    """pidail_group_decision: what happened to one group."""

    KEPT = 0
    REMOVED = 1
    THINNED = 2
    TOO_SMALL = 3
    EMPTY = 4


class SpaceKind(enum.IntEnum):
    """pidail_space_kind."""

    DISCRETE = 0
    BOX = 1


class NoiseKind(enum.IntEnum):
    """pidail_noise_kind: how a demonstrator is made inconsistent."""

    NONE = 0
    EPSILON = 1
    GAUSSIAN = 2
    INDECISIVE = 3


class Activation(enum.IntEnum):
    """pidail_activation: hidden-layer activation of a network."""

    TANH = 0
    RELU = 1


#: The C enum each Python enum mirrors (checked against the headers by the tests).
C_ENUMS = {
    "pidail_status_code": (Status, "PIDAIL_"),
    "pidail_action_kind": (ActionKind, "PIDAIL_ACTION_"),
    "pidail_file_format": (FileFormat, "PIDAIL_FORMAT_"),
    "pidail_metric": (Metric, "PIDAIL_METRIC_"),
    "pidail_linkage": (Linkage, "PIDAIL_LINKAGE_"),
    "pidail_kmeans_algorithm": (KMeansAlgorithm, "PIDAIL_KMEANS_"),
    "pidail_prune_method": (PruneMethod, "PIDAIL_PRUNE_"),
    "pidail_dispersion": (Dispersion, "PIDAIL_DISPERSION_"),
    "pidail_value_source": (ValueSource, "PIDAIL_VALUE_"),
    "pidail_group_decision": (GroupDecision, "PIDAIL_GROUP_"),
    "pidail_space_kind": (SpaceKind, "PIDAIL_SPACE_"),
    "pidail_noise_kind": (NoiseKind, "PIDAIL_NOISE_"),
    "pidail_activation": (Activation, "PIDAIL_ACTIVATION_"),
}


def parse_enum(enum_type, value, option):
    """The member of `enum_type` that `value` names; `option` names the argument in errors."""
    from .errors import InvalidArgumentError  # errors imports enums: import late

    if isinstance(value, enum_type):
        return value
    if isinstance(value, str):
        key = value.strip().upper().replace("-", "_")
        if key in enum_type.__members__:
            return enum_type[key]
    elif not isinstance(value, bool):
        try:
            return enum_type(operator.index(value))
        except (TypeError, ValueError):
            pass
    valid = ", ".join(repr(name.lower()) for name in enum_type.__members__)
    raise InvalidArgumentError.here(f"{option}={value!r} is not one of {valid}")
