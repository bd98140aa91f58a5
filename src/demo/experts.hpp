// The built-in experts by environment id.
#pragma once

#include <memory>
#include <string>

#include "env/policy.hpp"

namespace pidail {

// Error(not_found) listing the ids that have an expert; option errors as
// EnvOptions reports them (no expert takes options yet).
std::unique_ptr<Policy> make_expert(const std::string& env_id, const char* options);

}  // namespace pidail
