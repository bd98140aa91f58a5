// pidail's ODE ports of the v5 locomotion robots against MuJoCo itself.
//
//   legged_vs_mujoco [OUT.json] [--models DIR]
//
// Per robot (Hopper, Walker2d, HalfCheetah, Ant):
//  1. Model facts: qpos0, each hinge's range, axis, anchor, damping,
//     armature and stiffness, each actuator's joint and gear, each geom's
//     radius, friction and margin, timestep and gravity, read from the MuJoCo
//     model (models/*.xml) and compared with pidail's RobotSpec.
//  2. Masses: the total, and per body (MuJoCo's bodies but the world, in
//     order) its mass, centre of mass and inertia tensor about the centre in
//     the body frame (MuJoCo: body_mass, body_ipos, and body_inertia rotated
//     by body_iquat) against OdeRobot::body_masses().
//  3. Trajectories: from qpos0 plus a fixed small perturbation and zero
//     velocity, 20 env steps (frame_skip physics steps each) with zero action
//     and 20 with a_i(t) = 0.5 sin(2 pi 1.5 t dt + i); per step the torso
//     height (qpos[1] planar, qpos[2] Ant), the planar root angle and every
//     hinge angle. Steps before the first ground contact (in either
//     simulator) are "free fall", the rest "contact".
//     Two more runs separate the integrators' share of a difference from
//     the models': MuJoCo with its integrator switched to Euler (ODE's
//     step is semi-implicit Euler), and both simulators with a 10x shorter
//     physics step (same dt). Both are printed and in the JSON; they are
//     checked where noted below.
//
// Exit status 0 when everything is within the tolerances below, 1 when not,
// 2 when a model cannot be loaded or the arguments are wrong.
//
// TOLERANCES. Max abs difference over a phase's steps, height in m and
// the worst of the angles (planar root angle and hinges) in rad; set at
// about twice what this program measured (Debian's MuJoCo 2.2.2, ODE
// 0.16; "measured" below, the whole run in README.md).
//  * facts: 1e-12 absolute.
//  * masses, inertias: 1e-9 relative (an inertia to its largest entry);
//    centres of mass 1e-9 m. Measured <= 2e-15 relative, centres <= 3e-17 m.
//  * zero action, free fall (before the first contact in either simulator):
//      Hopper, Walker2d: angles 1e-12 (measured <= 7e-16): in a uniform
//        fall from rest nothing moves a joint. Height 1e-3: MuJoCo's RK4
//        is exact for constant gravity, ODE's semi-implicit Euler lags by
//        g h t / 2 = 9.81 * 0.002 * t / 2, measured 6.3e-4 (Hopper, 8 steps)
//        and 7.1e-4 (Walker2d, 9 steps), the formula's value. Against
//        MuJoCo switched to Euler: height and angles 1e-12 (measured
//        1.3e-15).
//      HalfCheetah: height 2.5e-4, angles 1e-2 (measured 1.1e-4, 4.8e-3;
//        2 steps). Both are Euler, but the stiff joint springs (k up to
//        240 N m/rad, omega h ~ 0.4) are explicit in MuJoCo and implicit in
//        pidail.
//      Ant: height 3e-2, angles 0.3 (measured 7.0e-3, 0.12; 3 steps). The
//        ankles start 0.5 rad outside their limits, which snap them in
//        with time constant 0.02 s = 2 h: MuJoCo's soft constraint inside
//        RK4, an implicit ERP/CFM spring in ODE. That is a difference of
//        constraint models, not of step size (with h/10 it is 0.30 rad),
//        so Ant is exempt from the convergence check below.
//      And for the planar robots: each of these differences above 1e-4
//      must shrink to <= 0.2 of itself when both simulators take a 10x
//      shorter step (measured 0.10-0.12: first-order convergence, so the
//      gaps are the integrators', not the models').
//  * zero action, contact:       Hopper 2e-2 / 3e-2 (measured 7.9e-3 / 1.4e-2)
//                                Walker2d 1.5e-2 / 7e-2 (6.7e-3 / 3.2e-2)
//                                HalfCheetah 5e-2 / 0.15 (2.2e-2 / 6.4e-2)
//                                Ant 5e-2 / 0.5 (3.3e-2 / 0.28: the snap-in above)
//  * sine action, free fall:     Hopper 3e-3 / 3e-2 (1.0e-3 / 1.7e-2)
//                                Walker2d 5e-4 / 3e-2 (1.5e-4 / 1.0e-2)
//                                HalfCheetah 5e-3 / 6e-2 (1.6e-3 / 3.2e-2)
//                                Ant 3e-2 / 0.4 (1.3e-2 / 0.25)
//  * sine action, contact:       Hopper 3e-2 / 7e-2 (1.4e-2 / 3.5e-2)
//                                Walker2d 1.5e-2 / 0.25 (4.8e-3 / 0.11)
//                                HalfCheetah 0.25 / 0.6 (0.12 / 0.29)
//                                Ant 0.3 / 0.6 (0.13 / 0.29)
//  Contact phases bound gross disagreement, not agreement: ODE's contacts
//  (soft ERP/CFM from solref, friction pyramid, one solve per step) and
//  MuJoCo's (soft constraints with solimp impedance, RK4 for three robots)
//  differ by design. pidail's limits and contacts are made d / (1 - d)
//  stiffer than the solref spring alone, so that a steady push sinks into
//  them as far as into MuJoCo's with solimp impedance d; their transients
//  still differ. A flipped hinge axis or a negated gear shows up as
//  0.04-1.2 rad and fails.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "compare_common.hpp"
#include "env/legged/kinematics.hpp"
#include "env/legged/ode_robot.hpp"

