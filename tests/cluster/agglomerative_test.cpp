// Agglomerative clustering through pidail::Clustering: dendrograms
// bit-identical whatever the thread count (including the chunked scans above
// 16384 points), agreement with a naive O(n^3) reference past the matrix
// compaction, hand-checked dendrograms and cuts, rejected options, the memory
// limit, degenerate data, and predict under each metric. Agreement with
// scipy / scikit-learn is sklearn_agreement_test.cpp's business.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "cluster/clustering.hpp"
#include "cluster_fixtures.hpp"
#include "synthetic_points.hpp"

namespace pidail {
namespace {

using test::Blobs;
using test::make_blobs;
using test::row_major;
using test::same_partition;

struct Combination {
    Linkage linkage;
    Metric metric;
};

std::string describe(const Combination& c) {
    return std::string(linkage_name(c.linkage)) + "/" + metric_name(c.metric);
}

// Every linkage with every metric it accepts.
const std::vector<Combination>& combinations() {
    static const std::vector<Combination> all = {
        {Linkage::single, Metric::l2},   {Linkage::single, Metric::l1},   {Linkage::single, Metric::cosine},
        {Linkage::complete, Metric::l2}, {Linkage::complete, Metric::l1}, {Linkage::complete, Metric::cosine},
        {Linkage::average, Metric::l2},  {Linkage::average, Metric::l1},  {Linkage::average, Metric::cosine},
        {Linkage::ward, Metric::l2},
    };
    return all;
}

AgglomerativeOptions options(const Combination& c, int32_t threads = 0) {
    AgglomerativeOptions o;
    o.linkage = c.linkage;
    o.metric = c.metric;
    o.threads = threads;
    return o;
}

CutRequest clusters(int64_t k) {
    return CutRequest{0.0, k};
}

CutRequest threshold(double t) {
    return CutRequest{t, 0};
}

// The dendrogram as doubles, for exact comparisons with readable output.
std::vector<double> flat(const std::vector<Merge>& z) {
    std::vector<double> out;
    for (const Merge& m : z) {
        out.push_back(static_cast<double>(m.a));
        out.push_back(static_cast<double>(m.b));
        out.push_back(m.distance);
        out.push_back(static_cast<double>(m.size));
    }
    return out;
}

// The invariants of a scipy linkage matrix: a < b, both already existing and
// not yet merged, sizes adding up, distances sorted.
void expect_valid_dendrogram(const std::vector<Merge>& z, int64_t n, const std::string& what) {
    ASSERT_EQ(z.size(), static_cast<size_t>(n > 0 ? n - 1 : 0)) << what;
    std::vector<int64_t> size(static_cast<size_t>(2 * n), 0);
    std::vector<bool> used(static_cast<size_t>(2 * n), false);
    for (int64_t i = 0; i < n; ++i) size[static_cast<size_t>(i)] = 1;
    for (size_t i = 0; i < z.size(); ++i) {
        const Merge& m = z[i];
        const int64_t id = n + static_cast<int64_t>(i);
        ASSERT_GE(m.a, 0) << what << " row " << i;
        ASSERT_LT(m.a, m.b) << what << " row " << i;
        ASSERT_LT(m.b, id) << what << " row " << i;
        ASSERT_FALSE(used[static_cast<size_t>(m.a)]) << what << " row " << i;
        ASSERT_FALSE(used[static_cast<size_t>(m.b)]) << what << " row " << i;
        used[static_cast<size_t>(m.a)] = used[static_cast<size_t>(m.b)] = true;
        size[static_cast<size_t>(id)] = size[static_cast<size_t>(m.a)] + size[static_cast<size_t>(m.b)];
        ASSERT_EQ(m.size, size[static_cast<size_t>(id)]) << what << " row " << i;
        ASSERT_TRUE(std::isfinite(m.distance)) << what << " row " << i;
        ASSERT_GE(m.distance, 0.0) << what << " row " << i;
        if (i > 0) {
            ASSERT_GE(m.distance, z[i - 1].distance) << what << " row " << i;
        }
    }
}

const Blobs& blobs_600() {
    static const Blobs b = make_blobs({{1, 1, 1}, {4, 1, 2}, {1, 5, 3}, {5, 5, 1}, {3, 3, 6}}, 120, 2.0f, 11);
    return b;
}

TEST(Agglomerative, ThreadCountDoesNotChangeTheDendrogram) {
    const Blobs& b = blobs_600();
    for (const Combination& c : combinations()) {
        const Clustering one =
            Clustering::fit_agglomerative(row_major(b.values, b.n, b.d), options(c, 1), false, clusters(5));
        expect_valid_dendrogram(one.dendrogram(), b.n, describe(c));
        for (int32_t threads : {2, 3}) {
            const Clustering many =
                Clustering::fit_agglomerative(row_major(b.values, b.n, b.d), options(c, threads), false, clusters(5));
            EXPECT_EQ(flat(many.dendrogram()), flat(one.dendrogram())) << describe(c) << ", " << threads << " threads";
            EXPECT_EQ(many.labels(), one.labels()) << describe(c);
        }
    }
}

// Above 16384 points the scans of single and Ward linkage are split into
// chunks over the pool (with one thread they never are), so these compare
// the two paths. 17000 points: the first ~600 steps scan two chunks. The
// O(n^2) fits make these the slowest tests here (about 1.3 s and 3 s in a
// Debug build).
const Blobs& blobs_17000() {
    static const Blobs b = make_blobs({{0, 0}, {6, 0}, {0, 6}, {6, 6}}, 4250, 2.0f, 12);
    return b;
}

void expect_chunked_scans_match(Linkage linkage) {
    const Blobs& b = blobs_17000();
    const Combination c{linkage, Metric::l2};
    const StridedPoints x = row_major(b.values, b.n, b.d);
    const Clustering one = Clustering::fit_agglomerative(x, options(c, 1), false, clusters(4));
    const Clustering two = Clustering::fit_agglomerative(x, options(c, 2), false, clusters(4));
    expect_valid_dendrogram(one.dendrogram(), b.n, describe(c));
    EXPECT_EQ(flat(two.dendrogram()), flat(one.dendrogram())) << describe(c);
    EXPECT_EQ(two.labels(), one.labels()) << describe(c);
}

TEST(Agglomerative, SingleLinkageChunkedScansMatchTheSerialScan) {
    expect_chunked_scans_match(Linkage::single);
}

TEST(Agglomerative, WardChunkedScansMatchTheSerialScan) {
    expect_chunked_scans_match(Linkage::ward);
}

// ---------------------------------------------------------------------------
// A naive reference: the full double distance matrix, the closest active
// pair merged each step, Lance-Williams updates. O(n^3), fine for n ~ 100.

double point_distance(const float* a, const float* b, int32_t d, Metric metric) {
    double s = 0.0, na = 0.0, nb = 0.0;
    for (int32_t j = 0; j < d; ++j) {
        const double u = a[j], v = b[j];
        if (metric == Metric::l2) s += (u - v) * (u - v);
        if (metric == Metric::l1) s += std::fabs(u - v);
        if (metric == Metric::cosine) {
            s += u * v;
            na += u * u;
            nb += v * v;
        }
    }
    if (metric == Metric::l2) return std::sqrt(s);
    if (metric == Metric::l1) return s;
    return 1.0 - s / std::sqrt(na * nb);
}

std::vector<double> naive_merge_distances(const std::vector<float>& x, int64_t n, int32_t d, const Combination& c) {
    const auto N = static_cast<size_t>(n);
    std::vector<double> D(N * N);
    for (size_t i = 0; i < N; ++i)
        for (size_t j = 0; j < N; ++j) D[i * N + j] = point_distance(&x[i * d], &x[j * d], d, c.metric);
    std::vector<double> size(N, 1.0);
    std::vector<bool> active(N, true);
    std::vector<double> out;
    for (size_t step = 0; step + 1 < N; ++step) {
        size_t bi = 0, bj = 0;
        double best = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < N; ++i) {
            if (!active[i]) continue;
            for (size_t j = i + 1; j < N; ++j) {
                if (active[j] && D[i * N + j] < best) {
                    best = D[i * N + j];
                    bi = i;
                    bj = j;
                }
            }
        }
        out.push_back(best);
        const double ni = size[bi], nj = size[bj];
        for (size_t k = 0; k < N; ++k) {
            if (!active[k] || k == bi || k == bj) continue;
            const double dik = D[bi * N + k], djk = D[bj * N + k], nk = size[k];
            double v = 0.0;
            switch (c.linkage) {
                case Linkage::single: v = std::min(dik, djk); break;
                case Linkage::complete: v = std::max(dik, djk); break;
                case Linkage::average: v = (ni * dik + nj * djk) / (ni + nj); break;
                case Linkage::ward:
                    v = std::sqrt(((ni + nk) * dik * dik + (nj + nk) * djk * djk - nk * best * best) / (ni + nj + nk));
                    break;
            }
            D[bj * N + k] = D[k * N + bj] = v;
        }
        size[bj] = ni + nj;
        active[bi] = false;
    }
    return out;
}

TEST(Agglomerative, MergeDistancesMatchANaiveReference) {
    // 130 random points: past 64 slots, so the matrix of complete and
    // average linkage is compacted (twice) along the way.
    const int64_t n = 130;
    const int32_t d = 3;
    std::vector<float> x;
    Rng rng(77, 0);
    for (int64_t i = 0; i < n * d; ++i) x.push_back(static_cast<float>(rng.uniform01() * 10.0 - 3.0));
    for (const Combination& c : combinations()) {
        const Clustering fit = Clustering::fit_agglomerative(row_major(x, n, d), options(c), false, clusters(3));
        const std::vector<double> want = naive_merge_distances(x, n, d, c);
        const std::vector<Merge>& z = fit.dendrogram();
        ASSERT_EQ(z.size(), want.size()) << describe(c);
        for (size_t i = 0; i < z.size(); ++i) {
            // Complete and average keep float32 distances.
            EXPECT_NEAR(z[i].distance, want[i], 2e-6 * std::max(1.0, want[i])) << describe(c) << " merge " << i;
        }
    }
}

// Complete and average linkage keep each cluster's nearest lower-slot
// neighbour between merges and update or invalidate it as clusters merge;
// 400 points in 2-D (hundreds of merges, three compactions) exercise every
// path of that bookkeeping against the naive reference.
TEST(Agglomerative, MatrixLinkagesMatchTheNaiveReferenceOverManyMerges) {
    const int64_t n = 400;
    const int32_t d = 2;
    std::vector<float> x;
    Rng rng(1234, 0);
    for (int64_t i = 0; i < n * d; ++i) x.push_back(static_cast<float>(rng.uniform01() * 100.0));
    for (const Combination& c : {Combination{Linkage::complete, Metric::l2}, Combination{Linkage::average, Metric::l2},
                                 Combination{Linkage::average, Metric::l1}}) {
        const Clustering fit = Clustering::fit_agglomerative(row_major(x, n, d), options(c), false, clusters(3));
        const std::vector<double> want = naive_merge_distances(x, n, d, c);
        const std::vector<Merge>& z = fit.dendrogram();
        ASSERT_EQ(z.size(), want.size()) << describe(c);
        for (size_t i = 0; i < z.size(); ++i) {
            EXPECT_NEAR(z[i].distance, want[i], 2e-6 * std::max(1.0, want[i])) << describe(c) << " merge " << i;
        }
    }
}

// ---------------------------------------------------------------------------
// 1-D points 0, 1, 10, 11, 30: every linkage merges {0,1} and {10,11} at 1,
// then the pairs, then 30.

const std::vector<float> kLine = {0, 1, 10, 11, 30};

Clustering fit_line(Linkage linkage, CutRequest cut) {
    return Clustering::fit_agglomerative(row_major(kLine, 5, 1), options({linkage, Metric::l2}), false, cut);
}

TEST(Agglomerative, HandCheckedDendrograms) {
    // Ward: sqrt(2 * 2 * 2 / 4) * 10 for the pairs; sqrt(2 * 4 * 1 / 5) * 24.5 last.
    const double pairs[] = {9.0, 11.0, 10.0, std::sqrt(2.0) * 10.0};
    const double last[] = {19.0, 30.0, 24.5, std::sqrt(1.6) * 24.5};
    const Linkage linkages[] = {Linkage::single, Linkage::complete, Linkage::average, Linkage::ward};
    for (int l = 0; l < 4; ++l) {
        const std::vector<Merge> z = fit_line(linkages[l], clusters(2)).dendrogram();
        const std::string what = linkage_name(linkages[l]);
        ASSERT_EQ(z.size(), 4u) << what;
        EXPECT_EQ(flat({z[0], z[1]}), (std::vector<double>{0, 1, 1, 2, 2, 3, 1, 2})) << what;
        EXPECT_EQ(z[2].a, 5) << what;
        EXPECT_EQ(z[2].b, 6) << what;
        EXPECT_EQ(z[2].size, 4) << what;
        EXPECT_NEAR(z[2].distance, pairs[l], 1e-6) << what;
        EXPECT_EQ(z[3].a, 4) << what;
        EXPECT_EQ(z[3].b, 7) << what;
        EXPECT_EQ(z[3].size, 5) << what;
        EXPECT_NEAR(z[3].distance, last[l], 1e-5) << what;
    }
}

TEST(Agglomerative, CutByClusterCount) {
    using L = std::vector<int32_t>;
    EXPECT_EQ(fit_line(Linkage::single, clusters(1)).labels(), (L{0, 0, 0, 0, 0}));
    EXPECT_EQ(fit_line(Linkage::single, clusters(2)).labels(), (L{0, 0, 0, 0, 1}));
    EXPECT_EQ(fit_line(Linkage::single, clusters(3)).labels(), (L{0, 0, 1, 1, 2}));
    EXPECT_EQ(fit_line(Linkage::single, clusters(4)).labels(), (L{0, 0, 1, 2, 3}));
    EXPECT_EQ(fit_line(Linkage::single, clusters(5)).labels(), (L{0, 1, 2, 3, 4}));
    const Clustering three = fit_line(Linkage::single, clusters(3));
    EXPECT_EQ(three.count(), 3);
    EXPECT_EQ(three.centers(), (std::vector<float>{0.5f, 10.5f, 30.0f}));
    EXPECT_DOUBLE_EQ(three.inertia(), 1.0);  // four points 0.5 from their means
}

TEST(Agglomerative, CutByThreshold) {
    // Single linkage distances 1, 1, 9, 19; merges at or above the
    // threshold are undone.
    const struct {
        double threshold;
        int32_t count;
    } cases[] = {{0.5, 5}, {1.0, 5}, {1.5, 3}, {9.0, 3}, {9.5, 2}, {19.0, 2}, {19.01, 1}, {1000.0, 1}};
    for (const auto& c : cases) {
        const Clustering fit = fit_line(Linkage::single, threshold(c.threshold));
        EXPECT_EQ(fit.count(), c.count) << "threshold " << c.threshold;
        EXPECT_EQ(*std::max_element(fit.labels().begin(), fit.labels().end()), c.count - 1);
    }
    EXPECT_EQ(fit_line(Linkage::single, threshold(1.5)).labels(), (std::vector<int32_t>{0, 0, 1, 1, 2}));
    // Complete linkage joins the pairs only at 11.
    EXPECT_EQ(fit_line(Linkage::complete, threshold(10.5)).count(), 3);
    EXPECT_EQ(fit_line(Linkage::complete, threshold(11.5)).count(), 2);
}

TEST(Agglomerative, CutAgainEqualsAFitWithThatCut) {
    const Blobs& b = blobs_600();
    const StridedPoints x = row_major(b.values, b.n, b.d);
    for (const Combination& c : combinations()) {
        const Clustering fit = Clustering::fit_agglomerative(x, options(c), false, clusters(2));
        const std::vector<Merge>& z = fit.dendrogram();
        const double middle = z[z.size() - 10].distance;
        for (const CutRequest& r : {clusters(1), clusters(7), clusters(b.n), threshold(middle), threshold(1e9)}) {
            const Clustering again = fit.cut(r, "t", "k");
            const Clustering direct = Clustering::fit_agglomerative(x, options(c), false, r);
            const std::string what =
                describe(c) + " cut " + std::to_string(r.n_clusters) + "/" + std::to_string(r.distance_threshold);
            EXPECT_EQ(again.labels(), direct.labels()) << what;
            EXPECT_EQ(again.count(), direct.count()) << what;
            EXPECT_EQ(again.centers(), direct.centers()) << what;
            EXPECT_EQ(again.inertia(), direct.inertia()) << what;
        }
        // A threshold at a merge distance undoes that merge and all above.
        EXPECT_EQ(fit.cut(threshold(middle), "t", "k").count(), clusters_at_threshold(z, b.n, middle));
        EXPECT_GE(clusters_at_threshold(z, b.n, middle), 10) << describe(c);
        // The cut leaves the original alone.
        EXPECT_EQ(fit.count(), 2);
    }
}

TEST(Agglomerative, BadCutsAreNamed) {
    const StridedPoints x = row_major(kLine, 5, 1);
    const AgglomerativeOptions o = options({Linkage::single, Metric::l2});
    auto fit = [&](CutRequest r) { return Clustering::fit_agglomerative(x, o, false, r, "def"); };
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->n_clusters is 6", fit(clusters(6)));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->n_clusters is -1", fit(clusters(-1)));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->distance_threshold is -1", fit(CutRequest{-1.0, 0}));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->distance_threshold",
                        fit(CutRequest{std::numeric_limits<double>::quiet_NaN(), 0}));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->distance_threshold",
                        fit(CutRequest{std::numeric_limits<double>::infinity(), 0}));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "set exactly one", fit(CutRequest{2.0, 3}));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->n_clusters is 0", fit(CutRequest{0.0, 0}));
    // Re-cutting names the parameters it was given.
    const Clustering ok = fit(clusters(2));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "n_clusters is 9", ok.cut(clusters(9), "threshold", "n_clusters"));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "threshold is 1", ok.cut(CutRequest{1.0, 1}, "threshold", "k"));
}

