# Observation and action spaces as Gymnasium describes them, and their C form (`pidail_space`).

"""Supertype of [`Discrete`](@ref) and [`Box`](@ref)."""
abstract type Space end

"""
    Discrete(n)

A discrete space: the actions `0:n-1` (values, as in Gymnasium; an environment's step takes one).
"""
struct Discrete <: Space
    n::Int
end

"""
    Box(low, high)
    Box(dim)                 # unbounded: -Inf .. Inf in every dimension

A box of `length(low)` Float32 values, each between its `low` and `high` bound (which may be
infinite).
"""
struct Box <: Space
    low::Vector{Float32}
    high::Vector{Float32}
    function Box(low::AbstractVector{<:Real}, high::AbstractVector{<:Real})
        if length(low) != length(high)
            throw(DimensionMismatch(string("low has ", length(low), " bounds but high has ", length(high))))
        end
        return new(Vector{Float32}(low), Vector{Float32}(high))
    end
end

Box(dim::Integer) = Box(fill(-Inf32, dim), fill(Inf32, dim))

Base.:(==)(a::Box, b::Box) = a.low == b.low && a.high == b.high
Base.hash(b::Box, h::UInt) = hash(b.high, hash(b.low, hash(:Box, h)))

Base.show(io::IO, s::Discrete) = print(io, "Discrete(", s.n, ")")
Base.show(io::IO, s::Box) = print(io, "Box(", length(s.low), " values)")

"""Floats a value of the space takes in pidail's float form: 1 for a discrete action, else dim."""
space_size(::Discrete) = 1
space_size(s::Box) = length(s.low)

"""A Julia space from a C one; the bounds are copied (C's are borrowed from their handle)."""
function space_from_c(s::pidail_space)
    if s.kind == SPACE_DISCRETE
        return Discrete(Int(s.n))
    end
    dim = Int(s.dim)
    low = Float32[unsafe_load(s.low, i) for i in 1:dim]
    high = Float32[unsafe_load(s.high, i) for i in 1:dim]
    return Box(low, high)
end

"""
The C form of a space. A box's bounds point into its vectors: keep them alive (`space_roots`)
while C reads them; pidail copies them when the host environment or policy is created.
"""
space_to_c(s::Discrete) = mirror(pidail_space; struct_size = sizeof(pidail_space), kind = SPACE_DISCRETE, n = s.n, dim = 1)

function space_to_c(s::Box)
    return mirror(pidail_space; struct_size = sizeof(pidail_space), kind = SPACE_BOX, dim = length(s.low),
                  low = pointer(s.low), high = pointer(s.high))
end

"""The Julia arrays a space's C form points into, to keep alive with `GC.@preserve`."""
space_roots(::Discrete) = Vector{Float32}[]
space_roots(s::Box) = Vector{Float32}[s.low, s.high]
