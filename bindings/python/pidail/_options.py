"""Keyword options filled over the library's own defaults, with the keywords read from the cdef.

Each def struct is first filled by its ``pidail_<x>_def_init`` (so every
default lives in the library, in one place), then each keyword the caller
gave is checked and written into its field. The keywords are the def's
fields as the cdef declares them, so a field added to a C def is a keyword
once the cdef is regenerated:

- a number, bool or enum field is the keyword of its name; enums take what
  :func:`pidail._enums.parse_enum` takes;
- an array field with a count beside it (``hidden[8]`` and ``n_hidden``)
  takes a sequence, and the count follows from its length;
- a pointer to a handle (``pidail_env* env``) takes the Python object that
  wraps one (an Env);
- a nested struct's fields are keywords by their own names (``hidden``,
  ``activation`` of ``network``), unless one of them would share its name
  with another field: then all of that struct's fields take its name as a
  prefix (``eval_env``, ``eval_seed`` of ``eval``, since the def has a
  ``seed`` of its own), the most deeply nested struct first, until every
  keyword is unique. A nested struct can also be given whole as a dict
  (``eval={"episodes": 5}``);
- except the target network's part (``pidail_target_def``, in DQfD's, SQIL's
  and SAC's ``off_policy``), whose fields ``update_every`` and ``tau`` say what
  they set only with the part's name: they are the keywords
  ``target_update`` and ``target_tau`` (the names of pidail 0.1 and of the
  experiment configuration) in every def that embeds the part
  (:data:`PART_KEYWORDS`). Given whole as a dict, the part takes its own
  field names (``off_policy={"target": {"update_every": 1000}}``).

``struct_size``, callbacks and other raw pointers are no keywords; the
callers set those. An unknown keyword is a TypeError naming it, as Python
reports for functions; one that a def no longer has (``percentile`` of the
pruners, gone in 0.2) is a TypeError naming its value and what replaced it
(:data:`REPLACED`). A value that cannot be represented in the field (a float
for an int, a number beyond int32) is an InvalidArgumentError naming the
option. Range checks beyond representability are the library's, with its
messages, which name the C field's path (``def.off_policy.replay.batch_size``).
``None`` means "the library's default".
"""
import collections.abc
import functools
import numbers
import operator

import numpy as np

from . import _enums
from ._call import HANDLE_CLASSES, call, ptr_of
from ._lib import ffi, lib
from .errors import InvalidArgumentError

_REALS = {"float", "double"}
_BOOLS = {"_Bool"}

#: Keywords that are not their field's own name, by the struct holding the field: {part: {field:
#: keyword}}, wherever the part is embedded. The nested parts never grow (learn.h), so this stays
#: as it is when fields are added to the defs around them.
PART_KEYWORDS = {"pidail_target_def": {"update_every": "target_update", "tau": "target_tau"}}

#: Keywords a def had and no longer has, by the def: {def: {keyword: what to write instead}}. They
#: are unknown keywords like any other (a TypeError), whose message says what replaced them.
REPLACED = {
    "pidail_prune_def": {
        "percentile": "pidail 0.2 replaced it with remove_above_percentile= (group and outcome dispersion: "
        "remove the groups above this percentile of the scores), keep_percent= (action frequency and "
        'continuous action value: keep about this percent of each group) and threshold="otsu" (the '
        "automatic cut a negative percentile asked for)",
    },
}


@functools.lru_cache(maxsize=None)
def _int_range(cname):
    """(lowest, highest) of a C integer type, from its size and sign as cffi knows them."""
    bits = 8 * ffi.sizeof(cname)
    signed = int(ffi.cast(cname, -1)) < 0
    return (-(2 ** (bits - 1)), 2 ** (bits - 1) - 1) if signed else (0, 2**bits - 1)


def integer(value, name, cname="int64_t"):
    """`value` as a Python int that fits the C integer type `cname`."""
    if isinstance(value, (bool, np.bool_)):
        raise InvalidArgumentError.here(f"{name}={value!r} must be an integer, not a bool")
    try:
        number = operator.index(value)
    except TypeError:
        raise InvalidArgumentError.here(f"{name}={value!r} must be an integer") from None
    low, high = _int_range(cname)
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
    return integer(value, name, "uint64_t")


