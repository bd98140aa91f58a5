#include "env/legged/ode_robot.hpp"

#include <Eigen/Geometry>
#include <ode/ode.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "env/legged/ode_runtime.hpp"

namespace pidail::legged {

namespace {

constexpr int kMaxContactsPerGeom = 3;

// MuJoCo (z up) to ODE (y up) and back.
Vec3 to_ode(const Vec3& v) {
    return {v.x(), v.z(), -v.y()};
}
Vec3 from_ode(const dReal* v) {
    return {v[0], -v[2], v[1]};
}
// M as a matrix (built on first use: a namespace-scope Eigen object could
// throw before main).
const Mat3& to_ode_frame() {
    static const Mat3 m = [] {
        Mat3 r;
        r << 1, 0, 0, 0, 0, 1, 0, -1, 0;
        return r;
    }();
    return m;
}

void to_ode_matrix(const Mat3& r, dMatrix3 out) {
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) out[4 * i + j] = r(i, j);
        out[4 * i + 3] = 0.0;
    }
}
Mat3 from_ode_matrix(const dReal* r) {
    Mat3 m;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m(i, j) = r[4 * i + j];
    }
    return m;
}

// The rotation taking local z (the axis of ODE's capsules) onto `direction`.
Mat3 z_onto(const Vec3& direction) {
    return Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), direction.normalized()).toRotationMatrix();
}

// A geom's mass at `density`, in its body's frame.
dMass geom_mass(const GeomSpec& g, double density) {
    dMass m;
    if (g.shape == GeomSpec::Shape::sphere) {
        dMassSetSphere(&m, density, g.radius);
        dMassTranslate(&m, g.from.x(), g.from.y(), g.from.z());
        return m;
    }
    const Vec3 axis = g.to - g.from;
    dMassSetCapsule(&m, density, 3, g.radius, axis.norm());
    dMatrix3 r;
    to_ode_matrix(z_onto(axis), r);
    dMassRotate(&m, r);
    const Vec3 mid = 0.5 * (g.from + g.to);
    dMassTranslate(&m, mid.x(), mid.y(), mid.z());
    return m;
}

MassProperties properties(const dMass& m) {
    MassProperties p;
    p.mass = m.mass;
    p.centre = Vec3(m.c[0], m.c[1], m.c[2]);
    // dMass holds the inertia about the body origin: move it to the centre.
    Mat3 about_origin = from_ode_matrix(m.I);
    const Vec3& c = p.centre;
    p.inertia = about_origin - m.mass * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
    return p;
}

// ODE's soft-constraint parameters for MuJoCo's soft constraint with solref
// (time constant tau, damping ratio zeta) and impedance d (solimp's dmax)
// acting on `mass`, over a step h. MuJoCo's constraint accelerates as
//   a = d (-b v - k r) + (1 - d) a_free,  b = 2 / (d tau), k = 1 / (d tau zeta)^2,
// letting a fraction 1 - d of the push through; ODE's spring-damper lets it
// all through, so the ODE spring and damper that hold a push with MuJoCo's
// penetration are K = m d k / (1 - d) and B = m d b / (1 - d), and then
// ERP = h K / (h K + B) and CFM = 1 / (h K + B).
struct Softness {
    double erp, cfm;
};
Softness softness(double time_constant, double damping_ratio, double impedance, double mass, double h) {
    const double d = impedance;
    const double k = 1.0 / (d * time_constant * damping_ratio * d * time_constant * damping_ratio);
    const double b = 2.0 / (d * time_constant);
    const double spring = mass * d * k / (1.0 - d);
    const double damper = mass * d * b / (1.0 - d);
    return {h * spring / (h * spring + damper), 1.0 / (h * spring + damper)};
}

// ODE's quaternion normalisation as ODE 0.16 computes it (dxSafeNormalize4:
// the squared norm summed in order, then each component times 1 / sqrt).
void ode_normalise(const double* q, double* out) {
    const double l = 1.0 / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int k = 0; k < 4; ++k) out[k] = q[k] * l;
}

bool is_fixed_point(const double* q) {
    double n[4];
    ode_normalise(q, n);
    return n[0] == q[0] && n[1] == q[1] && n[2] == q[2] && n[3] == q[3];
}

