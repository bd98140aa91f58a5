// C shims for PPO (pidail/learn.h): the def's defaults from PpoOptions,
// the def read into options, the training run on an env or a vector env.
#include <memory>
#include <string>

#include "capi/barrier.hpp"
#include "capi/handles.hpp"
#include "capi/ppo_def.hpp"
#include "capi/progress_adapter.hpp"
#include "capi/train_shim.hpp"
#include "learn/ppo.hpp"

namespace pidail::capi {

namespace {

pidail_schedule_shape write_schedule(ScheduleShape s) {
    return s == ScheduleShape::linear ? PIDAIL_SCHEDULE_LINEAR : PIDAIL_SCHEDULE_CONSTANT;
}

// By reference: loading a C caller's out-of-range value as the enum type
// would itself be undefined (enum_value reads its bytes).
ScheduleShape read_schedule(const pidail_schedule_shape& s, const char* path) {
    const int32_t v = enum_value(s);
    if (v == PIDAIL_SCHEDULE_CONSTANT) return ScheduleShape::constant;
    if (v == PIDAIL_SCHEDULE_LINEAR) return ScheduleShape::linear;
    fail(ErrorKind::invalid_argument, path, " is ", v, "; expected PIDAIL_SCHEDULE_CONSTANT or _LINEAR (0..1)");
}

}  // namespace

pidail_ppo_def DefTraits<pidail_ppo_def>::defaults() {
    const PpoOptions o;
    pidail_ppo_def d{};
    d.struct_size = sizeof d;
    write_network(d.policy_network, o.policy_hidden, o.policy_activation);
    write_network(d.value_network, o.value_hidden, o.value_activation);
    d.optimizer.learning_rate = o.learning_rate;
    d.optimizer.max_grad_norm = o.max_grad_norm;
    d.learning_rate_schedule = write_schedule(o.learning_rate_schedule);
    d.total_steps = o.total_steps;
    d.n_steps = o.n_steps;
    d.batch_size = o.batch_size;
    d.n_epochs = o.n_epochs;
    d.gamma = o.gamma;
    d.gae_lambda = o.gae_lambda;
    d.clip_range = o.clip_range;
    d.clip_range_schedule = write_schedule(o.clip_range_schedule);
    d.clip_range_vf = o.clip_range_vf;
    d.normalize_advantage = o.normalize_advantage;
    d.ent_coef = o.ent_coef;
    d.vf_coef = o.vf_coef;
    d.target_kl = o.target_kl;
    d.log_std_init = o.log_std_init;
    d.normalize_observations = o.normalize_observations;
    d.normalize_rewards = o.normalize_rewards;
    d.clip_observations = o.clip_observations;
    d.clip_rewards = o.clip_rewards;
    d.seed = o.seed;
    d.eval.env = nullptr;
    d.eval.episodes = o.eval_episodes;
    d.eval.every = o.eval_every;
    d.eval.seed = o.eval_seed;
    d.progress = nullptr;
    d.user_data = nullptr;
    return d;
}

PpoOptions ppo_options(const pidail_ppo_def& d, const std::string& path) {
    PpoOptions o;
    read_network(d.policy_network, (path + "policy_network").c_str(), o.policy_hidden, o.policy_activation);
    read_network(d.value_network, (path + "value_network").c_str(), o.value_hidden, o.value_activation);
    o.learning_rate = d.optimizer.learning_rate;
    o.max_grad_norm = d.optimizer.max_grad_norm;
    o.learning_rate_schedule = read_schedule(d.learning_rate_schedule, (path + "learning_rate_schedule").c_str());
    o.total_steps = d.total_steps;
    o.n_steps = d.n_steps;
    o.batch_size = d.batch_size;
    o.n_epochs = d.n_epochs;
    o.gamma = d.gamma;
    o.gae_lambda = d.gae_lambda;
    o.clip_range = d.clip_range;
    o.clip_range_schedule = read_schedule(d.clip_range_schedule, (path + "clip_range_schedule").c_str());
    o.clip_range_vf = d.clip_range_vf;
    o.normalize_advantage = d.normalize_advantage;
    o.ent_coef = d.ent_coef;
    o.vf_coef = d.vf_coef;
    o.target_kl = d.target_kl;
    o.log_std_init = d.log_std_init;
    o.normalize_observations = d.normalize_observations;
    o.normalize_rewards = d.normalize_rewards;
    o.clip_observations = d.clip_observations;
    o.clip_rewards = d.clip_rewards;
    o.seed = d.seed;
    if (d.eval.env != nullptr) {
        o.eval_env = d.eval.env->value.get();
        o.eval_episodes = d.eval.episodes;
        o.eval_every = d.eval.every;
        o.eval_seed = d.eval.seed;
    }
    o.progress = progress_from(d.progress, d.user_data);
    return o;
}

namespace {

// The def's options, its fields named from "def->".
PpoOptions top_level_ppo_options(const pidail_ppo_def& d) {
    return ppo_options(d, "def->");
}

}  // namespace
}  // namespace pidail::capi

using pidail::capi::guarded;
using pidail::capi::require_non_null;

PIDAIL_DEFINE_DEF_INIT(ppo);

extern "C" {

PIDAIL_API pidail_status pidail_ppo_train(pidail_env* env, const pidail_ppo_def* def, pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        pidail::capi::train_into(
            def, out, pidail::capi::top_level_ppo_options,
            [&](const pidail::PpoOptions& o, const char* name) { return pidail::train_ppo(*env->value, o, name); });
    });
}

PIDAIL_API pidail_status pidail_ppo_train_vec(pidail_vec_env* env, const pidail_ppo_def* def, pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        pidail::capi::train_into(
            def, out, pidail::capi::top_level_ppo_options,
            [&](const pidail::PpoOptions& o, const char* name) { return pidail::train_ppo(*env->value, o, name); });
    });
}

}  // extern "C"
