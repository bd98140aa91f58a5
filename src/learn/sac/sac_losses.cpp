#include "learn/sac/sac_losses.hpp"

#include <algorithm>

namespace pidail {

template <class T>
void BasicSacLosses<T>::soft_targets(BasicMlp<T>& actor, BasicTwinCritic<T>& target, const BasicSacBatch<T>& batch,
                                     const Matrix& noise, double gamma, double alpha, std::vector<double>& targets) {
    squashed_sample<T>(actor.forward(batch.next_obs), noise, next_sample_);
    target.forward(batch.next_obs, next_sample_.action);
    const Matrix& q1 = target.value(0);
    const Matrix& q2 = target.value(1);
    const auto b = static_cast<size_t>(batch.size());
    targets.resize(b);
    for (size_t j = 0; j < b; ++j) {
        const auto c = static_cast<Eigen::Index>(j);
        double value = 0.0;
        if (batch.terminated[j] == 0) {
            const double q = static_cast<double>(std::min(q1(0, c), q2(0, c)));
            value = q - alpha * static_cast<double>(next_sample_.log_prob(c));
        }
        targets[j] = static_cast<double>(batch.rewards(c)) + gamma * value;
    }
}

template <class T>
double BasicSacLosses<T>::critic_loss(BasicTwinCritic<T>& critic, const BasicSacBatch<T>& batch,
                                      const std::vector<double>& targets) {
    critic.forward(batch.obs, batch.actions);
    const Eigen::Index b = batch.size();
    d_q1_.resize(1, b);
    d_q2_.resize(1, b);
    const double inv_b = 1.0 / static_cast<double>(b);
    double sum = 0.0;
    for (Eigen::Index j = 0; j < b; ++j) {
        const double y = targets[static_cast<size_t>(j)];
        const double e1 = static_cast<double>(critic.value(0)(0, j)) - y;
        const double e2 = static_cast<double>(critic.value(1)(0, j)) - y;
        sum += e1 * e1 + e2 * e2;
        // d/dQ of 1/2 mean (Q - y)^2 for each critic.
        d_q1_(0, j) = static_cast<T>(e1 * inv_b);
        d_q2_(0, j) = static_cast<T>(e2 * inv_b);
    }
    critic.backward(d_q1_, d_q2_);
    return 0.5 * sum * inv_b;
}

template <class T>
const SquashedSample<T>& BasicSacLosses<T>::sample_policy(BasicMlp<T>& actor, const Matrix& obs, const Matrix& noise) {
    head_ = actor.forward(obs);
    noise_ = noise;
    squashed_sample<T>(head_, noise_, sample_);
    return sample_;
}

template <class T>
double BasicSacLosses<T>::actor_loss(BasicMlp<T>& actor, BasicTwinCritic<T>& critic, const Matrix& obs, double alpha) {
    critic.forward(obs, sample_.action);
    const Eigen::Index b = obs.cols();
    d_q1_.setZero(1, b);
    d_q2_.setZero(1, b);
    d_log_prob_.resize(b);
    const double inv_b = 1.0 / static_cast<double>(b);
    double sum = 0.0;
    for (Eigen::Index j = 0; j < b; ++j) {
        const T q1 = critic.value(0)(0, j);
        const T q2 = critic.value(1)(0, j);
        // The gradient of the minimum goes to the smaller critic (the first of equal ones, as torch.min).
        if (q1 <= q2) {
            d_q1_(0, j) = static_cast<T>(-inv_b);
        } else {
            d_q2_(0, j) = static_cast<T>(-inv_b);
        }
        sum += alpha * static_cast<double>(sample_.log_prob(j)) - static_cast<double>(std::min(q1, q2));
        d_log_prob_(j) = static_cast<T>(alpha * inv_b);
    }
    critic.action_gradient(d_q1_, d_q2_, d_action_);
    squashed_backward<T>(head_, noise_, sample_, d_action_, d_log_prob_, d_head_);
    actor.backward(d_head_);
    return sum * inv_b;
}

template <class T>
double BasicSacLosses<T>::temperature_loss(double log_alpha, const Vector& log_prob, double target_entropy,
                                           double* grad) {
    double mean = 0.0;
    for (Eigen::Index j = 0; j < log_prob.size(); ++j) mean += static_cast<double>(log_prob(j)) + target_entropy;
    mean /= static_cast<double>(log_prob.size());
    *grad = -mean;
    return -log_alpha * mean;
}

template class BasicSacLosses<float>;
template class BasicSacLosses<double>;

}  // namespace pidail
