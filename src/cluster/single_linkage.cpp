// Single linkage as a minimum spanning tree (Prim's algorithm on the
// points, O(n^2) time, memory linear in n): the dendrogram's merges are the
// tree's edges in order of length. For L2 the tree is grown on squared
// distances (same tree, no square roots) and edges report the root.
//
// Points not yet in the tree are kept packed by feature, each with its
// distance to the tree so far; a step adds the nearest one and lowers the
// others' distances through it. Large steps split the packed points into
// fixed chunks over the thread pool; the nearest point is chosen by
// distance, then by lower point index, so the tree does not depend on how
// the work was split.
#include <algorithm>
#include <cmath>
#include <limits>

#include "cluster/linkage_algorithms.hpp"
#include "core/thread_pool.hpp"

namespace pidail {
namespace {

struct Outside {
    int64_t count = 0;
    int64_t capacity = 0;
    int32_t d = 0;
    std::vector<double> features;  // d x capacity
    std::vector<double> reach;     // distance to the tree so far
    std::vector<int64_t> point;    // which point sits at each position
    std::vector<int64_t> via;      // its nearest point in the tree

    double* feature(int32_t j) { return features.data() + static_cast<int64_t>(j) * capacity; }
    const double* feature(int32_t j) const { return features.data() + static_cast<int64_t>(j) * capacity; }

    void remove_at(int64_t p) {
        const int64_t last = count - 1;
        if (p != last) {
            for (int32_t j = 0; j < d; ++j) feature(j)[p] = feature(j)[last];
            reach[static_cast<size_t>(p)] = reach[static_cast<size_t>(last)];
            point[static_cast<size_t>(p)] = point[static_cast<size_t>(last)];
            via[static_cast<size_t>(p)] = via[static_cast<size_t>(last)];
        }
        --count;
    }
};

struct Nearest {
    double reach = std::numeric_limits<double>::infinity();
    int64_t point = std::numeric_limits<int64_t>::max();
    int64_t position = -1;
};

inline bool closer(const Nearest& a, const Nearest& b) {
    return a.reach < b.reach || (a.reach == b.reach && a.point < b.point);
}

// Lowers reach[begin, end) through the point `added` with coordinates `at`
// and returns the nearest of them afterwards.
__attribute__((target_clones("arch=x86-64-v3", "default"))) Nearest relax(Outside& o, Metric metric, const double* at,
                                                                          int64_t added, int64_t begin, int64_t end,
                                                                          double* scratch) {
    const int64_t count = end - begin;
    std::fill(scratch, scratch + count, 0.0);
    for (int32_t j = 0; j < o.d; ++j) {
        const double* f = o.feature(j) + begin;
        const double a = at[j];
        switch (metric) {
            case Metric::l2:
                for (int64_t t = 0; t < count; ++t) {
                    const double diff = a - f[t];
                    scratch[t] += diff * diff;
                }
                break;
            case Metric::l1:
                for (int64_t t = 0; t < count; ++t) scratch[t] += std::fabs(a - f[t]);
                break;
            case Metric::cosine:
                for (int64_t t = 0; t < count; ++t) scratch[t] += a * f[t];
                break;
        }
    }
    if (metric == Metric::cosine) {
        for (int64_t t = 0; t < count; ++t) scratch[t] = std::max(0.0, 1.0 - scratch[t]);
    }
    double* reach = o.reach.data() + begin;
    int64_t* via = o.via.data() + begin;
    for (int64_t t = 0; t < count; ++t) {
        if (scratch[t] < reach[t]) {
            reach[t] = scratch[t];
            via[t] = added;
        }
    }
    Nearest best;
    for (int64_t t = 0; t < count; ++t) {
        const Nearest here{reach[t], o.point[static_cast<size_t>(begin + t)], begin + t};
        if (closer(here, best)) best = here;
    }
    return best;
}

}  // namespace

std::vector<SlotMerge> single_linkage(const PointMatrix& x, Metric metric, ThreadPool& pool,
                                      const MergeProgress& progress) {
    const int64_t n = x.rows;
    const int32_t d = x.cols;
    std::vector<SlotMerge> merges;
    merges.reserve(static_cast<size_t>(n > 0 ? n - 1 : 0));
    if (n < 2) return merges;

    Outside o;
    o.count = n - 1;
    o.capacity = n - 1;
    o.d = d;
    o.features.resize(static_cast<size_t>(n - 1) * static_cast<size_t>(d));
    o.reach.assign(static_cast<size_t>(n - 1), std::numeric_limits<double>::infinity());
    o.point.resize(static_cast<size_t>(n - 1));
    o.via.assign(static_cast<size_t>(n - 1), 0);
    // Point coordinates in double (unit vectors for cosine), all points, so
    // the point just added can be read wherever it was packed.
    std::vector<double> coords(static_cast<size_t>(n) * static_cast<size_t>(d));
    for (int64_t i = 0; i < n; ++i) {
        double scale = 1.0;
        if (metric == Metric::cosine) {
            double norm = 0.0;
            for (int32_t j = 0; j < d; ++j) norm += static_cast<double>(x.row(i)[j]) * static_cast<double>(x.row(i)[j]);
            scale = 1.0 / std::sqrt(norm);
        }
        for (int32_t j = 0; j < d; ++j)
            coords[static_cast<size_t>(i * d + j)] = static_cast<double>(x.row(i)[j]) * scale;
    }
    for (int64_t i = 1; i < n; ++i) {
        for (int32_t j = 0; j < d; ++j) o.feature(j)[i - 1] = coords[static_cast<size_t>(i * d + j)];
        o.point[static_cast<size_t>(i - 1)] = i;
    }

    // Chunks big enough that a step's split pays for the hand-off.
    constexpr int64_t kChunk = 16384;
    std::vector<double> scratch(static_cast<size_t>(n));
    std::vector<Nearest> chunk_best(static_cast<size_t>(block_count(n, kChunk)));
    int64_t added = 0;
    for (int64_t k = 0; k < n - 1; ++k) {
        const double* at = coords.data() + added * d;
        Nearest best;
        if (o.count <= kChunk || pool.size() == 1) {
            best = relax(o, metric, at, added, 0, o.count, scratch.data());
        } else {
            const int64_t chunks = block_count(o.count, kChunk);
            pool.run(chunks, [&](int64_t c) {
                const int64_t begin = c * kChunk;
                const int64_t end = std::min(o.count, begin + kChunk);
                chunk_best[static_cast<size_t>(c)] = relax(o, metric, at, added, begin, end, scratch.data() + begin);
            });
            for (int64_t c = 0; c < chunks; ++c) {
                if (closer(chunk_best[static_cast<size_t>(c)], best)) best = chunk_best[static_cast<size_t>(c)];
            }
        }
        const double length = metric == Metric::l2 ? std::sqrt(best.reach) : best.reach;
        merges.push_back(SlotMerge{o.via[static_cast<size_t>(best.position)], best.point, length});
        added = best.point;
        o.remove_at(best.position);
        progress.merged(k + 1);
    }
    return merges;
}

}  // namespace pidail
