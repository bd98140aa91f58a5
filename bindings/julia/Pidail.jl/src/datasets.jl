# Demonstration datasets: episodes of transitions, stored by column in C.
#
# Reading columns: the accessors (`observations`, `actions`, ...) return copies, which stay valid
# whatever happens to the dataset — the safe default. `borrow` returns the C memory itself without
# a copy, wrapped in a `BorrowedArray` that keeps the Dataset alive and refuses to be read once
# the dataset was changed (`add_episode!`, `append!`) or closed, when that memory is gone.

"""
    Dataset(obs_dim, kind::ActionKind, action_dim_or_count)

An empty dataset of transitions with `obs_dim` observation values and discrete actions
(`ACTION_DISCRETE`, `action_dim_or_count` actions `0:n-1`) or continuous ones
(`ACTION_CONTINUOUS`, action vectors of that length). Fill it with [`add_episode!`](@ref), or get
one from [`collect_demonstrations`](@ref) or [`load_dataset`](@ref).

`length(ds)` is the number of transitions. Column accessors copy: [`observations`](@ref),
[`next_observations`](@ref), [`actions`](@ref), [`rewards`](@ref), [`terminated`](@ref),
[`truncated`](@ref), [`episode_ids`](@ref), [`time_steps`](@ref), [`demonstrator_ids`](@ref),
[`deviated`](@ref); [`borrow`](@ref) reads without copying.
"""
mutable struct Dataset <: Handle{pidail_dataset}
    ptr::Ptr{pidail_dataset}
    generation::Int   # counts changes, so borrowed columns can tell their memory is gone
    Dataset(ptr::Ptr{pidail_dataset}) = owned(new(ptr, 0))
end

function Dataset(obs_dim::Integer, kind::ActionKind, action_dim_or_count::Integer)
    out = out_ref(Dataset)
    status = pidail_dataset_create(out, Int32(obs_dim), Int32(kind), Int32(action_dim_or_count))
    check(status, :pidail_dataset_create)
    return Dataset(take_pointer(out, :pidail_dataset_create))
end

"""The C view of `ds`. Its pointers are valid while `ds` is unchanged and alive: callers that
follow them hold `ds` with `GC.@preserve`."""
function view_of(ds::Dataset)
    out = output_ref(pidail_dataset_view)
    status = pidail_dataset_view_get(ds, out)
    check(status, :pidail_dataset_view_get)
    return out[]
end

"""
    add_episode!(ds, obs, actions, rewards; terminated, demonstrator = 0, deviated = nothing) -> ds

Append one episode of `T = length(rewards)` transitions: `obs` is `T+1` by `obs_dim` (s_0 .. s_T,
one observation per row), `actions` holds `T` action values `0:n-1` (discrete) or is `T` by
`action_dim` (continuous), `terminated` says whether s_T is terminal (else the episode was cut
short), `demonstrator` who acted, and `deviated` optional ground-truth flags (`T` Bools). Every
value is checked by pidail before anything is stored.
"""
function add_episode!(ds::Dataset, obs::AbstractMatrix, actions::AbstractVecOrMat, rewards::AbstractVector;
                      terminated::Bool, demonstrator::Integer = 0, deviated = nothing)
    v = view_of(ds)
    steps = length(rewards)
    # pidail reads these arrays through bare pointers: their lengths are checked here.
    if size(obs) != (steps + 1, Int(v.obs_dim))
        throw(DimensionMismatch(string("obs is ", size(obs), "; an episode of ", steps,
                                       " steps needs ", (steps + 1, Int(v.obs_dim)))))
    end
    if v.kind == ACTION_DISCRETE
        if !(actions isa AbstractVector) || length(actions) != steps
            throw(DimensionMismatch(string("actions has size ", size(actions), "; expected ", steps, " action values")))
        end
        action_data = Vector{Int32}(actions)
    else
        expected = (steps, Int(v.action_dim))
        if actions isa AbstractVector && v.action_dim == 1 && length(actions) == steps
            action_data = Vector{Float32}(actions)
        elseif size(actions) == expected
            action_data = row_major(actions)
        else
            throw(DimensionMismatch(string("actions has size ", size(actions), "; expected ", expected)))
        end
    end
    if deviated !== nothing && length(deviated) != steps
        throw(DimensionMismatch(string("deviated has ", length(deviated), " flags; expected ", steps)))
    end
    obs_data = row_major(obs)
    reward_data = Vector{Float32}(rewards)
    flags = deviated === nothing ? C_NULL : UInt8[UInt8(d) for d in deviated]   # pidail checks they are 0 or 1
    status = pidail_dataset_add_episode(ds, Int64(steps), obs_data, action_data, reward_data, terminated,
                                        Int32(demonstrator), flags)
    check(status, :pidail_dataset_add_episode)
    ds.generation += 1
    return ds
