// Transitions for the value learners (DQN, DQfD, SQIL), in two regions:
// the demonstrations, stored once and never overwritten (slots 0 .. D-1),
// and the agent's own experience, a ring that overwrites its oldest
// transition when full (slots D .. D+C-1).
//
// Each slot knows the slot of the transition that follows it in time, or
// none: after the episode's last step, across a gap that pruning left (the
// next stored step is not step + 1), and for the newest agent transition.
// n-step returns walk these links, so a window never crosses an episode
// boundary or a gap, and never runs into newer data a ring lap wrote.
#pragma once

#include <cstdint>
#include <vector>

#include "data/dataset.hpp"

namespace pidail {

// An n-step window from one slot: the discounted reward sum of its `steps`
// transitions (1 .. n), whether the last one ended the episode (then
// nothing is bootstrapped), and the slot whose next observation the
// bootstrap reads.
struct NStepWindow {
    double reward_sum = 0.0;
    int32_t steps = 0;
    bool terminal = false;
    int64_t last = 0;
};

class ReplayBuffer {
public:
    static constexpr int64_t kNone = -1;

    // Discrete-action demonstrations (may be empty) and room for
    // `agent_capacity` agent transitions (>= 1).
    ReplayBuffer(const Dataset* demos, int32_t obs_dim, int64_t agent_capacity);

    int32_t obs_dim() const { return obs_dim_; }
    int64_t demo_count() const { return demo_count_; }
    int64_t agent_count() const { return agent_count_; }
    int64_t agent_capacity() const { return agent_capacity_; }
    // Slots in use: the demonstrations, then the agent's.
    int64_t size() const { return demo_count_ + agent_count_; }
    int64_t capacity() const { return demo_count_ + agent_capacity_; }
    bool is_demo(int64_t slot) const { return slot < demo_count_; }

    // Stores one agent transition and returns its slot. `previous` is the
    // slot of the transition this one follows in the same episode (what
    // the last add returned), or kNone at an episode's first step; an
    // episode ends when `terminated` or `truncated`.
    int64_t add(const float* obs, int32_t action, float reward, const float* next_obs, bool terminated,
                int64_t previous);

    const float* obs(int64_t slot) const { return &obs_[static_cast<size_t>(slot * obs_dim_)]; }
    const float* next_obs(int64_t slot) const { return &next_obs_[static_cast<size_t>(slot * obs_dim_)]; }
    int32_t action(int64_t slot) const { return actions_[static_cast<size_t>(slot)]; }
    float reward(int64_t slot) const { return rewards_[static_cast<size_t>(slot)]; }
    bool terminated(int64_t slot) const { return terminated_[static_cast<size_t>(slot)] != 0; }
    int64_t successor(int64_t slot) const { return successor_[static_cast<size_t>(slot)]; }

    // The window of up to n transitions starting at `slot`.
    NStepWindow window(int64_t slot, int32_t n, double gamma) const;

private:
    int32_t obs_dim_ = 0;
    int64_t demo_count_ = 0;
    int64_t agent_capacity_ = 0;
    int64_t agent_count_ = 0;
    int64_t next_agent_ = 0;  // ring position of the next add
    std::vector<float> obs_, next_obs_, rewards_;
    std::vector<int32_t> actions_;
    std::vector<uint8_t> terminated_;
    std::vector<int64_t> successor_;
    std::vector<int64_t> predecessor_;
};

}  // namespace pidail
