// The PPO def's conversions, shared by PPO's shims and GAIL's (whose def
// embeds a pidail_ppo_def for the generator).
#pragma once

#include <string>
#include <vector>

#include "capi/defs.hpp"
#include "learn/ppo.hpp"
#include "pidail/learn.h"

namespace pidail::capi {

template <>
struct DefTraits<pidail_ppo_def> {
    static constexpr const char* name = "pidail_ppo_def";
    static pidail_ppo_def defaults();
};

void write_network(pidail_network_def& n, const std::vector<int32_t>& hidden, Activation activation);
// The count and the enum checked (naming `path`); the widths are the learner's to check.
void read_network(const pidail_network_def& n, const char* path, std::vector<int32_t>& hidden, Activation& activation);
// The def read into options; the checks made here (the enums and layer
// counts) name fields after `path` ("def->", or "def->ppo." in GAIL's def).
PpoOptions ppo_options(const pidail_ppo_def& d, const std::string& path);

}  // namespace pidail::capi
