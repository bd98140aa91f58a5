// C shims for the learners of pidail/learn.h: behavior cloning, tabular
// learners, DQfD, SQIL and SAC.
#include <memory>
#include <string>

#include "capi/barrier.hpp"
#include "capi/defs.hpp"
#include "capi/handles.hpp"
#include "capi/network_def.hpp"
#include "capi/outputs.hpp"
#include "capi/progress_adapter.hpp"
#include "capi/train_shim.hpp"
#include "learn/bc.hpp"
#include "learn/sac/sac.hpp"
#include "learn/sac/sqil_sac.hpp"
#include "learn/tabular.hpp"
#include "learn/value_learners.hpp"

namespace pidail::capi {

// The network, optimiser and evaluation parts every learner def shares
// (BC's at its top level, the off-policy learners' in off_policy).
template <class Part, class Options>
void fill_network_and_eval(Part& d, const Options& o) {
    write_network(d.network, o.hidden, o.activation);
    d.optimizer.learning_rate = o.learning_rate;
    d.optimizer.max_grad_norm = o.max_grad_norm;
    d.eval.env = nullptr;
    d.eval.episodes = o.eval_episodes;
    d.eval.every = o.eval_every;
    d.eval.seed = o.eval_seed;
    d.progress = nullptr;
    d.user_data = nullptr;
}

template <>
struct DefTraits<pidail_bc_def> {
    static constexpr const char* name = "pidail_bc_def";
    static pidail_bc_def defaults() {
        const BcOptions o;
        pidail_bc_def d{};
        d.struct_size = sizeof d;
        fill_network_and_eval(d, o);
        d.epochs = o.epochs;
        d.batch_size = o.batch_size;
        d.ent_weight = o.ent_weight;
        d.l2_weight = o.l2_weight;
        d.normalize_observations = o.normalize_observations;
        d.seed = o.seed;
        return d;
    }
};

template <>
struct DefTraits<pidail_tabular_def> {
    static constexpr const char* name = "pidail_tabular_def";
    static pidail_tabular_def defaults() {
        const TabularOptions o;
        pidail_tabular_def d{};
        d.struct_size = sizeof d;
        d.grid_bins = o.grid_bins;
        d.learning_rate = o.learning_rate;
        d.gamma = o.gamma;
        d.epsilon = o.epsilon;
        d.q_steps = o.q_steps;
        d.seed = o.seed;
        d.progress = nullptr;
        d.user_data = nullptr;
        return d;
    }
};

// The defaults of the part every off-policy learner's def shares.
pidail_off_policy_def off_policy_defaults(const OffPolicyOptions& o) {
    pidail_off_policy_def d{};
    fill_network_and_eval(d, o);
    d.replay.buffer_size = o.buffer_size;
    d.replay.batch_size = o.batch_size;
    d.target.update_every = o.target_update;
    d.target.tau = o.target_tau;
    d.schedule.total_steps = o.total_steps;
    d.schedule.train_every = o.train_every;
    d.gamma = o.gamma;
    d.seed = o.seed;
    return d;
}

template <>
struct DefTraits<pidail_dqfd_def> {
    static constexpr const char* name = "pidail_dqfd_def";
    static pidail_dqfd_def defaults() {
        const DqfdOptions o;
        pidail_dqfd_def d{};
        d.struct_size = sizeof d;
        d.off_policy = off_policy_defaults(o);
        d.dueling = o.dueling;
        d.pretrain_steps = o.pretrain_steps;
        d.n_step = o.n_step;
        d.margin = o.margin;
        d.lambda_n = o.lambda_n;
        d.lambda_e = o.lambda_e;
        d.lambda_l2 = o.lambda_l2;
        d.per_alpha = o.per_alpha;
        d.per_beta0 = o.per_beta0;
        d.per_eps = o.per_eps;
        d.demo_bonus = o.demo_bonus;
        d.epsilon_start = o.epsilon_start;
        d.epsilon_end = o.epsilon_end;
        d.epsilon_decay_steps = o.epsilon_decay_steps;
        return d;
    }
};

template <>
struct DefTraits<pidail_sqil_def> {
    static constexpr const char* name = "pidail_sqil_def";
    static pidail_sqil_def defaults() {
        const SqilOptions o;
        pidail_sqil_def d{};
        d.struct_size = sizeof d;
        d.off_policy = off_policy_defaults(o);
        d.temperature = o.temperature;
        return d;
    }
};

template <>
struct DefTraits<pidail_sac_def> {
    static constexpr const char* name = "pidail_sac_def";
    static pidail_sac_def defaults() {
        const SacOptions o;
        pidail_sac_def d{};
        d.struct_size = sizeof d;
        d.off_policy = off_policy_defaults(o);
        d.learning_starts = o.learning_starts;
        d.gradient_steps = o.gradient_steps;
        d.learn_ent_coef = o.learn_ent_coef;
        d.ent_coef = o.ent_coef;
        d.auto_target_entropy = o.auto_target_entropy;
        d.target_entropy = o.target_entropy;
        return d;
    }
};

template <>
struct DefTraits<pidail_sqil_sac_def> {
    static constexpr const char* name = "pidail_sqil_sac_def";
    static pidail_sqil_sac_def defaults() {
        const SqilSacOptions o;
        pidail_sqil_sac_def d{};
        d.struct_size = sizeof d;
        d.sac = DefTraits<pidail_sac_def>::defaults();
        d.demo_fraction = o.demo_fraction;
        return d;
    }
};

namespace {

BcOptions bc_options(const pidail_bc_def& d) {
    BcOptions o;
    read_network(d.network, "def->network", o.hidden, o.activation);
    o.epochs = d.epochs;
    o.batch_size = d.batch_size;
    o.learning_rate = d.optimizer.learning_rate;
    o.max_grad_norm = d.optimizer.max_grad_norm;
    o.ent_weight = d.ent_weight;
    o.l2_weight = d.l2_weight;
    o.normalize_observations = d.normalize_observations;
    o.seed = d.seed;
    if (d.eval.env != nullptr) {
        o.eval_env = d.eval.env->value.get();
        o.eval_episodes = d.eval.episodes;
        if (d.eval.every < 1 || d.eval.every > INT32_MAX) {
            fail(ErrorKind::invalid_argument, "def->eval.every is ", d.eval.every, "; expected >= 1");
        }
        o.eval_every = static_cast<int32_t>(d.eval.every);
        o.eval_seed = d.eval.seed;
    }
    o.progress = progress_from(d.progress, d.user_data);
    return o;
}

// The off-policy part of a def, into the options every such learner shares.
// `field` names the part in messages.
void read_off_policy(const pidail_off_policy_def& d, OffPolicyOptions& o,
                     const std::string& field = "def->off_policy") {
    read_network(d.network, (field + ".network").c_str(), o.hidden, o.activation);
    o.learning_rate = d.optimizer.learning_rate;
    o.max_grad_norm = d.optimizer.max_grad_norm;
    o.buffer_size = d.replay.buffer_size;
    o.batch_size = d.replay.batch_size;
    o.target_update = d.target.update_every;
    o.target_tau = d.target.tau;
    o.total_steps = d.schedule.total_steps;
    o.train_every = d.schedule.train_every;
    o.gamma = d.gamma;
    o.seed = d.seed;
    if (d.eval.env != nullptr) {
        o.eval_env = d.eval.env->value.get();
        o.eval_episodes = d.eval.episodes;
        o.eval_every = d.eval.every;
        o.eval_seed = d.eval.seed;
    }
    o.progress = progress_from(d.progress, d.user_data);
}

DqfdOptions dqfd_options(const pidail_dqfd_def& d) {
    DqfdOptions o;
    read_off_policy(d.off_policy, o);
    o.dueling = d.dueling;
    o.pretrain_steps = d.pretrain_steps;
    o.n_step = d.n_step;
    o.margin = d.margin;
    o.lambda_n = d.lambda_n;
    o.lambda_e = d.lambda_e;
    o.lambda_l2 = d.lambda_l2;
    o.per_alpha = d.per_alpha;
    o.per_beta0 = d.per_beta0;
    o.per_eps = d.per_eps;
    o.demo_bonus = d.demo_bonus;
    o.epsilon_start = d.epsilon_start;
    o.epsilon_end = d.epsilon_end;
    o.epsilon_decay_steps = d.epsilon_decay_steps;
    return o;
}

SqilOptions sqil_options(const pidail_sqil_def& d) {
    SqilOptions o;
    read_off_policy(d.off_policy, o);
    o.temperature = d.temperature;
    return o;
}

// SAC's def into options, its off_policy part named `field` in messages.
SacOptions sac_options_at(const pidail_sac_def& d, const std::string& field) {
    SacOptions o;
    read_off_policy(d.off_policy, o, field);
    o.learning_starts = d.learning_starts;
    o.gradient_steps = d.gradient_steps;
    o.learn_ent_coef = d.learn_ent_coef;
    o.ent_coef = d.ent_coef;
    o.auto_target_entropy = d.auto_target_entropy;
    o.target_entropy = d.target_entropy;
    return o;
}

SacOptions sac_options(const pidail_sac_def& d) {
    return sac_options_at(d, "def->off_policy");
}

SqilSacOptions sqil_sac_options(const pidail_sqil_sac_def& d) {
    // The embedded SAC def is filled by our own _init; one of another size was not.
    if (d.sac.struct_size != sizeof(pidail_sac_def)) {
        fail(ErrorKind::bad_def, "def->sac.struct_size is ", d.sac.struct_size, "; expected ", sizeof(pidail_sac_def),
             " (initialise the pidail_sqil_sac_def with pidail_sqil_sac_def_init())");
    }
    SqilSacOptions o;
    static_cast<SacOptions&>(o) = sac_options_at(d.sac, "def.sac.off_policy");
    o.demo_fraction = d.demo_fraction;
    return o;
}

}  // namespace
}  // namespace pidail::capi

