#include "learn/ppo.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/blas_threads.hpp"
#include "core/error.hpp"
#include "learn/evaluate.hpp"
#include "learn/ppo_trainer.hpp"

namespace pidail {

double scheduled(double initial, ScheduleShape shape, double progress_remaining) {
    if (shape == ScheduleShape::constant) return initial;
    return initial * std::clamp(progress_remaining, 0.0, 1.0);
}

namespace {

void check_network(const std::vector<int32_t>& hidden, const char* name, const char* field) {
    if (hidden.empty() || hidden.size() > 8) {
        fail(ErrorKind::invalid_argument, name, ".", field, ".n_hidden is ", hidden.size(), "; expected 1 .. 8");
    }
    for (size_t i = 0; i < hidden.size(); ++i) {
        if (hidden[i] < 1 || hidden[i] > (1 << 16)) {
            fail(ErrorKind::invalid_argument, name, ".", field, ".hidden[", i, "] is ", hidden[i],
                 "; expected 1 .. 65536");
        }
    }
}

// Error(invalid_argument) naming `field` unless `ok` (false for NaN, as
// every comparison with it is).
void require(bool ok, double v, const char* name, const char* field, const char* expected) {
    if (!ok) fail(ErrorKind::invalid_argument, name, ".", field, " is ", v, "; expected ", expected);
}

bool finite_at_least(double v, double low) {
    return std::isfinite(v) && v >= low;
}

void check_eval(const PpoOptions& o, const Env& env, const char* name) {
    check_eval_schedule(env, o.eval_env, o.eval_episodes, o.eval_every, o.eval_seed, std::string(name) + ".eval");
}

}  // namespace

void check_ppo_options(const PpoOptions& o, const Env& env, int32_t copies, const char* name) {
    check_network(o.policy_hidden, name, "policy_network");
    check_network(o.value_hidden, name, "value_network");
    if (o.total_steps < 0) {
        fail(ErrorKind::invalid_argument, name, ".total_steps is ", o.total_steps, "; expected >= 0");
    }
    // A rollout's slots (n_steps x copies) are kept in memory with their
    // observations three times over: 2^26 slots is far beyond any tuned setting.
    constexpr int64_t kMaxSlots = int64_t{1} << 26;
    if (o.n_steps < 1 || static_cast<int64_t>(o.n_steps) * copies > kMaxSlots) {
        fail(ErrorKind::invalid_argument, name, ".n_steps is ", o.n_steps, " for ", copies,
             " copies; expected 1 .. 2^26 / copies");
    }
    if (o.normalize_advantage && static_cast<int64_t>(o.n_steps) * copies < 2) {
        fail(ErrorKind::invalid_argument, name, ".n_steps is ", o.n_steps, " for ", copies,
             " copy: normalize_advantage needs rollouts of 2 or more steps");
    }
    const int32_t least_batch = o.normalize_advantage ? 2 : 1;
    if (o.batch_size < least_batch || o.batch_size > (1 << 24)) {
        fail(ErrorKind::invalid_argument, name, ".batch_size is ", o.batch_size, "; expected ", least_batch, " .. 2^24",
             o.normalize_advantage ? " (normalize_advantage needs 2 or more)" : "");
    }
    if (o.n_epochs < 1 || o.n_epochs > 100000) {
        fail(ErrorKind::invalid_argument, name, ".n_epochs is ", o.n_epochs, "; expected 1 .. 100000");
    }
    require(std::isfinite(o.learning_rate) && o.learning_rate > 0.0, o.learning_rate, name, "optimizer.learning_rate",
            "> 0");
    require(finite_at_least(o.max_grad_norm, 0.0), o.max_grad_norm, name, "optimizer.max_grad_norm",
            ">= 0 (0: no clipping)");
    require(o.gamma >= 0.0 && o.gamma <= 1.0, o.gamma, name, "gamma", "0 .. 1");
    require(o.gae_lambda >= 0.0 && o.gae_lambda <= 1.0, o.gae_lambda, name, "gae_lambda", "0 .. 1");
    require(std::isfinite(o.clip_range) && o.clip_range > 0.0, o.clip_range, name, "clip_range", "> 0");
    require(finite_at_least(o.clip_range_vf, 0.0), o.clip_range_vf, name, "clip_range_vf",
            ">= 0 (0: no value clipping)");
    require(finite_at_least(o.ent_coef, 0.0), o.ent_coef, name, "ent_coef", ">= 0");
    require(finite_at_least(o.vf_coef, 0.0), o.vf_coef, name, "vf_coef", ">= 0");
    require(finite_at_least(o.target_kl, 0.0), o.target_kl, name, "target_kl", ">= 0 (0: no early stop)");
    require(o.log_std_init >= -20.0 && o.log_std_init <= 20.0, o.log_std_init, name, "log_std_init", "-20 .. 20");
    require(o.clip_observations > 0.0, o.clip_observations, name, "clip_observations", "> 0");
    require(o.clip_rewards > 0.0, o.clip_rewards, name, "clip_rewards", "> 0");
    check_seed_range(o.seed, static_cast<uint64_t>(copies), "copies", std::string(name) + ".seed");
    check_eval(o, env, name);
}

PpoResult train_ppo(Env& env, const PpoOptions& options, const char* name) {
    const SingleThreadedBlas one_blas_thread;  // held for the whole run, not toggled per product
    PpoTrainer trainer(env, options, name);
    while (!trainer.finished()) {
        trainer.collect();
        trainer.update();
    }
    return trainer.finish();
}

PpoResult train_ppo(VectorEnv& vec, const PpoOptions& options, const char* name) {
    const SingleThreadedBlas one_blas_thread;  // held for the whole run, not toggled per product
    PpoTrainer trainer(vec, options, name);
    while (!trainer.finished()) {
        trainer.collect();
        trainer.update();
    }
    return trainer.finish();
}

}  // namespace pidail
