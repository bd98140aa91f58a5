#include "cluster/points.hpp"

#include <cmath>
#include <limits>

#include "core/checked_math.hpp"
#include "core/error.hpp"

namespace pidail {

void check_strided_points(const StridedPoints& x, const char* name) {
    if (x.rows < 1) fail(ErrorKind::invalid_argument, name, "->rows is ", x.rows, "; there must be at least one point");
    if (x.cols < 1 || x.cols > kMaxPointCols) {
        fail(ErrorKind::invalid_argument, name, "->cols is ", x.cols, "; it must be 1 .. ", kMaxPointCols);
    }
    if (x.data == nullptr) fail(ErrorKind::invalid_argument, name, "->data is NULL");
    if (x.row_stride < 1 || x.col_stride < 1) {
        fail(ErrorKind::shape, name, " has row_stride ", x.row_stride, " and col_stride ", x.col_stride,
             "; both must be at least 1");
    }
    // Rows may not share elements: either each row's elements lie within one
    // row_stride (row-major-like) or each column's within one col_stride
    // (column-major-like). A one-row or one-column view only needs the
    // other stride to be positive. A span that overflows cannot fit.
    auto span_fits = [](int64_t count, int64_t stride, int64_t limit) {
        int64_t span = 0;
        return !__builtin_mul_overflow(count - 1, stride, &span) && span < limit;
    };
    const bool row_major_like = x.rows == 1 || span_fits(x.cols, x.col_stride, x.row_stride);
    const bool col_major_like = x.cols == 1 || span_fits(x.rows, x.row_stride, x.col_stride);
    if (!row_major_like && !col_major_like) {
        fail(ErrorKind::shape, name, " with ", x.rows, " rows, ", x.cols, " columns, row_stride ", x.row_stride,
             " and col_stride ", x.col_stride, " has overlapping rows; a row-major array has row_stride = cols and ",
             "col_stride = 1, a column-major one row_stride = 1 and col_stride = rows");
    }
    const auto max_offset = std::numeric_limits<int64_t>::max() / static_cast<int64_t>(sizeof(float));
    int64_t last_row = 0;
    int64_t last_col = 0;
    int64_t extent = 0;
    if (__builtin_mul_overflow(x.rows - 1, x.row_stride, &last_row) ||
        __builtin_mul_overflow(x.cols - 1, x.col_stride, &last_col) ||
        __builtin_add_overflow(last_row, last_col, &extent) || extent > max_offset) {
        fail(ErrorKind::shape, name, " with ", x.rows, " rows, ", x.cols, " columns, row_stride ", x.row_stride,
             " and col_stride ", x.col_stride, " reaches beyond the address space");
    }
}

PointMatrix copy_points(const StridedPoints& x, const char* name) {
    check_strided_points(x, name);
    PointMatrix m;
    m.rows = x.rows;
    m.cols = static_cast<int32_t>(x.cols);
    uint64_t count = 0;
    if (!checked_mul(static_cast<uint64_t>(x.rows), static_cast<uint64_t>(x.cols), &count) ||
        count > std::numeric_limits<size_t>::max() / sizeof(float)) {
        fail(ErrorKind::out_of_memory, name, " has ", x.rows, " x ", x.cols, " values, more than memory can hold");
    }
    m.values.resize(static_cast<size_t>(count));
    float* out = m.values.data();
    for (int64_t i = 0; i < x.rows; ++i) {
        const float* in = x.data + i * x.row_stride;
        for (int64_t j = 0; j < x.cols; ++j) {
            const float v = in[j * x.col_stride];
            if (!std::isfinite(v)) {
                fail(ErrorKind::invalid_argument, name, " has ", v, " at row ", i, ", column ", j,
                     "; points must be finite");
            }
            *out++ = v;
        }
    }
    return m;
}

void check_point_magnitudes(const PointMatrix& x, const char* name) {
    for (size_t i = 0; i < x.values.size(); ++i) {
        const float v = x.values[i];
        if (std::fabs(static_cast<double>(v)) > kMaxPointMagnitude) {
            fail(ErrorKind::invalid_argument, name, " has ", v, " at row ", i / static_cast<size_t>(x.cols),
                 ", column ", i % static_cast<size_t>(x.cols),
                 " (after any centring or standardisation): distances are computed in ",
                 "float32, which holds values up to ", kMaxPointMagnitude,
                 " in magnitude; rescale the features or set standardize");
        }
    }
}

void reject_zero_points(const PointMatrix& x, const char* name, bool scaled) {
    for (int64_t i = 0; i < x.rows; ++i) {
        const float* row = x.row(i);
        bool zero = true;
        for (int32_t j = 0; j < x.cols && zero; ++j) zero = row[j] == 0.0f;
        if (zero) {
            fail(ErrorKind::invalid_argument, name, " row ", i, " is all zeros",
                 scaled ? " after standardisation (it is the feature means)" : "",
                 ", which has no direction: the cosine metric cannot compare it");
        }
    }
}

}  // namespace pidail
