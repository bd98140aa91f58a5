# Environments with Gymnasium's semantics: `reset!` starts an episode, `step!` returns the reward
# and whether the episode terminated (a terminal state) or was truncated (the time limit). Built-in
# ones come from pidail (CartPole-v1, LunarLander-v3, the legged robots on ODE); host-defined ones
# run Julia functions through callbacks (src/callbacks.jl); a VecEnv steps n built-in copies at once.

"""
    Env(id; options...)

A built-in environment: `"CartPole-v1"` (options `sutton_barto_reward`, `max_episode_steps`),
`"LunarLander-v3"` (`continuous`, `gravity`, `enable_wind`, `wind_power`, `turbulence_power`,
`max_episode_steps`), or one of the legged robots on ODE, `"HopperODE-v0"`, `"Walker2dODE-v0"`,
`"HalfCheetahODE-v0"` and `"AntODE-v0"` (Gymnasium's v5 options: `terminate_when_unhealthy`,
`ctrl_cost_weight`, `reset_noise_scale`, the Ant's `include_cfrc_ext_in_observation`, ...);
`docs/environments.md` describes them. Options become pidail's `"key=value"` string
(`true`/`false` as 1/0); an unknown one throws a `PidailError` (`ENOTFOUND`) naming it. Use it
with [`reset!`](@ref) and [`step!`](@ref), and [`info`](@ref) for what the last of them reported
beside the reward; [`host_env`](@ref) makes one from Julia functions.
"""
mutable struct Env <: Handle{pidail_env}
    ptr::Ptr{pidail_env}
    id::String
    host::Union{Nothing,HostEnvBox}   # a host environment's callbacks, alive as long as this object
    observation_space::Space
    action_space::Space
    info_names::Vector{String}        # read once: the names of `info(env)`, in pidail's order
    function Env(ptr::Ptr{pidail_env}, id::String, host::Union{Nothing,HostEnvBox})
        env = owned(new(ptr, id, host))
        env.observation_space = read_observation_space(env)
        env.action_space = read_action_space(env)
        env.info_names = read_info_names(env)
        return env
    end
end

callback_state(env::Env) = env.host

"""pidail's option string from keyword arguments: `max_episode_steps = 200` -> "max_episode_steps=200"."""
function options_string(options)
    isempty(options) && return C_NULL
    parts = String[]
    for (key, value) in pairs(options)
        text = value isa Bool ? (value ? "1" : "0") : string(value)
        # A separator in a value would smuggle in another option.
        if isempty(text) || any(c -> isspace(c) || c == ',' || c == '=' || c == '\0', text)
            throw(ArgumentError("option $key=$(repr(text)): a value must be one word, without spaces, commas or '='"))
        end
        push!(parts, string(key, "=", text))
    end
    return join(parts, " ")
end

function Env(id::AbstractString; options...)
    out = out_ref(Env)
    status = pidail_env_make(id, options_string(options), out)
    check(status, :pidail_env_make)
    return Env(take_pointer(out, :pidail_env_make), String(id), nothing)
end

function read_observation_space(env::Env)
    out = output_ref(pidail_space)
    space = GC.@preserve env begin
        status = pidail_env_observation_space(env, out)
        check(status, :pidail_env_observation_space)
        space_from_c(out[])
    end
    return space
end

function read_action_space(env::Env)
    out = output_ref(pidail_space)
    space = GC.@preserve env begin
        status = pidail_env_action_space(env, out)
        check(status, :pidail_env_action_space)
        space_from_c(out[])
    end
    return space
end

# The names are C strings the environment owns: copied while `env` is kept alive.
function read_info_names(env::Env)
    count = Ref{Csize_t}(0)
    status = pidail_env_info_names(env, C_NULL, Csize_t(0), count)
    check(status, :pidail_env_info_names)
    pointers = Vector{Cstring}(undef, Int(count[]))
    names = GC.@preserve env begin
        status = pidail_env_info_names(env, pointers, Csize_t(length(pointers)), count)
        check(status, :pidail_env_info_names)
        String[unsafe_string(p) for p in pointers[1:Int(count[])]]
    end
    return names
