// The four PIDAIL pruners (paper section 4.2) over a dataset and the cluster
// labels of its observations. Two remove whole groups (group dispersion,
// outcome dispersion); two thin groups out (action value, action frequency).
// Every decision is reported per group; docs/pruning.md states the
// semantics, with a worked example per pruner.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/progress.hpp"
#include "data/dataset.hpp"
#include "prune/dispersion.hpp"

namespace pidail {

enum class PruneMethod { group_dispersion, outcome_dispersion, action_value, action_frequency };

struct PruneOptions {
    PruneMethod method = PruneMethod::group_dispersion;
    Dispersion measure = Dispersion::variance;
    // Group pruners: remove groups scoring above this percentile of the
    // scores. Within-group pruners: the share (percent) of a group kept.
    // Negative: automatic, by Otsu's split of the scores.
    double percentile = 80.0;
    int32_t horizon = 10;         // outcome dispersion: steps ahead, >= 1
    int32_t min_group_size = 10;  // smaller groups are always kept
    double gamma = 0.99;          // action value: discount of the returns-to-go
    // Action value: one value per transition to use instead of the
    // returns-to-go (a fitted Q function's, say); null: the returns.
    const std::vector<double>* values = nullptr;
    // Within-group pruners only: thin out only the groups whose action
    // dispersion lies above this percentile (0: every group).
    double gate_percentile = 0.0;
    int32_t threads = 0;
    Progress progress;
};

enum class GroupDecision {
    kept,       // scored and left whole
    removed,    // removed whole (group and outcome dispersion)
    thinned,    // some transitions removed (action value and frequency)
    too_small,  // fewer members than min_group_size: kept, not scored
    empty,      // a label value with no transitions
};

struct GroupReport {
    int64_t size = 0;
    int64_t kept = 0;
    // Group pruners: the dispersion judged (of actions, or of outcomes).
    // Within-group pruners: the group's action dispersion.
    double score = 0.0;
    // What the group's transitions were compared with, in the pruner's own
    // unit (see docs/pruning.md); NaN when nothing was compared.
    double cut = std::numeric_limits<double>::quiet_NaN();
    GroupDecision decision = GroupDecision::kept;
};

struct PruneReport {
    PruneMethod method = PruneMethod::group_dispersion;
    std::vector<uint8_t> keep;  // one flag per transition, 1 = keep
    int64_t kept = 0;
    std::vector<GroupReport> groups;
    // The score threshold across groups: the removal threshold of the group
    // pruners, the gate of the within-group ones; NaN when there was none.
    double threshold = std::numeric_limits<double>::quiet_NaN();
};

// Error(invalid_argument) naming the field (as name.field) for an option
// out of range.
void check_prune_options(const PruneOptions& options, const char* name);

// Checks the options (Error(invalid_argument) naming the field, with
// `name` as the struct's name) and the labels (length n == ds.size(), each
// in [0, n)), then prunes. The same inputs give the same report whatever
// the thread count.
PruneReport prune(const Dataset& ds, const int32_t* labels, size_t n, const PruneOptions& options,
                  const char* name = "options");

// "Positive" means removed: true positives are removed transitions that
// deviated. Ratios with a zero denominator are 0.
struct PruneQuality {
    int64_t true_pos = 0, false_pos = 0, true_neg = 0, false_neg = 0;
    double precision = 0.0, recall = 0.0, f1 = 0.0;
};

// Needs ds's deviated flags (Error(unsupported) otherwise) and the dataset
// the report was made for (Error(shape) for another size).
PruneQuality prune_quality(const PruneReport& report, const Dataset& ds);

}  // namespace pidail
