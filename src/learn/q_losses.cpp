#include "learn/q_losses.hpp"

#include <cmath>

namespace pidail {

double double_q_value(const float* q_online, const float* q_target, int32_t actions) {
    int32_t best = 0;
    for (int32_t a = 1; a < actions; ++a) {
        if (q_online[a] > q_online[best]) best = a;
    }
    return static_cast<double>(q_target[best]);
}

double soft_value(const float* q, int32_t actions, double alpha) {
    double top = static_cast<double>(q[0]);
    for (int32_t a = 1; a < actions; ++a) top = std::max(top, static_cast<double>(q[a]));
    double sum = 0.0;
    for (int32_t a = 0; a < actions; ++a) sum += std::exp((static_cast<double>(q[a]) - top) / alpha);
    return top + alpha * std::log(sum);
}

double huber_td_loss(const QMatrix& q, const int32_t* actions, const double* targets, const float* weights,
                     double scale, QMatrix& d_q, double* abs_delta) {
    const auto n = static_cast<double>(q.cols());
    double loss = 0.0;
    for (Eigen::Index j = 0; j < q.cols(); ++j) {
        const double w = weights != nullptr ? static_cast<double>(weights[j]) : 1.0;
        const double delta = static_cast<double>(q(actions[j], j)) - targets[j];
        const double a = std::fabs(delta);
        loss += w * (a <= 1.0 ? 0.5 * delta * delta : a - 0.5);
        const double grad = a <= 1.0 ? delta : (delta > 0.0 ? 1.0 : -1.0);
        d_q(actions[j], j) += static_cast<float>(scale * w * grad / n);
        if (abs_delta != nullptr) abs_delta[j] = a;
    }
    return loss / n;
}

double squared_td_loss(const QMatrix& q, const int32_t* actions, const double* targets, double scale, QMatrix& d_q) {
    const auto n = static_cast<double>(q.cols());
    double loss = 0.0;
    for (Eigen::Index j = 0; j < q.cols(); ++j) {
        const double delta = static_cast<double>(q(actions[j], j)) - targets[j];
        loss += 0.5 * delta * delta;
        d_q(actions[j], j) += static_cast<float>(scale * delta / n);
    }
    return loss / n;
}

double margin_loss(const QMatrix& q, const int32_t* actions, const uint8_t* is_demo, const float* weights,
                   double margin, double scale, QMatrix& d_q) {
    const auto n = static_cast<double>(q.cols());
    double loss = 0.0;
    for (Eigen::Index j = 0; j < q.cols(); ++j) {
        if (is_demo[j] == 0) continue;
        const int32_t expert = actions[j];
        int32_t best = 0;
        double best_value = -INFINITY;
        for (Eigen::Index a = 0; a < q.rows(); ++a) {
            const double v = static_cast<double>(q(a, j)) + (a == expert ? 0.0 : margin);
            if (v > best_value) {
                best_value = v;
                best = static_cast<int32_t>(a);
            }
        }
        const double w = weights != nullptr ? static_cast<double>(weights[j]) : 1.0;
        loss += w * (best_value - static_cast<double>(q(expert, j)));
        // The gradient of max - Q(a_E): +1 at the maximising action, -1 at
        // the expert's (nothing when they coincide).
        d_q(best, j) += static_cast<float>(scale * w / n);
        d_q(expert, j) -= static_cast<float>(scale * w / n);
    }
    return loss / n;
}

}  // namespace pidail
