// The acting side of the off-policy learners: one environment (built-in or
// a host's) or every copy of a vector env, stepped together, each copy's
// transitions an episode stream of its own. The learner writes one action
// per copy, step() steps them all and hands over each copy's transition.
// A vector env's copy that is resetting itself (Gymnasium's next-step
// autoreset) yields no transition that step; a single env is reset (its
// random stream continued) when its episode ends.
#pragma once

#include <cstdint>
#include <vector>

#include "env/env.hpp"
#include "env/vector_env.hpp"

namespace pidail {

// One copy's step, valid during the call that receives it.
struct Transition {
    int32_t copy = 0;
    const float* obs = nullptr;
    const float* action = nullptr;  // as written: a discrete action is its index as a float
    double reward = 0.0;
    const float* next_obs = nullptr;
    bool terminated = false;
    bool truncated = false;
};

class Interaction {
public:
    // Exactly one of env and vec; the first reset gives copy i the seed
    // seed + i (one env: seed).
    Interaction(Env* env, VectorEnv* vec, uint64_t seed);

    int32_t copies() const { return copies_; }
    const float* obs(int32_t copy) const { return &obs_[static_cast<size_t>(copy) * obs_dim_]; }
    float* action(int32_t copy) { return &actions_[static_cast<size_t>(copy) * action_size_]; }

    // Steps every copy with the actions written, then calls
    // on_transition(const Transition&) for each copy's transition, in copy
    // order; afterwards obs() holds the observations to act on next.
    template <class OnTransition>
    void step(const OnTransition& on_transition) {
        step_all();
        for (int32_t i = 0; i < copies_; ++i) {
            const auto k = static_cast<size_t>(i);
            if (resetting_[k] != 0) {
                resetting_[k] = 0;
                continue;
            }
            const bool ended = terminated_[k] != 0 || truncated_[k] != 0;
            on_transition(Transition{i, &obs_[k * obs_dim_], &actions_[k * action_size_], rewards_[k],
                                     &next_[k * obs_dim_], terminated_[k] != 0, truncated_[k] != 0});
            if (ended && vec_ != nullptr) resetting_[k] = 1;
        }
        if (env_ != nullptr && (terminated_[0] != 0 || truncated_[0] != 0)) env_->reset(kSeedNone, next_.data());
        obs_.swap(next_);
    }

private:
    void step_all();

    Env* env_;
    VectorEnv* vec_;
    int32_t copies_ = 1;
    size_t obs_dim_ = 0;
    size_t action_size_ = 0;
    bool discrete_ = false;
    // Per copy: the observation, the action, the step's result, whether
    // the copy resets itself in the next step.
    std::vector<float> obs_, next_, actions_;
    std::vector<double> rewards_;
    std::vector<uint8_t> terminated_, truncated_, resetting_;
};

}  // namespace pidail
