// The ODE robots: masses from the models' geometry, qpos/qvel round trips
// through the simulated bodies, physics sanity (random actions stay finite,
// bounded and inside the joint limits; a passive robot comes to rest; with
// no contacts, damping or actuation, energy is kept), determinism on one or
// two threads, exact state restores, and the v5 task definitions (reward
// terms, observation layout, options, bad states).
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/random.hpp"
#include "env/legged/legged_env.hpp"
#include "env/legged/ode_robot.hpp"
#include "env/legged/robot_specs.hpp"
#include "env/registry.hpp"
#include "env/vector_env.hpp"

namespace pidail::legged {
namespace {

const Task kTasks[] = {Task::hopper, Task::walker2d, Task::half_cheetah, Task::ant};

std::string task_name(const ::testing::TestParamInfo<Task>& info) {
    std::string id = task_id(info.param);
    return id.substr(0, id.find("ODE"));
}

class Legged : public ::testing::TestWithParam<Task> {};

// Options that keep an episode going whatever the robot does (HalfCheetah
// never terminates and has no such key).
std::string endless(Task task, const char* more = "") {
    return std::string(task == Task::half_cheetah ? "" : "terminate_when_unhealthy=0 ") + more;
}

std::vector<float> random_action(int dim, Rng& rng) {
    std::vector<float> a(static_cast<size_t>(dim));
    for (float& v : a) v = static_cast<float>(2.0 * rng.uniform01() - 1.0);
    return a;
}

// Total masses as environments.md gives them from MuJoCo's inertiafromgeom
// rule (Hopper 15.82, Walker2d 23.68, HalfCheetah 14, Ant 0.911 kg), and
// body masses from its tables.
TEST(LeggedMasses, MatchTheModelsGeometry) {
    const OdeRobot hopper(hopper_spec());
    EXPECT_NEAR(hopper.total_mass(), 15.82, 0.01);
    const double hopper_parts[] = {3.665, 4.058, 2.781, 5.316};
    for (int b = 0; b < 4; ++b) EXPECT_NEAR(hopper.body_masses()[static_cast<size_t>(b)].mass, hopper_parts[b], 1e-3);
    const OdeRobot walker(walker2d_spec());
    EXPECT_NEAR(walker.total_mass(), 23.68, 0.01);
    EXPECT_NEAR(walker.body_masses()[3].mass, 3.167, 1e-3);
    EXPECT_NEAR(walker.body_masses()[6].mass, 3.167, 1e-3);
    const OdeRobot cheetah(half_cheetah_spec());
    EXPECT_NEAR(cheetah.total_mass(), 14.0, 1e-12);
    const double cheetah_parts[] = {4.663 + 1.587, 1.544, 1.587, 1.095, 1.438, 1.201, 0.885};
    for (int b = 0; b < 7; ++b) EXPECT_NEAR(cheetah.body_masses()[static_cast<size_t>(b)].mass, cheetah_parts[b], 2e-3);
    const OdeRobot ant(ant_spec());
    EXPECT_NEAR(ant.total_mass(), 0.91088, 1e-4);
    EXPECT_NEAR(ant.body_masses()[0].mass, 0.32725, 1e-4);
    EXPECT_EQ(ant.body_masses().size(), 13u);  // cfrc_ext's 13 bodies past the world
}

// Generalised coordinates survive the trip through ODE's bodies: this checks
// the forward kinematics, the frame map, and that ODE's hinge angle and rate
// have MuJoCo's signs.
TEST_P(Legged, QposAndQvelRoundTripThroughTheBodies) {
    OdeRobot robot(task_robot(GetParam()));
    Rng rng(7);
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<double> q = initial_qpos(robot.spec());
        std::vector<double> v(static_cast<size_t>(robot.nv()));
        for (double& x : q) x += 0.4 * (rng.uniform01() - 0.5);
        for (double& x : v) x = 2.0 * (rng.uniform01() - 0.5);
        if (robot.spec().root == RootKind::free) {
            const double n = std::sqrt(q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6]);
            for (int k = 3; k < 7; ++k) q[static_cast<size_t>(k)] /= n;
        }
        robot.set_qpos_qvel(q.data(), v.data());
        std::vector<double> q2(q.size()), v2(v.size());
        robot.qpos(q2.data());
        robot.qvel(v2.data());
        for (size_t i = 0; i < q.size(); ++i) EXPECT_NEAR(q2[i], q[i], 1e-9) << "qpos[" << i << "]";
        for (size_t i = 0; i < v.size(); ++i) EXPECT_NEAR(v2[i], v[i], 1e-9) << "qvel[" << i << "]";
    }
}