end

"""`length(ds)`: the number of transitions."""
Base.length(ds::Dataset) = Int(view_of(ds).size)

"""
    episode_count(ds) -> Int

The number of distinct episodes.
"""
episode_count(ds::Dataset) = Int(view_of(ds).episode_count)

"""
    observation_dim(x) -> Int

Values per observation of a `Dataset`, `Policy`, `Env` or `VecEnv`.
"""
observation_dim(ds::Dataset) = Int(view_of(ds).obs_dim)

"""
    action_kind(ds) -> ActionKind

`ACTION_DISCRETE` or `ACTION_CONTINUOUS`.
"""
action_kind(ds::Dataset) = view_of(ds).kind

"""
    action_dim(ds) -> Int

Floats per action: 1 for discrete actions, else the action vector's length.
"""
action_dim(ds::Dataset) = Int(view_of(ds).action_dim)

"""
    action_count(ds) -> Int

The number of discrete actions; 0 for continuous ones.
"""
action_count(ds::Dataset) = Int(view_of(ds).action_count)

copy_vector(p::Ptr{T}, n::Integer) where {T} = n == 0 ? T[] : copy(unsafe_wrap(Array, p, Int(n)))
copy_flags(p::Ptr{UInt8}, n::Integer) = n == 0 ? Bool[] : Bool[x != 0x00 for x in unsafe_wrap(Array, p, Int(n))]

"""
    observations(ds) -> Matrix{Float32}

A copy of the observations s_t, one transition per row (`length(ds)` by `observation_dim(ds)`).
"""
function observations(ds::Dataset)
    m = GC.@preserve ds begin
        v = view_of(ds)
        copy_row_major(v.obs, v.size, v.obs_dim)
    end
    return m
end

"""
    next_observations(ds) -> Matrix{Float32}

A copy of the observations s_{t+1}, one transition per row.
"""
function next_observations(ds::Dataset)
    m = GC.@preserve ds begin
        v = view_of(ds)
        copy_row_major(v.next_obs, v.size, v.obs_dim)
    end
    return m
end

"""
    actions(ds) -> Vector{Int32} or Matrix{Float32}

A copy of the actions: their values `0:n-1` for a discrete dataset, or one action vector per row
for a continuous one.
"""
function actions(ds::Dataset)
    a = GC.@preserve ds begin
        v = view_of(ds)
        if v.kind == ACTION_DISCRETE
            copy_vector(v.discrete_actions, v.size)
        else
            copy_row_major(v.continuous_actions, v.size, v.action_dim)
        end
    end
    return a
end

"""
    rewards(ds) -> Vector{Float32}

A copy of the rewards, r_t received after a_t.
"""
function rewards(ds::Dataset)
    r = GC.@preserve ds begin
        v = view_of(ds)
        copy_vector(v.rewards, v.size)
    end
    return r
end

"""
    terminated(ds) -> Vector{Bool}

Whether s_{t+1} is terminal, per transition.
"""
function terminated(ds::Dataset)
    f = GC.@preserve ds begin
        v = view_of(ds)
        copy_flags(v.terminated, v.size)
    end
    return f