// ODE normalises every quaternion it is given, and normalising one of its
// own unit quaternions again moves its last bits about a third of the time,
// so a state read out could not be set back exactly. After each step every
// body's quaternion is therefore moved to a nearby fixed point of the
// normalisation (each component within three ulps; an ulp is ODE's own
// rounding noise), which ODE then takes back unchanged. Two ulps found one
// for all but about 1 in 10^4 quaternions in a test of 10^5 steps.
void settle_quaternion(dBodyID body) {
    const dReal* current = dBodyGetQuaternion(body);
    const double q[4] = {current[0], current[1], current[2], current[3]};
    if (is_fixed_point(q)) return;
    const auto nudged = [](double v, int ulps) {
        for (; ulps > 0; --ulps) v = std::nextafter(v, HUGE_VAL);
        for (; ulps < 0; ++ulps) v = std::nextafter(v, -HUGE_VAL);
        return v;
    };
    for (int reach = 1; reach <= 3; ++reach) {
        const int width = 2 * reach + 1;
        const int combos = width * width * width * width;
        for (int c = 0; c < combos; ++c) {
            int code = c;
            double x[4];
            for (int k = 0; k < 4; ++k) {
                x[k] = nudged(q[k], code % width - reach);
                code /= width;
            }
            if (!is_fixed_point(x)) continue;
            const dQuaternion set = {x[0], x[1], x[2], x[3]};
            dBodySetQuaternion(body, set);
            return;
        }
    }
}

}  // namespace

struct OdeRobot::Ode {
    struct Group {  // one ODE body: a MuJoCo body and the bodies welded to it
        dBodyID body = nullptr;
        int owner = 0;
        Vec3 centre = Vec3::Zero();  // centre of mass in the owner's frame
    };
    struct Geom {
        dGeomID id = nullptr;
        int body = 0;  // MuJoCo body
        double friction = 1.0;
    };
    struct Hinge {
        int body = 0;
        dJointID joint = nullptr;
        dJointID motor = nullptr;    // armature, damping, stiffness; null when all are 0
        double armature_rate = 0.0;  // a / h
        double stiffness = 0.0;
        double resistance = 0.0;  // a / h + c + k h
    };
    struct Recorded {  // a contact whose force feeds cfrc_ext
        dJointFeedback feedback{};
        int body1 = -1, body2 = -1;  // MuJoCo bodies; -1: the floor
    };

    ~Ode() {
        for (Geom& g : geoms) dGeomDestroy(g.id);
        if (floor != nullptr) dGeomDestroy(floor);
        if (contact_group != nullptr) dJointGroupDestroy(contact_group);
        if (world != nullptr) dWorldDestroy(world);  // its bodies and joints too
        if (threading != nullptr) dThreadingFreeImplementation(threading);
    }

    dWorldID world = nullptr;
    // Each world has a threading implementation of its own: ODE's default
    // one is shared by every world, and stepping two worlds on two threads
    // at once trips its internal checks.
    dThreadingImplementationID threading = nullptr;
    dJointGroupID contact_group = nullptr;
    dGeomID floor = nullptr;
    dJointID plane = nullptr;
    std::vector<Group> groups;
    std::vector<int> group_of;      // per MuJoCo body
    std::vector<Vec3> weld_offset;  // per MuJoCo body: its origin in its group owner's frame
    std::vector<Geom> geoms;
    std::vector<std::vector<int>> geoms_of;  // per MuJoCo body
    std::vector<Hinge> hinges;               // qpos order
    std::vector<int> hinge_of;               // per MuJoCo body, -1 without one
    std::vector<int> actuated;               // per action: index into hinges
    Softness contact{};
    std::vector<Recorded> recorded;
    size_t recorded_count = 0;
    std::vector<dContactGeom> scratch = std::vector<dContactGeom>(kMaxContactsPerGeom);
};

OdeRobot::OdeRobot(RobotSpec spec) : spec_(std::move(spec)), nq_(spec_.nq()), nv_(spec_.nv()) {
    ensure_ode_ready();
    build();
}

OdeRobot::~OdeRobot() {
    // A world ODE threw out of mid-step trips ODE's checks again when it is
    // destroyed, from inside destructors, where a throw ends the process: it
    // is left allocated (a few kilobytes, once per such failure).
    if (poisoned_) (void)ode_.release();
}

