#include "nn/gemm.hpp"

#include <cblas.h>

#include <algorithm>
#include <vector>

#include "core/blas_threads.hpp"

namespace pidail {

namespace {

// OpenBLAS's limit for its small-matrix kernels, in multiply-adds, and the
// narrowest block worth a call of its own.
constexpr double kSmallProduct = 1e6;
constexpr int64_t kMinBlock = 32;
constexpr int64_t kMaxBlocks = 4;

// The network's sizes are checked to at most 2^16 per layer and batches
// are far below 2^31 columns, so BLAS's int arguments hold them.
int blas_int(int64_t v) {
    return static_cast<int>(v);
}

CBLAS_TRANSPOSE op(bool transpose) {
    return transpose ? CblasTrans : CblasNoTrans;
}

// Every call holds BLAS to one thread (core/blas_threads.hpp).
void blas(bool ta, bool tb, GemmShape s, const float* a, int64_t lda, const float* b, int64_t ldb, float beta, float* c,
          int64_t ldc) {
    const SingleThreadedBlas one_thread;
    cblas_sgemm(CblasColMajor, op(ta), op(tb), blas_int(s.m), blas_int(s.n), blas_int(s.k), 1.0f, a, blas_int(lda), b,
                blas_int(ldb), beta, c, blas_int(ldc));
}

void blas(bool ta, bool tb, GemmShape s, const double* a, int64_t lda, const double* b, int64_t ldb, double beta,
          double* c, int64_t ldc) {
    const SingleThreadedBlas one_thread;
    cblas_dgemm(CblasColMajor, op(ta), op(tb), blas_int(s.m), blas_int(s.n), blas_int(s.k), 1.0, a, blas_int(lda), b,
                blas_int(ldb), beta, c, blas_int(ldc));
}

// How many blocks `length` (one of the product's dimensions) is cut into
// so that each block's product stays within the small kernels' limit: 1
// if it already does, 0 if it would take more than kMaxBlocks or blocks
// narrower than kMinBlock.
int64_t small_blocks(GemmShape s, int64_t length) {
    const double product = static_cast<double>(s.m) * static_cast<double>(s.n) * static_cast<double>(s.k);
    if (product <= kSmallProduct) return 1;
    for (int64_t blocks = 2; blocks <= kMaxBlocks; ++blocks) {
        const int64_t width = (length + blocks - 1) / blocks;
        if (width < kMinBlock) return 0;
        if (product / static_cast<double>(length) * static_cast<double>(width) <= kSmallProduct) return blocks;
    }
    return 0;
}

template <class T>
void blocked_gemm(bool ta, bool tb, GemmShape s, const T* a, int64_t lda, const T* b, int64_t ldb, T beta, T* c,
                  int64_t ldc) {
    if (ta && !tb && small_blocks(s, s.n) > 0) {
        // A^T B: OpenBLAS has no small kernel for it, so A (k x m, small
        // enough here) is transposed once and the product taken as A' B.
        thread_local std::vector<T> transposed;
        transposed.resize(static_cast<size_t>(s.m * s.k));
        for (int64_t j = 0; j < s.k; ++j) {
            for (int64_t i = 0; i < s.m; ++i) transposed[static_cast<size_t>(j * s.m + i)] = a[i * lda + j];
        }
        blocked_gemm(false, tb, s, transposed.data(), s.m, b, ldb, beta, c, ldc);
        return;
    }
    if (!ta && tb) {
        // A B^T with a long shared dimension (a weight gradient: k is the
        // batch): blocks of k, each adding into C.
        const int64_t blocks = small_blocks(s, s.k);
        if (blocks > 1) {
            const int64_t width = (s.k + blocks - 1) / blocks;
            for (int64_t start = 0; start < s.k; start += width) {
                const int64_t w = std::min(width, s.k - start);
                blas(ta, tb, {s.m, s.n, w}, a + start * lda, lda, b + start * ldb, ldb, start == 0 ? beta : T(1), c,
                     ldc);
            }
            return;
        }
    } else if (!ta) {
        // op(A) B: blocks of C's columns.
        const int64_t blocks = small_blocks(s, s.n);
        if (blocks > 1) {
            const int64_t width = (s.n + blocks - 1) / blocks;
            for (int64_t start = 0; start < s.n; start += width) {
                const int64_t w = std::min(width, s.n - start);
                const T* b_block = tb ? b + start : b + start * ldb;
                blas(ta, tb, {s.m, w, s.k}, a, lda, b_block, ldb, beta, c + start * ldc, ldc);
            }
            return;
        }
    }
    blas(ta, tb, s, a, lda, b, ldb, beta, c, ldc);
}

}  // namespace

void gemm(bool transpose_a, bool transpose_b, GemmShape shape, const float* a, int64_t lda, const float* b, int64_t ldb,
          float beta, float* c, int64_t ldc) {
    blocked_gemm(transpose_a, transpose_b, shape, a, lda, b, ldb, beta, c, ldc);
}

void gemm(bool transpose_a, bool transpose_b, GemmShape shape, const double* a, int64_t lda, const double* b,
          int64_t ldb, double beta, double* c, int64_t ldc) {
    blocked_gemm(transpose_a, transpose_b, shape, a, lda, b, ldb, beta, c, ldc);
}

}  // namespace pidail
