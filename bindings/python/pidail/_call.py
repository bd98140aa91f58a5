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
from ._lib import function_name, lib
from .errors import error_for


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


def call(fn, *args, guards=(), opens_file=False):
    """Run a fallible C function and raise on failure.

    `guards` are the Guards of every callback the call may run; an exception one
    of them stored is re-raised in preference to the library's error. With
    `opens_file`, ENOTFOUND becomes a FileNotFoundError subclass.
    """
    guards = [g for g in guards if g is not None]
    for guard in guards:
        guard.clear()
    status = fn(*args)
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


class Handle:
    """Owns one C handle and frees it exactly once: at close(), or when garbage collected.

    `keep` holds Python objects the C side needs while the handle lives (callback
    contexts). weakref.finalize also runs at interpreter exit, while cffi is
    still usable.
    """

    __slots__ = ("ptr", "keep", "_finalizer", "__weakref__")

    def __init__(self, ptr, free, keep=None):
        if not ptr:
            raise ValueError("pidail: a NULL handle cannot be owned")
        self.ptr = ptr
        self.keep = keep
        self._finalizer = weakref.finalize(self, free, ptr)

    def close(self):
        """Free now; later calls do nothing."""
        self._finalizer()
        self.ptr = None

    @property
    def closed(self):
        return self.ptr is None


#: The Python class wrapping each C handle type, by the C name (pidail_env: Env), so that a def
#: field pointing at a handle can take the Python object (see _options).
HANDLE_CLASSES = {}


def wraps_handle(c_name):
    """Class decorator: the class wraps C handles of type `c_name` and has _ptr()."""

    def register(cls):
        HANDLE_CLASSES[c_name] = cls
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
