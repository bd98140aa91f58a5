#include "learn/running_norm.hpp"

#include <algorithm>
#include <cmath>

namespace pidail {

RunningMeanStd::RunningMeanStd(int32_t dim)
    : mean_(static_cast<size_t>(dim), 0.0), var_(static_cast<size_t>(dim), 1.0) {}

void RunningMeanStd::update(const float* x, int64_t rows) {
    update_any(x, rows);
}

void RunningMeanStd::update(const double* x, int64_t rows) {
    update_any(x, rows);
}

template <class T>
void RunningMeanStd::update_any(const T* x, int64_t rows) {
    if (rows < 1) return;
    const auto d = mean_.size();
    const auto n = static_cast<double>(rows);
    const double total = count_ + n;
    for (size_t j = 0; j < d; ++j) {
        // The batch's own mean and (population) variance, then the merge.
        double m = 0.0;
        for (int64_t i = 0; i < rows; ++i) m += static_cast<double>(x[static_cast<size_t>(i) * d + j]);
        m /= n;
        double v = 0.0;
        for (int64_t i = 0; i < rows; ++i) {
            const double e = static_cast<double>(x[static_cast<size_t>(i) * d + j]) - m;
            v += e * e;
        }
        v /= n;
        const double delta = m - mean_[j];
        const double m2 = var_[j] * count_ + v * n + delta * delta * count_ * n / total;
        mean_[j] += delta * n / total;
        var_[j] = m2 / total;
    }
    count_ = total;
}

ObservationNormalizer::ObservationNormalizer(int32_t dim, double clip) : stats_(dim), clip_(clip) {}

void ObservationNormalizer::normalize(const float* obs, float* out) const {
    const std::vector<double>& m = stats_.mean();
    const std::vector<double>& v = stats_.var();
    for (size_t j = 0; j < m.size(); ++j) {
        const double z = (static_cast<double>(obs[j]) - m[j]) / std::sqrt(v[j] + kNormEpsilon);
        out[j] = static_cast<float>(std::clamp(z, -clip_, clip_));
    }
}

std::vector<float> ObservationNormalizer::mean() const {
    return std::vector<float>(stats_.mean().begin(), stats_.mean().end());
}

std::vector<float> ObservationNormalizer::std() const {
    std::vector<float> out;
    for (const double v : stats_.var()) out.push_back(static_cast<float>(std::sqrt(v + kNormEpsilon)));
    return out;
}

RewardNormalizer::RewardNormalizer(int32_t copies, double gamma, double clip)
    : stats_(1), returns_(static_cast<size_t>(copies), 0.0), gamma_(gamma), clip_(clip) {}

void RewardNormalizer::step(double* rewards, const uint8_t* active, const uint8_t* ended) {
    batch_.clear();
    for (size_t i = 0; i < returns_.size(); ++i) {
        if (active[i] == 0) continue;
        returns_[i] = returns_[i] * gamma_ + rewards[i];
        batch_.push_back(returns_[i]);
    }
    stats_.update(batch_.data(), static_cast<int64_t>(batch_.size()));
    const double s = scale();
    for (size_t i = 0; i < returns_.size(); ++i) {
        if (active[i] == 0) continue;
        rewards[i] = std::clamp(rewards[i] / s, -clip_, clip_);
        if (ended[i] != 0) returns_[i] = 0.0;
    }
}

double RewardNormalizer::scale() const {
    return std::sqrt(stats_.var()[0] + kNormEpsilon);
}

}  // namespace pidail
