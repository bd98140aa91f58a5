// GAIL's discriminator as a reward network (imitation's BasicRewardNet):
// an MLP from one transition's features — the observation, the action
// (discrete: one-hot; continuous: its values), optionally the next
// observation and the episode-end flag — to one logit that is high for
// expert-like transitions. Optionally the features pass first through a
// running normalisation with imitation's RunningNorm semantics. The
// discriminator learns by binary cross-entropy on the logits (expert = 1,
// generator = 0); the generator's reward is softplus(logit) = -log(1 - D).
// Templated on the scalar like the MLP: float to train, double for the
// finite-difference checks.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "core/random.hpp"
#include "env/space.hpp"
#include "nn/mlp.hpp"

namespace pidail {

struct RewardNetOptions {
    std::vector<int32_t> hidden{32, 32};       // imitation's hid_sizes
    Activation activation = Activation::relu;  // imitation's build_mlp default (not tanh)
    bool use_next_obs = false;
    bool use_done = false;
    bool normalize_input = false;  // imitation's normalize_input_layer=RunningNorm
};

// How a transition becomes the network's input column: obs, action,
// [next_obs], [done], one after another.
class RewardFeatures {
public:
    RewardFeatures() = default;
    RewardFeatures(int32_t obs_dim, const Space& actions, bool use_next_obs, bool use_done);

    int32_t size() const { return size_; }
    int32_t obs_dim() const { return obs_dim_; }
    // `action` holds the action's values (discrete: the index as a float,
    // which must lie in 0 .. n - 1).
    template <class T>
    void write(const float* obs, const float* action, const float* next_obs, bool done, T* out) const;

private:
    int32_t obs_dim_ = 0;
    bool discrete_ = true;
    int32_t action_values_ = 0;  // one-hot width or box dim
    bool use_next_obs_ = false;
    bool use_done_ = false;
    int32_t size_ = 0;
};

// imitation's RunningNorm: per-feature running mean and population
// variance merged batch by batch (Chan et al.) from mean 0, variance 1 and a
// count of 0, so the first batch's own statistics replace the start;
// features map to (x - mean) / sqrt(var + 1e-5), unclipped. Updated only
// while the discriminator trains, never when rewards are computed.
class FeatureNorm {
public:
    explicit FeatureNorm(int32_t dim = 0);
    template <class T>
    void update(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& x);  // one sample per column
    template <class T>
    void apply(Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& x) const;
    const std::vector<double>& mean() const { return mean_; }
    const std::vector<double>& var() const { return var_; }
    double count() const { return count_; }

private:
    std::vector<double> mean_, var_;
    double count_ = 0.0;
};

// Mean over the batch of the binary cross-entropy with logits,
// softplus(z) - y z, computed stably; sets grad to its gradient w.r.t. z
// ((sigmoid(z) - y) / n).
template <class T>
double bce_with_logits(const Eigen::Matrix<T, 1, Eigen::Dynamic>& logits, const std::vector<float>& labels,
                       Eigen::Matrix<T, 1, Eigen::Dynamic>& grad);

// softplus(z) = log(1 + e^z), stable for large |z|.
double softplus(double z);

template <class T>
class BasicRewardNet {
public:
    using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
    using Row = Eigen::Matrix<T, 1, Eigen::Dynamic>;

    BasicRewardNet(const RewardFeatures& features, const RewardNetOptions& options);

    // PyTorch's nn.Linear default (weights and biases uniform in
    // +-1/sqrt(fan_in)), so the discriminator starts as imitation's does.
    void initialise(Rng& rng);

    const RewardFeatures& features() const { return features_; }
    BasicMlp<T>& mlp() { return mlp_; }
    const FeatureNorm& norm() const { return norm_; }

    // The logits of a batch of feature columns (features().size() x B),
    // normalised first when asked; `x` is normalised in place.
    const Matrix& logits(Matrix& x);
    // One training loss on a batch of feature columns with labels (1:
    // expert): updates the normalisation with the batch, then sets the MLP's
    // gradients to those of the mean BCE and returns it. The logits of
    // the batch stay in last_logits().
    double loss_and_gradients(Matrix& x, const std::vector<float>& labels);
    const Row& last_logits() const { return last_logits_; }

private:
    RewardFeatures features_;
    bool normalize_;
    BasicMlp<T> mlp_;
    FeatureNorm norm_;
    Row last_logits_, grad_;
};

using RewardNet = BasicRewardNet<float>;

}  // namespace pidail