using pidail::capi::guarded;
using pidail::capi::require_non_null;

PIDAIL_DEFINE_DEF_INIT(bc);
PIDAIL_DEFINE_DEF_INIT(tabular);
PIDAIL_DEFINE_DEF_INIT(dqfd);
PIDAIL_DEFINE_DEF_INIT(sqil);
PIDAIL_DEFINE_DEF_INIT(sac);
PIDAIL_DEFINE_DEF_INIT(sqil_sac);

extern "C" {

PIDAIL_API pidail_status pidail_bc_train(const pidail_dataset* demos, const pidail_bc_def* def, pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(demos, "demos");
        require_non_null(out, "out");
        const pidail_bc_def d = pidail::capi::read_def(def);
        const pidail::BcOptions o = pidail::capi::bc_options(d);
        auto policy = std::make_unique<pidail_policy>(
            pidail::train_bc(demos->value, o, def == nullptr ? "def (NULL, so the default)" : "def"));
        *out = policy.release();
    });
}

PIDAIL_API pidail_status pidail_dqfd_train(pidail_env* env, const pidail_dataset* demos, const pidail_dqfd_def* def,
                                           pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        pidail::capi::train_into(def, out, pidail::capi::dqfd_options, [&](const auto& o, const char* name) {
            return pidail::train_dqfd(*env->value, demos != nullptr ? &demos->value : nullptr, o, name);
        });
    });
}

