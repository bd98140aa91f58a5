// Labels one point at a time by its nearest centre, in the space the
// points were clustered in: the feature scaling fitted at clustering time,
// then the clustering's metric (L2 for k-means; the agglomerative metric,
// against cluster means, otherwise). This is pidail_clustering_predict's
// rule without the batch machinery: a policy that acts by cluster
// (tabular learners) calls it once per step, so it allocates nothing for up
// to kStackFeatures features, and it is all a policy file needs to store.
#pragma once

#include <cstdint>
#include <vector>

#include "cluster/feature_scaling.hpp"
#include "cluster/metric.hpp"

namespace pidail {

class NearestCentre {
public:
    static constexpr int32_t kStackFeatures = 256;

    NearestCentre() = default;
    // centres: count x cols, row-major, already in the scaled space.
    NearestCentre(FeatureScaling scaling, std::vector<float> centres, int32_t cols, Metric metric);

    int32_t count() const { return count_; }
    int32_t cols() const { return cols_; }
    Metric metric() const { return metric_; }
    const FeatureScaling& scaling() const { return scaling_; }
    const std::vector<float>& centres() const { return centres_; }

    // The label of x (cols values in the caller's feature space). Ties go
    // to the lowest label; with cosine, a point or centre of norm 0 is
    // dissimilar to everything (label 0 if all are).
    int32_t label_of(const float* x) const;
    // The same for a point already scaled.
    int32_t label_of_scaled(const float* x) const;

private:
    FeatureScaling scaling_;
    std::vector<float> centres_;
    int32_t cols_ = 0;
    int32_t count_ = 0;
    Metric metric_ = Metric::l2;
};

double l1_distance(const float* a, const float* b, int32_t d);
// The cosine similarity; -infinity when either vector has norm 0.
double cosine_similarity(const float* a, const float* b, int32_t d);

}  // namespace pidail
