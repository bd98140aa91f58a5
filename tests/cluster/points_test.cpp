// check_strided_points and copy_points: which views are accepted, what each
// rejection names, strided reads in every layout, and strides so large that
// the checks themselves must not overflow (UBSan watches those).
#include "cluster/points.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "../data/expect_pidail_error.hpp"

namespace pidail {
namespace {

constexpr int64_t kInt64Max = std::numeric_limits<int64_t>::max();

const std::vector<float>& twelve() {
    static const std::vector<float> v = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
    return v;
}

StridedPoints view(int64_t rows, int64_t cols, int64_t row_stride, int64_t col_stride) {
    return StridedPoints{twelve().data(), rows, cols, row_stride, col_stride};
}

TEST(StridedPoints, MissingOrEmptyViews) {
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "x->rows is 0", check_strided_points(view(0, 2, 2, 1), "x"));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "x->rows is -1", check_strided_points(view(-1, 2, 2, 1), "x"));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "x->cols is 0", check_strided_points(view(2, 0, 2, 1), "x"));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "x->cols is 1048577",
                        check_strided_points(view(1, kMaxPointCols + 1, 1, 1), "x"));
    StridedPoints null = view(2, 2, 2, 1);
    null.data = nullptr;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "x->data is NULL", check_strided_points(null, "x"));
}

TEST(StridedPoints, StridesBelowOne) {
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "row_stride 0 and col_stride 1", check_strided_points(view(2, 2, 0, 1), "x"));
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "row_stride 2 and col_stride 0", check_strided_points(view(2, 2, 2, 0), "x"));
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "row_stride -2", check_strided_points(view(2, 2, -2, 1), "x"));
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "col_stride -1", check_strided_points(view(2, 2, 2, -1), "x"));
}

TEST(StridedPoints, OverlappingRows) {
    for (auto [rs, cs] : {std::pair<int64_t, int64_t>{1, 1}, {1, 2}, {2, 1}, {2, 2}}) {
        EXPECT_PIDAIL_ERROR(ErrorKind::shape, "overlapping rows", check_strided_points(view(3, 3, rs, cs), "x"));
    }
    // The message says what a valid layout looks like.
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "row_stride = cols", check_strided_points(view(3, 3, 1, 1), "x"));
}

TEST(StridedPoints, AcceptedLayouts) {
    EXPECT_NO_THROW(check_strided_points(view(4, 3, 3, 1), "x"));  // row-major
    EXPECT_NO_THROW(check_strided_points(view(4, 3, 1, 4), "x"));  // column-major
    EXPECT_NO_THROW(check_strided_points(view(3, 2, 4, 1), "x"));  // padded rows
    EXPECT_NO_THROW(check_strided_points(view(3, 2, 1, 5), "x"));  // padded columns
    EXPECT_NO_THROW(check_strided_points(view(1, 3, 1, 4), "x"));  // one row: any row stride
    EXPECT_NO_THROW(check_strided_points(view(3, 1, 4, 1), "x"));  // one column: any col stride
    EXPECT_NO_THROW(check_strided_points(view(2, 2, 1, 2), "x"));  // 2 x 2 column-major
}

// Strides whose products exceed int64: the view must be refused as
// reaching beyond the address space, and the checks must not themselves
// overflow on the way (signed overflow is undefined behaviour).
TEST(StridedPoints, HugeStridesAreRefusedWithoutOverflowing) {
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "address space", check_strided_points(view(8, 2, kInt64Max / 2, 1), "x"));
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "address space", check_strided_points(view(2, 8, 1, kInt64Max / 2), "x"));
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "address space", check_strided_points(view(2, 2, kInt64Max, 1), "x"));
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "address space", check_strided_points(view(2, 2, 2, kInt64Max), "x"));
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "address space", check_strided_points(view(kInt64Max, 1, kInt64Max, 1), "x"));
}

TEST(CopyPoints, ReadsEveryLayout) {
    // The 3 x 2 matrix {{0, 1}, {2, 3}, {4, 5}} three ways.
    const std::vector<float> want = {0, 1, 2, 3, 4, 5};
    const std::vector<float> col_major = {0, 2, 4, 1, 3, 5};
    const std::vector<float> padded = {0, 1, -7, 2, 3, -7, 4, 5};
    EXPECT_EQ(copy_points(StridedPoints{want.data(), 3, 2, 2, 1}, "x").values, want);
    EXPECT_EQ(copy_points(StridedPoints{col_major.data(), 3, 2, 1, 3}, "x").values, want);
    const PointMatrix m = copy_points(StridedPoints{padded.data(), 3, 2, 3, 1}, "x");
    EXPECT_EQ(m.values, want);
    EXPECT_EQ(m.rows, 3);
    EXPECT_EQ(m.cols, 2);
    // A column slice of a wider row-major array: column 1 of twelve() as 4 x 3.
    EXPECT_EQ(copy_points(StridedPoints{twelve().data() + 1, 4, 1, 3, 1}, "x").values,
              (std::vector<float>{1, 4, 7, 10}));
}

TEST(CopyPoints, NonFiniteValuesNamedByRowAndColumnInAnyLayout) {
    std::vector<float> col_major = {0, 2, 4, 1, 3, 5};       // 3 x 2, column-major
    col_major[4] = std::numeric_limits<float>::quiet_NaN();  // row 1, column 1
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "points has nan at row 1, column 1",
                        copy_points(StridedPoints{col_major.data(), 3, 2, 1, 3}, "points"));
    col_major[4] = 3;
    col_major[2] = -std::numeric_limits<float>::infinity();  // row 2, column 0
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "row 2, column 0",
                        copy_points(StridedPoints{col_major.data(), 3, 2, 1, 3}, "points"));
    // Padding is never read, NaN or not.
    const std::vector<float> padded = {0, 1, NAN, 2, 3, NAN, 4, 5};
    EXPECT_NO_THROW(copy_points(StridedPoints{padded.data(), 3, 2, 3, 1}, "x"));
}

}  // namespace
}  // namespace pidail
