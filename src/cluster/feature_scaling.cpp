#include "cluster/feature_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pidail {
namespace {

struct FeatureMoments {
    std::vector<double> mean;
    std::vector<double> variance;
};

// Two passes (mean, then squared deviations) in double: stable for data far
// from the origin, where the one-pass formula cancels.
FeatureMoments moments(const PointMatrix& points) {
    const auto d = static_cast<size_t>(points.cols);
    FeatureMoments m{std::vector<double>(d, 0.0), std::vector<double>(d, 0.0)};
    for (int64_t i = 0; i < points.rows; ++i) {
        const float* row = points.row(i);
        for (size_t j = 0; j < d; ++j) m.mean[j] += static_cast<double>(row[j]);
    }
    for (double& v : m.mean) v /= static_cast<double>(points.rows);
    for (int64_t i = 0; i < points.rows; ++i) {
        const float* row = points.row(i);
        for (size_t j = 0; j < d; ++j) {
            const double dev = static_cast<double>(row[j]) - m.mean[j];
            m.variance[j] += dev * dev;
        }
    }
    for (double& v : m.variance) v /= static_cast<double>(points.rows);
    return m;
}

}  // namespace

FeatureScaling FeatureScaling::fit(const PointMatrix& points, bool center, bool standardize) {
    FeatureScaling s;
    if (!center && !standardize) return s;
    const FeatureMoments m = moments(points);
    s.offset = m.mean;
    s.scale.assign(m.mean.size(), 1.0);
    if (standardize) {
        const double n = static_cast<double>(points.rows);
        const double eps = std::numeric_limits<double>::epsilon();
        for (size_t j = 0; j < m.variance.size(); ++j) {
            // A variance within the rounding error of the two passes is a
            // constant feature (the bound scikit-learn's StandardScaler uses).
            const double var = m.variance[j];
            const double rounding = n * eps * var + (n * m.mean[j] * eps) * (n * m.mean[j] * eps);
            if (var > rounding) s.scale[j] = std::sqrt(var);
        }
    }
    return s;
}

void FeatureScaling::apply_row(const float* in, float* out, int32_t cols) const {
    if (identity()) {
        std::copy(in, in + cols, out);
        return;
    }
    for (size_t j = 0; j < offset.size(); ++j)
        out[j] = static_cast<float>((static_cast<double>(in[j]) - offset[j]) / scale[j]);
}

void FeatureScaling::invert_row(const float* in, float* out, int32_t cols) const {
    if (identity()) {
        std::copy(in, in + cols, out);
        return;
    }
    for (size_t j = 0; j < offset.size(); ++j)
        out[j] = static_cast<float>(static_cast<double>(in[j]) * scale[j] + offset[j]);
}

void FeatureScaling::apply(PointMatrix& points) const {
    if (identity()) return;
    for (int64_t i = 0; i < points.rows; ++i) apply_row(points.row(i), points.row(i), points.cols);
}

double mean_feature_variance(const PointMatrix& points) {
    const FeatureMoments m = moments(points);
    double sum = 0.0;
    for (double v : m.variance) sum += v;
    return sum / static_cast<double>(m.variance.size());
}

}  // namespace pidail
