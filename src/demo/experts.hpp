// The built-in experts by environment id.
#pragma once

#include <memory>
#include <string>

#include "env/policy.hpp"

namespace pidail {

// Error(not_found) listing the ids that have an expert; option errors as
// EnvOptions reports them (no expert takes options yet).
std::unique_ptr<Policy> make_expert(const std::string& env_id, const char* options);

// The expert for `env`, an env made from `env_id` with options of its own:
// what the expert acts on follows the env (LunarLander-v3's expert fires
// continuous engines when the env's actions are a box), and `options` are
// only the expert's. The env's options are never passed to the expert.
std::unique_ptr<Policy> make_expert_for(const std::string& env_id, const class Env& env, const char* options);

}  // namespace pidail
