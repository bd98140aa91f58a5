"""Calling the library: status checks, owned handles, and errors raised inside callbacks.

A Python callback that C calls (a progress function, a host environment, a
host policy) must not let an exception escape into C: cffi would print it and
return a default value. Each callback therefore runs under a :class:`Guard`
that stores the first exception and makes the callback return an error status;
the library then fails the call that ran the callback, and :func:`call`
re-raises the stored exception (the original object, with its traceback)
instead of the library's generic error. The library's message is attached as a
note.
"""
import threading
import weakref

from ._cdata import string
from ._enums import Status
from ._lib import ffi, function_name, lib
from .errors import StateError, error_for


class Guard:
    """The first exception raised by the callbacks of one object, waiting to be re-raised."""

    __slots__ = ("_lock", "_error")

    def __init__(self):
        self._lock = threading.Lock()
        self._error = None

    def record(self, exc):
        """Keep `exc` unless an earlier one is already waiting (callbacks may run on several threads)."""
        with self._lock:
            if self._error is None:
                self._error = exc

    def take(self):
        """The waiting exception, or None; the guard is empty afterwards."""
        with self._lock:
            exc, self._error = self._error, None
            return exc

    def clear(self):
        with self._lock:
            self._error = None


def last_error_message():
    """The calling thread's last library error message."""
    return string(lib.pidail_last_error_message())


def call(fn, *args, guards=(), opens_file=False, uses=()):
    """Run a fallible C function and raise on failure.

    `guards` are the Guards of every callback the call may run; an exception one
    of them stored is re-raised in preference to the library's error. With
    `opens_file`, ENOTFOUND becomes a FileNotFoundError subclass. The handles
    among the arguments, and those of the objects in `uses` (a def's eval_env,
    say), are in use until the call returns: closing one meanwhile (from a
    callback, or another thread) raises instead of freeing what C is using.
    """
    guards = [g for g in guards if g is not None]
    for guard in guards:
        guard.clear()
    busy = _handles_in(args, uses)
    for handle in busy:
        handle.busy += 1
    try:
        status = fn(*args)
    finally:
        for handle in busy:
            handle.busy -= 1
    pending = None
    for guard in guards:
        exc = guard.take()
        if pending is None:
            pending = exc
    if pending is not None:
        if status != Status.OK and hasattr(pending, "add_note"):  # notes exist from Python 3.11 on
            pending.add_note(f"(raised in a callback run by {function_name(fn)}; pidail: {last_error_message()})")
        raise pending
    if status != Status.OK:
        raise error_for(status, last_error_message(), opens_file)


#: The live handles by the address of their C object, so that call() can tell which handles
#: its arguments are.
_LIVE = weakref.WeakValueDictionary()


def _address(ptr):
    return int(ffi.cast("uintptr_t", ptr))


def _handles_in(args, uses):
    """The live Handles among `args` (C pointers) and of the objects in `uses`."""
    found = []
    for arg in args:
        if isinstance(arg, ffi.CData) and ffi.typeof(arg) in _HANDLE_TYPES:
            handle = _LIVE.get(_address(arg))
            if handle is not None:
                found.append(handle)
    for obj in uses:
        handle = getattr(obj, "_handle", None)
        if isinstance(handle, Handle) and not handle.closed:
            found.append(handle)
    return found


class Handle:
    """Owns one C handle and frees it exactly once: at close(), or when garbage collected.

    `keep` holds Python objects the C side needs while the handle lives (callback
    contexts). weakref.finalize also runs at interpreter exit, while cffi is
    still usable. `busy` counts the running calls that use it (see call()).
    """

    __slots__ = ("ptr", "keep", "busy", "_finalizer", "__weakref__")

    def __init__(self, ptr, free, keep=None):
        if not ptr:
            raise ValueError("pidail: a NULL handle cannot be owned")
        self.ptr = ptr
        self.keep = keep
        self.busy = 0
        self._finalizer = weakref.finalize(self, free, ptr)
        _LIVE[_address(ptr)] = self

    def close(self):
        """Free now; later calls do nothing. StateError while a running call uses the handle."""
        if self.busy > 0:
            raise StateError.here(
                "this object is in use by a running pidail call (a callback or another thread tried to close it); "
                "close it after the call returns")
        if self.ptr is not None:
            _LIVE.pop(_address(self.ptr), None)
        self._finalizer()
        self.ptr = None

    @property
    def closed(self):
        return self.ptr is None


#: The Python class wrapping each C handle type, by the C name (pidail_env: Env), so that a def
#: field pointing at a handle can take the Python object (see _options).
HANDLE_CLASSES = {}

#: The C pointer types of the handles (const or not), which call() looks up in _LIVE.
_HANDLE_TYPES = set()


def wraps_handle(c_name):
    """Class decorator: the class wraps C handles of type `c_name` and has _ptr()."""

    def register(cls):
        HANDLE_CLASSES[c_name] = cls
        _HANDLE_TYPES.update({ffi.typeof(c_name + " *"), ffi.typeof("const " + c_name + " *")})
        return cls

    return register


def guards_of(objects):
    """The Guards of host-defined objects among `objects` (an eval_env may run Python callbacks)."""
    return [guard for obj in objects for guard in getattr(obj, "_guards", list)()]


def ptr_of(value, types, name):
    """The C handle of `value` after checking its type: a wrong object must not reach C as a pointer."""
    types = types if isinstance(types, tuple) else (types,)
    if not isinstance(value, types):
        expected = " or ".join(t.__name__ for t in types)
        raise TypeError(f"{name} must be a {expected}, not {type(value).__name__}")
    return value._ptr()
