#include "learn/q_network.hpp"

#include <cmath>

namespace pidail {

namespace {

std::vector<int32_t> layer_sizes(int32_t obs_dim, const std::vector<int32_t>& hidden, int32_t outputs) {
    std::vector<int32_t> sizes{obs_dim};
    sizes.insert(sizes.end(), hidden.begin(), hidden.end());
    sizes.push_back(outputs);
    return sizes;
}

}  // namespace

void dueling_q(const float* out, int32_t actions, float* q) {
    double mean = 0.0;
    for (int32_t a = 0; a < actions; ++a) mean += static_cast<double>(out[1 + a]);
    mean /= actions;
    for (int32_t a = 0; a < actions; ++a) {
        q[a] = static_cast<float>(static_cast<double>(out[0]) + static_cast<double>(out[1 + a]) - mean);
    }
}

QNetwork::QNetwork(int32_t obs_dim, const std::vector<int32_t>& hidden, Activation activation, int32_t actions,
                   bool dueling)
    : net_(layer_sizes(obs_dim, hidden, dueling ? actions + 1 : actions), activation),
      actions_(actions),
      dueling_(dueling) {}

void QNetwork::initialise(Rng& rng) {
    net_.initialise(Init::orthogonal, rng, 1.0f);
}

const QNetwork::Matrix& QNetwork::forward(const Eigen::Ref<const Matrix>& obs) {
    const Matrix& out = net_.forward(obs);
    if (!dueling_) return out;
    q_.resize(actions_, out.cols());
    for (Eigen::Index j = 0; j < out.cols(); ++j) dueling_q(out.col(j).data(), actions_, q_.col(j).data());
    return q_;
}

void QNetwork::backward(const Matrix& d_q) {
    if (!dueling_) {
        net_.backward(d_q);
        return;
    }
    // dQ_a/dV = 1 and dQ_a/dA_b = [a = b] - 1/n: dV = sum_a dQ_a and
    // dA_b = dQ_b - mean_a dQ_a.
    d_out_.resize(actions_ + 1, d_q.cols());
    for (Eigen::Index j = 0; j < d_q.cols(); ++j) {
        const float sum = d_q.col(j).sum();
        d_out_(0, j) = sum;
        d_out_.col(j).tail(actions_) = d_q.col(j).array() - sum / static_cast<float>(actions_);
    }
    net_.backward(d_out_);
}

void QNetwork::q_one(const float* obs, float* q, float* scratch) const {
    if (!dueling_) {
        net_.forward_one(obs, q, scratch);
        return;
    }
    float* out = scratch + net_.scratch_size();
    net_.forward_one(obs, out, scratch);
    dueling_q(out, actions_, q);
}

std::unique_ptr<MlpPolicy> QNetwork::to_policy() const {
    if (!dueling_)
        return std::make_unique<MlpPolicy>(net_, Space::discrete(actions_), std::vector<float>{}, std::vector<float>{},
                                           std::vector<float>{});
    // Q = V + A - mean(A) is linear in the last layer's rows: row_a(Q) =
    // row(V) + row_a(A) - mean_b row_b(A), for the weights and the bias.
    std::vector<int32_t> sizes = net_.sizes();
    sizes.back() = actions_;
    Mlp plain(sizes, net_.activation());
    const int last = net_.layers() - 1;
    for (int l = 0; l < last; ++l) {
        plain.weights(l) = net_.weights(l);
        plain.biases(l) = net_.biases(l);
    }
    const auto w = net_.weights(last);
    const auto b = net_.biases(last);
    const Eigen::RowVectorXd mean_w = w.bottomRows(actions_).cast<double>().colwise().mean();
    const double mean_b = b.tail(actions_).cast<double>().mean();
    for (int32_t a = 0; a < actions_; ++a) {
        plain.weights(last).row(a) = (w.row(0).cast<double>() + w.row(1 + a).cast<double>() - mean_w).cast<float>();
        plain.biases(last)(a) = static_cast<float>(static_cast<double>(b(0)) + static_cast<double>(b(1 + a)) - mean_b);
    }
    return std::make_unique<MlpPolicy>(std::move(plain), Space::discrete(actions_), std::vector<float>{},
                                       std::vector<float>{}, std::vector<float>{});
}

}  // namespace pidail
