"""Observation and action spaces as Gymnasium describes them: Box and Discrete.

Small, dependency-free classes with Gymnasium's attribute names (``n``,
``low``, ``high``, ``shape``, ``dtype``) and methods (``contains``,
``sample``), converted to and from the C API's pidail_space. Gymnasium's own
space objects are accepted wherever a space is taken (duck-typed on ``n`` or
``low``/``high``).
"""
import operator

import numpy as np

from ._arrays import pointer
from ._cdata import sized
from ._enums import SpaceKind
from ._lib import ffi
from .errors import InvalidArgumentError


class Discrete:
    """Actions 0 .. n - 1."""

    def __init__(self, n):
        self.n = operator.index(n)
        if self.n < 1:
            raise InvalidArgumentError.here(f"Discrete(n={n}) needs n >= 1")
        self.shape = ()
        self.dtype = np.dtype(np.int64)

    def contains(self, x):
        """Whether `x` is an integer in 0 .. n - 1 (a Python or numpy integer, or a 0-d integer array)."""
        if isinstance(x, (bool, np.bool_)):
            return False
        array = np.asarray(x)
        if array.shape != () or array.dtype.kind not in "iu":
            return False
        return 0 <= int(array) < self.n

    def __contains__(self, x):
        return self.contains(x)

    def sample(self, rng=None):
        """A uniformly random action; `rng` is a numpy Generator (a fresh one when None)."""
        rng = np.random.default_rng() if rng is None else rng
        return int(rng.integers(self.n))

    def __eq__(self, other):
        return isinstance(other, Discrete) and other.n == self.n

    def __hash__(self):
        return hash(("Discrete", self.n))

    def __repr__(self):
        return f"Discrete({self.n})"


class Box:
    """`shape` float32 values, each between its `low` and `high` bound (which may be infinite)."""

    def __init__(self, low, high, shape=None, dtype=np.float32):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.broadcast(np.asarray(low), np.asarray(high)).shape
        self.shape = tuple(int(n) for n in (shape if np.iterable(shape) else (shape,)))
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        if np.any(self.low > self.high):
            raise InvalidArgumentError.here(f"Box low {self.low} exceeds high {self.high}")
        self.low.flags.writeable = False
        self.high.flags.writeable = False

    def contains(self, x):
        """Whether `x` has this shape, a numeric dtype, and lies within the bounds."""
        array = np.asarray(x)
        if array.shape != self.shape or array.dtype.kind not in "fiu":
            return False
        return bool(np.all(array >= self.low) and np.all(array <= self.high))

    def __contains__(self, x):
        return self.contains(x)

    def sample(self, rng=None):
        """A random point as Gymnasium draws one.

        Uniform where both bounds are finite, low + Exponential(1) or high -
        Exponential(1) where one is, a standard normal where neither is.
        """
        rng = np.random.default_rng() if rng is None else rng
        low = self.low.astype(np.float64)
        high = self.high.astype(np.float64)
        bounded_low, bounded_high = np.isfinite(low), np.isfinite(high)
        out = np.empty(self.shape, dtype=np.float64)
        both = bounded_low & bounded_high
        only_low = bounded_low & ~bounded_high
        only_high = ~bounded_low & bounded_high
        neither = ~bounded_low & ~bounded_high
        out[both] = rng.uniform(low[both], high[both])
        out[only_low] = low[only_low] + rng.exponential(size=only_low.sum())
        out[only_high] = high[only_high] - rng.exponential(size=only_high.sum())
        out[neither] = rng.standard_normal(size=neither.sum())
        return np.clip(out, low, high).astype(self.dtype)

    def __eq__(self, other):
        return (
            isinstance(other, Box)
            and other.shape == self.shape
            and np.array_equal(other.low, self.low)
            and np.array_equal(other.high, self.high)
        )

    def __hash__(self):
        return hash(("Box", self.shape))

    def __repr__(self):
        def bound(values):  # one number when every dimension shares it, as Gymnasium prints
            flat = values.reshape(-1)
            return repr(float(flat[0])) if flat.size and np.all(flat == flat[0]) else np.array2string(values, separator=", ")

        return f"Box({bound(self.low)}, {bound(self.high)}, {self.shape}, {self.dtype.name})"


def _bounds(values, dim, missing):
    """A copy of `dim` borrowed float bounds, or `missing` everywhere for NULL."""
    if not values:
        return np.full(dim, missing, np.float32)
    return np.frombuffer(ffi.buffer(values, 4 * dim), np.float32).copy()


def from_c(space):
    """A Box or Discrete copied from a pidail_space (its bounds are borrowed, so copied here)."""
    if space.kind == SpaceKind.DISCRETE:
        return Discrete(space.n)
    dim = int(space.dim)
    return Box(_bounds(space.low, dim, -np.inf), _bounds(space.high, dim, np.inf), (dim,))


def to_c(space, what):
    """(pidail_space pointer, buffers to keep alive while C copies it) for a Box, Discrete or Gymnasium space."""
    c_space = sized("pidail_space")
    if hasattr(space, "n") and not hasattr(space, "low"):
        start = int(getattr(space, "start", 0))
        if start != 0:
            raise InvalidArgumentError.here(f"{what}: a Discrete space starting at {start} is not supported (pidail's start at 0)")
        c_space.kind = int(SpaceKind.DISCRETE)
        c_space.n = int(space.n)
        c_space.dim = 1
        return c_space, ()
    if hasattr(space, "low") and hasattr(space, "high"):
        low = np.ascontiguousarray(np.asarray(space.low, dtype=np.float32).reshape(-1))
        high = np.ascontiguousarray(np.asarray(space.high, dtype=np.float32).reshape(-1))
        if low.shape != high.shape:
            raise InvalidArgumentError.here(f"{what}: low and high differ in shape")
        c_space.kind = int(SpaceKind.BOX)
        c_space.n = 0
        c_space.dim = low.size
        buffers = pointer(low), pointer(high)
        c_space.low, c_space.high = buffers
        return c_space, buffers
    raise TypeError(f"{what} must be a Box or Discrete space (or a Gymnasium one), not {type(space).__name__}")


def flat_size(space):
    """Floats an action of `space` takes in the C API (a discrete index is one float)."""
    return 1 if isinstance(space, Discrete) else int(np.prod(space.shape))
