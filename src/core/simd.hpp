// The SIMD vocabulary of the hot kernels (clustering, network activations): GCC/Clang vector
// extensions, which lower to AVX2 and FMA in the x86-64-v3 clone of a
// kernel (target_clones) and to pairs of SSE2 operations in the baseline
// one; the clone is chosen once, at load time, by CPU.
//
// Vectors pass between a kernel and these helpers only by pointer or
// reference, and the helpers are forced inline (at -O0 too): a by-value
// vector between an AVX2 clone and a baseline helper would change the
// calling convention (clang refuses it; GCC warns with -Wpsabi, which is
// therefore silenced for the kernel files that include this header).
#pragma once

#include <cstdint>
#include <cstring>

#pragma GCC diagnostic ignored "-Wpsabi"

namespace pidail::simd {

using f8 = float __attribute__((vector_size(32)));
using i8 = int32_t __attribute__((vector_size(32)));
constexpr int kLanes = 8;

// Unaligned loads and stores of one vector.
template <class V, class T>
inline __attribute__((always_inline)) void load(V* v, const T* p) {
    std::memcpy(v, p, sizeof *v);
}

template <class V, class T>
inline __attribute__((always_inline)) void store(T* p, const V& v) {
    std::memcpy(p, &v, sizeof v);
}

}  // namespace pidail::simd