end

"""
    observation_space(x) -> Space

The observation space of an `Env` or `VecEnv` (a [`Box`](@ref)).
"""
observation_space(env::Env) = (handle_pointer(env); env.observation_space)

"""
    action_space(x) -> Space

The action space of an `Env`, `VecEnv` or `Policy`: [`Discrete`](@ref) or [`Box`](@ref).
"""
action_space(env::Env) = (handle_pointer(env); env.action_space)

observation_dim(env::Env) = space_size(observation_space(env))

seed_value(::Nothing) = SEED_NONE
seed_value(seed::Integer) = UInt64(seed)

"""
    reset!(env; seed = nothing) -> (observation::Vector{Float32}, info::Dict{String,Any})

Start an episode. A seed gives Gymnasium's initial state for that seed; `nothing` continues the
environment's random stream (an environment never seeded starts from seed 0). `info` is
[`info`](@ref)'s values (empty for environments that report none).
"""
function reset!(env::Env; seed::Union{Nothing,Integer} = nothing)
    obs = Vector{Float32}(undef, observation_dim(env))
    status = pidail_env_reset(env, seed_value(seed), obs, Csize_t(length(obs)))
    rethrow_pending(env)
    check(status, :pidail_env_reset)
    return obs, Dict{String,Any}(info(env))
end

"""
    step!(env, action) -> (observation, reward, terminated, truncated, info)

One step. `action` is a value of the action space: an integer `0:n-1` for a discrete space, a
vector (or, for one dimension, a number) for a box; a float vector in pidail's form (a discrete
action's value as one float) is accepted for either. Stepping before `reset!` or after the episode
ended throws a `PidailError` with status `ESTATE`. `info` is [`info`](@ref)'s values (empty for
environments that report none).
"""
function step!(env::Env, action)
    obs = Vector{Float32}(undef, observation_dim(env))
    out = output_ref(pidail_step_result)
    if env.action_space isa Discrete && !(action isa AbstractVector)
        status = pidail_env_step_discrete(env, Int32(action), obs, Csize_t(length(obs)), out)
        func = :pidail_env_step_discrete
    else
        a = action isa AbstractVector ? Vector{Float32}(action) : Float32[action]
        status = pidail_env_step(env, a, Csize_t(length(a)), obs, Csize_t(length(obs)), out)
        func = :pidail_env_step
    end
    rethrow_pending(env)
    check(status, func)
    r = out[]
    return obs, r.reward, r.terminated, r.truncated, Dict{String,Any}(info(env))
end

"""
    info_names(env) -> Vector{String}

The names [`info`](@ref) reports, in pidail's order (read once, when the environment was made).
The legged robots have their reward terms (`"reward_forward"`, `"reward_ctrl"`,
`"reward_survive"`, the Ant's `"reward_contact"`) and positions and velocities (`"x_position"`,
`"x_velocity"`, ...); CartPole, LunarLander and host environments have none.
"""
info_names(env::Env) = (handle_pointer(env); copy(env.info_names))

"""
    info(env) -> Dict{String,Float64}

What the last [`reset!`](@ref) or [`step!`](@ref) reported beside the reward, as Gymnasium's info
dict has it: name => value for each of [`info_names`](@ref). A step's reward is the sum of the
values whose names start with `"reward_"`; after a reset the step-only values (velocities, reward
terms) are 0. Empty for CartPole, LunarLander and host environments.

```julia
env = Env("HopperODE-v0"; terminate_when_unhealthy = false)
reset!(env; seed = 0)
_, reward = step!(env, fill(0.5, 3))
info(env)["x_position"], reward ≈ sum(v for (k, v) in info(env) if startswith(k, "reward_"))
```
"""
function info(env::Env)
    out = Vector{Float64}(undef, length(env.info_names))
    count = Ref{Csize_t}(0)
    status = pidail_env_info(env, out, Csize_t(length(out)), count)
    check(status, :pidail_env_info)
    return Dict{String,Float64}(zip(env.info_names, out[1:Int(count[])]))
