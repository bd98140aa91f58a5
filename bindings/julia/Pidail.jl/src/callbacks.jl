# Julia code that C calls: progress callbacks, host-defined environments and host-defined policies.
#
# Each C function pointer is a `@cfunction` of a top-level trampoline (not a closure, which not
# every platform supports); the Julia state it needs travels as C's `user_data`: the address of a
# mutable "box" (`pointer_from_objref`) that a Julia object keeps alive for as long as C may call —
# the progress box for the duration of the ccall (`GC.@preserve`), an environment's or policy's box
# in its handle until the C object is freed (whose destroy callback then drops the closures).
#
# A Julia exception must never unwind through C frames. Every trampoline catches everything,
# stores the exception in its box and returns a failure status (a progress callback returns
# "stop"); after the ccall returns, the wrapper rethrows the stored exception (`rethrow_pending`)
# before looking at the status, so the caller sees their own error, not the library's report of it.
#
# pidail calls these on the thread that made the ccall (never from its worker threads), which is
# what Julia requires of a `@cfunction` on Julia 1.6 .. 1.8.

"""What a callback box shares: the first exception a callback threw, not yet rethrown."""
abstract type CallbackState end

"""The state of a progress callback: the Julia function and a pending exception."""
mutable struct ProgressBox <: CallbackState
    f::Any
    error::Any
end

"""
    Progress

What a long call reports to a `progress` callback: `stage` ("kmeans", "kmeans_seeding", "bc", "dqfd", "prune",
"sac", "sqil_sac", "experiment", ...), `done` and `total` units (`total` 0 when unknown), `metrics`,
name => value pairs such as `"loss" => 0.31`, and `policy`: in a learner's report that carries
"eval_return", the policy just evaluated, as a [`Policy`](@ref) of its own (a second handle on it,
`pidail_policy_clone`), so it stays valid after the callback and the call (act with it, evaluate it,
save it as a checkpoint of the run); `nothing` in every other report. Return `false` from the
callback to stop the work (the call then throws a `PidailError` with status `ECANCELLED`); any other
value continues. The record is a copy: keep it as long as you like.
"""
struct Progress
    stage::String
    done::Int64
    total::Int64
    metrics::Vector{Pair{String,Float64}}
    policy::Union{Nothing,Handle{pidail_policy}}   # a Policy (policies.jl comes after this file)
end

Progress(stage, done, total, metrics) = Progress(stage, done, total, metrics, nothing)

progress_box(::Nothing) = nothing
progress_box(f) = ProgressBox(f, nothing)

"""The C progress function for a box (C_NULL without one)."""
progress_c_function(::Nothing) = C_NULL
progress_c_function(::ProgressBox) = @cfunction(progress_trampoline, Int32, (Ptr{pidail_progress}, Ptr{Cvoid}))

"""The `user_data` of a box: its address (C_NULL without one). Keep the box alive while C may call."""
box_pointer(::Nothing) = C_NULL
box_pointer(box::CallbackState) = pointer_from_objref(box)

"""The report C passes, its fields past `struct_size` zero: a library older than a field (the
policy, added after 0.2) reports a shorter struct, and the bytes after it are not the report's."""
function read_progress(progress::Ptr{pidail_progress})
    size = Int(unsafe_load(Ptr{UInt32}(progress)))
    size >= sizeof(pidail_progress) && return unsafe_load(progress)
    buffer = zeros(UInt8, sizeof(pidail_progress))
    p = GC.@preserve buffer begin
        unsafe_copyto!(pointer(buffer), Ptr{UInt8}(progress), size)
        unsafe_load(Ptr{pidail_progress}(pointer(buffer)))
    end
    return p
end

function progress_trampoline(progress::Ptr{pidail_progress}, user_data::Ptr{Cvoid})::Int32
    box = unsafe_pointer_to_objref(user_data)::ProgressBox
    try
        p = read_progress(progress)
        metrics = Vector{Pair{String,Float64}}(undef, Int(p.n_metrics))
        for i in 1:Int(p.n_metrics)
            name = unsafe_string(unsafe_load(p.metric_names, i))
            metrics[i] = name => unsafe_load(p.metric_values, i)
        end
        stage = p.stage == C_NULL ? "" : unsafe_string(p.stage)
        answer = box.f(Progress(stage, p.done, p.total, metrics, kept_policy(p.policy)))
        return answer === false ? Int32(1) : Int32(0)
    catch err
        remember!(box, err)
        return Int32(1)
    end
end

"""Keep the first exception a callback threw (later ones are usually its consequences)."""
function remember!(box::CallbackState, err)
    if box.error === nothing
        box.error = err
    end
    return nothing
end

# The status a failed host callback returns: a PidailError's own code, else PIDAIL_ERROR.
function callback_failed!(box::CallbackState, err)::Int32
    remember!(box, err)
    if err isa PidailError && err.code < 0
        return err.code
    end
    return Int32(ERROR)
end

callback_state(::Any) = nothing
callback_state(box::CallbackState) = box

"""
    rethrow_pending(sources...)

Throw the exception a callback of one of `sources` (boxes, or handles with host callbacks) stored
during the last ccall, clearing it; do nothing when none did.
"""
function rethrow_pending(sources...)
    for source in sources
        box = callback_state(source)
        box === nothing && continue
        err = box.error
        if err !== nothing
            box.error = nothing
            throw(err)
        end
    end
    return nothing
end

# ---- host-defined environments -------------------------------------------------------------