TEST(Agglomerative, WardNeedsL2) {
    const Blobs& b = blobs_600();
    for (Metric m : {Metric::l1, Metric::cosine}) {
        EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, std::string("def->metric is ") + metric_name(m),
                            Clustering::fit_agglomerative(row_major(b.values, b.n, b.d), options({Linkage::ward, m}),
                                                          false, clusters(2), "def"));
    }
}

TEST(Agglomerative, CosineRejectsAnAllZeroPointByNumber) {
    std::vector<float> x = {1, 2, 3, 1, 0, 0, 2, 2, 0, 0, 1, 1};
    x[9] = 0;  // point 3 is (0, 0, 0)
    x[10] = 0;
    x[11] = 0;
    for (Linkage l : {Linkage::single, Linkage::complete, Linkage::average}) {
        EXPECT_PIDAIL_ERROR(
            ErrorKind::invalid_argument, "x row 3 is all zeros",
            Clustering::fit_agglomerative(row_major(x, 4, 3), options({l, Metric::cosine}), false, clusters(2)));
    }
    // Other metrics take it.
    EXPECT_NO_THROW(
        Clustering::fit_agglomerative(row_major(x, 4, 3), options({Linkage::single, Metric::l1}), false, clusters(2)));
}

TEST(Agglomerative, MemoryLimitOfTheDistanceMatrix) {
    EXPECT_EQ(distance_matrix_bytes(0), 0u);
    EXPECT_EQ(distance_matrix_bytes(1), 0u);
    // Whole 4 x 4 tiles of float32 over the upper triangle: T (T + 1) / 2
    // tiles of 64 bytes for T = ceil(n / 4).
    EXPECT_EQ(distance_matrix_bytes(2), 64u);
    EXPECT_EQ(distance_matrix_bytes(100), 20800u);
    EXPECT_EQ(distance_matrix_bytes(100000), 20000800000u);
    EXPECT_EQ(distance_matrix_bytes(int64_t{1} << 40), std::numeric_limits<uint64_t>::max());

    const Blobs b = make_blobs({{0, 0}, {5, 5}}, 50, 1.0f, 3);  // 100 points: 20800 bytes
    const StridedPoints x = row_major(b.values, b.n, b.d);
    for (Linkage l : {Linkage::complete, Linkage::average}) {
        AgglomerativeOptions o = options({l, Metric::l2});
        o.memory_limit = 20799;
        try {
            (void)Clustering::fit_agglomerative(x, o, false, clusters(2), "def");
            ADD_FAILURE() << linkage_name(l) << ": no error";
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::out_of_memory);
            const std::string m = e.what();
            EXPECT_THAT(m, testing::HasSubstr("100 points")) << m;
            EXPECT_THAT(m, testing::HasSubstr("20.8 kB")) << m;  // the size needed
            EXPECT_THAT(m, testing::HasSubstr("def->memory_limit")) << m;
            EXPECT_THAT(m, testing::HasSubstr("k-means")) << m;
        }
        o.memory_limit = 20800;  // exactly enough
        EXPECT_EQ(Clustering::fit_agglomerative(x, o, false, clusters(2)).count(), 2) << linkage_name(l);
    }
    // Single and Ward linkage need no matrix: the limit does not apply.
    for (Linkage l : {Linkage::single, Linkage::ward}) {
        AgglomerativeOptions o = options({l, Metric::l2});
        o.memory_limit = 1;
        const Clustering c = Clustering::fit_agglomerative(x, o, false, clusters(2));
        EXPECT_TRUE(same_partition(c.labels(), b.truth)) << linkage_name(l);
    }
}

