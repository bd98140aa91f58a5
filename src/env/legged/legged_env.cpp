#include "env/legged/legged_env.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "env/legged/robot_specs.hpp"
#include "env/options.hpp"

namespace pidail::legged {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

int observation_dim(Task task, const LeggedOptions& o, const RobotSpec& spec) {
    const int skipped = !o.exclude_current_positions_from_observation ? 0 : (task == Task::ant ? 2 : 1);
    int dim = spec.nq() + spec.nv() - skipped;
    if (task == Task::ant && o.include_cfrc_ext_in_observation) dim += 6 * static_cast<int>(spec.bodies.size());
    return dim;
}

Space unbounded_box(int dim) {
    return Space::box(std::vector<float>(static_cast<size_t>(dim), -kInf),
                      std::vector<float>(static_cast<size_t>(dim), kInf));
}

Space unit_box(int dim) {
    return Space::box(std::vector<float>(static_cast<size_t>(dim), -1.0f),
                      std::vector<float>(static_cast<size_t>(dim), 1.0f));
}

RobotSpec robot_for(Task task, const LeggedOptions& o) {
    RobotSpec spec = task_robot(task);
    const double dt = spec.timestep * o.frame_skip;
    spec.frame_skip = o.physics_steps > 0 ? o.physics_steps : o.frame_skip;
    spec.timestep = dt / spec.frame_skip;
    return spec;
}

std::vector<std::string> info_keys(Task task) {
    switch (task) {
        case Task::hopper:
        case Task::walker2d:
            return {"x_position",  "z_distance_from_origin", "x_velocity", "reward_forward",
                    "reward_ctrl", "reward_survive"};
        case Task::half_cheetah: return {"x_position", "x_velocity", "reward_forward", "reward_ctrl"};
        case Task::ant:
            return {"x_position",     "y_position",  "distance_from_origin", "x_velocity",    "y_velocity",
                    "reward_forward", "reward_ctrl", "reward_contact",       "reward_survive"};
    }
    return {};
}

}  // namespace

const char* task_id(Task task) {
    switch (task) {
        case Task::hopper: return "HopperODE-v0";
        case Task::walker2d: return "Walker2dODE-v0";
        case Task::half_cheetah: return "HalfCheetahODE-v0";
        case Task::ant: return "AntODE-v0";
    }
    return "";
}

RobotSpec task_robot(Task task) {
    switch (task) {
        case Task::hopper: return hopper_spec();
        case Task::walker2d: return walker2d_spec();
        case Task::half_cheetah: return half_cheetah_spec();
        case Task::ant: return ant_spec();
    }
    return hopper_spec();
}

LeggedOptions default_options(Task task) {
    LeggedOptions o;
    switch (task) {
        case Task::hopper: break;  // the struct's defaults are Hopper-v5's
        case Task::walker2d:
            o.healthy_z_min = 0.8;
            o.healthy_z_max = 2.0;
            o.healthy_angle_min = -1.0;
            o.healthy_angle_max = 1.0;
            break;
        case Task::half_cheetah:
            o.ctrl_cost_weight = 0.1;
            o.reset_noise_scale = 0.1;
            o.frame_skip = 5;
            break;
        case Task::ant:
            o.ctrl_cost_weight = 0.5;
            o.healthy_z_min = 0.2;
            o.healthy_z_max = 1.0;
            o.reset_noise_scale = 0.1;
            o.frame_skip = 5;
            break;
    }
    return o;
}

