// The losses of one SAC update and their hand-written gradients, templated
// on the scalar: float for training, double for the finite-difference
// checks. With alpha the entropy temperature and B the batch size:
//
//   soft targets   y = r + gamma (1 - terminated) (min_k Q'_k(s', a') - alpha log pi(a'|s')),
//                  a' ~ pi(.|s') from the actor, Q' the target critics (no gradient);
//   critic loss    1/2 sum_k mean_j (Q_k(s_j, a_j) - y_j)^2, the stored actions a_j;
//   actor loss     mean_j [alpha log pi(a~_j|s_j) - min_k Q_k(s_j, a~_j)], a~ reparameterised,
//                  its gradient through the squash and the smaller critic;
//   temperature    -log(alpha) mean_j (log pi(a~_j|s_j) + target entropy), log pi held fixed.
//
// These are SB3's (stable_baselines3/sac/sac.py) with the stable log-prob
// correction of squashed_gaussian.hpp. Losses are returned in double.
#pragma once

#include <vector>

#include "learn/sac/sac_batch.hpp"
#include "learn/sac/squashed_gaussian.hpp"
#include "learn/sac/twin_critic.hpp"
#include "nn/mlp.hpp"

namespace pidail {

template <class T>
class BasicSacLosses {
public:
    using Matrix = typename BasicMlp<T>::Matrix;
    using Vector = typename SquashedSample<T>::Vector;

    // The targets of `batch` (B values) into `targets`; `noise` (A x B)
    // draws a'. Forwards `actor` on the next observations.
    void soft_targets(BasicMlp<T>& actor, BasicTwinCritic<T>& target, const BasicSacBatch<T>& batch,
                      const Matrix& noise, double gamma, double alpha, std::vector<double>& targets);

    // The critics' loss on the stored actions; sets both networks' gradients.
    double critic_loss(BasicTwinCritic<T>& critic, const BasicSacBatch<T>& batch, const std::vector<double>& targets);

    // Forwards `actor` on `obs` and draws its actions with `noise` (A x B);
    // actor_loss() backpropagates from this sample, so the actor must not
    // be forwarded again in between.
    const SquashedSample<T>& sample_policy(BasicMlp<T>& actor, const Matrix& obs, const Matrix& noise);

    // The actor's loss for the last sample_policy() on the same `obs`, read
    // through `critic`; sets the actor's gradients and leaves the critics'
    // as they were.
    double actor_loss(BasicMlp<T>& actor, BasicTwinCritic<T>& critic, const Matrix& obs, double alpha);

    // The temperature's loss for the log-probabilities of a sample, and its
    // derivative with respect to log(alpha) into *grad.
    static double temperature_loss(double log_alpha, const Vector& log_prob, double target_entropy, double* grad);

private:
    Matrix head_, noise_;  // the last sample_policy()'s network output and noise
    SquashedSample<T> sample_;
    SquashedSample<T> next_sample_;
    Matrix d_q1_, d_q2_, d_action_, d_head_;
    Vector d_log_prob_;
};

using SacLosses = BasicSacLosses<float>;

}  // namespace pidail