void OdeRobot::recover() {
    if (!poisoned_) return;
    (void)ode_.release();  // as in the destructor
    poisoned_ = false;
    build();
}

void OdeRobot::build() {
    auto ode = std::make_unique<Ode>();
    const size_t n = spec_.bodies.size();
    // Masses per MuJoCo body, then scaled to the model's total if it sets one.
    std::vector<dMass> body_mass(n);
    double total = 0.0;
    for (size_t b = 0; b < n; ++b) {
        dMassSetZero(&body_mass[b]);
        for (const GeomSpec& g : spec_.bodies[b].geoms) {
            dMass m = geom_mass(g, spec_.density);
            dMassAdd(&body_mass[b], &m);
        }
        total += body_mass[b].mass;
    }
    if (spec_.total_mass > 0.0) {
        for (dMass& m : body_mass) {
            if (m.mass > 0.0) dMassAdjust(&m, m.mass * spec_.total_mass / total);
        }
        total = spec_.total_mass;
    }
    total_mass_ = total;
    masses_.clear();
    for (const dMass& m : body_mass) masses_.push_back(properties(m));

    // Groups: a body with a hinge (or the root) owns one; welded bodies join
    // their parent's.
    ode->world = dWorldCreate();
    ode->threading = dThreadingAllocateSelfThreadedImplementation();
    if (ode->threading == nullptr) fail(ErrorKind::out_of_memory, "ODE could not allocate a threading implementation");
    dWorldSetStepThreadingImplementation(ode->world, dThreadingImplementationGetFunctions(ode->threading),
                                         ode->threading);
    dWorldSetGravity(ode->world, 0.0, spec_.gravity, 0.0);  // ODE's y is up
    ode->contact_group = dJointGroupCreate(0);
    ode->floor = dCreatePlane(nullptr, 0.0, 1.0, 0.0, 0.0);
    ode->group_of.assign(n, -1);
    ode->weld_offset.assign(n, Vec3::Zero());
    std::vector<dMass> group_mass;
    for (size_t b = 0; b < n; ++b) {
        const BodySpec& body = spec_.bodies[b];
        if (b == 0 || body.has_hinge) {
            ode->group_of[b] = static_cast<int>(ode->groups.size());
            Ode::Group g;
            g.owner = static_cast<int>(b);
            ode->groups.push_back(g);
            group_mass.push_back(body_mass[b]);
            continue;
        }
        const auto parent = static_cast<size_t>(body.parent);
        const int group = ode->group_of[parent];
        ode->group_of[b] = group;
        ode->weld_offset[b] = ode->weld_offset[parent] + body.pos;
        dMass m = body_mass[b];
        const Vec3& off = ode->weld_offset[b];
        dMassTranslate(&m, off.x(), off.y(), off.z());
        dMassAdd(&group_mass[static_cast<size_t>(group)], &m);
    }
    for (size_t gi = 0; gi < ode->groups.size(); ++gi) {
        Ode::Group& g = ode->groups[gi];
        dMass m = group_mass[gi];
        g.centre = Vec3(m.c[0], m.c[1], m.c[2]);
        dMassTranslate(&m, -m.c[0], -m.c[1], -m.c[2]);  // ODE wants the centre at the body origin
        g.body = dBodyCreate(ode->world);
        dBodySetMass(g.body, &m);
    }
    ode_ = std::move(ode);

    // Everything else is placed at qpos0, where every hinge angle is 0.
    const std::vector<double> q0 = initial_qpos(spec_);
    const std::vector<double> v0(static_cast<size_t>(nv_), 0.0);
    set_qpos_qvel(q0.data(), v0.data());
    const std::vector<BodyMotion> at_zero = forward(spec_, q0.data(), v0.data());

    Ode& o = *ode_;
    o.geoms_of.assign(n, {});
    for (size_t b = 0; b < n; ++b) {
        const int gi = o.group_of[b];
        const Ode::Group& group = o.groups[static_cast<size_t>(gi)];
        for (const GeomSpec& g : spec_.bodies[b].geoms) {
            // Contact engages `margin` from the surface: the collision shape
            // is that much larger (the mass uses the real radius).
            const double radius = g.radius + g.margin;
            Ode::Geom geom;
            geom.body = static_cast<int>(b);
            geom.friction = g.friction;
            Vec3 centre = g.from;
            if (g.shape == GeomSpec::Shape::sphere) {
                geom.id = dCreateSphere(nullptr, radius);
            } else {
                const Vec3 axis = g.to - g.from;
                geom.id = dCreateCapsule(nullptr, radius, axis.norm());
                centre = 0.5 * (g.from + g.to);
            }
            dGeomSetBody(geom.id, group.body);
            const Vec3 local = o.weld_offset[b] + centre - group.centre;
            dGeomSetOffsetPosition(geom.id, local.x(), local.y(), local.z());
            if (g.shape == GeomSpec::Shape::capsule) {
                dMatrix3 r;
                to_ode_matrix(z_onto(g.to - g.from), r);
                dGeomSetOffsetRotation(geom.id, r);
            }
            o.geoms_of[b].push_back(static_cast<int>(o.geoms.size()));
            o.geoms.push_back(geom);
        }
    }

    const double h = spec_.timestep;
    o.hinge_of.assign(n, -1);
    for (size_t b = 0; b < n; ++b) {
        const BodySpec& body = spec_.bodies[b];
        if (!body.has_hinge) continue;
        const HingeSpec& hs = body.hinge;
        const dBodyID child = o.groups[static_cast<size_t>(o.group_of[b])].body;
        const dBodyID parent = o.groups[static_cast<size_t>(o.group_of[static_cast<size_t>(body.parent)])].body;
        const BodyMotion& c = at_zero[b];
        const Vec3 anchor = to_ode(c.origin + c.rotation * hs.anchor);
        const Vec3 axis = to_ode(c.rotation * hs.axis);
        Ode::Hinge hinge;
        hinge.body = static_cast<int>(b);
        // The child is ODE's body 1, so ODE's angle, rate and torque are
        // MuJoCo's: positive turns the child about the axis.
        hinge.joint = dJointCreateHinge(o.world, nullptr);
        dJointAttach(hinge.joint, child, parent);
        dJointSetHingeAnchor(hinge.joint, anchor.x(), anchor.y(), anchor.z());
        dJointSetHingeAxis(hinge.joint, axis.x(), axis.y(), axis.z());
        dJointSetHingeParam(hinge.joint, dParamLoStop, hs.lower);
        dJointSetHingeParam(hinge.joint, dParamHiStop, hs.upper);
        // The limit's softness acts on what the joint moves: its armature
        // and the child's inertia about the hinge line.
        const MassProperties& mp = masses_[b];
        const Vec3 arm = mp.centre - hs.anchor;
        const Vec3 across = arm - arm.dot(hs.axis) * hs.axis;
        const double inertia = hs.armature + hs.axis.dot(mp.inertia * hs.axis) + mp.mass * across.squaredNorm();
        const Softness stop =
            softness(spec_.limit_time_constant, spec_.limit_damping_ratio, spec_.limit_impedance, inertia, h);
        dJointSetHingeParam(hinge.joint, dParamStopERP, stop.erp);
        dJointSetHingeParam(hinge.joint, dParamStopCFM, stop.cfm);
        if (hs.armature > 0.0 || hs.damping > 0.0 || hs.stiffness > 0.0) {
            hinge.armature_rate = hs.armature / h;
            hinge.stiffness = hs.stiffness;
            hinge.resistance = hs.armature / h + hs.damping + hs.stiffness * h;
            hinge.motor = dJointCreateAMotor(o.world, nullptr);
            dJointAttach(hinge.motor, child, parent);
            dJointSetAMotorMode(hinge.motor, dAMotorUser);
            dJointSetAMotorNumAxes(hinge.motor, 1);
            dJointSetAMotorAxis(hinge.motor, 0, 1, axis.x(), axis.y(), axis.z());
            dJointSetAMotorParam(hinge.motor, dParamFMax, dInfinity);
            dJointSetAMotorParam(hinge.motor, dParamCFM, 1.0 / hinge.resistance);
        }
        o.hinge_of[b] = static_cast<int>(o.hinges.size());
        o.hinges.push_back(hinge);
    }
    for (int b : spec_.actuated_bodies) o.actuated.push_back(o.hinge_of[static_cast<size_t>(b)]);
    if (spec_.root == RootKind::planar) {
        o.plane = dJointCreatePlane2D(o.world, nullptr);
        dJointAttach(o.plane, o.groups[0].body, nullptr);
    }
    // One feedback buffer for every contact a step can make, allocated once:
    // growing the vector later would move buffers ODE points at.
    size_t most = o.geoms.size();
    for (const auto& [a, b] : spec_.self_collisions) {
        most += o.geoms_of[static_cast<size_t>(a)].size() * o.geoms_of[static_cast<size_t>(b)].size();
    }
    o.recorded.resize(kMaxContactsPerGeom * most);
    o.contact =
        softness(spec_.contact_time_constant, spec_.contact_damping_ratio, spec_.contact_impedance, total_mass_, h);
    contact_forces_.assign(6 * n, 0.0);
}

