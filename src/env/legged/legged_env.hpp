// Gymnasium's v5 locomotion tasks (Hopper, Walker2d, HalfCheetah, Ant) on
// the ODE robots: v5's observation layouts, reward terms and weights, health
// conditions, reset noise from numpy's seeded stream, the 1000-step limit,
// and the info values (reward breakdown, positions, velocities) by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "env/env.hpp"
#include "env/legged/ode_robot.hpp"
#include "env/numpy_random.hpp"

namespace pidail::legged {

enum class Task { hopper, walker2d, half_cheetah, ant };

// v5's keyword arguments. Ranges are open (strict) for Hopper and Walker2d
// and closed for Ant, as v5 compares them.
struct LeggedOptions {
    double forward_reward_weight = 1.0;
    double ctrl_cost_weight = 1e-3;
    double healthy_reward = 1.0;
    double contact_cost_weight = 5e-4;  // Ant
    bool terminate_when_unhealthy = true;
    double healthy_state_min = -100.0;  // Hopper: every state value past qpos[1]
    double healthy_state_max = 100.0;
    double healthy_z_min = 0.7;
    double healthy_z_max = 1e300;  // v5's inf
    double healthy_angle_min = -0.2;
    double healthy_angle_max = 0.2;
    double contact_force_min = -1.0;  // Ant: cfrc_ext is clipped to this range
    double contact_force_max = 1.0;
    double reset_noise_scale = 5e-3;
    bool exclude_current_positions_from_observation = true;
    // Ant: v5's 78 clipped contact forces after the 27 values. Off by
    // default (v4's layout, 27 values); v5 defaults to on (105).
    bool include_cfrc_ext_in_observation = false;
    int32_t frame_skip = 4;
    // Physics steps per environment step (0: frame_skip, MuJoCo's). Fewer
    // steps of the same total dt trade accuracy for speed (docs/environments.md).
    int32_t physics_steps = 0;
    int32_t max_episode_steps = 1000;
};

// v5's defaults for the task.
LeggedOptions default_options(Task task);
const char* task_id(Task task);
RobotSpec task_robot(Task task);

class LeggedEnv final : public Env {
public:
    LeggedEnv(Task task, const LeggedOptions& options);

    // "key=value ..." with every LeggedOptions field as a key (the task's
    // own: Hopper has no contact keys), checked and named in errors.
    static std::unique_ptr<Env> make(Task task, const char* options);

    Task task() const { return task_; }
    const LeggedOptions& options() const { return options_; }
    const OdeRobot& robot() const { return robot_; }
    // A few microseconds per physics step (benchmarks: 4.5 for Hopper, 13
    // for HalfCheetah).
    double step_seconds() const override { return 5e-6 * robot_.spec().frame_skip; }

    // Gymnasium's info keys for the task, and their values after the last
    // reset or step (a reset sets the step-only ones, the velocities and
    // reward terms, to 0).
    const std::vector<std::string>& info_names() const override { return info_names_; }
    void info(double* out) const override;

protected:
    void reset_model(uint64_t seed, float* obs) override;
    StepResult step_model(const float* continuous, int32_t discrete, float* obs) override;
    // qpos (nq), qvel (nv), then the simulator's exact state. set_state
    // takes that whole length, which restores the world bit for bit, or just
    // qpos and qvel, which places the bodies by forward kinematics (as
    // MuJoCo's set_state does).
    size_t model_state_size() const override;
    void model_state(double* out) const override;
    void set_model_state(const double* values, size_t len, int64_t elapsed, bool started) override;
    void draw(uint8_t* rgb, int32_t width, int32_t height) const override;

private:
    bool healthy(const double* qpos, const double* qvel) const;
    void observe(const double* qpos, const double* qvel, float* obs) const;
    void record_positions(const double* qpos);
    double contact_cost() const;
    // Error(invalid_argument) naming the index for a value the simulation
    // could not take (non-finite, beyond OdeRobot's limits, a quaternion
    // ODE cannot normalise); `len` is the short or the full form.
    void check_state_values(const double* values, size_t len, size_t short_len) const;

    Task task_;
    LeggedOptions options_;
    OdeRobot robot_;
    NumpyPcg64 rng_;
    double dt_ = 0.0;
    std::vector<double> init_qpos_;
    std::vector<double> qpos_, qvel_;  // scratch
    std::vector<std::string> info_names_;
    std::vector<double> info_;
};

}  // namespace pidail::legged
