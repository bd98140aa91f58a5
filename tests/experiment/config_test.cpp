// The experiment configuration: defaults for everything, every kind of bad
// field rejected with its path, and the resolved configuration written back
// as JSON that parses to the same experiment.
#include "experiment/config.hpp"

#include <gtest/gtest.h>

#include "../data/expect_pidail_error.hpp"

namespace pidail {
namespace {

TEST(ExperimentConfig, AnEmptyObjectIsTheDefaultExperiment) {
    const ExperimentConfig c = parse_experiment_config("{}", "empty.json");
    EXPECT_EQ(c.env_id, "CartPole-v1");
    ASSERT_EQ(c.demonstrators.size(), 1u);
    EXPECT_EQ(c.demonstrators[0].policy, "expert");
    EXPECT_EQ(c.demonstrators[0].episodes, 20);
    ASSERT_EQ(c.clusterers.size(), 1u);
    EXPECT_EQ(c.clusterers[0].kmeans.k, 50);
    EXPECT_EQ(c.clusterers[0].name, "k-means k=50");
    ASSERT_EQ(c.pruners.size(), 1u);
    EXPECT_EQ(c.pruners[0].options.method, PruneMethod::group_dispersion);
    EXPECT_EQ(c.learner.kind, LearnerConfig::Kind::bc);
    EXPECT_EQ(c.seeds, (std::vector<uint64_t>{0, 1, 2, 3, 4}));
    EXPECT_EQ(c.evaluation.every, 1);  // BC: every epoch
}

TEST(ExperimentConfig, FieldsAreRead) {
    const ExperimentConfig c = parse_experiment_config(R"({
        "name": "lander", "env": {"id": "LunarLander-v3", "options": "continuous=0"},
        "demonstrators": [{"episodes": 7, "seed": 3, "noise": {"kind": "indecisive", "epsilon": 0.7, "regions": 9,
                           "region_fraction": 0.25}},
                          {"policy": "clone.npz", "episodes": 2}],
        "clusterers": [{"kind": "agglomerative", "linkage": "complete", "metric": "l1", "distance_threshold": 2.5}],
        "pruners": [{"method": "action_value", "value_source": "fitted_q", "fitted_q_steps": 300, "keep_percent": 40,
                     "threshold": "otsu"}],
        "learner": {"kind": "dqfd", "total_steps": 2000, "hidden": [32, 32], "n_step": 3},
        "seeds": [4, 8],
        "evaluation": {"episodes": 3, "every": 500, "final_episodes": 7, "seed": 9}})",
                                                       "lander.json");
    EXPECT_EQ(c.env_options, "continuous=0");
    EXPECT_EQ(c.demonstrators[0].noise.kind, NoiseKind::indecisive);
    EXPECT_EQ(c.demonstrators[0].noise.regions, 9);
    EXPECT_EQ(c.demonstrators[1].policy, "clone.npz");
    EXPECT_EQ(c.clusterers[0].agglomerative.linkage, Linkage::complete);
    EXPECT_EQ(c.clusterers[0].agglomerative.metric, Metric::l1);
    EXPECT_EQ(c.clusterers[0].cut.n_clusters, 0);
    EXPECT_EQ(c.clusterers[0].cut.distance_threshold, 2.5);
    EXPECT_EQ(c.pruners[0].fitted_q_steps, 300);
    EXPECT_EQ(c.pruners[0].options.keep_percent, 40.0);
    EXPECT_EQ(c.pruners[0].options.threshold, Threshold::otsu);
    EXPECT_EQ(c.learner.kind, LearnerConfig::Kind::dqfd);
    EXPECT_EQ(c.learner.dqfd.n_step, 3);
    EXPECT_EQ(c.learner.dqfd.hidden, (std::vector<int32_t>{32, 32}));
    EXPECT_EQ(c.seeds, (std::vector<uint64_t>{4, 8}));
    EXPECT_EQ(c.evaluation.every, 500);

    // Written back with its defaults, it reads as the same experiment.
    const ExperimentConfig again = parse_experiment_config(experiment_config_json(c), "again");
    EXPECT_EQ(experiment_config_json(again), experiment_config_json(c));
}

