#include "nn/losses.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "nn/fast_math.hpp"

namespace pidail {

namespace {

void exp_nonpositive(float* values, int64_t count) {
    fast_exp_nonpositive(values, count);
}

void exp_nonpositive(double* values, int64_t count) {
    for (int64_t i = 0; i < count; ++i) values[i] = std::exp(values[i]);
}

}  // namespace

template <class T>
T cross_entropy(const LossMatrix<T>& logits, const int32_t* targets, T scale, LossMatrix<T>& grad) {
    // Plain loops over each column: with a handful of classes, Eigen's
    // per-column expressions cost more than the arithmetic. The shifted
    // logits z - max go through one exp pass over the whole batch (the
    // vectorised one for float), then each column is normalised.
    const Eigen::Index k = logits.rows();
    const auto n = static_cast<T>(logits.cols());
    const T w = scale / n;
    thread_local std::vector<T> shifted;
    shifted.resize(static_cast<size_t>(logits.size()));
    T loss = 0;
    for (Eigen::Index j = 0; j < logits.cols(); ++j) {
        const T* z = logits.data() + j * k;
        T top = z[0];
        for (Eigen::Index i = 1; i < k; ++i) top = std::max(top, z[i]);
        for (Eigen::Index i = 0; i < k; ++i) shifted[static_cast<size_t>(j * k + i)] = z[i] - top;
        loss -= z[targets[j]] - top;
    }
    exp_nonpositive(shifted.data(), logits.size());
    for (Eigen::Index j = 0; j < logits.cols(); ++j) {
        const T* e = shifted.data() + j * k;
        T* g = grad.data() + j * k;
        T sum = 0;
        for (Eigen::Index i = 0; i < k; ++i) sum += e[i];
        loss += std::log(sum);
        // d/dz of -log p[target] = p - onehot.
        const T ws = w / sum;
        for (Eigen::Index i = 0; i < k; ++i) g[i] += ws * e[i];
        g[targets[j]] -= w;
    }
    return loss / n;
}

template <class T>
T categorical_entropy(const LossMatrix<T>& logits, T scale, LossMatrix<T>& grad) {
    // As cross_entropy: shifted logits s = z - max, one exp pass, then per
    // column log p = s - log sum exp(s).
    const Eigen::Index k = logits.rows();
    const auto n = static_cast<T>(logits.cols());
    thread_local std::vector<T> shifted;
    thread_local std::vector<T> exps;
    shifted.resize(static_cast<size_t>(logits.size()));
    for (Eigen::Index j = 0; j < logits.cols(); ++j) {
        const T* z = logits.data() + j * k;
        T top = z[0];
        for (Eigen::Index i = 1; i < k; ++i) top = std::max(top, z[i]);
        for (Eigen::Index i = 0; i < k; ++i) shifted[static_cast<size_t>(j * k + i)] = z[i] - top;
    }
    exps = shifted;
    exp_nonpositive(exps.data(), logits.size());
    T total = 0;
    for (Eigen::Index j = 0; j < logits.cols(); ++j) {
        const T* sh = shifted.data() + j * k;
        const T* e = exps.data() + j * k;
        T* g = grad.data() + j * k;
        T sum = 0;
        for (Eigen::Index i = 0; i < k; ++i) sum += e[i];
        const T log_sum = std::log(sum);
        T h = 0;
        for (Eigen::Index i = 0; i < k; ++i) h -= e[i] / sum * (sh[i] - log_sum);
        total += h;
        // dH/dz_i = -p_i (log p_i + H).
        for (Eigen::Index i = 0; i < k; ++i) g[i] -= scale / n * (e[i] / sum) * (sh[i] - log_sum + h);
    }
    return total / n;
}

template <class T>
T gaussian_nll(const LossMatrix<T>& mean, const LossVector<T>& log_std, const LossMatrix<T>& actions, T scale,
               LossMatrix<T>& grad_mean, LossVector<T>& grad_log_std) {
    const auto n = static_cast<T>(mean.cols());
    const LossVector<T> inv_var = (-2 * log_std.array()).exp();
    const T half_log_2pi = T(0.5) * std::log(T(2) * T(M_PI));
    T loss = 0;
    for (Eigen::Index j = 0; j < mean.cols(); ++j) {
        const auto e = (actions.col(j) - mean.col(j)).array();  // a - mu
        const auto z2 = e.square() * inv_var.array();
        loss += (T(0.5) * z2 + log_std.array() + half_log_2pi).sum();
        grad_mean.col(j) += (scale / n) * (-e * inv_var.array()).matrix();
        grad_log_std += (scale / n) * (T(1) - z2).matrix();
    }
    return loss / n;
}

template <class T>
T gaussian_entropy(const LossVector<T>& log_std, T scale, LossVector<T>& grad_log_std) {
    const T half_log_2pie = T(0.5) * std::log(T(2) * T(M_PI) * std::exp(T(1)));
    grad_log_std.array() += scale;
    return (log_std.array() + half_log_2pie).sum();
}

template <class T>
T mse(const LossMatrix<T>& y, const LossMatrix<T>& target, T scale, LossMatrix<T>& grad) {
    const auto n = static_cast<T>(y.size());
    const LossMatrix<T> e = y - target;
    grad += (T(2) * scale / n) * e;
    return e.squaredNorm() / n;
}

template <class T>
T huber(const LossMatrix<T>& y, const LossMatrix<T>& target, T delta, T scale, LossMatrix<T>& grad) {
    const auto n = static_cast<T>(y.size());
    T loss = 0;
    for (Eigen::Index j = 0; j < y.cols(); ++j) {
        for (Eigen::Index i = 0; i < y.rows(); ++i) {
            const T e = y(i, j) - target(i, j);
            const T a = std::fabs(e);
            if (a <= delta) {
                loss += T(0.5) * e * e;
                grad(i, j) += scale * e / n;
            } else {
                loss += delta * (a - T(0.5) * delta);
                grad(i, j) += scale * (e > 0 ? delta : -delta) / n;
            }
        }
    }
    return loss / n;
}

#define PIDAIL_INSTANTIATE_LOSSES(T)                                                                                \
    template T cross_entropy<T>(const LossMatrix<T>&, const int32_t*, T, LossMatrix<T>&);                           \
    template T categorical_entropy<T>(const LossMatrix<T>&, T, LossMatrix<T>&);                                     \
    template T gaussian_nll<T>(const LossMatrix<T>&, const LossVector<T>&, const LossMatrix<T>&, T, LossMatrix<T>&, \
                               LossVector<T>&);                                                                     \
    template T gaussian_entropy<T>(const LossVector<T>&, T, LossVector<T>&);                                        \
    template T mse<T>(const LossMatrix<T>&, const LossMatrix<T>&, T, LossMatrix<T>&);                               \
    template T huber<T>(const LossMatrix<T>&, const LossMatrix<T>&, T, T, LossMatrix<T>&);
PIDAIL_INSTANTIATE_LOSSES(float)
PIDAIL_INSTANTIATE_LOSSES(double)
#undef PIDAIL_INSTANTIATE_LOSSES

}  // namespace pidail
