#include "cluster/nearest_centre.hpp"

#include <cmath>
#include <limits>

#include "cluster/center_panel.hpp"

namespace pidail {

double l1_distance(const float* a, const float* b, int32_t d) {
    double s = 0.0;
    for (int32_t j = 0; j < d; ++j) s += std::fabs(static_cast<double>(a[j]) - static_cast<double>(b[j]));
    return s;
}

double cosine_similarity(const float* a, const float* b, int32_t d) {
    double dot = 0.0, na = 0.0, nb = 0.0;
    for (int32_t j = 0; j < d; ++j) {
        dot += static_cast<double>(a[j]) * static_cast<double>(b[j]);
        na += static_cast<double>(a[j]) * static_cast<double>(a[j]);
        nb += static_cast<double>(b[j]) * static_cast<double>(b[j]);
    }
    if (na == 0.0 || nb == 0.0) return -std::numeric_limits<double>::infinity();
    return dot / (std::sqrt(na) * std::sqrt(nb));
}

NearestCentre::NearestCentre(FeatureScaling scaling, std::vector<float> centres, int32_t cols, Metric metric)
    : scaling_(std::move(scaling)),
      centres_(std::move(centres)),
      cols_(cols),
      count_(cols > 0 ? static_cast<int32_t>(centres_.size() / static_cast<size_t>(cols)) : 0),
      metric_(metric) {}

int32_t NearestCentre::label_of(const float* x) const {
    if (scaling_.identity()) return label_of_scaled(x);
    if (cols_ <= kStackFeatures) {
        float scaled[kStackFeatures];
        scaling_.apply_row(x, scaled, cols_);
        return label_of_scaled(scaled);
    }
    thread_local std::vector<float> wide;
    wide.resize(static_cast<size_t>(cols_));
    scaling_.apply_row(x, wide.data(), cols_);
    return label_of_scaled(wide.data());
}

int32_t NearestCentre::label_of_scaled(const float* x) const {
    int32_t best = 0;
    double best_value = std::numeric_limits<double>::infinity();
    for (int32_t c = 0; c < count_; ++c) {
        const float* m = centres_.data() + static_cast<int64_t>(c) * cols_;
        double v = 0.0;
        if (metric_ == Metric::l2) {
            v = squared_distance(x, m, cols_);
        } else if (metric_ == Metric::l1) {
            v = l1_distance(x, m, cols_);
        } else {
            v = -cosine_similarity(x, m, cols_);  // the largest similarity is the smallest distance
        }
        if (v < best_value) {
            best_value = v;
            best = c;
        }
    }
    return best;
}

}  // namespace pidail
