# Learners (behavior cloning, tabular BC and Q-learning, DQfD, SQIL, SAC, continuous SQIL) and evaluation. Options are
# keywords over pidail's defaults; three groups are spelled out rather than given as C structs:
# the network (`hidden`, `activation`), evaluation during training (`eval_env`, `eval_episodes`,
# `eval_every`, `eval_seed`) and the `progress` callback.

"""What [`evaluate`](@ref) measured: episodes played and the undiscounted returns' statistics."""
struct EvalResult
    episodes::Int
    mean_return::Float64
    std_return::Float64      # population standard deviation
    stderr_return::Float64   # std_return / sqrt(episodes)
    mean_length::Float64
end

"""The evaluation def from the `eval_*` keywords; `eval_env` must stay alive during training."""
function eval_with(e::pidail_eval_def, env, episodes, every, seed)
    if env === nothing
        if episodes !== nothing || every !== nothing || seed !== nothing
            throw(ArgumentError("eval_episodes, eval_every and eval_seed need an eval_env"))
        end
        return e
    end
    env isa Env || throw(ArgumentError(string("eval_env must be an Env, not ", typeof(env))))
    return with_fields(e, (env = handle_pointer(env), episodes = something(episodes, e.episodes),
                           every = something(every, e.every), seed = something(seed, e.seed)))
end

"""A learner def with the network, evaluation and progress keywords applied."""
function learner_def(def, hidden, activation, eval_env, eval_episodes, eval_every, eval_seed, box)
    changes = (network = network_with(get_field(def, :network), hidden, activation),
               eval = eval_with(get_field(def, :eval), eval_env, eval_episodes, eval_every, eval_seed),
               progress = progress_c_function(box), user_data = box_pointer(box))
    return with_fields(def, changes)
end

"""
    train_bc(demos; epochs = 10, batch_size = 32, learning_rate = 1e-3, ent_weight = 1e-3,
             l2_weight = 0, normalize_observations = true, seed = 0, max_grad_norm = 0,
             hidden = (32, 32), activation = ACTIVATION_TANH, eval_env = nothing,
             eval_episodes = 10, eval_every = 1, eval_seed = 0, progress = nothing) -> Policy

Behavior cloning with the `imitation` library's loss and defaults (a categorical policy for
discrete actions, acting by argmax; a Gaussian for continuous ones, acting by its mean). With
`eval_env`, the policy is evaluated every `eval_every` epochs and `progress` sees "eval_return".
`learning_rate` and `max_grad_norm` set the def's `optimizer` (`pidail_optimizer_def`).
"""
function train_bc(demos::Dataset; hidden = nothing, activation = nothing, eval_env = nothing, eval_episodes = nothing,
                  eval_every = nothing, eval_seed = nothing, progress = nothing, options...)
    box = progress_box(progress)
    def = with_options(defaults(pidail_bc_def), options, "train_bc")
    def_ref = Ref(learner_def(def, hidden, activation, eval_env, eval_episodes, eval_every, eval_seed, box))
    out = out_ref(Policy)
    status = GC.@preserve box eval_env begin
        pidail_bc_train(demos, def_ref, out)
    end
    rethrow_pending(box, eval_env)
    check(status, :pidail_bc_train)
    return Policy(take_pointer(out, :pidail_bc_train), nothing)
end

"""
    train_tabular(demos; states = nothing, env = nothing, grid_bins = 0, learning_rate = 0.1,
                  gamma = 0.99, epsilon = 0.1, q_steps = 0, seed = 0, progress = nothing) -> Policy

Tabular learners over a discretisation of the observations: the clusters of `states` (a
`Clustering` fitted to observations like the demonstrations'; copied into the policy) or, with
`grid_bins > 0`, a uniform grid. `q_steps = 0` is tabular BC (each state's majority or mean
action); `q_steps > 0` runs Q-learning with that many steps in `env`.
"""
function train_tabular(demos::Dataset; states::Union{Nothing,Clustering} = nothing, env::Union{Nothing,Env} = nothing,
                       progress = nothing, options...)
    box = progress_box(progress)
    def_ref = Ref(with_progress(with_options(defaults(pidail_tabular_def), options, "train_tabular"), box))
    out = out_ref(Policy)
    status = GC.@preserve box begin
        pidail_tabular_train(demos, states === nothing ? C_NULL : states, def_ref, env === nothing ? C_NULL : env, out)
    end
    rethrow_pending(box, env)
    check(status, :pidail_tabular_train)
    return Policy(take_pointer(out, :pidail_tabular_train), nothing)
