// Agglomerative clustering: the whole dendrogram of a dense point matrix
// (already scaled by the caller), by the algorithm that suits the linkage:
//   complete, average: nearest-neighbour chain over a condensed float32
//                      distance matrix (O(n^2) time and memory);
//   Ward:              nearest-neighbour chain on cluster centroids
//                      (O(n^2) time, memory linear in n);
//   single:            Prim's minimum spanning tree on the points
//                      (O(n^2) time, memory linear in n).
// Distances are scipy's: Euclidean, cityblock, cosine; Ward's is
// sqrt(2 n_a n_b / (n_a + n_b)) * ||centroid_a - centroid_b||, which is the
// Euclidean distance for two points.
#pragma once

#include <cstdint>
#include <vector>

#include "cluster/dendrogram.hpp"
#include "cluster/metric.hpp"
#include "cluster/points.hpp"
#include "core/progress.hpp"

namespace pidail {

struct AgglomerativeOptions {
    Metric metric = Metric::l2;
    Linkage linkage = Linkage::ward;
    int32_t threads = 0;
    uint64_t memory_limit = 0;  // for the distance matrix; 0: default_memory_limit()
    Progress progress;
};

// Bytes of the float32 distance matrix of n points as stored (the upper
// triangle in whole 4 x 4 tiles: about 2 n^2).
uint64_t distance_matrix_bytes(int64_t n);

// Throws Error(invalid_argument) for Ward with another metric or an all-zero
// point under the cosine metric, Error(out_of_memory) when complete or
// average linkage would need a matrix above the limit, Error(cancelled) on
// request. `name` names the options in messages.
std::vector<Merge> build_dendrogram(const PointMatrix& x, const AgglomerativeOptions& options,
                                    const char* name = "def");

}  // namespace pidail
