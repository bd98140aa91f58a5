#include "nn/adam.hpp"

#include <cmath>

namespace pidail {

template <class T>
BasicAdam<T>::BasicAdam(int64_t parameters, const AdamOptions& options)
    : options_(options), m_(static_cast<size_t>(parameters), T(0)), v_(static_cast<size_t>(parameters), T(0)) {}

template <class T>
void BasicAdam<T>::step(std::vector<T>& params, std::vector<T>& grads) {
    if (options_.max_grad_norm > 0.0) {
        double norm = 0.0;
        for (const T g : grads) norm += static_cast<double>(g) * static_cast<double>(g);
        norm = std::sqrt(norm);
        const double coef = options_.max_grad_norm / (norm + 1e-6);
        if (coef < 1.0) {
            for (T& g : grads) g = static_cast<T>(static_cast<double>(g) * coef);
        }
    }
    ++t_;
    const auto b1 = static_cast<T>(options_.beta1);
    const auto b2 = static_cast<T>(options_.beta2);
    const auto wd = static_cast<T>(options_.weight_decay);
    const double correction1 = 1.0 - std::pow(options_.beta1, static_cast<double>(t_));
    const double correction2 = 1.0 - std::pow(options_.beta2, static_cast<double>(t_));
    const auto step_size = static_cast<T>(options_.learning_rate / correction1);
    const auto sqrt_c2 = static_cast<T>(std::sqrt(correction2));
    const auto eps = static_cast<T>(options_.epsilon);
    const size_t n = params.size();
    // Distinct arrays (restrict) so that the loop vectorises.
    T* __restrict p = params.data();
    const T* __restrict gr = grads.data();
    T* __restrict m = m_.data();
    T* __restrict v = v_.data();
    for (size_t i = 0; i < n; ++i) {
        const T g = gr[i] + wd * p[i];
        m[i] = b1 * m[i] + (T(1) - b1) * g;
        v[i] = b2 * v[i] + (T(1) - b2) * g * g;
        p[i] -= step_size * m[i] / (std::sqrt(v[i]) / sqrt_c2 + eps);
    }
}

template class BasicAdam<float>;
template class BasicAdam<double>;

}  // namespace pidail
