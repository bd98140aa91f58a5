// A binary tree over non-negative priorities with the sum and the minimum
// of every subtree: prioritised replay samples index i with probability
// p_i / sum (find a prefix sum in O(log n)) and needs the smallest p for
// the largest importance weight. Sums are doubles, and a leaf update
// recomputes its path from the children, so no rounding error builds up.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pidail {

class SumTree {
public:
    explicit SumTree(int64_t capacity);

    int64_t capacity() const { return capacity_; }
    void set(int64_t index, double priority);
    double get(int64_t index) const { return sums_[static_cast<size_t>(leaves_ + index)]; }
    double total() const { return sums_[1]; }
    // The smallest priority among the leaves set so far (+inf when none).
    double min() const { return mins_[1]; }
    // The leaf where the running sum of priorities first exceeds `prefix`
    // (0 <= prefix < total(); a prefix at or past the total gives the last
    // leaf with a positive priority).
    int64_t find(double prefix) const;

private:
    int64_t capacity_ = 0;
    int64_t leaves_ = 1;  // a power of two >= capacity
    std::vector<double> sums_;
    std::vector<double> mins_;
};

}  // namespace pidail
