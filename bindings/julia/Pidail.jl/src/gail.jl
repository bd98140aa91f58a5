# GAIL (learn.h's pidail_gail_def): the generator's PPO options are PPO's keywords (ppo.jl), set in
# the embedded `ppo` def; the discriminator's hidden layers are `network_hidden` /
# `network_activation` (the names the Python binding derives from the C fields); `preset` starts
# from one of the library's named settings instead of its defaults.

"""The names `train_gail` takes as `preset` (learn.h's pidail_gail_def_preset())."""
const GAIL_PRESETS = ("default", "docs_cartpole", "hopper", "walker2d", "halfcheetah", "ant")

"""The GAIL def of the library's preset `name`."""
function gail_preset_def(name::AbstractString)
    def = Ref(zeroed(pidail_gail_def))
    status = pidail_gail_def_preset(def, Csize_t(sizeof(pidail_gail_def)), name)
    check(status, :pidail_gail_def_preset)
    return def[]
end

"""The GAIL def: the preset or the defaults, the plain options, the generator's networks,
evaluation and progress, and the discriminator's network."""
function gail_def(preset, options, network_hidden, network_activation, policy_network_hidden, policy_network_activation,
                  value_network_hidden, value_network_activation, eval_env, eval_episodes, eval_every, eval_seed, box)
    start = preset === nothing ? defaults(pidail_gail_def) : gail_preset_def(preset)
    def = with_options(start, options, "train_gail")
    generator = ppo_def(def.ppo, policy_network_hidden, policy_network_activation, value_network_hidden,
                        value_network_activation, eval_env, eval_episodes, eval_every, eval_seed, box)
    reward_net = with_fields(def.reward_net, (network = network_with(def.reward_net.network, network_hidden, network_activation),))
    return with_fields(def, (ppo = generator, reward_net = reward_net))
end

"""
    train_gail(env, demos; preset = nothing, demo_batch_size = 1024, n_disc_updates_per_round = 2,
               gen_replay_buffer_capacity = 0, disc_learning_rate = 1e-3, disc_max_grad_norm = 0,
               network_hidden = (32, 32), network_activation = ACTIVATION_RELU, use_next_obs = false,
               use_done = false, normalize_input = false, <train_ppo's keywords>, progress = nothing) -> Policy

GAIL (the `imitation` library's algorithm) in `env`, an `Env` or a `VecEnv`, imitating the
`Dataset` `demos`: rounds of one PPO rollout whose rewards are the discriminator's
softplus(logit), then `n_disc_updates_per_round` discriminator updates on `demo_batch_size`
demonstrated transitions against as many generator ones, then PPO's update, until `total_steps`.
Keywords are written over `preset` (one of `GAIL_PRESETS`; `nothing`: the library's defaults).
`progress` sees stage "gail" after every round ("disc_loss", "disc_acc", "disc_acc_expert",
"disc_acc_gen", "gen_reward", "policy_loss", "value_loss", "entropy_loss", "approx_kl",
"train_return" and, after an evaluation on the env's true reward, "eval_return").
"""
function train_gail(env::Env, demos::Dataset; preset = nothing, network_hidden = nothing, network_activation = nothing,
                    policy_network_hidden = nothing, policy_network_activation = nothing, value_network_hidden = nothing,
                    value_network_activation = nothing, eval_env = nothing, eval_episodes = nothing, eval_every = nothing,
                    eval_seed = nothing, progress = nothing, options...)
    box = progress_box(progress)
    def_ref = Ref(gail_def(preset, options, network_hidden, network_activation, policy_network_hidden,
                           policy_network_activation, value_network_hidden, value_network_activation, eval_env,
                           eval_episodes, eval_every, eval_seed, box))
    out = out_ref(Policy)
    status = GC.@preserve box eval_env begin
        pidail_gail_train(env, demos, def_ref, out)
    end
    rethrow_pending(box, env, eval_env)
    check(status, :pidail_gail_train)
    return Policy(take_pointer(out, :pidail_gail_train), nothing)
end

function train_gail(env::VecEnv, demos::Dataset; preset = nothing, network_hidden = nothing, network_activation = nothing,
                    policy_network_hidden = nothing, policy_network_activation = nothing, value_network_hidden = nothing,
                    value_network_activation = nothing, eval_env = nothing, eval_episodes = nothing, eval_every = nothing,
                    eval_seed = nothing, progress = nothing, options...)
    box = progress_box(progress)
    def_ref = Ref(gail_def(preset, options, network_hidden, network_activation, policy_network_hidden,
                           policy_network_activation, value_network_hidden, value_network_activation, eval_env,
                           eval_episodes, eval_every, eval_seed, box))
    out = out_ref(Policy)
    status = GC.@preserve box eval_env begin
        pidail_gail_train_vec(env, demos, def_ref, out)
    end
    rethrow_pending(box, eval_env)
    check(status, :pidail_gail_train_vec)
    return Policy(take_pointer(out, :pidail_gail_train_vec), nothing)
end
