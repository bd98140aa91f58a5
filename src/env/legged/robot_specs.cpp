#include "env/legged/robot_specs.hpp"

#include <cmath>

namespace pidail::legged {

int RobotSpec::hinge_count() const {
    int n = 0;
    for (const BodySpec& b : bodies) n += b.has_hinge ? 1 : 0;
    return n;
}

int RobotSpec::nq() const {
    return (root == RootKind::planar ? 3 : 7) + hinge_count();
}

int RobotSpec::nv() const {
    return (root == RootKind::planar ? 3 : 6) + hinge_count();
}

namespace {

constexpr double kDegree = M_PI / 180.0;

GeomSpec capsule(const char* name, const Vec3& from, const Vec3& to, double radius, double friction,
                 double margin = 0.0) {
    GeomSpec g;
    g.name = name;
    g.shape = GeomSpec::Shape::capsule;
    g.from = from;
    g.to = to;
    g.radius = radius;
    g.friction = friction;
    g.margin = margin;
    return g;
}

// MuJoCo's capsule given by a centre, a rotation of `angle` radians about y
// (axisangle="0 1 0 angle") and a half-length along the rotated z axis.
GeomSpec capsule_about_y(const char* name, const Vec3& centre, double angle, double half_length, double radius,
                         double friction) {
    const Vec3 direction(std::sin(angle), 0.0, std::cos(angle));
    return capsule(name, centre - half_length * direction, centre + half_length * direction, radius, friction);
}

HingeSpec hinge(const char* name, const Vec3& anchor, const Vec3& axis, double lower, double upper, double damping,
                double armature, double stiffness = 0.0) {
    HingeSpec h;
    h.name = name;
    h.anchor = anchor;
    h.axis = axis.normalized();
    h.lower = lower;
    h.upper = upper;
    h.damping = damping;
    h.armature = armature;
    h.stiffness = stiffness;
    return h;
}

BodySpec body(const char* name, int parent, const Vec3& pos, std::vector<GeomSpec> geoms) {
    BodySpec b;
    b.name = name;
    b.parent = parent;
    b.pos = pos;
    b.geoms = std::move(geoms);
    return b;
}

BodySpec hinged(const char* name, int parent, const Vec3& pos, std::vector<GeomSpec> geoms, HingeSpec h) {
    BodySpec b = body(name, parent, pos, std::move(geoms));
    b.has_hinge = true;
    b.hinge = std::move(h);
    return b;
}

// Hopper's and Walker2d's shared torso: a capsule 0.4 long at 1.25 m.
BodySpec planar_torso(double margin) {
    return body("torso", -1, Vec3::Zero(), {capsule("torso_geom", {0, 0, -0.2}, {0, 0, 0.2}, 0.05, 0.9, margin)});
}

// One leg of Hopper or Walker2d: thigh, leg (shin) and foot. The foot is a
// horizontal capsule at 0.1 m from heel_x to toe_x (world x at qpos0), its
// body origin at foot_x on the ground line, its joint above x = 0.
struct FootShape {
    double heel_x, toe_x, foot_x, friction;
};

void add_leg(RobotSpec& spec, const std::string& suffix, FootShape foot, double damping, double armature,
             double margin) {
    const int thigh = static_cast<int>(spec.bodies.size());
    const auto named = [&](const char* part, const char* what) { return std::string(part) + suffix + what; };
    spec.bodies.push_back(
        hinged(named("thigh", "").c_str(), 0, {0, 0, -0.2},
               {capsule(named("thigh", "_geom").c_str(), {0, 0, -0.45}, {0, 0, 0}, 0.05, 0.9, margin)},
               hinge(named("thigh", "_joint").c_str(), {0, 0, 0}, {0, -1, 0}, -150 * kDegree, 0, damping, armature)));
    spec.bodies.push_back(
        hinged(named("leg", "").c_str(), thigh, {0, 0, -0.7},
               {capsule(named("leg", "_geom").c_str(), {0, 0, -0.25}, {0, 0, 0.25}, 0.04, 0.9, margin)},
               hinge(named("leg", "_joint").c_str(), {0, 0, 0.25}, {0, -1, 0}, -150 * kDegree, 0, damping, armature)));
    spec.bodies.push_back(hinged(named("foot", "").c_str(), thigh + 1, {foot.foot_x, 0, -0.35},
                                 {capsule(named("foot", "_geom").c_str(), {foot.heel_x - foot.foot_x, 0, 0.1},
                                          {foot.toe_x - foot.foot_x, 0, 0.1}, 0.06, foot.friction, margin)},
                                 hinge(named("foot", "_joint").c_str(), {-foot.foot_x, 0, 0.1}, {0, -1, 0},
                                       -45 * kDegree, 45 * kDegree, damping, armature)));
}

}  // namespace

RobotSpec hopper_spec() {
    RobotSpec s;
    s.name = "hopper";
    s.root = RootKind::planar;
    s.root_z_offset = 0.0;  // rootz's ref is 1.25: qpos[1] is the torso's height
    s.root_pos = {0, 0, 1.25};
    constexpr double kMargin = 0.001;
    s.bodies.push_back(planar_torso(kMargin));
    add_leg(s, "", {-0.13, 0.26, 0.13, 2.0}, 1.0, 1.0, kMargin);
    s.actuated_bodies = {1, 2, 3};
    s.gears = {200, 200, 200};
    s.floor_friction = 1.0;  // the floor keeps MuJoCo's default friction
    // Every geom has contype = conaffinity = 1: bodies that are not parent
    // and child collide with each other too.
    s.self_collisions = {{0, 2}, {0, 3}, {1, 3}};
    s.contact_impedance = 0.8;  // the geoms' solimp .8 .8 .01
    s.timestep = 0.002;
    s.frame_skip = 4;
    return s;
}

RobotSpec walker2d_spec() {
    RobotSpec s;
    s.name = "walker2d";
    s.root = RootKind::planar;
    s.root_z_offset = 0.0;
    s.root_pos = {0, 0, 1.25};
    s.bodies.push_back(planar_torso(0.0));
    add_leg(s, "", {0.0, 0.2, 0.2, 1.9}, 0.1, 0.01, 0.0);
    add_leg(s, "_left", {0.0, 0.2, 0.2, 1.9}, 0.1, 0.01, 0.0);
    s.actuated_bodies = {1, 2, 3, 4, 5, 6};
    s.gears = {100, 100, 100, 100, 100, 100};
    s.floor_friction = 0.7;  // the default class's .7 (v5: both feet 1.9)
    s.timestep = 0.002;
    s.frame_skip = 4;
    return s;
}

RobotSpec half_cheetah_spec() {
    RobotSpec s;
    s.name = "half_cheetah";
    s.root = RootKind::planar;
    s.root_z_offset = 0.7;  // rootz has no ref: qpos[1] is the torso's rise above 0.7 m
    s.root_pos = {0, 0, 0.7};
    constexpr double r = 0.046;
    constexpr double mu = 0.4;
    constexpr double arm = 0.1;
    const Vec3 y(0, 1, 0);
    s.bodies.push_back(body("torso", -1, Vec3::Zero(),
                            {capsule("torso", {-0.5, 0, 0}, {0.5, 0, 0}, r, mu),
                             capsule_about_y("head", {0.6, 0, 0.1}, 0.87, 0.15, r, mu)}));
    s.bodies.push_back(hinged("bthigh", 0, {-0.5, 0, 0},
                              {capsule_about_y("bthigh", {0.1, 0, -0.13}, -3.8, 0.145, r, mu)},
                              hinge("bthigh", {0, 0, 0}, y, -0.52, 1.05, 6.0, arm, 240)));
    s.bodies.push_back(hinged("bshin", 1, {0.16, 0, -0.25},
                              {capsule_about_y("bshin", {-0.14, 0, -0.07}, -2.03, 0.15, r, mu)},
                              hinge("bshin", {0, 0, 0}, y, -0.785, 0.785, 4.5, arm, 180)));
    s.bodies.push_back(hinged("bfoot", 2, {-0.28, 0, -0.14},
                              {capsule_about_y("bfoot", {0.03, 0, -0.097}, -0.27, 0.094, r, mu)},
                              hinge("bfoot", {0, 0, 0}, y, -0.4, 0.785, 3.0, arm, 120)));
    s.bodies.push_back(hinged("fthigh", 0, {0.5, 0, 0},
                              {capsule_about_y("fthigh", {-0.07, 0, -0.12}, 0.52, 0.133, r, mu)},
                              hinge("fthigh", {0, 0, 0}, y, -1.0, 0.7, 4.5, arm, 180)));
    s.bodies.push_back(hinged("fshin", 4, {-0.14, 0, -0.24},
                              {capsule_about_y("fshin", {0.065, 0, -0.09}, -0.6, 0.106, r, mu)},
                              hinge("fshin", {0, 0, 0}, y, -1.2, 0.87, 3.0, arm, 120)));
    s.bodies.push_back(hinged("ffoot", 5, {0.13, 0, -0.18},
                              {capsule_about_y("ffoot", {0.045, 0, -0.07}, -0.6, 0.07, r, mu)},
                              hinge("ffoot", {0, 0, 0}, y, -0.5, 0.5, 1.5, arm, 60)));
    s.actuated_bodies = {1, 2, 3, 4, 5, 6};
    s.gears = {120, 90, 60, 120, 60, 30};
    s.total_mass = 14.0;
    s.contact_impedance = 0.8;  // solimp 0 .8 .01 on the geoms, solimplimit 0 .8 .03 on the joints
    s.limit_impedance = 0.8;
    s.floor_friction = mu;
    s.timestep = 0.01;
    s.frame_skip = 5;
    return s;
}

RobotSpec ant_spec() {
    RobotSpec s;
    s.name = "ant";
    s.root = RootKind::free;
    s.root_pos = {0, 0, 0.75};
    s.density = 5.0;
    constexpr double r = 0.08;
    constexpr double mu = 1.0;
    constexpr double margin = 0.01;
    s.bodies.push_back(body("torso", -1, Vec3::Zero(), {}));
    GeomSpec torso_geom;
    torso_geom.name = "torso_geom";
    torso_geom.shape = GeomSpec::Shape::sphere;
    torso_geom.radius = 0.25;
    torso_geom.friction = mu;
    torso_geom.margin = margin;
    s.bodies[0].geoms.push_back(torso_geom);
    // Legs in the model's order: front left (+x +y), front right (-x +y),
    // back (-x -y), right back (+x -y), with their ankle axes and ranges.
    struct Leg {
        const char* root;
        const char* aux;
        const char* geoms[3];
        double sx, sy;
        Vec3 ankle_axis;
        double ankle_lower, ankle_upper;  // degrees
    };
    const Leg legs[4] = {
        {"front_left_leg", "aux_1", {"aux_1_geom", "left_leg_geom", "left_ankle_geom"}, 1, 1, {-1, 1, 0}, 30, 70},
        {"front_right_leg", "aux_2", {"aux_2_geom", "right_leg_geom", "right_ankle_geom"}, -1, 1, {1, 1, 0}, -70, -30},
        {"back_leg", "aux_3", {"aux_3_geom", "back_leg_geom", "third_ankle_geom"}, -1, -1, {-1, 1, 0}, -70, -30},
        {"right_back_leg",
         "aux_4",
         {"aux_4_geom", "rightback_leg_geom", "fourth_ankle_geom"},
         1,
         -1,
         {1, 1, 0},
         30,
         70},
    };
    for (int i = 0; i < 4; ++i) {
        const Leg& leg = legs[i];
        const Vec3 step(0.2 * leg.sx, 0.2 * leg.sy, 0);
        const int root = static_cast<int>(s.bodies.size());
        s.bodies.push_back(body(leg.root, 0, Vec3::Zero(), {capsule(leg.geoms[0], Vec3::Zero(), step, r, mu, margin)}));
        const std::string hip = "hip_" + std::to_string(i + 1);
        const std::string ankle = "ankle_" + std::to_string(i + 1);
        s.bodies.push_back(hinged(leg.aux, root, step, {capsule(leg.geoms[1], Vec3::Zero(), step, r, mu, margin)},
                                  hinge(hip.c_str(), Vec3::Zero(), {0, 0, 1}, -30 * kDegree, 30 * kDegree, 1, 1)));
        const std::string lower = std::string(leg.aux) + "_lower";
        s.bodies.push_back(hinged(lower.c_str(), root + 1, step,
                                  {capsule(leg.geoms[2], Vec3::Zero(), 2 * step, r, mu, margin)},
                                  hinge(ankle.c_str(), Vec3::Zero(), leg.ankle_axis, leg.ankle_lower * kDegree,
                                        leg.ankle_upper * kDegree, 1, 1)));
    }
    // Actions drive hip_4, ankle_4, hip_1, ankle_1, hip_2, ankle_2, hip_3,
    // ankle_3 (the model's actuator order); leg i's hip is body 3i + 2.
    s.actuated_bodies = {11, 12, 2, 3, 5, 6, 8, 9};
    s.gears.assign(8, 150.0);
    s.floor_friction = mu;
    s.timestep = 0.01;
    s.frame_skip = 5;
    return s;
}

}  // namespace pidail::legged