TEST(Agglomerative, NegativeThreadsAreNamed) {
    AgglomerativeOptions o = options({Linkage::average, Metric::l2});
    o.threads = -2;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->threads is -2",
                        Clustering::fit_agglomerative(row_major(kLine, 5, 1), o, false, clusters(2), "def"));
}

TEST(Agglomerative, DuplicatedPointsEveryLinkage) {
    // Three distinct directions (for cosine too), each point four times.
    const float distinct[3][2] = {{1, 0}, {0, 3}, {-2, -2}};
    std::vector<float> x;
    std::vector<int32_t> truth;
    for (int i = 0; i < 12; ++i) {
        x.push_back(distinct[i % 3][0]);
        x.push_back(distinct[i % 3][1]);
        truth.push_back(i % 3);
    }
    for (const Combination& c : combinations()) {
        const Clustering fit = Clustering::fit_agglomerative(row_major(x, 12, 2), options(c), false, clusters(3));
        expect_valid_dendrogram(fit.dendrogram(), 12, describe(c));
        EXPECT_TRUE(same_partition(fit.labels(), truth)) << describe(c);
        EXPECT_EQ(fit.inertia(), 0.0) << describe(c);
        // The nine merges of equal points come first, at distance 0 (cosine:
        // 1 - the rounded dot product of two unit vectors, within 1e-6).
        const double zero = c.metric == Metric::cosine ? 1e-6 : 0.0;
        EXPECT_LE(fit.dendrogram()[8].distance, zero) << describe(c);
        EXPECT_GT(fit.dendrogram()[9].distance, 0.1) << describe(c);
        EXPECT_EQ(fit.cut(threshold(1e-3), "t", "k").count(), 3) << describe(c);
    }
}