TEST(ExperimentConfig, BadFieldsNameTheirPath) {
    auto rejects = [](const char* text, const char* message) {
        EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, message, parse_experiment_config(text, "bad.json"));
    };
    rejects("{", "'bad.json': config is not valid JSON");
    rejects("[]", "config is []; expected an object");
    rejects(R"({"seed": 3})", "config.seed is not a field here");
    rejects(R"({"pruners": [{}, {"remove_above_percentile": 120}]})",
            "config.pruners[1].remove_above_percentile is 120; expected a number 0 .. 100");
    // 0.1's one field of three meanings is refused with the fields that replace it.
    rejects(R"({"pruners": [{"percentile": 50}]})",
            "config.pruners[0].percentile was split in pidail 0.2: use remove_above_percentile");
    rejects(R"({"pruners": [{"threshold": "auto"}]})", "config.pruners[0].threshold");
    rejects(R"({"pruners": [{"method": "best"}]})",
            "config.pruners[0].method is \"best\"; expected one of action_frequency, action_value");
    rejects(R"({"clusterers": [{"kind": "agglomerative", "n_clusters": 5, "distance_threshold": 1}]})", "are both set");
    rejects(R"({"clusterers": [{"kind": "kmeans", "linkage": "single"}]})",
            "config.clusterers[0].linkage is not a field here");
    rejects(R"({"demonstrators": [{"noise": {"kind": "indecisive", "regions": 0}}]})",
            "config.demonstrators[0].noise.regions is 0");
    rejects(R"({"learner": {"kind": "bc", "total_steps": 5}})", "config.learner.total_steps is not a field here");
    rejects(R"({"learner": {"kind": "sqil", "hidden": []}})", "config.learner.hidden is []");
    rejects(R"({"seeds": 0})", "config.seeds is 0; expected a count 1 .. 10000 or a list of seeds");
    rejects(R"({"demonstrators": []})", "config.demonstrators is []; expected a non-empty list");
    rejects(R"({"evaluation": {"episodes": "ten"}})", "config.evaluation.episodes is \"ten\"");
}

// Hostile configs: each refused with invalid_argument and a message that
// names the field, none allowed to take the stack or the memory.
TEST(ExperimentConfig, HostileConfigsAreRefusedByName) {
    auto rejects = [](const std::string& text, const char* message) {
        EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, message, parse_experiment_config(text, "bad.json"));
    };
    rejects(R"({"seeds": 1e999})", "config.seeds holds a number out of range");
    rejects(R"({"clusterers": [{"kind": "agglomerative", "linkage": "ward", "metric": "l1"}]})",
            "config.clusterers[0].metric is \"l1\" but Ward linkage is defined for \"l2\" only");
    rejects(R"({"demonstrators": [{"episodes": 0}]})", "config.demonstrators[0].episodes is 0");
    rejects(R"({"demonstrators": [{"policy": "p.npz", "options": "a=1"}]})",
            "config.demonstrators[0].options is set but config.demonstrators[0].policy is \"p.npz\"");
    rejects(R"({"clusterers": [{"name": "a\nb"}]})", "config.clusterers[0].name is \"a\\nb\"; names are one line");
    rejects(R"({"pruners": [{"name": "a|b"}]})", "config.pruners[0].name is \"a|b\"");
    rejects(R"({"clusterers": [{"k": 10}, {"k": 10, "n_init": 3}]})",
            "config.clusterers[1].name is \"k-means k=10\", as is config.clusterers[0].name");
    rejects("{\"seeds\": " + std::string(100000, '[') + std::string(100000, ']') + "}",
            "nests lists and objects more than 32 levels deep");
    rejects(std::string(size_t{4} << 20, ' ') + "{}", "bytes; an experiment config is at most 4194304 bytes");
    // A wrong value is described in a few words, however large it is.
    std::string seeds = "[";
    for (int i = 0; i < 200000; ++i) seeds += "-1,";
    seeds += "-1]";
    try {
        parse_experiment_config("{\"name\": " + seeds + "}", "bad.json");
        FAIL() << "accepted";
    } catch (const Error& e) {
        EXPECT_LT(std::string(e.what()).size(), 300u) << e.what();
        EXPECT_NE(std::string(e.what()).find("config.name is [-1,-1"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace pidail
