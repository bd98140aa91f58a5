#include "prune/pipeline.hpp"

#include <algorithm>
#include <utility>

#include "core/error.hpp"

namespace pidail {

PrunedDataset cluster_and_prune(const Dataset& ds, const Clusterer& cluster, const PruneOptions& options,
                                const char* name) {
    check_prune_options(options, name);  // before the clustering's work, not after
    if (ds.size() == 0) fail(ErrorKind::invalid_argument, "ds is empty: there are no observations to cluster");
    const Clustering clustering = cluster(ds.observations());
    PruneReport report = prune_checked(ds, clustering.labels().data(), clustering.labels().size(), options, name);
    Dataset kept = ds.select(report.keep.data(), report.keep.size());
    return PrunedDataset{std::move(kept), std::move(report), clustering.labels()};
}

int32_t default_pipeline_clusters(int64_t transitions) {
    return static_cast<int32_t>(std::min<int64_t>(100, std::max<int64_t>(1, transitions)));
}

}  // namespace pidail
