"""C values the calls take and return: structs the library fills, strings, callbacks.

Struct and callback types are looked up in the cdef by name, so none of their
layouts or signatures is restated in Python.
"""
import dataclasses

from . import _enums
from ._lib import ffi


def sized(struct):
    """A zeroed `struct` (a C type name) with struct_size set, as the API requires of out-structs."""
    value = ffi.new(f"{struct} *")
    value.struct_size = ffi.sizeof(struct)
    return value


def out_handle(handle):
    """Where a call stores a new handle of C type `handle`: read it with ``[0]`` afterwards."""
    return ffi.new(f"{handle} **")


def text(value, name="a string argument"):
    """A Python string as a C string argument, None as NULL.

    A NUL inside `value` would end the C string early, so that C saw another
    value than the one given ("default\\0x" read as "default"): refused,
    naming `name`.
    """
    if value is None:
        return ffi.NULL
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a str, not {type(value).__name__}")
    if "\0" in value:
        from .errors import InvalidArgumentError

        raise InvalidArgumentError.here(f"{name} is {value!r}, which holds a NUL character")
    return value.encode()


def record(cls, value):
    """The dataclass `cls` filled from the same-named fields of the C struct `value` (enums as IntEnums)."""
    types = {name: f.type for name, f in ffi.typeof(value).item.fields}
    fields = {}
    for field in dataclasses.fields(cls):
        raw = getattr(value, field.name)
        fields[field.name] = _enums.of_ctype(types[field.name])(raw) if types[field.name].kind == "enum" else raw
    return cls(**fields)


def string(pointer):
    """A borrowed C string as a Python str ("" for NULL)."""
    return ffi.string(pointer).decode("utf-8", "replace") if pointer else ""


def field_type(struct, field):
    """The cffi ctype of `struct`'s `field`."""
    return dict(ffi.typeof(struct).fields)[field].type


def callback(struct, field, fn, error=None):
    """A C function pointer of the type of `struct`'s `field` that runs `fn`.

    The caller keeps the result alive for as long as C may call it. `error` is
    what C receives should `fn` raise anyway (None for void functions; the
    callbacks catch everything themselves, and cffi would print such an
    exception).
    """
    return ffi.callback(field_type(struct, field), fn, error)


def address(pointer):
    """The address a cdata pointer holds, as an int (numpy's ``.ctypes.data`` compares with it)."""
    return int(ffi.cast("uintptr_t", pointer))