namespace {

using nlohmann::json;
using pidail::compare::RobotCase;
using pidail::legged::Mat3;
using pidail::legged::OdeRobot;
using pidail::legged::RobotSpec;
using pidail::legged::RootKind;
using pidail::legged::Vec3;

constexpr int kSteps = 20;
constexpr double kFactTolerance = 1e-12;
constexpr double kMassTolerance = 1e-9;    // relative
constexpr double kCentreTolerance = 1e-9;  // metres

struct PhaseTolerance {
    double height, angle;  // m, rad
};
struct RobotTolerance {
    PhaseTolerance zero_free_fall, zero_contact, sine_free_fall, sine_contact;
    // Zero-action free fall against MuJoCo switched to Euler (ODE's
    // integrator); negative: not checked.
    PhaseTolerance zero_free_fall_euler;
};

// See TOLERANCES at the top.
RobotTolerance tolerance_for(const std::string& robot) {
    if (robot == "hopper") return {{1e-3, 1e-12}, {2e-2, 3e-2}, {3e-3, 3e-2}, {3e-2, 7e-2}, {1e-12, 1e-12}};
    if (robot == "walker2d") return {{1e-3, 1e-12}, {1.5e-2, 7e-2}, {5e-4, 3e-2}, {1.5e-2, 0.25}, {1e-12, 1e-12}};
    if (robot == "half_cheetah") return {{2.5e-4, 1e-2}, {5e-2, 0.15}, {5e-3, 6e-2}, {0.25, 0.6}, {-1, -1}};
    return {{3e-2, 0.3}, {5e-2, 0.5}, {3e-2, 0.4}, {0.3, 0.6}, {-1, -1}};
}

// The diagnostic run's step is this many times shorter.
constexpr int kRefinement = 10;
// Zero-action free fall: each difference above kConvergenceFloor must
// shrink to at most kConvergenceRatio of itself with the 10x shorter step
// (first order: 0.1), i.e. be the integrators' and not the models'.
constexpr double kConvergenceFloor = 1e-4;
constexpr double kConvergenceRatio = 0.2;

// Failures are counted, printed as they are found, and decide the exit status.
int g_failures = 0;
void failure(const std::string& what) {
    ++g_failures;
    std::printf("  FAIL %s\n", what.c_str());
}

// a with `digits` significant digits.
std::string fmt(int digits, double a) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.*g", digits, a);
    return buffer;
}

void check_close(const std::string& what, double mujoco, double pidail, double tolerance, json& mismatches) {
    if (std::fabs(mujoco - pidail) <= tolerance) return;
    failure(what + ": MuJoCo " + fmt(17, mujoco) + ", pidail " + fmt(17, pidail));
    mismatches.push_back({{"what", what}, {"mujoco", mujoco}, {"pidail", pidail}});
}

// ---------------------------------------------------------------- facts

// The MuJoCo joint of pidail's k-th hinge: planar roots have 3 joints
// before the hinges, the free root 1.
int first_hinge_joint(const RobotSpec& spec) {
    return spec.root == RootKind::planar ? 3 : 1;
}

