// Losses over a batch (one sample per column) with their gradients, as
// PyTorch defines them: every loss is the mean over the batch, and each
// function *adds* `scale` times the gradient of what it returns to `grad`,
// so several terms (BC's log-likelihood, entropy bonus) accumulate into one
// gradient of the network's output.
#pragma once

#include <Eigen/Core>

#include <cstdint>

namespace pidail {

template <class T>
using LossMatrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T>
using LossVector = Eigen::Matrix<T, Eigen::Dynamic, 1>;

// Softmax cross-entropy of integer targets: mean over samples of
// -log softmax(z)[target]. Targets must lie in [0, rows).
template <class T>
T cross_entropy(const LossMatrix<T>& logits, const int32_t* targets, T scale, LossMatrix<T>& grad);

// Mean entropy -sum p log p of the softmax distributions.
template <class T>
T categorical_entropy(const LossMatrix<T>& logits, T scale, LossMatrix<T>& grad);

// Gaussian negative log-likelihood with a state-independent log standard
// deviation (one per dimension, SB3's DiagGaussian): mean over samples of
// sum_d ((a - mu)^2 / (2 sigma^2) + log sigma + log(2 pi) / 2). Adds to
// grad_mean and grad_log_std.
template <class T>
T gaussian_nll(const LossMatrix<T>& mean, const LossVector<T>& log_std, const LossMatrix<T>& actions, T scale,
               LossMatrix<T>& grad_mean, LossVector<T>& grad_log_std);

// The entropy of that Gaussian, sum_d (log sigma + log(2 pi e) / 2) (the
// same for every sample). Adds to grad_log_std.
template <class T>
T gaussian_entropy(const LossVector<T>& log_std, T scale, LossVector<T>& grad_log_std);

// Mean over all elements of (y - t)^2 (PyTorch's MSELoss).
template <class T>
T mse(const LossMatrix<T>& y, const LossMatrix<T>& target, T scale, LossMatrix<T>& grad);

// Mean over all elements of the Huber loss with threshold delta: e^2 / 2 for
// |e| <= delta, else delta (|e| - delta / 2) (PyTorch's HuberLoss).
template <class T>
T huber(const LossMatrix<T>& y, const LossMatrix<T>& target, T delta, T scale, LossMatrix<T>& grad);

}  // namespace pidail
