"""numpy on both sides of the boundary: borrowed read-only views and caller arrays passed in.

Borrowed views: memory a C handle owns becomes a numpy array on the same bytes
(``ffi.buffer`` + ``np.frombuffer``, through a read-only memoryview so that
numpy refuses to make it writable). The buffer is taken over a cdata made by
``ffi.gc`` whose destructor holds the handle: the array, and every view of it,
keeps the C memory alive whatever is freed first, and the destructor lets go
of the handle when the last of them is gone.

Caller arrays: passed as they are when their dtype and layout already suit C
(``ffi.from_buffer``, no copy), converted (one copy) otherwise.
"""
import numpy as np

from ._lib import ffi
from .errors import InvalidArgumentError, ShapeError

# The C element type of each numpy dtype the API exchanges (bool arrays travel as uint8 views).
_C_TYPES = {
    np.dtype(np.float32): "float",
    np.dtype(np.float64): "double",
    np.dtype(np.int32): "int32_t",
    np.dtype(np.int64): "int64_t",
    np.dtype(np.uint8): "uint8_t",
}


class Borrowed:
    """Holds a C handle while numpy looks at memory it owns; `tokens` sets of a handle count these."""

    __slots__ = ("owner", "__weakref__")

    def __init__(self, owner):
        self.owner = owner

    def release(self, _pointer):
        """ffi.gc's destructor: the last array over the memory is gone."""
        self.owner = None


def borrow(owner, pointer, shape, dtype, tokens=None):
    """A read-only array over the cdata `pointer` that keeps `owner` alive; `tokens` (a WeakSet) learns of it."""
    shape = tuple(int(n) for n in shape)
    dtype = np.dtype(dtype)
    if not pointer or any(n == 0 for n in shape):
        empty = np.zeros(shape, dtype)
        empty.flags.writeable = False
        return empty
    token = Borrowed(owner)
    if tokens is not None:
        tokens.add(token)
    anchor = ffi.gc(pointer, token.release)
    memory = memoryview(ffi.buffer(anchor, dtype.itemsize * int(np.prod(shape)))).toreadonly()
    return np.frombuffer(memory, dtype).reshape(shape)


def pointer(array):
    """A typed C pointer into a C-contiguous `array` (from contiguous(), vector() or np.empty), no copy.

    Typed, so that cffi refuses an array of the wrong dtype for a parameter
    instead of passing its bytes. The caller keeps `array` alive during the call.
    """
    return ffi.from_buffer(f"{_C_TYPES[array.dtype]}[]", array)


def contiguous(value, dtype, name):
    """`value` as a C-contiguous array of `dtype`: the same object when it already is one."""
    array = np.asarray(value)
    if array.dtype == np.dtype(dtype) and array.flags.c_contiguous and array.flags.aligned:
        return array
    return np.ascontiguousarray(array, dtype=dtype)


def integers(value, dtype, name):
    """An integer array of `dtype`, refusing floats and values the type cannot hold."""
    array = np.asarray(value)
    if array.dtype.kind not in "iub":
        raise InvalidArgumentError.here(f"{name} must hold integers, not {array.dtype}")
    info = np.iinfo(dtype)
    if array.size and array.dtype != np.dtype(dtype) and array.dtype.kind != "b":
        low, high = array.min(), array.max()
        if low < info.min or high > info.max:
            bad = low if low < info.min else high
            raise InvalidArgumentError.here(f"{name} holds {bad}, outside {np.dtype(dtype).name}'s range")
    return contiguous(array, dtype, name)


def flags(value, name):
    """0/1 flags as uint8; a bool array passes without a copy (the same bytes)."""
    array = np.asarray(value)
    if array.dtype == np.bool_:
        return np.ascontiguousarray(array).view(np.uint8)
    return integers(array, np.uint8, name)


def _element_stride(byte_stride, length, other_extent):
    """A stride in elements, or None when the byte stride cannot be passed as one."""
    if length == 1:
        return max(other_extent, 1)  # one row or column: any positive stride describes it
    if byte_stride <= 0 or byte_stride % 4:
        return None
    return byte_stride // 4


def matrix(value, name):
    """(pidail_matrix_view pointer, array to keep alive) for a 2-D float32-compatible array.

    float32 arrays in C order, Fortran order or any positive-strided view pass
    without a copy, their numpy strides becoming element strides; other dtypes,
    negative or zero strides and unaligned data are copied once into C order.
    """
    array = np.asarray(value)
    if array.ndim != 2:
        raise ShapeError.here(f"{name} must be a 2-D array (points x features), got shape {array.shape}")
    if array.dtype != np.dtype(np.float32):
        array = np.ascontiguousarray(array, dtype=np.float32)
    rows, cols = array.shape
    row_stride = _element_stride(array.strides[0], rows, cols)
    col_stride = _element_stride(array.strides[1], cols, 1)
    if row_stride is None or col_stride is None or not array.flags.aligned:
        array = np.ascontiguousarray(array)
        row_stride, col_stride = max(cols, 1), 1
    # A strided view is no contiguous buffer, so ffi.from_buffer cannot take it: its first
    # element's address is cast instead, and the caller keeps `array` alive during the call.
    data = ffi.cast("float *", array.__array_interface__["data"][0])
    fields = {"data": data, "rows": rows, "cols": cols, "row_stride": row_stride, "col_stride": col_stride}
    view = ffi.new("pidail_matrix_view *", fields)
    return view, array


def vector(value, dtype, length, name):
    """A C-contiguous 1-D array of exactly `length` values (any array of that many elements)."""
    array = contiguous(value, dtype, name).reshape(-1)
    if array.size != length:
        raise ShapeError.here(f"{name} has {array.size} values, expected {length}")
    return array