void OdeRobot::set_qpos_qvel(const double* qpos, const double* qvel) {
    ensure_ode_ready();
    recover();
    const std::vector<BodyMotion> motion = forward(spec_, qpos, qvel);
    for (const Ode::Group& g : ode_->groups) {
        const BodyMotion& m = motion[static_cast<size_t>(g.owner)];
        const Vec3 lever = m.rotation * g.centre;
        const Vec3 centre = to_ode(m.origin + lever);
        const Vec3 velocity = to_ode(m.velocity + m.angular_velocity.cross(lever));
        const Vec3 spin = to_ode(m.angular_velocity);
        // Orientations go in as quaternions, which keeps the sign of a free
        // root's qpos quaternion (q and -q are one rotation).
        Eigen::Quaterniond turn(m.rotation);
        if (g.owner == 0 && spec_.root == RootKind::free) {
            turn = Eigen::Quaterniond(qpos[3], qpos[4], qpos[5], qpos[6]).normalized();
        }
        const Eigen::Quaterniond ode_turn = Eigen::Quaterniond(to_ode_frame()) * turn;
        const dQuaternion q = {ode_turn.w(), ode_turn.x(), ode_turn.y(), ode_turn.z()};
        dBodySetPosition(g.body, centre.x(), centre.y(), centre.z());
        dBodySetQuaternion(g.body, q);
        dBodySetLinearVel(g.body, velocity.x(), velocity.y(), velocity.z());
        dBodySetAngularVel(g.body, spin.x(), spin.y(), spin.z());
    }
    for (const Ode::Group& g : ode_->groups) settle_quaternion(g.body);
    root_angle_ = spec_.root == RootKind::planar ? qpos[2] : 0.0;
    std::fill(contact_forces_.begin(), contact_forces_.end(), 0.0);
}

