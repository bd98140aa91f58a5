// Running normalisation with the semantics of SB3's VecNormalize, so that
// tuned PPO settings carry over: per-feature mean and variance merged batch
// by batch (Chan et al.'s parallel formula, starting from mean 0, variance
// 1 and a count of 1e-4), observations mapped to (x - mean) / sqrt(var +
// eps) and clipped, rewards divided by the standard deviation of the
// discounted return and clipped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pidail {

class RunningMeanStd {
public:
    explicit RunningMeanStd(int32_t dim = 0);

    // Merges `rows` samples of dim() values, one after another.
    void update(const float* x, int64_t rows);
    void update(const double* x, int64_t rows);

    int32_t dim() const { return static_cast<int32_t>(mean_.size()); }
    const std::vector<double>& mean() const { return mean_; }
    const std::vector<double>& var() const { return var_; }
    double count() const { return count_; }

private:
    template <class T>
    void update_any(const T* x, int64_t rows);

    std::vector<double> mean_;
    std::vector<double> var_;
    double count_ = 1e-4;
};

// What VecNormalize adds to the variance before the square root.
constexpr double kNormEpsilon = 1e-8;

// Observation normalisation: statistics of every observation the policy is
// about to act on (resets included, terminal observations not).
class ObservationNormalizer {
public:
    ObservationNormalizer(int32_t dim, double clip);

    void update(const float* obs, int64_t rows) { stats_.update(obs, rows); }
    // dim values: clip((obs - mean) / sqrt(var + eps), -clip, clip).
    void normalize(const float* obs, float* out) const;
    // For the saved policy: the mean, and sqrt(var + eps), as floats.
    std::vector<float> mean() const;
    std::vector<float> std() const;

private:
    RunningMeanStd stats_;
    double clip_;
};

// Reward scaling: per copy a discounted return R <- gamma R + r whose
// running variance (over every copy and step) scales the rewards; a copy's
// return restarts when its episode ends.
class RewardNormalizer {
public:
    RewardNormalizer(int32_t copies, double gamma, double clip);

    // One step of the copies: rewards[i] scaled in place where active[i];
    // ended[i] (terminated or truncated) restarts copy i's return.
    void step(double* rewards, const uint8_t* active, const uint8_t* ended);
    double scale() const;  // the current sqrt(var + eps)

private:
    RunningMeanStd stats_;
    std::vector<double> returns_;
    std::vector<double> batch_;
    double gamma_;
    double clip_;
};

}  // namespace pidail
