// Behavior cloning with the `imitation` library's loss and defaults, so
// results compare: minimise -mean log pi(a|s) - ent_weight * H(pi) +
// l2_weight * ||theta||^2 / 2 over minibatches of the demonstrations, with
// Adam. Discrete actions: a categorical policy over the network's logits;
// continuous: a Gaussian with the network's output as mean and a learned
// state-independent log-std (SB3's policies, which `imitation` uses).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/progress.hpp"
#include "data/dataset.hpp"
#include "env/env.hpp"
#include "learn/evaluate.hpp"
#include "learn/mlp_policy.hpp"
#include "nn/adam.hpp"
#include "nn/mlp.hpp"

namespace pidail {

struct BcOptions {
    std::vector<int32_t> hidden{32, 32};  // imitation's FeedForward32Policy
    Activation activation = Activation::tanh;
    int32_t epochs = 10;
    int32_t batch_size = 32;
    double learning_rate = 1e-3;
    double ent_weight = 1e-3;
    double l2_weight = 0.0;
    double max_grad_norm = 0.0;  // 0: no clipping
    bool normalize_observations = true;
    uint64_t seed = 0;
    // Optional evaluation after each epoch (`every` epochs), reported as
    // the metric eval_return.
    Env* eval_env = nullptr;
    int32_t eval_episodes = 10;
    int32_t eval_every = 1;
    uint64_t eval_seed = 0;
    Progress progress;
};

// Error(invalid_argument) naming the option for a value out of range, or an
// empty dataset.
std::unique_ptr<MlpPolicy> train_bc(const Dataset& demos, const BcOptions& options, const char* name = "options");

}  // namespace pidail
