// k-means through pidail::Clustering: results bit-identical whatever the
// thread count, Lloyd and Hamerly agreeing, seeds, standardisation, degenerate
// data (constant features, duplicates, all-equal points, k = n), predict,
// progress and cancellation, and every rejected option named in its message.
// Agreement with scikit-learn is sklearn_agreement_test.cpp's business.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "cluster/clustering.hpp"
#include "cluster_fixtures.hpp"
#include "core/random.hpp"
#include "synthetic_points.hpp"

namespace pidail {
namespace {

using test::Blobs;
using test::make_blobs;
using test::row_major;
using test::same_partition;

StridedPoints view(const Blobs& b) {
    return row_major(b.values, b.n, b.d);
}

// Six blobs that overlap enough to take a few dozen iterations.
const Blobs& overlapping_blobs() {
    static const Blobs b = make_blobs({{0, 0, 0}, {3, 0, 1}, {0, 3, 2}, {3, 3, 0}, {1.5f, 1.5f, 4}, {5, 1, 3}}, 750,
                                      2.0f, 1);  // 4500 points
    return b;
}

// Four blobs far apart from one another.
const Blobs& separated_blobs() {
    static const Blobs b = make_blobs({{0, 0}, {20, 0}, {0, 20}, {20, 20}}, 600, 1.0f, 2);  // 2400 points
    return b;
}

KMeansOptions options(int32_t k, KMeansAlgorithm algorithm = KMeansAlgorithm::automatic) {
    KMeansOptions o;
    o.k = k;
    o.n_init = 3;
    o.algorithm = algorithm;
    return o;
}

void expect_identical(const Clustering& got, const Clustering& want, const std::string& what) {
    EXPECT_EQ(got.labels(), want.labels()) << what;
    EXPECT_EQ(got.centers(), want.centers()) << what;
    // Bit for bit, not approximately.
    const double got_inertia = got.inertia();
    const double want_inertia = want.inertia();
    EXPECT_EQ(std::memcmp(&got_inertia, &want_inertia, sizeof(double)), 0)
        << what << ": " << got_inertia << " vs " << want_inertia;
    EXPECT_EQ(got.iterations(), want.iterations()) << what;
}

TEST(KMeans, ThreadCountDoesNotChangeAnyBit) {
    const Blobs& b = overlapping_blobs();
    for (KMeansAlgorithm algorithm : {KMeansAlgorithm::lloyd, KMeansAlgorithm::hamerly}) {
        const char* name = algorithm == KMeansAlgorithm::lloyd ? "Lloyd" : "Hamerly";
        KMeansOptions o = options(6, algorithm);
        o.threads = 1;
        const Clustering one = Clustering::fit_kmeans(view(b), o, false);
        EXPECT_GT(one.iterations(), 3) << name << ": the data should take some iterations";
        for (int32_t threads : {2, 3}) {
            o.threads = threads;
            expect_identical(Clustering::fit_kmeans(view(b), o, false), one,
                             std::string(name) + " with " + std::to_string(threads) + " threads");
        }
    }
}

TEST(KMeans, ThreadCountDoesNotChangeAnyBitWhenStandardized) {
    const Blobs& b = overlapping_blobs();
    KMeansOptions o = options(5);
    o.threads = 1;
    const Clustering one = Clustering::fit_kmeans(view(b), o, true);
    o.threads = 3;
    expect_identical(Clustering::fit_kmeans(view(b), o, true), one, "standardized, 3 threads");
}

TEST(KMeans, LloydAndHamerlyAgreeOnSeparatedData) {
    const Blobs& b = separated_blobs();
    const Clustering lloyd = Clustering::fit_kmeans(view(b), options(4, KMeansAlgorithm::lloyd), false);
    const Clustering hamerly = Clustering::fit_kmeans(view(b), options(4, KMeansAlgorithm::hamerly), false);
    EXPECT_TRUE(same_partition(lloyd.labels(), b.truth));
    EXPECT_EQ(hamerly.labels(), lloyd.labels());
    EXPECT_EQ(hamerly.centers(), lloyd.centers());
    EXPECT_EQ(hamerly.inertia(), lloyd.inertia());
}

TEST(KMeans, LloydAndHamerlyAgreeOnOverlappingData) {
    // The header promises every algorithm gives Lloyd's result; overlapping
    // blobs are where Hamerly's bounds decide most often.
    const Blobs& b = overlapping_blobs();
    const Clustering lloyd = Clustering::fit_kmeans(view(b), options(6, KMeansAlgorithm::lloyd), false);
    const Clustering hamerly = Clustering::fit_kmeans(view(b), options(6, KMeansAlgorithm::hamerly), false);
    EXPECT_EQ(hamerly.labels(), lloyd.labels());
    EXPECT_EQ(hamerly.iterations(), lloyd.iterations());
    EXPECT_NEAR(hamerly.inertia(), lloyd.inertia(), 1e-9 * lloyd.inertia());
}

TEST(KMeans, TheSameSeedGivesTheSameResult) {
    const Blobs& b = overlapping_blobs();
    KMeansOptions o = options(6);
    o.seed = 1234;
    expect_identical(Clustering::fit_kmeans(view(b), o, false), Clustering::fit_kmeans(view(b), o, false),
                     "seed 1234 twice");
}

TEST(KMeans, DifferentSeedsGiveDifferentInitialCentres) {
    // One iteration from one k-means++ seeding: the centres still show
    // where the seeding put them.
    const Blobs& b = overlapping_blobs();
    std::set<std::vector<float>> distinct;
    for (uint64_t seed = 0; seed < 6; ++seed) {
        KMeansOptions o = options(6);
        o.n_init = 1;
        o.max_iter = 1;
        o.seed = seed;
        distinct.insert(Clustering::fit_kmeans(view(b), o, false).centers());
    }
    EXPECT_GE(distinct.size(), 5u);
}

TEST(KMeans, MoreRestartsAreNeverWorse) {
    // Restart 0 of n_init = 4 is the single run of n_init = 1 (same seed
    // and stream), and the lowest inertia is kept.
    const Blobs& b = overlapping_blobs();
    int strictly_better = 0;
    for (uint64_t seed = 0; seed < 4; ++seed) {
        KMeansOptions o = options(6);
        o.seed = seed;
        o.n_init = 1;
        const double single = Clustering::fit_kmeans(view(b), o, false).inertia();
        o.n_init = 4;
        const double best = Clustering::fit_kmeans(view(b), o, false).inertia();
        EXPECT_LE(best, single) << "seed " << seed;
        strictly_better += best < single ? 1 : 0;
    }
    (void)strictly_better;  // usually > 0, but not guaranteed
}

// Feature 0 is uniform noise over [0, 10000]; features 1 and 2 hold two
// tight groups at 0 and 1. Unscaled, feature 0's variance swamps the rest
// and k = 2 cuts it in half; standardised, the groups win (within-cluster
// sum ~ 1.0 n against ~ 2.25 n for the cut across feature 0).
Blobs dominated_by_one_feature() {
    Blobs b;
    b.n = 1000;
    b.d = 3;
    Rng rng(5, 0);
    for (int64_t i = 0; i < b.n; ++i) {
        const int32_t group = static_cast<int32_t>(i % 2);
        b.truth.push_back(group);
        b.values.push_back(static_cast<float>(rng.uniform01() * 10000.0));
        b.values.push_back(static_cast<float>(group + (rng.uniform01() - 0.5) * 0.1));
        b.values.push_back(static_cast<float>(group + (rng.uniform01() - 0.5) * 0.1));
    }
    return b;
}

TEST(KMeans, StandardizeKeepsAHugeVarianceFeatureFromDominating) {
    const Blobs b = dominated_by_one_feature();
    KMeansOptions o = options(2);
    o.n_init = 10;
    const Clustering raw = Clustering::fit_kmeans(view(b), o, false);
    EXPECT_FALSE(same_partition(raw.labels(), b.truth)) << "the test data does not show the effect";
    const Clustering scaled = Clustering::fit_kmeans(view(b), o, true);
    EXPECT_TRUE(same_partition(scaled.labels(), b.truth));
    // Centres come back in the caller's units: features 1 and 2 at the groups.
    const std::vector<float> c = scaled.centers();
    ASSERT_EQ(c.size(), 6u);
    const int32_t zero_group = c[1] < 0.5f ? 0 : 1;
    for (int32_t j = 1; j < 3; ++j) {
        EXPECT_NEAR(c[static_cast<size_t>(zero_group * 3 + j)], 0.0f, 0.01f);
        EXPECT_NEAR(c[static_cast<size_t>((1 - zero_group) * 3 + j)], 1.0f, 0.01f);
        EXPECT_NEAR(c[0], 5000.0f, 500.0f);
    }
    // predict scales new points the same way.
    EXPECT_EQ(scaled.predict(view(b), "x"), scaled.labels());
}

TEST(KMeans, ConstantFeatureWithStandardize) {
    // Feature 1 is 5 everywhere: it is only centred, never divided by 0.
    Blobs b = make_blobs({{0, 5}, {10, 5}}, 100, 1.0f, 3);
    for (int64_t i = 0; i < b.n; ++i) b.values[static_cast<size_t>(i * 2 + 1)] = 5.0f;
    const Clustering c = Clustering::fit_kmeans(view(b), options(2), true);
    EXPECT_TRUE(std::isfinite(c.inertia()));
    EXPECT_TRUE(same_partition(c.labels(), b.truth));
    const std::vector<float> centres = c.centers();
    ASSERT_EQ(centres.size(), 4u);
    EXPECT_EQ(centres[1], 5.0f);
    EXPECT_EQ(centres[3], 5.0f);
    EXPECT_EQ(c.predict(view(b), "x"), c.labels());
}

TEST(KMeans, ConstantFeatureFarFromZeroWithStandardize) {
    // A constant of 1e6: its float32 rounding must not be mistaken for spread.
    Blobs b = make_blobs({{0, 0}, {10, 0}}, 100, 1.0f, 4);
    for (int64_t i = 0; i < b.n; ++i) b.values[static_cast<size_t>(i * 2 + 1)] = 1e6f + 0.5f;
    const Clustering c = Clustering::fit_kmeans(view(b), options(2), true);
    EXPECT_TRUE(same_partition(c.labels(), b.truth));
    EXPECT_EQ(c.centers()[1], 1e6f + 0.5f);
}

TEST(KMeans, DuplicatedPoints) {
    // Three distinct points, each 40 times.
    std::vector<float> x;
    for (int i = 0; i < 120; ++i) {
        const float v = static_cast<float>((i % 3) * 7);
        x.push_back(v);
        x.push_back(-v);
    }
    const StridedPoints points = row_major(x, 120, 2);
    const Clustering three = Clustering::fit_kmeans(points, options(3), false);
    EXPECT_EQ(three.inertia(), 0.0);
    std::vector<int32_t> truth;
    for (int i = 0; i < 120; ++i) truth.push_back(i % 3);
    EXPECT_TRUE(same_partition(three.labels(), truth));
    // More clusters than distinct points: still a valid result.
    for (KMeansAlgorithm algorithm : {KMeansAlgorithm::lloyd, KMeansAlgorithm::hamerly}) {
        const Clustering five = Clustering::fit_kmeans(points, options(5, algorithm), false);
        EXPECT_EQ(five.inertia(), 0.0);
        EXPECT_EQ(five.count(), 5);
        for (int32_t l : five.labels()) {
            ASSERT_GE(l, 0);
            ASSERT_LT(l, 5);
        }
        for (float v : five.centers()) EXPECT_TRUE(std::isfinite(v));
    }
}

TEST(KMeans, AllEqualPoints) {
    const std::vector<float> x(50 * 3, 2.5f);
    for (KMeansAlgorithm algorithm : {KMeansAlgorithm::lloyd, KMeansAlgorithm::hamerly}) {
        for (bool standardize : {false, true}) {
            const Clustering c = Clustering::fit_kmeans(row_major(x, 50, 3), options(3, algorithm), standardize);
            EXPECT_EQ(c.inertia(), 0.0);
            EXPECT_EQ(c.count(), 3);
            for (int32_t l : c.labels()) {
                ASSERT_GE(l, 0);
                ASSERT_LT(l, 3);
            }
            for (float v : c.centers()) EXPECT_EQ(v, 2.5f);
            for (int32_t l : c.predict(row_major(x, 50, 3), "x")) EXPECT_EQ(l, c.labels()[0]);
        }
    }
}

TEST(KMeans, OneClusterIsTheMean) {
    const std::vector<float> x = {0, 0, 2, 0, 0, 4, 2, 4};
    for (KMeansAlgorithm algorithm : {KMeansAlgorithm::automatic, KMeansAlgorithm::lloyd, KMeansAlgorithm::hamerly}) {
        const Clustering c = Clustering::fit_kmeans(row_major(x, 4, 2), options(1, algorithm), false);
        EXPECT_EQ(c.labels(), (std::vector<int32_t>{0, 0, 0, 0}));
        EXPECT_EQ(c.centers(), (std::vector<float>{1, 2}));
        EXPECT_DOUBLE_EQ(c.inertia(), 4 * 5.0);
    }
}

TEST(KMeans, AsManyClustersAsPoints) {
    // A 6 x 7 grid: every point its own cluster.
    std::vector<float> x;
    for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 7; ++j) {
            x.push_back(static_cast<float>(i));
            x.push_back(static_cast<float>(j * 3));
        }
    }
    for (KMeansAlgorithm algorithm : {KMeansAlgorithm::lloyd, KMeansAlgorithm::hamerly}) {
        const Clustering c = Clustering::fit_kmeans(row_major(x, 42, 2), options(42, algorithm), false);
        EXPECT_EQ(c.inertia(), 0.0);
        EXPECT_EQ(std::set<int32_t>(c.labels().begin(), c.labels().end()).size(), 42u);
    }
    // And one point, one cluster.
    const std::vector<float> one = {3, 4};
    const Clustering single = Clustering::fit_kmeans(row_major(one, 1, 2), options(1), false);
    EXPECT_EQ(single.labels(), (std::vector<int32_t>{0}));
    EXPECT_EQ(single.centers(), one);
    EXPECT_EQ(single.inertia(), 0.0);
}

