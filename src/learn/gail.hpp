// Generative adversarial imitation learning (Ho & Ermon 2016) as the
// `imitation` library runs it (AdversarialTrainer + GAIL): rounds of one
// PPO rollout, whose rewards are replaced by the discriminator's
// softplus(logit) = -log(1 - D), then n_disc_updates_per_round Adam steps of
// the discriminator on demo_batch_size demonstrated transitions against as
// many from a replay of the last gen_replay_buffer_capacity generator
// transitions, then PPO's update. PPO itself is PpoTrainer's (collect,
// relabel, update); this file adds only the discriminator and the rounds.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/progress.hpp"
#include "data/dataset.hpp"
#include "env/env.hpp"
#include "env/vector_env.hpp"
#include "learn/mlp_policy.hpp"
#include "learn/ppo.hpp"
#include "learn/reward_net.hpp"
#include "learn/value_learners.hpp"

namespace pidail {

struct GailOptions {
    // The generator. Its total_steps, seed, evaluation and progress are the
    // whole run's: the progress callback hears stage "gail" once a round.
    PpoOptions ppo;
    RewardNetOptions reward_net;
    // imitation requires it; 1024 is its scripts' default and its docs
    // example's. At most the number of demonstrated transitions.
    int32_t demo_batch_size = 1024;
    int32_t n_disc_updates_per_round = 2;
    double disc_learning_rate = 1e-3;  // Adam with torch's defaults otherwise
    double disc_max_grad_norm = 0.0;   // 0: no clipping (imitation clips none)
    // Generator transitions the discriminator samples from (the newest
    // ones); 0: one rollout's worth (n_steps x copies), imitation's default.
    int64_t gen_replay_buffer_capacity = 0;
};

// What the discriminator's last round of updates saw (means over its updates).
struct DiscriminatorStats {
    double loss = 0.0;
    double accuracy = 0.0;         // of logit > 0 meaning expert, over both halves
    double accuracy_expert = 0.0;  // on the demonstrations
    double accuracy_gen = 0.0;     // on the generator's transitions
};

struct GailResult {
    std::unique_ptr<MlpPolicy> policy;
    LearningCurve curve;      // evaluations on the env's true reward
    DiscriminatorStats disc;  // the last round's
    double gen_reward = 0.0;  // the last rollout's mean learned reward
    int64_t env_steps = 0;
    int64_t rounds = 0;
    double train_return = 0.0;  // mean true return of the last 100 training episodes
};

// Error(invalid_argument) naming `name`'s field for a bad option;
// Error(shape) for demonstrations (or an evaluation env) whose spaces do not
// match the env's.
void check_gail(const Env& env, int32_t copies, const Dataset& demos, const GailOptions& o, const char* name);
// What check_gail checks without the demonstrations: every option (the
// discriminator's network size and replay memory included), the
// demo_batch_size only up to 2^24. For checking a configuration before
// there are demonstrations (experiments).
void check_gail_options(const Env& env, int32_t copies, const GailOptions& o, const char* name);

GailResult train_gail(Env& env, const Dataset& demos, const GailOptions& options, const char* name = "options");
// Every copy acts each step (PPO's vector-env semantics).
GailResult train_gail(VectorEnv& vec, const Dataset& demos, const GailOptions& options, const char* name = "options");

// Named settings from imitation (docs/learning.md says where each number
// comes from): "default" (AdversarialTrainer's defaults on SB3's PPO),
// "docs_cartpole" (its documentation's CartPole example, for 8 copies),
// "hopper", "walker2d", "halfcheetah", "ant" (its tuned seals settings, for
// 8 copies). Error(not_found) listing the names for any other.
GailOptions gail_preset(const std::string& name);
// The names gail_preset() knows, comma-separated.
const char* gail_preset_names();

}  // namespace pidail
