// What an experiment's results say: per clusterer x pruner setting, means
// and standard errors over seeds and the paired difference pruned -
// unpruned; and the results folder (config.json, runs.csv, curves.csv,
// results.json, summary.md) that `pidail experiment` writes and
// scripts/plot_experiment.py draws from.
#pragma once

#include <string>
#include <vector>

#include "experiment/runner.hpp"

namespace pidail {

// A mean and its standard error (sample standard deviation / sqrt(n); 0 for
// one value) over the seeds.
struct MeanSe {
    double mean = 0.0;
    double se = 0.0;
    int32_t n = 0;
};

MeanSe mean_se(const std::vector<double>& values);

struct SettingSummary {
    std::string clusterer;
    std::string pruner;
    MeanSe unpruned_final, pruned_final, unpruned_best, pruned_best, unpruned_auc, pruned_auc;
    MeanSe final_difference, auc_difference;  // paired, pruned - unpruned, seed by seed
    double kept_fraction = 0.0;               // means over seeds
    double precision = 0.0, recall = 0.0, f1 = 0.0;
    // "pruning helps" / "pruning hurts" when the paired final difference is
    // more than two standard errors from 0, "no clear difference" otherwise,
    // "one seed: no verdict" with n = 1.
    std::string verdict;
};

std::vector<SettingSummary> summarise(const ExperimentResults& results);

std::string summary_markdown(const ExperimentResults& results);

// Creates `dir` if needed and writes every file atomically.
void write_experiment_outputs(const ExperimentResults& results, const std::string& dir);

}  // namespace pidail