TEST(KMeans, PredictOnTheTrainingPointsGivesTheLabels) {
    const Blobs& b = overlapping_blobs();
    for (bool standardize : {false, true}) {
        KMeansOptions o = options(6);
        o.threads = 2;
        const Clustering c = Clustering::fit_kmeans(view(b), o, standardize);
        EXPECT_EQ(c.predict(view(b), "x"), c.labels()) << "standardize " << standardize;
    }
}

TEST(KMeans, PredictNewPointsGoesToTheNearestCentre) {
    const Blobs& b = separated_blobs();
    const Clustering c = Clustering::fit_kmeans(view(b), options(4), false);
    const std::vector<float> centres = c.centers();
    const std::vector<float> queries = {1, 1, 19, 2, -3, 18, 25, 25};
    const std::vector<int32_t> labels = c.predict(row_major(queries, 4, 2), "x");
    ASSERT_EQ(labels.size(), 4u);
    for (size_t q = 0; q < 4; ++q) {
        size_t nearest = 0;
        double best = std::numeric_limits<double>::infinity();
        for (size_t k = 0; k < 4; ++k) {
            const double dx = queries[q * 2] - centres[k * 2];
            const double dy = queries[q * 2 + 1] - centres[k * 2 + 1];
            if (dx * dx + dy * dy < best) {
                best = dx * dx + dy * dy;
                nearest = k;
            }
        }
        EXPECT_EQ(labels[q], static_cast<int32_t>(nearest)) << "query " << q;
    }
}

