"""Keyword options filled over the library's own defaults.

Each def struct is first filled by its ``pidail_<x>_def_init`` (so every
default lives in the library, in one place), then each keyword the caller
gave is checked and written into its field. An unknown keyword is a
TypeError naming it, as Python reports for functions; a value that cannot be
represented in the field (a float for an int, a number beyond int32) is an
InvalidArgumentError naming the option, instead of being silently wrapped by
ctypes. Range checks beyond representability are the library's, with its
messages. ``None`` means "the library's default".
"""
import ctypes
import numbers
import operator

import numpy as np

from ._call import call, ptr_of
from .enums import Activation, parse_enum
from .errors import InvalidArgumentError

_INT_RANGES = {
    ctypes.c_int32: (-(2**31), 2**31 - 1),
    ctypes.c_int64: (-(2**63), 2**63 - 1),
    ctypes.c_uint32: (0, 2**32 - 1),
    ctypes.c_uint64: (0, 2**64 - 1),
}

# Fields no keyword sets directly: sizes, callbacks and embedded structs get their own keywords.
_INTERNAL = {"struct_size", "progress", "user_data", "network", "eval", "init"}


def integer(value, name, ctype=ctypes.c_int64):
    """`value` as a Python int that fits `ctype`."""
    if isinstance(value, (bool, np.bool_)):
        raise InvalidArgumentError.here(f"{name}={value!r} must be an integer, not a bool")
    try:
        number = operator.index(value)
    except TypeError:
        raise InvalidArgumentError.here(f"{name}={value!r} must be an integer") from None
    low, high = _INT_RANGES[ctype]
    if not low <= number <= high:
        raise InvalidArgumentError.here(f"{name}={number} is outside {low} .. {high}")
    return number


def real(value, name):
    """`value` as a float; strings and bools are refused."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise InvalidArgumentError.here(f"{name}={value!r} must be a real number")
    return float(value)


def boolean(value, name):
    """`value` as a bool: True, False, numpy bools, or the integers 0 and 1."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, numbers.Integral) and value in (0, 1):
        return bool(value)
    raise InvalidArgumentError.here(f"{name}={value!r} must be True or False")


def seed(value, name="seed"):
    """A uint64 seed."""
    return integer(value, name, ctypes.c_uint64)


def _convert(struct_type, field, value, enums):
    if field in enums:
        return int(parse_enum(enums[field], value, field))
    ctype = dict(struct_type._fields_)[field]
    if ctype is ctypes.c_bool:
        return boolean(value, field)
    if ctype is ctypes.c_double:
        return real(value, field)
    if ctype in _INT_RANGES:
        return integer(value, field, ctype)
    raise TypeError(f"pidail: option {field} cannot be set from Python")  # a binding bug: caught by tests


def option_names(struct_type, extra=()):
    """The keywords a def accepts: its plain fields plus the binding's `extra` ones."""
    return sorted({f for f, _ in struct_type._fields_ if f not in _INTERNAL} | set(extra))


def reject_unknown(where, options, valid):
    """TypeError naming every keyword of `options` not in `valid`."""
    unknown = sorted(set(options) - set(valid))
    if unknown:
        names = ", ".join(repr(n) for n in unknown)
        plural = "s" if len(unknown) > 1 else ""
        raise TypeError(f"{where}() got unexpected keyword argument{plural} {names}; valid: {', '.join(sorted(valid))}")


def make_def(struct_type, init, options, where, enums=None, extra=()):
    """A def filled with the library's defaults, then with `options`.

    `extra` names keywords the caller handles itself (they are accepted here
    but not written).
    """
    enums = enums or {}
    reject_unknown(where, options, option_names(struct_type, extra))
    value = struct_type()
    call(init, ctypes.byref(value), ctypes.sizeof(value))
    for field, given in options.items():
        if field in extra or given is None:
            continue
        setattr(value, field, _convert(struct_type, field, given, enums))
    return value


def set_network(network, hidden=None, activation=None):
    """Write ``hidden=(64, 64)`` and ``activation="relu"`` into an embedded pidail_network_def."""
    if hidden is not None:
        widths = [hidden] if isinstance(hidden, numbers.Integral) else list(hidden)
        if not 1 <= len(widths) <= len(network.hidden):
            raise InvalidArgumentError.here(
                f"hidden={tuple(widths)!r} must list 1 .. {len(network.hidden)} layer widths"
            )
        network.n_hidden = len(widths)
        for i in range(len(network.hidden)):
            network.hidden[i] = integer(widths[i], f"hidden[{i}]", ctypes.c_int32) if i < len(widths) else 0
    if activation is not None:
        network.activation = int(parse_enum(Activation, activation, "activation"))


def set_eval(eval_def, env=None, episodes=None, every=None, seed_value=None):
    """Write the eval_* keywords into an embedded pidail_eval_def; `env` is an Env."""
    if env is not None:
        from .env import Env  # the env module imports this one

        eval_def.env = ptr_of(env, Env, "eval_env")
    if episodes is not None:
        eval_def.episodes = integer(episodes, "eval_episodes", ctypes.c_int32)
    if every is not None:
        eval_def.every = integer(every, "eval_every", ctypes.c_int64)
    if seed_value is not None:
        eval_def.seed = seed(seed_value, "eval_seed")


#: The keywords set_network and set_eval handle, for make_def's `extra`.
NETWORK_KEYWORDS = ("hidden", "activation")
EVAL_KEYWORDS = ("eval_env", "eval_episodes", "eval_every", "eval_seed")


def read_def(value):
    """A def's plain fields as a dict (for repr and for tests of the defaults)."""
    out = {}
    for field, _ in type(value)._fields_:
        if field in _INTERNAL:
            continue
        out[field] = getattr(value, field)
    return out

