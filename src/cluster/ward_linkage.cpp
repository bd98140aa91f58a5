// Ward linkage by the nearest-neighbour chain on cluster centroids, with
// memory linear in n (what fastcluster's linkage_vector offers). The
// dissimilarity minimised is the increase of the within-cluster sum of
// squares a merge causes, n_a n_b / (n_a + n_b) * ||c_a - c_b||^2; the
// reported distance is scipy's sqrt(2 * that).
//
// Active clusters are kept packed (a removed one is replaced by the last),
// centroids stored by feature, so one nearest-neighbour query is a few
// vectorised passes over contiguous arrays.
#include <algorithm>
#include <cmath>
#include <limits>

#include "cluster/linkage_algorithms.hpp"

namespace pidail {
namespace {

struct PackedClusters {
    int64_t count = 0;
    int32_t d = 0;
    int64_t capacity = 0;
    std::vector<double> centroid;   // d x capacity, by feature
    std::vector<double> size;       // capacity
    std::vector<int64_t> slot;      // capacity: which slot sits at each position
    std::vector<int64_t> position;  // n: where each slot sits, -1 once merged away

    double* feature(int32_t j) { return centroid.data() + static_cast<int64_t>(j) * capacity; }
    const double* feature(int32_t j) const { return centroid.data() + static_cast<int64_t>(j) * capacity; }

    void remove(int64_t s) {
        const int64_t p = position[static_cast<size_t>(s)];
        const int64_t last = count - 1;
        if (p != last) {
            for (int32_t j = 0; j < d; ++j) feature(j)[p] = feature(j)[last];
            size[static_cast<size_t>(p)] = size[static_cast<size_t>(last)];
            slot[static_cast<size_t>(p)] = slot[static_cast<size_t>(last)];
            position[static_cast<size_t>(slot[static_cast<size_t>(p)])] = p;
        }
        position[static_cast<size_t>(s)] = -1;
        --count;
    }
};

// The increase in the sum of squares from merging the cluster at position p
// with every cluster, into cost[0 .. count); cost[p] becomes +inf.
__attribute__((target_clones("avx2", "default"))) void ward_costs(const PackedClusters& c, int64_t p, double* cost) {
    const int64_t m = c.count;
    std::fill(cost, cost + m, 0.0);
    for (int32_t j = 0; j < c.d; ++j) {
        const double* f = c.feature(j);
        const double own = f[p];
        for (int64_t t = 0; t < m; ++t) {
            const double diff = own - f[t];
            cost[t] += diff * diff;
        }
    }
    const double np = c.size[static_cast<size_t>(p)];
    const double* sz = c.size.data();
    for (int64_t t = 0; t < m; ++t) cost[t] *= np * sz[t] / (np + sz[t]);
    cost[p] = std::numeric_limits<double>::infinity();
}

}  // namespace

std::vector<SlotMerge> ward_linkage(const PointMatrix& x, const MergeProgress& progress) {
    const int64_t n = x.rows;
    std::vector<SlotMerge> merges;
    merges.reserve(static_cast<size_t>(n > 0 ? n - 1 : 0));
    if (n < 2) return merges;
    PackedClusters c;
    c.count = n;
    c.d = x.cols;
    c.capacity = n;
    c.centroid.resize(static_cast<size_t>(n) * static_cast<size_t>(x.cols));
    c.size.assign(static_cast<size_t>(n), 1.0);
    c.slot.resize(static_cast<size_t>(n));
    c.position.resize(static_cast<size_t>(n));
    for (int64_t i = 0; i < n; ++i) {
        for (int32_t j = 0; j < x.cols; ++j) c.feature(j)[i] = x.row(i)[j];
        c.slot[static_cast<size_t>(i)] = i;
        c.position[static_cast<size_t>(i)] = i;
    }

    std::vector<double> cost(static_cast<size_t>(n));
    std::vector<int64_t> chain;
    chain.reserve(static_cast<size_t>(n));
    for (int64_t k = 0; k < n - 1; ++k) {
        if (chain.empty()) chain.push_back(c.slot[0]);
        int64_t a = 0;
        int64_t b = 0;
        double best = 0.0;
        for (;;) {
            a = chain.back();
            ward_costs(c, c.position[static_cast<size_t>(a)], cost.data());
            // The previous chain element wins ties (no cycles); otherwise the
            // lowest slot, so the result does not depend on packing order.
            int64_t y = -1;
            best = std::numeric_limits<double>::infinity();
            if (chain.size() > 1) {
                y = chain[chain.size() - 2];
                best = cost[static_cast<size_t>(c.position[static_cast<size_t>(y)])];
            }
            const int64_t previous = y;
            for (int64_t t = 0; t < c.count; ++t) {
                const double v = cost[static_cast<size_t>(t)];
                const int64_t s = c.slot[static_cast<size_t>(t)];
                if (v < best || (v == best && s != previous && y != previous && s < y)) {
                    best = v;
                    y = s;
                }
            }
            if (chain.size() > 1 && y == chain[chain.size() - 2]) {
                b = y;
                break;
            }
            chain.push_back(y);
        }
        chain.pop_back();
        chain.pop_back();
        if (a > b) std::swap(a, b);
        merges.push_back(SlotMerge{a, b, std::sqrt(2.0 * best)});

        // The merged cluster takes slot b.
        const int64_t pa = c.position[static_cast<size_t>(a)];
        const int64_t pb = c.position[static_cast<size_t>(b)];
        const double na = c.size[static_cast<size_t>(pa)];
        const double nb = c.size[static_cast<size_t>(pb)];
        for (int32_t j = 0; j < c.d; ++j) {
            double* f = c.feature(j);
            f[pb] = (na * f[pa] + nb * f[pb]) / (na + nb);
        }
        c.size[static_cast<size_t>(pb)] = na + nb;
        c.remove(a);
        progress.merged(k + 1);
    }
    return merges;
}

}  // namespace pidail
