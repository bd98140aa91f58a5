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

PruneReport prune(const Dataset& ds, const int32_t* labels, size_t n, const PruneOptions& options, const char* name) {
    check_prune_options(options, name);
    if (n != static_cast<size_t>(ds.size())) {
        fail(ErrorKind::shape, "n is ", n, " but the dataset holds ", ds.size(), " transitions: one label each");
    }
    if (labels == nullptr && n > 0) fail(ErrorKind::invalid_argument, "labels is NULL");
    const GroupIndex index(labels, n, "labels");

    PruneReport report;
    report.method = options.method;
    report.keep.assign(n, 1);
    report.groups.resize(static_cast<size_t>(index.count()));
    std::vector<int32_t> scored;
    for (int32_t g = 0; g < index.count(); ++g) {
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

    std::vector<const float*> outcomes;
    if (options.method == PruneMethod::outcome_dispersion) outcomes = outcome_observations(ds, options.horizon);
    for_groups(pool, scored, options.progress, what, done, total, [&](int32_t g) {
        GroupReport& r = report.groups[static_cast<size_t>(g)];
        r.score = options.method == PruneMethod::outcome_dispersion
                      ? outcome_dispersion(ds, outcomes, index.members(g), r.size, options.measure)
                      : action_dispersion(ds, index.members(g), r.size, options.measure);
    });

    std::vector<double> scores;
    scores.reserve(scored.size());
    for (const int32_t g : scored) scores.push_back(report.groups[static_cast<size_t>(g)].score);

    if (whole) {
        const std::optional<double> threshold = threshold_of(scores, options.percentile);
        if (threshold) report.threshold = *threshold;
        for (const int32_t g : scored) {
            GroupReport& r = report.groups[static_cast<size_t>(g)];
            if (!threshold) continue;
            r.cut = *threshold;
            if (r.score > *threshold) {
                r.decision = GroupDecision::removed;
                const int64_t* members = index.members(g);
                for (int64_t i = 0; i < r.size; ++i) report.keep[static_cast<size_t>(members[i])] = 0;
            }
        }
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
        std::vector<double> q;
        if (options.method == PruneMethod::action_value) q = returns_to_go(ds, options.gamma);
        uint8_t* keep = report.keep.data();
        for_groups(pool, thinned, options.progress, what, done, total, [&](int32_t g) {
            GroupReport& r = report.groups[static_cast<size_t>(g)];
            const int64_t* members = index.members(g);
            r.cut = options.method == PruneMethod::action_value
                        ? thin_by_value(ds, members, r.size, q, options.percentile, keep)
                        : thin_by_frequency(ds, members, r.size, options.percentile, keep);
        });
    }

    for (GroupReport& r : report.groups) r.kept = 0;
    for (int32_t g = 0; g < index.count(); ++g) {
        GroupReport& r = report.groups[static_cast<size_t>(g)];
        const int64_t* members = index.members(g);
        for (int64_t i = 0; i < r.size; ++i) r.kept += report.keep[static_cast<size_t>(members[i])];
        if (!whole && r.decision == GroupDecision::kept && r.kept < r.size) r.decision = GroupDecision::thinned;
    }
    for (const uint8_t k : report.keep) report.kept += k;
    return report;
}

}  // namespace pidail