end

"""
    get_state(env) -> Vector{Float64}

The environment's whole dynamic state, to restore later with [`set_state!`](@ref) on an
environment of the same id and options. Host environments throw `EUNSUPPORTED`.
"""
function get_state(env::Env)
    len = Ref{Csize_t}(0)
    status = pidail_env_get_state(env, C_NULL, Csize_t(0), len)
    check(status, :pidail_env_get_state)
    state = Vector{Float64}(undef, Int(len[]))
    status = pidail_env_get_state(env, state, Csize_t(length(state)), len)
    check(status, :pidail_env_get_state)
    return state
end

"""
    set_state!(env, state) -> env

Restore a state taken with [`get_state`](@ref); values are checked first, and on error nothing
changes.
"""
function set_state!(env::Env, state::AbstractVector{<:Real})
    values = Vector{Float64}(state)
    status = pidail_env_set_state(env, values, Csize_t(length(values)))
    check(status, :pidail_env_set_state)
    return env
end

"""
    render(env; width = 600, height = 400) -> Array{UInt8,3}

The current state drawn as Gymnasium's rgb_array shows it, as a `height` x `width` x 3 array of
RGB bytes (row 1 is the top). The environment must have been reset; host environments throw
`EUNSUPPORTED`.
"""
function render(env::Env; width::Integer = 600, height::Integer = 400)
    pixels = Vector{UInt8}(undef, max(Int(width), 0) * max(Int(height), 0) * 3)
    status = pidail_env_render(env, pixels, Csize_t(length(pixels)), Int32(width), Int32(height))
    check(status, :pidail_env_render)
    return permutedims(reshape(pixels, 3, Int(width), Int(height)), (3, 2, 1))
end

"""
    host_env(; reset, step, observation_space::Box, action_space::Space, max_episode_steps = 0,
             id = "host") -> Env

An environment whose dynamics are Julia functions, usable everywhere a built-in one is (collect,
evaluate, learners): `reset(seed)` returns the first observation (`seed` is an `UInt64`, or
`nothing` to continue the host's own randomness); `step(action)` returns `(observation, reward,
terminated, truncated)` (a fifth element is ignored), where `action` is an `Int` in `0:n-1` for a
`Discrete` space or a `Vector{Float32}` for a `Box`. `max_episode_steps` is the time limit (0:
none; collecting and evaluating need one). An exception thrown by either function stops the pidail
call that ran it and is rethrown to its caller.
"""
function host_env(; reset, step, observation_space::Box, action_space::Space, max_episode_steps::Integer = 0,
                  id::AbstractString = "host")
    box = HostEnvBox(reset, step, space_size(observation_space), action_space, nothing, false)
    roots = vcat(space_roots(observation_space), space_roots(action_space))
    callbacks = Ref(mirror(pidail_env_callbacks; struct_size = sizeof(pidail_env_callbacks),
                           observation_space = space_to_c(observation_space), action_space = space_to_c(action_space),
                           max_episode_steps = max_episode_steps, reset = host_env_reset_c(), step = host_env_step_c(),
                           destroy = host_env_destroy_c(), user_data = box_pointer(box)))
    out = out_ref(Env)
    status = GC.@preserve box roots begin
        pidail_env_create_custom(callbacks, out)
    end
    check(status, :pidail_env_create_custom)
    return Env(take_pointer(out, :pidail_env_create_custom), String(id), box)
end

function Base.show(io::IO, env::Env)
    if !isopen(env)
        print(io, "Env(closed)")
        return nothing
    end
    kind = env.host === nothing ? "" : "host "
    print(io, "Env(", kind, repr(env.id), ", observations ", env.observation_space, ", actions ", env.action_space, ")")
    return nothing
end

# ---- vector environments ---------------------------------------------------------------------

