// Policy files: a trained policy as an .npz of named arrays that numpy reads
// (docs/formats.md has the layout), written atomically; loading checks every
// member's presence, dtype, shape and values, so a damaged or mismatched file
// is Error(format), never a crash.
#pragma once

#include <memory>
#include <string>

#include "data/load_options.hpp"
#include "env/policy.hpp"

namespace pidail {

// The newest layout version, read with every older one. A file is written
// with the oldest version that can describe it, so that an older pidail
// still reads every policy it can act with: version 2 added the member
// `action_squash` (SAC's tanh-squashed policies), which a version-1 reader
// would otherwise ignore and act wrongly.
constexpr int kPolicyFormatVersion = 2;

// Error(unsupported) for a policy that is not a trained network (a built-in
// expert is made by name, not saved).
void save_policy(const Policy& policy, const std::string& path);

std::unique_ptr<Policy> load_policy(const std::string& path, const LoadOptions& options = LoadOptions());
// A policy file's bytes held in memory (the built-in experts), checked as a
// file's; `name` stands for the path in messages.
std::unique_ptr<Policy> load_policy_from_memory(const void* data, size_t size, const std::string& name);

}  // namespace pidail
