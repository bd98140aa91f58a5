// The robots' trained experts: the library holds exactly the policy files
// of src/demo/experts (byte for byte) and the manifest lists each of them
// with its return; each final expert does its task (it moves forward, and
// the hoppers and walkers stay up) and scores as documented on the
// manifest's own evaluation seeds; checkpoints are reached by their steps,
// and a missing one or a bad option is an error that lists what exists.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "demo/embedded_policies.hpp"
#include "demo/experts.hpp"
#include "env/registry.hpp"
#include "learn/evaluate.hpp"

namespace pidail {
namespace {

const std::string kExpertsDir = std::string(PIDAIL_FIXTURES_DIR) + "/../../src/demo/experts";
const char* const kRobots[] = {"HopperODE-v0", "Walker2dODE-v0", "HalfCheetahODE-v0", "AntODE-v0"};

struct ManifestRow {
    std::string env_id;
    int64_t steps = 0;  // 0: the final policy
    double mean_return = 0.0;
    double std_return = 0.0;
    int32_t episodes = 0;
    uint64_t seed = 0;
};

// experts.tsv: env_id, steps, mean_return, std_return, episodes, seed, then
// notes; '#' lines are comments.
std::vector<ManifestRow> manifest() {
    std::ifstream in(kExpertsDir + "/experts.tsv");
    EXPECT_TRUE(in.good()) << kExpertsDir;
    std::vector<ManifestRow> rows;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        ManifestRow r;
        fields >> r.env_id >> r.steps >> r.mean_return >> r.std_return >> r.episodes >> r.seed;
        EXPECT_FALSE(fields.fail()) << line;
        rows.push_back(r);
    }
    return rows;
}

std::string file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(TrainedExperts, TheLibraryHoldsTheCommittedFilesAndTheManifestListsThem) {
    size_t n = 0;
    const EmbeddedPolicy* all = embedded_policies(&n);
    const std::vector<ManifestRow> rows = manifest();
    EXPECT_EQ(rows.size(), n);
    for (size_t i = 0; i < n; ++i) {
        const std::string name =
            std::string(all[i].env_id) + (all[i].steps > 0 ? ".step" + std::to_string(all[i].steps) : "") + ".pidail";
        const std::string bytes = file_bytes(kExpertsDir + "/" + name);
        ASSERT_EQ(bytes.size(), all[i].size) << name;
        EXPECT_EQ(bytes, std::string(reinterpret_cast<const char*>(all[i].data), all[i].size)) << name;
        int listed = 0;
        for (const ManifestRow& r : rows) listed += r.env_id == all[i].env_id && r.steps == all[i].steps;
        EXPECT_EQ(listed, 1) << name;
    }
    for (const char* robot : kRobots) {
        int finals = 0;
        for (const ManifestRow& r : rows) finals += r.env_id == robot && r.steps == 0;
        EXPECT_EQ(finals, 1) << robot;
    }
}

// Plays `episodes` from `seed` with the policy, returning the mean return,
// the mean length and the mean final x_position.
struct Play {
    double mean_return = 0.0;
    double mean_length = 0.0;
    double mean_final_x = 0.0;
};

Play play(const Policy& policy, const std::string& env_id, int32_t episodes, uint64_t seed) {
    const std::unique_ptr<Env> env = make_env(env_id, nullptr);
    const std::vector<std::string>& names = env->info_names();
    const size_t x = static_cast<size_t>(std::find(names.begin(), names.end(), "x_position") - names.begin());
    EXPECT_LT(x, names.size());
    std::vector<float> obs(static_cast<size_t>(env->obs_dim()));
    std::vector<float> action(static_cast<size_t>(env->action_space().size()));
    std::vector<double> info(names.size());
    Play p;
    for (int32_t e = 0; e < episodes; ++e) {
        env->reset(seed + static_cast<uint64_t>(e), obs.data());
        double total = 0.0;
        int64_t steps = 0;
        for (;;) {
            policy.act(obs.data(), action.data());
            const StepResult r = env->step(action.data(), action.size(), obs.data());
            total += r.reward;
            ++steps;
            if (r.terminated || r.truncated) break;
        }
        env->info(info.data());
        p.mean_return += total / episodes;
        p.mean_length += static_cast<double>(steps) / episodes;
        p.mean_final_x += info[x] / episodes;
    }
    return p;
}

TEST(TrainedExperts, EachFinalExpertDoesItsTaskAndScoresAsDocumented) {
    const std::vector<ManifestRow> rows = manifest();
    for (const char* robot : kRobots) {
        const std::unique_ptr<Policy> expert = make_expert(robot, nullptr);
        const std::unique_ptr<Env> env = make_env(robot, nullptr);
        check_policy_fits(*expert, *env);
        const Play p = play(*expert, robot, 5, 1000000);
        std::printf("%s expert, 5 episodes: return %.1f, length %.1f, final x %.2f m\n", robot, p.mean_return,
                    p.mean_length, p.mean_final_x);
        // Forward: several metres in an episode (a standing robot stays near 0).
        EXPECT_GT(p.mean_final_x, 2.0) << robot;
        if (std::string(robot) == "HopperODE-v0" || std::string(robot) == "Walker2dODE-v0") {
            EXPECT_GT(p.mean_length, 800.0) << robot << " falls";
        }
        // The manifest's mean over its episodes, whose first five these are:
        // within four standard errors of five episodes.
        for (const ManifestRow& r : rows) {
            if (r.env_id != robot || r.steps != 0) continue;
            EXPECT_EQ(r.seed, 1000000u);
            EXPECT_NEAR(p.mean_return, r.mean_return, 4.0 * r.std_return / std::sqrt(5.0) + 1.0) << robot;
        }
    }
}

TEST(TrainedExperts, CheckpointsAreReachedByTheirStepsAndScoreBelowTheFinal) {
    const std::vector<ManifestRow> rows = manifest();
    for (const char* robot : kRobots) {
        double final_return = 0.0;
        for (const ManifestRow& r : rows) {
            if (r.env_id == robot && r.steps == 0) final_return = r.mean_return;
        }
        int checkpoints = 0;
        for (const ManifestRow& r : rows) {
            if (r.env_id != robot || r.steps == 0) continue;
            ++checkpoints;
            const std::unique_ptr<Policy> p = make_expert(robot, ("checkpoint=" + std::to_string(r.steps)).c_str());
            EXPECT_LT(r.mean_return, final_return) << robot << " checkpoint " << r.steps;
            const Play one = play(*p, robot, 1, 1000000);
            EXPECT_TRUE(std::isfinite(one.mean_return));
        }
        EXPECT_GE(checkpoints, 2) << robot << ": demonstrators of known lesser quality";
    }
    EXPECT_PIDAIL_ERROR(ErrorKind::not_found, "checkpoint is 3; the HopperODE-v0 expert has checkpoints after ",
                        make_expert("HopperODE-v0", "checkpoint=3"));
    EXPECT_PIDAIL_ERROR(ErrorKind::not_found, "has no option 'steps'", make_expert("AntODE-v0", "steps=3"));
    EXPECT_PIDAIL_ERROR(ErrorKind::not_found, "built-in experts exist for CartPole-v1, LunarLander-v3",
                        make_expert("Pendulum-v1", nullptr));
}

// The continuous lander's trained expert is an option of its heuristic one,
// and lands: its return on the manifest's first 20 evaluation seeds.
TEST(TrainedExperts, TheLandersSacExpertIsAnOptionOfTheHeuristicOne) {
    const std::unique_ptr<Policy> sac = make_expert("LunarLander-v3", "continuous=1 trained=1");
    const std::unique_ptr<Env> env = make_env("LunarLander-v3", "continuous=1");
    const EvalResult r = evaluate(*sac, *env, 20, 1000000);
    std::printf("LunarLander-v3 trained expert, 20 episodes: %.1f\n", r.mean_return);
    EXPECT_GT(r.mean_return, 200.0);
    for (const ManifestRow& row : manifest()) {
        if (row.env_id == "LunarLander-v3" && row.steps == 0) {
            EXPECT_NEAR(r.mean_return, row.mean_return, 4.0 * row.std_return / std::sqrt(20.0) + 1.0);
        }
    }
    const std::unique_ptr<Policy> early = make_expert("LunarLander-v3", "continuous=1 trained=1 checkpoint=30000");
    EXPECT_LT(evaluate(*early, *env, 20, 1000000).mean_return, r.mean_return);
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "trained=1 is the SAC expert of the continuous lander",
                        make_expert("LunarLander-v3", "trained=1"));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "checkpoints belong to the trained expert",
                        make_expert("LunarLander-v3", "continuous=1 checkpoint=30000"));
    // The heuristic stays the default.
    EXPECT_EQ(make_expert("LunarLander-v3", "continuous=1")->obs_dim(), 8);
}

}  // namespace
}  // namespace pidail