"""
    VecEnv(id; n, threads = 0, options...)

`n` copies of a built-in environment stepped in parallel (`threads` 0: one per core; results do
not depend on it), each resetting itself when its episode ends (Gymnasium's "next step"
autoreset). Copy i is reset with `seed + i - 1`.
"""
mutable struct VecEnv <: Handle{pidail_vec_env}
    ptr::Ptr{pidail_vec_env}
    id::String
    observation_space::Space
    action_space::Space
    VecEnv(ptr::Ptr{pidail_vec_env}, id::String, obs::Space, act::Space) = owned(new(ptr, id, obs, act))
end

function VecEnv(id::AbstractString; n::Integer, threads::Integer = 0, options...)
    out = out_ref(VecEnv)
    status = pidail_vec_env_make(id, options_string(options), Int32(n), Int32(threads), out)
    check(status, :pidail_vec_env_make)
    v = VecEnv(take_pointer(out, :pidail_vec_env_make), String(id), Box(0), Discrete(0))
    try
        v.observation_space = read_vec_observation_space(v)
        v.action_space = read_vec_action_space(v)
    catch
        close(v)
        rethrow()
    end
    return v
end

function read_vec_observation_space(v::VecEnv)
    out = output_ref(pidail_space)
    space = GC.@preserve v begin
        status = pidail_vec_env_observation_space(v, out)
        check(status, :pidail_vec_env_observation_space)
        space_from_c(out[])
    end
    return space
end

function read_vec_action_space(v::VecEnv)
    out = output_ref(pidail_space)
    space = GC.@preserve v begin
        status = pidail_vec_env_action_space(v, out)
        check(status, :pidail_vec_env_action_space)
        space_from_c(out[])
    end
    return space
end

"""`length(v)`: the number of copies."""
Base.length(v::VecEnv) = Int(pidail_vec_env_size(v))

observation_space(v::VecEnv) = (handle_pointer(v); v.observation_space)
action_space(v::VecEnv) = (handle_pointer(v); v.action_space)
observation_dim(v::VecEnv) = space_size(observation_space(v))

"""
    reset!(v::VecEnv; seed = nothing) -> (observations::Matrix{Float32}, info)

Reset every copy (copy i with `seed + i - 1`, or all continuing their streams); one observation
per row.
"""
function reset!(v::VecEnv; seed::Union{Nothing,Integer} = nothing)
    n = length(v)
    d = observation_dim(v)
    obs = Vector{Float32}(undef, n * d)
    status = pidail_vec_env_reset(v, seed_value(seed), obs, Csize_t(length(obs)))
    check(status, :pidail_vec_env_reset)
    return from_row_major(obs, n, d), Dict{String,Any}()
end

"""
    step!(v::VecEnv, actions) -> (observations, rewards, terminated, truncated, info)

Step every copy: `actions` holds one action per copy (a vector of values `0:n-1` for a discrete
space, a copies x dim matrix for a box). A copy whose episode ended on the previous step resets
instead, returning its first observation with reward 0 and both flags false.
"""
function step!(v::VecEnv, actions::AbstractVecOrMat)
    n = length(v)
    d = observation_dim(v)
    per = space_size(v.action_space)
    a = actions isa AbstractVector ? Vector{Float32}(actions) : row_major(actions)
    if length(a) != n * per
        throw(DimensionMismatch(string("actions has ", length(a), " values; ", n, " copies need ", n * per)))
    end
    obs = Vector{Float32}(undef, n * d)
    rewards_out = Vector{Float64}(undef, n)
    terminated_out = Vector{UInt8}(undef, n)
    truncated_out = Vector{UInt8}(undef, n)
    status = pidail_vec_env_step(v, a, Csize_t(length(a)), obs, Csize_t(length(obs)), rewards_out, terminated_out,
                                 truncated_out, Csize_t(n))
    check(status, :pidail_vec_env_step)
    return (from_row_major(obs, n, d), rewards_out, Bool[x != 0x00 for x in terminated_out],
            Bool[x != 0x00 for x in truncated_out], Dict{String,Any}())
end

function Base.show(io::IO, v::VecEnv)
    if !isopen(v)
        print(io, "VecEnv(closed)")
        return nothing
    end
    print(io, "VecEnv(", repr(v.id), " x ", length(v), ")")
    return nothing
end
