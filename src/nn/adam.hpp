// Adam as torch.optim.Adam computes it (L2 weight decay added to the
// gradient, bias corrections folded into the step size and the
// denominator), with optional clipping of the gradients' global L2 norm
// first (torch.nn.utils.clip_grad_norm_).
#pragma once

#include <cstdint>
#include <vector>

namespace pidail {

struct AdamOptions {
    double learning_rate = 1e-3;
    double beta1 = 0.9;
    double beta2 = 0.999;
    double epsilon = 1e-8;
    double weight_decay = 0.0;
    double max_grad_norm = 0.0;  // 0: no clipping
};

template <class T>
class BasicAdam {
public:
    BasicAdam(int64_t parameters, const AdamOptions& options);

    // One update of params from grads (grads may be scaled by the clipping).
    void step(std::vector<T>& params, std::vector<T>& grads);
    int64_t steps() const { return t_; }
    const AdamOptions& options() const { return options_; }
    // For schedules that change the step size between updates (PPO's linear one).
    void set_learning_rate(double learning_rate) { options_.learning_rate = learning_rate; }

private:
    AdamOptions options_;
    std::vector<T> m_;
    std::vector<T> v_;
    int64_t t_ = 0;
};

using Adam = BasicAdam<float>;

}  // namespace pidail
