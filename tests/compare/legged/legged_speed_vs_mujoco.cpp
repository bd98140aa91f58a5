// Env steps per second on one core: MuJoCo's C API running Gymnasium's v5
// loop, and pidail's ODE port of each robot.
//
//   cmake --build build/release --target legged_speed_vs_mujoco
//   build/release/tests/compare/legged/legged_speed_vs_mujoco [OUT.json] [--seconds S] [--models DIR]
//
// A benchmark, not a test: ctest does not run it. The process pins itself
// to the CPU it starts on. Per robot, each side runs for about S seconds
// (default 2) after a short warm-up:
//  * MuJoCo: per env step ctrl = uniform random actions in [-1, 1],
//    frame_skip mj_step calls, mj_rnePostConstraint (Gymnasium's
//    do_simulation calls it on every step), the v5 observation vector from
//    qpos/qvel (and clipped cfrc_ext for Ant) and the x velocity; reset on
//    v5's unhealthy condition or after 1000 steps (mj_resetData, v5's reset
//    noise, mj_forward).
//  * pidail: the registered env (make_env("HopperODE-v0", "") etc.; Ant with
//    "include_cfrc_ext_in_observation=true", v5's 105 values) with the same
//    random actions; while the registry does not know the id, the
//    same loop as MuJoCo's around OdeRobot (step, qpos/qvel, observation,
//    health, reset). The table says which one ran.
#include <nlohmann/json.hpp>
#include <sched.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "compare_common.hpp"
#include "core/error.hpp"
#include "env/env.hpp"
#include "env/legged/kinematics.hpp"
#include "env/legged/ode_robot.hpp"
#include "env/registry.hpp"

namespace {

using pidail::compare::RobotCase;
using Clock = std::chrono::steady_clock;

constexpr int kMaxEpisodeSteps = 1000;
constexpr uint64_t kSeed = 12345;

// v5's reset noise: Hopper and Walker2d U(-5e-3, 5e-3) on qpos and qvel;
// HalfCheetah and Ant U(-0.1, 0.1) on qpos and 0.1 N(0, 1) on qvel.
void reset_noise(const std::string& robot, std::mt19937_64& rng, double* qpos, int nq, double* qvel, int nv) {
    const bool small = robot == "hopper" || robot == "walker2d";
    const double scale = small ? 5e-3 : 0.1;
    std::uniform_real_distribution<double> uniform(-scale, scale);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int i = 0; i < nq; ++i) qpos[i] += uniform(rng);
    for (int i = 0; i < nv; ++i) qvel[i] += small ? uniform(rng) : scale * normal(rng);
}

// Anything that can take one env step with a random action.
class Stepper {
public:
    virtual ~Stepper() = default;
    virtual void step() = 0;
    virtual size_t obs_dim() const = 0;
    int64_t resets = 0;
    int64_t failures = 0;   // simulation errors (reset and carried on)
    double checksum = 0.0;  // keeps the observation alive
};

class MujocoStepper : public Stepper {
public:
    MujocoStepper(const std::string& robot, const mjModel* m, int frame_skip)
        : robot_(robot), m_(m), d_(mj_makeData(m)), frame_skip_(frame_skip), rng_(kSeed) {
        reset();
    }
    ~MujocoStepper() override { mj_deleteData(d_); }
    size_t obs_dim() const override { return obs_.size(); }
    void step() override {
        for (int i = 0; i < m_->nu; ++i) d_->ctrl[i] = action_(rng_);
        const double x_before = d_->qpos[0];
        for (int k = 0; k < frame_skip_; ++k) mj_step(m_, d_);
        mj_rnePostConstraint(m_, d_);
        const double dt = m_->opt.timestep * frame_skip_;
        pidail::compare::v5_observation(robot_, d_->qpos, m_->nq, d_->qvel, m_->nv, d_->cfrc_ext + 6, m_->nbody - 1,
                                        obs_);
        checksum += obs_[0] + (d_->qpos[0] - x_before) / dt;
        ++steps_;
        if (!pidail::compare::v5_healthy(robot_, d_->qpos, m_->nq, d_->qvel, m_->nv) || steps_ >= kMaxEpisodeSteps) {
            reset();
        }
    }

private:
    void reset() {
        mj_resetData(m_, d_);
        reset_noise(robot_, rng_, d_->qpos, m_->nq, d_->qvel, m_->nv);
        mj_forward(m_, d_);
        steps_ = 0;
        ++resets;
    }
    std::string robot_;
    const mjModel* m_;
    mjData* d_;
    int frame_skip_;
    std::mt19937_64 rng_;
    std::uniform_real_distribution<double> action_{-1.0, 1.0};
    std::vector<double> obs_;
    int steps_ = 0;
};

