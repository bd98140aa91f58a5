// Single linkage as a minimum spanning tree (Prim's algorithm on the
// points, O(n^2) time, memory linear in n): the dendrogram's merges are the
// tree's edges in order of length. For L2 the tree is grown on squared
// distances (same tree, no square roots).
//
// Points not yet in the tree are kept packed by feature, each with its
// distance to the tree so far; a step adds the nearest one and lowers the
// others' distances through it. The scans run in float32 (eight lanes per
// instruction); each edge taken is then measured again in double for the
// dendrogram. Large steps split the packed points into fixed chunks over
// the thread pool; the nearest point is chosen by distance, then by lower
// point index, so the tree does not depend on how the work was split.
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
using simd::store;

struct Outside {
    int32_t count = 0;
    int64_t capacity = 0;  // a whole number of vectors
    int32_t d = 0;
    std::vector<float> features;  // d x capacity
    std::vector<float> reach;     // distance to the tree so far
    std::vector<int32_t> point;   // which point sits at each position
    std::vector<int32_t> via;     // its nearest point in the tree

    float* feature(int32_t j) { return features.data() + static_cast<int64_t>(j) * capacity; }

    void remove_at(int32_t p) {
        const int32_t last = count - 1;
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
    float reach = std::numeric_limits<float>::infinity();
    int32_t point = std::numeric_limits<int32_t>::max();
    int32_t position = -1;
};

inline __attribute__((always_inline)) bool closer(const Nearest& a, const Nearest& b) {
    return a.reach < b.reach || (a.reach == b.reach && a.point < b.point);
}

// Lowers reach[begin, end) through the point `added` with coordinates `at`
// and returns the nearest of them afterwards; begin is a multiple of 8.
__attribute__((target_clones("arch=x86-64-v3", "default"))) Nearest relax(Outside& o, Metric metric, const float* at,
                                                                          int32_t added, int32_t begin, int32_t end) {
    const i8 lane = {0, 1, 2, 3, 4, 5, 6, 7};
    f8 best = f8{} + std::numeric_limits<float>::infinity();
    i8 best_point = i8{} + std::numeric_limits<int32_t>::max();
    i8 best_position = i8{} - 1;
    for (int32_t t = begin; t < end; t += kLanes) {
        f8 acc = f8{};
        for (int32_t j = 0; j < o.d; ++j) {
            f8 values;
            load(&values, o.feature(j) + t);
            const f8 diff = at[j] - values;
            switch (metric) {
                case Metric::l2: acc += diff * diff; break;
                case Metric::l1: acc += diff < 0.0f ? -diff : diff; break;
                case Metric::cosine: acc += at[j] * values; break;
            }
        }
        if (metric == Metric::cosine) {
            acc = 1.0f - acc;
            acc = acc > 0.0f ? acc : f8{};
        }
        const i8 position = lane + t;
        const i8 inside = position < end;
        f8 reach;
        i8 via;
        load(&reach, o.reach.data() + t);
        load(&via, o.via.data() + t);
        const i8 lower = (acc < reach) & inside;
        reach = lower ? acc : reach;
        via = lower ? added : via;
        store(o.reach.data() + t, reach);
        store(o.via.data() + t, via);
        // Padding never wins, not even a tie at +inf (it carries the largest index).
        i8 point;
        load(&point, o.point.data() + t);
        point = inside ? point : std::numeric_limits<int32_t>::max();
        const f8 candidate = inside ? reach : std::numeric_limits<float>::infinity();
        const i8 better = (candidate < best) | ((candidate == best) & (point < best_point));
        best = better ? candidate : best;
        best_point = better ? point : best_point;
        best_position = better ? position : best_position;
    }
    Nearest out;
    for (int l = 0; l < kLanes; ++l) {
        const Nearest here{best[l], best_point[l], best_position[l]};
        if (here.position >= 0 && closer(here, out)) out = here;
    }
    return out;
}

double exact_distance(const PointMatrix& x, Metric metric, int64_t a, int64_t b) {
    const float* pa = x.row(a);
    const float* pb = x.row(b);
    double s = 0.0, na = 0.0, nb = 0.0;
    for (int32_t j = 0; j < x.cols; ++j) {
        const double u = static_cast<double>(pa[j]);
        const double v = static_cast<double>(pb[j]);
        switch (metric) {
            case Metric::l2: s += (u - v) * (u - v); break;
            case Metric::l1: s += std::fabs(u - v); break;
            case Metric::cosine:
                s += u * v;
                na += u * u;
                nb += v * v;
                break;
        }
    }
    switch (metric) {
        case Metric::l2: return std::sqrt(s);
        case Metric::l1: return s;
        case Metric::cosine: break;
    }
    return std::max(0.0, 1.0 - s / (std::sqrt(na) * std::sqrt(nb)));
}

}  // namespace

