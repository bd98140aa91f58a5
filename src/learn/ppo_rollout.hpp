// One PPO rollout: n_steps steps of every copy of the environment, stored
// step-major (slot = step * copies + copy, SB3's buffer layout), and the
// generalised advantage estimate over it.
//
// A vector env resets an ended copy on the call after (Gymnasium 1.x's
// next-step autoreset); that step is no transition, and its slot is marked
// invalid: it is left out of the advantages, the minibatches and the reward
// statistics. A single env is reset at once, so all its slots are valid.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pidail {

struct Rollout {
    int32_t steps = 0;
    int32_t copies = 0;
    int32_t obs_dim = 0;
    int32_t action_size = 0;  // values per stored action (discrete: 1, the index)

    // Per slot; the arrays of values per slot hold them one after another.
    std::vector<float> obs;           // normalised as the policy saw them (raw without normalisation)
    std::vector<float> raw_obs;       // as the env returned them
    std::vector<float> raw_next_obs;  // the env's next observation (the terminal one when the episode ended)
    std::vector<float> actions;       // the sampled action, before clipping to the bounds
    std::vector<double> log_probs;    // of the action under the policy that acted
    std::vector<double> values;       // V(obs) then
    std::vector<double> env_rewards;  // the env's rewards
    // What the update learns from: the env's rewards after collect(), which
    // a caller may replace (GAIL's learned reward) before update().
    std::vector<double> rewards;
    // gamma * V(next obs) for episodes cut off by the time limit (SB3 adds
    // this to the reward: the state is not terminal), else 0. Computed when
    // collecting, with the normalisation of then.
    std::vector<double> truncation_bootstrap;
    std::vector<uint8_t> terminated, truncated, valid;
    // Per copy: V of the observation after the last step (the bootstrap of
    // episodes still running at the rollout's end).
    std::vector<double> last_values;
    // Filled by the update.
    std::vector<double> advantages, returns;

    void resize(int32_t steps, int32_t copies, int32_t obs_dim, int32_t action_size);
    int64_t slots() const { return static_cast<int64_t>(steps) * copies; }
    int64_t valid_count() const;
    bool ended(int64_t slot) const {
        return terminated[static_cast<size_t>(slot)] != 0 || truncated[static_cast<size_t>(slot)] != 0;
    }
};

// GAE(lambda) for each copy backwards over the rollout: with
// delta_t = r_t + gamma V_{t+1} [not ended] - V_t, A_t = delta_t + gamma
// lambda [not ended] A_{t+1}; returns = A + V. `rewards` are per slot and
// already include any truncation bootstrap; V_{t+1} of the last step is
// last_values. Invalid slots get 0 and break the chain (they only ever
// follow an ended step).
void compute_gae(const Rollout& r, const std::vector<double>& rewards, double gamma, double lambda,
                 std::vector<double>& advantages, std::vector<double>& returns);

}  // namespace pidail