// Random actions: every value finite, speeds bounded, hinges within their
// ranges up to the limits' softness (0.2 rad: a soft limit is pressed past
// by full motor torque and by impacts, as MuJoCo's is). The million-step version is the
// benchmark BM_LeggedMillion in tests/bench/env_bench.cpp (bench_env --long).
TEST_P(Legged, RandomActionsStayFiniteBoundedAndWithinLimits) {
    auto env = make_env(task_id(GetParam()), endless(GetParam()).c_str());
    auto& legged = dynamic_cast<LeggedEnv&>(*env);
    const OdeRobot& robot = legged.robot();
    std::vector<float> obs(static_cast<size_t>(env->obs_dim()));
    std::vector<double> q(static_cast<size_t>(robot.nq()));
    Rng rng(11);
    env->reset(3, obs.data());
    double worst_excess = 0.0;
    double fastest = 0.0;
    for (int t = 0; t < 5000; ++t) {
        const std::vector<float> a = random_action(env->action_space().dim, rng);
        const StepResult r = env->step(a.data(), a.size(), obs.data());
        for (float o : obs) ASSERT_TRUE(std::isfinite(o));
        ASSERT_TRUE(std::isfinite(r.reward));
        robot.qpos(q.data());
        int i = robot.spec().root == RootKind::planar ? 3 : 7;
        for (const BodySpec& b : robot.spec().bodies) {
            if (!b.has_hinge) continue;
            const double angle = q[static_cast<size_t>(i++)];
            worst_excess = std::max({worst_excess, b.hinge.lower - angle, angle - b.hinge.upper});
        }
        fastest = std::max(fastest, robot.max_linear_speed());
        if (r.truncated) env->reset(kSeedNone, obs.data());
    }
    EXPECT_LT(worst_excess, 0.2);
    EXPECT_LT(fastest, 50.0);  // m/s: nothing here runs faster than a few
}

// With zero action a robot dropped from its start comes to rest on the floor
// (Hopper and Walker2d topple first: they cannot stand unpowered).
TEST_P(Legged, PassiveDropComesToRest) {
    auto env = make_env(task_id(GetParam()), endless(GetParam(), "max_episode_steps=0").c_str());
    const OdeRobot& robot = dynamic_cast<LeggedEnv&>(*env).robot();
    std::vector<float> obs(static_cast<size_t>(env->obs_dim()));
    env->reset(0, obs.data());
    const std::vector<float> zero(static_cast<size_t>(env->action_space().dim), 0.0f);
    const int steps = static_cast<int>(8.0 / (robot.spec().timestep * robot.spec().frame_skip));  // 8 s
    for (int t = 0; t < steps; ++t) env->step(zero.data(), zero.size(), obs.data());
    EXPECT_LT(robot.max_linear_speed(), 0.05);
    EXPECT_LT(robot.max_angular_speed(), 0.2);
    // Resting on the floor: the lowest point of the robot is at the contact
    // surface (within the soft contact's sag), not above it or deep inside.
    double lowest = 1e9;
    const std::vector<BodyMotion> bodies = robot.bodies();
    for (size_t b = 0; b < bodies.size(); ++b) {
        for (const GeomSpec& g : robot.spec().bodies[b].geoms) {
            for (const Vec3& p : {g.from, g.to}) {
                lowest = std::min(lowest, (bodies[b].origin + bodies[b].rotation * p).z() - g.radius - g.margin);
            }
        }
    }
    EXPECT_NEAR(lowest, 0.0, 0.01);
}

