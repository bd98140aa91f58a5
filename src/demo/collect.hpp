// Rolling a demonstrator out into a dataset: n seeded episodes, optionally
// with noise, recording per step whether the action taken deviated from the
// clean demonstrator's (the ground truth that scores pruning).
#pragma once

#include <cstdint>

#include "core/progress.hpp"
#include "data/dataset.hpp"
#include "env/env.hpp"
#include "env/policy.hpp"

namespace pidail {

enum class NoiseKind { none, epsilon };

struct NoiseOptions {
    NoiseKind kind = NoiseKind::none;
    // epsilon: with this probability a uniformly random action replaces the
    // demonstrator's (discrete: any of the n; box: uniform within bounds).
    double epsilon = 0.0;
    uint64_t seed = 0;  // of the noise's own stream, one per episode
};

// Episode e starts from env.reset(seed + e). The demonstrator's spaces must
// match the env's (Error(shape)); the env needs a time limit
// (Error(invalid_argument) otherwise: an episode might never end); epsilon
// noise needs a bounded box. A terminating step that also hits the time
// limit is recorded as terminated.
Dataset collect(Env& env, const Policy& demonstrator, const NoiseOptions& noise, int32_t episodes, uint64_t seed,
                int32_t demonstrator_id, const Progress& progress = Progress());

}  // namespace pidail
