#include "capi/callback_policy.hpp"

#include <cmath>

#include "capi/barrier.hpp"
#include "capi/callback_env.hpp"

namespace pidail::capi {

namespace {

int32_t checked_obs_dim(const pidail_policy_callbacks& c) {
    if (c.act == nullptr) fail(ErrorKind::invalid_argument, "callbacks->act is NULL");
    if (c.obs_dim < 1 || c.obs_dim > (1 << 20)) {
        fail(ErrorKind::invalid_argument, "callbacks->obs_dim is ", c.obs_dim, "; expected 1 .. 2^20");
    }
    return c.obs_dim;
}

}  // namespace

CallbackPolicy::CallbackPolicy(const pidail_policy_callbacks& callbacks)
    : Policy(checked_obs_dim(callbacks), space_from(callbacks.action_space, "callbacks->action_space")),
      callbacks_(callbacks) {}

CallbackPolicy::~CallbackPolicy() {
    if (callbacks_.destroy != nullptr) callbacks_.destroy(callbacks_.user_data);
}

void CallbackPolicy::act(const float* obs, float* action) const {
    const pidail_status status = callbacks_.act(callbacks_.user_data, obs, action);
    if (status != PIDAIL_OK) {
        fail(kind_of(status), "the policy's act callback returned ", status, " (", pidail_status_string(status), ")");
    }
    const Space& a = action_space();
    if (a.kind == SpaceKind::discrete) {
        const float v = action[0];
        if (!(v >= 0.0f && v < static_cast<float>(a.n)) || v != std::floor(v)) {
            fail(ErrorKind::invalid_argument, "the policy's act callback wrote action ", v, "; expected an index 0 .. ",
                 a.n - 1);
        }
        return;
    }
    for (int32_t j = 0; j < a.dim; ++j) {
        if (!std::isfinite(action[j])) {
            fail(ErrorKind::invalid_argument, "the policy's act callback wrote action[", j, "] = ", action[j]);
        }
    }
}

}  // namespace pidail::capi