// The free dynamics: no floor, no damping, no actuation, joint ranges too
// wide to reach, no gravity. Energy (bodies and armature) is kept to 0.5%
// over 2 s from a random spin (measured: Hopper 1e-8, Walker2d 4e-8, Ant 1.3e-3
// relative). Joint springs are left out: they are integrated implicitly,
// which damps them (HalfCheetah's lose 3.7% over 2 s; docs/environments.md).
// With gravity back, the centre of mass flies as a point would.
TEST_P(Legged, FreeDynamicsKeepEnergy) {
    RobotSpec spec = task_robot(GetParam());
    spec.floor = false;
    spec.gravity = 0.0;
    for (BodySpec& b : spec.bodies) {
        b.hinge.damping = 0.0;
        b.hinge.stiffness = 0.0;
        b.hinge.lower = -3.0;
        b.hinge.upper = 3.0;
    }
    OdeRobot robot(spec);
    std::vector<double> q = initial_qpos(spec);
    std::vector<double> v(static_cast<size_t>(robot.nv()));
    Rng rng(5);
    for (double& x : v) x = rng.uniform01() - 0.5;
    robot.set_qpos_qvel(q.data(), v.data());
    const auto energy = [&] {
        double e = 0.0;
        const std::vector<BodyMotion> bodies = robot.bodies();
        for (size_t b = 0; b < bodies.size(); ++b) {
            const MassProperties& m = robot.body_masses()[b];
            const BodyMotion& s = bodies[b];
            const Vec3 lever = s.rotation * m.centre;
            const Vec3 v_centre = s.velocity + s.angular_velocity.cross(lever);
            const Mat3 inertia = s.rotation * m.inertia * s.rotation.transpose();
            e += 0.5 * m.mass * v_centre.squaredNorm() + 0.5 * s.angular_velocity.dot(inertia * s.angular_velocity);
            e += m.mass * -spec.gravity * (s.origin + lever).z();
        }
        std::vector<double> qp(static_cast<size_t>(robot.nq())), qv(static_cast<size_t>(robot.nv()));
        robot.qpos(qp.data());
        robot.qvel(qv.data());
        int iq = spec.root == RootKind::planar ? 3 : 7;
        int iv = spec.root == RootKind::planar ? 3 : 6;
        for (const BodySpec& b : spec.bodies) {
            if (!b.has_hinge) continue;
            e += 0.5 * b.hinge.armature * qv[static_cast<size_t>(iv)] * qv[static_cast<size_t>(iv)];
            e += 0.5 * b.hinge.stiffness * qp[static_cast<size_t>(iq)] * qp[static_cast<size_t>(iq)];
            ++iq;
            ++iv;
        }
        return e;
    };
    const auto momentum = [&] {
        Vec3 p = Vec3::Zero();
        const std::vector<BodyMotion> bodies = robot.bodies();
        for (size_t b = 0; b < bodies.size(); ++b) {
            const MassProperties& m = robot.body_masses()[b];
            const Vec3 lever = bodies[b].rotation * m.centre;
            p += m.mass * (bodies[b].velocity + bodies[b].angular_velocity.cross(lever));
        }
        return p;
    };
    const double e0 = energy();
    const Vec3 c0 = robot.centre_of_mass();
    const Vec3 u0 = momentum() / robot.total_mass();
    const std::vector<float> zero(static_cast<size_t>(robot.action_dim()), 0.0f);
    const double h = spec.timestep;
    const int steps = static_cast<int>(2.0 / (h * spec.frame_skip));
    double worst = 0.0;
    for (int t = 0; t < steps; ++t) {
        robot.step(zero.data());
        worst = std::max(worst, std::abs(energy() - e0));
    }
    EXPECT_LT(worst, 0.005 * e0) << "E0 " << e0;
    // No external force at all: momentum is kept and the centre of mass
    // drifts uniformly.
    EXPECT_LT((momentum() / robot.total_mass() - u0).norm(), 1e-9);
    EXPECT_LT((robot.centre_of_mass() - (c0 + u0 * steps * h * spec.frame_skip)).norm(), 1e-9);
}

