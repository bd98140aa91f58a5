#include "cluster/agglomerative.hpp"

#include <cmath>
#include <limits>

#include "cluster/linkage_algorithms.hpp"
#include "core/error.hpp"
#include "core/system_memory.hpp"
#include "core/thread_pool.hpp"

namespace pidail {

const char* metric_name(Metric m) {
    switch (m) {
        case Metric::l2: return "L2";
        case Metric::l1: return "L1";
        case Metric::cosine: return "cosine";
    }
    return "?";
}

const char* linkage_name(Linkage l) {
    switch (l) {
        case Linkage::single: return "single";
        case Linkage::complete: return "complete";
        case Linkage::average: return "average";
        case Linkage::ward: return "Ward";
    }
    return "?";
}

namespace {

// A byte count as people read it: "200 MB", "20 GB".
std::string readable_bytes(uint64_t bytes) {
    const auto b = static_cast<double>(bytes);
    if (b >= 1e9) return message(b / 1e9, " GB");
    if (b >= 1e6) return message(b / 1e6, " MB");
    if (b >= 1e3) return message(b / 1e3, " kB");
    return message(bytes, " bytes");
}

void check_inputs(const PointMatrix& x, const AgglomerativeOptions& o, const char* name) {
    if (o.linkage == Linkage::ward && o.metric != Metric::l2) {
        fail(ErrorKind::invalid_argument, name, "->metric is ", metric_name(o.metric),
             " but Ward linkage is defined for the L2 metric only; use PIDAIL_METRIC_L2 or another linkage");
    }
    if (o.threads < 0) fail(ErrorKind::invalid_argument, name, "->threads is ", o.threads, "; it must be >= 0");
    // Clusters are named by int32 slots in the scans (and O(n^2) time rules
    // out anything near this size anyway).
    if (x.rows > std::numeric_limits<int32_t>::max()) {
        fail(ErrorKind::invalid_argument, "x->rows is ", x.rows, "; agglomerative clustering takes at most ",
             std::numeric_limits<int32_t>::max(), " points");
    }
    if (o.metric == Metric::cosine) reject_zero_points(x, "x", false);
    if (o.linkage == Linkage::complete || o.linkage == Linkage::average) {
        const uint64_t limit = o.memory_limit != 0 ? o.memory_limit : default_memory_limit();
        const uint64_t need = distance_matrix_bytes(x.rows);
        if (need > limit) {
            fail(ErrorKind::out_of_memory, linkage_name(o.linkage), " linkage of ", x.rows,
                 " points needs a distance matrix of ", readable_bytes(need),
                 " (about 2 n^2 bytes: float32 pairs), above ", name, "->memory_limit of ", readable_bytes(limit),
                 "; use k-means (pidail_kmeans_fit) or single or Ward linkage, whose memory is linear in the "
                 "number of points, or raise the limit");
        }
    }
}

}  // namespace

std::vector<Merge> build_dendrogram(const PointMatrix& x, const AgglomerativeOptions& o, const char* name) {
    check_inputs(x, o, name);
    ThreadPool pool(resolve_thread_count(o.threads));
    const MergeProgress progress(o.progress, x.rows - 1);
    std::vector<SlotMerge> merges;
    switch (o.linkage) {
        case Linkage::single: merges = single_linkage(x, o.metric, pool, progress); break;
        case Linkage::complete:
        case Linkage::average: merges = matrix_linkage(x, o.metric, o.linkage, pool, progress); break;
        case Linkage::ward: merges = ward_linkage(x, pool, progress); break;
    }
    return make_dendrogram(std::move(merges), x.rows);
}

}  // namespace pidail
