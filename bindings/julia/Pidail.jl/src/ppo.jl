# PPO (learn.h's pidail_ppo_def). The actor's and the critic's networks are spelled out as
# `policy_network_hidden` / `policy_network_activation` and `value_network_hidden` /
# `value_network_activation` (the names the Python binding derives from the C fields); evaluation and
# progress as for the other learners (learners.jl).

"""The PPO def with its two networks, evaluation and progress keywords applied."""
function ppo_def(def, policy_network_hidden, policy_network_activation, value_network_hidden, value_network_activation, eval_env, eval_episodes,
                 eval_every, eval_seed, box)
    changes = (policy_network = network_with(get_field(def, :policy_network), policy_network_hidden, policy_network_activation),
               value_network = network_with(get_field(def, :value_network), value_network_hidden, value_network_activation),
               eval = eval_with(get_field(def, :eval), eval_env, eval_episodes, eval_every, eval_seed),
               progress = progress_c_function(box), user_data = box_pointer(box))
    return with_fields(def, changes)
end

"""
    train_ppo(env; total_steps = 100_000, n_steps = 2048, batch_size = 64, n_epochs = 10,
              learning_rate = 3e-4, learning_rate_schedule = SCHEDULE_CONSTANT, gamma = 0.99,
              gae_lambda = 0.95, clip_range = 0.2, clip_range_schedule = SCHEDULE_CONSTANT,
              clip_range_vf = 0, normalize_advantage = true, ent_coef = 0, vf_coef = 0.5,
              max_grad_norm = 0.5, target_kl = 0, log_std_init = 0, normalize_observations = false,
              normalize_rewards = false, clip_observations = 10, clip_rewards = 10, seed = 0,
              policy_network_hidden = (64, 64), policy_network_activation = ACTIVATION_TANH, value_network_hidden = (64, 64),
              value_network_activation = ACTIVATION_TANH, eval_env = nothing, eval_episodes = 10,
              eval_every = 10_000, eval_seed = 0, progress = nothing) -> Policy

Proximal policy optimisation with stable-baselines3's defaults in `env`, an `Env` (built-in or
host-defined) or a `VecEnv` (every copy acts each step; `n_steps` counts per copy). Discrete
actions: a categorical policy (acting by argmax); continuous: a diagonal Gaussian with a
state-independent log-std (acting by its mean). With `normalize_observations` the policy keeps
the running mean and std. `progress` sees stage "ppo" after every rollout's update, with
"loss", "policy_loss", "value_loss", "entropy_loss", "approx_kl", "clip_fraction",
"train_return" and, after an evaluation, "eval_return". `eval_env` must not be `env`.
"""
function train_ppo(env::Env; policy_network_hidden = nothing, policy_network_activation = nothing, value_network_hidden = nothing,
                   value_network_activation = nothing, eval_env = nothing, eval_episodes = nothing, eval_every = nothing,
                   eval_seed = nothing, progress = nothing, options...)
    box = progress_box(progress)
    def = with_options(defaults(pidail_ppo_def), options, "train_ppo")
    def_ref = Ref(ppo_def(def, policy_network_hidden, policy_network_activation, value_network_hidden, value_network_activation, eval_env,
                          eval_episodes, eval_every, eval_seed, box))
    out = out_ref(Policy)
    status = GC.@preserve box eval_env begin
        pidail_ppo_train(env, def_ref, out)
    end
    rethrow_pending(box, env, eval_env)
    check(status, :pidail_ppo_train)
    return Policy(take_pointer(out, :pidail_ppo_train), nothing)
end

function train_ppo(env::VecEnv; policy_network_hidden = nothing, policy_network_activation = nothing, value_network_hidden = nothing,
                   value_network_activation = nothing, eval_env = nothing, eval_episodes = nothing, eval_every = nothing,
                   eval_seed = nothing, progress = nothing, options...)
    box = progress_box(progress)
    def = with_options(defaults(pidail_ppo_def), options, "train_ppo")
    def_ref = Ref(ppo_def(def, policy_network_hidden, policy_network_activation, value_network_hidden, value_network_activation, eval_env,
                          eval_episodes, eval_every, eval_seed, box))
    out = out_ref(Policy)
    status = GC.@preserve box eval_env begin
        pidail_ppo_train_vec(env, def_ref, out)
    end
    rethrow_pending(box, eval_env)
    check(status, :pidail_ppo_train_vec)
    return Policy(take_pointer(out, :pidail_ppo_train_vec), nothing)
end