TEST(KMeans, PredictWithTheWrongColumnCountIsAShapeError) {
    const Blobs& b = separated_blobs();
    const Clustering c = Clustering::fit_kmeans(view(b), options(4), false);
    const std::vector<float> three_cols = {1, 2, 3, 4, 5, 6};
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "x->cols is 3", c.predict(row_major(three_cols, 2, 3), "x"));
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "2 columns", c.predict(row_major(three_cols, 6, 1), "x"));
}

TEST(KMeans, ProgressIsReportedOncePerIteration) {
    const Blobs& b = separated_blobs();
    KMeansOptions o = options(4);
    o.n_init = 2;
    o.max_iter = 50;
    std::vector<ProgressReport> seen;
    std::vector<std::vector<double>> metrics;
    o.progress = Progress([&](const ProgressReport& r) {
        seen.push_back(r);
        metrics.emplace_back(r.metric_values, r.metric_values + r.n_metrics);
        EXPECT_EQ(r.n_metrics, 4);
        EXPECT_STREQ(r.metric_names[0], "run");
        EXPECT_STREQ(r.metric_names[1], "iteration");
        return true;
    });
    const Clustering c = Clustering::fit_kmeans(view(b), o, false);
    ASSERT_GE(seen.size(), 2u);
    for (size_t i = 0; i < seen.size(); ++i) {
        EXPECT_STREQ(seen[i].stage, "kmeans");
        EXPECT_EQ(seen[i].done, static_cast<int64_t>(i + 1));
        EXPECT_EQ(seen[i].total, 2 * 50);
    }
    // Both restarts reported, the first as run 0 from iteration 1.
    EXPECT_EQ(metrics.front()[0], 0.0);
    EXPECT_EQ(metrics.front()[1], 1.0);
    EXPECT_EQ(metrics.back()[0], 1.0);
    (void)c;
}