json check_facts(const RobotSpec& spec, const mjModel* m) {
    json mismatches = json::array();
    const auto expect_int = [&](const std::string& what, int mujoco, int pidail) {
        if (mujoco == pidail) return;
        failure(what + ": MuJoCo " + std::to_string(mujoco) + ", pidail " + std::to_string(pidail));
        mismatches.push_back({{"what", what}, {"mujoco", mujoco}, {"pidail", pidail}});
    };
    expect_int("nq", m->nq, spec.nq());
    expect_int("nv", m->nv, spec.nv());
    expect_int("bodies", m->nbody - 1, static_cast<int>(spec.bodies.size()));
    expect_int("actuators", m->nu, static_cast<int>(spec.actuated_bodies.size()));
    if (!mismatches.empty()) return mismatches;  // the rest indexes by these

    check_close("timestep", m->opt.timestep, spec.timestep, kFactTolerance, mismatches);
    check_close("gravity", m->opt.gravity[2], spec.gravity, kFactTolerance, mismatches);
    const std::vector<double> q0 = pidail::legged::initial_qpos(spec);
    for (int i = 0; i < m->nq; ++i) {
        check_close("qpos0[" + std::to_string(i) + "]", m->qpos0[i], q0[static_cast<size_t>(i)], kFactTolerance,
                    mismatches);
    }
    // Hinges, in qpos order (body order).
    int j = first_hinge_joint(spec);
    for (size_t b = 0; b < spec.bodies.size(); ++b) {
        const auto& body = spec.bodies[b];
        if (!body.has_hinge) continue;
        const auto& h = body.hinge;
        const std::string name = mj_id2name(m, mjOBJ_JOINT, j) != nullptr ? mj_id2name(m, mjOBJ_JOINT, j) : "";
        if (name != h.name) failure("joint " + std::to_string(j) + " is '" + name + "' in MuJoCo, '" + h.name + "'");
        expect_int(h.name + " body", m->jnt_bodyid[j], static_cast<int>(b) + 1);
        expect_int(h.name + " limited", m->jnt_limited[j], 1);
        check_close(h.name + " lower", m->jnt_range[2 * j], h.lower, kFactTolerance, mismatches);
        check_close(h.name + " upper", m->jnt_range[2 * j + 1], h.upper, kFactTolerance, mismatches);
        for (int k = 0; k < 3; ++k) {
            check_close(h.name + " axis[" + std::to_string(k) + "]", m->jnt_axis[3 * j + k], h.axis[k], kFactTolerance,
                        mismatches);
            check_close(h.name + " anchor[" + std::to_string(k) + "]", m->jnt_pos[3 * j + k], h.anchor[k],
                        kFactTolerance, mismatches);
        }
        const int dof = m->jnt_dofadr[j];
        check_close(h.name + " damping", m->dof_damping[dof], h.damping, kFactTolerance, mismatches);
        check_close(h.name + " armature", m->dof_armature[dof], h.armature, kFactTolerance, mismatches);
        check_close(h.name + " stiffness", m->jnt_stiffness[j], h.stiffness, kFactTolerance, mismatches);
        check_close(h.name + " limit time constant", m->jnt_solref[mjNREF * j], spec.limit_time_constant,
                    kFactTolerance, mismatches);
        check_close(h.name + " limit damping ratio", m->jnt_solref[mjNREF * j + 1], spec.limit_damping_ratio,
                    kFactTolerance, mismatches);
        ++j;
    }
    // Actuators: joint (as its body) and gear, with ctrlrange [-1, 1].
    for (int a = 0; a < m->nu; ++a) {
        const std::string what = "actuator " + std::to_string(a);
        expect_int(what + " body", m->jnt_bodyid[m->actuator_trnid[2 * a]],
                   spec.actuated_bodies[static_cast<size_t>(a)] + 1);
        check_close(what + " gear", m->actuator_gear[6 * a], spec.gears[static_cast<size_t>(a)], kFactTolerance,
                    mismatches);
        expect_int(what + " ctrllimited", m->actuator_ctrllimited[a], 1);
        check_close(what + " ctrl lower", m->actuator_ctrlrange[2 * a], -1.0, kFactTolerance, mismatches);
        check_close(what + " ctrl upper", m->actuator_ctrlrange[2 * a + 1], 1.0, kFactTolerance, mismatches);
    }
    // Geoms per body, in order; the floor is geom 0 of the world. A
    // contact's friction is the larger of its geoms' (MuJoCo's default
    // mixing), and its margin the larger margin.
    const int floor = 0;
    check_close("floor friction", m->geom_friction[3 * floor], spec.floor_friction, kFactTolerance, mismatches);
    for (size_t b = 0; b < spec.bodies.size(); ++b) {
        const int mb = static_cast<int>(b) + 1;
        const auto& geoms = spec.bodies[b].geoms;
        expect_int(spec.bodies[b].name + " geoms", m->body_geomnum[mb], static_cast<int>(geoms.size()));
        for (size_t g = 0; g < geoms.size() && static_cast<int>(g) < m->body_geomnum[mb]; ++g) {
            const int mg = m->body_geomadr[mb] + static_cast<int>(g);
            const auto& gs = geoms[g];
            check_close(gs.name + " radius", m->geom_size[3 * mg], gs.radius, kFactTolerance, mismatches);
            check_close(gs.name + " friction", m->geom_friction[3 * mg], gs.friction, kFactTolerance, mismatches);
            check_close(gs.name + " contact margin", std::max(m->geom_margin[mg], m->geom_margin[floor]), gs.margin,
                        kFactTolerance, mismatches);
            if (gs.shape == pidail::legged::GeomSpec::Shape::capsule) {
                check_close(gs.name + " half-length", m->geom_size[3 * mg + 1], 0.5 * (gs.to - gs.from).norm(),
                            kFactTolerance, mismatches);
                const Vec3 mid = 0.5 * (gs.from + gs.to);
                for (int k = 0; k < 3; ++k) {
                    check_close(gs.name + " centre[" + std::to_string(k) + "]", m->geom_pos[3 * mg + k], mid[k],
                                kFactTolerance, mismatches);
                }
            }
        }
    }
    return mismatches;
}