end

"""
    train_dqfd(env, demos = nothing; total_steps = 100_000, pretrain_steps = 10_000, ...,
               hidden = (256, 256), activation = ACTIVATION_RELU, eval_env = nothing,
               progress = nothing) -> Policy

Deep Q-learning from demonstrations (discrete actions) in `env`, an `Env` or a `VecEnv` (acting
in every copy each step). `demos = nothing` is double DQN with the same options. Every field of
`pidail_dqfd_def` is a keyword, those of its nested `off_policy` part by their own names
(`total_steps`, `train_every` of `schedule`; `buffer_size`, `batch_size` of `replay`;
`learning_rate`, `max_grad_norm` of `optimizer`; `update_every`, `tau` of `target`, also accepted
as pidail 0.1's `target_update`, `target_tau`; `gamma`, `seed`) and DQfD's own (`dueling`,
`pretrain_steps`, `n_step`, `margin`, `lambda_n`, `lambda_e`, `lambda_l2`, `per_alpha`,
`per_beta0`, `per_eps`, `demo_bonus`, `epsilon_start`, `epsilon_end`, `epsilon_decay_steps`);
`eval_env` must not be `env`.
"""
function train_dqfd(env::Env, demos::Union{Nothing,Dataset} = nothing; hidden = nothing, activation = nothing,
                    eval_env = nothing, eval_episodes = nothing, eval_every = nothing, eval_seed = nothing,
                    progress = nothing, options...)
    box = progress_box(progress)
    def = with_options(defaults(pidail_dqfd_def), options, "train_dqfd")
    def_ref = Ref(learner_def(def, hidden, activation, eval_env, eval_episodes, eval_every, eval_seed, box))
    out = out_ref(Policy)
    status = GC.@preserve box eval_env begin
        pidail_dqfd_train(env, demos === nothing ? C_NULL : demos, def_ref, out)
    end
    rethrow_pending(box, env, eval_env)
    check(status, :pidail_dqfd_train)
    return Policy(take_pointer(out, :pidail_dqfd_train), nothing)
end

function train_dqfd(env::VecEnv, demos::Union{Nothing,Dataset} = nothing; hidden = nothing, activation = nothing,
                    eval_env = nothing, eval_episodes = nothing, eval_every = nothing, eval_seed = nothing,
                    progress = nothing, options...)
    box = progress_box(progress)
    def = with_options(defaults(pidail_dqfd_def), options, "train_dqfd")
    def_ref = Ref(learner_def(def, hidden, activation, eval_env, eval_episodes, eval_every, eval_seed, box))
    out = out_ref(Policy)
    status = GC.@preserve box eval_env begin
        pidail_dqfd_train_vec(env, demos === nothing ? C_NULL : demos, def_ref, out)
    end
    rethrow_pending(box, eval_env)
    check(status, :pidail_dqfd_train_vec)
    return Policy(take_pointer(out, :pidail_dqfd_train_vec), nothing)
end

