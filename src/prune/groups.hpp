// Transitions by group. Every pruner needs each group's size; the pruners
// that look at a group's rows (vector dispersion, continuous thinning) also
// need its members, one contiguous list per group in dataset order (a
// counting sort, so everything downstream is deterministic). Discrete
// pruners work from per-group action counts in sequential passes instead,
// which is much faster than gathering members scattered over the dataset.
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
    GroupIndex(const int32_t* labels, size_t n, const char* name, bool with_members = true);

    // max label + 1: groups with no member are reported, empty.
    int32_t count() const { return static_cast<int32_t>(offsets_.size()) - 1; }
    int64_t size(int32_t g) const { return offsets_[static_cast<size_t>(g) + 1] - offsets_[static_cast<size_t>(g)]; }
    // Only when built with_members.
    const int64_t* members(int32_t g) const { return members_.data() + offsets_[static_cast<size_t>(g)]; }

private:
    std::vector<int64_t> offsets_;  // count() + 1
    std::vector<int64_t> members_;  // n, or none
};

}  // namespace pidail
