// Distances from points to a set of centres, through the expansion
// ||x - c||^2 = ||x||^2 - 2 x.c + ||c||^2: per point only ||c||^2 - 2 x.c
// (the "score") varies between centres, and that is a matrix product. The
// centres are stored transposed and padded to whole SIMD vectors, and the
// kernel computes 4 points x 16 centres per step (x 8 for a last odd vector
// and for k-means++ candidates), each point value loaded once for all the
// centres of the step: a small matrix-product micro-kernel whose working set
// (one panel) stays in the first-level cache.
#pragma once

#include <cstdint>
#include <vector>

namespace pidail {

class CenterPanel {
public:
    // `centers` holds k rows of d floats.
    void load(const float* centers, int32_t k, int32_t d);

    int32_t k() const { return k_; }
    int32_t d() const { return d_; }

    // For `count` points (rows of d floats at `points`): the nearest centre,
    // its score and the second-lowest score (+inf when k is 1). Ties go to the
    // lower centre index.
    void nearest_two(const float* points, int64_t count, int32_t* best, float* best_score, float* second_score) const;

    // For k-means++ candidates: the squared distances of `count` points to
    // every centre, sq[i * padded() + c] (from the expansion, clamped at 0),
    // and each centre's potential, pot[c] = sum over i of
    // min(closest[i], sq[i][c]); pot holds padded() values.
    void potentials(const float* points, const float* point_norms, const float* closest, int64_t count, float* sq,
                    double* pot) const;

    int32_t padded() const { return padded_; }

private:
    int32_t k_ = 0;
    int32_t d_ = 0;
    int32_t padded_ = 0;          // k rounded up to a multiple of 8
    std::vector<float> columns_;  // d x padded_: columns_[j * padded_ + c] = centre c, feature j
    std::vector<float> norms_;    // padded_; +inf for padding, which so never wins
};

// ||x||^2 of a point, in float like the scores.
float squared_norm(const float* x, int32_t d);

// Exact squared distance in double, for bounds and inertia.
double squared_distance(const float* a, const float* b, int32_t d);

}  // namespace pidail
