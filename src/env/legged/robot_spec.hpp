// A legged robot as Gymnasium's MuJoCo models describe it: a tree of bodies
// in MuJoCo's frame (z up), each with its collision shapes and the hinge that
// joins it to its parent, the root's freedom (planar or free), the actuated
// joints in action order, and the simulation's step. Plain data: the four
// robots fill it in (robot_specs.cpp), kinematics.cpp and ode_robot.cpp read it.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pidail::legged {

using Vec3 = Eigen::Vector3d;

// A capsule is the segment from -> to thickened by radius (MuJoCo's fromto);
// a sphere sits at `from`. Positions are in the owning body's frame.
struct GeomSpec {
    enum class Shape { capsule, sphere };
    std::string name;
    Shape shape = Shape::capsule;
    Vec3 from = Vec3::Zero();
    Vec3 to = Vec3::Zero();
    double radius = 0.0;
    double friction = 1.0;  // sliding friction; a contact uses the larger of the two geoms'
    double margin = 0.0;    // MuJoCo's margin: contact engages this far from the surface
};

// A hinge between a body and its parent: the child turns by q about `axis`
// through `anchor` (both in the child's frame, as MuJoCo's joint pos/axis).
struct HingeSpec {
    std::string name;
    Vec3 anchor = Vec3::Zero();
    Vec3 axis = Vec3::UnitZ();  // unit length
    double lower = 0.0;         // range, radians
    double upper = 0.0;
    double damping = 0.0;    // N m s / rad
    double armature = 0.0;   // kg m^2 added to the joint's own inertia
    double stiffness = 0.0;  // N m / rad, spring towards q = 0
};

struct BodySpec {
    std::string name;
    int parent = -1;          // index of the parent body; -1 for the root (body 0)
    Vec3 pos = Vec3::Zero();  // origin in the parent's frame at q = 0
    std::vector<GeomSpec> geoms;
    bool has_hinge = false;  // false: welded to its parent (Ant's leg roots)
    HingeSpec hinge;
};

// How the root body (body 0) moves. planar: MuJoCo's rootx and rootz slides
// and rooty hinge about the body origin (qpos x, z, angle); free: MuJoCo's
// free joint (qpos x, y, z, quaternion w x y z; qvel linear in the world
// frame, angular in the body's frame).
enum class RootKind { planar, free };

struct RobotSpec {
    std::string name;
    RootKind root = RootKind::planar;
    // Planar roots: qpos[1] is the root's height minus this (MuJoCo's rootz
    // ref: 0 when qpos[1] is the height itself, the spawn height when it is
    // a displacement).
    double root_z_offset = 0.0;
    Vec3 root_pos = Vec3::Zero();  // the root body's origin at qpos0
    std::vector<BodySpec> bodies;  // parents before children
    // Actuator order: the index of the body whose hinge each action drives,
    // and its gear (torque = gear * action, the action clipped to [-1, 1]).
    std::vector<int> actuated_bodies;
    std::vector<double> gears;
    double density = 1000.0;  // kg / m^3 for every geom
    double total_mass = 0.0;  // > 0: scale every geom's mass to this total (MuJoCo's settotalmass)
    double floor_friction = 1.0;
    bool floor = true;  // false: no ground (tests of the free dynamics)
    // Pairs of bodies whose geoms collide with each other (besides the floor).
    std::vector<std::pair<int, int>> self_collisions;
    double timestep = 0.002;
    int frame_skip = 4;
    double gravity = -9.81;
    // Soft constraints, as MuJoCo's solref (time constant, damping ratio)
    // and solimp's largest impedance: contacts with the floor, and joint
    // limits (MuJoCo's defaults: 0.02, 1 and 0.95).
    double contact_time_constant = 0.02;
    double contact_damping_ratio = 1.0;
    double contact_impedance = 0.95;
    double limit_time_constant = 0.02;
    double limit_damping_ratio = 1.0;
    double limit_impedance = 0.95;

    int nq() const;  // generalised positions
    int nv() const;  // generalised velocities
    int hinge_count() const;
};

}  // namespace pidail::legged