// ---------------------------------------------------------------- masses

Mat3 mujoco_inertia(const mjModel* m, int b) {
    mjtNum r[9];
    mju_quat2Mat(r, m->body_iquat + 4 * b);
    Mat3 rotation;
    rotation << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
    const Vec3 principal(m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]);
    return rotation * principal.asDiagonal() * rotation.transpose();
}

json to_json(const Vec3& v) {
    return json::array({v.x(), v.y(), v.z()});
}
json to_json(const Mat3& t) {
    json rows = json::array();
    for (int i = 0; i < 3; ++i) rows.push_back(json::array({t(i, 0), t(i, 1), t(i, 2)}));
    return rows;
}

json check_masses(const RobotSpec& spec, const mjModel* m, const OdeRobot& robot) {
    json out;
    double mujoco_total = 0.0;
    for (int b = 1; b < m->nbody; ++b) mujoco_total += m->body_mass[b];
    const double total_error = std::fabs(mujoco_total - robot.total_mass()) / mujoco_total;
    out["total"] = {{"mujoco", mujoco_total}, {"pidail", robot.total_mass()}, {"relative_error", total_error}};
    if (total_error > kMassTolerance) {
        failure("total mass: MuJoCo " + fmt(17, mujoco_total) + " kg, pidail " + fmt(17, robot.total_mass()));
    }
    std::printf("  %-18s %12s %10s %10s %10s\n", "body", "mass kg", "rel.err", "centre m", "inertia");
    std::printf("  %-18s %12.6f %10.1e\n", "(total)", mujoco_total, total_error);
    const auto& masses = robot.body_masses();
    double worst = 0.0;
    json bodies = json::array();
    for (int b = 1; b < m->nbody && static_cast<size_t>(b - 1) < masses.size(); ++b) {
        const auto& p = masses[static_cast<size_t>(b - 1)];
        const std::string& name = spec.bodies[static_cast<size_t>(b - 1)].name;
        const double mass_error = std::fabs(m->body_mass[b] - p.mass) / m->body_mass[b];
        const Vec3 centre(m->body_ipos[3 * b], m->body_ipos[3 * b + 1], m->body_ipos[3 * b + 2]);
        const double centre_error = (centre - p.centre).cwiseAbs().maxCoeff();
        const Mat3 inertia = mujoco_inertia(m, b);
        const double inertia_error = (inertia - p.inertia).cwiseAbs().maxCoeff() / inertia.cwiseAbs().maxCoeff();
        worst = std::max({worst, mass_error, inertia_error});
        std::printf("  %-18s %12.6f %10.1e %10.1e %10.1e\n", name.c_str(), m->body_mass[b], mass_error, centre_error,
                    inertia_error);
        if (mass_error > kMassTolerance) {
            failure(name + " mass: MuJoCo " + fmt(17, m->body_mass[b]) + ", pidail " + fmt(17, p.mass));
        }
        if (centre_error > kCentreTolerance) failure(name + " centre of mass differs by " + fmt(3, centre_error));
        if (inertia_error > kMassTolerance) failure(name + " inertia differs by " + fmt(3, inertia_error));
        bodies.push_back(
            {{"name", name},
             {"mujoco", {{"mass", m->body_mass[b]}, {"centre", to_json(centre)}, {"inertia", to_json(inertia)}}},
             {"pidail", {{"mass", p.mass}, {"centre", to_json(p.centre)}, {"inertia", to_json(p.inertia)}}},
             {"mass_relative_error", mass_error},
             {"centre_abs_error", centre_error},
             {"inertia_relative_error", inertia_error}});
    }
    out["bodies"] = bodies;
    out["worst_relative_error"] = worst;
    return out;
}

