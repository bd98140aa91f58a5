// Per-transition quantities that follow each episode forward in time: the
// discounted return from a transition on, and the observation H steps
// later. Both walk the episode's stored transitions, so they also work on a
// dataset that was already pruned (steps with gaps).
#pragma once

#include <cstdint>
#include <vector>

#include "data/dataset.hpp"

namespace pidail {

// Q(s_t, a_t) estimated by the discounted return-to-go of the recorded
// episode: r_t + sum over the later stored transitions u of
// gamma^(step_u - step_t) r_u. No bootstrap past the episode's end (a
// truncated episode is taken as recorded).
std::vector<double> returns_to_go(const Dataset& ds, double gamma);

// For each transition at step t, the first stored observation of the same
// episode at or after step t + horizon: obs of the transition at that
// step, or next_obs of the one just before it; if the episode ends sooner,
// its last observation (next_obs of its last transition). horizon >= 1.
std::vector<const float*> outcome_observations(const Dataset& ds, int32_t horizon);

}  // namespace pidail
