# Keyword options layered over the library's defaults, and struct values built by field name. A
# wrapper asks the library for a def filled with its defaults (`defaults(T)`, through the def's
# `_def_init`), then `with_options` makes a copy with the fields the caller named: the defaults stay
# the library's, and a field the headers add keeps its default here without an edit. Plain options
# are the def's number, Bool and enum fields; struct_size, pointers and nested structs are set by
# the wrappers (progress callbacks, network and evaluation options, k-means init). Every struct the
# wrappers build is built by field name (`mirror`, `with_fields`), never by position, so a field
# added or moved in C needs no change here.

"""A value of the isbits type `T` with every byte zero (outputs and spaces start from this)."""
function zeroed(::Type{T}) where {T}
    isbitstype(T) || throw(ArgumentError("$T is not an isbits type"))
    buffer = zeros(UInt8, sizeof(T))
    value = GC.@preserve buffer unsafe_load(Ptr{T}(pointer(buffer)))
    return value
end

"""
    mirror(T; fields...) -> T

A value of the C struct mirror `T` with the named fields set (each converted to its field's type)
and every other byte zero: NULL pointers, zero numbers, enum value 0.
"""
mirror(::Type{T}; fields...) where {T} = with_fields(zeroed(T), fields)

"""
    defaults(T) -> T

The def struct `T` filled with the library's defaults by its `_def_init` (`def_init_function(T)`,
src/generated/conventions.jl), given the size of `T` as these bindings lay it out.
"""
function defaults(::Type{T}) where {T}
    init = def_init_function(T)
    def = Ref{T}()
    status = init(def, Csize_t(sizeof(T)))
    check(status, nameof(init))
    return def[]
end

"""A zeroed output struct of type `T` with `struct_size` set, in a `Ref` C writes into."""
output_ref(::Type{T}) where {T} = Ref(with_fields(zeroed(T), (struct_size = UInt32(sizeof(T)),)))

"""Convert an option's value to the field type `FT`, naming the option when that fails."""
function field_value(::Type{FT}, name::Symbol, value) where {FT}
    value isa FT && return value
    try
        if FT <: Enum && value isa Integer
            return FT(value)
        end
        return convert(FT, value)::FT
    catch err
        err isa InterruptException && rethrow()
        throw(ArgumentError(string("option `", name, "`: ", repr(value), " is not a valid ", FT)))
    end
end

"""
    with_fields(x, changes) -> typeof(x)

A copy of the immutable struct `x` with the fields named in `changes` (a NamedTuple, a Dict or
keyword pairs) replaced, each value converted to its field's type.
"""
function with_fields(x::T, changes) where {T}
    values = Any[getfield(x, i) for i in 1:fieldcount(T)]
    names = fieldnames(T)
    for (name, value) in pairs(changes)
        i = findfirst(isequal(name), names)
        i === nothing && throw(ArgumentError(string(T, " has no field `", name, "`")))
        values[i] = field_value(fieldtype(T, i), name, value)
    end
    return T(values...)::T
end

"""The names of a def's plain options: its number, Bool and enum fields other than struct_size."""
function option_names(::Type{T}) where {T}
    names = Symbol[]
    for (name, FT) in zip(fieldnames(T), fieldtypes(T))
        name === :struct_size && continue
        (FT <: Real || FT <: Enum) && push!(names, name)
    end
    return names
end

"""
    with_options(def, options, context) -> typeof(def)

`def` with the plain options in `options` (keyword pairs or a NamedTuple) applied; an unknown
name is an `ArgumentError` listing the valid ones for `context` (the function they were given to).
"""
function with_options(def::T, options, context::AbstractString) where {T}
    valid = option_names(T)
    for name in keys(options)
        if !(name in valid)
            throw(ArgumentError(string("unknown option `", name, "` for ", context, "; valid options: ",
                                       join(valid, ", "))))
        end
    end
    return with_fields(def, options)
end

"""
    network_with(network; hidden, activation) -> pidail_network_def

A network def with the hidden layer widths (`hidden`, a tuple or vector of at most as many widths
as the C array holds, 8) and the `activation` replaced where given (`nothing` keeps the library's
default).
"""
function network_with(network::pidail_network_def, hidden, activation)
    changes = Dict{Symbol,Any}()
    if hidden !== nothing
        layers = collect(hidden)
        room = length(network.hidden)
        if length(layers) > room
            throw(ArgumentError(string("hidden has ", length(layers), " layers; pidail networks have at most ", room)))
        end
        changes[:hidden] = ntuple(i -> i <= length(layers) ? Int32(layers[i]) : Int32(0), room)
        changes[:n_hidden] = length(layers)
    end
    if activation !== nothing
        changes[:activation] = activation
    end
    return with_fields(network, changes)
end