std::unique_ptr<Env> LeggedEnv::make(Task task, const char* text) {
    std::vector<std::string> keys = {"forward_reward_weight",
                                     "ctrl_cost_weight",
                                     "reset_noise_scale",
                                     "exclude_current_positions_from_observation",
                                     "frame_skip",
                                     "physics_steps",
                                     "max_episode_steps"};
    if (task != Task::half_cheetah) {
        for (const char* k : {"healthy_reward", "terminate_when_unhealthy", "healthy_z_min", "healthy_z_max"}) {
            keys.emplace_back(k);
        }
    }
    if (task == Task::hopper || task == Task::walker2d) {
        keys.emplace_back("healthy_angle_min");
        keys.emplace_back("healthy_angle_max");
    }
    if (task == Task::hopper) {
        keys.emplace_back("healthy_state_min");
        keys.emplace_back("healthy_state_max");
    }
    if (task == Task::ant) {
        for (const char* k :
             {"contact_cost_weight", "contact_force_min", "contact_force_max", "include_cfrc_ext_in_observation"}) {
            keys.emplace_back(k);
        }
    }
    const EnvOptions e(text, task_id(task), keys);
    LeggedOptions o = default_options(task);
    constexpr double kBig = 1e300;
    o.forward_reward_weight = e.real("forward_reward_weight", o.forward_reward_weight, -kBig, kBig);
    o.ctrl_cost_weight = e.real("ctrl_cost_weight", o.ctrl_cost_weight, -kBig, kBig);
    o.healthy_reward = e.real("healthy_reward", o.healthy_reward, -kBig, kBig);
    o.contact_cost_weight = e.real("contact_cost_weight", o.contact_cost_weight, -kBig, kBig);
    o.terminate_when_unhealthy = e.flag("terminate_when_unhealthy", o.terminate_when_unhealthy);
    o.healthy_state_min = e.real("healthy_state_min", o.healthy_state_min, -kBig, kBig);
    o.healthy_state_max = e.real("healthy_state_max", o.healthy_state_max, -kBig, kBig);
    o.healthy_z_min = e.real("healthy_z_min", o.healthy_z_min, -kBig, kBig);
    o.healthy_z_max = e.real("healthy_z_max", o.healthy_z_max, -kBig, kBig);
    o.healthy_angle_min = e.real("healthy_angle_min", o.healthy_angle_min, -kBig, kBig);
    o.healthy_angle_max = e.real("healthy_angle_max", o.healthy_angle_max, -kBig, kBig);
    o.contact_force_min = e.real("contact_force_min", o.contact_force_min, -kBig, kBig);
    o.contact_force_max = e.real("contact_force_max", o.contact_force_max, -kBig, kBig);
    o.reset_noise_scale = e.real("reset_noise_scale", o.reset_noise_scale, 0.0, 1e3);
    o.exclude_current_positions_from_observation =
        e.flag("exclude_current_positions_from_observation", o.exclude_current_positions_from_observation);
    o.include_cfrc_ext_in_observation = e.flag("include_cfrc_ext_in_observation", o.include_cfrc_ext_in_observation);
    o.frame_skip = static_cast<int32_t>(e.integer("frame_skip", o.frame_skip, 1, 1000));
    o.physics_steps = static_cast<int32_t>(e.integer("physics_steps", o.physics_steps, 0, 1000));
    o.max_episode_steps = static_cast<int32_t>(e.integer("max_episode_steps", o.max_episode_steps, 0, INT32_MAX));
    const auto ordered = [&](const char* low, double lo, const char* high, double hi) {
        if (!(lo < hi)) {
            fail(ErrorKind::invalid_argument, "options: ", low, "=", lo, " must be below ", high, "=", hi);
        }
    };
    ordered("healthy_z_min", o.healthy_z_min, "healthy_z_max", o.healthy_z_max);
    ordered("healthy_angle_min", o.healthy_angle_min, "healthy_angle_max", o.healthy_angle_max);
    ordered("healthy_state_min", o.healthy_state_min, "healthy_state_max", o.healthy_state_max);
    ordered("contact_force_min", o.contact_force_min, "contact_force_max", o.contact_force_max);
    return std::make_unique<LeggedEnv>(task, o);
}

LeggedEnv::LeggedEnv(Task task, const LeggedOptions& options)
    : Env(unbounded_box(observation_dim(task, options, task_robot(task))),
          unit_box(static_cast<int>(task_robot(task).actuated_bodies.size())), options.max_episode_steps),
      task_(task),
      options_(options),
      robot_(robot_for(task, options)),
      info_names_(info_keys(task)),
      info_(info_names_.size(), 0.0) {
    dt_ = robot_.spec().timestep * robot_.spec().frame_skip;
    init_qpos_ = initial_qpos(robot_.spec());
    qpos_.resize(static_cast<size_t>(robot_.nq()));
    qvel_.resize(static_cast<size_t>(robot_.nv()));
    record_positions(init_qpos_.data());
}

void LeggedEnv::info(double* out) const {
    std::copy(info_.begin(), info_.end(), out);
}

void LeggedEnv::record_positions(const double* qpos) {
    std::fill(info_.begin(), info_.end(), 0.0);
    info_[0] = qpos[0];
    if (task_ == Task::hopper || task_ == Task::walker2d) info_[1] = qpos[1] - init_qpos_[1];
    if (task_ == Task::ant) {
        info_[1] = qpos[1];
        info_[2] = std::hypot(qpos[0], qpos[1]);
    }
}

