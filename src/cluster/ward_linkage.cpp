// Ward linkage by the nearest-neighbour chain on cluster centroids, with
// memory linear in n (what fastcluster's linkage_vector offers). The
// dissimilarity minimised is the increase of the within-cluster sum of
// squares a merge causes, n_a n_b / (n_a + n_b) * ||c_a - c_b||^2; the
// reported distance is scipy's sqrt(2 * that).
//
// Active clusters are kept packed (a removed one is replaced by the last),
// centroids stored by feature, so a nearest-neighbour query is one
// vectorised pass over contiguous arrays. Centroids are kept in double; the
// scans read a float32 mirror of them (twice the lanes per instruction), and
// the cost of each merge made is recomputed in double for the dendrogram.
#include <algorithm>
#include <cmath>
#include <limits>

#include "cluster/linkage_algorithms.hpp"
#include "core/simd.hpp"
#include "core/thread_pool.hpp"

namespace pidail {
namespace {

using simd::f8;
using simd::i8;
using simd::kLanes;
using simd::load;

struct PackedClusters {
    int64_t count = 0;
    int32_t d = 0;
    int64_t capacity = 0;           // a whole number of vectors
    std::vector<double> centroid;   // d x capacity, by feature
    std::vector<float> mirror;      // the same in float32, for the scans
    std::vector<float> size;        // capacity (exact up to 2^24 points per cluster)
    std::vector<int32_t> slot;      // capacity: which slot sits at each position
    std::vector<int64_t> position;  // n: where each slot sits, -1 once merged away

    double* feature(int32_t j) { return centroid.data() + static_cast<int64_t>(j) * capacity; }
    float* scan_feature(int32_t j) { return mirror.data() + static_cast<int64_t>(j) * capacity; }
    const float* scan_feature(int32_t j) const { return mirror.data() + static_cast<int64_t>(j) * capacity; }