TEST(Agglomerative, AllEqualPointsEveryLinkage) {
    const std::vector<float> x(10 * 2, 1.5f);
    for (const Combination& c : combinations()) {
        for (bool standardize : {false, true}) {
            if (standardize && c.metric == Metric::cosine) continue;  // centred, every point is 0
            const Clustering fit =
                Clustering::fit_agglomerative(row_major(x, 10, 2), options(c), standardize, clusters(3));
            expect_valid_dendrogram(fit.dendrogram(), 10, describe(c));
            EXPECT_EQ(fit.count(), 3) << describe(c);
            EXPECT_EQ(fit.inertia(), 0.0) << describe(c);
            const double zero = c.metric == Metric::cosine ? 1e-6 : 0.0;
            for (const Merge& m : fit.dendrogram()) EXPECT_LE(m.distance, zero) << describe(c);
            for (float v : fit.centers()) EXPECT_EQ(v, 1.5f) << describe(c);
            EXPECT_EQ(fit.cut(threshold(0.5), "t", "k").count(), 1) << describe(c);
        }
    }
}

TEST(Agglomerative, OnePoint) {
    const std::vector<float> x = {2, -1, 4};
    for (const Combination& c : combinations()) {
        const Clustering fit = Clustering::fit_agglomerative(row_major(x, 1, 3), options(c), false, clusters(1));
        EXPECT_TRUE(fit.dendrogram().empty()) << describe(c);
        EXPECT_EQ(fit.labels(), (std::vector<int32_t>{0})) << describe(c);
        EXPECT_EQ(fit.centers(), x) << describe(c);
        EXPECT_EQ(fit.inertia(), 0.0) << describe(c);
        EXPECT_EQ(fit.cut(threshold(3.0), "t", "k").count(), 1) << describe(c);
        EXPECT_EQ(fit.predict(row_major(x, 1, 3), "x"), (std::vector<int32_t>{0})) << describe(c);
        EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "n_clusters is 2",
                            Clustering::fit_agglomerative(row_major(x, 1, 3), options(c), false, clusters(2), "def"));
    }
}

