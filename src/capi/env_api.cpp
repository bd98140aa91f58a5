// C shims for pidail/env.h: built-in and host-defined environments, vector
// environments. Each checks its buffers before the environment moves, so a
// failed call changes nothing.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "capi/barrier.hpp"
#include "capi/callback_env.hpp"
#include "capi/handles.hpp"
#include "capi/outputs.hpp"
#include "env/canvas.hpp"
#include "env/registry.hpp"

namespace pidail::capi {
namespace {

// The common checks of the two step shims; returns the env.
Env& stepping(pidail_env* env, float* obs_out, size_t capacity, pidail_step_result* out) {
    require_non_null(env, "env");
    require_non_null(obs_out, "obs_out");
    require_non_null(out, "out");
    check_out_size(out, "pidail_step_result");
    Env& e = *env->value;
    check_capacity(capacity, static_cast<uint64_t>(e.obs_dim()), "the observation's floats");
    return e;
}

void write_result(const StepResult& r, pidail_step_result* out) {
    out->reward = r.reward;
    out->terminated = r.terminated;
    out->truncated = r.truncated;
}

}  // namespace
}  // namespace pidail::capi

using pidail::ErrorKind;
using pidail::fail;
using pidail::capi::guarded;
using pidail::capi::require_non_null;

extern "C" {

PIDAIL_API pidail_status pidail_env_make(const char* id, const char* options, pidail_env** out) {
    return guarded(__func__, [&] {
        require_non_null(id, "id");
        require_non_null(out, "out");
        *out = new pidail_env(pidail::make_env(id, options));
    });
}

PIDAIL_API pidail_status pidail_env_observation_space(const pidail_env* env, pidail_space* out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        pidail::capi::describe(env->value->observation_space(), out);
    });
}

PIDAIL_API pidail_status pidail_env_action_space(const pidail_env* env, pidail_space* out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        pidail::capi::describe(env->value->action_space(), out);
    });
}

PIDAIL_API pidail_status pidail_env_reset(pidail_env* env, uint64_t seed, float* obs_out, size_t capacity) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        require_non_null(obs_out, "obs_out");
        pidail::capi::check_capacity(capacity, static_cast<uint64_t>(env->value->obs_dim()),
                                     "the observation's floats");
        env->value->reset(seed, obs_out);
    });
}

PIDAIL_API pidail_status pidail_env_step(pidail_env* env, const float* action, size_t action_len, float* obs_out,
                                         size_t capacity, pidail_step_result* out) {
    return guarded(__func__, [&] {
        pidail::Env& e = pidail::capi::stepping(env, obs_out, capacity, out);
        require_non_null(action, "action");
        pidail::capi::write_result(e.step(action, action_len, obs_out), out);
    });
}

PIDAIL_API pidail_status pidail_env_step_discrete(pidail_env* env, int32_t action, float* obs_out, size_t capacity,
                                                  pidail_step_result* out) {
    return guarded(__func__, [&] {
        pidail::Env& e = pidail::capi::stepping(env, obs_out, capacity, out);
        pidail::capi::write_result(e.step_discrete(action, obs_out), out);
    });
}

PIDAIL_API pidail_status pidail_env_get_state(const pidail_env* env, double* state_out, size_t capacity,
                                              size_t* len_out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        require_non_null(len_out, "len_out");
        const std::vector<double> s = env->value->state();
        if (state_out != nullptr) {
            pidail::capi::check_capacity(capacity, s.size(), "the state's doubles");
            std::copy(s.begin(), s.end(), state_out);
        }
        *len_out = s.size();
    });
}

PIDAIL_API pidail_status pidail_env_set_state(pidail_env* env, const double* state, size_t len) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        require_non_null(state, "state");
        env->value->set_state(state, len);
    });
}

PIDAIL_API pidail_status pidail_env_info_names(const pidail_env* env, const char** names_out, size_t capacity,
                                               size_t* count_out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        require_non_null(count_out, "count_out");
        const std::vector<std::string>& names = env->value->info_names();
        if (names_out != nullptr) {
            pidail::capi::check_capacity(capacity, names.size(), "the info names");
            for (size_t i = 0; i < names.size(); ++i) names_out[i] = names[i].c_str();
        }
        *count_out = names.size();
    });
}

PIDAIL_API pidail_status pidail_env_info(const pidail_env* env, double* values_out, size_t capacity,
                                         size_t* count_out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        require_non_null(count_out, "count_out");
        const size_t n = env->value->info_names().size();
        if (values_out != nullptr) {
            pidail::capi::check_capacity(capacity, n, "the info values");
            env->value->info(values_out);
        }
        *count_out = n;
    });
}