class EnvStepper : public Stepper {
public:
    explicit EnvStepper(std::unique_ptr<pidail::Env> env)
        : env_(std::move(env)),
          obs_(static_cast<size_t>(env_->obs_dim())),
          action_(static_cast<size_t>(env_->action_space().dim)),
          rng_(kSeed) {
        env_->reset(kSeed, obs_.data());
    }
    size_t obs_dim() const override { return obs_.size(); }
    void step() override {
        for (float& a : action_) a = static_cast<float>(uniform_(rng_));
        try {
            const pidail::StepResult r = env_->step(action_.data(), action_.size(), obs_.data());
            checksum += static_cast<double>(obs_[0]) + r.reward;
            if (r.terminated || r.truncated) {
                env_->reset(pidail::kSeedNone, obs_.data());
                ++resets;
            }
        } catch (const pidail::Error&) {
            ++failures;
            env_->reset(pidail::kSeedNone, obs_.data());
            ++resets;
        }
    }

private:
    std::unique_ptr<pidail::Env> env_;
    std::vector<float> obs_, action_;
    std::mt19937_64 rng_;
    std::uniform_real_distribution<double> uniform_{-1.0, 1.0};
};

// Until the registry has the ODE ids: MuJoCo's loop around OdeRobot.
class RobotStepper : public Stepper {
public:
    RobotStepper(const std::string& robot, pidail::legged::RobotSpec spec)
        : robot_(robot),
          sim_(std::move(spec)),
          qpos_(static_cast<size_t>(sim_.nq())),
          qvel_(static_cast<size_t>(sim_.nv())),
          action_(static_cast<size_t>(sim_.action_dim())),
          rng_(kSeed) {
        reset();
    }
    size_t obs_dim() const override { return obs_.size(); }
    void step() override {
        for (float& a : action_) a = static_cast<float>(uniform_(rng_));
        const double x_before = qpos_[0];
        try {
            sim_.step(action_.data());
        } catch (const pidail::Error&) {
            ++failures;
            reset();
            return;
        }
        sim_.qpos(qpos_.data());
        sim_.qvel(qvel_.data());
        const double dt = sim_.spec().timestep * sim_.spec().frame_skip;
        const auto& forces = sim_.contact_forces();
        pidail::compare::v5_observation(robot_, qpos_.data(), sim_.nq(), qvel_.data(), sim_.nv(), forces.data(),
                                        static_cast<int>(forces.size() / 6), obs_);
        checksum += obs_[0] + (qpos_[0] - x_before) / dt;
        ++steps_;
        if (!pidail::compare::v5_healthy(robot_, qpos_.data(), sim_.nq(), qvel_.data(), sim_.nv()) ||
            steps_ >= kMaxEpisodeSteps) {
            reset();
        }
    }

private:
    void reset() {
        qpos_ = pidail::legged::initial_qpos(sim_.spec());
        std::fill(qvel_.begin(), qvel_.end(), 0.0);
        reset_noise(robot_, rng_, qpos_.data(), sim_.nq(), qvel_.data(), sim_.nv());
        sim_.set_qpos_qvel(qpos_.data(), qvel_.data());
        steps_ = 0;
        ++resets;
    }
    std::string robot_;
    pidail::legged::OdeRobot sim_;
    std::vector<double> qpos_, qvel_, obs_;
    std::vector<float> action_;
    std::mt19937_64 rng_;
    std::uniform_real_distribution<double> uniform_{-1.0, 1.0};
    int steps_ = 0;
};

struct Rate {
    double steps_per_second = 0.0;
    int64_t steps = 0;
    double seconds = 0.0;
};

