// How spread out a group's actions (or outcome observations) are: the
// dispersion measures every pruner shares. Sums run in double; a group of
// one sample, or none, has dispersion 0.
#pragma once

#include <cstdint>
#include <vector>

namespace pidail {

enum class Dispersion { variance, entropy };

// Discrete actions, from the group's count of each action.
// variance: the one-hot action vector's variance summed over actions, which
//           is the Gini impurity 1 - sum p^2;
// entropy:  -sum p ln p, in nats.
double categorical_dispersion(const int64_t* counts, int32_t actions, Dispersion measure);
inline double categorical_dispersion(const std::vector<int64_t>& counts, Dispersion measure) {
    return categorical_dispersion(counts.data(), static_cast<int32_t>(counts.size()), measure);
}

// The rows of a group of real vectors (actions or observations), each
// `dim` floats long.
struct VectorGroup {
    const float* const* rows = nullptr;
    int64_t count = 0;
    int32_t dim = 0;
};

// variance: the mean over dimensions of each dimension's variance across
//           the group (divided by the count: numpy's np.var);
// entropy:  the differential entropy 1/2 log det(2 pi e S) of a Gaussian
//           with the group's covariance S (same normalisation), after adding
//           the ridge kEntropyRidge * (trace S / dim) + kEntropyRidgeFloor to
//           the diagonal so that groups of fewer than dim + 1 distinct
//           samples (a singular S) still get a finite, comparable value.
double vector_dispersion(const VectorGroup& group, Dispersion measure);

// The ridge of the Gaussian entropy, relative to the mean variance, and the
// absolute floor that keeps a group of identical samples finite.
constexpr double kEntropyRidge = 1e-6;
constexpr double kEntropyRidgeFloor = 1e-12;

}  // namespace pidail
