// Action values for the action-value pruner from a Q function fitted to
// the demonstrations alone (the paper's "small Q-value estimator ... using
// only the demonstrated transitions"), instead of the discounted returns
// along each recorded episode.
//
// Discrete actions: DQfD's core without an environment, the margin term or
// n-step returns, i.e. offline double DQN (1-step Huber TD over uniform
// replay, 2 x 64 ReLU): an estimate of the optimal Q, and the value of
// transition i is Q(s_i, a_i).
// Continuous actions: fitted Q evaluation of the demonstrators: an MLP
// Q(s, a) on the concatenated observation and action, regressed on
// r + gamma Q_target(s', a'), a' the action stored for the next step of the
// episode (at a truncation or a gap, where the next action is unknown, the
// transition's own action; nothing after a terminal step).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "data/dataset.hpp"
#include "prune/action_values.hpp"

namespace pidail {

struct FittedQOptions {
    int64_t steps = 5000;  // gradient steps
    double gamma = 0.99;
    uint64_t seed = 0;
};

// One value per transition. Error(invalid_argument) for an empty dataset
// or steps < 1.
std::vector<double> fitted_q_values(const Dataset& ds, const FittedQOptions& options, const char* name = "options");

// The action value pruner's fitted-Q source (prune/action_values.hpp):
// the one way the C API and the experiment runner ask for fitted values.
// `steps` and `seed` are the fit's; the discount is the pruner's gamma.
std::shared_ptr<const ActionValues> fitted_q_action_values(int64_t steps, uint64_t seed);

}  // namespace pidail
