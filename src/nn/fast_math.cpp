#include "nn/fast_math.hpp"

#include <cmath>

#include "core/simd.hpp"

namespace pidail {

namespace {

// Sixteen lanes: one AVX-512 register, two AVX2 ones, four SSE2 ones.
using f8 = float __attribute__((vector_size(64)));
using i8 = int32_t __attribute__((vector_size(64)));
constexpr int kLanes = 16;

inline __attribute__((always_inline)) void select(f8* out, const i8& mask, const f8& yes, const f8& no) {
    i8 a;
    i8 b;
    std::memcpy(&a, &yes, sizeof a);
    std::memcpy(&b, &no, sizeof b);
    const i8 r = (a & mask) | (b & ~mask);
    std::memcpy(out, &r, sizeof r);
}

// y = n ln 2 + r with |r| <= ln 2 / 2 (n the nearest integer to y / ln 2,
// ln 2 split in two for an exact n ln 2), and exp(r) - 1 = r + r^2 q(r)
// with a degree-4 polynomial q fitted here to (expm1(r) - r) / r^2
// (weighted least squares on Chebyshev nodes; within 1.5 float ulps in
// float arithmetic). Shared by exp and tanh; y must lie in [-88, 0].
struct Reduced {
    i8 n;
    f8 exp_r_minus_1;
};

inline __attribute__((always_inline)) void reduce(Reduced* out, const f8& y) {
    const f8 t = y * 1.44269504088896341f - 0.5f;
    out->n = __builtin_convertvector(t, i8);  // truncation of y / ln 2 - 1/2 towards 0 rounds y / ln 2
    const f8 nf = __builtin_convertvector(out->n, f8);
    const f8 r = y - nf * 0.693359375f - nf * -2.12194440e-4f;
    f8 q = 1.385816023685038e-3f * r + 8.36667325347662e-3f;
    q = q * r + 4.1667595505714417e-2f;
    q = q * r + 1.6666541993618011e-1f;
    q = q * r + 4.999999701976776e-1f;
    out->exp_r_minus_1 = q * r * r + r;
}

// 2^n from the exponent bits; n >= -127 (n = -127 gives 0).
inline __attribute__((always_inline)) void power_of_two(f8* out, const i8& n) {
    const i8 bits = (n + 127) << 23;
    std::memcpy(out, &bits, sizeof *out);
}

// exp(y) for y <= 0 (below -88 the result is 0, as exp underflows anyway).
inline __attribute__((always_inline)) void exp16(f8* v) {
    f8 y = *v;
    select(&y, y < -88.0f, f8{} - 88.0f, y);
    Reduced red{};
    reduce(&red, y);
    f8 scale;
    power_of_two(&scale, red.n);
    *v = (red.exp_r_minus_1 + 1.0f) * scale;
}

// 1 / d for d in [1, 2] without a division (a vector division costs as
// much as the rest of tanh): a quadratic guess fitted here (within 1.2%),
// then two Newton steps x += x (1 - d x), each squaring the relative error
// (1.2e-2 -> 1.4e-4 -> 2e-8, below float rounding).
inline __attribute__((always_inline)) void reciprocal_1_to_2(f8* out, const f8& d) {
    f8 x = (0.31367889046669006f * d - 1.4250210523605347f) * d + 2.0995099544525146f;
    x = x + x * (1.0f - d * x);
    x = x + x * (1.0f - d * x);
    *out = x;
}

// tanh|x| = u / (2 - u) with u = -expm1(-2|x|): one formula for every x,
// accurate near 0 because expm1(y) = 2^n (exp(r) - 1) + (2^n - 1) has no
// cancellation (for n = 0 it is exp(r) - 1 itself). |x| is clamped at 9.5,
// where tanh already rounds to 1; the clamp lets NaN through, and NaN
// stays NaN along the way.
inline __attribute__((always_inline)) void tanh16(f8* v) {
    const f8 x = *v;
    i8 xb;
    std::memcpy(&xb, &x, sizeof xb);
    const i8 sign = xb & static_cast<int32_t>(0x80000000u);
    const i8 abs_bits = xb & 0x7fffffff;
    f8 ax;
    std::memcpy(&ax, &abs_bits, sizeof ax);
    select(&ax, ax > 9.5f, f8{} + 9.5f, ax);
    Reduced red{};
    reduce(&red, -2.0f * ax);
    f8 scale;
    power_of_two(&scale, red.n);
    const f8 u = (1.0f - scale) - scale * red.exp_r_minus_1;
    f8 inv;
    reciprocal_1_to_2(&inv, 2.0f - u);
    const f8 t = u * inv;
    i8 tb;
    std::memcpy(&tb, &t, sizeof tb);
    tb |= sign;
    std::memcpy(v, &tb, sizeof *v);
}

// Applies `op` to every value; the tail goes through one padded vector, so
// every value takes the same path.
template <void (*op)(f8*)>
inline __attribute__((always_inline)) void map16(float* values, int64_t count) {
    int64_t i = 0;
    for (; i + kLanes <= count; i += kLanes) {
        f8 v;
        simd::load(&v, values + i);
        op(&v);
        simd::store(values + i, v);
    }
    if (i < count) {
        float tail[kLanes] = {};
        for (int64_t k = i; k < count; ++k) tail[k - i] = values[k];
        f8 v;
        simd::load(&v, tail);
        op(&v);
        simd::store(tail, v);
        for (int64_t k = i; k < count; ++k) values[k] = tail[k - i];
    }
}

inline __attribute__((always_inline)) void identity16(f8* /*v*/) {}

inline __attribute__((always_inline)) void relu16(f8* v) {
    select(v, *v > 0.0f, *v, f8{});
}

// Each column of y (rows x cols, column-major) plus the biases, then `op`,
// in place; a ragged end of a column goes through one padded vector.
// Columns of whole vectors take one fused pass; others (a small output
// layer's 4 rows, say) add the biases first and then map the whole matrix
// as one array, since a padded vector per column would cost more.
template <void (*op)(f8*)>
inline __attribute__((always_inline)) void bias_then16(float* y, const float* bias, int64_t rows, int64_t cols) {
    if (rows % kLanes != 0) {
        for (int64_t j = 0; j < cols; ++j) {
            for (int64_t i = 0; i < rows; ++i) y[j * rows + i] += bias[i];
        }
        if (op != identity16) map16<op>(y, rows * cols);
        return;
    }
    for (int64_t j = 0; j < cols; ++j) {
        float* col = y + j * rows;
        for (int64_t i = 0; i < rows; i += kLanes) {
            f8 v;
            f8 b;
            simd::load(&v, col + i);
            simd::load(&b, bias + i);
            v += b;
            op(&v);
            simd::store(col + i, v);
        }
    }
}

}  // namespace

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void add_bias(float* y, const float* bias,
                                                                                            int64_t rows,
                                                                                            int64_t cols) {
    bias_then16<identity16>(y, bias, rows, cols);
}

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void add_bias_tanh(float* y,
                                                                                                 const float* bias,
                                                                                                 int64_t rows,
                                                                                                 int64_t cols) {
    bias_then16<tanh16>(y, bias, rows, cols);
}

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void add_bias_relu(float* y,
                                                                                                 const float* bias,
                                                                                                 int64_t rows,
                                                                                                 int64_t cols) {
    bias_then16<relu16>(y, bias, rows, cols);
}

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void row_sums(const float* m,
                                                                                            int64_t rows, int64_t cols,
                                                                                            float* out) {
    // Each row's sum runs over the columns in order (the same bits in
    // every clone); four vectors of rows at a time hide the adds' latency.
    constexpr int64_t kLanes64 = kLanes;
    int64_t i = 0;
    for (; i + 4 * kLanes64 <= rows; i += 4 * kLanes64) {
        f8 acc[4] = {};
        for (int64_t j = 0; j < cols; ++j) {
            for (int64_t q = 0; q < 4; ++q) {
                f8 v;
                simd::load(&v, m + j * rows + i + q * kLanes64);
                acc[q] += v;
            }
        }
        for (int64_t q = 0; q < 4; ++q) simd::store(out + i + q * kLanes64, acc[q]);
    }
    for (; i + kLanes <= rows; i += kLanes) {
        f8 acc = {};
        for (int64_t j = 0; j < cols; ++j) {
            f8 v;
            simd::load(&v, m + j * rows + i);
            acc += v;
        }
        simd::store(out + i, acc);
    }
    for (; i < rows; ++i) {
        float acc = 0.0f;
        for (int64_t j = 0; j < cols; ++j) acc += m[j * rows + i];
        out[i] = acc;
    }
}

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void fast_tanh(float* values,
                                                                                             int64_t count) {
    map16<tanh16>(values, count);
}

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void fast_exp_nonpositive(float* values,
                                                                                                        int64_t count) {
    map16<exp16>(values, count);
}

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void tanh_backward(
    const float* __restrict y, float* __restrict grad, int64_t count) {
    for (int64_t i = 0; i < count; ++i) grad[i] *= 1.0f - y[i] * y[i];
}

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void relu_backward(
    const float* __restrict y, float* __restrict grad, int64_t count) {
    for (int64_t i = 0; i < count; ++i) grad[i] = y[i] > 0.0f ? grad[i] : 0.0f;
}

}  // namespace pidail
