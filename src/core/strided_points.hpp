// A borrowed view of a float matrix with any row and column strides (in
// elements), so that row-major C and column-major Julia arrays, and a
// dataset's own observation column, all reach the clusterers and the batch
// policies without a copy. The C API's pidail_matrix_view maps onto it
// field for field.
#pragma once

#include <cstdint>

namespace pidail {

struct StridedPoints {
    const float* data = nullptr;
    int64_t rows = 0;
    int64_t cols = 0;
    int64_t row_stride = 0;
    int64_t col_stride = 0;

    // A dense row-major rows x cols block starting at `data`.
    static StridedPoints row_major(const float* data, int64_t rows, int64_t cols) {
        return StridedPoints{data, rows, cols, cols, 1};
    }
};

}  // namespace pidail