std::vector<BodyMotion> OdeRobot::bodies() const {
    std::vector<BodyMotion> out(spec_.bodies.size());
    for (size_t b = 0; b < out.size(); ++b) {
        const Ode::Group& g = ode_->groups[static_cast<size_t>(ode_->group_of[b])];
        BodyMotion& m = out[b];
        m.rotation = to_ode_frame().transpose() * from_ode_matrix(dBodyGetRotation(g.body));
        const Vec3 centre = from_ode(dBodyGetPosition(g.body));
        m.angular_velocity = from_ode(dBodyGetAngularVel(g.body));
        m.origin = centre + m.rotation * (ode_->weld_offset[b] - g.centre);
        m.velocity = from_ode(dBodyGetLinearVel(g.body)) + m.angular_velocity.cross(m.origin - centre);
    }
    return out;
}

void OdeRobot::qpos(double* out) const {
    const Ode::Group& root = ode_->groups[0];
    const Mat3 rotation = to_ode_frame().transpose() * from_ode_matrix(dBodyGetRotation(root.body));
    const Vec3 origin = from_ode(dBodyGetPosition(root.body)) - rotation * root.centre;
    int i = 0;
    if (spec_.root == RootKind::planar) {
        out[i++] = origin.x() - spec_.root_pos.x();
        out[i++] = origin.z() - spec_.root_z_offset;
        out[i++] = root_angle_;
    } else {
        out[i++] = origin.x();
        out[i++] = origin.y();
        out[i++] = origin.z();
        // ODE's quaternion is M's times MuJoCo's: take M's off, which keeps
        // the sign continuous from step to step.
        const dReal* q = dBodyGetQuaternion(root.body);
        const Eigen::Quaterniond ode_q(q[0], q[1], q[2], q[3]);
        const Eigen::Quaterniond mujoco_q = Eigen::Quaterniond(to_ode_frame()).conjugate() * ode_q;
        out[i++] = mujoco_q.w();
        out[i++] = mujoco_q.x();
        out[i++] = mujoco_q.y();
        out[i++] = mujoco_q.z();
    }
    for (const Ode::Hinge& h : ode_->hinges) out[i++] = dJointGetHingeAngle(h.joint);
}

