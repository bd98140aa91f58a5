#include "nn/losses.hpp"

#include <algorithm>
#include <cmath>

namespace pidail {

namespace {

// Column-wise log-softmax, stable: z - max - log sum exp(z - max).
template <class T>
LossMatrix<T> log_softmax(const LossMatrix<T>& z) {
    LossMatrix<T> out(z.rows(), z.cols());
    for (Eigen::Index j = 0; j < z.cols(); ++j) {
        const T top = z.col(j).maxCoeff();
        const T log_sum = std::log((z.col(j).array() - top).exp().sum());
        out.col(j) = z.col(j).array() - top - log_sum;
    }
    return out;
}

}  // namespace

template <class T>
T cross_entropy(const LossMatrix<T>& logits, const int32_t* targets, T scale, LossMatrix<T>& grad) {
    // Plain loops over each column: with a handful of classes, Eigen's
    // per-column expressions cost more than the arithmetic.
    const Eigen::Index k = logits.rows();
    const auto n = static_cast<T>(logits.cols());
    const T w = scale / n;
    T loss = 0;
    for (Eigen::Index j = 0; j < logits.cols(); ++j) {
        const T* z = logits.data() + j * k;
        T* g = grad.data() + j * k;
        T top = z[0];
        for (Eigen::Index i = 1; i < k; ++i) top = std::max(top, z[i]);
        T sum = 0;
        for (Eigen::Index i = 0; i < k; ++i) sum += std::exp(z[i] - top);
        const T log_sum = std::log(sum);
        loss -= z[targets[j]] - top - log_sum;
        // d/dz of -log p[target] = p - onehot.
        for (Eigen::Index i = 0; i < k; ++i) g[i] += w * std::exp(z[i] - top - log_sum);
        g[targets[j]] -= w;
    }
    return loss / n;
}

template <class T>
T categorical_entropy(const LossMatrix<T>& logits, T scale, LossMatrix<T>& grad) {
    const LossMatrix<T> lp = log_softmax(logits);
    const auto n = static_cast<T>(logits.cols());
    T total = 0;
    for (Eigen::Index j = 0; j < logits.cols(); ++j) {
        const auto p = lp.col(j).array().exp();
        const T h = -(p * lp.col(j).array()).sum();
        total += h;
        // dH/dz_k = -p_k (log p_k + H).
        grad.col(j) += (scale / n) * (-(p * (lp.col(j).array() + h))).matrix();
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