def _scalar(ctype, value, name):
    """`value` converted for a number, bool or enum field of type `ctype`."""
    if ctype.kind == "enum":
        return int(_enums.parse_enum(_enums.of_ctype(ctype), value, name))
    if ctype.cname in _BOOLS:
        return boolean(value, name)
    if ctype.cname in _REALS:
        return real(value, name)
    return integer(value, name, ctype.cname)


def _handle_class(ctype):
    """The Python class for a pointer-to-handle field, or None for any other field."""
    if ctype.kind != "pointer" or ctype.item.kind != "struct":
        return None
    return HANDLE_CLASSES.get(ctype.item.cname.replace("struct ", "", 1))


def _counted(fields, name):
    """Whether `name` is the count of an array field beside it (n_hidden of hidden[8])."""
    return name.startswith("n_") and name[2:] in fields and fields[name[2:]].type.kind == "array"


def _settable(fields, name, ctype):
    if name == "struct_size" or _counted(fields, name):
        return False
    if ctype.kind in ("primitive", "enum"):
        return True
    if ctype.kind == "array":
        return ctype.item.kind in ("primitive", "enum")
    return _handle_class(ctype) is not None


def _struct_name(struct):
    return struct.cname.replace("struct ", "", 1)


def _leaves(struct, group=()):
    """(group, field, spelled) for every keyword field under `struct`.

    group is the path of the nested struct holding the field; spelled is its
    keyword from PART_KEYWORDS when that struct is a part listed there (and
    nested: a part's own fields are its keywords when it is the struct
    filled), else None.
    """
    fields = dict(struct.fields)
    spellings = PART_KEYWORDS.get(_struct_name(struct), {}) if group else {}
    for name, f in struct.fields:
        if f.type.kind == "struct":
            yield from _leaves(f.type, group + (name,))
        elif _settable(fields, name, f.type):
            yield group, name, spellings.get(name)


@functools.lru_cache(maxsize=None)
def keywords(struct):
    """{keyword: path of field names} for the cffi struct ctype `struct` (module docstring).

    Every field starts as its own name (or its PART_KEYWORDS spelling, which
    stays). While two fields share a name, the most deeply nested struct
    among them (never the def's own fields) prefixes all of its fields with
    the next enclosing field name: eval.seed becomes eval_seed beside the
    def's seed, and eval.env eval_env with it.
    """
    leaves = list(_leaves(struct))
    depth = dict.fromkeys((group for group, _, _ in leaves), 0)
    while True:
        table = {}
        for group, field, spelled in leaves:
            keyword = spelled or "_".join(group[len(group) - depth[group]:] + (field,))
            table.setdefault(keyword, []).append(group + (field,))
        shared = [paths for paths in table.values() if len(paths) > 1]
        if not shared:
            return {keyword: paths[0] for keyword, paths in table.items()}
        # Of the fields sharing a name, those nested deepest move first: the def's own fields and
        # the nearer structs keep the short names.
        clashing = {path[:-1] for paths in shared for path in paths if len(path) == max(map(len, paths)) > 1}
        if not clashing or any(depth[group] == len(group) for group in clashing):
            # Only a header change can make two fields one keyword: a binding bug, caught by tests.
            raise TypeError(f"pidail: two fields of {struct.cname} cannot be told apart by keyword")
        for group in clashing:
            depth[group] += 1


def _nested(struct):
    """{field: struct ctype} of the structs `struct` holds, each of which takes a dict."""
    return {name: f.type for name, f in struct.fields if f.type.kind == "struct"}


def _field(struct, path):
    """The cffi field type at `path` inside the struct ctype `struct`."""
    for name in path[:-1]:
        struct = dict(struct.fields)[name].type
    return struct, dict(struct.fields)[path[-1]].type


def _write(value, struct, path, given, name, referenced):
    """Convert `given` for the field at `path` and store it; handles' owners go to `referenced`."""
    holder_type, ctype = _field(struct, path)
    holder = functools.reduce(getattr, path[:-1], value)
    field = path[-1]
    if ctype.kind == "array":
        _write_array(holder, holder_type, field, ctype, given, name)
    elif _handle_class(ctype) is not None:
        setattr(holder, field, ptr_of(given, _handle_class(ctype), name))
        referenced.append(given)
    else:
        setattr(holder, field, _scalar(ctype, given, name))


