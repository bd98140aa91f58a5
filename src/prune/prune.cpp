#include "prune/prune.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/error.hpp"
#include "core/thread_pool.hpp"
#include "prune/episode_values.hpp"
#include "prune/group_measures.hpp"
#include "prune/groups.hpp"
#include "prune/thinning.hpp"
#include "prune/thresholds.hpp"

namespace pidail {

namespace {

void check_percent(double value, const char* name, const char* field, bool automatic_allowed) {
    if (std::isnan(value) || value > 100.0 || (!automatic_allowed && value < 0.0)) {
        fail(ErrorKind::invalid_argument, name, ".", field, " is ", value,
             automatic_allowed ? "; expected 0 .. 100, or negative for the automatic (Otsu) threshold"
                               : "; expected 0 .. 100");
    }
}

}  // namespace

void check_prune_options(const PruneOptions& o, const char* name) {
    check_percent(o.percentile, name, "percentile", true);
    check_percent(o.gate_percentile, name, "gate_percentile", false);
    if (o.horizon < 1) fail(ErrorKind::invalid_argument, name, ".horizon is ", o.horizon, "; expected >= 1");
    if (o.min_group_size < 1) {
        fail(ErrorKind::invalid_argument, name, ".min_group_size is ", o.min_group_size, "; expected >= 1");
    }
    if (!(o.gamma >= 0.0 && o.gamma <= 1.0)) {
        fail(ErrorKind::invalid_argument, name, ".gamma is ", o.gamma, "; expected 0 .. 1");
    }
    if (o.threads < 0) {
        fail(ErrorKind::invalid_argument, name, ".threads is ", o.threads, "; expected >= 0 (0: one per core)");
    }
}

namespace {

bool removes_whole_groups(PruneMethod m) {
    return m == PruneMethod::group_dispersion || m == PruneMethod::outcome_dispersion;
}

// The threshold over the scored groups' scores: the percentile, or Otsu's
// split; none when no group was scored or Otsu finds no split.
std::optional<double> threshold_of(const std::vector<double>& scores, double p) {
    if (scores.empty()) return std::nullopt;
    if (p < 0.0) return otsu_threshold(scores);
    return percentile(scores, p);
}

// Runs body(g) for every group in `groups`, on the pool, in rounds so that
// progress is reported (and may cancel) from the calling thread.
template <class Body>
void for_groups(ThreadPool& pool, const std::vector<int32_t>& groups, const Progress& progress, const char* what,
                int64_t& done, int64_t total, Body&& body) {
    constexpr int64_t kGroupsPerTask = 16;
    constexpr int64_t kTasksPerRound = 256;
    const auto count = static_cast<int64_t>(groups.size());
    for (int64_t begin = 0; begin < count; begin += kGroupsPerTask * kTasksPerRound) {
        const int64_t end = std::min(count, begin + kGroupsPerTask * kTasksPerRound);
        pool.run(block_count(end - begin, kGroupsPerTask), [&](int64_t task) {
            const int64_t first = begin + task * kGroupsPerTask;
            const int64_t last = std::min(end, first + kGroupsPerTask);
            for (int64_t i = first; i < last; ++i) body(groups[static_cast<size_t>(i)]);
        });
        done += end - begin;
        progress.report(ProgressReport{"prune", done, total, 0, nullptr, nullptr}, what);
    }
}

}  // namespace

namespace {

// The discrete pruners' view of the data: per group, the count of each
// action and (for action value) the sum of its Q values, gathered in one
// sequential pass.
struct ActionTable {
    int32_t actions = 0;
    std::vector<int64_t> counts;  // groups x actions
    std::vector<double> q_sums;   // groups x actions, action value only
    const int64_t* counts_of(int32_t g) const { return counts.data() + static_cast<size_t>(g) * actions; }
    const double* q_sums_of(int32_t g) const { return q_sums.data() + static_cast<size_t>(g) * actions; }
};

ActionTable action_table(const Dataset& ds, const int32_t* labels, int32_t groups, const std::vector<double>* q) {
    ActionTable t;
    t.actions = ds.shape().action_count;
    const auto cells = static_cast<size_t>(groups) * static_cast<size_t>(t.actions);
    t.counts.assign(cells, 0);
    if (q != nullptr) t.q_sums.assign(cells, 0.0);
    const int32_t* actions = ds.columns().discrete_actions.data();
    const auto n = static_cast<size_t>(ds.size());
    for (size_t i = 0; i < n; ++i) {
        const size_t cell =
            static_cast<size_t>(labels[i]) * static_cast<size_t>(t.actions) + static_cast<size_t>(actions[i]);
        ++t.counts[cell];
        if (q != nullptr) t.q_sums[cell] += (*q)[i];
    }
    return t;
}

}  // namespace

PruneReport prune(const Dataset& ds, const int32_t* labels, size_t n, const PruneOptions& options, const char* name) {
    check_prune_options(options, name);
    if (n != static_cast<size_t>(ds.size())) {
        fail(ErrorKind::shape, "n is ", n, " but the dataset holds ", ds.size(), " transitions: one label each");
    }
    if (labels == nullptr && n > 0) fail(ErrorKind::invalid_argument, "labels is NULL");
    if (options.values != nullptr) {
        const std::vector<double>& v = *options.values;
        if (v.size() != n) fail(ErrorKind::shape, "the action values are ", v.size(), " for ", n, " transitions");
        for (size_t i = 0; i < v.size(); ++i) {
            if (!std::isfinite(v[i])) fail(ErrorKind::numeric, "the action value of transition ", i, " is ", v[i]);
        }
    }
    const bool discrete = ds.shape().kind == ActionKind::discrete;
    const bool outcome = options.method == PruneMethod::outcome_dispersion;
    // Only vector dispersions and continuous thinning read a group's rows.
    const GroupIndex index(labels, n, "labels", !discrete || outcome);
    const int32_t group_count = index.count();

    PruneReport report;
    report.method = options.method;
    report.keep.assign(n, 1);
    report.groups.resize(static_cast<size_t>(group_count));
    std::vector<int32_t> scored;
    for (int32_t g = 0; g < group_count; ++g) {
        GroupReport& r = report.groups[static_cast<size_t>(g)];
        r.size = index.size(g);
        if (r.size == 0) {
            r.decision = GroupDecision::empty;
        } else if (r.size < options.min_group_size) {
            r.decision = GroupDecision::too_small;
        } else {
            scored.push_back(g);
        }
    }

    ThreadPool pool(resolve_thread_count(options.threads));
    const bool whole = removes_whole_groups(options.method);
    const auto total = static_cast<int64_t>(scored.size()) * (whole ? 1 : 2);
    int64_t done = 0;
    const char* what = "pruning";
    options.progress.report(ProgressReport{"prune", 0, total, 0, nullptr, nullptr}, what);

    std::vector<double> q;
    if (options.method == PruneMethod::action_value) {
        q = options.values != nullptr ? *options.values : returns_to_go(ds, options.gamma);
    }
    ActionTable table;
    if (discrete && !outcome) {
        table = action_table(ds, labels, group_count, options.method == PruneMethod::action_value ? &q : nullptr);
    }
    std::vector<const float*> outcomes;
    if (outcome) outcomes = outcome_observations(ds, options.horizon);
    for_groups(pool, scored, options.progress, what, done, total, [&](int32_t g) {
        GroupReport& r = report.groups[static_cast<size_t>(g)];
        if (outcome) {
            r.score = outcome_dispersion(ds, outcomes, index.members(g), r.size, options.measure);
        } else if (discrete) {
            r.score = categorical_dispersion(table.counts_of(g), table.actions, options.measure);
        } else {
            r.score = action_dispersion(ds, index.members(g), r.size, options.measure);
        }
    });

    std::vector<double> scores;
    scores.reserve(scored.size());
    for (const int32_t g : scored) scores.push_back(report.groups[static_cast<size_t>(g)].score);

    if (whole) {
        const std::optional<double> threshold = threshold_of(scores, options.percentile);
        if (threshold) report.threshold = *threshold;
        std::vector<uint8_t> removed(static_cast<size_t>(group_count), 0);
        for (const int32_t g : scored) {
            GroupReport& r = report.groups[static_cast<size_t>(g)];
            if (!threshold) continue;
            r.cut = *threshold;
            if (r.score > *threshold) {
                r.decision = GroupDecision::removed;
                removed[static_cast<size_t>(g)] = 1;
            }
        }
        for (size_t i = 0; i < n; ++i) report.keep[i] = removed[static_cast<size_t>(labels[i])] != 0 ? 0 : 1;
    } else {
        // The gate: which scored groups are thinned at all.
        std::vector<int32_t> thinned;
        if (options.gate_percentile > 0.0 && !scores.empty()) {
            report.threshold = percentile(scores, options.gate_percentile);
            for (const int32_t g : scored) {
                if (report.groups[static_cast<size_t>(g)].score > report.threshold) thinned.push_back(g);
            }
        } else {
            thinned = scored;
        }
        done += static_cast<int64_t>(scored.size() - thinned.size());
        const bool by_value = options.method == PruneMethod::action_value;
        if (discrete) {
            // Decide per (group, action), then apply in one sequential pass.
            std::vector<uint8_t> wanted(table.counts.size(), 1);
            for_groups(pool, thinned, options.progress, what, done, total, [&](int32_t g) {
                uint8_t* row = wanted.data() + static_cast<size_t>(g) * static_cast<size_t>(table.actions);
                report.groups[static_cast<size_t>(g)].cut =
                    by_value ? wanted_by_value(table.counts_of(g), table.q_sums_of(g), table.actions, row)
                             : wanted_by_frequency(table.counts_of(g), table.actions, options.percentile, row);
            });
            const int32_t* actions = ds.columns().discrete_actions.data();
            for (size_t i = 0; i < n; ++i) {
                report.keep[i] = wanted[static_cast<size_t>(labels[i]) * static_cast<size_t>(table.actions) +
                                        static_cast<size_t>(actions[i])];
            }
        } else {
            uint8_t* keep = report.keep.data();
            for_groups(pool, thinned, options.progress, what, done, total, [&](int32_t g) {
                GroupReport& r = report.groups[static_cast<size_t>(g)];
                const int64_t* members = index.members(g);
                r.cut = by_value ? thin_continuous_by_value(members, r.size, q, options.percentile, keep)
                                 : thin_continuous_by_frequency(ds, members, r.size, options.percentile, keep);
            });
        }
    }

    // Kept counts in one sequential pass (the groups' counters stay in cache).
    for (size_t i = 0; i < n; ++i) report.groups[static_cast<size_t>(labels[i])].kept += report.keep[i];
    for (GroupReport& r : report.groups) {
        report.kept += r.kept;
        if (!whole && r.decision == GroupDecision::kept && r.kept < r.size) r.decision = GroupDecision::thinned;
    }
    return report;
}

}  // namespace pidail