TEST(KMeans, GivenInitialCentresMeanOneRun) {
    const Blobs& b = separated_blobs();
    KMeansOptions o = options(4);
    o.n_init = 5;
    o.max_iter = 40;
    o.init = {1, 1, 19, 1, 1, 19, 19, 19};
    int64_t total = -1;
    o.progress = Progress([&](const ProgressReport& r) {
        total = r.total;
        return true;
    });
    const Clustering c = Clustering::fit_kmeans(view(b), o, false);
    EXPECT_EQ(total, 40);
    // Started at the blobs in this order, the labels are the blobs'.
    EXPECT_EQ(c.labels(), b.truth);
}

TEST(KMeans, GivenInitialCentresAreInTheCallersUnits) {
    // With standardize, init is still given in the input's units; started at
    // the blobs' centres, the labels are the blobs'.
    const Blobs b = dominated_by_one_feature();
    KMeansOptions o = options(2);
    o.init = {5000, 0, 0, 5000, 1, 1};
    const Clustering c = Clustering::fit_kmeans(view(b), o, true);
    EXPECT_EQ(c.labels(), b.truth);
    const std::vector<float> centres = c.centers();
    EXPECT_NEAR(centres[1], 0.0f, 0.01f);
    EXPECT_NEAR(centres[4], 1.0f, 0.01f);
}