void OdeRobot::qvel(double* out) const {
    const Ode::Group& root = ode_->groups[0];
    const Mat3 rotation = to_ode_frame().transpose() * from_ode_matrix(dBodyGetRotation(root.body));
    const Vec3 spin = from_ode(dBodyGetAngularVel(root.body));
    const Vec3 velocity = from_ode(dBodyGetLinearVel(root.body)) + spin.cross(-(rotation * root.centre));
    int i = 0;
    if (spec_.root == RootKind::planar) {
        out[i++] = velocity.x();
        out[i++] = velocity.z();
        out[i++] = spin.y();
    } else {
        const Vec3 local_spin = rotation.transpose() * spin;
        for (int k = 0; k < 3; ++k) out[i++] = velocity[k];
        for (int k = 0; k < 3; ++k) out[i++] = local_spin[k];
    }
    for (const Ode::Hinge& h : ode_->hinges) out[i++] = dJointGetHingeAngleRate(h.joint);
}

size_t OdeRobot::exact_state_size() const {
    return 13 * ode_->groups.size() + 1;
}

void OdeRobot::exact_state(double* out) const {
    for (const Ode::Group& g : ode_->groups) {
        const dReal* p = dBodyGetPosition(g.body);
        const dReal* q = dBodyGetQuaternion(g.body);
        const dReal* v = dBodyGetLinearVel(g.body);
        const dReal* w = dBodyGetAngularVel(g.body);
        for (int k = 0; k < 3; ++k) *out++ = p[k];
        for (int k = 0; k < 4; ++k) *out++ = q[k];
        for (int k = 0; k < 3; ++k) *out++ = v[k];
        for (int k = 0; k < 3; ++k) *out++ = w[k];
    }
    *out = root_angle_;
}

void OdeRobot::set_exact_state(const double* values) {
    ensure_ode_ready();
    recover();
    for (const Ode::Group& g : ode_->groups) {
        dBodySetPosition(g.body, values[0], values[1], values[2]);
        const dQuaternion q = {values[3], values[4], values[5], values[6]};
        dBodySetQuaternion(g.body, q);  // settled: ODE takes it back as it was read out
        dBodySetLinearVel(g.body, values[7], values[8], values[9]);
        dBodySetAngularVel(g.body, values[10], values[11], values[12]);
        values += 13;
    }
    root_angle_ = *values;
    std::fill(contact_forces_.begin(), contact_forces_.end(), 0.0);
}

void OdeRobot::update_joint_motors() {
    for (const Ode::Hinge& h : ode_->hinges) {
        if (h.motor == nullptr) continue;
        const double q = dJointGetHingeAngle(h.joint);
        const double rate = dJointGetHingeAngleRate(h.joint);
        dJointSetAMotorParam(h.motor, dParamVel, (h.armature_rate * rate - h.stiffness * q) / h.resistance);
    }
}