PIDAIL_API pidail_status pidail_dqfd_train_vec(pidail_vec_env* env, const pidail_dataset* demos,
                                               const pidail_dqfd_def* def, pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        pidail::capi::train_into(def, out, pidail::capi::dqfd_options, [&](const auto& o, const char* name) {
            return pidail::train_dqfd(*env->value, demos != nullptr ? &demos->value : nullptr, o, name);
        });
    });
}

PIDAIL_API pidail_status pidail_sqil_train(pidail_env* env, const pidail_dataset* demos, const pidail_sqil_def* def,
                                           pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        require_non_null(demos, "demos");
        pidail::capi::train_into(def, out, pidail::capi::sqil_options, [&](const auto& o, const char* name) {
            return pidail::train_sqil(*env->value, demos->value, o, name);
        });
    });
}

PIDAIL_API pidail_status pidail_sqil_train_vec(pidail_vec_env* env, const pidail_dataset* demos,
                                               const pidail_sqil_def* def, pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        require_non_null(demos, "demos");
        pidail::capi::train_into(def, out, pidail::capi::sqil_options, [&](const auto& o, const char* name) {
            return pidail::train_sqil(*env->value, demos->value, o, name);
        });
    });
}

PIDAIL_API pidail_status pidail_sac_train(pidail_env* env, const pidail_sac_def* def, pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        pidail::capi::train_into(
            def, out, pidail::capi::sac_options,
            [&](const pidail::SacOptions& o, const char* name) { return pidail::train_sac(*env->value, o, name); });
    });
}

PIDAIL_API pidail_status pidail_sac_train_vec(pidail_vec_env* env, const pidail_sac_def* def, pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        pidail::capi::train_into(
            def, out, pidail::capi::sac_options,
            [&](const pidail::SacOptions& o, const char* name) { return pidail::train_sac(*env->value, o, name); });
    });
}

PIDAIL_API pidail_status pidail_sqil_sac_train(pidail_env* env, const pidail_dataset* demos,
                                               const pidail_sqil_sac_def* def, pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        require_non_null(demos, "demos");
        pidail::capi::train_into(def, out, pidail::capi::sqil_sac_options, [&](const auto& o, const char* name) {
            return pidail::train_sqil_sac(*env->value, demos->value, o, name);
        });
    });
}

PIDAIL_API pidail_status pidail_sqil_sac_train_vec(pidail_vec_env* env, const pidail_dataset* demos,
                                                   const pidail_sqil_sac_def* def, pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        require_non_null(demos, "demos");
        pidail::capi::train_into(def, out, pidail::capi::sqil_sac_options, [&](const auto& o, const char* name) {
            return pidail::train_sqil_sac(*env->value, demos->value, o, name);
        });
    });
}

PIDAIL_API pidail_status pidail_tabular_train(const pidail_dataset* demos, const pidail_clustering* states,
                                              const pidail_tabular_def* def, pidail_env* env, pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(demos, "demos");
        require_non_null(out, "out");
        const pidail_tabular_def d = pidail::capi::read_def(def);
        pidail::TabularOptions o;
        o.grid_bins = d.grid_bins;
        o.learning_rate = d.learning_rate;
        o.gamma = d.gamma;
        o.epsilon = d.epsilon;
        o.q_steps = d.q_steps;
        o.seed = d.seed;
        o.progress = pidail::capi::progress_from(d.progress, d.user_data);
        // The policy keeps its own copy, so the caller may free `states`.
        std::shared_ptr<const pidail::Clustering> clustering;
        if (states != nullptr) clustering = std::make_shared<pidail::Clustering>(states->value);
        auto policy = std::make_unique<pidail_policy>(
            pidail::train_tabular(demos->value, std::move(clustering), o, env == nullptr ? nullptr : env->value.get(),
                                  def == nullptr ? "def (NULL, so the default)" : "def"));
        *out = policy.release();
    });
}

}  // extern "C"
