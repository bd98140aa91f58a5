// Reading the clustering defs of pidail/cluster.h into the C++ option
// types: shared by the clustering shims and the one-call prune pipeline.
#pragma once

#include <cstdint>

#include "capi/defs.hpp"
#include "cluster/clustering.hpp"
#include "pidail/cluster.h"

namespace pidail::capi {

template <>
struct DefTraits<pidail_kmeans_def> {
    static constexpr const char* name = "pidail_kmeans_def";
    static pidail_kmeans_def defaults() {
        const KMeansOptions o;
        pidail_kmeans_def d{};
        d.struct_size = sizeof d;
        d.k = o.k;
        d.n_init = o.n_init;
        d.max_iter = o.max_iter;
        d.tol = o.tol;
        d.seed = o.seed;
        d.standardize = false;
        d.threads = o.threads;
        d.progress = nullptr;
        d.user_data = nullptr;
        d.algorithm = PIDAIL_KMEANS_AUTO;
        d.init = nullptr;
        return d;
    }
};

template <>
struct DefTraits<pidail_agglomerative_def> {
    static constexpr const char* name = "pidail_agglomerative_def";
    static pidail_agglomerative_def defaults() {
        const AgglomerativeOptions o;
        const CutRequest cut;
        pidail_agglomerative_def d{};
        d.struct_size = sizeof d;
        d.metric = PIDAIL_METRIC_L2;
        d.linkage = PIDAIL_LINKAGE_WARD;
        d.distance_threshold = cut.distance_threshold;
        d.n_clusters = static_cast<int32_t>(cut.n_clusters);
        d.standardize = false;
        d.threads = o.threads;
        d.progress = nullptr;
        d.user_data = nullptr;
        d.memory_limit = o.memory_limit;
        return d;
    }
};

// Each checks the def's enum fields (Error(invalid_argument) naming them)
// and converts; the value ranges are checked by the fit itself.
KMeansOptions kmeans_options(const pidail_kmeans_def& d, int64_t rows, int64_t cols);
AgglomerativeOptions agglomerative_options(const pidail_agglomerative_def& d);

}  // namespace pidail::capi
