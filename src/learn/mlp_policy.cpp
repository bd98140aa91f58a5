#include "learn/mlp_policy.hpp"

#include <algorithm>
#include <utility>

#include "core/error.hpp"

namespace pidail {

MlpPolicy::MlpPolicy(Mlp network, Space actions, std::vector<float> obs_mean, std::vector<float> obs_std,
                     std::vector<float> log_std)
    : Policy(network.inputs(), std::move(actions)),
      network_(std::move(network)),
      obs_mean_(std::move(obs_mean)),
      obs_std_(std::move(obs_std)),
      log_std_(std::move(log_std)) {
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
    output(obs, action);  // the Gaussian's mean: the deterministic action
}

void MlpPolicy::act_batch(const float* obs, int64_t rows, float* actions) const {
    const int64_t out = action_space().size();
    for (int64_t i = 0; i < rows; ++i) act(obs + i * network_.inputs(), actions + i * out);
}

}  // namespace pidail
