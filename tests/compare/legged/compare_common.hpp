// Shared by the two MuJoCo comparison programs: the four robots (pidail's
// spec, the MuJoCo model file written from the same facts, the registry id
// and the v5 observation and health rules), and loading a model.
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "env/legged/robot_specs.hpp"

#ifndef PIDAIL_LEGGED_MODELS_DIR
#define PIDAIL_LEGGED_MODELS_DIR "models"
#endif

namespace pidail::compare {

struct RobotCase {
    const char* name;    // pidail's spec name
    const char* xml;     // file under the models directory
    const char* env_id;  // pidail's registry id
    // make_env options giving v5's default observation (Ant: cfrc_ext
    // included, 105 values; pidail's own default is v4's 27).
    const char* v5_options;
    legged::RobotSpec (*spec)();
};

inline const std::vector<RobotCase>& robot_cases() {
    static const std::vector<RobotCase> cases = {
        {"hopper", "hopper.xml", "HopperODE-v0", "", legged::hopper_spec},
        {"walker2d", "walker2d.xml", "Walker2dODE-v0", "", legged::walker2d_spec},
        {"half_cheetah", "half_cheetah.xml", "HalfCheetahODE-v0", "", legged::half_cheetah_spec},
        {"ant", "ant.xml", "AntODE-v0", "include_cfrc_ext_in_observation=true", legged::ant_spec},
    };
    return cases;
}

// Loads models_dir/xml; prints MuJoCo's message and returns null on failure.
inline mjModel* load_model(const std::string& models_dir, const char* xml) {
    const std::string path = models_dir + "/" + xml;
    char error[1000] = "";
    mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
    if (m == nullptr) std::fprintf(stderr, "cannot load %s: %s\n", path.c_str(), error);
    return m;
}

// Gymnasium v5's observation vector (default options) from qpos/qvel, and
// for Ant the clipped cfrc_ext of the robot's `bodies` bodies (MuJoCo's
// bodies 1.., the world left out). Returns its size.
inline size_t v5_observation(const std::string& robot, const double* qpos, int nq, const double* qvel, int nv,
                             const double* cfrc_ext, int bodies, std::vector<double>& obs) {
    obs.clear();
    const auto clip = [](double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); };
    if (robot == "ant") {
        for (int i = 2; i < nq; ++i) obs.push_back(qpos[i]);
        for (int i = 0; i < nv; ++i) obs.push_back(qvel[i]);
        for (int i = 0; i < 6 * bodies; ++i) obs.push_back(clip(cfrc_ext[i], -1.0, 1.0));
        return obs.size();
    }
    const bool clip_velocity = robot != "half_cheetah";
    for (int i = 1; i < nq; ++i) obs.push_back(qpos[i]);
    for (int i = 0; i < nv; ++i) obs.push_back(clip_velocity ? clip(qvel[i], -10.0, 10.0) : qvel[i]);
    return obs.size();
}

// Gymnasium v5's healthy condition (terminate_when_unhealthy, defaults).
inline bool v5_healthy(const std::string& robot, const double* qpos, int nq, const double* qvel, int nv) {
    if (robot == "hopper") {
        // all(-100 < state_vector()[2:] < 100), 0.7 < z, -0.2 < angle < 0.2
        for (int i = 2; i < nq + nv; ++i) {
            const double v = i < nq ? qpos[i] : qvel[i - nq];
            if (!(v > -100.0 && v < 100.0)) return false;
        }
        return qpos[1] > 0.7 && qpos[2] > -0.2 && qpos[2] < 0.2;
    }
    if (robot == "walker2d") return qpos[1] > 0.8 && qpos[1] < 2.0 && qpos[2] > -1.0 && qpos[2] < 1.0;
    if (robot == "half_cheetah") return true;
    for (int i = 0; i < nq; ++i) {
        if (!std::isfinite(qpos[i])) return false;
    }
    for (int i = 0; i < nv; ++i) {
        if (!std::isfinite(qvel[i])) return false;
    }
    return qpos[2] >= 0.2 && qpos[2] <= 1.0;
}

}  // namespace pidail::compare
