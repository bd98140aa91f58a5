// C = op(A) * op(B) + beta * C on column-major float or double matrices,
// through BLAS, shaped for the small products of a network's layers.
//
// Two things make these products faster than one plain BLAS call:
// - Eigen's BLAS-backed product clears the destination and then adds into
//   it; here beta = 0 asks for no clearing pass (the layers add their
//   biases in their own fused pass).
// - OpenBLAS (Skylake-X builds, the CPUs that matter here) has small-matrix
//   kernels that skip packing, used for products of at most 10^6
//   multiply-adds and not for op(A) = A^T. A product up to a few times that
//   size is cut into blocks under it (columns of C, or the shared dimension
//   k when C is small, accumulating), and a small transposed A is
//   transposed once into a scratch buffer. On the benchmark's 64 x 64
//   layer at batch 256 this takes each product from 19-20 us to 13-15 us;
//   elsewhere it costs one or two extra calls.
#pragma once

#include <cstdint>

namespace pidail {

struct GemmShape {
    int64_t m;  // rows of op(A) and C
    int64_t n;  // columns of op(B) and C
    int64_t k;  // columns of op(A), rows of op(B)
};

// lda/ldb/ldc are the leading dimensions of A, B and C as stored. beta is 0
// or 1 (the only values the layers use).
void gemm(bool transpose_a, bool transpose_b, GemmShape shape, const float* a, int64_t lda, const float* b, int64_t ldb,
          float beta, float* c, int64_t ldc);
void gemm(bool transpose_a, bool transpose_b, GemmShape shape, const double* a, int64_t lda, const double* b,
          int64_t ldb, double beta, double* c, int64_t ldc);

}  // namespace pidail
