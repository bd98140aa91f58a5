// The dispersion of one group's actions, or of its outcome observations.
#pragma once

#include <cstdint>
#include <vector>

#include "data/dataset.hpp"
#include "prune/dispersion.hpp"

namespace pidail {

// Of the actions of transitions members[0 .. count-1]: categorical for
// discrete datasets, vector dispersion for continuous ones.
double action_dispersion(const Dataset& ds, const int64_t* members, int64_t count, Dispersion measure);

// Of the rows outcomes[m] for the members m (see outcome_observations()).
double outcome_dispersion(const Dataset& ds, const std::vector<const float*>& outcomes, const int64_t* members,
                          int64_t count, Dispersion measure);

}  // namespace pidail
