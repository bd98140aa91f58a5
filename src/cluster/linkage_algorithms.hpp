// The three dendrogram algorithms behind build_dendrogram(), each returning
// its merges in the order found (build_dendrogram sorts and names them).
#pragma once

#include <vector>

#include "cluster/dendrogram.hpp"
#include "cluster/metric.hpp"
#include "cluster/points.hpp"
#include "core/progress.hpp"

namespace pidail {

class ThreadPool;

// Reports merges to a Progress about a hundred times over a whole run.
class MergeProgress {
public:
    MergeProgress(const Progress& progress, int64_t total)
        : progress_(progress), total_(total), every_(total / 100 + 1) {}
    void merged(int64_t done) const {
        if (!progress_.enabled() || (done % every_ != 0 && done != total_)) return;
        ProgressReport r;
        r.stage = "agglomerative";
        r.done = done;
        r.total = total_;
        progress_.report(r, "agglomerative clustering");
    }

private:
    const Progress& progress_;
    int64_t total_;
    int64_t every_;
};

// Complete or average linkage over a condensed float32 distance matrix.
std::vector<SlotMerge> matrix_linkage(const PointMatrix& x, Metric metric, Linkage linkage, ThreadPool& pool,
                                      const MergeProgress& progress);

// Ward linkage on centroids.
std::vector<SlotMerge> ward_linkage(const PointMatrix& x, ThreadPool& pool, const MergeProgress& progress);

// Single linkage as a minimum spanning tree.
std::vector<SlotMerge> single_linkage(const PointMatrix& x, Metric metric, ThreadPool& pool,
                                      const MergeProgress& progress);

}  // namespace pidail
