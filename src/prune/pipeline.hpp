// Cluster, prune and select in one call, for users who want the defaults:
// the dataset's observations are clustered, the labels pruned, and the kept
// transitions copied into a new dataset.
#pragma once

#include <functional>

#include "cluster/clustering.hpp"
#include "data/dataset.hpp"
#include "prune/prune.hpp"

namespace pidail {

struct PrunedDataset {
    Dataset data;
    PruneReport report;
    std::vector<int32_t> labels;  // the clustering's, one per transition
};

// `cluster` fits a clustering to the observations it is given.
using Clusterer = std::function<Clustering(const StridedPoints& observations)>;

PrunedDataset cluster_and_prune(const Dataset& ds, const Clusterer& cluster, const PruneOptions& options,
                                const char* name = "options");

// The cluster count the one-call pipeline uses when the caller gives no
// clusterer options: the paper's k = 100, or one cluster per point for
// fewer than 100 transitions.
int32_t default_pipeline_clusters(int64_t transitions);

}  // namespace pidail