"""
    train_sqil(env, demos; total_steps = 100_000, batch_size = 64, learning_rate = 5e-4,
               gamma = 0.99, temperature = 1, ..., hidden = (256, 256), eval_env = nothing,
               progress = nothing) -> Policy

SQIL as soft Q-learning (discrete actions) in `env`, an `Env` or a `VecEnv`: reward 1 for
demonstrated transitions, 0 for the agent's, Boltzmann exploration; the policy acts greedily.
Every field of `pidail_sqil_def` is a keyword: `temperature` and those of its nested
`off_policy` part by their own names (`buffer_size`, `train_every`, `update_every` and `tau`, also
accepted as `target_update` and `target_tau`, `seed`, `max_grad_norm`, ...), as for
[`train_dqfd`](@ref).
"""
function train_sqil(env::Env, demos::Dataset; hidden = nothing, activation = nothing, eval_env = nothing,
                    eval_episodes = nothing, eval_every = nothing, eval_seed = nothing, progress = nothing, options...)
    box = progress_box(progress)
    def = with_options(defaults(pidail_sqil_def), options, "train_sqil")
    def_ref = Ref(learner_def(def, hidden, activation, eval_env, eval_episodes, eval_every, eval_seed, box))
    out = out_ref(Policy)
    status = GC.@preserve box eval_env begin
        pidail_sqil_train(env, demos, def_ref, out)
    end
    rethrow_pending(box, env, eval_env)
    check(status, :pidail_sqil_train)
    return Policy(take_pointer(out, :pidail_sqil_train), nothing)
end

function train_sqil(env::VecEnv, demos::Dataset; hidden = nothing, activation = nothing, eval_env = nothing,
                    eval_episodes = nothing, eval_every = nothing, eval_seed = nothing, progress = nothing, options...)
    box = progress_box(progress)
    def = with_options(defaults(pidail_sqil_def), options, "train_sqil")
    def_ref = Ref(learner_def(def, hidden, activation, eval_env, eval_episodes, eval_every, eval_seed, box))
    out = out_ref(Policy)
    status = GC.@preserve box eval_env begin
        pidail_sqil_train_vec(env, demos, def_ref, out)
    end
    rethrow_pending(box, eval_env)
    check(status, :pidail_sqil_train_vec)
    return Policy(take_pointer(out, :pidail_sqil_train_vec), nothing)
end

"""
    train_sac(env; total_steps = 100_000, learning_starts = 100, batch_size = 256,
              learning_rate = 3e-4, gamma = 0.99, tau = 0.005, ent_coef = 1.0, ...,
              hidden = (256, 256), eval_env = nothing, progress = nothing) -> Policy

Soft Actor-Critic (box actions with finite bounds) in `env`, an `Env` (built-in or host-defined)
or a `VecEnv` (acting in every copy each step), with stable-baselines3's defaults: a
tanh-squashed Gaussian actor, twin critics with Polyak-averaged targets, the entropy temperature
learned towards -dim(A). The policy acts deterministically, tanh of the mean on the action
bounds. Every field of `pidail_sac_def` is a keyword: SAC's own (`learning_starts`,
`gradient_steps`, `learn_ent_coef`, `ent_coef`, `auto_target_entropy`, `target_entropy`) and
those of its nested `off_policy` part by their own names, as for [`train_dqfd`](@ref)
(`total_steps`, `train_every`, `buffer_size`, `batch_size`, `learning_rate`, `max_grad_norm`,
`update_every` and `tau`, also accepted as `target_update` and `target_tau`, `gamma`, `seed`);
`hidden` and `activation` shape the actor and each critic. `progress` sees stage "sac" and the
metrics "loss" (the critics'), "actor_loss", "ent_coef" and, after an evaluation, "eval_return".
"""
function train_sac(env::Env; hidden = nothing, activation = nothing, eval_env = nothing, eval_episodes = nothing,
                   eval_every = nothing, eval_seed = nothing, progress = nothing, options...)
    box = progress_box(progress)
    def = with_options(defaults(pidail_sac_def), options, "train_sac")
    def_ref = Ref(learner_def(def, hidden, activation, eval_env, eval_episodes, eval_every, eval_seed, box))
    out = out_ref(Policy)
    status = GC.@preserve box eval_env begin
        pidail_sac_train(env, def_ref, out)
    end
    rethrow_pending(box, env, eval_env)
    check(status, :pidail_sac_train)
    return Policy(take_pointer(out, :pidail_sac_train), nothing)
end

