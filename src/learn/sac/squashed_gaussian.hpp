// SAC's policy distribution (Haarnoja et al. 2018, appendix C): a diagonal
// Gaussian over u in R^A whose mean and log standard deviation are the
// actor network's outputs, squashed by a = tanh(u) into (-1, 1)^A. Samples
// are reparameterised, u = mean + std * eps with eps ~ N(0, I) drawn by the
// caller, so a loss of the actions and log-probabilities has a gradient
// with respect to the network's outputs, which backward() computes.
//
// A batch is a matrix with one sample per column (as the networks'). The
// network's output `head` has 2A rows: the means, then the raw log-stds,
// clamped to [kLogStdMin, kLogStdMax] as SB3 does (outside the range the
// clamp passes no gradient). The log-probability of a is
//   log pi(a|s) = sum_i [log N(u_i; mean_i, std_i) - log(1 - tanh(u_i)^2)],
// the second term by the change of variables, computed as
// 2 (log 2 - u - softplus(-2u)), which is exact where 1 - tanh(u)^2 rounds
// to 0 (SB3 adds 1e-6 inside the log instead).
#pragma once

#include <Eigen/Core>

#include <cstdint>

namespace pidail {

constexpr double kLogStdMin = -20.0;
constexpr double kLogStdMax = 2.0;

template <class T>
struct SquashedSample {
    using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
    using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
    Matrix u;         // A x B, before the squash
    Matrix action;    // A x B, tanh(u)
    Matrix std;       // A x B, exp of the clamped log-std
    Vector log_prob;  // B values
};

// log(1 - tanh(u)^2), stably for every u.
template <class T>
T log_one_minus_tanh_squared(T u);

// Draws a = tanh(mean + std * noise) from `head` (2A x B) and `noise`
// (A x B standard normal values), with each column's log-probability.
template <class T>
void squashed_sample(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& head,
                     const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& noise, SquashedSample<T>& s);

// Given dL/d(action) (A x B) and dL/d(log_prob) (B values) for the sample
// `s` drawn from `head` with `noise`, writes dL/d(head) (2A x B):
//   dL/du = dL/da (1 - a^2) + dL/dlogp 2a,
//   dL/dmean = dL/du,
//   dL/dlogstd = dL/du std noise - dL/dlogp (zero where the clamp is active).
// The Gaussian's own term -eps^2/2 has no gradient: u - mean = std eps.
template <class T>
void squashed_backward(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& head,
                       const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& noise, const SquashedSample<T>& s,
                       const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& d_action,
                       const Eigen::Matrix<T, Eigen::Dynamic, 1>& d_log_prob,
                       Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& d_head);

}  // namespace pidail
