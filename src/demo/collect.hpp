// Rolling a demonstrator out into a dataset: n seeded episodes, optionally
// with noise that makes it inconsistent, recording per step whether the
// action taken deviated from the clean demonstrator's (the ground truth
// that scores pruning). docs/demonstrators.md describes each noise model.
#pragma once

#include <cstdint>

#include "core/progress.hpp"
#include "data/dataset.hpp"
#include "env/env.hpp"
#include "env/policy.hpp"

namespace pidail {

enum class NoiseKind { none, epsilon, gaussian, indecisive };

struct NoiseOptions {
    NoiseKind kind = NoiseKind::none;
    // epsilon: with this probability a uniformly random action replaces the
    // demonstrator's (discrete: any of the n; box: uniform within bounds).
    // indecisive: the same, but only in the indecisive regions.
    double epsilon = 0.1;
    // gaussian (box actions): a = clip(a* + N(0, sigma^2) per dimension);
    // deviated when ||a - a*|| > deviation_norm (0: sigma * sqrt(dim), the
    // noise's root-mean-square length).
    double sigma = 0.1;
    double deviation_norm = 0.0;
    // indecisive: `regions` k-means regions over the clean demonstrator's
    // states in `region_episodes` episodes (reset seeds seed, seed + 1, ...),
    // of which round(region_fraction * regions), drawn by the seed, are
    // indecisive.
    int32_t regions = 20;
    double region_fraction = 0.5;
    int32_t region_episodes = 10;
    uint64_t seed = 0;  // of the noise: its streams (one per episode) and the regions
};

// Error(invalid_argument) naming the field (as name.field) for a value out
// of range or a noise the action space cannot take (Gaussian needs a box,
// epsilon and indecisive noise on a box need finite bounds).
void check_noise(const NoiseOptions& noise, const Space& actions, const char* name);

// Episode e starts from env.reset(seed + e). The demonstrator's spaces must
// match the env's (Error(shape)); the env needs a time limit
// (Error(invalid_argument) otherwise: an episode might never end). A
// terminating step that also hits the time limit is recorded as terminated.
Dataset collect(Env& env, const Policy& demonstrator, const NoiseOptions& noise, int32_t episodes, uint64_t seed,
                int32_t demonstrator_id, const Progress& progress = Progress(), const char* noise_name = "noise");

}  // namespace pidail