    void remove(int64_t s) {
        const int64_t p = position[static_cast<size_t>(s)];
        const int64_t last = count - 1;
        if (p != last) {
            for (int32_t j = 0; j < d; ++j) {
                feature(j)[p] = feature(j)[last];
                scan_feature(j)[p] = scan_feature(j)[last];
            }
            size[static_cast<size_t>(p)] = size[static_cast<size_t>(last)];
            slot[static_cast<size_t>(p)] = slot[static_cast<size_t>(last)];
            position[static_cast<size_t>(slot[static_cast<size_t>(p)])] = p;
        }
        position[static_cast<size_t>(s)] = -1;
        --count;
    }
};

struct WardNearest {
    float cost = std::numeric_limits<float>::infinity();
    int32_t slot = std::numeric_limits<int32_t>::max();
    float previous_cost = std::numeric_limits<float>::infinity();
};

// The cluster whose merge with the one at position p costs least, ties to
// the lower slot; also the cost towards position `previous` (or -1) as
// computed in the same scan, so that the chain's tie rule compares
// identical values. Scans positions [begin, end), begin a multiple of 8.
__attribute__((target_clones("arch=x86-64-v3", "default"))) WardNearest ward_nearest_in(const PackedClusters& c,
                                                                                        int64_t p, int64_t previous,
                                                                                        int32_t begin, int32_t end) {
    const float own_size = c.size[static_cast<size_t>(p)];
    const i8 lane = {0, 1, 2, 3, 4, 5, 6, 7};
    const auto count = static_cast<int32_t>(c.count);
    const auto self = static_cast<int32_t>(p);
    f8 best = f8{} + std::numeric_limits<float>::infinity();
    i8 best_slot = i8{} + std::numeric_limits<int32_t>::max();
    WardNearest out;
    for (int32_t t = begin; t < end; t += kLanes) {
        f8 acc = f8{};
        for (int32_t j = 0; j < c.d; ++j) {
            const float* f = c.scan_feature(j);
            f8 values;
            load(&values, f + t);
            const f8 diff = f[p] - values;
            acc += diff * diff;
        }
        f8 sizes;
        load(&sizes, c.size.data() + t);
        f8 cost = acc * (own_size * sizes / (own_size + sizes));
        const i8 position = lane + t;
        // Padding past the packed end and the cluster itself never win, not
        // even a tie at +inf (they carry the largest slot).
        const i8 valid = (position < count) & (position != self);
        cost = valid ? cost : std::numeric_limits<float>::infinity();
        i8 slot;
        load(&slot, c.slot.data() + t);
        slot = valid ? slot : std::numeric_limits<int32_t>::max();
        const i8 better = (cost < best) | ((cost == best) & (slot < best_slot));
        best = better ? cost : best;
        best_slot = better ? slot : best_slot;
        if (previous >= t && previous < t + kLanes) out.previous_cost = cost[previous - t];
    }
    for (int l = 0; l < kLanes; ++l) {
        if (best[l] < out.cost || (best[l] == out.cost && best_slot[l] < out.slot)) {
            out.cost = best[l];
            out.slot = best_slot[l];
        }
    }
    return out;
}

inline __attribute__((always_inline)) bool cheaper(const WardNearest& a, const WardNearest& b) {
    return a.cost < b.cost || (a.cost == b.cost && a.slot < b.slot);
}

// Above this many clusters a scan is split into chunks over the thread
// pool (smaller scans take less time than handing them over).
constexpr int32_t kChunk = 16384;

// ward_nearest_in over all packed clusters. The chunks are combined by
// (cost, slot), the same total order the lanes use, so the answer does not
// depend on how the scan was split.
WardNearest ward_nearest(const PackedClusters& c, int64_t p, int64_t previous, ThreadPool& pool,
                         std::vector<WardNearest>& parts) {
    const auto count = static_cast<int32_t>(c.count);
    if (count <= kChunk || pool.size() == 1) return ward_nearest_in(c, p, previous, 0, count);
    const int64_t chunks = block_count(count, kChunk);
    parts.resize(static_cast<size_t>(chunks));
    pool.run(chunks, [&](int64_t i) {
        const auto begin = static_cast<int32_t>(i * kChunk);
        parts[static_cast<size_t>(i)] = ward_nearest_in(c, p, previous, begin, std::min(count, begin + kChunk));
    });
    WardNearest out = parts[0];
    for (const WardNearest& part : parts) {
        if (cheaper(part, out)) {
            out.cost = part.cost;
            out.slot = part.slot;
        }
        out.previous_cost = std::min(out.previous_cost, part.previous_cost);
    }
    return out;
}

}  // namespace

std::vector<SlotMerge> ward_linkage(const PointMatrix& x, ThreadPool& pool, const MergeProgress& progress) {
    const int64_t n = x.rows;
    std::vector<SlotMerge> merges;
    merges.reserve(static_cast<size_t>(n > 0 ? n - 1 : 0));
    if (n < 2) return merges;
    PackedClusters c;
    c.count = n;
    c.d = x.cols;
    // Rounded up to whole vectors; the padding is masked out of every scan.
    c.capacity = (n + kLanes - 1) / kLanes * kLanes;
    const auto values = static_cast<size_t>(c.capacity) * static_cast<size_t>(x.cols);
    c.centroid.assign(values, 0.0);
    c.mirror.assign(values, 0.0f);
    c.size.assign(static_cast<size_t>(c.capacity), 1.0f);
    c.slot.assign(static_cast<size_t>(c.capacity), 0);
    c.position.resize(static_cast<size_t>(n));
    for (int64_t i = 0; i < n; ++i) {
        for (int32_t j = 0; j < x.cols; ++j) {
            c.feature(j)[i] = static_cast<double>(x.row(i)[j]);
            c.scan_feature(j)[i] = x.row(i)[j];
        }
        c.slot[static_cast<size_t>(i)] = static_cast<int32_t>(i);
        c.position[static_cast<size_t>(i)] = i;
    }

    std::vector<int64_t> chain;
    chain.reserve(static_cast<size_t>(n));
    std::vector<WardNearest> parts;
    for (int64_t k = 0; k < n - 1; ++k) {
        if (chain.empty()) chain.push_back(c.slot[0]);
        int64_t a = 0;
        int64_t b = 0;
        for (;;) {
            a = chain.back();
            // The previous chain element wins ties (so the chain never
            // cycles); otherwise the lowest slot, so the result does not
            // depend on packing order.
            const int64_t previous = chain.size() > 1 ? chain[chain.size() - 2] : -1;
            const int64_t previous_at = previous >= 0 ? c.position[static_cast<size_t>(previous)] : -1;
            const WardNearest near = ward_nearest(c, c.position[static_cast<size_t>(a)], previous_at, pool, parts);
            if (previous >= 0 && near.previous_cost == near.cost) {
                b = previous;
                break;
            }
            chain.push_back(near.slot);
        }
        chain.pop_back();
        chain.pop_back();
        if (a > b) std::swap(a, b);

        // The merge's cost in double, then the merged cluster takes slot b.
        const int64_t pa = c.position[static_cast<size_t>(a)];
        const int64_t pb = c.position[static_cast<size_t>(b)];
        const auto na = static_cast<double>(c.size[static_cast<size_t>(pa)]);
        const auto nb = static_cast<double>(c.size[static_cast<size_t>(pb)]);
        double squared = 0.0;
        for (int32_t j = 0; j < c.d; ++j) {
            double* f = c.feature(j);
            const double diff = f[pa] - f[pb];
            squared += diff * diff;
            f[pb] = (na * f[pa] + nb * f[pb]) / (na + nb);
            c.scan_feature(j)[pb] = static_cast<float>(f[pb]);
        }
        merges.push_back(SlotMerge{a, b, std::sqrt(2.0 * na * nb / (na + nb) * squared)});
        c.size[static_cast<size_t>(pb)] = static_cast<float>(na + nb);
        c.remove(a);
        progress.merged(k + 1);
    }
    return merges;
}

}  // namespace pidail