TEST_P(Legged, CentreOfMassFallsAsAPointDoes) {
    RobotSpec spec = task_robot(GetParam());
    spec.floor = false;
    OdeRobot robot(spec);
    std::vector<double> q = initial_qpos(spec);
    std::vector<double> v(static_cast<size_t>(robot.nv()));
    Rng rng(6);
    for (double& x : v) x = rng.uniform01() - 0.5;
    robot.set_qpos_qvel(q.data(), v.data());
    Vec3 p = Vec3::Zero();
    const std::vector<BodyMotion> bodies = robot.bodies();
    for (size_t b = 0; b < bodies.size(); ++b) {
        const MassProperties& m = robot.body_masses()[b];
        p += m.mass * (bodies[b].velocity + bodies[b].angular_velocity.cross(bodies[b].rotation * m.centre));
    }
    const Vec3 c0 = robot.centre_of_mass();
    const Vec3 u0 = p / robot.total_mass();
    const std::vector<float> zero(static_cast<size_t>(robot.action_dim()), 0.0f);
    const int steps = static_cast<int>(1.0 / (spec.timestep * spec.frame_skip));
    for (int t = 0; t < steps; ++t) robot.step(zero.data());
    const double h = spec.timestep;
    const double t_end = steps * h * spec.frame_skip;
    const Vec3 expected = c0 + u0 * t_end + Vec3(0, 0, 0.5 * spec.gravity * t_end * t_end);
    // Symplectic Euler lags the exact fall by g h t / 2 (and hinge-limit
    // contacts between parts could only move the centre along with it).
    EXPECT_LT((robot.centre_of_mass() - expected).norm(), std::abs(spec.gravity) * h * t_end + 1e-6);
}

// The same seed gives the same episode bit for bit, one env at a time or 64
// copies stepped on one or two threads.
TEST_P(Legged, SameSeedSameTrajectoryOnOneOrTwoThreads) {
    const std::string id = task_id(GetParam());
    const auto run = [&](int threads) {
        std::vector<std::unique_ptr<Env>> envs;
        for (int i = 0; i < 8; ++i) envs.push_back(make_env(id, ""));
        VectorEnv vec(std::move(envs), threads);
        EXPECT_EQ(vec.threads(), threads);  // a robot is worth a thread even with 4 copies each
        const int obs_dim = vec.env(0).obs_dim();
        const int act_dim = vec.env(0).action_space().dim;
        std::vector<float> obs(static_cast<size_t>(8 * obs_dim)), trace;
        std::vector<double> rewards(8);
        std::vector<uint8_t> term(8), trunc(8);
        vec.reset(42, obs.data());
        Rng rng(1);
        for (int t = 0; t < 200; ++t) {
            std::vector<float> actions;
            for (int i = 0; i < 8; ++i) {
                const std::vector<float> a = random_action(act_dim, rng);
                actions.insert(actions.end(), a.begin(), a.end());
            }
            vec.step(actions.data(), obs.data(), rewards.data(), term.data(), trunc.data());
            trace.insert(trace.end(), obs.begin(), obs.end());
            for (double r : rewards) trace.push_back(static_cast<float>(r));
        }
        return trace;
    };
    const std::vector<float> one = run(1);
    const std::vector<float> two = run(2);
    ASSERT_EQ(one.size(), two.size());
    for (size_t i = 0; i < one.size(); ++i) ASSERT_EQ(one[i], two[i]) << "value " << i;
}

// A full state restores the world bit for bit; the short form (qpos, qvel)
// places the bodies by forward kinematics and agrees to rounding.
TEST_P(Legged, StateRestoresExactlyAndTheShortFormPlacesTheBodies) {
    auto env = make_env(task_id(GetParam()), endless(GetParam()).c_str());
    const auto& legged = dynamic_cast<const LeggedEnv&>(*env);
    std::vector<float> obs(static_cast<size_t>(env->obs_dim()));
    Rng rng(3);
    env->reset(9, obs.data());
    for (int t = 0; t < 40; ++t) {
        const std::vector<float> a = random_action(env->action_space().dim, rng);
        env->step(a.data(), a.size(), obs.data());
    }
    const std::vector<double> saved = env->state();
    EXPECT_EQ(saved.size(), env->state_size());
    const auto continue_for = [&](Rng r) {
        std::vector<float> out;
        for (int t = 0; t < 30; ++t) {
            const std::vector<float> a = random_action(env->action_space().dim, r);
            env->step(a.data(), a.size(), obs.data());
            out.insert(out.end(), obs.begin(), obs.end());
        }
        return out;
    };
    const Rng fork = rng;
    const std::vector<float> first = continue_for(fork);
    env->set_state(saved.data(), saved.size());
    const std::vector<double> restored = env->state();
    ASSERT_EQ(restored.size(), saved.size());
    for (size_t i = 0; i < saved.size(); ++i) ASSERT_EQ(restored[i], saved[i]) << "state[" << i << "]";
    const std::vector<float> again = continue_for(fork);
    ASSERT_EQ(first.size(), again.size());
    for (size_t i = 0; i < first.size(); ++i) ASSERT_EQ(first[i], again[i]) << "observation value " << i;

    const size_t short_len = 2 + static_cast<size_t>(legged.robot().nq() + legged.robot().nv());
    env->set_state(saved.data(), short_len);
    const std::vector<double> placed = env->state();
    for (size_t i = 0; i < short_len; ++i) EXPECT_NEAR(placed[i], saved[i], 1e-9) << "state[" << i << "]";
}

