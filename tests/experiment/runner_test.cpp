// The experiment runner and its reports on a small CartPole experiment:
// every planned run happens, pruned runs are paired with the seed's
// baseline, the statistics match a hand computation from the runs, the
// results folder holds what it should, and a cancel keeps what finished.
#include "experiment/runner.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "../data/expect_pidail_error.hpp"
#include "experiment/report.hpp"

namespace pidail {
namespace {

ExperimentConfig small() {
    return parse_experiment_config(R"({
        "demonstrators": [{"episodes": 4, "noise": {"kind": "indecisive", "epsilon": 0.8}}],
        "clusterers": [{"kind": "kmeans", "k": 20}, {"kind": "agglomerative", "n_clusters": 20}],
        "pruners": [{"method": "group_dispersion"}, {"method": "action_frequency", "keep_percent": 70}],
        "learner": {"kind": "bc", "epochs": 2},
        "seeds": 3,
        "evaluation": {"episodes": 2, "final_episodes": 3}})",
                                   "small");
}

TEST(ExperimentRunner, RunsEverySettingPairedWithItsSeedsBaseline) {
    const ExperimentResults r = run_experiment(small(), Progress());
    ASSERT_TRUE(r.complete);
    ASSERT_EQ(r.planned, 3 * (1 + 2 * 2));
    ASSERT_EQ(static_cast<int64_t>(r.runs.size()), r.planned);
    for (const RunRecord& run : r.runs) {
        EXPECT_EQ(run.curve.steps, (std::vector<int64_t>{1, 2}));  // BC: an evaluation per epoch
        EXPECT_TRUE(std::isfinite(run.final_return));
        EXPECT_GE(run.best_return, *std::min_element(run.curve.mean_returns.begin(), run.curve.mean_returns.end()));
        if (run.baseline()) {
            EXPECT_EQ(run.kept, run.transitions);
        } else {
            EXPECT_LE(run.kept, run.transitions);
            EXPECT_GT(run.quality.true_pos + run.quality.false_pos + run.quality.true_neg + run.quality.false_neg, 0);
        }
    }
    // The summary's paired difference, by hand for one setting.
    const std::vector<SettingSummary> s = summarise(r);
    ASSERT_EQ(s.size(), 4u);
    std::vector<double> diffs;
    for (const RunRecord& run : r.runs) {
        if (run.clusterer != s[1].clusterer || run.pruner != s[1].pruner) continue;
        for (const RunRecord& base : r.runs) {
            if (base.baseline() && base.seed == run.seed) diffs.push_back(run.final_return - base.final_return);
        }
    }
    ASSERT_EQ(diffs.size(), 3u);
    const double mean = (diffs[0] + diffs[1] + diffs[2]) / 3.0;
    double ss = 0.0;
    for (const double d : diffs) ss += (d - mean) * (d - mean);
    EXPECT_NEAR(s[1].final_difference.mean, mean, 1e-9);
    EXPECT_NEAR(s[1].final_difference.se, std::sqrt(ss / 2.0) / std::sqrt(3.0), 1e-9);
    EXPECT_FALSE(s[1].verdict.empty());

    const std::string dir = ::testing::TempDir() + "pidail-experiment-test";
    write_experiment_outputs(r, dir);
    for (const char* file : {"config.json", "runs.csv", "curves.csv", "results.json", "summary.md"}) {
        std::ifstream in(dir + "/" + file);
        EXPECT_TRUE(in.good()) << file;
    }
    std::ifstream runs(dir + "/runs.csv");
    int lines = 0;
    for (std::string line; std::getline(runs, line);) ++lines;
    EXPECT_EQ(lines, 1 + 15);
    std::stringstream md;
    md << std::ifstream(dir + "/summary.md").rdbuf();
    EXPECT_NE(md.str().find("| k-means k=20 | action_frequency |"), std::string::npos);
}

TEST(ExperimentRunner, ACancelKeepsTheRunsThatFinished) {
    int reports = 0;
    int finished_seen = 0;
    const Progress stop_soon([&](const ProgressReport& p) {
        finished_seen = static_cast<int>(p.done);
        return ++reports < 8 || p.done < 2;
    });
    const ExperimentResults r = run_experiment(small(), stop_soon);
    EXPECT_FALSE(r.complete);
    EXPECT_GE(r.runs.size(), 2u);
    EXPECT_LT(static_cast<int64_t>(r.runs.size()), r.planned);
    EXPECT_EQ(static_cast<int>(r.runs.size()), finished_seen);
}

