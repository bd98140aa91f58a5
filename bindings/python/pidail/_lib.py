"""Finding libpidail, checking its ABI, and declaring it to cffi.

Every declaration comes from the generated cdef (:mod:`pidail._cdef`), read by
cffi in ABI mode: nothing is compiled, and nothing here restates a C type.

Lookup order (the first that is set decides; nothing else is tried then, so a
wrong setting fails loudly instead of silently loading another copy):

1. ``PIDAIL_LIBRARY``: the path of ``libpidail.so`` itself;
2. ``PIDAIL_LIB_DIR``: a directory holding the SONAME (:data:`SONAME`,
   ``libpidail.so.0.2`` for pidail 0.2) or ``libpidail.so``;
3. the system's search: the SONAME through the dynamic loader
   (``LD_LIBRARY_PATH``, the ld.so cache), then ``ctypes.util.find_library("pidail")``.

The library's ``pidail_abi_version()`` must equal :data:`ABI_VERSION`, the
headers' PIDAIL_ABI_VERSION; anything else is an ImportError that says which
file was loaded and what it reported.
"""
import ctypes.util
import os

import cffi

from . import _cdef

#: pidail_abi_version() of the C API this package binds: (MAJOR << 16) | MINOR before 1.0.
ABI_VERSION = _cdef.PIDAIL_ABI_VERSION
#: The version of the C API this package binds, e.g. "0.2".
API_VERSION = f"{_cdef.PIDAIL_VERSION_MAJOR}.{_cdef.PIDAIL_VERSION_MINOR}"
#: The SONAME of that ABI: the minor version is part of it before 1.0 (as src/CMakeLists.txt sets it).
SONAME = f"libpidail.so.{API_VERSION if _cdef.PIDAIL_VERSION_MAJOR == 0 else _cdef.PIDAIL_VERSION_MAJOR}"

ffi = cffi.FFI()
ffi.cdef(_cdef.CDEF)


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
            return ffi.dlopen(target), target
        except OSError as exc:
            tried.append(f"{target} (from {origin}): {exc}")
    raise ImportError(
        "pidail: cannot load libpidail. Set PIDAIL_LIBRARY to the path of libpidail.so, "
        "PIDAIL_LIB_DIR to the directory holding it, or install it where the dynamic loader "
        "finds it (an installed prefix's lib/ on LD_LIBRARY_PATH or in ld.so.conf). Tried: "
        + "; ".join(tried)
    )


def _function_names(lib, path):
    """{function cdata: name} for every function of the cdef, refusing a library that lacks one.

    cffi resolves a symbol on first use; resolving all of them now turns a wrong
    library into an ImportError here rather than an AttributeError mid-call. The
    names let error notes say which C function ran a callback (cffi's function
    objects carry no name).
    """
    names = {}
    for name in _cdef.FUNCTIONS:
        try:
            names[getattr(lib, name)] = name
        except AttributeError:
            raise ImportError(
                f"pidail: {path} does not export {name}; it is not the pidail {API_VERSION} library"
            ) from None
    return names


def _load():
    lib, path = _open()
    try:
        abi = lib.pidail_abi_version
    except AttributeError:
        raise ImportError(f"pidail: {path} has no pidail_abi_version(); it is not libpidail") from None
    found = abi()
    if found != ABI_VERSION:
        raise ImportError(
            f"pidail: {path} has ABI version {found} ({found >> 16}.{found & 0xFFFF}), but this "
            f"package was written for ABI {ABI_VERSION} (pidail {API_VERSION}, {SONAME}); install the "
            "matching library or the matching Python package"
        )
    return lib, path, _function_names(lib, path)


lib, path, FUNCTION_NAMES = _load()


def function_name(fn):
    """The C name of one of lib's functions, for messages."""
    return FUNCTION_NAMES.get(fn, repr(fn))
