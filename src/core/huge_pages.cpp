#include "core/huge_pages.hpp"

#include <sys/mman.h>

#include <cstdint>

namespace pidail {

void prefer_huge_pages(void* data, size_t bytes) noexcept {
    constexpr size_t kMinBytes = size_t{4} << 20;
    constexpr uintptr_t kPage = 4096;
    if (data == nullptr || bytes < kMinBytes) return;
    const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kPage - 1) & ~(kPage - 1);
    const uintptr_t end = reinterpret_cast<uintptr_t>(data) + bytes;
    if (end <= begin) return;
#ifdef MADV_HUGEPAGE
    // Advice only: failure (no THP support, odd mapping) changes nothing.
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

}  // namespace pidail
