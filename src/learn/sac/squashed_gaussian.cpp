#include "learn/sac/squashed_gaussian.hpp"

#include <algorithm>
#include <cmath>

namespace pidail {

namespace {

// log(1 + exp(x)) without overflow or cancellation.
template <class T>
T softplus(T x) {
    return x > T(0) ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x));
}

}  // namespace

template <class T>
T log_one_minus_tanh_squared(T u) {
    // 1 - tanh(u)^2 = 4 / (e^u + e^-u)^2, whose log is 2 (log 2 - u - log(1 + e^-2u)).
    return T(2) * (T(0.69314718055994530942) - u - softplus(T(-2) * u));
}

template <class T>
void squashed_sample(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& head,
                     const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& noise, SquashedSample<T>& s) {
    const Eigen::Index dim = noise.rows();
    const Eigen::Index batch = noise.cols();
    s.u.resize(dim, batch);
    s.action.resize(dim, batch);
    s.std.resize(dim, batch);
    s.log_prob.resize(batch);
    const T half_log_2pi = T(0.91893853320467274178);
    for (Eigen::Index j = 0; j < batch; ++j) {
        double log_prob = 0.0;  // summed in double, as the losses are
        for (Eigen::Index i = 0; i < dim; ++i) {
            const T log_std = std::clamp(head(dim + i, j), T(kLogStdMin), T(kLogStdMax));
            const T sd = std::exp(log_std);
            const T e = noise(i, j);
            const T u = head(i, j) + sd * e;
            s.u(i, j) = u;
            s.action(i, j) = std::tanh(u);
            s.std(i, j) = sd;
            log_prob += static_cast<double>(T(-0.5) * e * e - log_std - half_log_2pi - log_one_minus_tanh_squared(u));
        }
        s.log_prob(j) = static_cast<T>(log_prob);
    }
}

template <class T>
void squashed_backward(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& head,
                       const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& noise, const SquashedSample<T>& s,
                       const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& d_action,
                       const Eigen::Matrix<T, Eigen::Dynamic, 1>& d_log_prob,
                       Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& d_head) {
    const Eigen::Index dim = noise.rows();
    const Eigen::Index batch = noise.cols();
    d_head.resize(2 * dim, batch);
    for (Eigen::Index j = 0; j < batch; ++j) {
        const T g_log_prob = d_log_prob(j);
        for (Eigen::Index i = 0; i < dim; ++i) {
            const T a = s.action(i, j);
            // d log pi / du = d(-log(1 - tanh(u)^2)) / du = 2 tanh(u).
            const T d_u = d_action(i, j) * (T(1) - a * a) + g_log_prob * T(2) * a;
            d_head(i, j) = d_u;
            const T raw = head(dim + i, j);
            const bool inside = raw >= T(kLogStdMin) && raw <= T(kLogStdMax);  // torch.clamp's gradient mask
            d_head(dim + i, j) = inside ? d_u * s.std(i, j) * noise(i, j) - g_log_prob : T(0);
        }
    }
}

template float log_one_minus_tanh_squared<float>(float);
template double log_one_minus_tanh_squared<double>(double);
template void squashed_sample<float>(const Eigen::MatrixXf&, const Eigen::MatrixXf&, SquashedSample<float>&);
template void squashed_sample<double>(const Eigen::MatrixXd&, const Eigen::MatrixXd&, SquashedSample<double>&);
template void squashed_backward<float>(const Eigen::MatrixXf&, const Eigen::MatrixXf&, const SquashedSample<float>&,
                                       const Eigen::MatrixXf&, const Eigen::VectorXf&, Eigen::MatrixXf&);
template void squashed_backward<double>(const Eigen::MatrixXd&, const Eigen::MatrixXd&, const SquashedSample<double>&,
                                        const Eigen::MatrixXd&, const Eigen::VectorXd&, Eigen::MatrixXd&);

}  // namespace pidail
