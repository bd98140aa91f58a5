#include "cluster/center_panel.hpp"

#include <algorithm>
#include <limits>

#include "core/simd.hpp"

namespace pidail {
namespace {

using simd::f8;
using simd::i8;
using simd::kLanes;
using simd::load;
using simd::store;
constexpr int kRows = 4;  // points per kernel step

constexpr float kInf = std::numeric_limits<float>::infinity();

struct LaneBest {
    f8 best;
    f8 second;
    i8 index;
};

// The four points' score vectors for centres c0 .. c0+7.
inline __attribute__((always_inline)) void scores_4x8(const float* columns, const float* norms, int32_t padded,
                                                      int32_t d, const float* const* x, int32_t c0, f8* acc) {
    f8 norm;
    load(&norm, norms + c0);
    for (int r = 0; r < kRows; ++r) acc[r] = norm;
    for (int32_t j = 0; j < d; ++j) {
        f8 w;
        load(&w, columns + static_cast<int64_t>(j) * padded + c0);
        for (int r = 0; r < kRows; ++r) acc[r] += w * (-2.0f * x[r][j]);
    }
}

// The same for centres c0 .. c0+15: two centre vectors per load of the four
// point values, which keeps the multiply-add units rather than the loads busy.
inline __attribute__((always_inline)) void scores_4x16(const float* columns, const float* norms, int32_t padded,
                                                       int32_t d, const float* const* x, int32_t c0, f8 (*acc)[2]) {
    f8 norm0, norm1;
    load(&norm0, norms + c0);
    load(&norm1, norms + c0 + kLanes);
    for (int r = 0; r < kRows; ++r) {
        acc[r][0] = norm0;
        acc[r][1] = norm1;
    }
    for (int32_t j = 0; j < d; ++j) {
        const float* column = columns + static_cast<int64_t>(j) * padded + c0;
        f8 w0, w1;
        load(&w0, column);
        load(&w1, column + kLanes);
        for (int r = 0; r < kRows; ++r) {
            const float m = -2.0f * x[r][j];
            acc[r][0] += w0 * m;
            acc[r][1] += w1 * m;
        }
    }
}

// Folds one vector of scores for centres index .. index+7 into a row's
// per-lane best and second best; chunks arrive in increasing centre order,
// so strict comparisons keep the lower index on ties.
inline __attribute__((always_inline)) void fold(LaneBest& l, const f8& score, const i8& index) {
    const i8 better = score < l.best;
    // The displaced best becomes the second; otherwise the new score may
    // still beat the second.
    l.second = better ? l.best : (score < l.second ? score : l.second);
    l.best = better ? score : l.best;
    l.index = better ? index : l.index;
}

// The point rows of one kernel step; past the end, repeat the last point
// (its results are simply not stored).
inline __attribute__((always_inline)) void step_rows(const float* points, int64_t i, int64_t count, int32_t d,
                                                     const float** x) {
    for (int r = 0; r < kRows; ++r) {
        const int64_t row = std::min<int64_t>(i + r, count - 1);
        x[r] = points + row * d;
    }
}

__attribute__((target_clones("arch=x86-64-v3", "default"))) void nearest_two_kernel(
    const float* columns, const float* norms, int32_t padded, int32_t d, const float* points, int64_t count,
    int32_t* best, float* best_score, float* second_score) {
    const i8 lane_offsets = {0, 1, 2, 3, 4, 5, 6, 7};
    for (int64_t i = 0; i < count; i += kRows) {
        const float* x[kRows];
        step_rows(points, i, count, d, x);
        LaneBest lanes[kRows];
        for (auto& l : lanes) {
            l.best = f8{} + kInf;
            l.second = f8{} + kInf;
            l.index = i8{};
        }
        int32_t c0 = 0;
        for (; c0 + 2 * kLanes <= padded; c0 += 2 * kLanes) {
            f8 acc[kRows][2];
            scores_4x16(columns, norms, padded, d, x, c0, acc);
            for (int r = 0; r < kRows; ++r) {
                fold(lanes[r], acc[r][0], lane_offsets + c0);
                fold(lanes[r], acc[r][1], lane_offsets + (c0 + kLanes));
            }
        }
        if (c0 < padded) {
            f8 acc[kRows];
            scores_4x8(columns, norms, padded, d, x, c0, acc);
            for (int r = 0; r < kRows; ++r) fold(lanes[r], acc[r], lane_offsets + c0);
        }
        for (int r = 0; r < kRows && i + r < count; ++r) {
            const LaneBest& l = lanes[r];
            int win = 0;
            for (int lane = 1; lane < kLanes; ++lane) {
                if (l.best[lane] < l.best[win] || (l.best[lane] == l.best[win] && l.index[lane] < l.index[win])) {
                    win = lane;
                }
            }
            float second = l.second[win];
            for (int lane = 0; lane < kLanes; ++lane) {
                if (lane != win) second = std::min(second, l.best[lane]);
            }
            best[i + r] = l.index[win];
            best_score[i + r] = l.best[win];
            second_score[i + r] = second;
        }
    }
}

__attribute__((target_clones("arch=x86-64-v3", "default"))) void potentials_kernel(
    const float* columns, const float* norms, int32_t padded, int32_t d, const float* points, const float* point_norms,
    const float* closest, int64_t count, float* sq, double* pot) {
    for (int64_t i = 0; i < count; i += kRows) {
        const float* x[kRows];
        step_rows(points, i, count, d, x);
        for (int32_t c0 = 0; c0 < padded; c0 += kLanes) {
            f8 acc[kRows];
            scores_4x8(columns, norms, padded, d, x, c0, acc);
            f8 sum = f8{};
            for (int r = 0; r < kRows && i + r < count; ++r) {
                f8 d2 = acc[r] + point_norms[i + r];
                d2 = d2 > 0.0f ? d2 : f8{};
                store(sq + (i + r) * padded + c0, d2);
                const f8 near = f8{} + closest[i + r];
                sum += d2 < near ? d2 : near;
            }
            for (int lane = 0; lane < kLanes; ++lane) pot[c0 + lane] += static_cast<double>(sum[lane]);
        }
    }
}

}  // namespace

void CenterPanel::load(const float* centers, int32_t k, int32_t d) {
    k_ = k;
    d_ = d;
    padded_ = (k + kLanes - 1) / kLanes * kLanes;
    columns_.assign(static_cast<size_t>(d) * static_cast<size_t>(padded_), 0.0f);
    norms_.assign(static_cast<size_t>(padded_), kInf);
    for (int32_t c = 0; c < k; ++c) {
        const float* row = centers + static_cast<int64_t>(c) * d;
        for (int32_t j = 0; j < d; ++j) columns_[static_cast<size_t>(j) * padded_ + c] = row[j];
        norms_[static_cast<size_t>(c)] = squared_norm(row, d);
    }
}

void CenterPanel::nearest_two(const float* points, int64_t count, int32_t* best, float* best_score,
                              float* second_score) const {
    if (count <= 0) return;
    nearest_two_kernel(columns_.data(), norms_.data(), padded_, d_, points, count, best, best_score, second_score);
}

void CenterPanel::potentials(const float* points, const float* point_norms, const float* closest, int64_t count,
                             float* sq, double* pot) const {
    std::fill(pot, pot + padded_, 0.0);
    if (count <= 0) return;
    potentials_kernel(columns_.data(), norms_.data(), padded_, d_, points, point_norms, closest, count, sq, pot);
}

float squared_norm(const float* x, int32_t d) {
    float s = 0.0f;
    for (int32_t j = 0; j < d; ++j) s += x[j] * x[j];
    return s;
}

// Four partial sums let the compiler keep four lanes busy (a single running
// sum is one long dependency chain); the order is fixed, so the value is too.
__attribute__((target_clones("arch=x86-64-v3", "default"))) double squared_distance(const float* a, const float* b,
                                                                                    int32_t d) {
    double part[4] = {0.0, 0.0, 0.0, 0.0};
    int32_t j = 0;
    for (; j + 4 <= d; j += 4) {
        for (int l = 0; l < 4; ++l) {
            const double diff = static_cast<double>(a[j + l]) - static_cast<double>(b[j + l]);
            part[l] += diff * diff;
        }
    }
    for (; j < d; ++j) {
        const double diff = static_cast<double>(a[j]) - static_cast<double>(b[j]);
        part[0] += diff * diff;
    }
    return (part[0] + part[1]) + (part[2] + part[3]);
}

}  // namespace pidail