PIDAIL_API pidail_status pidail_env_render(const pidail_env* env, uint8_t* rgb_out, size_t capacity, int32_t width,
                                           int32_t height) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        require_non_null(rgb_out, "rgb_out");
        // The size is judged before the buffer, so a caller learns of a
        // refused size without allocating for it.
        if (width < 1 || width > pidail::kMaxCanvasSide || height < 1 || height > pidail::kMaxCanvasSide) {
            fail(ErrorKind::invalid_argument, "width x height is ", width, " x ", height, "; each must be 1 .. ",
                 pidail::kMaxCanvasSide);
        }
        pidail::capi::check_capacity(capacity, static_cast<uint64_t>(width) * static_cast<uint64_t>(height) * 3u,
                                     "width x height RGB pixels' bytes");
        env->value->render(rgb_out, width, height);
    });
}

PIDAIL_API void pidail_env_free(pidail_env* env) {
    delete env;
}

PIDAIL_API pidail_status pidail_env_create_custom(const pidail_env_callbacks* callbacks, pidail_env** out) {
    return guarded(__func__, [&] {
        require_non_null(callbacks, "callbacks");
        require_non_null(out, "out");
        const pidail_env_callbacks table =
            pidail::capi::read_caller_struct(callbacks, "callbacks", "pidail_env_callbacks");
        // The handle first: once the CallbackEnv exists, freeing it calls
        // the host's destroy, which a failed call must not do.
        auto handle = std::make_unique<pidail_env>(nullptr);
        handle->value = std::make_unique<pidail::capi::CallbackEnv>(table);
        *out = handle.release();
    });
}

PIDAIL_API pidail_status pidail_vec_env_make(const char* id, const char* options, int32_t n, int32_t threads,
                                             pidail_vec_env** out) {
    return guarded(__func__, [&] {
        require_non_null(id, "id");
        require_non_null(out, "out");
        constexpr int32_t kMaxCopies = 65536;
        if (n < 1 || n > kMaxCopies) fail(ErrorKind::invalid_argument, "n is ", n, "; expected 1 .. ", kMaxCopies);
        if (threads < 0) fail(ErrorKind::invalid_argument, "threads is ", threads, "; expected >= 0 (0: one per core)");
        std::vector<std::unique_ptr<pidail::Env>> envs;
        envs.reserve(static_cast<size_t>(n));
        for (int32_t i = 0; i < n; ++i) envs.push_back(pidail::make_env(id, options));
        *out = new pidail_vec_env(std::make_unique<pidail::VectorEnv>(std::move(envs), threads));
    });
}

PIDAIL_API int32_t pidail_vec_env_size(const pidail_vec_env* v) {
    return v == nullptr ? 0 : v->value->size();
}

PIDAIL_API pidail_status pidail_vec_env_observation_space(const pidail_vec_env* v, pidail_space* out) {
    return guarded(__func__, [&] {
        require_non_null(v, "v");
        pidail::capi::describe(v->value->env(0).observation_space(), out);
    });
}

PIDAIL_API pidail_status pidail_vec_env_action_space(const pidail_vec_env* v, pidail_space* out) {
    return guarded(__func__, [&] {
        require_non_null(v, "v");
        pidail::capi::describe(v->value->env(0).action_space(), out);
    });
}

PIDAIL_API pidail_status pidail_vec_env_reset(pidail_vec_env* v, uint64_t seed, float* obs_out, size_t capacity) {
    return guarded(__func__, [&] {
        require_non_null(v, "v");
        require_non_null(obs_out, "obs_out");
        const pidail::VectorEnv& e = *v->value;
        pidail::capi::check_capacity(capacity,
                                     static_cast<uint64_t>(e.size()) * static_cast<uint64_t>(e.env(0).obs_dim()),
                                     "n observations' floats");
        v->value->reset(seed, obs_out);
    });
}

PIDAIL_API pidail_status pidail_vec_env_step(pidail_vec_env* v, const float* actions, size_t actions_len,
                                             float* obs_out, size_t obs_capacity, double* rewards, uint8_t* terminated,
                                             uint8_t* truncated, size_t n) {
    return guarded(__func__, [&] {
        require_non_null(v, "v");
        require_non_null(actions, "actions");
        require_non_null(obs_out, "obs_out");
        require_non_null(rewards, "rewards");
        require_non_null(terminated, "terminated");
        require_non_null(truncated, "truncated");
        const pidail::VectorEnv& e = *v->value;
        const auto copies = static_cast<uint64_t>(e.size());
        const auto action_size = static_cast<uint64_t>(e.env(0).action_space().size());
        if (actions_len != copies * action_size) {
            fail(ErrorKind::shape, "actions_len is ", actions_len, " but ", copies, " copies take ",
                 copies * action_size, " floats");
        }
        pidail::capi::check_capacity(obs_capacity, copies * static_cast<uint64_t>(e.env(0).obs_dim()),
                                     "n observations' floats");
        if (n != copies) fail(ErrorKind::shape, "n is ", n, " but the vector environment has ", copies, " copies");
        v->value->step(actions, obs_out, rewards, terminated, truncated);
    });
}

PIDAIL_API void pidail_vec_env_free(pidail_vec_env* v) {
    delete v;
}

}  // extern "C"