TEST(KMeans, CancellingFromTheProgressCallback) {
    const Blobs& b = overlapping_blobs();
    KMeansOptions o = options(6);
    int calls = 0;
    o.progress = Progress([&](const ProgressReport&) { return ++calls < 3; });
    EXPECT_PIDAIL_ERROR(ErrorKind::cancelled, "cancelled", Clustering::fit_kmeans(view(b), o, false));
    EXPECT_EQ(calls, 3);
}

// Long seeding (here 20,000 points x 500 centres) reports as it goes and
// can be cancelled before the first iteration; the reports change nothing.
TEST(KMeans, LongSeedingReportsAndCanBeCancelled) {
    Rng rng(7, 0);
    std::vector<float> values(20000 * 8);
    for (float& v : values) v = static_cast<float>(rng.uniform01());
    const StridedPoints x = row_major(values, 20000, 8);
    KMeansOptions o = options(500);
    o.n_init = 1;
    o.max_iter = 2;
    std::vector<int64_t> seeding;
    o.progress = Progress([&](const ProgressReport& r) {
        if (std::string(r.stage) == "kmeans_seeding") {
            EXPECT_EQ(r.total, 500);
            seeding.push_back(r.done);
        }
        return true;
    });
    const Clustering watched = Clustering::fit_kmeans(x, o, false);
    ASSERT_GE(seeding.size(), 10u);
    EXPECT_TRUE(std::is_sorted(seeding.begin(), seeding.end()));
    EXPECT_LT(seeding.back(), 500);

    o.progress = Progress();
    EXPECT_EQ(Clustering::fit_kmeans(x, o, false).centers(), watched.centers());

    bool iterated = false;
    o.progress = Progress([&](const ProgressReport& r) {
        iterated = iterated || std::string(r.stage) == "kmeans";
        return false;
    });
    EXPECT_PIDAIL_ERROR(ErrorKind::cancelled, "cancelled k-means++ seeding", Clustering::fit_kmeans(x, o, false));
    EXPECT_FALSE(iterated);
}

