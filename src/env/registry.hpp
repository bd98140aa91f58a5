// Built-in environments by Gymnasium id.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "env/env.hpp"

namespace pidail {

// Error(not_found) listing the known ids for an unknown one; option errors
// as EnvOptions reports them.
std::unique_ptr<Env> make_env(const std::string& id, const char* options);

std::vector<std::string> env_ids();

}  // namespace pidail
