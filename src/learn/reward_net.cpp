#include "learn/reward_net.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace pidail {

RewardFeatures::RewardFeatures(int32_t obs_dim, const Space& actions, bool use_next_obs, bool use_done)
    : obs_dim_(obs_dim),
      discrete_(actions.kind == SpaceKind::discrete),
      action_values_(discrete_ ? actions.n : actions.dim),
      use_next_obs_(use_next_obs),
      use_done_(use_done),
      size_(obs_dim + action_values_ + (use_next_obs ? obs_dim : 0) + (use_done ? 1 : 0)) {}

template <class T>
void RewardFeatures::write(const float* obs, const float* action, const float* next_obs, bool done, T* out) const {
    for (int32_t j = 0; j < obs_dim_; ++j) *out++ = static_cast<T>(obs[j]);
    if (discrete_) {
        const auto a = static_cast<int32_t>(action[0]);
        for (int32_t j = 0; j < action_values_; ++j) *out++ = j == a ? T(1) : T(0);
    } else {
        for (int32_t j = 0; j < action_values_; ++j) *out++ = static_cast<T>(action[j]);
    }
    if (use_next_obs_) {
        for (int32_t j = 0; j < obs_dim_; ++j) *out++ = static_cast<T>(next_obs[j]);
    }
    if (use_done_) *out = done ? T(1) : T(0);
}

template void RewardFeatures::write<float>(const float*, const float*, const float*, bool, float*) const;
template void RewardFeatures::write<double>(const float*, const float*, const float*, bool, double*) const;

FeatureNorm::FeatureNorm(int32_t dim) : mean_(static_cast<size_t>(dim), 0.0), var_(static_cast<size_t>(dim), 1.0) {}

template <class T>
void FeatureNorm::update(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& x) {
    const auto n = static_cast<double>(x.cols());
    if (x.cols() == 0) return;
    const double total = count_ + n;
    for (Eigen::Index j = 0; j < x.rows(); ++j) {
        const auto k = static_cast<size_t>(j);
        double m = 0.0;
        for (Eigen::Index i = 0; i < x.cols(); ++i) m += static_cast<double>(x(j, i));
        m /= n;
        double v = 0.0;
        for (Eigen::Index i = 0; i < x.cols(); ++i) {
            const double e = static_cast<double>(x(j, i)) - m;
            v += e * e;
        }
        v /= n;
        const double delta = m - mean_[k];
        mean_[k] += delta * n / total;
        var_[k] = (var_[k] * count_ + v * n + delta * delta * count_ * n / total) / total;
    }
    count_ = total;
}

template <class T>
void FeatureNorm::apply(Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& x) const {
    constexpr double kEps = 1e-5;  // RunningNorm's
    for (Eigen::Index j = 0; j < x.rows(); ++j) {
        const auto k = static_cast<size_t>(j);
        const double m = mean_[k];
        const double inv = 1.0 / std::sqrt(var_[k] + kEps);
        for (Eigen::Index i = 0; i < x.cols(); ++i) {
            x(j, i) = static_cast<T>((static_cast<double>(x(j, i)) - m) * inv);
        }
    }
}

template void FeatureNorm::update<float>(const Eigen::MatrixXf&);
template void FeatureNorm::update<double>(const Eigen::MatrixXd&);
template void FeatureNorm::apply<float>(Eigen::MatrixXf&) const;
template void FeatureNorm::apply<double>(Eigen::MatrixXd&) const;

double softplus(double z) {
    // log(1 + e^z) = max(z, 0) + log1p(e^-|z|): no overflow either way.
    return std::max(z, 0.0) + std::log1p(std::exp(-std::abs(z)));
}

template <class T>
double bce_with_logits(const Eigen::Matrix<T, 1, Eigen::Dynamic>& logits, const std::vector<float>& labels,
                       Eigen::Matrix<T, 1, Eigen::Dynamic>& grad) {
    const Eigen::Index n = logits.cols();
    if (static_cast<size_t>(n) != labels.size() || n == 0) {
        fail(ErrorKind::internal, "bce_with_logits: ", n, " logits for ", labels.size(), " labels");
    }
    grad.resize(1, n);
    double sum = 0.0;
    const double inv_n = 1.0 / static_cast<double>(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const double z = static_cast<double>(logits(0, i));
        const double y = static_cast<double>(labels[static_cast<size_t>(i)]);
        sum += softplus(z) - y * z;
        const double sigmoid = z >= 0.0 ? 1.0 / (1.0 + std::exp(-z)) : std::exp(z) / (1.0 + std::exp(z));
        grad(0, i) = static_cast<T>((sigmoid - y) * inv_n);
    }
    return sum * inv_n;
}

template double bce_with_logits<float>(const Eigen::Matrix<float, 1, Eigen::Dynamic>&, const std::vector<float>&,
                                       Eigen::Matrix<float, 1, Eigen::Dynamic>&);
template double bce_with_logits<double>(const Eigen::Matrix<double, 1, Eigen::Dynamic>&, const std::vector<float>&,
                                        Eigen::Matrix<double, 1, Eigen::Dynamic>&);

namespace {

std::vector<int32_t> layer_sizes(int32_t inputs, const std::vector<int32_t>& hidden) {
    std::vector<int32_t> sizes{inputs};
    sizes.insert(sizes.end(), hidden.begin(), hidden.end());
    sizes.push_back(1);
    return sizes;
}

}  // namespace

template <class T>
BasicRewardNet<T>::BasicRewardNet(const RewardFeatures& features, const RewardNetOptions& options)
    : features_(features),
      normalize_(options.normalize_input),
      mlp_(layer_sizes(features.size(), options.hidden), options.activation),
      norm_(features.size()) {}

template <class T>
void BasicRewardNet<T>::initialise(Rng& rng) {
    for (int l = 0; l < mlp_.layers(); ++l) {
        auto w = mlp_.weights(l);
        auto b = mlp_.biases(l);
        const double bound = 1.0 / std::sqrt(static_cast<double>(w.cols()));
        for (Eigen::Index j = 0; j < w.cols(); ++j) {
            for (Eigen::Index i = 0; i < w.rows(); ++i) w(i, j) = static_cast<T>(bound * (2.0 * rng.uniform01() - 1.0));
        }
        for (Eigen::Index i = 0; i < b.size(); ++i) b(i) = static_cast<T>(bound * (2.0 * rng.uniform01() - 1.0));
    }
}

template <class T>
const typename BasicRewardNet<T>::Matrix& BasicRewardNet<T>::logits(Matrix& x) {
    if (normalize_) norm_.apply(x);
    return mlp_.forward(x);
}

template <class T>
double BasicRewardNet<T>::loss_and_gradients(Matrix& x, const std::vector<float>& labels) {
    if (normalize_) norm_.update(x);
    last_logits_ = logits(x);
    const double loss = bce_with_logits(last_logits_, labels, grad_);
    mlp_.backward(grad_);
    return loss;
}

template class BasicRewardNet<float>;
template class BasicRewardNet<double>;

}  // namespace pidail
