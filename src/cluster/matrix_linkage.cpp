// Complete and average linkage by the nearest-neighbour chain (Murtagh
// 1983; the variant of Müllner 2011, as in scipy's nn_chain) over a
// condensed distance matrix stored in float32 — half the memory and memory
// traffic of the usual float64, which is what bounds this algorithm.
// Distances are computed in double and rounded once on storage; Lance-
// Williams updates are computed in double from the stored values.
//
// The chain: start anywhere, repeatedly step to the current cluster's
// nearest neighbour (preferring the previous cluster on ties, so that the
// chain never cycles) until two clusters are each other's nearest
// neighbours; merge them (for these reducible linkages that pair belongs in
// the dendrogram) and continue from what remains of the chain.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "cluster/agglomerative.hpp"
#include "cluster/linkage_algorithms.hpp"
#include "core/huge_pages.hpp"
#include "core/thread_pool.hpp"

namespace pidail {
namespace {

// The condensed matrix is stored in 4 x 4 tiles (16 floats: one cache line)
// of the upper triangle, tile rows one after another. Reading a cluster's
// distances means its row (j > i) and its column (j < i); in plain
// row-major condensed order every column element is a cache line of its
// own, in tiles four consecutive rows share one, which halves the memory
// traffic of the nearest-neighbour scans that bound this algorithm.
// Element (i, j), i < j, lives at row_base(n, i) + column_code(j).
inline int64_t column_code(int64_t j) {
    return 16 * (j >> 2) + (j & 3);
}

inline int64_t row_base(int64_t n, int64_t i) {
    const int64_t tiles = (n + 3) / 4;
    const int64_t I = i >> 2;
    const int64_t tiles_before = I * tiles - I * (I - 1) / 2;
    return 16 * tiles_before - 16 * I + 4 * (i & 3);
}

}  // namespace

uint64_t distance_matrix_bytes(int64_t n) {
    if (n < 2) return 0;
    // Whole tiles of the upper triangle, diagonal tiles included.
    const auto tiles = static_cast<unsigned __int128>((n + 3) / 4);
    const unsigned __int128 bytes = tiles * (tiles + 1) / 2 * 16 * sizeof(float);
    return bytes > std::numeric_limits<uint64_t>::max() ? std::numeric_limits<uint64_t>::max()
                                                        : static_cast<uint64_t>(bytes);
}

namespace {

// The points by feature, in double, so that a row of distances is a loop
// over contiguous memory that the compiler vectorises.
struct FeatureColumns {
    int64_t n = 0;
    int32_t d = 0;
    std::vector<double> values;  // d x n
    const double* column(int32_t j) const { return values.data() + static_cast<int64_t>(j) * n; }
};

FeatureColumns feature_columns(const PointMatrix& x, Metric metric) {
    FeatureColumns c;
    c.n = x.rows;
    c.d = x.cols;
    c.values.resize(static_cast<size_t>(x.rows) * static_cast<size_t>(x.cols));
    for (int64_t i = 0; i < x.rows; ++i) {
        const float* row = x.row(i);
        double scale = 1.0;
        if (metric == Metric::cosine) {
            // Unit vectors turn cosine distance into 1 - dot product.
            double norm = 0.0;
            for (int32_t j = 0; j < x.cols; ++j) norm += static_cast<double>(row[j]) * static_cast<double>(row[j]);
            scale = 1.0 / std::sqrt(norm);
        }
        for (int32_t j = 0; j < x.cols; ++j)
            c.values[static_cast<size_t>(j) * x.rows + i] = static_cast<double>(row[j]) * scale;
    }
    return c;
}

// Distances from point i to points i+1 .. n-1 into out[0 .. n-i-2].
__attribute__((target_clones("arch=x86-64-v3", "default"))) void distance_row(const FeatureColumns& c, Metric metric,
                                                                              int64_t i, double* acc, float* out) {
    const int64_t begin = i + 1;
    const int64_t count = c.n - begin;
    std::fill(acc, acc + count, 0.0);
    for (int32_t j = 0; j < c.d; ++j) {
        const double* col = c.column(j) + begin;
        const double xi = c.column(j)[i];
        switch (metric) {
            case Metric::l2:
                for (int64_t t = 0; t < count; ++t) {
                    const double diff = xi - col[t];
                    acc[t] += diff * diff;
                }
                break;
            case Metric::l1:
                for (int64_t t = 0; t < count; ++t) acc[t] += std::fabs(xi - col[t]);
                break;
            case Metric::cosine:
                for (int64_t t = 0; t < count; ++t) acc[t] += xi * col[t];
                break;
        }
    }
    switch (metric) {
        case Metric::l2:
            for (int64_t t = 0; t < count; ++t) out[t] = static_cast<float>(std::sqrt(acc[t]));
            break;
        case Metric::l1:
            for (int64_t t = 0; t < count; ++t) out[t] = static_cast<float>(acc[t]);
            break;
        case Metric::cosine:
            for (int64_t t = 0; t < count; ++t) out[t] = static_cast<float>(std::max(0.0, 1.0 - acc[t]));
            break;
    }
}

std::unique_ptr<float[]> condensed_distances(const PointMatrix& x, Metric metric, ThreadPool& pool) {
    const int64_t n = x.rows;
    const size_t count = distance_matrix_bytes(n) / sizeof(float);
    std::unique_ptr<float[]> d(new float[count]);
    prefer_huge_pages(d.get(), count * sizeof(float));
    const FeatureColumns columns = feature_columns(x, metric);
    // Rows get shorter towards the end; tasks of 64 rows taken in order
    // balance well enough, and each task writes only its own tile rows.
    constexpr int64_t kRowsPerTask = 64;
    pool.run(block_count(n, kRowsPerTask), [&](int64_t task) {
        std::vector<double> acc(static_cast<size_t>(n));
        std::vector<float> row(static_cast<size_t>(n));
        const int64_t end = std::min(n, (task + 1) * kRowsPerTask);
        for (int64_t i = task * kRowsPerTask; i < end; ++i) {
            if (i + 1 >= n) continue;
            distance_row(columns, metric, i, acc.data(), row.data());
            float* out = d.get() + row_base(n, i);
            for (int64_t j = i + 1; j < n; ++j) out[column_code(j)] = row[static_cast<size_t>(j - i - 1)];
        }
    });
    return d;
}

// The active clusters' slots in increasing order, each with the offset of
// its condensed row, packed in arrays: a scan reads them sequentially and
// its matrix loads do not depend on one another (a linked list would chain
// every load to the previous one). Removing a slot shifts the tail down,
// O(n) per merge, O(n^2) bytes moved in all: little next to the scans.
class ActiveSlots {
public:
    explicit ActiveSlots(int64_t n)
        : slot_(static_cast<size_t>(n)), base_(static_cast<size_t>(n)), code_(static_cast<size_t>(n)) {
        for (int64_t i = 0; i < n; ++i) {
            slot_[static_cast<size_t>(i)] = i;
            base_[static_cast<size_t>(i)] = row_base(n, i);
            code_[static_cast<size_t>(i)] = column_code(i);
        }
    }
    int64_t size() const { return static_cast<int64_t>(slot_.size()); }
    const int64_t* slots() const { return slot_.data(); }
    const int64_t* bases() const { return base_.data(); }
    const int64_t* codes() const { return code_.data(); }
    // Index of `slot` in the packed arrays.
    int64_t index_of(int64_t slot) const { return std::lower_bound(slot_.begin(), slot_.end(), slot) - slot_.begin(); }
    void remove(int64_t slot) {
        const auto at = static_cast<std::ptrdiff_t>(index_of(slot));
        slot_.erase(slot_.begin() + at);
        base_.erase(base_.begin() + at);
        code_.erase(code_.begin() + at);
    }

private:
    std::vector<int64_t> slot_;
    std::vector<int64_t> base_;
    std::vector<int64_t> code_;
};

// Below this many slots the matrix fits in cache and compacting saves little.
constexpr int64_t kCompactFrom = 64;

// Renumbers the active slots 0 .. m-1 (in their order, so ties still go to
// the lowest slot) and moves their distances into the front of the same
// buffer as the matrix of m slots. Scans touch every tile row holding an
// active cluster, so once a quarter of the clusters are gone a compact matrix means
// fewer cache lines per scan, and soon one that fits in cache. Moving in
// place is safe: walking the new layout in storage order, each element's old
// offset is at or after its new one, which is at or after every element
// already written.
void compact(float* D, int64_t slots_n, ActiveSlots& active, std::vector<int64_t>& size, std::vector<int64_t>& point_of,
             std::vector<int64_t>& chain) {
    const int64_t m = active.size();
    const std::vector<int64_t> old(active.slots(), active.slots() + m);
    const int64_t tiles = (m + 3) / 4;
    for (int64_t ti = 0; ti < tiles; ++ti) {
        for (int64_t tj = ti; tj < tiles; ++tj) {
            for (int64_t a = 4 * ti; a < std::min(m, 4 * ti + 4); ++a) {
                const int64_t old_base = row_base(slots_n, old[static_cast<size_t>(a)]);
                const int64_t new_base = row_base(m, a);
                for (int64_t b = std::max(a + 1, 4 * tj); b < std::min(m, 4 * tj + 4); ++b) {
                    D[new_base + column_code(b)] = D[old_base + column_code(old[static_cast<size_t>(b)])];
                }
            }
        }
    }
    std::vector<int64_t> renumbered(static_cast<size_t>(slots_n), -1);
    for (int64_t a = 0; a < m; ++a) {
        const auto o = static_cast<size_t>(old[static_cast<size_t>(a)]);
        renumbered[o] = a;
        size[static_cast<size_t>(a)] = size[o];
        point_of[static_cast<size_t>(a)] = point_of[o];
    }
    for (int64_t& c : chain) c = renumbered[static_cast<size_t>(c)];
    active = ActiveSlots(m);
}

// How many rows ahead the column loads are prefetched. Each load is a miss
// to a different tile row; once the matrix outgrows the last-level cache
// (20k points, 766 MB, here) a deep window keeps enough misses in flight:
// 96 rows ran the 20k average linkage about 10% faster than 24, and made
// no difference at 10k (2026-12-15, see docs/benchmarks.md).
constexpr int64_t kPrefetchAhead = 96;

struct Nearest {
    float distance = std::numeric_limits<float>::infinity();
    int64_t slot = -1;
};

// The first active cluster at the smallest distance from x, skipping x
// itself. (Splitting this scan over threads was tried: waking a worker for
// each scan costs more than the scan's second stream of misses gains.) Below x the distances are x's
// column (one load per row, prefetched a few rows ahead to keep several
// misses in flight); above it, x's own row.
Nearest nearest(const float* D, const ActiveSlots& active, int64_t slots_n, int64_t x) {
    const int64_t begin = 0;
    const int64_t end = active.size();
    const int64_t* slots = active.slots();
    const int64_t* bases = active.bases();
    const int64_t* codes = active.codes();
    const int64_t split = std::min(end, active.index_of(x));
    const int64_t x_code = column_code(x);
    Nearest out;
    int64_t t = begin;
    for (; t < split; ++t) {
        if (t + kPrefetchAhead < split) __builtin_prefetch(D + bases[t + kPrefetchAhead] + x_code);
        const float v = D[bases[t] + x_code];
        if (v < out.distance) {
            out.distance = v;
            out.slot = slots[t];
        }
    }
    const float* row = D + row_base(slots_n, x);
    for (t = std::max(t, begin); t < end; ++t) {
        if (slots[t] == x) continue;
        const float v = row[codes[t]];
        if (v < out.distance) {
            out.distance = v;
            out.slot = slots[t];
        }
    }
    return out;
}

// Lance-Williams: the distances from the cluster merged into slot y (from
// clusters x and y, of nx and ny points; x has already left the active
// slots) to every other active cluster. Either slot may be the lower one.
void update_merged(float* D, const ActiveSlots& active, int64_t slots_n, int64_t x, int64_t y, bool average, double nx,
                   double ny) {
    const int64_t* slots = active.slots();
    const int64_t* bases = active.bases();
    const int64_t* codes = active.codes();
    const int64_t m = active.size();
    const int64_t x_base = row_base(slots_n, x);
    const int64_t y_base = row_base(slots_n, y);
    const int64_t x_code = column_code(x);
    const int64_t y_code = column_code(y);
    auto update = [&](int64_t begin, int64_t end) {
        for (int64_t t = begin; t < end; ++t) {
            const int64_t i = slots[t];
            if (t + kPrefetchAhead < end && slots[t + kPrefetchAhead] < y) {
                __builtin_prefetch(D + bases[t + kPrefetchAhead] + y_code, 1);
                __builtin_prefetch(D + bases[t + kPrefetchAhead] + x_code);
            }
            if (i == y) continue;
            // (i, x) and (i, y) live in the row of the smaller slot.
            const float dx = i < x ? D[bases[t] + x_code] : D[x_base + codes[t]];
            float& dy = i < y ? D[bases[t] + y_code] : D[y_base + codes[t]];
            dy = average ? static_cast<float>((nx * static_cast<double>(dx) + ny * static_cast<double>(dy)) / (nx + ny))
                         : std::max(dx, dy);
        }
    };
    update(0, m);
}

}  // namespace

std::vector<SlotMerge> matrix_linkage(const PointMatrix& x, Metric metric, Linkage linkage, ThreadPool& pool,
                                      const MergeProgress& progress) {
    const int64_t n = x.rows;
    std::vector<SlotMerge> merges;
    merges.reserve(static_cast<size_t>(n > 0 ? n - 1 : 0));
    if (n < 2) return merges;
    std::unique_ptr<float[]> dist = condensed_distances(x, metric, pool);
    float* const D = dist.get();
    // Slots are renumbered when the matrix is compacted; `slots_n` is their
    // current count and point_of names a point of each slot's cluster.
    int64_t slots_n = n;
    std::vector<int64_t> point_of(static_cast<size_t>(n));
    for (int64_t i = 0; i < n; ++i) point_of[static_cast<size_t>(i)] = i;
    auto at = [&](int64_t i, int64_t j) -> float& {
        return i < j ? D[row_base(slots_n, i) + column_code(j)] : D[row_base(slots_n, j) + column_code(i)];
    };

    std::vector<int64_t> size(static_cast<size_t>(n), 1);
    ActiveSlots active(n);
    std::vector<int64_t> chain;
    chain.reserve(static_cast<size_t>(n));
    const bool average = linkage == Linkage::average;

    for (int64_t k = 0; k < n - 1; ++k) {
        if (chain.empty()) chain.push_back(active.slots()[0]);
        int64_t x_slot = 0;
        int64_t y_slot = 0;
        float best = 0.0f;
        for (;;) {
            x_slot = chain.back();
            int64_t y = -1;
            best = std::numeric_limits<float>::infinity();
            if (chain.size() > 1) {
                y = chain[chain.size() - 2];
                best = at(x_slot, y);
            }
            const Nearest near = nearest(D, active, slots_n, x_slot);
            if (near.distance < best) {
                best = near.distance;
                y = near.slot;
            }
            if (chain.size() > 1 && y == chain[chain.size() - 2]) {
                y_slot = y;
                break;
            }
            chain.push_back(y);
        }
        chain.pop_back();
        chain.pop_back();
        if (x_slot > y_slot) std::swap(x_slot, y_slot);
        merges.push_back(SlotMerge{point_of[static_cast<size_t>(x_slot)], point_of[static_cast<size_t>(y_slot)],
                                   static_cast<double>(best)});

        // The merged cluster lives on in the lower slot x; y leaves. More of a
        // low slot's distances lie in its own row (the slots above it), which a
        // scan reads as one sequential stream rather than a gather down a
        // column: 20k average linkage ran 5-18% faster than keeping slot y.
        const int64_t nx = size[static_cast<size_t>(x_slot)];
        const int64_t ny = size[static_cast<size_t>(y_slot)];
        active.remove(y_slot);
        update_merged(D, active, slots_n, y_slot, x_slot, average, static_cast<double>(ny), static_cast<double>(nx));
        size[static_cast<size_t>(x_slot)] = nx + ny;
        size[static_cast<size_t>(y_slot)] = 0;
        if (active.size() * 4 <= slots_n * 3 && slots_n >= kCompactFrom) {
            compact(D, slots_n, active, size, point_of, chain);
            slots_n = active.size();
        }
        progress.merged(k + 1);
    }
    return merges;
}

}  // namespace pidail
