// CartPole-v1 exactly as Gymnasium 1.x computes it: the same constants,
// float64 state updated by explicit Euler in the same operation order, the
// float32 observation, +1 per step (or Sutton and Barto's 0 / -1), the
// 500-step limit, and resets drawn from numpy's PCG64 stream, so that
// reset(seed) gives Gymnasium's initial state bit for bit.
#pragma once

#include <memory>

#include "env/env.hpp"
#include "env/numpy_random.hpp"

namespace pidail {

struct CartPoleOptions {
    bool sutton_barto_reward = false;
    int32_t max_episode_steps = 500;
};

class CartPole final : public Env {
public:
    explicit CartPole(const CartPoleOptions& options = {});

    // "sutton_barto_reward=0|1 max_episode_steps=N".
    static std::unique_ptr<Env> make(const char* options);

    // The float64 state (x, x_dot, theta, theta_dot).
    const double* physics() const { return state_; }

    // The vector env's fast path: steps copies [begin, end) of `envs` with
    // the already checked actions (one float index each), resetting those
    // flagged in needs_reset instead, exactly as stepping them one by one
    // would. Error(state) for a copy that was never reset. It repeats
    // VectorEnv::step's autoreset bookkeeping on purpose: the whole loop in
    // this file lets the physics inline, and a call per copy measured 10 %
    // slower (36 against 41 M steps/s on one thread).
    static void step_copies(CartPole* const* envs, int64_t begin, int64_t end, const float* actions, float* obs,
                            double* rewards, uint8_t* terminated, uint8_t* truncated, uint8_t* needs_reset);

protected:
    void reset_model(uint64_t seed, float* obs) override;
    StepResult step_model(const float* continuous, int32_t discrete, float* obs) override;
    size_t model_state_size() const override { return 4; }
    void model_state(double* out) const override;
    void set_model_state(const double* values, size_t len, int64_t elapsed, bool started) override;
    void check_running_state(const double* values, size_t len) const override;
    void draw(uint8_t* rgb, int32_t width, int32_t height) const override;

private:
    void observe(float* obs) const;
    StepResult physics_step(int32_t action, float* obs);

    CartPoleOptions options_;
    NumpyPcg64 rng_;
    double state_[4] = {0, 0, 0, 0};
};

}  // namespace pidail