void LeggedEnv::observe(const double* qpos, const double* qvel, float* obs) const {
    const int skipped = !options_.exclude_current_positions_from_observation ? 0 : (task_ == Task::ant ? 2 : 1);
    // Hopper and Walker2d clip velocities to +-10; the others do not.
    const bool clip = task_ == Task::hopper || task_ == Task::walker2d;
    size_t k = 0;
    for (int i = skipped; i < robot_.nq(); ++i) obs[k++] = static_cast<float>(qpos[i]);
    for (int i = 0; i < robot_.nv(); ++i) {
        obs[k++] = static_cast<float>(clip ? std::clamp(qvel[i], -10.0, 10.0) : qvel[i]);
    }
    if (task_ == Task::ant && options_.include_cfrc_ext_in_observation) {
        for (double f : robot_.contact_forces()) {
            obs[k++] = static_cast<float>(std::clamp(f, options_.contact_force_min, options_.contact_force_max));
        }
    }
}

bool LeggedEnv::healthy(const double* qpos, const double* qvel) const {
    const LeggedOptions& o = options_;
    switch (task_) {
        case Task::half_cheetah: return true;
        case Task::ant: {
            for (int i = 0; i < robot_.nq(); ++i) {
                if (!std::isfinite(qpos[i])) return false;
            }
            for (int i = 0; i < robot_.nv(); ++i) {
                if (!std::isfinite(qvel[i])) return false;
            }
            return o.healthy_z_min <= qpos[2] && qpos[2] <= o.healthy_z_max;
        }
        case Task::hopper: {
            // state_vector()[2:]: qpos past x and z, then every velocity.
            for (int i = 2; i < robot_.nq(); ++i) {
                if (!(o.healthy_state_min < qpos[i] && qpos[i] < o.healthy_state_max)) return false;
            }
            for (int i = 0; i < robot_.nv(); ++i) {
                if (!(o.healthy_state_min < qvel[i] && qvel[i] < o.healthy_state_max)) return false;
            }
            [[fallthrough]];
        }
        case Task::walker2d:
            return o.healthy_z_min < qpos[1] && qpos[1] < o.healthy_z_max && o.healthy_angle_min < qpos[2] &&
                   qpos[2] < o.healthy_angle_max;
    }
    return true;
}

double LeggedEnv::contact_cost() const {
    double sum = 0.0;
    for (double f : robot_.contact_forces()) {
        const double c = std::clamp(f, options_.contact_force_min, options_.contact_force_max);
        sum += c * c;
    }
    return options_.contact_cost_weight * sum;
}

void LeggedEnv::reset_model(uint64_t seed, float* obs) {
    if (seed != kSeedNone) rng_ = NumpyPcg64(seed);
    // v5's reset_model: qpos0 + U(-s, s) for every position; velocities
    // U(-s, s) (Hopper, Walker2d) or s * N(0, 1) (HalfCheetah, Ant).
    const double s = options_.reset_noise_scale;
    for (int i = 0; i < robot_.nq(); ++i) qpos_[i] = init_qpos_[i] + rng_.uniform(-s, s);
    const bool gaussian = task_ == Task::half_cheetah || task_ == Task::ant;
    for (int i = 0; i < robot_.nv(); ++i) qvel_[i] = gaussian ? s * rng_.standard_normal() : rng_.uniform(-s, s);
    robot_.set_qpos_qvel(qpos_.data(), qvel_.data());
    // Gymnasium observes qpos as it was set (Ant's quaternion not yet
    // normalised by a step).
    observe(qpos_.data(), qvel_.data(), obs);
    record_positions(qpos_.data());
}

StepResult LeggedEnv::step_model(const float* action, int32_t /*discrete*/, float* obs) {
    robot_.qpos(qpos_.data());
    const double x_before = qpos_[0];
    const double y_before = qpos_[1];
    robot_.step(action);
    robot_.qpos(qpos_.data());
    robot_.qvel(qvel_.data());
    const double x_velocity = (qpos_[0] - x_before) / dt_;
    double control = 0.0;
    for (int i = 0; i < robot_.action_dim(); ++i)
        control += static_cast<double>(action[i]) * static_cast<double>(action[i]);
    const double ctrl_cost = options_.ctrl_cost_weight * control;
    const double forward = options_.forward_reward_weight * x_velocity;
    const bool is_healthy = healthy(qpos_.data(), qvel_.data());
    const double survive = task_ == Task::half_cheetah ? 0.0 : (is_healthy ? options_.healthy_reward : 0.0);
    StepResult r;
    record_positions(qpos_.data());
    switch (task_) {
        case Task::hopper:
        case Task::walker2d:
            info_[2] = x_velocity;
            info_[3] = forward;
            info_[4] = -ctrl_cost;
            info_[5] = survive;
            r.reward = forward + survive - ctrl_cost;
            break;
        case Task::half_cheetah:
            info_[1] = x_velocity;
            info_[2] = forward;
            info_[3] = -ctrl_cost;
            r.reward = forward - ctrl_cost;
            break;
        case Task::ant: {
            const double contact = contact_cost();
            info_[3] = x_velocity;
            info_[4] = (qpos_[1] - y_before) / dt_;
            info_[5] = forward;
            info_[6] = -ctrl_cost;
            info_[7] = -contact;
            info_[8] = survive;
            r.reward = forward + survive - (ctrl_cost + contact);
            break;
        }
    }
    r.terminated = task_ != Task::half_cheetah && options_.terminate_when_unhealthy && !is_healthy;
    observe(qpos_.data(), qvel_.data(), obs);
    return r;
}