// ---------------------------------------------------------------- runs

// qpos0 plus a fixed perturbation: the root 5 mm higher and tilted by
// 0.01 rad, each hinge moved by 0.015 .. 0.03 rad - into its range when it
// starts on or past a limit (Ant's ankles start 30 degrees outside theirs
// and stay outside).
std::vector<double> perturbed_start(const RobotSpec& spec) {
    std::vector<double> q = pidail::legged::initial_qpos(spec);
    size_t i = 0;
    if (spec.root == RootKind::planar) {
        q[1] += 0.005;
        q[2] += 0.01;
        i = 3;
    } else {
        q[2] += 0.005;
        // Tilt about the unit axis (0.6, 0.8, 0) by 0.02 rad: q = (cos, sin * axis), times qpos0's identity.
        const double half = 0.01;
        q[3] = std::cos(half);
        q[4] = 0.6 * std::sin(half);
        q[5] = 0.8 * std::sin(half);
        q[6] = 0.0;
        i = 7;
    }
    int k = 0;
    for (const auto& body : spec.bodies) {
        if (!body.has_hinge) continue;
        const double s = std::sin(1.3 * k + 0.7);
        const double size = 0.015 * (1.0 + std::fabs(s));
        double sign = s >= 0.0 ? 1.0 : -1.0;
        if (q[i] >= body.hinge.upper) sign = -1.0;
        if (q[i] <= body.hinge.lower) sign = 1.0;
        q[i] += sign * size;
        ++i;
        ++k;
    }
    return q;
}

// What one run records: per quantity (height, [rooty], hinges) its value
// at steps 0..kSteps, and per step whether any contact acted during it.
struct Trajectory {
    std::vector<std::vector<double>> values;
    std::vector<bool> contact;  // [t] for step t (1..kSteps); [0] false
};

std::vector<std::string> quantity_names(const RobotSpec& spec) {
    std::vector<std::string> names = {"height"};
    if (spec.root == RootKind::planar) names.push_back("rooty");
    for (const auto& b : spec.bodies) {
        if (b.has_hinge) names.push_back(b.hinge.name);
    }
    return names;
}

// Indices into qpos of the recorded quantities.
std::vector<int> quantity_indices(const RobotSpec& spec) {
    std::vector<int> idx;
    if (spec.root == RootKind::planar) {
        idx = {1, 2};
        for (int k = 0; k < spec.hinge_count(); ++k) idx.push_back(3 + k);
    } else {
        idx = {2};
        for (int k = 0; k < spec.hinge_count(); ++k) idx.push_back(7 + k);
    }
    return idx;
}

void record(Trajectory& tr, const std::vector<int>& idx, const double* qpos) {
    if (tr.values.empty()) tr.values.resize(idx.size());
    for (size_t k = 0; k < idx.size(); ++k) tr.values[k].push_back(qpos[idx[k]]);
}

double action_value(bool sine, int t, int i, double dt) {
    return sine ? 0.5 * std::sin(2.0 * M_PI * t * dt * 1.5 + i) : 0.0;
}

Trajectory run_mujoco(const mjModel* m, const RobotSpec& spec, const std::vector<double>& q0, bool sine) {
    mjData* d = mj_makeData(m);
    mj_resetData(m, d);
    std::copy(q0.begin(), q0.end(), d->qpos);
    std::fill(d->qvel, d->qvel + m->nv, 0.0);
    mj_forward(m, d);
    const std::vector<int> idx = quantity_indices(spec);
    const double dt = spec.timestep * spec.frame_skip;
    Trajectory tr;
    record(tr, idx, d->qpos);
    tr.contact.push_back(false);
    for (int t = 0; t < kSteps; ++t) {
        for (int i = 0; i < m->nu; ++i) d->ctrl[i] = action_value(sine, t, i, dt);
        bool touched = false;
        for (int k = 0; k < spec.frame_skip; ++k) {
            mj_step(m, d);
            // The contacts mj_step found for the state it started from.
            touched = touched || d->ncon > 0;
        }
        record(tr, idx, d->qpos);
        tr.contact.push_back(touched);
    }
    mj_deleteData(d);
    return tr;
}

