// Flushes denormal (subnormal) floats to zero on the calling thread for a
// scope, and restores the thread's previous setting after it. Value
// learning drives some activations, gradients and Adam moments into the
// subnormal range, where every multiply-add takes microcode assists: a
// DQfD run on CartPole measured 15 times slower (130 s against 8.6 s).
// Values that small carry nothing a network can use. x86 only (the
// MXCSR's flush-to-zero and denormals-are-zero bits); elsewhere a no-op.
#pragma once

#if defined(__SSE__) || defined(_M_X64)
#include <xmmintrin.h>
#endif

namespace pidail {

class FlushDenormals {
public:
#if defined(__SSE__) || defined(_M_X64)
    FlushDenormals() : saved_(_mm_getcsr()) {
        _mm_setcsr(saved_ | kFlushToZero | kDenormalsAreZero);
    }
    ~FlushDenormals() {
        _mm_setcsr(saved_);
    }
#else
    FlushDenormals() = default;
#endif
    FlushDenormals(const FlushDenormals&) = delete;
    FlushDenormals& operator=(const FlushDenormals&) = delete;

private:
#if defined(__SSE__) || defined(_M_X64)
    static constexpr unsigned kFlushToZero = 0x8000;
    static constexpr unsigned kDenormalsAreZero = 0x0040;
    unsigned saved_;
#endif
};

}  // namespace pidail