std::vector<SlotMerge> single_linkage(const PointMatrix& x, Metric metric, ThreadPool& pool,
                                      const MergeProgress& progress) {
    const int64_t n = x.rows;
    const int32_t d = x.cols;
    std::vector<SlotMerge> merges;
    merges.reserve(static_cast<size_t>(n > 0 ? n - 1 : 0));
    if (n < 2) return merges;

    // Point coordinates as scanned (unit vectors for cosine), all points,
    // so the point just added can be read wherever it was packed.
    std::vector<float> coords(static_cast<size_t>(n) * static_cast<size_t>(d));
    for (int64_t i = 0; i < n; ++i) {
        double scale = 1.0;
        if (metric == Metric::cosine) {
            double norm = 0.0;
            for (int32_t j = 0; j < d; ++j) norm += static_cast<double>(x.row(i)[j]) * static_cast<double>(x.row(i)[j]);
            scale = 1.0 / std::sqrt(norm);
        }
        for (int32_t j = 0; j < d; ++j) {
            coords[static_cast<size_t>(i * d + j)] = static_cast<float>(static_cast<double>(x.row(i)[j]) * scale);
        }
    }
    Outside o;
    o.count = static_cast<int32_t>(n - 1);
    o.capacity = (n - 1 + kLanes - 1) / kLanes * kLanes;
    o.d = d;
    o.features.assign(static_cast<size_t>(o.capacity) * static_cast<size_t>(d), 0.0f);
    o.reach.assign(static_cast<size_t>(o.capacity), std::numeric_limits<float>::infinity());
    o.point.assign(static_cast<size_t>(o.capacity), 0);
    o.via.assign(static_cast<size_t>(o.capacity), 0);
    for (int64_t i = 1; i < n; ++i) {
        for (int32_t j = 0; j < d; ++j) o.feature(j)[i - 1] = coords[static_cast<size_t>(i * d + j)];
        o.point[static_cast<size_t>(i - 1)] = static_cast<int32_t>(i);
    }

    // Chunks big enough that a step's split pays for the hand-off.
    constexpr int32_t kChunk = 16384;
    std::vector<Nearest> chunk_best(static_cast<size_t>(block_count(n, kChunk)));
    int32_t added = 0;
    for (int64_t k = 0; k < n - 1; ++k) {
        const float* at = coords.data() + static_cast<int64_t>(added) * d;
        Nearest best;
        if (o.count <= kChunk || pool.size() == 1) {
            best = relax(o, metric, at, added, 0, o.count);
        } else {
            const int64_t chunks = block_count(o.count, kChunk);
            pool.run(chunks, [&](int64_t c) {
                const auto begin = static_cast<int32_t>(c * kChunk);
                chunk_best[static_cast<size_t>(c)] =
                    relax(o, metric, at, added, begin, std::min(o.count, begin + kChunk));
            });
            for (int64_t c = 0; c < chunks; ++c) {
                if (closer(chunk_best[static_cast<size_t>(c)], best)) best = chunk_best[static_cast<size_t>(c)];
            }
        }
        const int32_t via = o.via[static_cast<size_t>(best.position)];
        merges.push_back(SlotMerge{via, best.point, exact_distance(x, metric, via, best.point)});
        added = best.point;
        o.remove_at(best.position);
        progress.merged(k + 1);
    }
    return merges;
}

}  // namespace pidail