TEST(Agglomerative, TwoPoints) {
    const std::vector<float> x = {0, 0, 3, 4};  // L2 5, L1 7
    for (const Combination& c : combinations()) {
        if (c.metric == Metric::cosine) continue;  // (0, 0) has no direction
        const Clustering fit = Clustering::fit_agglomerative(row_major(x, 2, 2), options(c), false, clusters(2));
        ASSERT_EQ(fit.dendrogram().size(), 1u);
        const Merge& m = fit.dendrogram()[0];
        EXPECT_EQ(m.a, 0);
        EXPECT_EQ(m.b, 1);
        EXPECT_EQ(m.size, 2);
        EXPECT_NEAR(m.distance, c.metric == Metric::l1 ? 7.0 : 5.0, 1e-6) << describe(c);
        EXPECT_EQ(fit.labels(), (std::vector<int32_t>{0, 1}));
        EXPECT_EQ(fit.cut(clusters(1), "t", "k").labels(), (std::vector<int32_t>{0, 0}));
        EXPECT_EQ(fit.cut(threshold(5.0), "t", "k").count(), 2) << describe(c);
        EXPECT_DOUBLE_EQ(fit.cut(clusters(1), "t", "k").inertia(), 12.5) << describe(c);
    }
    // Cosine: perpendicular directions are 1 apart.
    const std::vector<float> y = {2, 0, 0, 5};
    const Clustering cos = Clustering::fit_agglomerative(
        row_major(y, 2, 2), options({Linkage::average, Metric::cosine}), false, clusters(2));
    EXPECT_NEAR(cos.dendrogram()[0].distance, 1.0, 1e-6);
}