void OdeRobot::collide(bool record_contacts) {
    Ode& o = *ode_;
    o.recorded_count = 0;
    // Contacts left by a step that failed part-way must not pile up.
    dJointGroupEmpty(o.contact_group);
    const bool planar = spec_.root == RootKind::planar;
    const auto add_contact = [&](const dContactGeom& where, double friction, int body1, int body2) {
        dContact c{};
        c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
        c.surface.mu = friction;
        c.surface.soft_erp = o.contact.erp;
        c.surface.soft_cfm = o.contact.cfm;
        c.geom = where;
        if (planar) {
            // A planar robot cannot slide across its plane, so friction
            // there would only duplicate the plane's constraint: one
            // friction direction, in the plane (n x ODE's z), not two.
            const Vec3 n(where.normal[0], where.normal[1], where.normal[2]);
            const Vec3 t = n.cross(Vec3::UnitZ());
            if (t.squaredNorm() > 1e-12) {
                const Vec3 dir = t.normalized();
                c.surface.mode |= dContactMu2 | dContactFDir1;
                c.surface.mu2 = 0.0;
                c.fdir1[0] = dir.x();
                c.fdir1[1] = dir.y();
                c.fdir1[2] = dir.z();
            }
        }
        const dJointID j = dJointCreateContact(o.world, o.contact_group, &c);
        dJointAttach(j, dGeomGetBody(where.g1), dGeomGetBody(where.g2));
        if (!record_contacts) return;
        Ode::Recorded& r = o.recorded[o.recorded_count++];
        r.body1 = body1;
        r.body2 = body2;
        dJointSetFeedback(j, &r.feedback);
    };
    for (const Ode::Geom& g : o.geoms) {
        if (!spec_.floor) break;
        const int found = dCollide(g.id, o.floor, kMaxContactsPerGeom, o.scratch.data(), sizeof(dContactGeom));
        for (int k = 0; k < found; ++k) {
            add_contact(o.scratch[static_cast<size_t>(k)], std::max(g.friction, spec_.floor_friction), g.body, -1);
        }
    }
    for (const auto& [a, b] : spec_.self_collisions) {
        for (int ga : o.geoms_of[static_cast<size_t>(a)]) {
            for (int gb : o.geoms_of[static_cast<size_t>(b)]) {
                const Ode::Geom& x = o.geoms[static_cast<size_t>(ga)];
                const Ode::Geom& y = o.geoms[static_cast<size_t>(gb)];
                const int found = dCollide(x.id, y.id, kMaxContactsPerGeom, o.scratch.data(), sizeof(dContactGeom));
                for (int k = 0; k < found; ++k) {
                    add_contact(o.scratch[static_cast<size_t>(k)], std::max(x.friction, y.friction), a, b);
                }
            }
        }
    }
}

void OdeRobot::hold_in_plane() {
    // Plane-2D holds the root's height off the plane and its off-plane
    // spin; the orientation it lets drift is put back to a turn about y.
    const dBodyID root = ode_->groups[0].body;
    const Mat3 rotation = to_ode_frame().transpose() * from_ode_matrix(dBodyGetRotation(root));
    const double angle = std::atan2(rotation(0, 2), rotation(0, 0));
    // Set as a quaternion: ODE then derives the matrix from it, as it does
    // after a step, so the state read out (quaternions) is the whole story.
    const Eigen::Quaterniond turned =
        Eigen::Quaterniond(to_ode_frame()) * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Vec3::UnitY()));
    const dQuaternion q = {turned.w(), turned.x(), turned.y(), turned.z()};
    dBodySetQuaternion(root, q);
    const dReal* w = dBodyGetAngularVel(root);
    dBodySetAngularVel(root, 0.0, 0.0, w[2]);
}

void OdeRobot::substep(const double* torques, bool record_contacts) {
    Ode& o = *ode_;
    update_joint_motors();
    for (size_t i = 0; i < o.actuated.size(); ++i) {
        dJointAddHingeTorque(o.hinges[static_cast<size_t>(o.actuated[i])].joint, torques[i]);
    }
    collide(record_contacts);
    dWorldStep(o.world, spec_.timestep);
    dJointGroupEmpty(o.contact_group);
    if (spec_.root == RootKind::planar) hold_in_plane();
}

void OdeRobot::track_root_angle() {
    if (spec_.root != RootKind::planar) return;
    const Mat3 rotation = to_ode_frame().transpose() * from_ode_matrix(dBodyGetRotation(ode_->groups[0].body));
    const double wrapped = std::atan2(rotation(0, 2), rotation(0, 0));
    root_angle_ += std::remainder(wrapped - root_angle_, 2.0 * M_PI);
}

