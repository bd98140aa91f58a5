// pidail_network_def, the hidden layers every learner def holds, to and
// from the learners' options: one reader and one writer for BC, the
// off-policy learners, SAC, PPO's two networks and GAIL's reward net.
#pragma once

#include <cstdint>
#include <vector>

#include "nn/mlp.hpp"
#include "pidail/learn.h"

namespace pidail::capi {

void write_network(pidail_network_def& n, const std::vector<int32_t>& hidden, Activation activation);

// Checks the count (1 .. 8), each width (1 .. 65536) and the activation
// enum, naming the field after `path` ("def->network",
// "def->ppo.policy_network"), and reads them into `hidden` and
// `activation`.
void read_network(const pidail_network_def& n, const char* path, std::vector<int32_t>& hidden, Activation& activation);

}  // namespace pidail::capi