"""The state behind a host environment: its Julia `reset` and `step` functions and spaces."""
mutable struct HostEnvBox <: CallbackState
    reset::Any
    step::Any
    obs_dim::Int
    action_space::Space
    error::Any
    destroyed::Bool
end

host_env_reset_c() = @cfunction(host_env_reset, Int32, (Ptr{Cvoid}, UInt64, Ptr{Float32}))
host_env_step_c() = @cfunction(host_env_step, Int32, (Ptr{Cvoid}, Ptr{Float32}, Ptr{Float32}, Ptr{pidail_step_result}))
host_env_destroy_c() = @cfunction(host_env_destroy, Cvoid, (Ptr{Cvoid},))

function host_env_reset(user_data::Ptr{Cvoid}, seed::UInt64, obs_out::Ptr{Float32})::Int32
    box = unsafe_pointer_to_objref(user_data)::HostEnvBox
    try
        obs = box.reset(seed == SEED_NONE ? nothing : seed)
        store_floats!(obs_out, obs, box.obs_dim, "the reset function's observation")
        return Int32(OK)
    catch err
        return callback_failed!(box, err)
    end
end

function host_env_step(user_data::Ptr{Cvoid}, action::Ptr{Float32}, obs_out::Ptr{Float32},
                       out::Ptr{pidail_step_result})::Int32
    box = unsafe_pointer_to_objref(user_data)::HostEnvBox
    try
        a = load_action(action, box.action_space)
        # (obs, reward, terminated, truncated); a fifth element (Gymnasium's info) is ignored.
        obs, reward, terminated, truncated = box.step(a)
        store_floats!(obs_out, obs, box.obs_dim, "the step function's observation")
        store_step_result!(out, reward, terminated, truncated)
        return Int32(OK)
    catch err
        return callback_failed!(box, err)
    end
end

# Called by pidail_env_free (from `close` or the finalizer): drop the closures; the box itself
# goes with the Env object. Allocates nothing and cannot fail, as finalizers require.
function host_env_destroy(user_data::Ptr{Cvoid})::Cvoid
    try
        box = unsafe_pointer_to_objref(user_data)::HostEnvBox
        box.destroyed = true
        box.reset = nothing
        box.step = nothing
    catch
    end
    return nothing
end

# ---- host-defined policies -------------------------------------------------------------------

"""The state behind a host policy: its Julia function from observation to action."""
mutable struct HostPolicyBox <: CallbackState
    act::Any
    obs_dim::Int
    action_space::Space
    error::Any
    destroyed::Bool
end

host_policy_act_c() = @cfunction(host_policy_act, Int32, (Ptr{Cvoid}, Ptr{Float32}, Ptr{Float32}))
host_policy_destroy_c() = @cfunction(host_policy_destroy, Cvoid, (Ptr{Cvoid},))

function host_policy_act(user_data::Ptr{Cvoid}, obs::Ptr{Float32}, action_out::Ptr{Float32})::Int32
    box = unsafe_pointer_to_objref(user_data)::HostPolicyBox
    try
        observation = Float32[unsafe_load(obs, i) for i in 1:box.obs_dim]
        store_action!(action_out, box.act(observation), box.action_space)
        return Int32(OK)
    catch err
        return callback_failed!(box, err)
    end
end

function host_policy_destroy(user_data::Ptr{Cvoid})::Cvoid
    try
        box = unsafe_pointer_to_objref(user_data)::HostPolicyBox
        box.destroyed = true
        box.act = nothing
    catch
    end
    return nothing
end

# ---- values crossing the callbacks -------------------------------------------------------------

"""Write `n` floats from `values` (a vector, or a number when `n == 1`) to `p`."""
function store_floats!(p::Ptr{Float32}, values, n::Integer, what::AbstractString)
    if length(values) != n
        throw(DimensionMismatch(string(what, " has ", length(values), " values; the space has ", n)))
    end
    i = 0
    for v in values
        i += 1
        unsafe_store!(p, Float32(v), i)
    end
    return nothing
end

"""An action C passed as floats: an `Int` for a discrete space, a `Vector{Float32}` for a box."""
load_action(p::Ptr{Float32}, ::Discrete) = Int(unsafe_load(p))
load_action(p::Ptr{Float32}, s::Box) = Float32[unsafe_load(p, i) for i in 1:length(s.low)]

"""Write a host policy's action in pidail's float form (a discrete action's value as one float)."""
function store_action!(p::Ptr{Float32}, a, s::Discrete)
    if !(a isa Integer)
        throw(ArgumentError(string("a host policy for ", s, " returns an integer action in 0:", s.n - 1,
                                   ", not ", repr(a))))
    end
    unsafe_store!(p, Float32(a))
    return nothing
end
store_action!(p::Ptr{Float32}, a, s::Box) = store_floats!(p, a, length(s.low), "the policy's action")

"""Set reward, terminated and truncated of the C step result (C has set its struct_size)."""
function store_step_result!(out::Ptr{pidail_step_result}, reward, terminated, truncated)
    store_field!(out, :reward, reward)
    store_field!(out, :terminated, terminated)
    store_field!(out, :truncated, truncated)
    return nothing
end

"""Write one field of the C struct at `p`, found by name (C owns the struct: the other fields,
its struct_size among them, stay as C set them)."""
function store_field!(p::Ptr{T}, name::Symbol, value) where {T}
    i = findfirst(isequal(name), fieldnames(T))
    i === nothing && throw(ArgumentError(string(T, " has no field `", name, "`")))
    FT = fieldtype(T, i)
    unsafe_store!(Ptr{FT}(Ptr{UInt8}(p) + fieldoffset(T, i)), convert(FT, value))
    return nothing
end
