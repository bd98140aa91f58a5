# Demonstrators: built-in experts, noise that makes a demonstrator inconsistent, and collecting
# demonstrations with ground-truth "deviated" flags.

"""
    expert(env_id; options...) -> Policy

The built-in expert of an environment: `"CartPole-v1"` (a state-feedback controller that balances
to the time limit) or `"LunarLander-v3"` (with the environment's options, e.g.
`continuous = true`). An id without an expert throws `ENOTFOUND`.
"""
function expert(env_id::AbstractString; options...)
    out = out_ref(Policy)
    status = pidail_expert_make(env_id, options_string(options), out)
    check(status, :pidail_expert_make)
    return Policy(take_pointer(out, :pidail_expert_make), nothing)
end

"""
    collect_demonstrations(env, demonstrator; episodes, seed = 0, demonstrator_id = 0,
                           noise = nothing) -> Dataset

Roll `demonstrator` out in `env` for `episodes` episodes, episode e (1-based) from
`reset!(env; seed = seed + e - 1)`, into a new dataset whose deviated flags mark the steps where
the noise changed the demonstrator's action. `noise` is `nothing` (none) or a NamedTuple of
options over pidail's defaults: `kind` (`NOISE_EPSILON`, `NOISE_GAUSSIAN`, `NOISE_INDECISIVE`),
`epsilon`, `sigma`, `region_fraction`, `regions`, `seed`, `deviation_norm`, `region_episodes`
(`docs/demonstrators.md`). The environment needs a time limit.
"""
function collect_demonstrations(env::Env, demonstrator::Policy; episodes::Integer, seed::Integer = 0,
                                demonstrator_id::Integer = 0, noise = nothing)
    noise_ref = noise === nothing ? C_NULL :
                Ref(with_options(defaults(pidail_noise_def), noise, "collect_demonstrations(noise = ...)"))
    out = out_ref(Dataset)
    status = pidail_collect(env, demonstrator, noise_ref, Int32(episodes), UInt64(seed), Int32(demonstrator_id), out)
    rethrow_pending(env, demonstrator)
    check(status, :pidail_collect)
    return Dataset(take_pointer(out, :pidail_collect))
end