TEST(ExperimentRunner, WhatCannotRunIsFoundBeforeRunningWithItsField) {
    auto rejects = [](const char* text, ErrorKind kind, const char* message) {
        EXPECT_PIDAIL_ERROR(kind, message, validate_experiment(parse_experiment_config(text, "bad")));
    };
    rejects(R"({"env": {"id": "Pong-v5"}})", ErrorKind::not_found, "config.env: ");
    rejects(R"({"demonstrators": [{"noise": {"kind": "gaussian"}}]})", ErrorKind::invalid_argument,
            "config.demonstrators[0].noise: noise.kind is Gaussian noise, which needs continuous actions");
    rejects(R"({"demonstrators": [{"policy": "/tmp/pidail-no-such-policy.npz"}]})", ErrorKind::not_found,
            "config.demonstrators[0].policy: ");
    rejects(R"({"env": {"id": "LunarLander-v3", "options": "continuous=1"}, "learner": {"kind": "dqfd"}})",
            ErrorKind::shape, "config.learner: the env's actions are Box(2); the value learners need discrete actions");
    rejects(R"({"learner": {"hidden": [65536, 65536, 65536]}})", ErrorKind::out_of_memory,
            "config.learner.hidden: a network of 4 x 65536 x 65536 x 65536 x 2 holds 8590524418 parameters");
    // The env's options go to the env, not to the expert (which takes none).
    validate_experiment(parse_experiment_config(R"({"env": {"options": "max_episode_steps=100"}})", "ok"));
    // An env with continuous actions gets the expert that acts in it.
    validate_experiment(
        parse_experiment_config(R"({"env": {"id": "LunarLander-v3", "options": "continuous=1"}})", "ok"));
    validate_experiment(small());
}

// The continuous imitation learners on a robot, with its built-in expert
// and a checkpoint of it as two demonstrators: every run trains, evaluates
// on schedule and scores; GAIL on two env copies.
TEST(ExperimentRunner, ContinuousSqilAndGailRunOnARobot) {
    for (const char* learner :
         {R"("learner": {"kind": "sqil_sac", "hidden": [32, 32], "total_steps": 1200, "learning_starts": 400})",
          R"("learner": {"kind": "gail", "copies": 2, "total_steps": 2048, "n_steps": 256, "demo_batch_size": 256})"}) {
        const std::string text = std::string(R"({"env": {"id": "HopperODE-v0", "options": "max_episode_steps=200"},
            "demonstrators": [{"episodes": 2}, {"options": "checkpoint=50000", "episodes": 2}],
            "clusterers": [{"kind": "kmeans", "k": 8}],
            "pruners": [{"method": "group_dispersion"}],
            )") + learner + R"(, "seeds": [0], "evaluation": {"episodes": 1, "every": 600, "final_episodes": 2}})";
        const ExperimentResults r = run_experiment(parse_experiment_config(text, "robot"), Progress());
        ASSERT_TRUE(r.complete) << learner;
        ASSERT_EQ(r.runs.size(), 2u);
        for (const RunRecord& run : r.runs) {
            EXPECT_GE(run.curve.steps.size(), 2u) << learner;
            EXPECT_TRUE(std::isfinite(run.final_return)) << learner;
        }
        const ExperimentConfig again = parse_experiment_config(experiment_config_json(r.config), "recorded");
        EXPECT_EQ(experiment_config_json(again), experiment_config_json(r.config)) << learner;
    }
}

