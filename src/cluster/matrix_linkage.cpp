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

#include "cluster/linkage_algorithms.hpp"
#include "core/huge_pages.hpp"
#include "core/thread_pool.hpp"

namespace pidail {
namespace {

// Row i of the condensed matrix starts at this offset minus (i + 1), so that
// (i, j) for i < j is at row_base[i] + j.
inline int64_t row_base(int64_t n, int64_t i) {
    return i * (2 * n - i - 3) / 2 - 1;
}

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
__attribute__((target_clones("avx2", "default"))) void distance_row(const FeatureColumns& c, Metric metric, int64_t i,
                                                                    double* acc, float* out) {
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
    const auto count = static_cast<size_t>(n) * static_cast<size_t>(n - 1) / 2;
    std::unique_ptr<float[]> d(new float[count]);
    prefer_huge_pages(d.get(), count * sizeof(float));
    const FeatureColumns columns = feature_columns(x, metric);
    // Rows get shorter towards the end; tasks of 64 rows taken in order
    // balance well enough, and each task writes only its own rows.
    constexpr int64_t kRowsPerTask = 64;
    pool.run(block_count(n, kRowsPerTask), [&](int64_t task) {
        std::vector<double> acc(static_cast<size_t>(n));
        const int64_t end = std::min(n, (task + 1) * kRowsPerTask);
        for (int64_t i = task * kRowsPerTask; i < end; ++i) {
            if (i + 1 < n) distance_row(columns, metric, i, acc.data(), d.get() + row_base(n, i) + i + 1);
        }
    });
    return d;
}

// Active clusters as a doubly linked list over slots 0 .. n-1 in increasing
// order, so scans skip merged-away slots.
class ActiveSlots {
public:
    explicit ActiveSlots(int64_t n) : next_(static_cast<size_t>(n) + 1), prev_(static_cast<size_t>(n) + 1) {
        for (int64_t i = 0; i <= n; ++i) {
            next_[static_cast<size_t>(i)] = i + 1;
            prev_[static_cast<size_t>(i)] = i - 1;
        }
        first_ = 0;
        end_ = n;
    }
    int64_t first() const { return first_; }
    int64_t end() const { return end_; }
    int64_t next(int64_t i) const { return next_[static_cast<size_t>(i)]; }
    void remove(int64_t i) {
        const int64_t p = prev_[static_cast<size_t>(i)];
        const int64_t q = next_[static_cast<size_t>(i)];
        if (p >= 0)
            next_[static_cast<size_t>(p)] = q;
        else
            first_ = q;
        prev_[static_cast<size_t>(q)] = p;
    }

private:
    std::vector<int64_t> next_;
    std::vector<int64_t> prev_;
    int64_t first_ = 0;
    int64_t end_ = 0;
};

}  // namespace

std::vector<SlotMerge> matrix_linkage(const PointMatrix& x, Metric metric, Linkage linkage, ThreadPool& pool,
                                      const MergeProgress& progress) {
    const int64_t n = x.rows;
    std::vector<SlotMerge> merges;
    merges.reserve(static_cast<size_t>(n > 0 ? n - 1 : 0));
    if (n < 2) return merges;
    std::unique_ptr<float[]> dist = condensed_distances(x, metric, pool);
    float* const D = dist.get();
    auto at = [&](int64_t i, int64_t j) -> float& { return i < j ? D[row_base(n, i) + j] : D[row_base(n, j) + i]; };

    std::vector<int64_t> size(static_cast<size_t>(n), 1);
    ActiveSlots active(n);
    std::vector<int64_t> chain;
    chain.reserve(static_cast<size_t>(n));
    const bool average = linkage == Linkage::average;

    for (int64_t k = 0; k < n - 1; ++k) {
        if (chain.empty()) chain.push_back(active.first());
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
            // Below x the column of x: strided; above it the row: contiguous.
            for (int64_t i = active.first(); i < x_slot; i = active.next(i)) {
                const float v = D[row_base(n, i) + x_slot];
                if (v < best) {
                    best = v;
                    y = i;
                }
            }
            const float* row = D + row_base(n, x_slot);
            for (int64_t i = active.next(x_slot); i < active.end(); i = active.next(i)) {
                if (row[i] < best) {
                    best = row[i];
                    y = i;
                }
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
        merges.push_back(SlotMerge{x_slot, y_slot, static_cast<double>(best)});

        // The merged cluster lives on in slot y; x leaves.
        const int64_t nx = size[static_cast<size_t>(x_slot)];
        const int64_t ny = size[static_cast<size_t>(y_slot)];
        active.remove(x_slot);
        const auto fx = static_cast<double>(nx);
        const auto fy = static_cast<double>(ny);
        for (int64_t i = active.first(); i < active.end(); i = active.next(i)) {
            if (i == y_slot) continue;
            const float dx = at(i, x_slot);
            float& dy = at(i, y_slot);
            dy = average ? static_cast<float>((fx * static_cast<double>(dx) + fy * static_cast<double>(dy)) / (fx + fy))
                         : std::max(dx, dy);
        }
        size[static_cast<size_t>(y_slot)] = nx + ny;
        size[static_cast<size_t>(x_slot)] = 0;
        progress.merged(k + 1);
    }
    return merges;
}

}  // namespace pidail
