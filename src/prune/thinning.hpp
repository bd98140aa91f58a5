// The within-group pruners: which of a group's transitions stay (see
// docs/pruning.md). keep_percent is the share kept, or none for automatic
// (Otsu) throughout; each function returns the group's cut.
//
// Discrete actions are decided per action from the group's action counts
// (and Q sums): the functions fill `wanted`, one flag per action, and the
// caller applies them in one sequential pass. Continuous actions are
// decided per transition: the functions clear keep[m] for the members m they
// remove (keep is indexed by transition, groups are disjoint, so groups may
// be thinned in parallel).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "data/dataset.hpp"

namespace pidail {

// Action value, discrete: the actions with the highest mean Q in the group
// (all of them on an exact tie); cut = that mean.
double wanted_by_value(const int64_t* counts, const double* q_sums, int32_t actions, uint8_t* wanted);

// Action frequency, discrete: the most frequent actions until their share of
// the group reaches `keep_percent` percent (the most frequent always; equally
// frequent actions together; automatic: the counts above Otsu's split of the
// present actions' counts); cut = the smallest kept count.
double wanted_by_frequency(const int64_t* counts, int32_t actions, std::optional<double> keep_percent, uint8_t* wanted);

// Action value, continuous: keep the top `keep_percent` percent by q (q >= its
// (100 - keep_percent)-th percentile; automatic: q above Otsu's split); cut =
// the q threshold.
double thin_continuous_by_value(const int64_t* members, int64_t count, const std::vector<double>& q,
                                std::optional<double> keep_percent, uint8_t* keep);

// Action frequency, continuous: keep the transitions whose action's L2
// distance to the group's mean action is at most the `keep_percent`-th
// percentile of those distances (automatic: at most Otsu's split); cut =
// that distance.
double thin_continuous_by_frequency(const Dataset& ds, const int64_t* members, int64_t count,
                                    std::optional<double> keep_percent, uint8_t* keep);

}  // namespace pidail
