// C shims for pidail/cluster.h: read defs and views into the C++ option
// types, run pidail::Clustering, copy results out. Nothing else lives here.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "capi/barrier.hpp"
#include "capi/cluster_options.hpp"
#include "capi/defs.hpp"
#include "capi/handles.hpp"
#include "capi/matrix_views.hpp"
#include "capi/outputs.hpp"
#include "capi/progress_adapter.hpp"
#include "pidail/cluster.h"

namespace pidail::capi {

namespace {

const Clustering& agglomerative(const pidail_clustering* c, const char* what) {
    require_non_null(c, "c");
    if (c->value.kind() != Clustering::Kind::agglomerative) {
        fail(ErrorKind::unsupported, "c is a k-means clustering, which has no dendrogram to ", what);
    }
    return c->value;
}

// How messages name the options: a NULL def means every value is a default.
const char* def_name(const void* def) {
    return def == nullptr ? "def (NULL, so the default)" : "def";
}

}  // namespace
}  // namespace pidail::capi

using pidail::Clustering;
using pidail::capi::guarded;
using pidail::capi::require_non_null;

PIDAIL_DEFINE_DEF_INIT(kmeans);
PIDAIL_DEFINE_DEF_INIT(agglomerative);

extern "C" {

PIDAIL_API pidail_status pidail_kmeans_fit(const pidail_matrix_view* x, const pidail_kmeans_def* def,
                                           pidail_clustering** out) {
    return guarded(__func__, [&] {
        const pidail::StridedPoints points = pidail::capi::points_from(x, "x");
        require_non_null(out, "out");
        const pidail_kmeans_def d = pidail::capi::read_def(def);
        pidail::check_strided_points(points, "x");
        pidail::KMeansOptions o = pidail::capi::kmeans_options(d, points.rows, points.cols);
        *out = new pidail_clustering(
            Clustering::fit_kmeans(points, std::move(o), d.standardize, pidail::capi::def_name(def)));
    });
}

PIDAIL_API pidail_status pidail_agglomerative_fit(const pidail_matrix_view* x, const pidail_agglomerative_def* def,
                                                  pidail_clustering** out) {
    return guarded(__func__, [&] {
        const pidail::StridedPoints points = pidail::capi::points_from(x, "x");
        require_non_null(out, "out");
        const pidail_agglomerative_def d = pidail::capi::read_def(def);
        const pidail::AgglomerativeOptions o = pidail::capi::agglomerative_options(d);
        pidail::CutRequest cut;
        cut.distance_threshold = d.distance_threshold;
        cut.n_clusters = d.n_clusters;
        *out = new pidail_clustering(
            Clustering::fit_agglomerative(points, o, d.standardize, cut, pidail::capi::def_name(def)));
    });
}

PIDAIL_API int64_t pidail_clustering_size(const pidail_clustering* c) {
    return c == nullptr ? 0 : c->value.size();
}

PIDAIL_API int32_t pidail_clustering_dim(const pidail_clustering* c) {
    return c == nullptr ? 0 : c->value.cols();
}

PIDAIL_API int32_t pidail_clustering_count(const pidail_clustering* c) {
    return c == nullptr ? 0 : c->value.count();
}

PIDAIL_API const int32_t* pidail_clustering_labels(const pidail_clustering* c) {
    return c == nullptr ? nullptr : c->value.labels().data();
}

PIDAIL_API double pidail_clustering_inertia(const pidail_clustering* c) {
    return c == nullptr ? std::numeric_limits<double>::quiet_NaN() : c->value.inertia();
}

PIDAIL_API pidail_status pidail_clustering_centers(const pidail_clustering* c, float* out, size_t capacity) {
    return guarded(__func__, [&] {
        require_non_null(c, "c");
        require_non_null(out, "out");
        const std::vector<float> centers = c->value.centers();
        pidail::capi::check_capacity(capacity, centers.size(), "the centres (count x cols floats)");
        std::copy(centers.begin(), centers.end(), out);
    });
}

PIDAIL_API pidail_status pidail_clustering_dendrogram(const pidail_clustering* c, double* z_out, size_t capacity) {
    return guarded(__func__, [&] {
        const Clustering& a = pidail::capi::agglomerative(c, "copy");
        const auto& z = a.dendrogram();
        if (z.empty()) return;  // one point: nothing to copy, z_out may be NULL
        require_non_null(z_out, "z_out");
        pidail::capi::check_capacity(capacity, 4 * static_cast<uint64_t>(z.size()),
                                     "the dendrogram (4 x (size - 1) doubles)");
        for (const pidail::Merge& m : z) {
            *z_out++ = static_cast<double>(m.a);
            *z_out++ = static_cast<double>(m.b);
            *z_out++ = m.distance;
            *z_out++ = static_cast<double>(m.size);
        }
    });
}

PIDAIL_API pidail_status pidail_clustering_cut(const pidail_clustering* c, double distance_threshold,
                                               int32_t n_clusters, pidail_clustering** out) {
    return guarded(__func__, [&] {
        const Clustering& a = pidail::capi::agglomerative(c, "cut");
        require_non_null(out, "out");
        pidail::CutRequest request;
        request.distance_threshold = distance_threshold;
        request.n_clusters = n_clusters;
        *out = new pidail_clustering(a.cut(request, "distance_threshold", "n_clusters"));
    });
}

PIDAIL_API pidail_status pidail_clustering_predict(const pidail_clustering* c, const pidail_matrix_view* x,
                                                   int32_t* labels_out, size_t capacity) {
    return guarded(__func__, [&] {
        require_non_null(c, "c");
        const pidail::StridedPoints points = pidail::capi::points_from(x, "x");
        require_non_null(labels_out, "labels_out");
        pidail::check_strided_points(points, "x");
        pidail::capi::check_capacity(capacity, static_cast<uint64_t>(points.rows), "the labels (x->rows values)");
        const std::vector<int32_t> labels = c->value.predict(points, "x");
        std::copy(labels.begin(), labels.end(), labels_out);
    });
}

PIDAIL_API void pidail_clustering_free(pidail_clustering* c) {
    delete c;
}

}  // extern "C"