function train_sac(env::VecEnv; hidden = nothing, activation = nothing, eval_env = nothing, eval_episodes = nothing,
                   eval_every = nothing, eval_seed = nothing, progress = nothing, options...)
    box = progress_box(progress)
    def = with_options(defaults(pidail_sac_def), options, "train_sac")
    def_ref = Ref(learner_def(def, hidden, activation, eval_env, eval_episodes, eval_every, eval_seed, box))
    out = out_ref(Policy)
    status = GC.@preserve box eval_env begin
        pidail_sac_train_vec(env, def_ref, out)
    end
    rethrow_pending(box, eval_env)
    check(status, :pidail_sac_train_vec)
    return Policy(take_pointer(out, :pidail_sac_train_vec), nothing)
end

"""
    train_sqil_sac(env, demos; demo_fraction = 0.5, total_steps = 100_000, learning_starts = 100,
                   batch_size = 256, learning_rate = 3e-4, ..., hidden = (256, 256), eval_env = nothing,
                   progress = nothing) -> Policy

SQIL for box actions, as the `imitation` library runs it with SAC, in `env`, an `Env` (built-in or
host-defined) or a `VecEnv` (acting in every copy each step): [`train_sac`](@ref) except that
every batch is `demo_fraction` demonstrated transitions from `demos`, rewarded 1, and the rest the
agent's own, rewarded 0 whatever the env paid. `demos` (not empty) has the env's spaces, with
continuous actions inside its bounds. Every field of `pidail_sqil_sac_def` is a keyword:
`demo_fraction` (strictly between 0 and 1) and those of its nested `sac` part, SAC's with SAC's
defaults, by their own names as for [`train_sac`](@ref); `hidden` and `activation` shape the
actor and each critic. The library's messages name them by their path
(`def.sac.off_policy.replay.batch_size`). `progress` sees stage "sqil_sac" and SAC's metrics.
"""
function train_sqil_sac(env::Env, demos::Dataset; hidden = nothing, activation = nothing, eval_env = nothing,
                        eval_episodes = nothing, eval_every = nothing, eval_seed = nothing, progress = nothing,
                        options...)
    box = progress_box(progress)
    def = with_options(defaults(pidail_sqil_sac_def), options, "train_sqil_sac")
    def_ref = Ref(learner_def(def, hidden, activation, eval_env, eval_episodes, eval_every, eval_seed, box))
    out = out_ref(Policy)
    status = GC.@preserve box eval_env begin
        pidail_sqil_sac_train(env, demos, def_ref, out)
    end
    rethrow_pending(box, env, eval_env)
    check(status, :pidail_sqil_sac_train)
    return Policy(take_pointer(out, :pidail_sqil_sac_train), nothing)
end

function train_sqil_sac(env::VecEnv, demos::Dataset; hidden = nothing, activation = nothing, eval_env = nothing,
                        eval_episodes = nothing, eval_every = nothing, eval_seed = nothing, progress = nothing,
                        options...)
    box = progress_box(progress)
    def = with_options(defaults(pidail_sqil_sac_def), options, "train_sqil_sac")
    def_ref = Ref(learner_def(def, hidden, activation, eval_env, eval_episodes, eval_every, eval_seed, box))
    out = out_ref(Policy)
    status = GC.@preserve box eval_env begin
        pidail_sqil_sac_train_vec(env, demos, def_ref, out)
    end
    rethrow_pending(box, eval_env)
    check(status, :pidail_sqil_sac_train_vec)
    return Policy(take_pointer(out, :pidail_sqil_sac_train_vec), nothing)
end

"""
    evaluate(policy, env; episodes, seed = 0) -> EvalResult

Play `episodes` episodes, episode i (1-based) from `reset!(env; seed = seed + i - 1)`, acting
deterministically; the policy's spaces must match the environment's (else `ESHAPE`).
"""
function evaluate(p::Policy, env::Env; episodes::Integer, seed::Integer = 0)
    out = output_ref(pidail_eval_result)
    status = pidail_evaluate(p, env, Int32(episodes), UInt64(seed), out)
    rethrow_pending(p, env)
    check(status, :pidail_evaluate)
    r = out[]
    return EvalResult(Int(r.episodes), r.mean_return, r.std_return, r.stderr_return, r.mean_length)
end