end

"""
    truncated(ds) -> Vector{Bool}

Whether the episode was cut short after this transition.
"""
function truncated(ds::Dataset)
    f = GC.@preserve ds begin
        v = view_of(ds)
        copy_flags(v.truncated, v.size)
    end
    return f
end

"""
    episode_ids(ds) -> Vector{Int64}

The episode id of each transition, as recorded (ids, not indices: the first episode's is 0, and
selecting keeps ids, so gaps may appear).
"""
function episode_ids(ds::Dataset)
    e = GC.@preserve ds begin
        v = view_of(ds)
        copy_vector(v.episode, v.size)
    end
    return e
end

"""
    time_steps(ds) -> Vector{Int64}

t, the time step of each transition within its episode (0 for an episode's first).
"""
function time_steps(ds::Dataset)
    t = GC.@preserve ds begin
        v = view_of(ds)
        copy_vector(v.step, v.size)
    end
    return t
end

"""
    demonstrator_ids(ds) -> Vector{Int32}

The id of the demonstrator who acted, per transition.
"""
function demonstrator_ids(ds::Dataset)
    d = GC.@preserve ds begin
        v = view_of(ds)
        copy_vector(v.demonstrator, v.size)
    end
    return d
end

"""
    deviated(ds) -> Union{Vector{Bool},Nothing}

The ground-truth flags (whether a_t deviated from the clean expert's action), or `nothing` when
the dataset has none. An empty dataset gives `Bool[]`.
"""
function deviated(ds::Dataset)
    f = GC.@preserve ds begin
        v = view_of(ds)
        if v.size > 0 && v.deviated == C_NULL
            nothing
        else
            copy_flags(v.deviated, v.size)
        end
    end
    return f
end

"""
    BorrowedArray{T,N} <: AbstractArray{T,N}

A dataset column read in place (see [`borrow`](@ref)): indexing reads pidail's memory directly.
It keeps its Dataset alive, and throws once that dataset was changed or closed.
"""
struct BorrowedArray{T,N} <: AbstractArray{T,N}
    data::Array{T,N}
    owner::Dataset
    generation::Int
end

Base.size(a::BorrowedArray) = size(a.data)
Base.IndexStyle(::Type{<:BorrowedArray}) = IndexLinear()

function Base.getindex(a::BorrowedArray, i::Int)
    check_borrowed(a)
    return a.data[i]
end

function check_borrowed(a::BorrowedArray)
    isopen(a.owner) || throw(ClosedHandleError(:Dataset))
    if a.owner.generation != a.generation
        throw(InvalidStateException("the dataset changed after this column was borrowed: borrow it again", :stale))
    end
    return nothing
end

function borrowed(ds::Dataset, p::Ptr{T}, dims::Tuple) where {T}
    data = prod(dims) == 0 ? Array{T}(undef, dims) : unsafe_wrap(Array, p, dims)
    return BorrowedArray(data, ds, ds.generation)
end

