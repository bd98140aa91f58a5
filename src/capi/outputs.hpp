// Checks and writers for what the shims hand back to C callers: buffer
// capacities, caller-sized output structs, and space descriptions; and the
// reader of caller-sized callback tables.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "capi/barrier.hpp"
#include "capi/struct_sizes.hpp"
#include "env/space.hpp"
#include "pidail/env.h"

namespace pidail::capi {

inline void check_capacity(size_t capacity, uint64_t needed, const char* what) {
    if (capacity < needed) fail(ErrorKind::shape, "capacity is ", capacity, " but ", what, " take ", needed);
}

// A struct the caller sized and pidail reads (a callbacks table): a copy
// of the caller's bytes, the fields a shorter, older layout lacks zero.
template <class S>
inline S read_caller_struct(const S* s, const char* what, const char* type) {
    const std::string field = std::string(what) + "->struct_size";
    check_struct_size<S>(s->struct_size, field.c_str(), type);
    S out{};
    std::memcpy(static_cast<void*>(&out), s, s->struct_size);
    return out;
}

// An output struct the caller sized: its struct_size must be one this
// library accepts (see struct_sizes.hpp). Call before any work.
template <class Out>
inline void check_out_size(const Out* out, const char* type) {
    check_struct_size<Out>(out->struct_size, "out->struct_size", type);
}

// Writes `value` into the caller's output struct, only as many bytes as
// the caller's layout has, keeping its struct_size.
template <class Out>
inline void write_out(Out* out, Out value) {
    value.struct_size = out->struct_size;
    std::memcpy(static_cast<void*>(out), &value, out->struct_size);
}

inline void describe(const Space& s, pidail_space* out) {
    require_non_null(out, "out");
    check_out_size(out, "pidail_space");
    pidail_space v{};
    v.kind = s.kind == SpaceKind::discrete ? PIDAIL_SPACE_DISCRETE : PIDAIL_SPACE_BOX;
    v.n = s.kind == SpaceKind::discrete ? s.n : 0;
    v.dim = s.size();
    v.low = s.kind == SpaceKind::box ? s.low.data() : nullptr;
    v.high = s.kind == SpaceKind::box ? s.high.data() : nullptr;
    write_out(out, v);
}

}  // namespace pidail::capi
