#include "core/huge_pages.hpp"

#include <sys/mman.h>

#include <cstdint>

namespace pidail {

void prefer_huge_pages(void* data, size_t bytes) noexcept {
    constexpr size_t kMinBytes = size_t{4} << 20;
    constexpr size_t kPage = 4096;
    if (data == nullptr || bytes < kMinBytes) return;
    // madvise needs a page-aligned start: skip to the first page boundary.
    auto* first = static_cast<char*>(data);
    const size_t misalignment = reinterpret_cast<uintptr_t>(first) % kPage;
    const size_t skip = misalignment == 0 ? 0 : kPage - misalignment;
    if (skip >= bytes) return;
#ifdef MADV_HUGEPAGE
    // Advice only: failure (no THP support, odd mapping) changes nothing.
    madvise(first + skip, bytes - skip, MADV_HUGEPAGE);
#endif
}

}  // namespace pidail
