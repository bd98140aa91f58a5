"""The C API's enums as IntEnums built from the cdef, and the parser of their string spellings.

Each C enum of the cdef becomes one IntEnum: ``pidail_metric`` is
``Metric``, with members named by its constants minus their shared prefix
(``PIDAIL_METRIC_COSINE`` is ``Metric.COSINE``) and the headers' values. An
enum added to the headers therefore appears here after regenerating the cdef,
with no edit; only the two Python names that are not the C name in CamelCase
are listed below.

Every option that takes an enum accepts the member (``Metric.COSINE``), its
value, or its name in any case with ``-`` or ``_`` (``"cosine"``,
``"group-dispersion"``); anything else is an InvalidArgumentError naming the
option, the bad value and the valid spellings.
"""
import enum
import operator
import os

from . import _cdef
from ._lib import ffi

# Python names that differ from the C name in CamelCase (which would be StatusCode, KmeansAlgorithm).
_PYTHON_NAMES = {"pidail_status_code": "Status", "pidail_kmeans_algorithm": "KMeansAlgorithm"}


def _c_name(ctype):
    """pidail_metric for the ctype of `enum pidail_metric` or of its typedef."""
    return ctype.cname.replace("enum ", "", 1)


def _member_names(constants):
    """{constant: member name}: the constants without their longest shared prefix ending in "_".

    The prefix stops short where a name would be empty or not an identifier
    (PIDAIL_FORMAT_D4RL stays D4RL, never 4RL).
    """
    prefix = os.path.commonprefix(list(constants))
    prefix = prefix[: prefix.rfind("_") + 1]
    while prefix and not all(c[len(prefix):].isidentifier() for c in constants):
        prefix = prefix[: prefix[:-1].rfind("_") + 1]
    return {c: c[len(prefix):] for c in constants}


def _build():
    by_c_name = {}
    for typedef in ffi.list_types()[0]:
        ctype = ffi.typeof(typedef)
        if ctype.kind != "enum" or _c_name(ctype) in by_c_name:
            continue
        c_name = _c_name(ctype)
        python_name = _PYTHON_NAMES.get(c_name) or "".join(p.capitalize() for p in c_name.split("_")[1:])
        # Members in the headers' order, which is the cdef's (cffi's dicts follow no documented order).
        values = sorted(ctype.relements.items(), key=lambda item: _cdef.CDEF.index(f" {item[0]} = "))
        names = _member_names([c for c, _ in values])
        members = [(names[c], v) for c, v in values]
        by_c_name[c_name] = enum.IntEnum(python_name, members, module="pidail", qualname=python_name)
        by_c_name[c_name].__doc__ = f"{c_name}: values from the C headers."
    return by_c_name


#: Every C enum's IntEnum by its C name (pidail_metric -> Metric).
BY_C_NAME = _build()
#: The same IntEnums by their Python names, as the package exports them.
BY_PYTHON_NAME = {cls.__name__: cls for cls in BY_C_NAME.values()}


def of_ctype(ctype):
    """The IntEnum of a cffi enum ctype (a def field's type, say)."""
    return BY_C_NAME[_c_name(ctype)]


# The enums the Python layer itself names.
Status = BY_C_NAME["pidail_status_code"]
ActionKind = BY_C_NAME["pidail_action_kind"]
SpaceKind = BY_C_NAME["pidail_space_kind"]
GroupDecision = BY_C_NAME["pidail_group_decision"]
NoiseKind = BY_C_NAME["pidail_noise_kind"]


def parse_enum(enum_type, value, option):
    """The member of `enum_type` that `value` names; `option` names the argument in errors."""
    from .errors import InvalidArgumentError  # errors imports this module: import late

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