// Two clusters of two points each, with means A = (2.2, 0) and B = (1.5, 1.5):
// from the origin B is nearer in L2 (2.12 against 2.2) and A in L1 (2.2
// against 3).
const std::vector<float> kTwoPairs = {2.2f, -0.1f, 1.4f, 1.6f, 2.2f, 0.1f, 1.6f, 1.4f};

TEST(Agglomerative, PredictUsesTheClusteringsMetric) {
    const std::vector<float> origin = {0, 0};
    const Clustering l2 = Clustering::fit_agglomerative(row_major(kTwoPairs, 4, 2),
                                                        options({Linkage::single, Metric::l2}), false, clusters(2));
    const Clustering l1 = Clustering::fit_agglomerative(row_major(kTwoPairs, 4, 2),
                                                        options({Linkage::single, Metric::l1}), false, clusters(2));
    ASSERT_EQ(l2.labels(), (std::vector<int32_t>{0, 1, 0, 1}));
    ASSERT_EQ(l1.labels(), (std::vector<int32_t>{0, 1, 0, 1}));
    EXPECT_EQ(l2.predict(row_major(origin, 1, 2), "x"), (std::vector<int32_t>{1}));
    EXPECT_EQ(l1.predict(row_major(origin, 1, 2), "x"), (std::vector<int32_t>{0}));
    // Means, as centres.
    const std::vector<float> means = l1.centers();
    EXPECT_NEAR(means[0], 2.2f, 1e-6f);
    EXPECT_NEAR(means[1], 0.0f, 1e-6f);
    EXPECT_NEAR(means[2], 1.5f, 1e-6f);
    EXPECT_NEAR(means[3], 1.5f, 1e-6f);
}

