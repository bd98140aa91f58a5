// Asking the kernel to back a large, not yet touched buffer with transparent
// huge pages. First-touch page faults dominate the cost of filling a fresh
// multi-megabyte column (measured here: ~120 ms for 32 MiB with 4 KiB pages,
// under 10 ms with 2 MiB pages), so loaders and growing datasets reserve
// capacity, call this, and only then write.
#pragma once

#include <cstddef>
#include <vector>

namespace pidail {

// Advises MADV_HUGEPAGE for the whole 4 KiB pages inside [data, data+bytes).
// Buffers under 4 MiB are left alone; a kernel without transparent huge pages
// ignores the advice. Never fails.
void prefer_huge_pages(void* data, size_t bytes) noexcept;

// Reserves capacity for `n` elements, advises huge pages for it, then resizes
// (value-initialising) to `n`. Same effect as v.resize(n), faster for big n.
template <class T>
void resize_with_huge_pages(std::vector<T>& v, size_t n) {
    if (n > v.capacity()) {
        std::vector<T> fresh;
        fresh.reserve(n);
        prefer_huge_pages(fresh.data(), n * sizeof(T));
        fresh.assign(v.begin(), v.end());
        v.swap(fresh);
    }
    v.resize(n);
}

}  // namespace pidail
