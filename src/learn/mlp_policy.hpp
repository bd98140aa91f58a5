// A policy that is an MLP: observations normalised with the training data's
// mean and standard deviation, then the network; discrete actions are the
// argmax of its logits, continuous ones its output (the Gaussian's mean,
// whose state-independent log-std is kept for training and reporting) or,
// for a squashed policy (SAC's), tanh of its output mapped linearly onto
// the action bounds. act() allocates nothing once a thread has acted (its
// scratch is reused).
#pragma once

#include <vector>

#include "env/policy.hpp"
#include "nn/mlp.hpp"

namespace pidail {

// How a box policy's network output becomes its action.
enum class ActionSquash {
    none,  // the output is the action
    tanh,  // low + (tanh(output) + 1) / 2 (high - low): within finite bounds
};

// [-1, 1]^dim linearly onto the box's bounds (SB3's unscale_action),
// clamped into them against rounding: what a squashed action is in the env.
void scale_to_bounds(const Space& box, const float* unit, float* action);

class MlpPolicy final : public Policy {
public:
    // obs_mean / obs_std: obs_dim values each (empty: no normalisation);
    // log_std: the action dim's values for a box action space (may be
    // empty for a squashed one), else empty. A tanh squash needs a box with
    // finite bounds (Error(invalid_argument)).
    MlpPolicy(Mlp network, Space actions, std::vector<float> obs_mean, std::vector<float> obs_std,
              std::vector<float> log_std, ActionSquash squash = ActionSquash::none);

    void act(const float* obs, float* action) const override;
    int32_t act_discrete(const float* obs) const override;
    void act_batch(const float* obs, int64_t rows, float* actions) const override;

    const Mlp& network() const { return network_; }
    const std::vector<float>& obs_mean() const { return obs_mean_; }
    const std::vector<float>& obs_std() const { return obs_std_; }
    const std::vector<float>& log_std() const { return log_std_; }
    ActionSquash squash() const { return squash_; }

private:
    // The network's output for one observation, in `out` (outputs() values).
    void output(const float* obs, float* out) const;

    Mlp network_;
    std::vector<float> obs_mean_;
    std::vector<float> obs_std_;
    std::vector<float> log_std_;
    ActionSquash squash_;
};

}  // namespace pidail
