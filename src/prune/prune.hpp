// The four PIDAIL pruners (paper section 4.2) over a dataset and the cluster
// labels of its observations. Two remove whole groups (group dispersion,
// outcome dispersion); two thin groups out (action value, action frequency).
// Every decision is reported per group; docs/pruning.md states the
// semantics, with a worked example per pruner.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "core/progress.hpp"
#include "data/dataset.hpp"
#include "prune/action_values.hpp"
#include "prune/dispersion.hpp"

namespace pidail {

enum class PruneMethod { group_dispersion, outcome_dispersion, action_value, action_frequency };

// How a pruner places its cut: at the fixed share the options give, or at
// Otsu's split of what it compares.
enum class Threshold { percentile, otsu };

struct PruneOptions {
    PruneMethod method = PruneMethod::group_dispersion;
    Dispersion measure = Dispersion::variance;
    Threshold threshold = Threshold::percentile;
    // Group pruners: remove the groups scoring above this percentile.
    double remove_above_percentile = 80.0;
    // Action frequency and continuous action value: the percent of a group kept.
    double keep_percent = 80.0;
    // Within-group pruners only: thin out only the groups whose action
    // dispersion lies above this percentile (0: every group).
    double gate_percentile = 0.0;
    int32_t horizon = 10;         // outcome dispersion: steps ahead, >= 1
    int32_t min_group_size = 10;  // smaller groups are always kept
    double gamma = 0.99;          // action value: discount
    // Action value: where Q comes from; null: the returns-to-go.
    std::shared_ptr<const ActionValues> values;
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
// out of range, the value source's own options included. Every field is
// checked whichever pruner reads it.
void check_prune_options(const PruneOptions& options, const char* name);

// Checks the options (Error(invalid_argument) naming the field, with
// `name` as the struct's name) and the labels (length n == ds.size(), each
// in [0, n)), then prunes. The same inputs give the same report whatever
// the thread count.
PruneReport prune(const Dataset& ds, const int32_t* labels, size_t n, const PruneOptions& options,
                  const char* name = "options");

// prune() for options the caller has already checked with
// check_prune_options() (the labels are still checked).
PruneReport prune_checked(const Dataset& ds, const int32_t* labels, size_t n, const PruneOptions& options,
                          const char* name);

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
