// k-means on a dense point matrix already in the space to cluster (the
// caller applies any FeatureScaling first). Follows scikit-learn's KMeans
// (algorithm="lloyd") step for step, so that from the same initial centres
// both give the same labels and inertia; Hamerly's bounds only skip
// distance computations that cannot change a label.
#pragma once

#include <cstdint>
#include <vector>

#include "cluster/points.hpp"
#include "core/progress.hpp"

namespace pidail {

enum class KMeansAlgorithm { automatic, lloyd, hamerly };

struct KMeansOptions {
    int32_t k = 8;
    int32_t n_init = 10;
    int32_t max_iter = 300;
    double tol = 1e-4;  // relative to the mean feature variance
    uint64_t seed = 0;
    KMeansAlgorithm algorithm = KMeansAlgorithm::automatic;
    // k x cols initial centres in the clustered space; empty: k-means++.
    std::vector<float> init;
    int32_t threads = 0;
    Progress progress;
};

struct KMeansResult {
    std::vector<int32_t> labels;  // rows
    std::vector<float> centers;   // k x cols, in the clustered space
    double inertia = 0.0;
    int32_t iterations = 0;  // of the run kept
};

// Throws Error(invalid_argument) for options out of range (naming `def`'s
// fields as `name`->field) and Error(cancelled) when progress asks to stop.
KMeansResult fit_kmeans(const PointMatrix& x, const KMeansOptions& options, const char* name = "def");

// The nearest centre of every point (ties to the lower index).
std::vector<int32_t> nearest_centers(const PointMatrix& x, const std::vector<float>& centers, int32_t k,
                                     int32_t threads);

// scikit-learn's greedy k-means++ seeding (2 + floor(ln k) candidates per
// centre, the one lowering the potential most is kept), drawing from `seed`
// and `stream`; returns k x cols centres. When seeding is long (large n x k)
// it reports stage "kmeans_seeding" to `progress` (done = centres chosen,
// total = k) every so many centres, and stops there if asked to; the
// reports do not change the result.
std::vector<float> kmeans_plus_plus(const PointMatrix& x, int32_t k, uint64_t seed, uint64_t stream,
                                    class ThreadPool& pool, const Progress& progress = Progress());

}  // namespace pidail