// The lowest point of any of the robot's collision shapes (margin
// included) above the floor, from pidail's bodies.
double ground_clearance(const RobotSpec& spec, const OdeRobot& robot) {
    const auto bodies = robot.bodies();
    double lowest = INFINITY;
    for (size_t b = 0; b < spec.bodies.size(); ++b) {
        for (const auto& g : spec.bodies[b].geoms) {
            const Vec3 a = bodies[b].origin + bodies[b].rotation * g.from;
            const Vec3 c = bodies[b].origin + bodies[b].rotation * g.to;
            const double z = g.shape == pidail::legged::GeomSpec::Shape::sphere ? a.z() : std::min(a.z(), c.z());
            lowest = std::min(lowest, z - g.radius - g.margin);
        }
    }
    return lowest;
}

Trajectory run_pidail(OdeRobot& robot, const RobotSpec& spec, const std::vector<double>& q0, bool sine) {
    const std::vector<double> v0(static_cast<size_t>(robot.nv()), 0.0);
    robot.set_qpos_qvel(q0.data(), v0.data());
    const std::vector<int> idx = quantity_indices(spec);
    const double dt = spec.timestep * spec.frame_skip;
    std::vector<double> q(static_cast<size_t>(robot.nq()));
    std::vector<float> action(static_cast<size_t>(robot.action_dim()));
    Trajectory tr;
    robot.qpos(q.data());
    record(tr, idx, q.data());
    tr.contact.push_back(false);
    for (int t = 0; t < kSteps; ++t) {
        for (size_t i = 0; i < action.size(); ++i) {
            action[i] = static_cast<float>(action_value(sine, t, static_cast<int>(i), dt));
        }
        robot.step(action.data());
        robot.qpos(q.data());
        record(tr, idx, q.data());
        // Contact within this step: the shapes reached the floor by its end
        // (or pidail reports a floor force from its last physics step).
        bool touched = ground_clearance(spec, robot) <= 0.0;
        for (double f : robot.contact_forces()) touched = touched || f != 0.0;
        tr.contact.push_back(touched);
    }
    return tr;
}

struct PhaseDiff {
    int steps = 0;
    std::vector<double> per_quantity;  // max abs difference
    double height = 0.0, angle = 0.0;
    std::string worst_angle;
};

// Steps first..last (inclusive), per quantity.
PhaseDiff phase_diff(const Trajectory& a, const Trajectory& b, const std::vector<std::string>& names, int first,
                     int last) {
    PhaseDiff p;
    p.steps = std::max(0, last - first + 1);
    p.per_quantity.assign(names.size(), 0.0);
    for (size_t k = 0; k < names.size(); ++k) {
        for (int t = first; t <= last; ++t) {
            const double d = std::fabs(a.values[k][static_cast<size_t>(t)] - b.values[k][static_cast<size_t>(t)]);
            p.per_quantity[k] = std::max(p.per_quantity[k], d);
        }
        if (k == 0) {
            p.height = p.per_quantity[k];
        } else if (p.per_quantity[k] >= p.angle) {
            p.angle = p.per_quantity[k];
            p.worst_angle = names[k];
        }
    }
    return p;
}

json trajectory_json(const Trajectory& tr, const std::vector<std::string>& names) {
    json out;
    for (size_t k = 0; k < names.size(); ++k) out[names[k]] = tr.values[k];
    std::vector<int> contact(tr.contact.begin(), tr.contact.end());
    out["contact"] = contact;
    return out;
}

json phase_json(const PhaseDiff& p, const std::vector<std::string>& names) {
    json q;
    for (size_t k = 0; k < names.size(); ++k) q[names[k]] = p.per_quantity[k];
    return {{"steps", p.steps}, {"max_abs_diff", q}, {"height", p.height}, {"angle", p.angle}};
}

// The same robot with a physics step `factor` times shorter and as many
// more steps per env step (same dt; solref time constants unchanged).
RobotSpec refined_spec(RobotSpec spec, int factor) {
    spec.timestep /= factor;
    spec.frame_skip *= factor;
    return spec;
}

// The first step during which either simulator had a contact (kSteps + 1: none).
int first_contact_step(const Trajectory& a, const Trajectory& b) {
    for (int t = 1; t <= kSteps; ++t) {
        if (a.contact[static_cast<size_t>(t)] || b.contact[static_cast<size_t>(t)]) return t;
    }
    return kSteps + 1;
}

