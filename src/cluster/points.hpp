// The points a clusterer works on. Callers hand over a strided view (any
// row and column strides, so row-major C and column-major Julia arrays both
// pass without a copy on their side); the clusterers copy it once into a
// dense row-major PointMatrix, checking every value on the way.
#pragma once

#include <cstdint>
#include <vector>

#include "core/strided_points.hpp"

namespace pidail {

struct PointMatrix {
    int64_t rows = 0;
    int32_t cols = 0;
    std::vector<float> values;  // rows * cols, row-major

    const float* row(int64_t i) const { return values.data() + i * cols; }
    float* row(int64_t i) { return values.data() + i * cols; }
};

// Most features a point may have (the same bound as dataset observations).
constexpr int64_t kMaxPointCols = int64_t{1} << 20;

// Throws Error(invalid_argument) or Error(shape), naming `name` and the
// field, for a NULL pointer, no rows or columns, strides below 1, rows that
// overlap one another, or an extent beyond the address space.
void check_strided_points(const StridedPoints& x, const char* name);

// A checked dense copy; a NaN or Inf is Error(invalid_argument) naming its
// row and column.
PointMatrix copy_points(const StridedPoints& x, const char* name);

// Distances are computed in float32, and a squared distance of values much
// beyond this overflows it (sums of d squares, Ward's size weights).
constexpr double kMaxPointMagnitude = 1e12;

// Throws Error(invalid_argument) naming `name`, the value, its row and
// column when a value of the (scaled) points exceeds kMaxPointMagnitude.
void check_point_magnitudes(const PointMatrix& x, const char* name);

// The cosine metric compares directions; an all-zero point has none.
// Throws Error(invalid_argument) naming the first such row (`scaled`: the
// point became zero through standardisation, which the message says).
void reject_zero_points(const PointMatrix& x, const char* name, bool scaled);

}  // namespace pidail
