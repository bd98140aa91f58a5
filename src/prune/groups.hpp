// Transitions by group: the cluster labels turned into one contiguous list
// of member indices per group (a counting sort, so members stay in dataset
// order and everything downstream is deterministic).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pidail {

class GroupIndex {
public:
    // labels[i] is transition i's group, in [0, n). Throws
    // Error(invalid_argument) naming `name`, the index and the value for a
    // label out of range.
    GroupIndex(const int32_t* labels, size_t n, const char* name);

    // max label + 1: groups with no member are reported, empty.
    int32_t count() const { return static_cast<int32_t>(offsets_.size()) - 1; }
    int64_t size(int32_t g) const { return offsets_[static_cast<size_t>(g) + 1] - offsets_[static_cast<size_t>(g)]; }
    const int64_t* members(int32_t g) const { return members_.data() + offsets_[static_cast<size_t>(g)]; }

private:
    std::vector<int64_t> offsets_;  // count() + 1
    std::vector<int64_t> members_;  // n
};

}  // namespace pidail