TEST(KMeans, BadOptionsAreNamed) {
    const Blobs& b = separated_blobs();  // 2400 points, 2 columns
    auto fit = [&](KMeansOptions o) { return Clustering::fit_kmeans(view(b), std::move(o), false, "def"); };
    KMeansOptions o = options(4);

    o.k = 0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->k is 0", fit(o));
    o.k = -3;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->k is -3", fit(o));
    o.k = 2401;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->k is 2401", fit(o));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "(2400)", fit(o));
    o = options(4);

    o.n_init = 0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->n_init is 0", fit(o));
    o = options(4);
    o.max_iter = 0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->max_iter is 0", fit(o));
    o = options(4);
    o.tol = -1e-3;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->tol is -0.001", fit(o));
    o.tol = std::numeric_limits<double>::quiet_NaN();
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->tol", fit(o));
    o.tol = std::numeric_limits<double>::infinity();
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->tol", fit(o));
    o = options(4);
    o.threads = -1;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->threads is -1", fit(o));
    o = options(4);
    o.init = {1, 2, 3};
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "def->init", fit(o));
    o.init = {1, 1, 19, 1, 1, 19, 19, std::numeric_limits<float>::quiet_NaN()};
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def->init", fit(o));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "row 3, column 1", fit(o));

    // The edges are accepted.
    o = options(4);
    o.tol = 0.0;
    o.max_iter = 1;
    o.n_init = 1;
    EXPECT_EQ(fit(o).iterations(), 1);
}

// Coordinates whose squares overflow float32 are still finite input. The
// float32 distance expansion must not turn them into a wrong answer (or a
// crash); either the right partition or an invalid_argument error is fine.
TEST(KMeans, HugeButFiniteCoordinates) {
    for (float scale : {1e20f, 3e37f}) {
        std::vector<float> x = {-1.0f, -1.1f, -0.9f, 1.0f, 1.1f, 0.9f};
        for (float& v : x) v *= scale;
        for (KMeansAlgorithm algorithm : {KMeansAlgorithm::lloyd, KMeansAlgorithm::hamerly}) {
            const std::string what = std::string(algorithm == KMeansAlgorithm::lloyd ? "Lloyd" : "Hamerly") +
                                     " at scale " + testing::PrintToString(scale);
            try {
                const Clustering c = Clustering::fit_kmeans(row_major(x, 6, 1), options(2, algorithm), false);
                EXPECT_TRUE(same_partition(c.labels(), {0, 0, 0, 1, 1, 1})) << what;
                EXPECT_TRUE(std::isfinite(c.inertia())) << what;
            } catch (const Error& e) {
                EXPECT_EQ(e.kind(), ErrorKind::invalid_argument) << what << ": " << e.what();
            }
        }
    }
}

TEST(KMeans, NonFinitePointsAreNamedByRowAndColumn) {
    std::vector<float> x = {0, 0, 1, 1, 2, 2, 3, 3};
    x[5] = std::numeric_limits<float>::infinity();
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "row 2, column 1",
                        Clustering::fit_kmeans(row_major(x, 4, 2), options(2), false));
    x[5] = 2;
    x[6] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "row 3, column 0",
                        Clustering::fit_kmeans(row_major(x, 4, 2), options(2), false));
}

}  // namespace
}  // namespace pidail
