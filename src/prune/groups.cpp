#include "prune/groups.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace pidail {

GroupIndex::GroupIndex(const int32_t* labels, size_t n, const char* name, bool with_members) {
    int32_t largest = -1;
    for (size_t i = 0; i < n; ++i) {
        const int32_t label = labels[i];
        // A label can name at most n groups; a larger one is a mistake (or
        // would make the report absurdly large), not a group.
        if (label < 0 || static_cast<uint64_t>(label) >= n) {
            fail(ErrorKind::invalid_argument, name, "[", i, "] is ", label, "; labels are group ids in [0, ", n, ")");
        }
        largest = std::max(largest, label);
    }
    offsets_.assign(static_cast<size_t>(largest) + 2, 0);
    for (size_t i = 0; i < n; ++i) ++offsets_[static_cast<size_t>(labels[i]) + 1];
    for (size_t g = 1; g < offsets_.size(); ++g) offsets_[g] += offsets_[g - 1];
    if (!with_members) return;
    members_.resize(n);
    std::vector<int64_t> next(offsets_.begin(), offsets_.end() - 1);
    for (size_t i = 0; i < n; ++i)
        members_[static_cast<size_t>(next[static_cast<size_t>(labels[i])]++)] = static_cast<int64_t>(i);
}

}  // namespace pidail
