// The experiment's configuration: what `pidail experiment CONFIG` runs, read
// from JSON. Every field has a default; an unknown field or a value of the
// wrong type or range is Error(invalid_argument) naming its path in the
// document ("pruners[2].percentile is ..."). docs/experiments.md lists the
// fields.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cluster/agglomerative.hpp"
#include "cluster/clustering.hpp"
#include "cluster/kmeans.hpp"
#include "demo/collect.hpp"
#include "learn/bc.hpp"
#include "learn/gail.hpp"
#include "learn/sac/sqil_sac.hpp"
#include "learn/value_learners.hpp"
#include "prune/prune.hpp"

namespace pidail {

struct DemonstratorConfig {
    std::string policy = "expert";  // "expert", or the path of a saved policy file
    std::string options;            // the expert's own options (the env's go to the env only)
    int32_t episodes = 20;
    uint64_t seed = 0;  // reset seeds of the episodes, before the per-seed offset
    NoiseOptions noise;
};

struct ClustererConfig {
    std::string name;  // for the reports; default from the kind and its size
    enum class Kind { kmeans, agglomerative } kind = Kind::kmeans;
    bool standardize = true;
    KMeansOptions kmeans;                // k, n_init, max_iter, tol
    AgglomerativeOptions agglomerative;  // metric, linkage
    CutRequest cut;                      // agglomerative: n_clusters or distance_threshold
};

struct PrunerConfig {
    std::string name;  // default from the method
    PruneOptions options;
    int64_t fitted_q_steps = 0;  // > 0: action value from a fitted Q with this many steps
};

struct LearnerConfig {
    enum class Kind { bc, dqfd, sqil, sqil_sac, gail } kind = Kind::bc;
    BcOptions bc;
    DqfdOptions dqfd;
    SqilOptions sqil;
    SqilSacOptions sqil_sac;  // SQIL for box actions
    // GAIL: a named preset of imitation's (gail_preset), with the config's
    // fields over it, trained on `copies` copies of the env (the tuned
    // presets are for 8).
    std::string gail_preset = "default";
    GailOptions gail;
    int32_t copies = 1;
};

struct EvaluationConfig {
    int32_t episodes = 10;        // per point of the learning curve
    int64_t every = 1;            // BC: epochs; DQfD and SQIL: environment steps (default 5,000)
    int32_t final_episodes = 50;  // the final score
    uint64_t seed = 100000;       // reset seeds of the evaluation episodes (the same for every run)
};

struct ExperimentConfig {
    std::string name = "experiment";
    std::string env_id = "CartPole-v1";
    std::string env_options;
    std::vector<DemonstratorConfig> demonstrators{DemonstratorConfig{}};
    std::vector<ClustererConfig> clusterers;
    std::vector<PrunerConfig> pruners;
    LearnerConfig learner;
    std::vector<uint64_t> seeds{0, 1, 2, 3, 4};
    EvaluationConfig evaluation;
};

// From JSON text; `source` names it in messages (a file name, say).
ExperimentConfig parse_experiment_config(const std::string& text, const std::string& source);

// The configuration with every default filled in, as JSON (what a run
// records next to its results).
std::string experiment_config_json(const ExperimentConfig& config);

}  // namespace pidail
