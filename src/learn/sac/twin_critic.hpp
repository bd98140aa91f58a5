// SAC's critics: two Q networks on (observation, action), each an MLP from
// the obs_dim + A values of the pair (actions in the squashed [-1, 1]
// range, as the replay stores them) to one value. Taking the smaller of two
// independently initialised estimates counters the overestimation a single
// Q network's maximisation builds up (clipped double Q, Fujimoto et al.
// 2018). The same class serves as the target critics, which trail the
// online ones by Polyak averaging.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

#include "core/random.hpp"
#include "nn/mlp.hpp"

namespace pidail {

template <class T>
class BasicTwinCritic {
public:
    using Matrix = typename BasicMlp<T>::Matrix;

    BasicTwinCritic(int32_t obs_dim, int32_t action_dim, const std::vector<int32_t>& hidden, Activation activation);

    int32_t obs_dim() const { return obs_dim_; }
    int32_t action_dim() const { return action_dim_; }
    BasicMlp<T>& q(int k) { return q_[static_cast<size_t>(k)]; }
    const BasicMlp<T>& q(int k) const { return q_[static_cast<size_t>(k)]; }

    // torch.nn.Linear's initialisation for both networks (SB3's), from `rng`.
    void initialise(Rng& rng);

    // Q_1 and Q_2 of a batch (obs_dim x B and A x B): value(k) is 1 x B.
    // Keeps what the backward passes need.
    void forward(const Matrix& obs, const Matrix& actions);
    const Matrix& value(int k) const { return *values_[static_cast<size_t>(k)]; }

    // From dL/dQ_k (1 x B each) of the last forward batch, sets both
    // networks' gradients.
    void backward(const Matrix& d_q1, const Matrix& d_q2);
    // dL/d(actions) (A x B) alone, through both networks, their gradients
    // untouched.
    void action_gradient(const Matrix& d_q1, const Matrix& d_q2, Matrix& d_actions);

    // Both networks' parameters from `other`'s (the targets' start).
    void copy_parameters_from(const BasicTwinCritic& other);

private:
    int32_t obs_dim_;
    int32_t action_dim_;
    std::array<BasicMlp<T>, 2> q_;
    std::array<const Matrix*, 2> values_{};
    Matrix input_;  // (obs_dim + A) x B: the pairs
    Matrix d_input_;
};

using TwinCritic = BasicTwinCritic<float>;

}  // namespace pidail