TEST_P(Legged, BadStatesAreRefusedAndChangeNothing) {
    auto env = make_env(task_id(GetParam()), "");
    std::vector<float> obs(static_cast<size_t>(env->obs_dim()));
    env->reset(1, obs.data());
    const std::vector<double> before = env->state();
    std::vector<double> bad = before;
    bad[4] = std::nan("");
    try {
        env->set_state(bad.data(), bad.size());
        FAIL() << "a NaN was taken";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::invalid_argument);
        EXPECT_NE(std::string(e.what()).find("state[4]"), std::string::npos) << e.what();
    }
    try {
        env->set_state(before.data(), before.size() - 1);
        FAIL() << "a short state was taken";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::shape);
    }
    EXPECT_EQ(env->state(), before);
}

// Values the simulation could not take are refused by index, before
// anything changes: huge speeds, positions, angles, quaternions ODE cannot
// normalise, in the short and the full form.
TEST_P(Legged, StatesBeyondTheSimulationsLimitsAreRefused) {
    auto env = make_env(task_id(GetParam()), "");
    const auto& legged = dynamic_cast<const LeggedEnv&>(*env);
    std::vector<float> obs(static_cast<size_t>(env->obs_dim()));
    env->reset(1, obs.data());
    const std::vector<double> before = env->state();
    const size_t nq = static_cast<size_t>(legged.robot().nq());
    const size_t short_len = 2 + nq + static_cast<size_t>(legged.robot().nv());
    const auto refused = [&](size_t index, double value, size_t len) {
        std::vector<double> bad = before;
        bad[index] = value;
        try {
            env->set_state(bad.data(), len);
            ADD_FAILURE() << "state[" << index << "] = " << value << " was taken";
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::invalid_argument);
            EXPECT_NE(std::string(e.what()).find("state[" + std::to_string(index)), std::string::npos) << e.what();
        }
        EXPECT_EQ(env->state(), before);
    };
    refused(2, 1e300, short_len);                  // x
    refused(2 + nq, 5e3, short_len);               // a root speed past 1e3 m/s
    refused(short_len - 1, 1e5, short_len);        // a hinge rate past 1e4 rad/s
    refused(short_len, 1e200, before.size());      // ODE body 0's position
    refused(short_len + 7, 1e300, before.size());  // its velocity
    refused(short_len + 3, 1e300, before.size());  // its quaternion
    if (legged.robot().spec().root == RootKind::free) {
        refused(5, 1e300, short_len);  // the root quaternion's w
        std::vector<double> zero = before;
        for (size_t k = 5; k < 9; ++k) zero[k] = 0.0;
        EXPECT_THROW(env->set_state(zero.data(), short_len), Error);
        EXPECT_EQ(env->state(), before);
    }
}

// Far from the origin the floor's ticks are still counted out (x + 0.5 ==
// x there): rendering returns.
TEST(LeggedRender, FarFromTheOriginStillDraws) {
    auto env = make_env("HopperODE-v0", "");
    std::vector<float> obs(11);
    env->reset(0, obs.data());
    std::vector<double> s = env->state();
    s[2] = 9e5;  // x, near the limit of 1e6
    const auto& legged = dynamic_cast<const LeggedEnv&>(*env);
    env->set_state(s.data(), 2 + static_cast<size_t>(legged.robot().nq() + legged.robot().nv()));
    std::vector<uint8_t> rgb(60 * 40 * 3);
    env->render(rgb.data(), 60, 40);
    EXPECT_NE(rgb[0], 0);
}

