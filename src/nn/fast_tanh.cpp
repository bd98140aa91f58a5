#include "nn/fast_tanh.hpp"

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

// exp(y) for y in [-88, 0]: y = n ln 2 + r with |r| <= ln 2 / 2, a degree-6
// polynomial for exp(r) (Cephes' expf coefficients), and 2^n built in the
// exponent bits.
inline __attribute__((always_inline)) void exp_nonpositive(f8* out, const f8& y) {
    const f8 t = y * 1.44269504088896341f - 0.5f;
    const i8 n = __builtin_convertvector(t, i8);  // truncation: rounds y / ln 2 to nearest
    const f8 nf = __builtin_convertvector(n, f8);
    const f8 r = y - nf * 0.693359375f - nf * -2.12194440e-4f;
    f8 p = 1.9875691500e-4f * r + 1.3981999507e-3f;
    p = p * r + 8.3334519073e-3f;
    p = p * r + 4.1665795894e-2f;
    p = p * r + 1.6666665459e-1f;
    p = p * r + 5.0000001201e-1f;
    p = p * r * r + r + 1.0f;
    const i8 bits = (n + 127) << 23;
    f8 scale;
    std::memcpy(&scale, &bits, sizeof scale);
    *out = p * scale;
}

inline __attribute__((always_inline)) void tanh8(f8* v) {
    const f8 x = *v;
    i8 xb;
    std::memcpy(&xb, &x, sizeof xb);
    const i8 sign = xb & static_cast<int32_t>(0x80000000u);
    const i8 abs_bits = xb & 0x7fffffff;
    f8 ax;
    std::memcpy(&ax, &abs_bits, sizeof ax);
    // Large |x|: (1 - e) / (1 + e) with e = exp(-2|x|), clamped so e > 0.
    f8 y = -2.0f * ax;
    select(&y, y < -88.0f, f8{} - 88.0f, y);
    f8 e;
    exp_nonpositive(&e, y);
    const f8 large = (1.0f - e) / (1.0f + e);
    // Small |x|: the odd Taylor series to x^7 (error below 2e-10 relative).
    const f8 x2 = ax * ax;
    const f8 small = ax * (1.0f + x2 * (-0.333333333f + x2 * (0.133333333f + x2 * -0.0539682540f)));
    f8 t;
    select(&t, ax < 0.125f, small, large);
    i8 tb;
    std::memcpy(&tb, &t, sizeof tb);
    tb |= sign;
    f8 out;
    std::memcpy(&out, &tb, sizeof out);
    select(&out, x != x, x, out);  // NaN in, NaN out
    *v = out;
}

}  // namespace

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void fast_tanh(float* values,
                                                                                             int64_t count) {
    int64_t i = 0;
    for (; i + kLanes <= count; i += kLanes) {
        f8 v;
        simd::load(&v, values + i);
        tanh8(&v);
        simd::store(values + i, v);
    }
    if (i < count) {
        // The tail through one padded vector, so every value takes the same path.
        float tail[kLanes] = {};
        for (int64_t k = i; k < count; ++k) tail[k - i] = values[k];
        f8 v;
        simd::load(&v, tail);
        tanh8(&v);
        simd::store(tail, v);
        for (int64_t k = i; k < count; ++k) values[k] = tail[k - i];
    }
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
