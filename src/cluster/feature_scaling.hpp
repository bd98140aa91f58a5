// Affine per-feature scaling, x' = (x - offset) / scale, fitted on the
// points clustered and applied again to points predicted later.
// k-means always subtracts the mean (as scikit-learn does: it keeps the
// ||x||^2 - 2 x.c + ||c||^2 expansion accurate in float32 and changes no
// distance); `standardize` also divides by the standard deviation, so that
// features of very different spreads weigh alike. A constant feature keeps
// scale 1: it is only centred (it would otherwise divide by zero).
#pragma once

#include <cstdint>
#include <vector>

#include "cluster/points.hpp"

namespace pidail {

struct FeatureScaling {
    std::vector<double> offset;  // per feature; empty: identity
    std::vector<double> scale;

    bool identity() const { return offset.empty(); }

    // Fits on `points` (means and population standard deviations, in double).
    static FeatureScaling fit(const PointMatrix& points, bool center, bool standardize);

    void apply(PointMatrix& points) const;
    void apply_row(const float* in, float* out, int32_t cols) const;
    // The inverse, for reporting centres in the caller's feature space.
    void invert_row(const float* in, float* out, int32_t cols) const;
};

// Mean over features of each feature's population variance (numpy's
// np.var(x, axis=0).mean()): the unit of scikit-learn's k-means tolerance.
double mean_feature_variance(const PointMatrix& points);

}  // namespace pidail
