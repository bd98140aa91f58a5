// What one SAC update reads, and where it comes from. The training loop
// stores the agent's transitions in a replay and asks a BatchSource for each
// batch, so a learner that is SAC with other batches — continuous SQIL,
// half demonstrations with reward 1 and half agent transitions with reward
// 0 — plugs in a source of its own and reuses the rest unchanged.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "core/random.hpp"

namespace pidail {

// One sample per column; actions in the squashed [-1, 1] range (the env's
// bounds mapped linearly onto it), as the critics read them.
template <class T>
struct BasicSacBatch {
    using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
    using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
    Matrix obs;                       // obs_dim x B
    Matrix actions;                   // A x B
    Vector rewards;                   // B
    Matrix next_obs;                  // obs_dim x B
    std::vector<uint8_t> terminated;  // B flags: 1 ends the episode (nothing bootstrapped); truncation is 0

    int64_t size() const { return obs.cols(); }
};

using SacBatch = BasicSacBatch<float>;

class BatchSource {
public:
    virtual ~BatchSource() = default;
    // Whether a batch of `size` can be drawn yet (the loop trains only
    // then, and after its warm-up).
    virtual bool ready(int32_t size) const = 0;
    // Fills `out` with `size` samples, every random choice from `rng`.
    virtual void sample(Rng& rng, int32_t size, SacBatch& out) = 0;
};

}  // namespace pidail
