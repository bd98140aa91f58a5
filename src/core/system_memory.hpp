// How much memory the machine has, for default memory limits.
#pragma once

#include <cstdint>

namespace pidail {

// Physical memory in bytes; a conservative 4 GiB when the system cannot tell.
uint64_t physical_memory_bytes();

// The default limit for a single large allocation plan (loaded datasets,
// distance matrices): half the physical memory, so that a mistaken request
// fails with a message instead of the process being killed.
inline uint64_t default_memory_limit() {
    return physical_memory_bytes() / 2;
}

}  // namespace pidail
