// The within-group pruners: which of a group's transitions stay. Each
// clears keep[m] for the members m it removes (keep is indexed by
// transition, and groups are disjoint, so groups may be thinned in
// parallel) and returns the group's cut (see docs/pruning.md).
#pragma once

#include <cstdint>
#include <vector>

#include "data/dataset.hpp"

namespace pidail {

// percentile < 0 means automatic (Otsu) throughout.

// Action value, from q[m] per transition. Discrete: keep the transitions
// whose action has the highest mean q in the group (all such actions on a
// tie); cut = that mean. Continuous: keep the top `percentile` percent by q
// (q >= its (100 - percentile)-th percentile; automatic: q above Otsu's
// split); cut = the q threshold.
double thin_by_value(const Dataset& ds, const int64_t* members, int64_t count, const std::vector<double>& q,
                     double percentile, uint8_t* keep);

// Action frequency. Discrete: keep the most frequent actions until their
// share of the group reaches `percentile` percent (the most frequent is
// always kept; equally frequent actions are kept or removed together;
// automatic: the actions whose count lies above Otsu's split of the
// counts); cut = the smallest kept count. Continuous: keep the transitions
// whose action's L2 distance to the group's mean action is at most the
// `percentile`-th percentile of those distances (automatic: at most Otsu's
// split); cut = that distance.
double thin_by_frequency(const Dataset& ds, const int64_t* members, int64_t count, double percentile, uint8_t* keep);

}  // namespace pidail
