#include "learn/sum_tree.hpp"

#include <algorithm>
#include <limits>

#include "core/error.hpp"

namespace pidail {

SumTree::SumTree(int64_t capacity) : capacity_(capacity) {
    if (capacity < 1) fail(ErrorKind::invalid_argument, "a sum tree needs a capacity >= 1, not ", capacity);
    while (leaves_ < capacity) leaves_ *= 2;
    sums_.assign(static_cast<size_t>(2 * leaves_), 0.0);
    mins_.assign(static_cast<size_t>(2 * leaves_), std::numeric_limits<double>::infinity());
}

void SumTree::set(int64_t index, double priority) {
    if (index < 0 || index >= capacity_ || !(priority >= 0.0) || priority == std::numeric_limits<double>::infinity()) {
        // A bad index is pidail's bug; a NaN or infinite priority comes from
        // TD errors that diverged.
        const bool bad_index = index < 0 || index >= capacity_;
        fail(bad_index ? ErrorKind::internal : ErrorKind::numeric, "prioritised replay: leaf ", index, " of ",
             capacity_, " set to priority ", priority, bad_index ? "" : " (the TD errors diverged)");
    }
    auto node = static_cast<size_t>(leaves_ + index);
    sums_[node] = priority;
    mins_[node] = priority;
    for (node /= 2; node >= 1; node /= 2) {
        sums_[node] = sums_[2 * node] + sums_[2 * node + 1];
        mins_[node] = std::min(mins_[2 * node], mins_[2 * node + 1]);
    }
}

int64_t SumTree::find(double prefix) const {
    size_t node = 1;
    while (node < static_cast<size_t>(leaves_)) {
        const size_t left = 2 * node;
        // Go right only into a subtree with priority left in it, so a
        // prefix rounded up to the total still lands on a positive leaf.
        if (prefix < sums_[left] || sums_[left + 1] <= 0.0) {
            node = left;
        } else {
            prefix -= sums_[left];
            node = left + 1;
        }
    }
    return static_cast<int64_t>(node) - leaves_;
}

}  // namespace pidail
