// A dendrogram in scipy's linkage-matrix layout and the cuts made from it.
// Row i merges clusters a < b into cluster n + i (ids below n are points);
// rows are sorted by distance, which for the reducible linkages here
// (single, complete, average, Ward) is also a valid merge order.
#pragma once

#include <cstdint>
#include <vector>

namespace pidail {

struct Merge {
    int64_t a = 0;
    int64_t b = 0;
    double distance = 0.0;
    int64_t size = 0;
};

// A merge as the algorithms find it: two clusters named by any point in
// each (their "slots"), in the order found.
struct SlotMerge {
    int64_t x = 0;
    int64_t y = 0;
    double distance = 0.0;
};

// Sorts by distance (stable: ties keep the order found) and renames the
// slots to scipy's cluster ids; `n` is the number of points.
std::vector<Merge> make_dendrogram(std::vector<SlotMerge> merges, int64_t n);

// The number of clusters scikit-learn's distance_threshold gives: one more
// than the number of merges at or above the threshold.
int64_t clusters_at_threshold(const std::vector<Merge>& z, int64_t n, double threshold);

// Labels after the first n - clusters merges, numbered in order of each
// cluster's first point.
std::vector<int32_t> cut_dendrogram(const std::vector<Merge>& z, int64_t n, int64_t clusters);

}  // namespace pidail