size_t LeggedEnv::model_state_size() const {
    return static_cast<size_t>(robot_.nq()) + static_cast<size_t>(robot_.nv()) + robot_.exact_state_size();
}

void LeggedEnv::model_state(double* out) const {
    robot_.qpos(out);
    robot_.qvel(out + robot_.nq());
    robot_.exact_state(out + robot_.nq() + robot_.nv());
}

void LeggedEnv::set_model_state(const double* values, size_t len, int64_t /*elapsed*/, bool /*started*/) {
    const size_t short_len = static_cast<size_t>(robot_.nq()) + static_cast<size_t>(robot_.nv());
    const size_t full_len = short_len + robot_.exact_state_size();
    if (len != short_len && len != full_len) {
        fail(ErrorKind::shape, "len is ", len + 2, " but the state of ", task_id(task_), " has ", full_len + 2,
             " values (or ", short_len + 2, ": the step count, the phase, qpos and qvel)");
    }
    check_state_values(values, len, short_len);
    if (len == full_len) {
        robot_.set_exact_state(values + short_len);
    } else {
        robot_.set_qpos_qvel(values, values + robot_.nq());
    }
    // The info's positions from the bodies, which a full state sets (its
    // qpos part is what get_state reports, not an input).
    robot_.qpos(qpos_.data());
    record_positions(qpos_.data());
}

void LeggedEnv::check_state_values(const double* values, size_t len, size_t short_len) const {
    // Indices in messages count the whole state: the model's start at 2.
    const auto refuse = [&](size_t i, const char* what, double limit) {
        fail(ErrorKind::invalid_argument, "state[", i + 2, "] is ", values[i], "; ", what, " must lie within +-",
             limit);
    };
    const auto bounded = [&](size_t i, const char* what, double limit) {
        if (!std::isfinite(values[i])) fail(ErrorKind::invalid_argument, "state[", i + 2, "] is ", values[i]);
        if (std::abs(values[i]) > limit) refuse(i, what, limit);
    };
    // A quaternion ODE can normalise: its norm between 1e-6 and 1e6.
    const auto quaternion = [&](size_t at) {
        for (size_t k = at; k < at + 4; ++k) bounded(k, "a quaternion's components", 1e6);
        const double n = std::hypot(std::hypot(values[at], values[at + 1]), std::hypot(values[at + 2], values[at + 3]));
        if (!(n >= 1e-6)) {
            fail(ErrorKind::invalid_argument, "state[", at + 2, " .. ", at + 5, "] is a quaternion of norm ", n,
                 "; it must be at least 1e-6");
        }
    };
    const auto nq = static_cast<size_t>(robot_.nq());
    const auto nv = static_cast<size_t>(robot_.nv());
    const bool planar = robot_.spec().root == RootKind::planar;
    for (size_t i = 0; i < nq; ++i) bounded(i, "positions and angles", OdeRobot::kMaxPosition);
    if (!planar) quaternion(3);
    const size_t linear = planar ? 2 : 3;  // the root's linear velocities come first
    for (size_t i = 0; i < nv; ++i) {
        if (i < linear) {
            bounded(nq + i, "linear velocities", OdeRobot::kMaxLinearSpeed);
        } else {
            bounded(nq + i, "angular velocities", OdeRobot::kMaxAngularSpeed);
        }
    }
    if (len == short_len) return;
    // ODE's body states: position, quaternion, linear and angular velocity
    // per body, then the root's unwrapped angle.
    for (size_t at = short_len; at + 13 <= len; at += 13) {
        for (size_t k = at; k < at + 3; ++k) bounded(k, "body positions", OdeRobot::kMaxPosition);
        quaternion(at + 3);
        for (size_t k = at + 7; k < at + 10; ++k) bounded(k, "body velocities", OdeRobot::kMaxLinearSpeed);
        for (size_t k = at + 10; k < at + 13; ++k) bounded(k, "body spins", OdeRobot::kMaxAngularSpeed);
    }
    bounded(len - 1, "the root angle", OdeRobot::kMaxPosition);
}

}  // namespace pidail::legged
