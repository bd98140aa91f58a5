#include "learn/sac/continuous_replay.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace pidail {

ContinuousReplay::ContinuousReplay(int32_t obs_dim, int32_t action_dim, int64_t capacity)
    : obs_dim_(obs_dim), action_dim_(action_dim), capacity_(capacity) {
    if (obs_dim < 1 || action_dim < 1 || capacity < 1) {
        fail(ErrorKind::internal, "continuous replay: ", obs_dim, " observation values, ", action_dim,
             " action values, capacity ", capacity);
    }
    const auto n = static_cast<size_t>(capacity);
    obs_.resize(n * static_cast<size_t>(obs_dim));
    next_obs_.resize(n * static_cast<size_t>(obs_dim));
    actions_.resize(n * static_cast<size_t>(action_dim));
    rewards_.resize(n);
    terminated_.resize(n);
}

int64_t ContinuousReplay::add(const float* obs, const float* action, float reward, const float* next_obs,
                              bool terminated) {
    const int64_t slot = next_;
    const auto k = static_cast<size_t>(slot);
    const auto d = static_cast<size_t>(obs_dim_);
    const auto a = static_cast<size_t>(action_dim_);
    std::copy(obs, obs + d, obs_.begin() + static_cast<std::ptrdiff_t>(k * d));
    std::copy(next_obs, next_obs + d, next_obs_.begin() + static_cast<std::ptrdiff_t>(k * d));
    std::copy(action, action + a, actions_.begin() + static_cast<std::ptrdiff_t>(k * a));
    rewards_[k] = reward;
    terminated_[k] = terminated ? 1 : 0;
    next_ = (next_ + 1) % capacity_;
    size_ = std::min(size_ + 1, capacity_);
    return slot;
}

void ContinuousReplay::gather(int64_t slot, Eigen::Index column, SacBatch& out) const {
    std::copy(obs(slot), obs(slot) + obs_dim_, out.obs.col(column).data());
    std::copy(next_obs(slot), next_obs(slot) + obs_dim_, out.next_obs.col(column).data());
    std::copy(action(slot), action(slot) + action_dim_, out.actions.col(column).data());
    out.rewards(column) = reward(slot);
    out.terminated[static_cast<size_t>(column)] = terminated(slot) ? 1 : 0;
}

void resize_batch(const ContinuousReplay& replay, int32_t size, SacBatch& out) {
    out.obs.resize(replay.obs_dim(), size);
    out.next_obs.resize(replay.obs_dim(), size);
    out.actions.resize(replay.action_dim(), size);
    out.rewards.resize(size);
    out.terminated.resize(static_cast<size_t>(size));
}

void UniformReplaySource::sample(Rng& rng, int32_t size, SacBatch& out) {
    resize_batch(replay_, size, out);
    const auto n = static_cast<uint64_t>(replay_.size());
    for (int32_t j = 0; j < size; ++j) replay_.gather(static_cast<int64_t>(rng.below(n)), j, out);
}

}  // namespace pidail