void OdeRobot::step(const float* action) {
    ensure_ode_ready();
    clear_ode_warning();  // a failure below names only this step's warning
    std::vector<double> torques(ode_->actuated.size());
    for (size_t i = 0; i < torques.size(); ++i) {
        torques[i] = spec_.gears[i] * std::clamp(static_cast<double>(action[i]), -1.0, 1.0);
    }
    try {
        for (int k = 0; k < spec_.frame_skip; ++k) {
            substep(torques.data(), k + 1 == spec_.frame_skip);
            track_root_angle();
        }
    } catch (...) {
        poisoned_ = true;  // ODE's hooks threw from inside the step
        throw;
    }
    check_finite_and_bounded();
    for (const Ode::Group& g : ode_->groups) settle_quaternion(g.body);
    // cfrc_ext from the last physics step's contacts.
    std::fill(contact_forces_.begin(), contact_forces_.end(), 0.0);
    const Vec3 com = centre_of_mass();
    Ode& o = *ode_;
    const auto add = [&](int body, const dReal* force, const dReal* torque) {
        if (body < 0) return;
        const Ode::Group& g = o.groups[static_cast<size_t>(o.group_of[static_cast<size_t>(body)])];
        const Vec3 f = from_ode(force);
        // ODE's torque is about the ODE body's centre; cfrc_ext's is about
        // the robot's centre of mass.
        const Vec3 t = from_ode(torque) + (from_ode(dBodyGetPosition(g.body)) - com).cross(f);
        double* out = &contact_forces_[6 * static_cast<size_t>(body)];
        for (int k = 0; k < 3; ++k) {
            out[k] += t[k];
            out[3 + k] += f[k];
        }
    };
    for (size_t i = 0; i < o.recorded_count; ++i) {
        const Ode::Recorded& r = o.recorded[i];
        add(r.body1, r.feedback.f1, r.feedback.t1);
        add(r.body2, r.feedback.f2, r.feedback.t2);
    }
}

Vec3 OdeRobot::centre_of_mass() const {
    Vec3 sum = Vec3::Zero();
    double mass = 0.0;
    for (const Ode::Group& g : ode_->groups) {
        dMass m;
        dBodyGetMass(g.body, &m);
        sum += m.mass * from_ode(dBodyGetPosition(g.body));
        mass += m.mass;
    }
    return sum / mass;
}

double OdeRobot::max_linear_speed() const {
    double most = 0.0;
    for (const Ode::Group& g : ode_->groups) most = std::max(most, from_ode(dBodyGetLinearVel(g.body)).norm());
    return most;
}

double OdeRobot::max_angular_speed() const {
    double most = 0.0;
    for (const Ode::Group& g : ode_->groups) most = std::max(most, from_ode(dBodyGetAngularVel(g.body)).norm());
    return most;
}

void OdeRobot::check_finite_and_bounded() const {
    for (const Ode::Group& g : ode_->groups) {
        const dReal* values[4] = {dBodyGetPosition(g.body), dBodyGetLinearVel(g.body), dBodyGetAngularVel(g.body),
                                  dBodyGetQuaternion(g.body)};
        for (int k = 0; k < 4; ++k) {
            for (int c = 0; c < (k == 3 ? 4 : 3); ++c) {
                if (!std::isfinite(values[k][c])) {
                    fail(ErrorKind::numeric, "the ", spec_.name, " simulation produced a non-finite value (body '",
                         spec_.bodies[static_cast<size_t>(g.owner)].name, "'): reset the environment",
                         ode_warning_note());
                }
            }
        }
    }
    for (const Ode::Group& g : ode_->groups) {
        const dReal* p = dBodyGetPosition(g.body);
        if (std::abs(p[0]) > kMaxPosition || std::abs(p[1]) > kMaxPosition || std::abs(p[2]) > kMaxPosition) {
            fail(ErrorKind::numeric, "the ", spec_.name, " simulation left the ", kMaxPosition,
                 " m the robots may roam (body '", spec_.bodies[static_cast<size_t>(g.owner)].name,
                 "'): reset the environment", ode_warning_note());
        }
    }
    const double v = max_linear_speed();
    const double w = max_angular_speed();
    if (v > kMaxLinearSpeed || w > kMaxAngularSpeed) {
        fail(ErrorKind::numeric, "the ", spec_.name, " simulation diverged (a body moves at ", v, " m/s, spins at ", w,
             " rad/s; the limits are ", kMaxLinearSpeed, " and ", kMaxAngularSpeed, "): reset the environment",
             ode_warning_note());
    }
}

}  // namespace pidail::legged
