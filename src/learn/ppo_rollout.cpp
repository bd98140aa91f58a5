#include "learn/ppo_rollout.hpp"

namespace pidail {

void Rollout::resize(int32_t n_steps, int32_t n_copies, int32_t dim, int32_t action_values) {
    steps = n_steps;
    copies = n_copies;
    obs_dim = dim;
    action_size = action_values;
    const auto n = static_cast<size_t>(slots());
    obs.assign(n * static_cast<size_t>(dim), 0.0f);
    raw_obs.assign(n * static_cast<size_t>(dim), 0.0f);
    raw_next_obs.assign(n * static_cast<size_t>(dim), 0.0f);
    actions.assign(n * static_cast<size_t>(action_values), 0.0f);
    log_probs.assign(n, 0.0);
    values.assign(n, 0.0);
    env_rewards.assign(n, 0.0);
    rewards.assign(n, 0.0);
    truncation_bootstrap.assign(n, 0.0);
    terminated.assign(n, 0);
    truncated.assign(n, 0);
    valid.assign(n, 0);
    last_values.assign(static_cast<size_t>(n_copies), 0.0);
    advantages.assign(n, 0.0);
    returns.assign(n, 0.0);
}

int64_t Rollout::valid_count() const {
    int64_t n = 0;
    for (const uint8_t v : valid) n += v;
    return n;
}

void compute_gae(const Rollout& r, const std::vector<double>& rewards, double gamma, double lambda,
                 std::vector<double>& advantages, std::vector<double>& returns) {
    const auto n = static_cast<size_t>(r.slots());
    advantages.assign(n, 0.0);
    returns.assign(n, 0.0);
    const auto copies = static_cast<size_t>(r.copies);
    for (size_t i = 0; i < copies; ++i) {
        double gae = 0.0;
        for (int32_t t = r.steps - 1; t >= 0; --t) {
            const size_t s = static_cast<size_t>(t) * copies + i;
            if (r.valid[s] == 0) {
                gae = 0.0;
                continue;
            }
            const double not_ended = r.ended(static_cast<int64_t>(s)) ? 0.0 : 1.0;
            // A step that did not end an episode is followed by a valid one
            // (or by the rollout's end).
            const double next_value = t + 1 == r.steps ? r.last_values[i] : r.values[s + copies];
            const double delta = rewards[s] + gamma * next_value * not_ended - r.values[s];
            gae = delta + gamma * lambda * not_ended * gae;
            advantages[s] = gae;
            returns[s] = gae + r.values[s];
        }
    }
}

}  // namespace pidail
