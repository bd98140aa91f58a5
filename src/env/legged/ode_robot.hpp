// A RobotSpec simulated in ODE: bodies, collision shapes on a floor plane,
// hinges with their limits, and the joint terms MuJoCo has and ODE does not
// (damping, armature, stiffness), stepped frame_skip times per action.
//
// Frames. Specs and everything this class returns are in MuJoCo's frame
// (z up). ODE runs with y up, so that the planar robots' x-z plane is ODE's
// x-y plane, where ODE's Plane-2D joint holds a body: a MuJoCo vector v is
// the ODE vector M v with M = (x, z, -y). Each ODE body's orientation is M
// times its MuJoCo orientation, so body-local coordinates are the same in
// both. Welded MuJoCo bodies (Ant's leg roots) share their parent's ODE body.
//
// Joint terms. MuJoCo adds armature a to the joint's inertia, damping c and
// a spring k towards q = 0; ODE has none of them. Per hinge, a one-axis
// angular motor applies them implicitly in each step h: the torque
//   -a (qdot' - qdot) / h - c qdot' - k (q + h qdot')
// on the new rate qdot' is a motor driving qdot' towards
//   v = (a qdot / h - k q) / (a / h + c + k h)
// with softness CFM = 1 / (a / h + c + k h). That is the backward-Euler
// update of (I + a) qddot = tau - c qdot - k q, stable for any step.
#pragma once

#include <Eigen/Core>

#include <memory>
#include <vector>

#include "env/legged/kinematics.hpp"
#include "env/legged/robot_spec.hpp"

namespace pidail::legged {

// A MuJoCo body's mass properties: mass, centre of mass in the body's frame,
// inertia about that centre in the body's frame.
struct MassProperties {
    double mass = 0.0;
    Vec3 centre = Vec3::Zero();
    Mat3 inertia = Mat3::Zero();
};

class OdeRobot {
public:
    // Beyond these the simulation has blown up, whatever the robot does;
    // states set from outside must keep within them too (and positions
    // within kMaxPosition), so that ODE never sees values it cannot take.
    static constexpr double kMaxLinearSpeed = 1e3;   // m/s
    static constexpr double kMaxAngularSpeed = 1e4;  // rad/s
    static constexpr double kMaxPosition = 1e6;      // m, and rad for angles

    explicit OdeRobot(RobotSpec spec);
    ~OdeRobot();
    OdeRobot(const OdeRobot&) = delete;
    OdeRobot& operator=(const OdeRobot&) = delete;

    const RobotSpec& spec() const { return spec_; }
    int nq() const { return nq_; }
    int nv() const { return nv_; }
    int action_dim() const { return static_cast<int>(spec_.actuated_bodies.size()); }

    // Places the bodies from generalised coordinates (the caller checks
    // them: finite, within the limits above, a free root's quaternion of
    // norm 1e-6 .. 1e6).
    void set_qpos_qvel(const double* qpos, const double* qvel);
    void qpos(double* out) const;
    void qvel(double* out) const;

    // The simulator's own state, which qpos/qvel do not pin down bit for bit
    // (bodies carry tiny constraint errors): per ODE body its position,
    // quaternion, linear and angular velocity, then the unwrapped root angle.
    size_t exact_state_size() const;
    void exact_state(double* out) const;
    void set_exact_state(const double* values);

    // One environment step: frame_skip physics steps with each actuated
    // hinge driven by gear * clamp(action, -1, 1). Error(numeric) when the
    // simulation leaves finite, bounded values (or ODE fails); the robot is
    // then unusable until the next set_qpos_qvel or set_exact_state (which
    // rebuild the world if ODE failed inside it).
    void step(const float* action);

    // Every MuJoCo body's frame and motion now.
    std::vector<BodyMotion> bodies() const;
    // MuJoCo's cfrc_ext after the last step: per body (spec order), the
    // floor's contact force on it as (torque, force), the torque about the
    // robot's centre of mass.
    const std::vector<double>& contact_forces() const { return contact_forces_; }
    const std::vector<MassProperties>& body_masses() const { return masses_; }
    double total_mass() const { return total_mass_; }
    // The world position of the robot's centre of mass.
    Vec3 centre_of_mass() const;
    // The root's velocity and the largest body speeds now (for the
    // divergence check and tests).
    double max_linear_speed() const;
    double max_angular_speed() const;

private:
    struct Ode;  // the ODE objects
    void build();
    void substep(const double* torques, bool record_contacts);
    void update_joint_motors();
    void collide(bool record_contacts);
    void hold_in_plane();
    void check_finite_and_bounded() const;
    void track_root_angle();
    void recover();

    RobotSpec spec_;
    int nq_ = 0;
    int nv_ = 0;
    std::vector<MassProperties> masses_;
    double total_mass_ = 0.0;
    std::unique_ptr<Ode> ode_;
    std::vector<double> contact_forces_;
    double root_angle_ = 0.0;  // planar roots: rooty, unwrapped
    bool poisoned_ = false;    // ODE threw out of a step: its world is mid-step
};

}  // namespace pidail::legged
