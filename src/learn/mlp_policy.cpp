#include "learn/mlp_policy.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/error.hpp"

namespace pidail {

void scale_to_bounds(const Space& box, const float* unit, float* action) {
    for (int32_t i = 0; i < box.dim; ++i) {
        const float low = box.low[static_cast<size_t>(i)];
        const float high = box.high[static_cast<size_t>(i)];
        action[i] = std::clamp(low + 0.5f * (unit[i] + 1.0f) * (high - low), low, high);
    }
}

MlpPolicy::MlpPolicy(Mlp network, Space actions, std::vector<float> obs_mean, std::vector<float> obs_std,
                     std::vector<float> log_std, ActionSquash squash)
    : Policy(network.inputs(), std::move(actions)),
      network_(std::move(network)),
      obs_mean_(std::move(obs_mean)),
      obs_std_(std::move(obs_std)),
      log_std_(std::move(log_std)),
      squash_(squash) {
    if (squash_ == ActionSquash::tanh) {
        const Space& box = action_space();
        if (box.kind != SpaceKind::box) fail(ErrorKind::invalid_argument, "a tanh-squashed policy needs box actions");
        for (int32_t i = 0; i < box.dim; ++i) {
            const float low = box.low[static_cast<size_t>(i)];
            const float high = box.high[static_cast<size_t>(i)];
            if (!std::isfinite(low) || !std::isfinite(high) || !std::isfinite(high - low)) {
                fail(ErrorKind::invalid_argument, "a tanh-squashed policy needs finite action bounds; [", i, "] is [",
                     low, ", ", high, "]");
            }
        }
    }
    const int32_t want = action_space().kind == SpaceKind::discrete ? action_space().n : action_space().dim;
    if (network_.outputs() != want) {
        fail(ErrorKind::shape, "the network has ", network_.outputs(), " outputs but the action space ",
             action_space().describe(), " needs ", want);
    }
}

void MlpPolicy::output(const float* obs, float* out) const {
    // One buffer per thread for the normalised input and the layers.
    thread_local std::vector<float> scratch;
    const auto need = static_cast<size_t>(network_.scratch_size() + network_.inputs());
    if (scratch.size() < need) scratch.resize(need);
    const float* in = obs;
    if (!obs_mean_.empty()) {
        float* x = scratch.data() + network_.scratch_size();
        for (int32_t j = 0; j < network_.inputs(); ++j) {
            x[j] = (obs[j] - obs_mean_[static_cast<size_t>(j)]) / obs_std_[static_cast<size_t>(j)];
        }
        in = x;
    }
    network_.forward_one(in, out, scratch.data());
}

int32_t MlpPolicy::act_discrete(const float* obs) const {
    float logits[256];
    thread_local std::vector<float> wide;
    float* out = logits;
    if (network_.outputs() > 256) {
        wide.resize(static_cast<size_t>(network_.outputs()));
        out = wide.data();
    }
    output(obs, out);
    // The first of equal logits, as numpy's and torch's argmax.
    return static_cast<int32_t>(std::max_element(out, out + network_.outputs()) - out);
}

void MlpPolicy::act(const float* obs, float* action) const {
    if (action_space().kind == SpaceKind::discrete) {
        action[0] = static_cast<float>(act_discrete(obs));
        return;
    }
    if (squash_ == ActionSquash::none) {
        // The Gaussian's mean, clipped to the bounds (where they are finite) as
        // stable-baselines3's predict() clips it: the action a policy gives is
        // one the env takes as it is, so demonstrations record what was done.
        output(obs, action);
        const Space& box = action_space();
        for (int32_t i = 0; i < box.dim; ++i) {
            const auto k = static_cast<size_t>(i);
            action[i] = std::min(std::max(action[i], box.low[k]), box.high[k]);
        }
        return;
    }
    // The squashed Gaussian's deterministic action: tanh of its mean, onto the bounds.
    float small[64];
    thread_local std::vector<float> wide;
    const int32_t dim = action_space().dim;
    float* unit = small;
    if (dim > 64) {
        wide.resize(static_cast<size_t>(dim));
        unit = wide.data();
    }
    output(obs, unit);
    for (int32_t i = 0; i < dim; ++i) unit[i] = std::tanh(unit[i]);
    scale_to_bounds(action_space(), unit, action);
}

void MlpPolicy::act_batch(const float* obs, int64_t rows, float* actions) const {
    const int64_t out = action_space().size();
    for (int64_t i = 0; i < rows; ++i) act(obs + i * network_.inputs(), actions + i * out);
}

}  // namespace pidail
