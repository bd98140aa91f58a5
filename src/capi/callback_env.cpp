#include "capi/callback_env.hpp"

#include <cmath>
#include <vector>

#include "capi/barrier.hpp"

namespace pidail::capi {

namespace {

void check_callback_status(pidail_status status, const char* callback) {
    if (status == PIDAIL_OK) return;
    fail(kind_of(status), "the environment's ", callback, " callback returned ", status, " (",
         pidail_status_string(status), ")");
}

}  // namespace

Space space_from(const pidail_space& s, const char* name) {
    const int32_t kind = enum_value(s.kind);
    Space out;
    if (kind == PIDAIL_SPACE_DISCRETE) {
        out = Space::discrete(s.n);
    } else if (kind == PIDAIL_SPACE_BOX) {
        if (s.dim < 1) fail(ErrorKind::invalid_argument, name, ".dim is ", s.dim, "; a box needs dim >= 1");
        if (s.low == nullptr || s.high == nullptr) {
            fail(ErrorKind::invalid_argument, name, ".low and .high must both point to dim bounds");
        }
        out = Space::box(std::vector<float>(s.low, s.low + s.dim), std::vector<float>(s.high, s.high + s.dim));
    } else {
        fail(ErrorKind::invalid_argument, name, ".kind is ", kind, "; expected PIDAIL_SPACE_DISCRETE or _BOX (0..1)");
    }
    check_space(out, name);
    return out;
}

namespace {

Space observation_of(const pidail_env_callbacks& c) {
    const Space s = space_from(c.observation_space, "callbacks->observation_space");
    if (s.kind != SpaceKind::box) {
        fail(ErrorKind::invalid_argument, "callbacks->observation_space must be a box (observations are floats)");
    }
    return s;
}

const pidail_env_callbacks& checked(const pidail_env_callbacks& c) {
    if (c.reset == nullptr) fail(ErrorKind::invalid_argument, "callbacks->reset is NULL");
    if (c.step == nullptr) fail(ErrorKind::invalid_argument, "callbacks->step is NULL");
    if (c.max_episode_steps < 0) {
        fail(ErrorKind::invalid_argument, "callbacks->max_episode_steps is ", c.max_episode_steps,
             "; expected >= 0 (0: no limit)");
    }
    return c;
}

}  // namespace

CallbackEnv::CallbackEnv(const pidail_env_callbacks& callbacks)
    : Env(observation_of(callbacks), space_from(callbacks.action_space, "callbacks->action_space"),
          checked(callbacks).max_episode_steps),
      callbacks_(callbacks) {}

CallbackEnv::~CallbackEnv() {
    if (callbacks_.destroy != nullptr) callbacks_.destroy(callbacks_.user_data);
}

void CallbackEnv::check_observation(const float* obs, const char* callback) const {
    for (int32_t j = 0; j < obs_dim(); ++j) {
        if (!std::isfinite(obs[j])) {
            fail(ErrorKind::invalid_argument, "the environment's ", callback, " callback wrote obs[", j,
                 "] = ", obs[j]);
        }
    }
}

void CallbackEnv::reset_model(uint64_t seed, float* obs) {
    check_callback_status(callbacks_.reset(callbacks_.user_data, seed, obs), "reset");
    check_observation(obs, "reset");
}

StepResult CallbackEnv::step_model(const float* continuous, int32_t discrete, float* obs) {
    const float index = static_cast<float>(discrete);
    pidail_step_result out{};
    out.struct_size = sizeof out;
    check_callback_status(callbacks_.step(callbacks_.user_data, continuous != nullptr ? continuous : &index, obs, &out),
                          "step");
    check_observation(obs, "step");
    if (!std::isfinite(out.reward)) {
        fail(ErrorKind::invalid_argument, "the environment's step callback set reward = ", out.reward);
    }
    StepResult r;
    r.reward = out.reward;
    r.terminated = out.terminated;
    r.truncated = out.truncated;
    return r;
}

}  // namespace pidail::capi