TEST(Agglomerative, PredictWithCosineLooksAtDirectionOnly) {
    // Cluster 0 along the x axis far out, cluster 1 on the diagonal near the
    // origin. (1, 0.1) is near cluster 1 in L2 but points along cluster 0.
    const std::vector<float> x = {10, -0.5f, 1, 1.1f, 10, 0.5f, 1.1f, 1};
    const std::vector<float> q = {1, 0.1f, 0.2f, 0.25f, 100, 90};
    const Clustering cos = Clustering::fit_agglomerative(row_major(x, 4, 2), options({Linkage::single, Metric::cosine}),
                                                         false, clusters(2));
    const Clustering l2 =
        Clustering::fit_agglomerative(row_major(x, 4, 2), options({Linkage::single, Metric::l2}), false, clusters(2));
    ASSERT_EQ(cos.labels(), (std::vector<int32_t>{0, 1, 0, 1}));
    ASSERT_EQ(l2.labels(), (std::vector<int32_t>{0, 1, 0, 1}));
    EXPECT_EQ(cos.predict(row_major(q, 3, 2), "x"), (std::vector<int32_t>{0, 1, 1}));
    EXPECT_EQ(l2.predict(row_major(q, 3, 2), "x"), (std::vector<int32_t>{1, 1, 0}));
}

