// Overflow-checked size arithmetic for values that come from files or callers:
// a header that claims 2^62 rows must fail cleanly, not wrap around and
// allocate a small buffer that is then overrun.
#pragma once

#include <cstdint>
#include <limits>

namespace pidail {

// a * b, or false when the product does not fit in uint64_t.
inline bool checked_mul(uint64_t a, uint64_t b, uint64_t* out) {
    if (a != 0 && b > std::numeric_limits<uint64_t>::max() / a) return false;
    *out = a * b;
    return true;
}

// a + b, or false when the sum does not fit in uint64_t.
inline bool checked_add(uint64_t a, uint64_t b, uint64_t* out) {
    if (b > std::numeric_limits<uint64_t>::max() - a) return false;
    *out = a + b;
    return true;
}

}  // namespace pidail
