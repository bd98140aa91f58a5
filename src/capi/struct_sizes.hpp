// Which sizes of a caller-sized struct (a def, an output, a callbacks table)
// the library accepts. Structs only ever grow by appending fields, so a
// caller compiled against any released header passes a struct_size from
// the first released layout's size up to this library's sizeof.
#pragma once

#include <cstddef>
#include <cstdint>

#include "capi/barrier.hpp"
#include "pidail/version.h"

namespace pidail::capi {

// The size of S in the first release that had it. 0.2 is the first
// release, so for now every struct's first layout is its current one;
// when a field is appended to S, specialise this with the older size.
template <class S>
constexpr size_t kFirstReleasedSize = sizeof(S);

// Error(bad_def) naming `what` (e.g. "def->struct_size") and `type` unless
// `size` is one this library accepts for S.
template <class S>
void check_struct_size(uint64_t size, const char* what, const char* type) {
    constexpr size_t first = kFirstReleasedSize<S>;
    if (size >= first && size <= sizeof(S)) return;
    if (size == 0) fail(ErrorKind::bad_def, what, " is 0: set it to sizeof(", type, ") or use its _init()");
    if (size > sizeof(S)) {
        fail(ErrorKind::bad_def, what, " is ", size, " but pidail ", PIDAIL_VERSION_STRING, " knows ", type,
             " structs of at most ", sizeof(S), " bytes: the header is newer than the library");
    }
    if (first == sizeof(S)) {
        fail(ErrorKind::bad_def, what, " is ", size, "; set it to sizeof(", type, ") (", sizeof(S), ")");
    }
    fail(ErrorKind::bad_def, what, " is ", size, "; a ", type, " has ", first, " to ", sizeof(S), " bytes");
}

}  // namespace pidail::capi
