// C shims for pidail/prune.h: read the def into PruneOptions, run the
// pruner (or the cluster + prune + select pipeline), hand out the report.
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <memory>
#include <utility>

#include "capi/barrier.hpp"
#include "capi/cluster_options.hpp"
#include "capi/defs.hpp"
#include "capi/handles.hpp"
#include "capi/outputs.hpp"
#include "capi/progress_adapter.hpp"
#include "learn/fitted_q.hpp"
#include "prune/pipeline.hpp"

namespace pidail::capi {

template <>
struct DefTraits<pidail_prune_def> {
    static constexpr const char* name = "pidail_prune_def";
    static pidail_prune_def defaults() {
        const PruneOptions o;
        pidail_prune_def d{};
        d.struct_size = sizeof d;
        d.method = PIDAIL_PRUNE_GROUP_DISPERSION;
        d.measure = PIDAIL_DISPERSION_VARIANCE;
        d.threshold = PIDAIL_THRESHOLD_PERCENTILE;
        d.remove_above_percentile = o.remove_above_percentile;
        d.keep_percent = o.keep_percent;
        d.horizon = o.horizon;
        d.min_group_size = o.min_group_size;
        d.value_source = PIDAIL_VALUE_RETURNS;
        d.gamma = o.gamma;
        d.threads = o.threads;
        d.progress = nullptr;
        d.user_data = nullptr;
        d.gate_percentile = o.gate_percentile;
        const FittedQOptions q;  // the fit's defaults live there
        d.seed = q.seed;
        d.fitted_q_steps = q.steps;
        return d;
    }
};

namespace {

// `arg` names the def argument in messages ("def", or the pipelines' "prune").
PruneOptions prune_options(const pidail_prune_def& d, const char* arg) {
    PruneOptions o;
    const int32_t method = enum_value(d.method);
    switch (method) {
        case PIDAIL_PRUNE_GROUP_DISPERSION: o.method = PruneMethod::group_dispersion; break;
        case PIDAIL_PRUNE_OUTCOME_DISPERSION: o.method = PruneMethod::outcome_dispersion; break;
        case PIDAIL_PRUNE_ACTION_VALUE: o.method = PruneMethod::action_value; break;
        case PIDAIL_PRUNE_ACTION_FREQUENCY: o.method = PruneMethod::action_frequency; break;
        default:
            fail(ErrorKind::invalid_argument, arg, "->method is ", method,
                 "; expected PIDAIL_PRUNE_GROUP_DISPERSION, _OUTCOME_DISPERSION, _ACTION_VALUE or "
                 "_ACTION_FREQUENCY (0..3)");
    }
    const int32_t measure = enum_value(d.measure);
    switch (measure) {
        case PIDAIL_DISPERSION_VARIANCE: o.measure = Dispersion::variance; break;
        case PIDAIL_DISPERSION_ENTROPY: o.measure = Dispersion::entropy; break;
        default:
            fail(ErrorKind::invalid_argument, arg, "->measure is ", measure,
                 "; expected PIDAIL_DISPERSION_VARIANCE or _ENTROPY (0..1)");
    }
    const int32_t threshold = enum_value(d.threshold);
    switch (threshold) {
        case PIDAIL_THRESHOLD_PERCENTILE: o.threshold = Threshold::percentile; break;
        case PIDAIL_THRESHOLD_OTSU: o.threshold = Threshold::otsu; break;
        default:
            fail(ErrorKind::invalid_argument, arg, "->threshold is ", threshold,
                 "; expected PIDAIL_THRESHOLD_PERCENTILE or _OTSU (0..1)");
    }
    const int32_t source = enum_value(d.value_source);
    switch (source) {
        case PIDAIL_VALUE_RETURNS: break;
        case PIDAIL_VALUE_FITTED_Q: o.values = fitted_q_action_values(d.fitted_q_steps, d.seed); break;
        default:
            fail(ErrorKind::invalid_argument, arg, "->value_source is ", source,
                 "; expected PIDAIL_VALUE_RETURNS or _FITTED_Q (0..1)");
    }
    o.remove_above_percentile = d.remove_above_percentile;
    o.keep_percent = d.keep_percent;
    o.horizon = d.horizon;
    o.min_group_size = d.min_group_size;
    o.gamma = d.gamma;
    o.threads = d.threads;
    o.gate_percentile = d.gate_percentile;
    o.progress = progress_from(d.progress, d.user_data);
    return o;
}

pidail_group_decision decision_code(GroupDecision d) {
    switch (d) {
        case GroupDecision::kept: return PIDAIL_GROUP_KEPT;
        case GroupDecision::removed: return PIDAIL_GROUP_REMOVED;
        case GroupDecision::thinned: return PIDAIL_GROUP_THINNED;
        case GroupDecision::too_small: return PIDAIL_GROUP_TOO_SMALL;
        case GroupDecision::empty: return PIDAIL_GROUP_EMPTY;
    }
    return PIDAIL_GROUP_KEPT;
}

const char* prune_def_name(const pidail_prune_def* def) {
    return def == nullptr ? "prune (NULL, so the default)" : "prune";
}

// The pipeline's second half, shared by both clusterers: prune with the
// given clusterer and hand out what the caller asked for.
void run_pipeline(const pidail_dataset* ds, const Clusterer& cluster, const pidail_prune_def* prune_def,
                  pidail_dataset** pruned_out, pidail_prune_report** report_out) {
    const PruneOptions options = prune_options(read_def(prune_def), "prune");
    PrunedDataset result = cluster_and_prune(ds->value, cluster, options, prune_def_name(prune_def));
    auto pruned = std::make_unique<pidail_dataset>(std::move(result.data));
    std::unique_ptr<pidail_prune_report> report;
    if (report_out != nullptr) report = std::make_unique<pidail_prune_report>(std::move(result.report));
    *pruned_out = pruned.release();
    if (report_out != nullptr) *report_out = report.release();
}

}  // namespace
}  // namespace pidail::capi

