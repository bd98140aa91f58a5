// Generalised coordinates (MuJoCo's qpos/qvel) to and from the poses and
// velocities of a robot's bodies, in MuJoCo's frame. set_state places the
// simulated bodies with forward(); the observation reads joint angles back
// with hinge_angle().
#pragma once

#include <Eigen/Core>

#include <vector>

#include "env/legged/robot_spec.hpp"

namespace pidail::legged {

using Mat3 = Eigen::Matrix3d;

// A body's frame and motion: its origin, orientation, and the velocities of
// its origin (linear) and of the body (angular), all in the world frame.
struct BodyMotion {
    Vec3 origin = Vec3::Zero();
    Mat3 rotation = Mat3::Identity();
    Vec3 velocity = Vec3::Zero();
    Vec3 angular_velocity = Vec3::Zero();
};

// Rotation by `angle` radians about the unit vector `axis`.
Mat3 axis_rotation(const Vec3& axis, double angle);

// qpos (nq values) and qvel (nv values) as MuJoCo orders them: the root's
// coordinates, then one per hinge in body order. The free root's quaternion
// need not be normalised (it is, first).
std::vector<BodyMotion> forward(const RobotSpec& spec, const double* qpos, const double* qvel);

// qpos0: where MuJoCo's model starts (root at its spawn pose, hinges at 0).
std::vector<double> initial_qpos(const RobotSpec& spec);

}  // namespace pidail::legged