// One copy that diverges does not stop the others, whatever the threads:
// the others step, the failed copy reads as truncated with reward 0, the
// error names it, and it resets on the next call.
TEST(LeggedVector, AFailedCopyIsNamedAndTheOthersStep) {
    for (int threads : {1, 2}) {
        std::vector<std::unique_ptr<Env>> envs;
        for (int i = 0; i < 8; ++i) envs.push_back(make_env("HopperODE-v0", "terminate_when_unhealthy=0"));
        Env* doomed = envs[5].get();
        VectorEnv vec(std::move(envs), threads);
        std::vector<float> obs(8 * 11, 0.0f), actions(8 * 3, 0.0f);
        std::vector<double> rewards(8, -1.0);
        std::vector<uint8_t> term(8, 9), trunc(8, 9);
        vec.reset(0, obs.data());
        std::vector<double> s = doomed->state();
        const OdeRobot& robot = dynamic_cast<const LeggedEnv&>(*doomed).robot();
        const auto nq = static_cast<size_t>(robot.nq());
        s[2] = OdeRobot::kMaxPosition - 1.0;  // copy 5 at the edge of the world, heading out
        s[2 + nq] = 900.0;
        doomed->set_state(s.data(), 2 + nq + static_cast<size_t>(robot.nv()));
        try {
            vec.step(actions.data(), obs.data(), rewards.data(), term.data(), trunc.data());
            ADD_FAILURE() << "the step succeeded";
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::numeric);
            EXPECT_EQ(std::string(e.what()).rfind("copy 5: ", 0), 0u) << e.what();
        }
        for (int i = 0; i < 8; ++i) {
            EXPECT_EQ(trunc[static_cast<size_t>(i)], i == 5 ? 1 : 0) << "copy " << i << ", " << threads << " threads";
            if (i != 5) {
                EXPECT_NE(rewards[static_cast<size_t>(i)], -1.0);
            }
        }
        EXPECT_EQ(rewards[5], 0.0);
        vec.step(actions.data(), obs.data(), rewards.data(), term.data(), trunc.data());  // copy 5 resets
        EXPECT_EQ(trunc[5], 0);
    }
}

// An exploding state ends the episode with Error(numeric), and a reset
// brings the environment back.
TEST_P(Legged, DivergenceIsANumericErrorThatEndsTheEpisode) {
    auto env = make_env(task_id(GetParam()), "");
    const auto& legged = dynamic_cast<const LeggedEnv&>(*env);
    std::vector<float> obs(static_cast<size_t>(env->obs_dim()));
    env->reset(1, obs.data());
    std::vector<double> s = env->state();
    const size_t qvel_at = 2 + static_cast<size_t>(legged.robot().nq());
    // At the edge of the world and heading out: the next step leaves it.
    s[2] = OdeRobot::kMaxPosition - 1.0;
    s[qvel_at] = 900.0;
    env->set_state(s.data(), 2 + static_cast<size_t>(legged.robot().nq() + legged.robot().nv()));
    const std::vector<float> zero(static_cast<size_t>(env->action_space().dim), 0.0f);
    try {
        env->step(zero.data(), zero.size(), obs.data());
        FAIL() << "the step succeeded";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::numeric) << e.what();
    }
    EXPECT_TRUE(env->episode_over());
    env->reset(1, obs.data());
    const StepResult r = env->step(zero.data(), zero.size(), obs.data());
    EXPECT_TRUE(std::isfinite(r.reward));
}

