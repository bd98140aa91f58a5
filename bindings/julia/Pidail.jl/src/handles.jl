# What every handle type shares: the pointer it owns, an idempotent `close`, a finalizer that frees
# what `close` did not, and the conversion that lets ccall take the handle object itself for a
# `Ptr{T}` argument (so the object, and whatever it references, stays alive for the call, and a
# closed handle is refused before C sees it).
#
# A concrete handle is a `mutable struct X <: Handle{T}` whose first field is `ptr::Ptr{T}`, T being
# the opaque C type (`pidail_dataset`, ...) from src/generated/types.jl. The type parameter does
# the rest: `free_function(T)` (src/generated/conventions.jl) is its C `_free`, and a handle passed
# where C expects another kind is a MethodError rather than a wrong pointer. The C library frees
# safely in any order and from any thread (a handle that depends on another keeps it alive), so
# finalizers need no ordering.

"""
    Handle{T}

Supertype of the handle types (`Dataset`, `Clustering`, `PruneReport`, `Env`, `VecEnv`,
`Policy`); `T` is the opaque C type whose pointer the handle owns.
"""
abstract type Handle{T} end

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
function release!(h::Handle{T}) where {T}
    p = getfield(h, :ptr)
    p == C_NULL && return nothing
    setfield!(h, :ptr, Ptr{T}(C_NULL))
    free_function(T)(p)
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

# ccall converts a handle passed for a `Ptr{T}` argument with this (and keeps the handle object
# rooted until the call returns); only a handle of that T matches.
Base.unsafe_convert(::Type{Ptr{T}}, h::Handle{T}) where {T} = handle_pointer(h)

"""
    out_ref(H) -> Ref{Ptr{T}}

The out-parameter a C `_make`/`_fit`/`_train` writes a new handle of type `H <: Handle{T}` into,
holding NULL until it does.
"""
out_ref(::Type{<:Handle{T}}) where {T} = Ref{Ptr{T}}(Ptr{T}(C_NULL))

"""Take the handle a C `_make`/`_fit`/`_train` wrote into `out`: non-NULL after success."""
function take_pointer(out::Base.RefValue{Ptr{T}}, func::Symbol) where {T}
    p = out[]
    p == C_NULL && throw(PidailError(EINTERNAL, Int32(EINTERNAL), func, string(func, " succeeded but returned NULL")))
    return p
end
