# What every handle type shares: the pointer it owns, an idempotent `close`, a finalizer that frees
# what `close` did not, and the conversion that lets ccall take the handle object itself as a
# `Ptr{Cvoid}` argument (so the object, and whatever it references, stays alive for the call, and a
# closed handle is refused before C sees it).
#
# Each concrete handle is a mutable struct whose first field is `ptr::Ptr{Cvoid}` and which defines
# `free_handle(h, pointer)` (its C `_free`). The C library frees safely in any order and from any thread
# (a handle that depends on another keeps it alive), so finalizers need no ordering.

"""Supertype of the handle types: `Dataset`, `Clustering`, `PruneReport`, `Env`, `VecEnv`, `Policy`."""
abstract type Handle end

handle_kind(h::Handle) = nameof(typeof(h))

"""
    isopen(h) -> Bool

Whether the handle still owns its pidail object (`close` has not been called).
"""
Base.isopen(h::Handle) = getfield(h, :ptr) != C_NULL

"""
    close(h)

Release the pidail object behind `h` now, instead of when the garbage collector finalizes `h`.
Closing twice is harmless; using `h` afterwards throws a `ClosedHandleError`.
"""
function Base.close(h::Handle)
    release!(h)
    return nothing
end

# Free the C object once: set the pointer to C_NULL first, so neither a second close nor the
# finalizer can free it again.
function release!(h::Handle)
    p = getfield(h, :ptr)
    p == C_NULL && return nothing
    setfield!(h, :ptr, C_NULL)
    free_handle(h, p)
    return nothing
end

"""Register the finalizer of a new handle object and return it."""
function owned(h::Handle)
    finalizer(release!, h)
    return h
end

"""The pointer of an open handle; a `ClosedHandleError` for a closed one."""
function handle_pointer(h::Handle)
    p = getfield(h, :ptr)
    p == C_NULL && throw(ClosedHandleError(handle_kind(h)))
    return p
end

# ccall converts a handle passed for a `Ptr{Cvoid}` argument with this (and keeps the handle object
# rooted until the call returns).
Base.unsafe_convert(::Type{Ptr{Cvoid}}, h::Handle) = handle_pointer(h)

"""Take the handle a C `_make`/`_fit`/`_train` wrote into `out`: non-NULL after success."""
function take_pointer(out::Base.RefValue{Ptr{Cvoid}}, func::Symbol)
    p = out[]
    p == C_NULL && throw(PidailError(EINTERNAL, Int32(EINTERNAL), func, string(func, " succeeded but returned NULL")))
    return p
end
