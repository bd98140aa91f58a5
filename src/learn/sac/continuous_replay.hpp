// The agent's transitions for the continuous-action learners: a ring of
// `capacity` slots that overwrites its oldest transition when full, each
// slot an observation, an action (squashed to [-1, 1], as the critics read
// it), a reward, the next observation and whether the episode terminated
// there. Truncated episodes store terminated = 0, so their last transition
// bootstraps from the next observation like any other. (The discrete
// learners' ReplayBuffer also links transitions for n-step windows; SAC
// learns from one-step transitions and needs no links.)
#pragma once

#include <cstdint>
#include <vector>

#include "learn/sac/sac_batch.hpp"

namespace pidail {

class ContinuousReplay {
public:
    ContinuousReplay(int32_t obs_dim, int32_t action_dim, int64_t capacity);

    int32_t obs_dim() const { return obs_dim_; }
    int32_t action_dim() const { return action_dim_; }
    int64_t size() const { return size_; }
    int64_t capacity() const { return capacity_; }

    // Stores one transition in the oldest slot and returns that slot.
    int64_t add(const float* obs, const float* action, float reward, const float* next_obs, bool terminated);

    const float* obs(int64_t slot) const { return &obs_[static_cast<size_t>(slot * obs_dim_)]; }
    const float* action(int64_t slot) const { return &actions_[static_cast<size_t>(slot * action_dim_)]; }
    float reward(int64_t slot) const { return rewards_[static_cast<size_t>(slot)]; }
    const float* next_obs(int64_t slot) const { return &next_obs_[static_cast<size_t>(slot * obs_dim_)]; }
    bool terminated(int64_t slot) const { return terminated_[static_cast<size_t>(slot)] != 0; }

    // Writes slot `slot` into column `column` of `out` (sized by the caller).
    void gather(int64_t slot, Eigen::Index column, SacBatch& out) const;

private:
    int32_t obs_dim_;
    int32_t action_dim_;
    int64_t capacity_;
    int64_t size_ = 0;
    int64_t next_ = 0;  // ring position of the next add
    std::vector<float> obs_, actions_, rewards_, next_obs_;
    std::vector<uint8_t> terminated_;
};

// Batches drawn uniformly, with replacement, from a replay (SB3's
// ReplayBuffer.sample): plain SAC's source.
class UniformReplaySource final : public BatchSource {
public:
    explicit UniformReplaySource(const ContinuousReplay& replay) : replay_(replay) {}
    bool ready(int32_t) const override { return replay_.size() > 0; }
    void sample(Rng& rng, int32_t size, SacBatch& out) override;

private:
    const ContinuousReplay& replay_;
};

// Sizes `out` for `size` samples of `replay`'s dimensions.
void resize_batch(const ContinuousReplay& replay, int32_t size, SacBatch& out);

}  // namespace pidail
