# Policies: whatever acts in an environment — a built-in expert, a trained network or table, a
# loaded file, or a host's Julia function. A policy never changes once made.

"""
    Policy

Maps observations to actions: from [`expert`](@ref), a learner ([`train_bc`](@ref),
[`train_tabular`](@ref), [`train_dqfd`](@ref), [`train_sqil`](@ref), [`train_sac`](@ref),
[`train_sqil_sac`](@ref), ...), a learner's progress report (`Progress`'s `policy`),
[`load_policy`](@ref) or [`host_policy`](@ref). Use it with [`act`](@ref), [`evaluate`](@ref) and
[`collect_demonstrations`](@ref).
"""
mutable struct Policy <: Handle{pidail_policy}
    ptr::Ptr{pidail_policy}
    host::Union{Nothing,HostPolicyBox}   # a host policy's callback, alive as long as this object
    obs_dim::Int
    action_space::Space
    function Policy(ptr::Ptr{pidail_policy}, host::Union{Nothing,HostPolicyBox})
        p = owned(new(ptr, host))
        p.obs_dim = Int(pidail_policy_observation_dim(p))
        p.action_space = read_policy_action_space(p)
        return p
    end
end

callback_state(p::Policy) = p.host

"""
    kept_policy(lent::Ptr{pidail_policy}) -> Union{Nothing,Policy}

A [`Policy`](@ref) of its own on the policy a progress report lends for the callback (a second
handle on the same immutable policy, `pidail_policy_clone`), valid after the callback; `nothing`
for a report that lends none (NULL).
"""
function kept_policy(lent::Ptr{pidail_policy})
    lent == C_NULL && return nothing
    out = out_ref(Policy)
    status = pidail_policy_clone(lent, out)
    check(status, :pidail_policy_clone)
    return Policy(take_pointer(out, :pidail_policy_clone), nothing)
end

function read_policy_action_space(p::Policy)
    out = output_ref(pidail_space)
    space = GC.@preserve p begin
        status = pidail_policy_action_space(p, out)
        check(status, :pidail_policy_action_space)
        space_from_c(out[])
    end
    return space
end

observation_dim(p::Policy) = (handle_pointer(p); p.obs_dim)
action_space(p::Policy) = (handle_pointer(p); p.action_space)

"""
    act(policy, observation::AbstractVector) -> Int or Vector{Float32}
    act(policy, observations::AbstractMatrix) -> Vector{Int} or Matrix{Float32}

The policy's action for one observation (an `Int` in `0:n-1` for a discrete action space, a
vector for a box), or for many, one observation per row (a vector of actions, or one action
per row). Policies act deterministically.
"""
function act(p::Policy, observation::AbstractVector{<:Real})
    obs = Vector{Float32}(observation)
    if p.action_space isa Discrete
        index = Ref{Int32}(0)
        status = pidail_policy_act_discrete(p, obs, Csize_t(length(obs)), index)
        rethrow_pending(p)
        check(status, :pidail_policy_act_discrete)
        return Int(index[])
    end
    action = Vector{Float32}(undef, space_size(p.action_space))
    status = pidail_policy_act(p, obs, Csize_t(length(obs)), action, Csize_t(length(action)))
    rethrow_pending(p)
    check(status, :pidail_policy_act)
    return action
end

function act(p::Policy, observations::AbstractMatrix)
    view, root = matrix_view(observations)
    view_ref = Ref(view)
    per = space_size(p.action_space)
    rows = Int(view.rows)
    out = Vector{Float32}(undef, rows * per)
    status = GC.@preserve root begin
        pidail_policy_act_batch(p, view_ref, out, Csize_t(length(out)))
    end
    rethrow_pending(p)
    check(status, :pidail_policy_act_batch)
    if p.action_space isa Discrete
        return Int[Int(a) for a in out]
    end
    return from_row_major(out, rows, per)
end

"""
    save_policy(policy, path)

Write a trained policy (a network or a table) as an `.npz` numpy reads, atomically. Built-in
experts and host policies throw `EUNSUPPORTED`.
"""
function save_policy(p::Policy, path::AbstractString)
    status = pidail_policy_save(p, path)
    check(status, :pidail_policy_save)
    return nothing
end

"""
    load_policy(path) -> Policy

Load a policy written by [`save_policy`](@ref) (`ENOTFOUND` for a missing file, `EFORMAT` for a
damaged or foreign one).
"""
function load_policy(path::AbstractString)
    out = out_ref(Policy)
    status = pidail_policy_load(path, out)
    check(status, :pidail_policy_load)
    return Policy(take_pointer(out, :pidail_policy_load), nothing)
end

"""
    host_policy(f; observation_dim, action_space::Space) -> Policy
    host_policy(; observation_dim, action_space) do observation ... end

A policy whose actions come from the Julia function `f(observation::Vector{Float32})`, which
returns an integer action `0:n-1` for a `Discrete` space or a vector for a `Box`; usable by
[`collect_demonstrations`](@ref), [`evaluate`](@ref) and [`act`](@ref). It cannot be saved. An
exception thrown by `f` stops the pidail call that ran it and is rethrown to its caller.
"""
function host_policy(f; observation_dim::Integer, action_space::Space)
    box = HostPolicyBox(f, Int(observation_dim), action_space, nothing, false)
    roots = space_roots(action_space)
    callbacks = Ref(mirror(pidail_policy_callbacks; struct_size = sizeof(pidail_policy_callbacks),
                           obs_dim = observation_dim, action_space = space_to_c(action_space), act = host_policy_act_c(),
                           destroy = host_policy_destroy_c(), user_data = box_pointer(box)))
    out = out_ref(Policy)
    status = GC.@preserve box roots begin
        pidail_policy_create_custom(callbacks, out)
    end
    check(status, :pidail_policy_create_custom)
    return Policy(take_pointer(out, :pidail_policy_create_custom), box)
end

function Base.show(io::IO, p::Policy)
    if !isopen(p)
        print(io, "Policy(closed)")
        return nothing
    end
    kind = p.host === nothing ? "" : "host "
    print(io, kind, "Policy(observations of ", p.obs_dim, ", actions ", p.action_space, ")")
    return nothing
end