def _write_array(holder, holder_type, field, ctype, given, name):
    if isinstance(given, (numbers.Number, str, bytes)):
        values = [given]  # one value: hidden=64 is one layer; a wrong type is named per element below
    else:
        try:
            values = list(given)
        except TypeError:
            raise InvalidArgumentError.here(f"{name}={given!r} must be a sequence of values") from None
    counted = f"n_{field}" in dict(holder_type.fields)
    if len(values) > ctype.length or (not counted and len(values) != ctype.length):
        expected = f"at most {ctype.length}" if counted else f"exactly {ctype.length}"
        raise InvalidArgumentError.here(f"{name}={tuple(values)!r} must list {expected} values")
    converted = [_scalar(ctype.item, v, f"{name}[{i}]") for i, v in enumerate(values)]
    setattr(holder, field, converted + [0] * (ctype.length - len(values)))
    if counted:
        setattr(holder, f"n_{field}", len(values))


def reject_unknown(where, options, valid, replaced=None):
    """TypeError naming every keyword of `options` not in `valid`.

    `replaced` ({keyword: what replaced it}) turns the message for a keyword
    that was removed into one that names the value given and its replacement.
    """
    unknown = sorted(set(options) - set(valid))
    for name in unknown:
        if replaced and name in replaced:
            raise TypeError(
                f"{where}() got an unexpected keyword argument {name!r} ({name}={options[name]!r}): {replaced[name]}"
            )
    if unknown:
        names = ", ".join(repr(n) for n in unknown)
        plural = "s" if len(unknown) > 1 else ""
        raise TypeError(f"{where}() got unexpected keyword argument{plural} {names}; valid: {', '.join(sorted(valid))}")


def _fill(value, struct, options, where, prefix, referenced):
    table, nested = keywords(struct), _nested(struct)
    reject_unknown(where, options, set(table) | set(nested), REPLACED.get(_struct_name(struct)))
    for key, given in options.items():
        if given is None:
            continue
        if key in table:
            _write(value, struct, table[key], given, prefix + key, referenced)
        elif isinstance(given, collections.abc.Mapping):
            _fill(getattr(value, key), nested[key], given, f"{where}({key}=...)", f"{prefix}{key}.", referenced)
        else:
            valid = ", ".join(sorted(keywords(nested[key])))
            raise InvalidArgumentError.here(f"{prefix}{key}={given!r} must be a dict of {valid}")


def make_def(struct, options, where, init=None):
    """(def, referenced): the def `struct` (a C type name) filled with the library's defaults, then `options`.

    `init(value, size)`, when given, fills the def instead of its ``_init``
    (a preset's filler). `referenced` lists the Python objects whose handles
    the def now points at (an eval_env): the caller keeps them alive during
    the call and gathers their guards.
    """
    value = ffi.new(f"{struct} *")
    referenced = []
    if init is None:
        call(getattr(lib, f"{struct}_init"), value, ffi.sizeof(struct))
    else:
        init(value, ffi.sizeof(struct))
    _fill(value, ffi.typeof(struct), options, where, "", referenced)
    return value, referenced


def read_def(value):
    """A def's keyword fields as a dict (for repr and for tests of the defaults); handles are left out."""
    struct = ffi.typeof(value).item
    out = {}
    for keyword, path in keywords(struct).items():
        _, ctype = _field(struct, path)
        if _handle_class(ctype) is not None:
            continue
        raw = functools.reduce(getattr, path, value)
        if ctype.kind == "array":
            count = getattr(functools.reduce(getattr, path[:-1], value), f"n_{path[-1]}", ctype.length)
            out[keyword] = tuple(raw[i] for i in range(count))
        elif ctype.kind == "enum":
            out[keyword] = _enum_value(_enums.of_ctype(ctype), raw)
        else:
            out[keyword] = raw
    return out


def _enum_value(enum_type, raw):
    try:
        return enum_type(raw)
    except ValueError:  # a value newer than the cdef: still shown
        return raw
