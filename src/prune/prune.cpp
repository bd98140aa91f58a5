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

void check_percent(double value, const char* name, const char* field) {
    if (!(value >= 0.0 && value <= 100.0))
        fail(ErrorKind::invalid_argument, name, ".", field, " is ", value, "; expected 0 .. 100");
}

}  // namespace

void check_prune_options(const PruneOptions& o, const char* name) {
    if (o.threshold != Threshold::percentile && o.threshold != Threshold::otsu) {
        fail(ErrorKind::invalid_argument, name, ".threshold is ", static_cast<int>(o.threshold),
             "; expected percentile or otsu");
    }
    check_percent(o.remove_above_percentile, name, "remove_above_percentile");
    check_percent(o.keep_percent, name, "keep_percent");
    check_percent(o.gate_percentile, name, "gate_percentile");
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
    if (o.values != nullptr) o.values->check(name);
}

namespace {

bool removes_whole_groups(PruneMethod m) {
    return m == PruneMethod::group_dispersion || m == PruneMethod::outcome_dispersion;
}

// The threshold over the scored groups' scores: the percentile, or Otsu's
// split; none when no group was scored or Otsu finds no split.
std::optional<double> removal_threshold(const std::vector<double>& scores, const PruneOptions& o) {
    if (scores.empty()) return std::nullopt;
    if (o.threshold == Threshold::otsu) return otsu_threshold(scores);
    return percentile(scores, o.remove_above_percentile);
}

// The share a thinned group keeps; none: Otsu's split decides.
std::optional<double> kept_share(const PruneOptions& o) {
    if (o.threshold == Threshold::otsu) return std::nullopt;
    return o.keep_percent;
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
        progress.report(ProgressReport{"prune", done, total, 0, nullptr, nullptr, nullptr}, what);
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

namespace {

// One run of a pruner, in the stages prune_checked() calls in order. The
// stages share the group index, the report and the pool; each reads only
// what the stages before it produced.
class PruneRun {
public:
    PruneRun(const Dataset& ds, const int32_t* labels, size_t n, const PruneOptions& o, const char* name)
        : ds_(ds),
          labels_(labels),
          n_(n),
          o_(o),
          name_(name),
          discrete_(ds.shape().kind == ActionKind::discrete),
          outcome_(o.method == PruneMethod::outcome_dispersion),
          whole_(removes_whole_groups(o.method)),
          // Only vector dispersions and continuous thinning read a group's rows.
          index_(labels, n, "labels", !discrete_ || outcome_),
          pool_(resolve_thread_count(o.threads)) {}

    PruneReport run() {
        classify_groups();
        gather_inputs();
        score_groups();
        if (whole_) {
            remove_groups();
        } else {
            thin_groups();
        }
        count_kept();
        return std::move(report_);
    }

private:
    static constexpr const char* kWhat = "pruning";

    // Empty and too-small groups are decided at once; the rest are scored.
    void classify_groups() {
        const int32_t count = index_.count();
        report_.method = o_.method;
        report_.keep.assign(n_, 1);
        report_.groups.resize(static_cast<size_t>(count));
        for (int32_t g = 0; g < count; ++g) {
            GroupReport& r = group(g);
            r.size = index_.size(g);
            if (r.size == 0) {
                r.decision = GroupDecision::empty;
            } else if (r.size < o_.min_group_size) {
                r.decision = GroupDecision::too_small;
            } else {
                scored_.push_back(g);
            }
        }
        total_ = static_cast<int64_t>(scored_.size()) * (whole_ ? 1 : 2);
        o_.progress.report(ProgressReport{"prune", 0, total_, 0, nullptr, nullptr, nullptr}, kWhat);
    }

    // What the scores and decisions read: the action values, the discrete
    // action table, the outcome observations.
    void gather_inputs() {
        if (o_.method == PruneMethod::action_value) q_ = action_values();
        if (discrete_ && !outcome_) {
            table_ = action_table(ds_, labels_, index_.count(), o_.method == PruneMethod::action_value ? &q_ : nullptr);
        }
        if (outcome_) outcomes_ = outcome_observations(ds_, o_.horizon);
    }

    std::vector<double> action_values() const {
        if (o_.values == nullptr) return returns_to_go(ds_, o_.gamma);
        std::vector<double> v = o_.values->values(ds_, o_.gamma, name_);
        if (v.size() != n_) fail(ErrorKind::shape, "the action values are ", v.size(), " for ", n_, " transitions");
        for (size_t i = 0; i < v.size(); ++i) {
            if (!std::isfinite(v[i])) fail(ErrorKind::numeric, "the action value of transition ", i, " is ", v[i]);
        }
        return v;
    }

    void score_groups() {
        for_groups(pool_, scored_, o_.progress, kWhat, done_, total_, [&](int32_t g) {
            GroupReport& r = group(g);
            if (outcome_) {
                r.score = outcome_dispersion(ds_, outcomes_, index_.members(g), r.size, o_.measure);
            } else if (discrete_) {
                r.score = categorical_dispersion(table_.counts_of(g), table_.actions, o_.measure);
            } else {
                r.score = action_dispersion(ds_, index_.members(g), r.size, o_.measure);
            }
        });
        scores_.reserve(scored_.size());
        for (const int32_t g : scored_) scores_.push_back(group(g).score);
    }

    // Group and outcome dispersion: whole groups above the threshold go.
    void remove_groups() {
        const std::optional<double> threshold = removal_threshold(scores_, o_);
        if (!threshold) return;
        report_.threshold = *threshold;
        std::vector<uint8_t> removed(static_cast<size_t>(index_.count()), 0);
        for (const int32_t g : scored_) {
            GroupReport& r = group(g);
            r.cut = *threshold;
            if (r.score > *threshold) {
                r.decision = GroupDecision::removed;
                removed[static_cast<size_t>(g)] = 1;
            }
        }
        for (size_t i = 0; i < n_; ++i) report_.keep[i] = removed[static_cast<size_t>(labels_[i])] != 0 ? 0 : 1;
    }

    // Action value and frequency: the gated groups lose their worst actions.
    void thin_groups() {
        const std::vector<int32_t> thinned = gated_groups();
        done_ += static_cast<int64_t>(scored_.size() - thinned.size());
        const bool by_value = o_.method == PruneMethod::action_value;
        const std::optional<double> share = kept_share(o_);
        if (discrete_) {
            // Decide per (group, action), then apply in one sequential pass.
            std::vector<uint8_t> wanted(table_.counts.size(), 1);
            for_groups(pool_, thinned, o_.progress, kWhat, done_, total_, [&](int32_t g) {
                uint8_t* row = wanted.data() + static_cast<size_t>(g) * static_cast<size_t>(table_.actions);
                group(g).cut = by_value ? wanted_by_value(table_.counts_of(g), table_.q_sums_of(g), table_.actions, row)
                                        : wanted_by_frequency(table_.counts_of(g), table_.actions, share, row);
            });
            const int32_t* actions = ds_.columns().discrete_actions.data();
            for (size_t i = 0; i < n_; ++i) {
                report_.keep[i] = wanted[static_cast<size_t>(labels_[i]) * static_cast<size_t>(table_.actions) +
                                         static_cast<size_t>(actions[i])];
            }
            return;
        }
        uint8_t* keep = report_.keep.data();
        for_groups(pool_, thinned, o_.progress, kWhat, done_, total_, [&](int32_t g) {
            GroupReport& r = group(g);
            const int64_t* members = index_.members(g);
            r.cut = by_value ? thin_continuous_by_value(members, r.size, q_, share, keep)
                             : thin_continuous_by_frequency(ds_, members, r.size, share, keep);
        });
    }

    // The gate: which scored groups are thinned at all.
    std::vector<int32_t> gated_groups() {
        if (o_.gate_percentile <= 0.0 || scores_.empty()) return scored_;
        report_.threshold = percentile(scores_, o_.gate_percentile);
        std::vector<int32_t> gated;
        for (const int32_t g : scored_) {
            if (group(g).score > report_.threshold) gated.push_back(g);
        }
        return gated;
    }

    // Kept counts in one sequential pass (the groups' counters stay in cache).
    void count_kept() {
        for (size_t i = 0; i < n_; ++i) group(labels_[i]).kept += report_.keep[i];
        for (GroupReport& r : report_.groups) {
            report_.kept += r.kept;
            if (!whole_ && r.decision == GroupDecision::kept && r.kept < r.size) r.decision = GroupDecision::thinned;
        }
    }

    GroupReport& group(int32_t g) { return report_.groups[static_cast<size_t>(g)]; }

    const Dataset& ds_;
    const int32_t* labels_;
    size_t n_;
    const PruneOptions& o_;
    const char* name_;
    bool discrete_, outcome_, whole_;
    GroupIndex index_;
    ThreadPool pool_;
    PruneReport report_;
    std::vector<int32_t> scored_;
    std::vector<double> scores_;
    std::vector<double> q_;
    ActionTable table_;
    std::vector<const float*> outcomes_;
    int64_t done_ = 0, total_ = 0;
};

}  // namespace

PruneReport prune_checked(const Dataset& ds, const int32_t* labels, size_t n, const PruneOptions& options,
                          const char* name) {
    if (n != static_cast<size_t>(ds.size())) {
        fail(ErrorKind::shape, "n is ", n, " but the dataset holds ", ds.size(), " transitions: one label each");
    }
    if (labels == nullptr && n > 0) fail(ErrorKind::invalid_argument, "labels is NULL");
    return PruneRun(ds, labels, n, options, name).run();
}

PruneReport prune(const Dataset& ds, const int32_t* labels, size_t n, const PruneOptions& options, const char* name) {
    check_prune_options(options, name);
    return prune_checked(ds, labels, n, options, name);
}

}  // namespace pidail