// The reward is the sum of its info terms, and the info's positions follow
// qpos; observations hold qpos past x (Ant: past x, y) then qvel.
TEST_P(Legged, RewardIsTheSumOfItsTermsAndTheObservationIsV5s) {
    auto env = make_env(task_id(GetParam()), "");
    const auto& legged = dynamic_cast<const LeggedEnv&>(*env);
    const OdeRobot& robot = legged.robot();
    const std::vector<std::string>& names = env->info_names();
    std::vector<double> info(names.size());
    std::vector<float> obs(static_cast<size_t>(env->obs_dim()));
    Rng rng(2);
    env->reset(4, obs.data());
    for (int t = 0; t < 20 && !env->episode_over(); ++t) {
        const std::vector<float> a = random_action(env->action_space().dim, rng);
        const StepResult r = env->step(a.data(), a.size(), obs.data());
        env->info(info.data());
        double sum = 0.0;
        double ctrl = 0.0;
        for (size_t i = 0; i < names.size(); ++i) {
            if (names[i].rfind("reward_", 0) == 0) sum += info[i];
            if (names[i] == "reward_ctrl") ctrl = info[i];
        }
        EXPECT_NEAR(r.reward, sum, 1e-9);
        double squares = 0.0;
        for (float x : a) squares += static_cast<double>(x) * static_cast<double>(x);
        EXPECT_NEAR(ctrl, -legged.options().ctrl_cost_weight * squares, 1e-12);
        std::vector<double> q(static_cast<size_t>(robot.nq())), v(static_cast<size_t>(robot.nv()));
        robot.qpos(q.data());
        robot.qvel(v.data());
        EXPECT_EQ(info[0], q[0]);  // x_position
        const size_t skipped = robot.spec().root == RootKind::free ? 2 : 1;
        for (size_t i = skipped; i < q.size(); ++i) EXPECT_EQ(obs[i - skipped], static_cast<float>(q[i]));
        const bool clipped = GetParam() == Task::hopper || GetParam() == Task::walker2d;
        for (size_t i = 0; i < v.size(); ++i) {
            const double expected = clipped ? std::clamp(v[i], -10.0, 10.0) : v[i];
            EXPECT_EQ(obs[q.size() - skipped + i], static_cast<float>(expected));
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Robots, Legged, ::testing::ValuesIn(kTasks), task_name);

TEST(LeggedOptions, AreCheckedAndNamed) {
    const auto refused = [](const char* id, const char* options, ErrorKind kind, const char* names) {
        try {
            make_env(id, options);
            ADD_FAILURE() << options << " was taken";
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), kind) << options;
            EXPECT_NE(std::string(e.what()).find(names), std::string::npos) << e.what();
        }
    };
    refused("HopperODE-v0", "healthy_z_min=2 healthy_z_max=1", ErrorKind::invalid_argument, "healthy_z_min=2");
    refused("HopperODE-v0", "contact_cost_weight=1", ErrorKind::not_found, "contact_cost_weight");
    refused("HalfCheetahODE-v0", "healthy_reward=1", ErrorKind::not_found, "healthy_reward");
    refused("AntODE-v0", "frame_skip=0", ErrorKind::invalid_argument, "frame_skip=0");
    refused("Walker2dODE-v0", "reset_noise_scale=-1", ErrorKind::invalid_argument, "reset_noise_scale");
    auto ant = make_env("AntODE-v0", "include_cfrc_ext_in_observation=1");
    EXPECT_EQ(ant->obs_dim(), 105);
    EXPECT_EQ(make_env("AntODE-v0", "")->obs_dim(), 27);
    EXPECT_EQ(make_env("HopperODE-v0", "")->obs_dim(), 11);
    EXPECT_EQ(make_env("Walker2dODE-v0", "")->obs_dim(), 17);
    EXPECT_EQ(make_env("HalfCheetahODE-v0", "exclude_current_positions_from_observation=0")->obs_dim(), 18);
}

// Ant's contact forces: standing on its legs, the floor holds up its weight
// (the force terms of cfrc_ext sum to m g upwards), and the contact cost is
// v5's clipped sum of squares.
TEST(LeggedContactForces, CarryTheAntsWeight) {
    auto env = make_env("AntODE-v0", "reset_noise_scale=0 include_cfrc_ext_in_observation=1");
    const auto& legged = dynamic_cast<const LeggedEnv&>(*env);
    std::vector<float> obs(105);
    env->reset(0, obs.data());
    const std::vector<float> zero(8, 0.0f);
    for (int t = 0; t < 200; ++t) env->step(zero.data(), zero.size(), obs.data());
    const std::vector<double>& f = legged.robot().contact_forces();
    double up = 0.0;
    for (size_t b = 0; b < f.size() / 6; ++b) up += f[6 * b + 5];
    EXPECT_NEAR(up, legged.robot().total_mass() * 9.81, 0.02 * legged.robot().total_mass() * 9.81);
    for (size_t i = 0; i < 78; ++i) {
        EXPECT_EQ(obs[27 + i], static_cast<float>(std::clamp(f[i], -1.0, 1.0)));
    }
}

}  // namespace
}  // namespace pidail::legged