// One scenario: runs both simulators, MuJoCo-Euler and both with a 10x
// shorter step, splits at the first contact, prints the per-quantity table
// and checks the tolerances.
json compare_scenario(const RobotCase& rc, const RobotSpec& spec, const mjModel* m, OdeRobot& robot, bool sine) {
    const char* scenario = sine ? "sine" : "zero";
    const std::vector<double> q0 = perturbed_start(spec);
    const Trajectory mj = run_mujoco(m, spec, q0, sine);
    const Trajectory pd = run_pidail(robot, spec, q0, sine);

    mjModel* m_euler = mj_copyModel(nullptr, m);
    m_euler->opt.integrator = mjINT_EULER;
    const Trajectory mj_euler = run_mujoco(m_euler, spec, q0, sine);
    mj_deleteModel(m_euler);

    const RobotSpec fine = refined_spec(spec, kRefinement);
    mjModel* m_fine = mj_copyModel(nullptr, m);
    m_fine->opt.timestep = fine.timestep;
    const Trajectory mj_fine = run_mujoco(m_fine, fine, q0, sine);
    mj_deleteModel(m_fine);
    OdeRobot robot_fine(fine);
    const Trajectory pd_fine = run_pidail(robot_fine, fine, q0, sine);

    const std::vector<std::string> names = quantity_names(spec);
    const int first_contact = first_contact_step(mj, pd);
    const int fine_contact = first_contact_step(mj_fine, pd_fine);
    const PhaseDiff start = phase_diff(mj, pd, names, 0, 0);
    const PhaseDiff free_fall = phase_diff(mj, pd, names, 1, first_contact - 1);
    const PhaseDiff contact = phase_diff(mj, pd, names, first_contact, kSteps);
    const PhaseDiff euler_free = phase_diff(mj_euler, pd, names, 1, first_contact - 1);
    const PhaseDiff euler_contact = phase_diff(mj_euler, pd, names, first_contact, kSteps);
    const PhaseDiff fine_free = phase_diff(mj_fine, pd_fine, names, 1, fine_contact - 1);
    const PhaseDiff fine_after = phase_diff(mj_fine, pd_fine, names, fine_contact, kSteps);

    std::printf("\n  %s action: free fall steps 1-%d, contact from step %s (h/%d: %d)\n", scenario, first_contact - 1,
                first_contact <= kSteps ? std::to_string(first_contact).c_str() : "(none)", kRefinement, fine_contact);
    std::printf("  %-18s %11s %11s | %11s %11s | %11s %11s\n", "max |diff|", "free fall", "contact", "Euler:free",
                "Euler:cont", "h/10:free", "h/10:cont");
    for (size_t k = 0; k < names.size(); ++k) {
        std::printf("  %-18s %11.3e %11.3e | %11.3e %11.3e | %11.3e %11.3e\n", names[k].c_str(),
                    free_fall.per_quantity[k], contact.per_quantity[k], euler_free.per_quantity[k],
                    euler_contact.per_quantity[k], fine_free.per_quantity[k], fine_after.per_quantity[k]);
    }

    const RobotTolerance tol = tolerance_for(rc.name);
    const PhaseTolerance& free_tol = sine ? tol.sine_free_fall : tol.zero_free_fall;
    const PhaseTolerance& contact_tol = sine ? tol.sine_contact : tol.zero_contact;
    const auto check = [&](const PhaseDiff& p, const PhaseTolerance& t, const char* phase) {
        if (p.steps == 0) return;
        if (p.height > t.height) {
            failure(std::string(scenario) + " " + phase + ": height differs by " + fmt(4, p.height) + " m (tolerance " +
                    fmt(2, t.height) + ")");
        }
        if (p.angle > t.angle) {
            failure(std::string(scenario) + " " + phase + ": " + p.worst_angle + " differs by " + fmt(4, p.angle) +
                    " rad (tolerance " + fmt(2, t.angle) + ")");
        }
    };
    if (start.height > 1e-12 || start.angle > 1e-12) {
        failure(std::string(scenario) + ": the start states differ (pidail's set_qpos_qvel/qpos round trip)");
    }
    check(free_fall, free_tol, "free fall");
    check(contact, contact_tol, "contact");
    if (!sine && tol.zero_free_fall_euler.height >= 0.0)
        check(euler_free, tol.zero_free_fall_euler, "free fall (Euler)");
    if (!sine && std::string(rc.name) != "ant") {  // Ant: see TOLERANCES
        for (size_t k = 0; k < names.size(); ++k) {
            const double coarse = free_fall.per_quantity[k];
            if (coarse > kConvergenceFloor && fine_free.per_quantity[k] > kConvergenceRatio * coarse) {
                failure("zero free fall: " + names[k] + " differs by " + fmt(4, coarse) + " and with h/" +
                        std::to_string(kRefinement) + " by " + fmt(4, fine_free.per_quantity[k]) +
                        ": not a discretisation difference");
            }
        }
    }

    json out;
    out["action"] = sine ? "0.5*sin(2*pi*1.5*t*dt + i)" : "zero";
    out["start_qpos"] = q0;
    out["first_contact_step"] = first_contact <= kSteps ? json(first_contact) : json(nullptr);
    out["quantities"] = names;
    out["mujoco"] = trajectory_json(mj, names);
    out["pidail"] = trajectory_json(pd, names);
    out["free_fall"] = phase_json(free_fall, names);
    out["contact"] = phase_json(contact, names);
    out["tolerance"] = {{"free_fall", {{"height", free_tol.height}, {"angle", free_tol.angle}}},
                        {"contact", {{"height", contact_tol.height}, {"angle", contact_tol.angle}}}};
    out["diagnostic_mujoco_euler"] = {{"mujoco", trajectory_json(mj_euler, names)},
                                      {"free_fall", phase_json(euler_free, names)},
                                      {"contact", phase_json(euler_contact, names)}};
    out["diagnostic_refined"] = {{"refinement", kRefinement},
                                 {"first_contact_step", fine_contact <= kSteps ? json(fine_contact) : json(nullptr)},
                                 {"mujoco", trajectory_json(mj_fine, names)},
                                 {"pidail", trajectory_json(pd_fine, names)},
                                 {"free_fall", phase_json(fine_free, names)},
                                 {"contact", phase_json(fine_after, names)}};
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    std::string json_path;
    std::string models = PIDAIL_LEGGED_MODELS_DIR;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--models") == 0 && i + 1 < argc) {
            models = argv[++i];
        } else if (argv[i][0] != '-' && json_path.empty()) {
            json_path = argv[i];
        } else {
            std::fprintf(stderr, "usage: %s [OUT.json] [--models DIR]\n", argv[0]);
            return 2;
        }
    }
    std::printf("pidail legged robots (ODE) vs MuJoCo %d (models from %s)\n", mj_version(), models.c_str());
    json report;
    report["mujoco_version"] = mj_version();
    report["steps"] = kSteps;
    report["robots"] = json::array();
    for (const RobotCase& rc : pidail::compare::robot_cases()) {
        mjModel* m = pidail::compare::load_model(models, rc.xml);
        if (m == nullptr) return 2;
        const RobotSpec spec = rc.spec();
        const int before = g_failures;
        std::printf("\n=== %s (timestep %g s x %d = dt %g s)\n", rc.name, spec.timestep, spec.frame_skip,
                    spec.timestep * spec.frame_skip);
        json r;
        r["name"] = rc.name;
        r["dt"] = spec.timestep * spec.frame_skip;
        r["fact_mismatches"] = check_facts(spec, m);
        OdeRobot robot(spec);
        if (static_cast<int>(robot.body_masses().size()) == m->nbody - 1 && robot.nq() == m->nq) {
            r["masses"] = check_masses(spec, m, robot);
            r["scenarios"] =
                json::array({compare_scenario(rc, spec, m, robot, false), compare_scenario(rc, spec, m, robot, true)});
        } else {
            failure("the models do not correspond body for body: no mass or trajectory comparison");
        }
        r["failures"] = g_failures - before;
        report["robots"].push_back(r);
        mj_deleteModel(m);
    }
    // One line per robot: height (m) / worst angle (rad), each phase.
    std::printf("\nsummary: max |diff| pidail - MuJoCo, height m / angle rad (steps)\n");
    std::printf("%-13s %-27s %-27s %-27s %-27s\n", "robot", "zero: free fall", "zero: contact", "sine: free fall",
                "sine: contact");
    for (const json& r : report["robots"]) {
        if (!r.contains("scenarios")) continue;
        std::printf("%-13s", r["name"].get<std::string>().c_str());
        for (const json& sc : r["scenarios"]) {
            for (const char* phase : {"free_fall", "contact"}) {
                const json& p = sc[phase];
                char cell[64];
                std::snprintf(cell, sizeof(cell), "%.1e / %.1e (%d)", p["height"].get<double>(),
                              p["angle"].get<double>(), p["steps"].get<int>());
                std::printf(" %-27s", cell);
            }
        }
        std::printf("\n");
    }
    report["failures"] = g_failures;
    if (!json_path.empty()) {
        std::ofstream out(json_path);
        out << report.dump(1) << "\n";
        if (!out) {
            std::fprintf(stderr, "cannot write %s\n", json_path.c_str());
            return 2;
        }
        std::printf("\nwrote %s\n", json_path.c_str());
    }
    std::printf("\n%s: %d failure(s)\n", g_failures == 0 ? "PASS" : "FAIL", g_failures);
    return g_failures == 0 ? 0 : 1;
}
