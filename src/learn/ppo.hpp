// Proximal policy optimisation (Schulman et al. 2017) with SB3's defaults
// and semantics, so that rl-baselines3-zoo's tuned settings carry over:
// rollouts of n_steps per copy of the environment, GAE(lambda) with the
// value bootstrapped on time-limit truncation, n_epochs over shuffled
// minibatches of the clipped surrogate, an optionally clipped value loss and
// an entropy bonus, one global gradient-norm clip, Adam (eps 1e-5), linear
// schedules for the step size and the clip range, and VecNormalize-style
// running observation and reward normalisation (the observations' kept in
// the policy). Discrete (categorical) and continuous (diagonal Gaussian,
// state-independent log-std) actions. PpoTrainer (ppo_trainer.hpp) runs it
// in stages for callers that change the rewards between rollouts (GAIL).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/progress.hpp"
#include "env/env.hpp"
#include "env/vector_env.hpp"
#include "learn/mlp_policy.hpp"
#include "learn/ppo_model.hpp"
#include "learn/value_learners.hpp"
#include "nn/mlp.hpp"

namespace pidail {

// How a value changes over training: constant, or linear from its initial
// value to 0 at total_steps (rl-baselines3-zoo's lin_<value>).
enum class ScheduleShape { constant, linear };

// The value at `progress_remaining` (1 at the start, 0 at the end; clamped
// to 0 .. 1, so the last rollout of a budget that is not a multiple of the
// rollout size steps with 0 rather than a negative value).
double scheduled(double initial, ScheduleShape shape, double progress_remaining);

struct PpoOptions {
    std::vector<int32_t> policy_hidden{64, 64};  // SB3's pi network
    Activation policy_activation = Activation::tanh;
    std::vector<int32_t> value_hidden{64, 64};  // SB3's vf network
    Activation value_activation = Activation::tanh;
    int64_t total_steps = 100000;  // environment steps of all copies together
    int32_t n_steps = 2048;        // per copy per rollout
    int32_t batch_size = 64;
    int32_t n_epochs = 10;
    double learning_rate = 3e-4;
    ScheduleShape learning_rate_schedule = ScheduleShape::constant;
    double gamma = 0.99;
    double gae_lambda = 0.95;
    double clip_range = 0.2;
    ScheduleShape clip_range_schedule = ScheduleShape::constant;
    double clip_range_vf = 0.0;  // 0: the value loss is not clipped (SB3's None)
    bool normalize_advantage = true;
    double ent_coef = 0.0;
    double vf_coef = 0.5;
    double max_grad_norm = 0.5;  // 0: no clipping
    double target_kl = 0.0;      // > 0: stop a rollout's epochs once approx_kl > 1.5 target_kl
    double log_std_init = 0.0;   // continuous actions
    bool normalize_observations = false;
    bool normalize_rewards = false;
    double clip_observations = 10.0;
    double clip_rewards = 10.0;
    uint64_t seed = 0;
    // Optional deterministic evaluation each time the steps pass a multiple
    // of eval_every (and at the end), reported as eval_return.
    Env* eval_env = nullptr;
    int32_t eval_episodes = 10;
    int64_t eval_every = 10000;
    uint64_t eval_seed = 0;
    Progress progress;
};

struct PpoResult {
    std::unique_ptr<MlpPolicy> policy;
    LearningCurve curve;        // the evaluations
    PpoLossTerms final_loss;    // means over the last update's minibatches
    int64_t env_steps = 0;      // steps of all copies (a vector env's reset steps included)
    int64_t updates = 0;        // gradient steps
    double train_return = 0.0;  // mean env return of the last 100 finished training episodes
};

// Error(invalid_argument) naming `name`'s field for a bad option; Error(shape)
// for an evaluation env that does not match.
void check_ppo_options(const PpoOptions& o, const Env& env, int32_t copies, const char* name);

PpoResult train_ppo(Env& env, const PpoOptions& options, const char* name = "options");
// Every copy acts each step; copy i starts from reset(seed + i).
PpoResult train_ppo(VectorEnv& vec, const PpoOptions& options, const char* name = "options");

}  // namespace pidail
