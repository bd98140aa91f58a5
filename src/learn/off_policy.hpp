// What every learner that learns from a replay of transitions while it acts
// (DQfD, SQIL, SAC) shares: the options of the C API's
// pidail_off_policy_def, and their checks. The messages name the fields by
// their path in that def (`name`.off_policy.replay.batch_size), which is
// where a C caller set them.
#pragma once

#include <cstdint>
#include <vector>

#include "core/progress.hpp"
#include "env/env.hpp"
#include "env/vector_env.hpp"
#include "nn/mlp.hpp"

namespace pidail {

// The defaults are the value learners'; SacOptions sets SAC's.
struct OffPolicyOptions {
    std::vector<int32_t> hidden{256, 256};  // rl-baselines3-zoo's DQN network for CartPole and LunarLander
    Activation activation = Activation::relu;
    int64_t total_steps = 100000;  // environment steps
    int32_t batch_size = 64;
    double learning_rate = 5e-4;
    double gamma = 0.99;
    // Every target_update gradient steps: target <- tau * online + (1 - tau)
    // * target (tau = 1: a hard copy).
    int64_t target_update = 500;
    double target_tau = 1.0;
    int64_t buffer_size = 100000;  // agent transitions kept (demonstrations are kept apart)
    int32_t train_every = 1;       // environment steps per gradient step
    double max_grad_norm = 10.0;   // global gradient-norm clipping (SB3's DQN default); 0: none
    uint64_t seed = 0;
    // Optional evaluation of the deterministic policy every eval_every
    // environment steps (and at the end), reported as the metric
    // eval_return and kept in the learning curve.
    Env* eval_env = nullptr;
    int32_t eval_episodes = 10;
    int64_t eval_every = 10000;
    uint64_t eval_seed = 0;
    Progress progress;
};

// Error(invalid_argument) naming `name`'s field for an option out of range.
void check_off_policy_options(const OffPolicyOptions& o, const char* name);

// The evaluation options against the training env: a separate env
// (evaluation resets it) with the same spaces (Error(shape)), episodes and
// interval >= 1, seeds that do not wrap.
void check_eval_env(const Env& env, const OffPolicyOptions& o, const char* name);

// A vector env's own conditions: a buffer larger than the copy count, and
// first-reset seeds seed + i that do not wrap.
void check_vector_env(const VectorEnv& vec, const OffPolicyOptions& o, const char* name);

// Polyak averaging of a target network's parameters: target <- tau *
// online + (1 - tau) * target; tau = 1 copies.
void polyak_update(std::vector<float>& target, const std::vector<float>& online, double tau);

}  // namespace pidail
