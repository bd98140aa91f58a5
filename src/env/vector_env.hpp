// n environments stepped together, in parallel, each resetting itself when
// its episode ends (Gymnasium 1.x's "next step" autoreset: the call after
// the one that ended an episode resets that copy instead of stepping it).
// Each thread steps a contiguous share of the copies (a spinning pool: a
// vector env is stepped every few microseconds), and every copy only ever
// touches its own slots of the outputs, so the results equal stepping the
// copies one by one, whatever the thread count.
#pragma once

#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <vector>

#include "core/spin_pool.hpp"
#include "env/cartpole.hpp"
#include "env/env.hpp"

namespace pidail {

class VectorEnv {
public:
    VectorEnv(std::vector<std::unique_ptr<Env>> envs, int32_t threads);

    int32_t size() const { return static_cast<int32_t>(envs_.size()); }
    // The threads that step the copies (at most the requested count; fewer
    // when the copies are too cheap to share).
    int32_t threads() const { return pool_.size(); }
    const Env& env(int32_t i) const { return *envs_[static_cast<size_t>(i)]; }

    // Copy i gets seed + i (kSeedNone: every copy continues its stream).
    void reset(uint64_t seed, float* obs);

    // actions: size() x the action space's size; obs: size() x obs_dim.
    // Error(state) before the first reset. When copies fail (a diverging
    // simulation: Error(numeric)), every other copy still steps; the failed
    // ones read as truncated with reward 0 (their observation slots as they
    // were) and reset on the next call, and the error names the first of
    // them, whatever the thread count.
    void step(const float* actions, float* obs, double* rewards, uint8_t* terminated, uint8_t* truncated);

private:
    void report_failures(double* rewards, uint8_t* terminated, uint8_t* truncated);

    std::vector<std::unique_ptr<Env>> envs_;
    std::vector<std::exception_ptr> failures_;  // per copy, during a step
    std::vector<CartPole*> cartpoles_;          // all the copies when they are CartPoles: the fast path
    std::vector<uint8_t> needs_reset_;
    SpinPool pool_;
    // body(begin, end) for each thread's contiguous share of the copies.
    template <class Body>
    void for_each_share(const Body& body) {
        const auto n = static_cast<int64_t>(envs_.size());
        const int64_t parts = pool_.size();
        pool_.run([&](int part) { body(n * part / parts, n * (part + 1) / parts); });
    }
    // body(i) for every copy, each thread a contiguous share.
    template <class Body>
    void for_each_copy(const Body& body) {
        for_each_share([&](int64_t begin, int64_t end) {
            for (int64_t i = begin; i < end; ++i) body(i);
        });
    }
    bool was_reset_ = false;
};

}  // namespace pidail
