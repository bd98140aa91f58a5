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

// A struct the caller sized (an output, a callbacks table): its struct_size
// must be this library's sizeof. `what` names the argument in the message.
template <class S>
inline void check_struct_size(const S* s, const char* what, const char* type) {
    if (s->struct_size != sizeof(S)) {
        fail(ErrorKind::bad_def, what, "->struct_size is ", s->struct_size, "; set it to sizeof(", type, ") (",
             sizeof(S), ")");
    }
}

template <class Out>
inline void check_out_size(const Out* out, const char* type) {
    check_struct_size(out, "out", type);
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
