// The PPO def's conversions, shared by PPO's shims and GAIL's (whose def
// embeds a pidail_ppo_def for the generator).
#pragma once

#include <string>
#include <vector>

#include "capi/defs.hpp"
#include "capi/network_def.hpp"
#include "learn/ppo.hpp"
#include "pidail/learn.h"

namespace pidail::capi {

template <>
struct DefTraits<pidail_ppo_def> {
    static constexpr const char* name = "pidail_ppo_def";
    static pidail_ppo_def defaults();
};

// The def read into options; the checks made here (the enums and layer
// counts) name fields after `path` ("def->", or "def->ppo." in GAIL's def).
PpoOptions ppo_options(const pidail_ppo_def& d, const std::string& path);

}  // namespace pidail::capi
