// Checks and writers for what the shims hand back to C callers: buffer
// capacities, caller-sized output structs, and space descriptions.
#pragma once

#include <cstddef>
#include <cstdint>

#include "capi/barrier.hpp"
#include "env/space.hpp"
#include "pidail/env.h"

namespace pidail::capi {

inline void check_capacity(size_t capacity, uint64_t needed, const char* what) {
    if (capacity < needed) fail(ErrorKind::shape, "capacity is ", capacity, " but ", what, " take ", needed);
}

template <class Out>
inline void check_out_size(const Out* out, const char* type) {
    if (out->struct_size != sizeof(Out)) {
        fail(ErrorKind::bad_def, "out->struct_size is ", out->struct_size, "; set it to sizeof(", type, ") (",
             sizeof(Out), ")");
    }
}

inline void describe(const Space& s, pidail_space* out) {
    require_non_null(out, "out");
    check_out_size(out, "pidail_space");
    pidail_space v{};
    v.struct_size = out->struct_size;
    v.kind = s.kind == SpaceKind::discrete ? PIDAIL_SPACE_DISCRETE : PIDAIL_SPACE_BOX;
    v.n = s.kind == SpaceKind::discrete ? s.n : 0;
    v.dim = s.size();
    v.low = s.kind == SpaceKind::box ? s.low.data() : nullptr;
    v.high = s.kind == SpaceKind::box ? s.high.data() : nullptr;
    *out = v;
}

}  // namespace pidail::capi
