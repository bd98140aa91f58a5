"""pidail's exceptions: one class per status code, each carrying the status and the message.

Every failed library call raises the subclass of :class:`Error` that matches
its status, with the library's own message (naming the argument and the value
that was wrong). Subclasses also derive from the builtin exception a Python
caller would expect, so ``except ValueError`` catches a bad argument and
``except FileNotFoundError`` a missing file.

The few checks the binding itself must make before calling C (array shapes
the C API cannot see, option names and spellings) raise the same classes with
the matching status, so a caller handles them alike.
"""
import builtins

from ._enums import Status


class Error(Exception):
    """A failed pidail call.

    Attributes:
        status: the :class:`Status` the library returned.
        message: the library's message, naming the argument and the value.
    """

    def __init__(self, status, message):
        self.status = Status(status)
        self.message = message
        super().__init__(message)

    def __str__(self):
        return f"{self.message} [{self.status.name}]" if self.message else self.status.name

    @classmethod
    def here(cls, message):
        """An error the binding detects itself, with the status that belongs to this class."""
        return cls(_STATUS_OF_CLASS.get(cls, Status.ERROR), message)


class InvalidArgumentError(Error, ValueError):
    """EINVAL: an argument is NULL, out of range, NaN or infinite."""


class DefError(Error, ValueError):
    """EDEF: a def struct was not initialised or has an unknown size."""


class NoMemoryError(Error, MemoryError):
    """ENOMEM: out of memory, or a request above a memory limit."""


class ShapeError(Error, ValueError):
    """ESHAPE: a dimension mismatch or a buffer too small."""


class StateError(Error, RuntimeError):
    """ESTATE: a call in the wrong order (a step before reset) or on a poisoned object."""


class InputOutputError(Error, OSError):
    """EIO: the operating system refused a read or a write."""


class FormatError(Error, ValueError):
    """EFORMAT: malformed or unsupported file contents."""


class NotFoundError(Error, LookupError):
    """ENOTFOUND: an unknown id or key."""


class MissingFileError(NotFoundError, builtins.FileNotFoundError):
    """ENOTFOUND from a call that opens a file: the file does not exist."""


class UnsupportedError(Error):
    """EUNSUPPORTED: a valid request this object cannot serve (saving a built-in expert)."""


class CancelledError(Error):
    """ECANCELLED: a progress callback stopped the work."""


class NumericError(Error, ArithmeticError):
    """ENUMERIC: a numerical failure such as a diverging loss."""


class InternalError(Error, RuntimeError):
    """EINTERNAL: a bug in pidail; please report it with the message."""


_CLASS_OF_STATUS = {
    Status.ERROR: Error,
    Status.EINVAL: InvalidArgumentError,
    Status.EDEF: DefError,
    Status.ENOMEM: NoMemoryError,
    Status.ESHAPE: ShapeError,
    Status.ESTATE: StateError,
    Status.EIO: InputOutputError,
    Status.EFORMAT: FormatError,
    Status.ENOTFOUND: NotFoundError,
    Status.EUNSUPPORTED: UnsupportedError,
    Status.ECANCELLED: CancelledError,
    Status.ENUMERIC: NumericError,
    Status.EINTERNAL: InternalError,
}
_STATUS_OF_CLASS = {cls: status for status, cls in _CLASS_OF_STATUS.items()}
_STATUS_OF_CLASS[MissingFileError] = Status.ENOTFOUND


def error_for(status, message, opens_file=False):
    """The exception for a failed call's status and message."""
    try:
        status = Status(status)
    except ValueError:
        # A code newer than this package: still an Error, with the number kept in the message.
        return Error(Status.ERROR, f"{message} (status {status})")
    cls = _CLASS_OF_STATUS.get(status, Error)
    if opens_file and cls is NotFoundError:
        cls = MissingFileError
    return cls(status, message)