TEST(Agglomerative, PredictOnTrainingClustersOfSeparatedBlobs) {
    // Every feature separates some blobs, so that z-scores keep them apart.
    const Blobs b = make_blobs({{0, 0, 0}, {10, 0, 10}, {0, 10, 10}}, 40, 1.0f, 8);
    for (const Combination& c : combinations()) {
        if (c.metric == Metric::cosine) continue;  // blobs around the origin have no shared direction
        for (bool standardize : {false, true}) {
            const Clustering fit =
                Clustering::fit_agglomerative(row_major(b.values, b.n, b.d), options(c), standardize, clusters(3));
            EXPECT_TRUE(same_partition(fit.labels(), b.truth)) << describe(c) << " standardize " << standardize;
            EXPECT_EQ(fit.predict(row_major(b.values, b.n, b.d), "x"), fit.labels())
                << describe(c) << " standardize " << standardize;
        }
    }
}

TEST(Agglomerative, PredictWithTheWrongColumnCount) {
    const Clustering fit = fit_line(Linkage::ward, clusters(2));
    const std::vector<float> q = {1, 2};
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "x->cols is 2", fit.predict(row_major(q, 1, 2), "x"));
}

// Coordinates near float32's range are finite, so accepted; the float32
// scans must not overflow into a wrong answer or a crash (Ward's scan costs
// are n_a n_b / (n_a + n_b) * squared distance, infinite here). Either the
// right partition or an invalid_argument error is acceptable.
TEST(Agglomerative, HugeButFiniteCoordinates) {
    const std::vector<int32_t> truth = {0, 0, 0, 1, 1, 1};
    for (float scale : {1e19f, 1e20f, 3e37f}) {
        std::vector<float> x = {-1.0f, -1.1f, -0.9f, 1.0f, 1.1f, 0.9f};
        for (float& v : x) v *= scale;
        for (Linkage l : {Linkage::single, Linkage::complete, Linkage::average, Linkage::ward}) {
            const std::string what = std::string(linkage_name(l)) + " at scale " + testing::PrintToString(scale);
            try {
                const Clustering c =
                    Clustering::fit_agglomerative(row_major(x, 6, 1), options({l, Metric::l2}), false, clusters(2));
                expect_valid_dendrogram(c.dendrogram(), 6, what);
                EXPECT_EQ(c.labels(), truth) << what;
            } catch (const Error& e) {
                EXPECT_EQ(e.kind(), ErrorKind::invalid_argument) << what << ": " << e.what();
            }
        }
    }
}

TEST(Agglomerative, ProgressAndCancelling) {
    const Blobs& b = blobs_600();
    for (const Combination& c : {Combination{Linkage::single, Metric::l2}, Combination{Linkage::average, Metric::l1},
                                 Combination{Linkage::ward, Metric::l2}}) {
        AgglomerativeOptions o = options(c);
        int64_t last_done = 0;
        int calls = 0;
        o.progress = Progress([&](const ProgressReport& r) {
            EXPECT_STREQ(r.stage, "agglomerative");
            EXPECT_EQ(r.total, b.n - 1);
            EXPECT_GT(r.done, last_done);
            last_done = r.done;
            ++calls;
            return true;
        });
        (void)Clustering::fit_agglomerative(row_major(b.values, b.n, b.d), o, false, clusters(2));
        EXPECT_EQ(last_done, b.n - 1) << describe(c);
        EXPECT_GE(calls, 50) << describe(c);
        EXPECT_LE(calls, 200) << describe(c);

        calls = 0;
        o.progress = Progress([&](const ProgressReport&) { return ++calls < 2; });
        EXPECT_PIDAIL_ERROR(ErrorKind::cancelled, "cancelled",
                            Clustering::fit_agglomerative(row_major(b.values, b.n, b.d), o, false, clusters(2)));
        EXPECT_EQ(calls, 2) << describe(c);
    }
}

}  // namespace
}  // namespace pidail
