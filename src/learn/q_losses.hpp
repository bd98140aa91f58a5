// The value learners' targets and losses, per batch (one sample per column
// of a Q matrix, actions x B), computed in double. Each loss returns its
// value and *adds* `scale` times its gradient with respect to Q to d_q, so
// DQfD's terms accumulate into one gradient (as the network losses do).
#pragma once

#include <Eigen/Core>

#include <cstdint>

namespace pidail {

using QMatrix = Eigen::MatrixXf;

// Double DQN's bootstrap value at s': Q_target(s', argmax_a Q_online(s', a))
// (the first of equal maxima).
double double_q_value(const float* q_online, const float* q_target, int32_t actions);

// Soft Q-learning's state value: alpha * log sum_a exp(Q(s, a) / alpha),
// computed stably.
double soft_value(const float* q, int32_t actions, double alpha);

// Huber (smooth L1, threshold 1) of Q(s_j, a_j) - y_j, weighted by w_j (the
// importance weights; null: 1) and averaged over the B samples. |delta_j| goes
// to abs_delta when it is not null (the new priorities).
double huber_td_loss(const QMatrix& q, const int32_t* actions, const double* targets, const float* weights,
                     double scale, QMatrix& d_q, double* abs_delta);

// The same with the squared error (Q - y)^2 / 2 (SQIL's soft Bellman error).
double squared_td_loss(const QMatrix& q, const int32_t* actions, const double* targets, double scale, QMatrix& d_q);

// DQfD's large-margin loss on demonstration samples (is_demo[j] != 0):
// max_a [Q(s, a) + l(a_E, a)] - Q(s, a_E), l = margin for a != a_E and 0
// otherwise, weighted by w_j and summed over the demonstration samples, then
// divided by B (so its scale matches the TD terms'). Agent samples add nothing.
double margin_loss(const QMatrix& q, const int32_t* actions, const uint8_t* is_demo, const float* weights,
                   double margin, double scale, QMatrix& d_q);

}  // namespace pidail
