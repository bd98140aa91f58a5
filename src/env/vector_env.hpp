// n environments stepped together, in parallel, each resetting itself when
// its episode ends (Gymnasium 1.x's "next step" autoreset: the call after
// the one that ended an episode resets that copy instead of stepping it).
// Copies are split into fixed blocks of the thread pool, and every copy
// only ever touches its own slots of the outputs, so the results equal
// stepping the copies one by one, whatever the thread count.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/thread_pool.hpp"
#include "env/env.hpp"

namespace pidail {

class VectorEnv {
public:
    VectorEnv(std::vector<std::unique_ptr<Env>> envs, int32_t threads);

    int32_t size() const { return static_cast<int32_t>(envs_.size()); }
    const Env& env(int32_t i) const { return *envs_[static_cast<size_t>(i)]; }

    // Copy i gets seed + i (kSeedNone: every copy continues its stream).
    void reset(uint64_t seed, float* obs);

    // actions: size() x the action space's size; obs: size() x obs_dim.
    // Error(state) before the first reset.
    void step(const float* actions, float* obs, double* rewards, uint8_t* terminated, uint8_t* truncated);

private:
    std::vector<std::unique_ptr<Env>> envs_;
    std::vector<uint8_t> needs_reset_;
    ThreadPool pool_;
    bool was_reset_ = false;
};

}  // namespace pidail
