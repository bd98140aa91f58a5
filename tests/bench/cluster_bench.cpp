// Clustering throughput through the public C API (pidail/cluster.h only):
// k-means and agglomerative clustering of float32 Gaussian blobs, 2 threads.
// tests/bench/compare_cluster_sklearn.py runs the same cases beside
// scikit-learn and fastcluster and prints the ratios.
//
// Data: 50 centres uniform in [-10, 10]^d, every point a random centre plus
// N(0, 1) noise, from a fixed seed per shape (the same recipe as the Python
// script, though not the same random stream).
//
// Extra flags, taken before Google Benchmark's own:
//   --large       also register k-means 1,000,000 x 27, k = 100 (slow)
//   --threads=N   def.threads (default 2)
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "pidail/cluster.h"
#include "pidail/errors.h"
#include "splitmix.hpp"

namespace {

constexpr int kBlobCentres = 50;
constexpr int32_t kCutClusters = 50;  // agglomerative cut: one cluster per blob
int32_t g_threads = 2;

using Rng = pidail::bench::SplitMix;

// Row-major n x d blobs; the most recent shape is kept, the cases are registered grouped by shape.
const std::vector<float>& blobs(int64_t n, int64_t d) {
    static std::pair<int64_t, int64_t> key{-1, -1};
    static std::vector<float> x;
    if (key == std::make_pair(n, d)) return x;
    x.clear();
    x.shrink_to_fit();
    Rng rng{0x5eed0000ULL ^ (static_cast<uint64_t>(n) << 8) ^ static_cast<uint64_t>(d)};
    std::vector<double> centres(static_cast<size_t>(kBlobCentres * d));
    for (double& c : centres) c = -10.0 + 20.0 * rng.uniform();
    x.resize(static_cast<size_t>(n * d));
    for (int64_t i = 0; i < n; ++i) {
        const auto c = static_cast<int64_t>(rng.next() % kBlobCentres);
        for (int64_t j = 0; j < d; ++j)
            x[static_cast<size_t>(i * d + j)] =
                static_cast<float>(centres[static_cast<size_t>(c * d + j)] + rng.normal());
    }
    key = {n, d};
    return x;
}

pidail_matrix_view view_of(const std::vector<float>& x, int64_t n, int64_t d) {
    pidail_matrix_view v;
    v.data = x.data();
    v.rows = n;
    v.cols = d;
    v.row_stride = d;
    v.col_stride = 1;
    return v;
}

std::string failure(const char* call, pidail_status status) {
    return std::string(call) + ": " + pidail_status_string(status) + ": " + pidail_last_error_message();
}

void report(benchmark::State& state, const pidail_clustering* c, int64_t n) {
    state.counters["inertia"] = pidail_clustering_inertia(c);
    state.counters["clusters"] = pidail_clustering_count(c);
    state.SetItemsProcessed(state.iterations() * n);
}

void run_kmeans(benchmark::State& state, int64_t n, int64_t d, int32_t k, int32_t n_init) {
    const std::vector<float>& x = blobs(n, d);
    const pidail_matrix_view view = view_of(x, n, d);
    pidail_kmeans_def def;
    pidail_status status = PIDAIL_KMEANS_DEF_INIT(&def);
    if (status != PIDAIL_OK) {
        state.SkipWithError(failure("pidail_kmeans_def_init", status).c_str());
        return;
    }
    def.k = k;
    def.n_init = n_init;
    def.threads = g_threads;
    pidail_clustering* last = nullptr;
    for (auto _ : state) {
        pidail_clustering_free(last);
        last = nullptr;
        status = pidail_kmeans_fit(&view, &def, &last);
        if (status != PIDAIL_OK) {
            state.SkipWithError(failure("pidail_kmeans_fit", status).c_str());
            break;
        }
    }
    if (last) report(state, last, n);
    pidail_clustering_free(last);
}

void run_agglomerative(benchmark::State& state, int64_t n, int64_t d, pidail_linkage linkage) {
    const std::vector<float>& x = blobs(n, d);
    const pidail_matrix_view view = view_of(x, n, d);
    pidail_agglomerative_def def;
    pidail_status status = PIDAIL_AGGLOMERATIVE_DEF_INIT(&def);
    if (status != PIDAIL_OK) {
        state.SkipWithError(failure("pidail_agglomerative_def_init", status).c_str());
        return;
    }
    def.metric = PIDAIL_METRIC_L2;
    def.linkage = linkage;
    def.n_clusters = kCutClusters;
    def.threads = g_threads;
    pidail_clustering* last = nullptr;
    for (auto _ : state) {
        pidail_clustering_free(last);
        last = nullptr;
        status = pidail_agglomerative_fit(&view, &def, &last);
        if (status != PIDAIL_OK) {
            state.SkipWithError(failure("pidail_agglomerative_fit", status).c_str());
            break;
        }
    }
    if (last) report(state, last, n);
    pidail_clustering_free(last);
}

void add_kmeans(int64_t n, int64_t d, int32_t k, int32_t n_init) {
    const std::string name = "BM_KMeans/" + std::to_string(n) + "x" + std::to_string(d) + "/k:" + std::to_string(k) +
                             "/n_init:" + std::to_string(n_init);
    benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& s) { run_kmeans(s, n, d, k, n_init); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

void add_agglomerative(const char* linkage_name, pidail_linkage linkage, int64_t n, int64_t d) {
    const std::string name =
        std::string("BM_Agglomerative/") + linkage_name + "/" + std::to_string(n) + "x" + std::to_string(d);
    benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& s) { run_agglomerative(s, n, d, linkage); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

void register_all(bool large) {
    // Grouped by data shape: blobs() keeps only the latest one.
    add_kmeans(100000, 8, 50, 1);
    add_kmeans(100000, 8, 50, 10);
    add_kmeans(100000, 27, 100, 1);
    if (large) add_kmeans(1000000, 27, 100, 1);
    add_agglomerative("single", PIDAIL_LINKAGE_SINGLE, 10000, 8);
    add_agglomerative("ward", PIDAIL_LINKAGE_WARD, 10000, 8);
    add_agglomerative("complete", PIDAIL_LINKAGE_COMPLETE, 10000, 8);
    add_agglomerative("average", PIDAIL_LINKAGE_AVERAGE, 10000, 8);
    add_agglomerative("average", PIDAIL_LINKAGE_AVERAGE, 20000, 8);
    add_agglomerative("single", PIDAIL_LINKAGE_SINGLE, 100000, 8);
    add_agglomerative("ward", PIDAIL_LINKAGE_WARD, 100000, 8);
}

}  // namespace

int main(int argc, char** argv) {
    bool large = false;
    int kept = 1;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--large") == 0) {
            large = true;
        } else if (std::strncmp(argv[i], "--threads=", 10) == 0) {
            g_threads = static_cast<int32_t>(std::strtol(argv[i] + 10, nullptr, 10));
        } else {
            argv[kept++] = argv[i];
        }
    }
    argc = kept;
    register_all(large);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
