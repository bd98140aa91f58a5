#include "learn/replay_buffer.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace pidail {

ReplayBuffer::ReplayBuffer(const Dataset* demos, int32_t obs_dim, int64_t agent_capacity)
    : obs_dim_(obs_dim), agent_capacity_(agent_capacity) {
    if (agent_capacity < 1) fail(ErrorKind::invalid_argument, "a replay buffer needs room for agent transitions");
    if (demos != nullptr) {
        if (demos->shape().kind != ActionKind::discrete || demos->shape().obs_dim != obs_dim) {
            fail(ErrorKind::internal, "replay buffer: demonstrations of another shape");
        }
        demo_count_ = demos->size();
    }
    const auto slots = static_cast<size_t>(demo_count_ + agent_capacity_);
    const auto d = static_cast<size_t>(obs_dim);
    obs_.resize(slots * d);
    next_obs_.resize(slots * d);
    rewards_.resize(slots);
    actions_.resize(slots);
    terminated_.resize(slots);
    successor_.assign(slots, kNone);
    predecessor_.assign(slots, kNone);
    if (demos == nullptr) return;
    const DatasetColumns& c = demos->columns();
    std::copy(c.obs.begin(), c.obs.end(), obs_.begin());
    std::copy(c.next_obs.begin(), c.next_obs.end(), next_obs_.begin());
    std::copy(c.rewards.begin(), c.rewards.end(), rewards_.begin());
    std::copy(c.discrete_actions.begin(), c.discrete_actions.end(), actions_.begin());
    std::copy(c.terminated.begin(), c.terminated.end(), terminated_.begin());
    for (int64_t i = 0; i + 1 < demo_count_; ++i) {
        const auto k = static_cast<size_t>(i);
        // The next row continues this one only within the episode and
        // without a gap (pruning removes rows, leaving steps missing).
        const bool ends = c.terminated[k] != 0 || c.truncated[k] != 0;
        if (!ends && c.episode[k + 1] == c.episode[k] && c.step[k + 1] == c.step[k] + 1) {
            successor_[k] = i + 1;
            predecessor_[k + 1] = i;
        }
    }
}

int64_t ReplayBuffer::add(const float* obs, int32_t action, float reward, const float* next_obs, bool terminated,
                          int64_t previous) {
    const int64_t slot = demo_count_ + next_agent_;
    const auto k = static_cast<size_t>(slot);
    const auto d = static_cast<size_t>(obs_dim_);
    std::copy(obs, obs + d, obs_.begin() + static_cast<std::ptrdiff_t>(k * d));
    std::copy(next_obs, next_obs + d, next_obs_.begin() + static_cast<std::ptrdiff_t>(k * d));
    actions_[k] = action;
    rewards_[k] = reward;
    terminated_[k] = terminated ? 1 : 0;
    // Unlink what the slot held: the old transition's predecessor must not
    // lead into the new one (at the ring's wrap, or with several streams,
    // it can still be in the buffer), nor its successor back to it.
    const int64_t old_pred = predecessor_[k];
    if (old_pred != kNone && successor_[static_cast<size_t>(old_pred)] == slot) {
        successor_[static_cast<size_t>(old_pred)] = kNone;
    }
    const int64_t old_succ = successor_[k];
    if (old_succ != kNone && predecessor_[static_cast<size_t>(old_succ)] == slot) {
        predecessor_[static_cast<size_t>(old_succ)] = kNone;
    }
    successor_[k] = kNone;
    predecessor_[k] = kNone;
    if (previous != kNone && previous != slot) {
        successor_[static_cast<size_t>(previous)] = slot;
        predecessor_[k] = previous;
    }
    next_agent_ = (next_agent_ + 1) % agent_capacity_;
    agent_count_ = std::min(agent_count_ + 1, agent_capacity_);
    return slot;
}

NStepWindow ReplayBuffer::window(int64_t slot, int32_t n, double gamma) const {
    NStepWindow w;
    double discount = 1.0;
    int64_t at = slot;
    for (int32_t i = 0; i < n; ++i) {
        w.reward_sum += discount * static_cast<double>(rewards_[static_cast<size_t>(at)]);
        discount *= gamma;
        w.steps = i + 1;
        w.last = at;
        if (terminated_[static_cast<size_t>(at)] != 0) {
            w.terminal = true;
            break;
        }
        const int64_t next = successor_[static_cast<size_t>(at)];
        if (next == kNone) break;
        at = next;
    }
    return w;
}

}  // namespace pidail
