// A Q network for discrete actions: an MLP from observations to one value
// per action, or with a dueling head (Wang et al.) to [V, A_1 .. A_n] with
// Q_a = V + A_a - mean_b A_b. Both heads read the last hidden layer
// linearly, so a dueling network folds exactly into a plain one (the
// output layer's rows combined the same way): to_policy() hands out an
// ordinary network policy that acts by argmax Q, saves and loads like any.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/random.hpp"
#include "learn/mlp_policy.hpp"
#include "nn/mlp.hpp"

namespace pidail {

class QNetwork {
public:
    using Matrix = Mlp::Matrix;

    QNetwork(int32_t obs_dim, const std::vector<int32_t>& hidden, Activation activation, int32_t actions, bool dueling);

    int32_t actions() const { return actions_; }
    bool dueling() const { return dueling_; }
    Mlp& network() { return net_; }
    const Mlp& network() const { return net_; }

    // Orthogonal weights (hidden gain sqrt 2, output gain 1), biases 0.
    void initialise(Rng& rng);

    // Q for a batch (obs_dim x B): actions x B. Keeps what backward needs.
    const Matrix& forward(const Eigen::Ref<const Matrix>& obs);
    // From dL/dQ of the last forward batch, sets the network's gradients.
    void backward(const Matrix& d_q);

    // Q for one observation into q (actions values); scratch holds
    // scratch_size() floats.
    void q_one(const float* obs, float* q, float* scratch) const;
    int64_t scratch_size() const { return net_.scratch_size() + net_.outputs(); }

    // The greedy policy: argmax Q, as a plain network.
    std::unique_ptr<MlpPolicy> to_policy() const;

private:
    Mlp net_;
    int32_t actions_ = 0;
    bool dueling_ = false;
    Matrix q_;
    Matrix d_out_;
};

// Combines a dueling network's outputs (1 + n values: V, then A) into n Q values.
void dueling_q(const float* out, int32_t actions, float* q);

}  // namespace pidail
