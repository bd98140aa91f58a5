#include "capi/cluster_options.hpp"

#include "capi/barrier.hpp"
#include "capi/progress_adapter.hpp"

namespace pidail::capi {

KMeansOptions kmeans_options(const pidail_kmeans_def& d, int64_t rows, int64_t cols) {
    KMeansOptions o;
    o.k = d.k;
    o.n_init = d.n_init;
    o.max_iter = d.max_iter;
    o.tol = d.tol;
    o.seed = d.seed;
    o.threads = d.threads;
    o.progress = progress_from(d.progress, d.user_data);
    const int32_t algorithm = enum_value(d.algorithm);
    switch (algorithm) {
        case PIDAIL_KMEANS_AUTO: o.algorithm = KMeansAlgorithm::automatic; break;
        case PIDAIL_KMEANS_LLOYD: o.algorithm = KMeansAlgorithm::lloyd; break;
        case PIDAIL_KMEANS_HAMERLY: o.algorithm = KMeansAlgorithm::hamerly; break;
        default:
            fail(ErrorKind::invalid_argument, "def->algorithm is ", algorithm,
                 "; expected PIDAIL_KMEANS_AUTO, _LLOYD or _HAMERLY (0..2)");
    }
    // The init centres are read only once k is known to be sane: a wrong k
    // must be an error about k, not a read past the caller's array.
    if (d.init != nullptr && d.k >= 1 && d.k <= rows) o.init.assign(d.init, d.init + static_cast<int64_t>(d.k) * cols);
    return o;
}

AgglomerativeOptions agglomerative_options(const pidail_agglomerative_def& d) {
    AgglomerativeOptions o;
    const int32_t metric = enum_value(d.metric);
    switch (metric) {
        case PIDAIL_METRIC_L2: o.metric = Metric::l2; break;
        case PIDAIL_METRIC_L1: o.metric = Metric::l1; break;
        case PIDAIL_METRIC_COSINE: o.metric = Metric::cosine; break;
        default:
            fail(ErrorKind::invalid_argument, "def->metric is ", metric,
                 "; expected PIDAIL_METRIC_L2, _L1 or _COSINE (0..2)");
    }
    const int32_t linkage = enum_value(d.linkage);
    switch (linkage) {
        case PIDAIL_LINKAGE_SINGLE: o.linkage = Linkage::single; break;
        case PIDAIL_LINKAGE_COMPLETE: o.linkage = Linkage::complete; break;
        case PIDAIL_LINKAGE_AVERAGE: o.linkage = Linkage::average; break;
        case PIDAIL_LINKAGE_WARD: o.linkage = Linkage::ward; break;
        default:
            fail(ErrorKind::invalid_argument, "def->linkage is ", linkage,
                 "; expected PIDAIL_LINKAGE_SINGLE, _COMPLETE, _AVERAGE or _WARD (0..3)");
    }
    o.threads = d.threads;
    o.memory_limit = d.memory_limit;
    o.progress = progress_from(d.progress, d.user_data);
    return o;
}

}  // namespace pidail::capi
