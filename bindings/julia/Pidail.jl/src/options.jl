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

# Fields are found by name in the struct itself or, when it has none of that name, in the structs
# nested in it (a learner def's `network` and `eval` today; the headers may group more options
# into nested structs later), where the name must be found exactly once. So a field that C moves
# into a nested struct is still reached by the same name, without an edit here.

"""Whether `FT` is a C struct mirror nested by value (not a number, enum, pointer or fixed array)."""
is_nested(::Type{FT}) where {FT} = Base.isstructtype(FT) && isbitstype(FT) && fieldcount(FT) > 0 && !(FT <: Tuple)

"""The field indices leading from `T` to its field `name`, looked for in `T`, then in the structs
nested in it; `nothing` when there is none, an `ArgumentError` when several nested ones have it."""
function field_path(::Type{T}, name::Symbol) where {T}
    i = findfirst(isequal(name), fieldnames(T))
    i === nothing || return [i]
    found = Vector{Int}[]
    for (j, FT) in enumerate(fieldtypes(T))
        if is_nested(FT)
            inner = field_path(FT, name)
            inner === nothing || push!(found, vcat(j, inner))
        end
    end
    if length(found) > 1
        throw(ArgumentError(string(T, " has `", name, "` in several nested structs (",
                                   join([path_text(T, path) for path in found], ", "), ")")))
    end
    return isempty(found) ? nothing : found[1]
end

"""`a.b.c` for the field at `path` of `T`, for messages."""
function path_text(::Type{T}, path) where {T}
    names, S = Symbol[], T
    for i in path
        push!(names, fieldname(S, i))
        S = fieldtype(S, i)
    end
    return join(names, ".")
end

"""The value of the field `name` of `x`, or of a struct nested in it (see `field_path`)."""
function get_field(x::T, name::Symbol) where {T}
    path = field_path(T, name)
    path === nothing && throw(ArgumentError(string(T, " has no field `", name, "`")))
    value = x
    for i in path
        value = getfield(value, i)
    end
    return value
end

"""
    with_fields(x, changes) -> typeof(x)

A copy of the immutable struct `x` with the fields named in `changes` (a NamedTuple, a Dict or
keyword pairs) replaced, each value converted to its field's type; a name that is not a field
of `x` itself is set in the nested struct that has it (see `field_path`).
"""
function with_fields(x::T, changes) where {T}
    for (name, value) in pairs(changes)
        path = field_path(T, name)
        path === nothing && throw(ArgumentError(string(T, " has no field `", name, "`")))
        x = with_path(x, path, name, value)
    end
    return x
end

"""A copy of `x` with the field at `path` (indices, outermost first) set to `value`."""
function with_path(x::T, path, name::Symbol, value) where {T}
    values = Any[getfield(x, i) for i in 1:fieldcount(T)]
    i = path[1]
    if length(path) == 1
        values[i] = field_value(fieldtype(T, i), name, value)
    else
        values[i] = with_path(values[i], path[2:end], name, value)
    end
    return T(values...)::T
end

"""Nested defs the wrappers set through keywords of their own (`hidden` and `activation`,
`eval_env` and `eval_*`; PPO's `policy_hidden`, `value_hidden`, ...), whose fields are therefore
not options themselves."""
const SPELLED_OUT = (:network, :eval, :policy_network, :value_network)

"""The names of a def's plain options: its number, Bool and enum fields other than struct_size,
and those of the defs nested in it (except `SPELLED_OUT`), each name once."""
function option_names(::Type{T}) where {T}
    names = Symbol[]
    for (name, FT) in zip(fieldnames(T), fieldtypes(T))
        name === :struct_size && continue
        if FT <: Real || FT <: Enum
            push!(names, name)
        elseif is_nested(FT) && !(name in SPELLED_OUT)
            append!(names, option_names(FT))
        end
    end
    return unique(names)
end

# Keyword names kept across a C rename: pidail 0.2 moved the off-policy learners' `target_update`
# and `target_tau` into `off_policy.target` as `update_every` and `tau`. A def with the new field
# (and no field of the old name) takes either name.
"""Option names the bindings keep for a field C renamed: old name => the field's name now."""
const OPTION_ALIASES = (target_update = :update_every, target_tau = :tau)

"""The aliases (`OPTION_ALIASES`) that apply to the def type `T`: old name => field name."""
function option_aliases(::Type{T}) where {T}
    names = option_names(T)
    return [old => field for (old, field) in pairs(OPTION_ALIASES) if field in names && !(old in names)]
end

"""
    removed_option(T, name) -> Union{Nothing,String}

Why the option `name` of an earlier pidail is no longer one of def `T`'s, naming what replaces it
(methods beside the wrappers that build `T`, e.g. pruning.jl's for `percentile`); `nothing` for
a name that never was an option.
"""
removed_option(::Type, ::Symbol) = nothing

"""
    with_options(def, options, context) -> typeof(def)

`def` with the plain options in `options` (keyword pairs or a NamedTuple) applied; a removed
option is an `ArgumentError` naming its replacements (`removed_option`), an unknown name one
listing the valid ones for `context` (the function they were given to). Old names of renamed
fields (`OPTION_ALIASES`) are accepted.
"""
function with_options(def::T, options, context::AbstractString) where {T}
    valid = option_names(T)
    aliases = option_aliases(T)
    changes = Dict{Symbol,Any}()
    for (name, value) in pairs(options)
        if !(name in valid)
            why = removed_option(T, name)
            if why !== nothing
                throw(ArgumentError(string("option `", name, "` for ", context, ": ", why)))
            end
            i = findfirst(a -> a.first === name, aliases)
            if i === nothing
                throw(ArgumentError(string("unknown option `", name, "` for ", context, "; valid options: ",
                                           join(vcat(valid, first.(aliases)), ", "))))
            end
            name = aliases[i].second
        end
        if haskey(changes, name)
            throw(ArgumentError(string("option `", name, "` for ", context, " is given twice (under its old name too)")))
        end
        changes[name] = value
    end
    return with_fields(def, changes)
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
