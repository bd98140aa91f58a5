// C shims for GAIL (pidail/learn.h): the def's defaults and presets from
// GailOptions, the def read into options (the embedded generator through
// PPO's reader), the training run on an env or a vector env.
#include <cstring>
#include <memory>

#include "capi/barrier.hpp"
#include "capi/handles.hpp"
#include "capi/ppo_def.hpp"
#include "capi/progress_adapter.hpp"
#include "capi/train_shim.hpp"
#include "learn/gail.hpp"

namespace pidail::capi {

namespace {

// The def of `o` over the PPO def's defaults (which carry what GailOptions
// leaves to PPO: eval, progress).
pidail_gail_def write_gail(const GailOptions& o) {
    pidail_gail_def d{};
    d.struct_size = sizeof d;
    d.ppo = DefTraits<pidail_ppo_def>::defaults();
    const PpoOptions& p = o.ppo;
    write_network(d.ppo.policy_network, p.policy_hidden, p.policy_activation);
    write_network(d.ppo.value_network, p.value_hidden, p.value_activation);
    d.ppo.optimizer.learning_rate = p.learning_rate;
    d.ppo.optimizer.max_grad_norm = p.max_grad_norm;
    d.ppo.total_steps = p.total_steps;
    d.ppo.n_steps = p.n_steps;
    d.ppo.batch_size = p.batch_size;
    d.ppo.n_epochs = p.n_epochs;
    d.ppo.gamma = p.gamma;
    d.ppo.gae_lambda = p.gae_lambda;
    d.ppo.clip_range = p.clip_range;
    d.ppo.ent_coef = p.ent_coef;
    d.ppo.vf_coef = p.vf_coef;
    d.ppo.normalize_observations = p.normalize_observations;
    write_network(d.reward_net.network, o.reward_net.hidden, o.reward_net.activation);
    d.reward_net.use_next_obs = o.reward_net.use_next_obs;
    d.reward_net.use_done = o.reward_net.use_done;
    d.reward_net.normalize_input = o.reward_net.normalize_input;
    d.disc_learning_rate = o.disc_learning_rate;
    d.disc_max_grad_norm = o.disc_max_grad_norm;
    d.demo_batch_size = o.demo_batch_size;
    d.n_disc_updates_per_round = o.n_disc_updates_per_round;
    d.gen_replay_buffer_capacity = o.gen_replay_buffer_capacity;
    return d;
}

}  // namespace

template <>
struct DefTraits<pidail_gail_def> {
    static constexpr const char* name = "pidail_gail_def";
    static pidail_gail_def defaults() { return write_gail(GailOptions{}); }
};

namespace {

GailOptions gail_options(const pidail_gail_def& d) {
    // The embedded PPO def is filled by our own _init; one with another
    // size was not.
    if (d.ppo.struct_size != sizeof(pidail_ppo_def)) {
        fail(ErrorKind::bad_def, "def->ppo.struct_size is ", d.ppo.struct_size, "; expected ", sizeof(pidail_ppo_def),
             " (initialise the pidail_gail_def with pidail_gail_def_init())");
    }
    GailOptions o;
    o.ppo = ppo_options(d.ppo, "def->ppo.");
    read_network(d.reward_net.network, "def->reward_net.network", o.reward_net.hidden, o.reward_net.activation);
    o.reward_net.use_next_obs = d.reward_net.use_next_obs;
    o.reward_net.use_done = d.reward_net.use_done;
    o.reward_net.normalize_input = d.reward_net.normalize_input;
    o.disc_learning_rate = d.disc_learning_rate;
    o.disc_max_grad_norm = d.disc_max_grad_norm;
    o.demo_batch_size = d.demo_batch_size;
    o.n_disc_updates_per_round = d.n_disc_updates_per_round;
    o.gen_replay_buffer_capacity = d.gen_replay_buffer_capacity;
    return o;
}

template <class Train>
void train(const pidail_dataset* demos, const pidail_gail_def* def, pidail_policy** out, const Train& run) {
    require_non_null(demos, "demos");
    train_into(def, out, gail_options, run);
}

}  // namespace
}  // namespace pidail::capi

using pidail::capi::guarded;
using pidail::capi::require_non_null;

PIDAIL_DEFINE_DEF_INIT(gail);

extern "C" {

PIDAIL_API pidail_status pidail_gail_def_preset(pidail_gail_def* def, size_t size, const char* name) {
    return guarded(__func__, [&] {
        require_non_null(def, "def");
        require_non_null(name, "name");
        pidail::capi::check_def_size<pidail_gail_def>(size, "size");
        pidail_gail_def filled = pidail::capi::write_gail(pidail::gail_preset(name));
        filled.struct_size = static_cast<uint32_t>(size);
        std::memcpy(static_cast<void*>(def), &filled, size);
    });
}

PIDAIL_API pidail_status pidail_gail_train(pidail_env* env, const pidail_dataset* demos, const pidail_gail_def* def,
                                           pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        pidail::capi::train(demos, def, out, [&](const pidail::GailOptions& o, const char* name) {
            return pidail::train_gail(*env->value, demos->value, o, name);
        });
    });
}

PIDAIL_API pidail_status pidail_gail_train_vec(pidail_vec_env* env, const pidail_dataset* demos,
                                               const pidail_gail_def* def, pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        pidail::capi::train(demos, def, out, [&](const pidail::GailOptions& o, const char* name) {
            return pidail::train_gail(*env->value, demos->value, o, name);
        });
    });
}

}  // extern "C"