Rate measure(Stepper& s, double seconds) {
    constexpr int kBatch = 100;
    for (int i = 0; i < 2 * kBatch; ++i) s.step();  // warm-up
    const auto start = Clock::now();
    int64_t steps = 0;
    double elapsed = 0.0;
    do {
        for (int i = 0; i < kBatch; ++i) s.step();
        steps += kBatch;
        elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    } while (elapsed < seconds);
    return {static_cast<double>(steps) / elapsed, steps, elapsed};
}

}  // namespace

int main(int argc, char** argv) {
    std::string json_path;
    std::string models = PIDAIL_LEGGED_MODELS_DIR;
    double seconds = 2.0;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--models") == 0 && i + 1 < argc) {
            models = argv[++i];
        } else if (std::strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) {
            seconds = std::atof(argv[++i]);
        } else if (argv[i][0] != '-' && json_path.empty()) {
            json_path = argv[i];
        } else {
            std::fprintf(stderr, "usage: %s [OUT.json] [--seconds S] [--models DIR]\n", argv[0]);
            return 2;
        }
    }
    const int cpu = sched_getcpu();
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    const bool pinned = sched_setaffinity(0, sizeof(set), &set) == 0;
    std::printf("env steps/s on one core (%s CPU %d), ~%.1f s per measurement, MuJoCo %d\n",
                pinned ? "pinned to" : "not pinned, on", cpu, seconds, mj_version());
    std::printf("%-13s %14s %14s %9s %8s   %s\n", "robot", "MuJoCo C API", "pidail", "pidail/MJ", "obs dim",
                "pidail side");

    nlohmann::json report;
    report["mujoco_version"] = mj_version();
    report["seconds_per_measurement"] = seconds;
    report["robots"] = nlohmann::json::array();
    for (const RobotCase& rc : pidail::compare::robot_cases()) {
        mjModel* m = pidail::compare::load_model(models, rc.xml);
        if (m == nullptr) return 2;
        const pidail::legged::RobotSpec spec = rc.spec();
        MujocoStepper mujoco(rc.name, m, spec.frame_skip);
        const Rate mj = measure(mujoco, seconds);

        std::unique_ptr<Stepper> ours;
        std::string side = std::string("make_env(\"") + rc.env_id + "\", \"" + rc.v5_options + "\")";
        try {
            ours = std::make_unique<EnvStepper>(pidail::make_env(rc.env_id, rc.v5_options));
        } catch (const pidail::Error&) {
            side = std::string("OdeRobot (") + rc.env_id + " not registered yet)";
            ours = std::make_unique<RobotStepper>(rc.name, spec);
        }
        const Rate pd = measure(*ours, seconds);
        const double ratio = pd.steps_per_second / mj.steps_per_second;
        std::printf("%-13s %14.0f %14.0f %9.2f %4zu/%-3zu   %s; resets %lld/%lld, sim errors %lld\n", rc.name,
                    mj.steps_per_second, pd.steps_per_second, ratio, mujoco.obs_dim(), ours->obs_dim(), side.c_str(),
                    static_cast<long long>(mujoco.resets), static_cast<long long>(ours->resets),
                    static_cast<long long>(ours->failures));
        report["robots"].push_back({{"name", rc.name},
                                    {"frame_skip", spec.frame_skip},
                                    {"mujoco",
                                     {{"steps_per_second", mj.steps_per_second},
                                      {"steps", mj.steps},
                                      {"seconds", mj.seconds},
                                      {"resets", mujoco.resets}}},
                                    {"pidail",
                                     {{"steps_per_second", pd.steps_per_second},
                                      {"steps", pd.steps},
                                      {"seconds", pd.seconds},
                                      {"resets", ours->resets},
                                      {"simulation_errors", ours->failures},
                                      {"side", side}}},
                                    {"obs_dim", {{"mujoco", mujoco.obs_dim()}, {"pidail", ours->obs_dim()}}},
                                    {"ratio_pidail_over_mujoco", ratio},
                                    {"checksum", mujoco.checksum + ours->checksum}});
        mj_deleteModel(m);
    }
    if (!json_path.empty()) {
        std::ofstream out(json_path);
        out << report.dump(1) << "\n";
        if (!out) {
            std::fprintf(stderr, "cannot write %s\n", json_path.c_str());
            return 2;
        }
        std::printf("wrote %s\n", json_path.c_str());
    }
    return 0;
}
