// C shims for pidail/policy.h: acting, policy files, host policies, evaluation.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "capi/barrier.hpp"
#include "capi/callback_policy.hpp"
#include "capi/handles.hpp"
#include "capi/matrix_views.hpp"
#include "capi/outputs.hpp"
#include "cluster/points.hpp"
#include "learn/evaluate.hpp"
#include "learn/policy_file.hpp"

namespace pidail::capi {
namespace {

const Policy& policy_of(const pidail_policy* p) {
    require_non_null(p, "p");
    return p->get();
}

void check_observation(const Policy& p, const float* obs, size_t obs_len) {
    require_non_null(obs, "obs");
    if (obs_len != static_cast<size_t>(p.obs_dim())) {
        fail(ErrorKind::shape, "obs_len is ", obs_len, " but the policy takes observations of ", p.obs_dim(),
             " values");
    }
    for (size_t j = 0; j < obs_len; ++j) {
        if (!std::isfinite(obs[j])) fail(ErrorKind::invalid_argument, "obs[", j, "] is ", obs[j]);
    }
}

}  // namespace
}  // namespace pidail::capi

using pidail::ErrorKind;
using pidail::fail;
using pidail::capi::guarded;
using pidail::capi::require_non_null;

extern "C" {

PIDAIL_API int32_t pidail_policy_observation_dim(const pidail_policy* p) {
    return p == nullptr || !p->value ? 0 : p->value->obs_dim();
}

PIDAIL_API pidail_status pidail_policy_action_space(const pidail_policy* p, pidail_space* out) {
    return guarded(__func__, [&] { pidail::capi::describe(pidail::capi::policy_of(p).action_space(), out); });
}

PIDAIL_API pidail_status pidail_policy_act(const pidail_policy* p, const float* obs, size_t obs_len, float* action_out,
                                           size_t capacity) {
    return guarded(__func__, [&] {
        const pidail::Policy& policy = pidail::capi::policy_of(p);
        pidail::capi::check_observation(policy, obs, obs_len);
        require_non_null(action_out, "action_out");
        pidail::capi::check_capacity(capacity, static_cast<uint64_t>(policy.action_space().size()),
                                     "the action's floats");
        policy.act(obs, action_out);
    });
}

PIDAIL_API pidail_status pidail_policy_act_discrete(const pidail_policy* p, const float* obs, size_t obs_len,
                                                    int32_t* action_out) {
    return guarded(__func__, [&] {
        const pidail::Policy& policy = pidail::capi::policy_of(p);
        pidail::capi::check_observation(policy, obs, obs_len);
        require_non_null(action_out, "action_out");
        if (policy.action_space().kind != pidail::SpaceKind::discrete) {
            fail(ErrorKind::unsupported, "the policy's actions are ", policy.action_space().describe(),
                 ": use pidail_policy_act");
        }
        *action_out = policy.act_discrete(obs);
    });
}

PIDAIL_API pidail_status pidail_policy_act_batch(const pidail_policy* p, const pidail_matrix_view* obs,
                                                 float* actions_out, size_t capacity) {
    return guarded(__func__, [&] {
        const pidail::Policy& policy = pidail::capi::policy_of(p);
        const pidail::StridedPoints points = pidail::capi::points_from(obs, "obs");
        require_non_null(actions_out, "actions_out");
        pidail::check_strided_points(points, "obs");
        if (points.cols != policy.obs_dim()) {
            fail(ErrorKind::shape, "obs->cols is ", points.cols, " but the policy takes observations of ",
                 policy.obs_dim(), " values");
        }
        const auto per_action = static_cast<uint64_t>(policy.action_space().size());
        pidail::capi::check_capacity(capacity, static_cast<uint64_t>(points.rows) * per_action,
                                     "rows x the action's floats");
        const pidail::PointMatrix dense = pidail::copy_points(points, "obs");
        policy.act_batch(dense.row(0), points.rows, actions_out);
    });
}

PIDAIL_API pidail_status pidail_policy_save(const pidail_policy* p, const char* path) {
    return guarded(__func__, [&] {
        const pidail::Policy& policy = pidail::capi::policy_of(p);
        const std::string file = pidail::capi::require_path(path, "path");
        pidail::save_policy(policy, file);
    });
}

PIDAIL_API pidail_status pidail_policy_load(const char* path, pidail_policy** out) {
    return guarded(__func__, [&] {
        const std::string file = pidail::capi::require_path(path, "path");
        require_non_null(out, "out");
        auto policy = std::make_unique<pidail_policy>(pidail::load_policy(file));
        *out = policy.release();
    });
}

PIDAIL_API pidail_status pidail_policy_clone(const pidail_policy* p, pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(p, "p");
        require_non_null(out, "out");
        static_cast<void>(p->get());  // a spent lent handle is Error(state)
        *out = new pidail_policy(p->value);
    });
}

PIDAIL_API void pidail_policy_free(pidail_policy* p) {
    if (p != nullptr && p->lent) return;  // a progress report's snapshot: not the host's to free
    delete p;
}

PIDAIL_API pidail_status pidail_policy_create_custom(const pidail_policy_callbacks* callbacks, pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(callbacks, "callbacks");
        require_non_null(out, "out");
        const pidail_policy_callbacks table =
            pidail::capi::read_caller_struct(callbacks, "callbacks", "pidail_policy_callbacks");
        // The handle first: once the CallbackPolicy exists, freeing it calls
        // the host's destroy, which a failed call must not do.
        auto handle = std::make_unique<pidail_policy>(nullptr);
        handle->value = std::make_unique<pidail::capi::CallbackPolicy>(table);
        *out = handle.release();
    });
}

PIDAIL_API pidail_status pidail_evaluate(const pidail_policy* p, pidail_env* env, int32_t episodes, uint64_t seed,
                                         pidail_eval_result* out) {
    return guarded(__func__, [&] {
        require_non_null(p, "p");
        require_non_null(env, "env");
        require_non_null(out, "out");
        pidail::capi::check_out_size(out, "pidail_eval_result");
        const pidail::EvalResult r = pidail::evaluate(p->get(), *env->value, episodes, seed);
        pidail_eval_result v{};
        v.episodes = r.episodes;
        v.mean_return = r.mean_return;
        v.std_return = r.std_return;
        v.stderr_return = r.stderr_return;
        v.mean_length = r.mean_length;
        pidail::capi::write_out(out, v);
    });
}

}  // extern "C"
