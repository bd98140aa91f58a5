// LunarLander-v3 (discrete, or continuous with continuous=1) as Gymnasium
// 1.x builds it, on Debian's Box2D 2.4: the same constants, terrain,
// lander, legs and joints, engine impulses with their random dispersion,
// wind and turbulence, observation scaling, reward shaping, fuel costs and
// termination rules, and the same draws from numpy's PCG64 stream in the
// same order, so a seed gives Gymnasium's terrain and initial push.
// Gymnasium pins Box2D 2.3, which rounds differently in places: episodes
// agree closely at first and then drift apart (docs/environments.md).
// The flame particles are visual only in Gymnasium and left out here.
#pragma once

#include <memory>
#include <vector>

#include "env/env.hpp"
#include "env/numpy_random.hpp"

namespace pidail {

struct LunarLanderOptions {
    bool continuous = false;
    double gravity = -10.0;  // -12 < gravity < 0
    bool enable_wind = false;
    double wind_power = 15.0;       // 0 .. 20
    double turbulence_power = 1.5;  // 0 .. 2
    int32_t max_episode_steps = 1000;
};

class LunarLander final : public Env {
public:
    explicit LunarLander(const LunarLanderOptions& options = {});
    ~LunarLander() override;

    // "continuous=0|1 gravity=G enable_wind=0|1 wind_power=P
    // turbulence_power=T max_episode_steps=N".
    static std::unique_ptr<Env> make(const char* options);

    const LunarLanderOptions& options() const { return options_; }
    double step_seconds() const override { return 1e-5; }

protected:
    void reset_model(uint64_t seed, float* obs) override;
    StepResult step_model(const float* continuous, int32_t discrete, float* obs) override;
    // Box2D's world keeps solver caches (contact and joint warm starts) that
    // cannot be written back, so the state is how the episode came about:
    // the random stream as it was before the reset (its 128-bit state and
    // increment as 32-bit halves, the buffered half-word), whether a reset
    // happened, and every action since. Restoring replays the episode into
    // a fresh world (at most max_episode_steps steps, ~10 us each), which
    // gives the same world bit for bit.
    size_t model_state_size() const override;
    void model_state(double* out) const override;
    void set_model_state(const double* values, size_t len, int64_t elapsed, bool started) override;
    void draw(uint8_t* rgb, int32_t width, int32_t height) const override;

private:
    struct World;  // the Box2D objects, rebuilt every reset

    // One Gymnasium step: engines from (main, lateral) throttle, world step,
    // observation, shaped reward.
    StepResult physics_step(double main, double lateral, bool continuous_action, float* obs);

    LunarLanderOptions options_;
    NumpyPcg64 rng_;
    std::unique_ptr<World> world_;
    NumpyPcg64::State episode_start_;  // the stream before the last reset
    std::vector<float> actions_;       // every action since, as stepped
    bool started_ = false;
};

}  // namespace pidail