using pidail::ErrorKind;
using pidail::fail;
using pidail::capi::guarded;
using pidail::capi::require_non_null;

PIDAIL_DEFINE_DEF_INIT(prune);

extern "C" {

PIDAIL_API pidail_status pidail_prune(const pidail_dataset* ds, const int32_t* labels, size_t n,
                                      const pidail_prune_def* def, pidail_prune_report** out) {
    return guarded(__func__, [&] {
        require_non_null(ds, "ds");
        require_non_null(out, "out");
        const pidail::PruneOptions options = pidail::capi::prune_options(pidail::capi::read_def(def), "def");
        const char* name = def == nullptr ? "def (NULL, so the default)" : "def";
        *out = new pidail_prune_report(pidail::prune(ds->value, labels, n, options, name));
    });
}

PIDAIL_API const uint8_t* pidail_prune_report_keep(const pidail_prune_report* r) {
    return r == nullptr ? nullptr : r->value.keep.data();
}

PIDAIL_API int64_t pidail_prune_report_size(const pidail_prune_report* r) {
    return r == nullptr ? 0 : static_cast<int64_t>(r->value.keep.size());
}

PIDAIL_API int64_t pidail_prune_report_kept(const pidail_prune_report* r) {
    return r == nullptr ? 0 : r->value.kept;
}

PIDAIL_API int32_t pidail_prune_report_group_count(const pidail_prune_report* r) {
    return r == nullptr ? 0 : static_cast<int32_t>(r->value.groups.size());
}

PIDAIL_API double pidail_prune_report_threshold(const pidail_prune_report* r) {
    return r == nullptr ? std::numeric_limits<double>::quiet_NaN() : r->value.threshold;
}

PIDAIL_API pidail_status pidail_prune_report_group(const pidail_prune_report* r, int32_t g, pidail_prune_group* out) {
    return guarded(__func__, [&] {
        require_non_null(r, "r");
        require_non_null(out, "out");
        pidail::capi::check_out_size(out, "pidail_prune_group");
        const auto count = static_cast<int32_t>(r->value.groups.size());
        if (g < 0 || g >= count) {
            fail(ErrorKind::invalid_argument, "g is ", g, "; the report has groups 0 .. ", count - 1);
        }
        const pidail::GroupReport& group = r->value.groups[static_cast<size_t>(g)];
        pidail_prune_group v{};
        v.size = group.size;
        v.kept = group.kept;
        v.score = group.score;
        v.pruned = group.kept < group.size;
        v.decision = pidail::capi::decision_code(group.decision);
        v.cut = group.cut;
        pidail::capi::write_out(out, v);
    });
}

PIDAIL_API pidail_status pidail_prune_report_quality(const pidail_prune_report* r, const pidail_dataset* ds,
                                                     pidail_prune_quality* out) {
    return guarded(__func__, [&] {
        require_non_null(r, "r");
        require_non_null(ds, "ds");
        require_non_null(out, "out");
        pidail::capi::check_out_size(out, "pidail_prune_quality");
        const pidail::PruneQuality q = pidail::prune_quality(r->value, ds->value);
        pidail_prune_quality v{};
        v.true_pos = q.true_pos;
        v.false_pos = q.false_pos;
        v.true_neg = q.true_neg;
        v.false_neg = q.false_neg;
        v.precision = q.precision;
        v.recall = q.recall;
        v.f1 = q.f1;
        pidail::capi::write_out(out, v);
    });
}

PIDAIL_API void pidail_prune_report_free(pidail_prune_report* r) {
    delete r;
}

PIDAIL_API pidail_status pidail_prune_with_kmeans(const pidail_dataset* ds, const pidail_kmeans_def* kmeans,
                                                  const pidail_prune_def* prune, pidail_dataset** pruned_out,
                                                  pidail_prune_report** report_out) {
    return guarded(__func__, [&] {
        require_non_null(ds, "ds");
        require_non_null(pruned_out, "pruned_out");
        pidail_kmeans_def d = pidail::capi::read_def(kmeans);
        // k = 0 asks for the pipeline's own k, so that a def carrying a
        // progress callback or a seed can still have it.
        const bool auto_k = kmeans == nullptr || d.k == 0;
        if (auto_k) d.k = pidail::default_pipeline_clusters(ds->value.size());
        const char* name = kmeans == nullptr ? "kmeans (NULL, so the default with k = 100)"
                           : auto_k          ? "kmeans (k = 0, so the pipeline's k)"
                                             : "kmeans";
        const pidail::Clusterer cluster = [&](const pidail::StridedPoints& points) {
            pidail::KMeansOptions o = pidail::capi::kmeans_options(d, points.rows, points.cols);
            return pidail::Clustering::fit_kmeans(points, std::move(o), d.standardize, name);
        };
        pidail::capi::run_pipeline(ds, cluster, prune, pruned_out, report_out);
    });
}

PIDAIL_API pidail_status pidail_prune_with_agglomerative(const pidail_dataset* ds,
                                                         const pidail_agglomerative_def* agglomerative,
                                                         const pidail_prune_def* prune, pidail_dataset** pruned_out,
                                                         pidail_prune_report** report_out) {
    return guarded(__func__, [&] {
        require_non_null(ds, "ds");
        require_non_null(pruned_out, "pruned_out");
        pidail_agglomerative_def d = pidail::capi::read_def(agglomerative);
        // Neither cut given asks for the pipeline's own count, as NULL does.
        const bool auto_cut = agglomerative == nullptr || (d.n_clusters == 0 && d.distance_threshold == 0.0);
        if (auto_cut) d.n_clusters = pidail::default_pipeline_clusters(ds->value.size());
        const char* name = agglomerative == nullptr ? "agglomerative (NULL, so Ward into 100 clusters)"
                           : auto_cut               ? "agglomerative (no cut given, so 100 clusters)"
                                                    : "agglomerative";
        const pidail::AgglomerativeOptions o = pidail::capi::agglomerative_options(d);
        pidail::CutRequest cut;
        cut.distance_threshold = d.distance_threshold;
        cut.n_clusters = d.n_clusters;
        const pidail::Clusterer cluster = [&](const pidail::StridedPoints& points) {
            return pidail::Clustering::fit_agglomerative(points, o, d.standardize, cut, name);
        };
        pidail::capi::run_pipeline(ds, cluster, prune, pruned_out, report_out);
    });
}

}  // extern "C"
