// Pendulum-v1 exactly as Gymnasium 1.x computes it: a torque-driven
// pendulum (m = l = 1, dt = 0.05, torque clipped to +-2, speed to +-8), the
// cost angle^2 + 0.1 speed^2 + 0.001 torque^2 as negative reward, the
// 200-step limit, and resets drawn from numpy's PCG64 stream. The torque is
// clipped as float32 and then used in float64, as NumPy 1.24 promotes it, so
// a seed and an action sequence give Gymnasium's states bit for bit.
#pragma once

#include <memory>

#include "env/env.hpp"
#include "env/numpy_random.hpp"

namespace pidail {

struct PendulumOptions {
    double g = 10.0;
    int32_t max_episode_steps = 200;
};

class Pendulum final : public Env {
public:
    explicit Pendulum(const PendulumOptions& options = {});

    // "g=G max_episode_steps=N".
    static std::unique_ptr<Env> make(const char* options);

    // The float64 state (theta, theta_dot); theta = 0 is upright.
    const double* physics() const { return state_; }

protected:
    void reset_model(uint64_t seed, float* obs) override;
    StepResult step_model(const float* continuous, int32_t discrete, float* obs) override;
    size_t model_state_size() const override { return 2; }
    void model_state(double* out) const override;
    void set_model_state(const double* values, size_t len, int64_t elapsed, bool started) override;
    void draw(uint8_t* rgb, int32_t width, int32_t height) const override;

private:
    void observe(float* obs) const;

    PendulumOptions options_;
    NumpyPcg64 rng_;
    double state_[2] = {0, 0};
};

}  // namespace pidail