"""
    borrow(ds, column) -> AbstractArray

A column of `ds` without a copy. `column` is one of `:obs`, `:next_obs` (matrices, one transition
per row, as `transpose` of the row-major C storage), `:actions` (discrete values, or a matrix for
continuous actions), `:rewards`, `:terminated`, `:truncated`, `:deviated` (flags as `UInt8` 0/1;
`:deviated` is `nothing` without flags), `:episode`, `:step`, `:demonstrator`. The array keeps
`ds` alive; reading it after `ds` was changed or closed throws.
"""
function borrow(ds::Dataset, column::Symbol)
    v = view_of(ds)
    n = Int(v.size)
    d = Int(v.obs_dim)
    if column === :obs
        return transpose(borrowed(ds, v.obs, (d, n)))
    elseif column === :next_obs
        return transpose(borrowed(ds, v.next_obs, (d, n)))
    elseif column === :actions
        if v.kind == ACTION_DISCRETE
            return borrowed(ds, v.discrete_actions, (n,))
        end
        return transpose(borrowed(ds, v.continuous_actions, (Int(v.action_dim), n)))
    elseif column === :rewards
        return borrowed(ds, v.rewards, (n,))
    elseif column === :terminated
        return borrowed(ds, v.terminated, (n,))
    elseif column === :truncated
        return borrowed(ds, v.truncated, (n,))
    elseif column === :deviated
        (n > 0 && v.deviated == C_NULL) && return nothing
        return borrowed(ds, v.deviated, (n,))
    elseif column === :episode
        return borrowed(ds, v.episode, (n,))
    elseif column === :step
        return borrowed(ds, v.step, (n,))
    elseif column === :demonstrator
        return borrowed(ds, v.demonstrator, (n,))
    end
    throw(ArgumentError(string("no column :", column, "; the columns are :obs, :next_obs, :actions, ",
                               ":rewards, :terminated, :truncated, :deviated, :episode, :step, :demonstrator")))
end

"""
    select_transitions(ds, keep::AbstractVector{Bool}) -> Dataset
    ds[keep]

A new dataset of the transitions whose `keep` flag is true, in order; `length(keep)` must equal
`length(ds)`. Episode ids and steps are kept as they were, so learners see where gaps are.
"""
function select_transitions(ds::Dataset, keep::AbstractVector{Bool})
    flags = UInt8[k ? 0x01 : 0x00 for k in keep]
    out = out_ref(Dataset)
    status = pidail_dataset_select(ds, flags, Csize_t(length(flags)), out)
    check(status, :pidail_dataset_select)
    return Dataset(take_pointer(out, :pidail_dataset_select))
end

Base.getindex(ds::Dataset, keep::AbstractVector{Bool}) = select_transitions(ds, keep)

"""
    append!(dst::Dataset, src::Dataset) -> dst

Append every transition of `src` to `dst` (same observation length and actions; both or neither
with deviated flags); `src`'s episode ids are shifted past `dst`'s.
"""
function Base.append!(dst::Dataset, src::Dataset)
    status = pidail_dataset_append(dst, src)
    check(status, :pidail_dataset_append)
    dst.generation += 1
    return dst
end

"""
    save_dataset(ds, path)

Write `ds` as pidail's `.npz` (numpy reads it), atomically: a failed save leaves any file at
`path` as it was.
"""
function save_dataset(ds::Dataset, path::AbstractString)
    status = pidail_dataset_save(ds, path)
    check(status, :pidail_dataset_save)
    return nothing
end

"""
    load_dataset(path; format = FORMAT_AUTO, memory_limit = 0, max_episode_steps = 0) -> Dataset

Load a pidail `.npz`, a Minari HDF5 dataset or a D4RL HDF5 file. `memory_limit` caps the bytes
the arrays may take (0: half the machine's memory); `max_episode_steps` ends D4RL episodes
without timeouts after that many steps. A missing file throws a `PidailError` with `ENOTFOUND`.
"""
function load_dataset(path::AbstractString; options...)
    out = out_ref(Dataset)
    # No options: NULL, the library's defaults.
    def = isempty(options) ? C_NULL : Ref(with_options(defaults(pidail_dataset_load_def), options, "load_dataset"))
    status = pidail_dataset_load(path, def, out)
    check(status, :pidail_dataset_load)
    return Dataset(take_pointer(out, :pidail_dataset_load))
end

function Base.show(io::IO, ds::Dataset)
    if !isopen(ds)
        print(io, "Dataset(closed)")
        return nothing
    end
    v = view_of(ds)
    actions_text = v.kind == ACTION_DISCRETE ? string(v.action_count, " discrete actions") :
                   string("continuous actions of ", v.action_dim)
    print(io, "Dataset(", v.size, " transitions in ", v.episode_count, " episodes, observations of ",
          v.obs_dim, ", ", actions_text, ")")
    return nothing
end
