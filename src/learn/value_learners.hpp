// Value-based learners for discrete actions that learn from demonstrations
// and interaction: DQfD (Hester et al. 2018) on a double-DQN core with
// optional dueling head, prioritised replay and n-step returns, which with
// no demonstrations is plain DQN; and SQIL (Reddy et al. 2020) as real soft
// Q-learning. Both train on one environment, built-in or a host's, or on
// every copy of a vector env, and hand back the greedy policy as a network
// policy.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/progress.hpp"
#include "data/dataset.hpp"
#include "env/env.hpp"
#include "env/vector_env.hpp"
#include "learn/mlp_policy.hpp"
#include "learn/off_policy.hpp"
#include "learn/training_monitor.hpp"
#include "nn/mlp.hpp"

namespace pidail {

// What DQfD and SQIL share: the options of every off-policy learner, with
// the value learners' defaults.
using QLearnerOptions = OffPolicyOptions;

struct DqfdOptions : QLearnerOptions {
    bool dueling = true;
    int64_t pretrain_steps = 10000;  // gradient steps on the demonstrations alone, before acting
    int32_t n_step = 10;
    double margin = 0.8;
    double lambda_n = 1.0;    // weight of the n-step TD loss
    double lambda_e = 1.0;    // weight of the large-margin loss
    double lambda_l2 = 1e-5;  // L2 on the weights, as Adam's (coupled) weight decay
    double per_alpha = 0.4;   // priority exponent; 0: uniform replay
    double per_beta0 = 0.6;   // importance-weight exponent, annealed linearly to 1
    double per_eps = 1e-3;    // priority floor
    double demo_bonus = 1.0;  // priority bonus of demonstrations (eps_d)
    double epsilon_start = 0.1;
    double epsilon_end = 0.01;
    int64_t epsilon_decay_steps = 10000;
};

struct SqilOptions : QLearnerOptions {
    double temperature = 1.0;  // alpha of the soft value alpha log sum exp(Q / alpha)
};

// Means over the last 1,000 gradient steps: the whole loss and DQfD's
// terms (unweighted; SQIL has only the TD term, its soft Bellman error).
struct QLossTerms {
    double total = 0.0;
    double td = 0.0;
    double n_step = 0.0;
    double margin = 0.0;
};

struct QTrainingResult {
    std::unique_ptr<MlpPolicy> policy;
    LearningCurve curve;
    QLossTerms final_loss;
    int64_t updates = 0;  // gradient steps taken
};

// demos may be null or empty (DQN); a non-empty dataset must have discrete
// actions and the env's observation size. Error(invalid_argument) naming
// `name`'s field for a bad option, Error(shape) for mismatched spaces.
QTrainingResult train_dqfd(Env& env, const Dataset* demos, const DqfdOptions& options, const char* name = "options");
// The same acting in every copy of a vector env each step (each copy's
// transitions an episode stream of their own; total_steps counts stored
// transitions of all copies). buffer_size must exceed the copy count.
QTrainingResult train_dqfd(VectorEnv& vec, const Dataset* demos, const DqfdOptions& options,
                           const char* name = "options");

// DQfD's core on stored transitions alone (discrete actions, not empty):
// options.pretrain_steps updates, no environment (total_steps and the
// evaluation are ignored). What the action-value pruner's fitted Q uses.
QTrainingResult fit_q_offline(const Dataset& demos, const DqfdOptions& options, const char* name = "options");

QTrainingResult train_sqil(Env& env, const Dataset& demos, const SqilOptions& options, const char* name = "options");
QTrainingResult train_sqil(VectorEnv& vec, const Dataset& demos, const SqilOptions& options,
                           const char* name = "options");

}  // namespace pidail
