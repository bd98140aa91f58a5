#include "learn/off_policy.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "learn/evaluate.hpp"

namespace pidail {

void check_off_policy_options(const OffPolicyOptions& o, const char* name) {
    if (o.hidden.empty() || o.hidden.size() > 8) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.network has ", o.hidden.size(),
             " hidden layers; expected 1 .. 8");
    }
    for (size_t i = 0; i < o.hidden.size(); ++i) {
        if (o.hidden[i] < 1 || o.hidden[i] > (1 << 16)) {
            fail(ErrorKind::invalid_argument, name, ".off_policy.network.hidden[", i, "] is ", o.hidden[i],
                 "; expected 1 .. 65536");
        }
    }
    if (o.total_steps < 0)
        fail(ErrorKind::invalid_argument, name, ".off_policy.schedule.total_steps is ", o.total_steps,
             "; expected >= 0");
    if (o.batch_size < 2 || o.batch_size > (1 << 16)) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.replay.batch_size is ", o.batch_size,
             "; expected 2 .. 65536");
    }
    if (!(o.learning_rate > 0.0 && std::isfinite(o.learning_rate))) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.optimizer.learning_rate is ", o.learning_rate,
             "; expected > 0");
    }
    if (!(o.gamma >= 0.0 && o.gamma <= 1.0)) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.gamma is ", o.gamma, "; expected 0 .. 1");
    }
    if (o.target_update < 1) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.target.update_every is ", o.target_update,
             "; expected >= 1");
    }
    if (!(o.target_tau > 0.0 && o.target_tau <= 1.0)) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.target.tau is ", o.target_tau, "; expected (0, 1]");
    }
    if (o.buffer_size < 1 || o.buffer_size > (int64_t{1} << 32)) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.replay.buffer_size is ", o.buffer_size,
             "; expected 1 .. 2^32");
    }
    if (o.train_every < 1) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.schedule.train_every is ", o.train_every,
             "; expected >= 1");
    }
    if (!(o.max_grad_norm >= 0.0)) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.optimizer.max_grad_norm is ", o.max_grad_norm,
             "; expected >= 0");
    }
}

void check_eval_env(const Env& env, const OffPolicyOptions& o, const char* name) {
    check_eval_schedule(env, o.eval_env, o.eval_episodes, o.eval_every, o.eval_seed,
                        std::string(name) + ".off_policy.eval");
}

void check_vector_env(const VectorEnv& vec, const OffPolicyOptions& o, const char* name) {
    if (o.buffer_size <= vec.size()) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.replay.buffer_size is ", o.buffer_size, " for ",
             vec.size(), " copies; expected more than the copies");
    }
    check_seed_range(o.seed, static_cast<uint64_t>(vec.size()), "copies", std::string(name) + ".off_policy.seed");
}

void polyak_update(std::vector<float>& target, const std::vector<float>& online, double tau) {
    if (tau == 1.0) {
        target = online;
        return;
    }
    const auto t = static_cast<float>(tau);
    for (size_t i = 0; i < target.size(); ++i) target[i] = t * online[i] + (1.0f - t) * target[i];
}

}  // namespace pidail
