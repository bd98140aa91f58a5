#include "nn/adam.hpp"

#include <cmath>

namespace pidail {

namespace {

// The element-wise update, compiled for AVX-512, AVX2 and the baseline
// (chosen at load time): with square roots and divisions per parameter it
// is a tenth of a small network's step.
// (Clang cannot clone templates, so the body is a template inlined into
// one cloned function per scalar type.)
template <class T>
inline __attribute__((always_inline)) void adam_body(T* __restrict p, const T* __restrict gr, T* __restrict m,
                                                     T* __restrict v, size_t n, T b1, T b2, T wd, T step_size,
                                                     T inv_sqrt_c2, T eps) {
    for (size_t i = 0; i < n; ++i) {
        const T g = gr[i] + wd * p[i];
        m[i] = b1 * m[i] + (T(1) - b1) * g;
        v[i] = b2 * v[i] + (T(1) - b2) * g * g;
        p[i] -= step_size * m[i] / (std::sqrt(v[i]) * inv_sqrt_c2 + eps);
    }
}

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void adam_update(
    float* p, const float* gr, float* m, float* v, size_t n, float b1, float b2, float wd, float step_size,
    float inv_sqrt_c2, float eps) {
    adam_body(p, gr, m, v, n, b1, b2, wd, step_size, inv_sqrt_c2, eps);
}

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void adam_update(
    double* p, const double* gr, double* m, double* v, size_t n, double b1, double b2, double wd, double step_size,
    double inv_sqrt_c2, double eps) {
    adam_body(p, gr, m, v, n, b1, b2, wd, step_size, inv_sqrt_c2, eps);
}

}  // namespace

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
    // PyTorch divides sqrt(v) by sqrt(correction2); a multiplication by the
    // reciprocal saves one of the two divisions per parameter (the result
    // may differ from PyTorch's in the last bit).
    const auto inv_sqrt_c2 = static_cast<T>(1.0 / std::sqrt(correction2));
    const auto eps = static_cast<T>(options_.epsilon);
    adam_update(params.data(), grads.data(), m_.data(), v_.data(), params.size(), b1, b2, wd, step_size, inv_sqrt_c2,
                eps);
}

template class BasicAdam<float>;
template class BasicAdam<double>;

}  // namespace pidail
