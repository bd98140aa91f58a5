#include "env/policy.hpp"

#include <vector>

namespace pidail {

int32_t Policy::act_discrete(const float* obs) const {
    float index = 0.0f;
    act(obs, &index);
    return static_cast<int32_t>(index);
}

void Policy::act_batch(const float* obs, int64_t rows, float* actions) const {
    const int64_t in = obs_dim_;
    const int64_t out = action_.size();
    for (int64_t i = 0; i < rows; ++i) act(obs + i * in, actions + i * out);
}

}  // namespace pidail
