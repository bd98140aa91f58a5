// The with/without-pruning comparison: for every seed, demonstrations from
// the configured demonstrators, the learner trained on all of them (the
// baseline) and, for every clusterer x pruner, on what that pruning keeps,
// from the same seed (the same initial weights: a paired comparison), each
// evaluated on the same schedule and the same evaluation episodes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/progress.hpp"
#include "experiment/config.hpp"
#include "learn/value_learners.hpp"
#include "prune/prune.hpp"

namespace pidail {

struct RunRecord {
    std::string clusterer;  // empty for the baseline
    std::string pruner;
    uint64_t seed = 0;
    int64_t transitions = 0;  // demonstrations collected
    int64_t kept = 0;         // trained on
    PruneQuality quality;     // pruned runs: against the deviated flags
    double final_return = 0.0;
    double final_stderr = 0.0;
    double best_return = 0.0;  // the best point of the learning curve
    double auc = 0.0;          // the curve's mean over its points
    double seconds = 0.0;      // clustering, pruning, training and evaluation
    LearningCurve curve;       // steps: epochs (BC) or environment steps
    bool baseline() const { return pruner.empty(); }
};

struct ExperimentResults {
    ExperimentConfig config;
    std::vector<RunRecord> runs;  // finished ones, in order
    int64_t planned = 0;
    bool complete = false;  // false when cancelled: `runs` holds what finished
    double seconds = 0.0;
};

// Progress: stage "experiment", done = runs finished, total = runs planned,
// also reported from within each run; a cancel stops after the run in
// progress is abandoned, and the results so far come back (complete false).
ExperimentResults run_experiment(const ExperimentConfig& config, const Progress& progress);

// What can be checked before running: the environment exists, the
// demonstrators' policies load and fit it, their noise suits its actions.
// Errors name the configuration field ("config.env: ...").
void validate_experiment(const ExperimentConfig& config);

}  // namespace pidail
