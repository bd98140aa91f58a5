// pidail_matrix_view (base.h) to and from the library's StridedPoints: the
// same five fields, so matrices cross the boundary without a copy.
#pragma once

#include "capi/barrier.hpp"
#include "core/strided_points.hpp"
#include "pidail/base.h"

namespace pidail::capi {

// The caller's view; `name` names the argument when it is NULL. The
// consumer checks strides and extents (check_strided_points).
inline StridedPoints points_from(const pidail_matrix_view* x, const char* name) {
    require_non_null(x, name);
    return StridedPoints{x->data, x->rows, x->cols, x->row_stride, x->col_stride};
}

inline pidail_matrix_view view_of(const StridedPoints& p) {
    return pidail_matrix_view{p.data, p.rows, p.cols, p.row_stride, p.col_stride};
}

}  // namespace pidail::capi
