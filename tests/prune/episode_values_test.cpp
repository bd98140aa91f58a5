// Returns-to-go and outcome observations follow each episode, also across
// the gaps a previous selection leaves; pruning quality and the one-call
// pipeline.
#include "prune/episode_values.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "prune/pipeline.hpp"
#include "prune_datasets.hpp"

namespace pidail {
namespace {

using testing::discrete;
using testing::hand_dataset;
using testing::HandEpisode;

TEST(ReturnsToGo, DiscountsAlongEachEpisodeAndStopsAtItsEnd) {
    const Dataset ds = hand_dataset(discrete(2), {HandEpisode{{0, 0, 0}, {}, {1.0f, 2.0f, 4.0f}},
                                                  HandEpisode{{1, 1}, {}, {3.0f, 5.0f}, {}, {}, false}});
    const std::vector<double> q = returns_to_go(ds, 0.5);
    ASSERT_EQ(q.size(), 5u);
    EXPECT_DOUBLE_EQ(q[2], 4.0);
    EXPECT_DOUBLE_EQ(q[1], 2.0 + 0.5 * 4.0);
    EXPECT_DOUBLE_EQ(q[0], 1.0 + 0.5 * 4.0);
    EXPECT_DOUBLE_EQ(q[4], 5.0);  // truncated: no bootstrap
    EXPECT_DOUBLE_EQ(q[3], 3.0 + 0.5 * 5.0);
}

TEST(ReturnsToGo, DiscountsOverTheStepsAGapSkips) {
    const Dataset full = hand_dataset(discrete(2), {HandEpisode{{0, 0, 0, 0}, {}, {1.0f, 2.0f, 4.0f, 8.0f}}});
    const std::vector<uint8_t> keep{1, 0, 0, 1};
    const Dataset gapped = full.select(keep.data(), keep.size());
    const std::vector<double> q = returns_to_go(gapped, 0.5);
    ASSERT_EQ(q.size(), 2u);
    EXPECT_DOUBLE_EQ(q[1], 8.0);
    EXPECT_DOUBLE_EQ(q[0], 1.0 + 0.125 * 8.0);  // step 0 to step 3: gamma^3
}

TEST(OutcomeObservations, HorizonStepsAheadOrTheLastObservation) {
    // s_t = t for t = 0 .. 5 (5 transitions).
    const Dataset ds = hand_dataset(discrete(2), {HandEpisode{{0, 0, 0, 0, 0}}});
    const std::vector<const float*> out = outcome_observations(ds, 2);
    std::vector<float> values;
    for (const float* p : out) values.push_back(*p);
    EXPECT_EQ(values, (std::vector<float>{2, 3, 4, 5, 5}));  // s_5 is next_obs of the last transition
    const std::vector<const float*> far = outcome_observations(ds, 100);
    for (const float* p : far) EXPECT_EQ(*p, 5.0f);
}

TEST(OutcomeObservations, AcrossGapsTheFirstStoredObservationAtOrAfterTheTarget) {
    // s_t = t; keep steps 0, 1, 4, 5 of 6 transitions (s_0 .. s_6).
    const Dataset full = hand_dataset(discrete(2), {HandEpisode{{0, 0, 0, 0, 0, 0}}});
    const std::vector<uint8_t> keep{1, 1, 0, 0, 1, 1};
    const Dataset ds = full.select(keep.data(), keep.size());
    const std::vector<const float*> out = outcome_observations(ds, 1);
    std::vector<float> values;
    for (const float* p : out) values.push_back(*p);
    // step 0 -> s_1 (stored as obs of step 1); step 1 -> s_2 (next_obs of step 1);
    // step 4 -> s_5; step 5 -> s_6.
    EXPECT_EQ(values, (std::vector<float>{1, 2, 5, 6}));
    const std::vector<const float*> two = outcome_observations(ds, 2);
    values.clear();
    for (const float* p : two) values.push_back(*p);
    // step 0 -> s_2 (next_obs of step 1); step 1 -> s_3 is gone: the next stored, s_4.
    EXPECT_EQ(values, (std::vector<float>{2, 4, 6, 6}));
}

TEST(PruneQuality, CountsRemovalsAgainstTheDeviatedFlags) {
    HandEpisode e{{0, 0, 1, 0, 1, 1}};
    e.deviated = {0, 0, 1, 0, 1, 0};
    const Dataset ds = hand_dataset(discrete(2), {e});
    PruneReport r;
    r.keep = {1, 0, 0, 1, 1, 0};  // removed: 1 (clean), 2 (deviated), 5 (clean)
    const PruneQuality q = prune_quality(r, ds);
    EXPECT_EQ(q.true_pos, 1);
    EXPECT_EQ(q.false_pos, 2);
    EXPECT_EQ(q.true_neg, 2);
    EXPECT_EQ(q.false_neg, 1);
    EXPECT_DOUBLE_EQ(q.precision, 1.0 / 3.0);
    EXPECT_DOUBLE_EQ(q.recall, 0.5);
    EXPECT_DOUBLE_EQ(q.f1, 2.0 * (1.0 / 3.0) * 0.5 / (1.0 / 3.0 + 0.5));
    r.keep.assign(6, 1);  // nothing removed: precision and F1 are 0, not NaN
    const PruneQuality none = prune_quality(r, ds);
    EXPECT_EQ(none.precision, 0.0);
    EXPECT_EQ(none.f1, 0.0);
    r.keep.assign(5, 1);
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "ds holds 6 transitions but the report is of 5", prune_quality(r, ds));
    const Dataset unknown = hand_dataset(discrete(2), {HandEpisode{{0, 1}}});
    EXPECT_PIDAIL_ERROR(ErrorKind::unsupported, "ds has no deviated flags", prune_quality(r, unknown));
}

TEST(Pipeline, ClustersPrunesAndSelects) {
    // Observations 0 .. 11 in two clear clusters (k-means, k = 2); the low
    // cluster always acts 0, the high one mixes: group dispersion at X = 50
    // removes the mixed cluster.
    HandEpisode e{{0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 1}};
    for (int t = 0; t <= 12; ++t) e.obs.push_back({t < 6 ? static_cast<float>(t) : 100.0f + static_cast<float>(t)});
    const Dataset ds = hand_dataset(discrete(2), {e});
    PruneOptions o;
    o.remove_above_percentile = 50.0;
    o.min_group_size = 1;
    const Clusterer kmeans = [](const StridedPoints& p) {
        KMeansOptions k;
        k.k = 2;
        k.n_init = 1;
        return Clustering::fit_kmeans(p, k, false);
    };
    const PrunedDataset out = cluster_and_prune(ds, kmeans, o);
    EXPECT_EQ(out.data.size(), 6);
    EXPECT_EQ(out.report.kept, 6);
    ASSERT_EQ(out.labels.size(), 12u);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(out.data.columns().step[static_cast<size_t>(i)], i);
    o.horizon = 0;
    int clustered = 0;
    const Clusterer counting = [&](const StridedPoints& p) {
        ++clustered;
        return kmeans(p);
    };
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.horizon is 0", cluster_and_prune(ds, counting, o));
    EXPECT_EQ(clustered, 0);  // bad options fail before the clustering's work
}

}  // namespace
}  // namespace pidail