TEST(ExperimentRunner, AContinuousLearnerOnTheWrongActionsIsNamed) {
    auto rejects = [](const char* text, const char* message) {
        EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, message,
                            validate_experiment(parse_experiment_config(text, "bad")));
    };
    rejects(R"({"learner": {"kind": "sqil_sac"}})",
            "config.learner: kind is \"sqil_sac\" (box actions) but the env's actions are Discrete(2)");
    rejects(R"({"env": {"id": "HopperODE-v0"}, "learner": {"kind": "sqil"}})",
            "config.learner: kind is \"sqil\" (discrete actions) but the env's actions are Box(3)");
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "config.learner.preset: no GAIL preset 'hoper'",
                        parse_experiment_config(R"({"learner": {"kind": "gail", "preset": "hoper"}})", "bad"));
    // Networks too large for SAC's actor (two outputs per action) or GAIL's discriminator are
    // found by the check, not by the run.
    EXPECT_PIDAIL_ERROR(
        ErrorKind::out_of_memory, "config.learner.hidden: a network of 11 x 11577 x 11577 x 6",
        validate_experiment(parse_experiment_config(
            R"({"env": {"id": "HopperODE-v0"}, "learner": {"kind": "sqil_sac", "hidden": [11577, 11577]}})", "bad")));
    EXPECT_PIDAIL_ERROR(
        ErrorKind::out_of_memory, "config.learner: a network of 14 x 65536 x 65536 x 1",
        validate_experiment(parse_experiment_config(
            R"({"env": {"id": "HopperODE-v0"}, "learner": {"kind": "gail", "reward_hidden": [65536, 65536]}})",
            "bad")));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "config.learner.temperature is not a field here",
                        parse_experiment_config(R"({"learner": {"kind": "sqil_sac", "temperature": 1}})", "bad"));
}

std::string read_all(const std::string& path) {
    std::stringstream s;
    s << std::ifstream(path).rdbuf();
    return s.str();
}

// A results folder holds one run's set or the previous one, never a mix:
// a write that fails part-way (a file-size limit standing in for a full
// disk, in a child process) or a name taken by a folder leaves the old set.
TEST(ExperimentRunner, AFailedWriteLeavesThePreviousResults) {
    const std::string dir = ::testing::TempDir() + "pidail-experiment-swap-test";
    ExperimentConfig first = small();
    first.seeds = {0};
    const ExperimentResults a = run_experiment(first, Progress());
    write_experiment_outputs(a, dir);
    const std::vector<std::string> names = {"config.json", "runs.csv", "curves.csv", "results.json", "summary.md"};
    std::vector<std::string> before;
    for (const std::string& n : names) before.push_back(read_all(dir + "/" + n));

    ExperimentConfig second = first;
    second.name = "the second run";
    second.seeds = {1, 2};
    const ExperimentResults b = run_experiment(second, Progress());
    const pid_t child = fork();
    if (child == 0) {
        std::signal(SIGXFSZ, SIG_IGN);               // a write past the limit then fails with EFBIG
        const rlim_t bytes = before[0].size() + 64;  // the new config.json fits, results.json does not
        const rlimit limit{bytes, bytes};
        setrlimit(RLIMIT_FSIZE, &limit);
        try {
            write_experiment_outputs(b, dir);
            _exit(1);
        } catch (const Error& e) {
            // The system's reason is in the message.
            const bool reason = std::string(e.what()).find("File too large") != std::string::npos;
            _exit(e.kind() == ErrorKind::io ? (reason ? 0 : 3) : 2);
        }
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(read_all(dir + "/" + names[i]), before[i]) << names[i];

    ASSERT_EQ(std::remove((dir + "/summary.md").c_str()), 0);
    ASSERT_EQ(::mkdir((dir + "/summary.md").c_str(), 0777), 0);
    EXPECT_PIDAIL_ERROR(ErrorKind::io, "summary.md' exists and is not a file", write_experiment_outputs(b, dir));
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ(read_all(dir + "/" + names[i]), before[i]) << names[i];
    ::rmdir((dir + "/summary.md").c_str());

    write_experiment_outputs(b, dir);
    EXPECT_NE(read_all(dir + "/config.json").find("the second run"), std::string::npos);
    EXPECT_NE(read_all(dir + "/summary.md"), before[4]);
}

TEST(MeanSe, SampleStandardErrorAndOneValue) {
    const MeanSe m = mean_se({1.0, 2.0, 6.0});
    EXPECT_DOUBLE_EQ(m.mean, 3.0);
    EXPECT_NEAR(m.se, std::sqrt(7.0) / std::sqrt(3.0), 1e-12);  // sample variance (4 + 1 + 9) / 2
    EXPECT_EQ(mean_se({5.0}).se, 0.0);
    EXPECT_TRUE(std::isnan(mean_se({}).mean));
}

}  // namespace
}  // namespace pidail
