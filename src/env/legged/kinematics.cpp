#include "env/legged/kinematics.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace pidail::legged {

Mat3 axis_rotation(const Vec3& axis, double angle) {
    return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

std::vector<BodyMotion> forward(const RobotSpec& spec, const double* qpos, const double* qvel) {
    std::vector<BodyMotion> bodies(spec.bodies.size());
    BodyMotion& root = bodies[0];
    int iq = 0;
    int iv = 0;
    if (spec.root == RootKind::planar) {
        root.origin = Vec3(spec.root_pos.x() + qpos[0], spec.root_pos.y(), qpos[1] + spec.root_z_offset);
        root.rotation = axis_rotation(Vec3::UnitY(), qpos[2]);
        root.velocity = Vec3(qvel[0], 0.0, qvel[1]);
        root.angular_velocity = Vec3(0.0, qvel[2], 0.0);
        iq = iv = 3;
    } else {
        root.origin = Vec3(qpos[0], qpos[1], qpos[2]);
        Eigen::Quaterniond q(qpos[3], qpos[4], qpos[5], qpos[6]);
        q.normalize();
        root.rotation = q.toRotationMatrix();
        root.velocity = Vec3(qvel[0], qvel[1], qvel[2]);
        root.angular_velocity = root.rotation * Vec3(qvel[3], qvel[4], qvel[5]);  // qvel holds it in the body frame
        iq = 7;
        iv = 6;
    }
    for (size_t i = 1; i < spec.bodies.size(); ++i) {
        const BodySpec& b = spec.bodies[i];
        const BodyMotion& p = bodies[static_cast<size_t>(b.parent)];
        BodyMotion& c = bodies[i];
        const Vec3 origin_at_zero = p.origin + p.rotation * b.pos;
        if (!b.has_hinge) {
            c.rotation = p.rotation;
            c.origin = origin_at_zero;
            c.angular_velocity = p.angular_velocity;
            c.velocity = p.velocity + p.angular_velocity.cross(c.origin - p.origin);
            continue;
        }
        const double q = qpos[iq++];
        const double qdot = qvel[iv++];
        // The child turns about the anchor, which stays where the parent
        // carries it.
        const Vec3 anchor = origin_at_zero + p.rotation * b.hinge.anchor;
        c.rotation = p.rotation * axis_rotation(b.hinge.axis, q);
        c.origin = anchor - c.rotation * b.hinge.anchor;
        c.angular_velocity = p.angular_velocity + (p.rotation * b.hinge.axis) * qdot;
        const Vec3 anchor_velocity = p.velocity + p.angular_velocity.cross(anchor - p.origin);
        c.velocity = anchor_velocity + c.angular_velocity.cross(c.origin - anchor);
    }
    return bodies;
}

std::vector<double> initial_qpos(const RobotSpec& spec) {
    std::vector<double> q(static_cast<size_t>(spec.nq()), 0.0);
    if (spec.root == RootKind::planar) {
        q[1] = spec.root_pos.z() - spec.root_z_offset;
    } else {
        q[0] = spec.root_pos.x();
        q[1] = spec.root_pos.y();
        q[2] = spec.root_pos.z();
        q[3] = 1.0;
    }
    return q;
}

}  // namespace pidail::legged
