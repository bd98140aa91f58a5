// Where to cut a list of scores: a percentile with numpy's default linear
// interpolation, or, when the user gives no percentile, Otsu's split.
#pragma once

#include <optional>
#include <vector>

namespace pidail {

// The p-th percentile (0 <= p <= 100) of `values` (not empty) by linear
// interpolation between the closest ranks, as np.percentile does by default.
double percentile(std::vector<double> values, double p);

// Otsu's threshold over a set of scores: the cut t that splits them into
// {v <= t} and {v > t} with the largest between-class variance
// w0 w1 (mu0 - mu1)^2. t is the largest value of the lower class, so the
// split is exact for any score list. Among equally good splits the lowest
// wins. No split (nullopt) when there are fewer than two distinct values.
std::optional<double> otsu_threshold(std::vector<double> values);

}  // namespace pidail
