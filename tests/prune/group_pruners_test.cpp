// Group and outcome dispersion on hand-built datasets: which groups go, the
// threshold, ties at the threshold, small and empty groups, automatic
// thresholds, and the horizon running past an episode's end.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "prune/prune.hpp"
#include "prune_datasets.hpp"

namespace pidail {
namespace {

using testing::discrete;
using testing::hand_dataset;
using testing::HandEpisode;

// Groups 0, 1, 2 of four transitions each: group 0 always takes action 0
// (Gini 0), group 1 splits 2/2 (Gini 0.5), group 2 takes 0, 1, 2, 2
// (Gini 1 - (1 + 1 + 4) / 16 = 0.625).
struct ThreeGroups {
    Dataset ds = hand_dataset(discrete(3), {HandEpisode{{0, 0, 0, 0, 0, 1, 0, 1, 0, 1, 2, 2}}});
    std::vector<int32_t> labels{0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2};
};

// percentile < 0: the automatic (Otsu) cut.
PruneOptions group_options(double percentile) {
    PruneOptions o;
    o.method = PruneMethod::group_dispersion;
    if (percentile < 0.0) {
        o.threshold = Threshold::otsu;
    } else {
        o.remove_above_percentile = percentile;
    }
    o.min_group_size = 1;
    return o;
}

TEST(GroupDispersion, RemovesGroupsAboveThePercentileOfScores) {
    const ThreeGroups t;
    const PruneReport r = prune(t.ds, t.labels.data(), t.labels.size(), group_options(50.0));
    ASSERT_EQ(r.groups.size(), 3u);
    EXPECT_DOUBLE_EQ(r.groups[0].score, 0.0);
    EXPECT_DOUBLE_EQ(r.groups[1].score, 0.5);
    EXPECT_DOUBLE_EQ(r.groups[2].score, 0.625);
    EXPECT_DOUBLE_EQ(r.threshold, 0.5);  // the median of 0, 0.5, 0.625
    EXPECT_EQ(r.groups[0].decision, GroupDecision::kept);
    EXPECT_EQ(r.groups[1].decision, GroupDecision::kept);  // at the threshold: kept
    EXPECT_EQ(r.groups[2].decision, GroupDecision::removed);
    EXPECT_EQ(r.groups[2].kept, 0);
    EXPECT_EQ(r.groups[1].kept, 4);
    EXPECT_EQ(r.kept, 8);
    EXPECT_EQ(r.keep, (std::vector<uint8_t>{1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0}));
    EXPECT_DOUBLE_EQ(r.groups[2].cut, 0.5);
}

TEST(GroupDispersion, InterpolatedPercentileAndTheExtremes) {
    const ThreeGroups t;
    // 75th percentile of (0, 0.5, 0.625): 0.5 + 0.5 * 0.125 = 0.5625.
    PruneReport r = prune(t.ds, t.labels.data(), t.labels.size(), group_options(75.0));
    EXPECT_DOUBLE_EQ(r.threshold, 0.5625);
    EXPECT_EQ(r.kept, 8);
    r = prune(t.ds, t.labels.data(), t.labels.size(), group_options(100.0));
    EXPECT_EQ(r.kept, 12);  // nothing lies above the largest score
    r = prune(t.ds, t.labels.data(), t.labels.size(), group_options(0.0));
    EXPECT_EQ(r.kept, 4);  // everything above the smallest goes
}

TEST(GroupDispersion, EntropyInNats) {
    const ThreeGroups t;
    PruneOptions o = group_options(50.0);
    o.measure = Dispersion::entropy;
    const PruneReport r = prune(t.ds, t.labels.data(), t.labels.size(), o);
    EXPECT_DOUBLE_EQ(r.groups[0].score, 0.0);
    EXPECT_NEAR(r.groups[1].score, std::log(2.0), 1e-15);
    EXPECT_NEAR(r.groups[2].score, -(0.25 * std::log(0.25) * 2 + 0.5 * std::log(0.5)), 1e-15);
    EXPECT_EQ(r.groups[2].decision, GroupDecision::removed);
}

TEST(GroupDispersion, TiesAtTheThresholdAreKept) {
    // Groups 1 and 2 both split 2/2: scores 0, 0.5, 0.5; the median is 0.5.
    const Dataset ds = hand_dataset(discrete(2), {HandEpisode{{0, 0, 0, 0, 0, 1, 0, 1, 1, 0, 1, 0}}});
    const std::vector<int32_t> labels{0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2};
    const PruneReport r = prune(ds, labels.data(), labels.size(), group_options(50.0));
    EXPECT_EQ(r.kept, 12);
    for (const GroupReport& g : r.groups) EXPECT_EQ(g.decision, GroupDecision::kept);
}

TEST(GroupDispersion, SmallAndEmptyGroupsAreKeptAndLeftOutOfThePercentile) {
    // Label 1 is unused (empty); group 3 has two members, below min_group_size 3,
    // and its high dispersion neither removes it nor moves the threshold.
    const Dataset ds = hand_dataset(discrete(3), {HandEpisode{{0, 0, 0, 0, 1, 0, 1, 2, 0, 1}}});
    const std::vector<int32_t> labels{0, 0, 0, 0, 2, 2, 2, 2, 3, 3};
    PruneOptions o = group_options(50.0);
    o.min_group_size = 3;
    const PruneReport r = prune(ds, labels.data(), labels.size(), o);
    ASSERT_EQ(r.groups.size(), 4u);
    EXPECT_EQ(r.groups[1].decision, GroupDecision::empty);
    EXPECT_EQ(r.groups[1].size, 0);
    EXPECT_EQ(r.groups[3].decision, GroupDecision::too_small);
    EXPECT_EQ(r.groups[3].kept, 2);
    EXPECT_DOUBLE_EQ(r.groups[3].score, 0.0);
    EXPECT_TRUE(std::isnan(r.groups[3].cut));
    // Scored: group 0 (0) and group 2 (actions 1, 0, 1, 2: Gini 0.625): median 0.3125.
    EXPECT_DOUBLE_EQ(r.threshold, 0.3125);
    EXPECT_EQ(r.groups[2].decision, GroupDecision::removed);
    EXPECT_EQ(r.kept, 6);
}

TEST(GroupDispersion, NoScoredGroupMeansNothingRemoved) {
    const ThreeGroups t;
    PruneOptions o = group_options(50.0);
    o.min_group_size = 5;
    const PruneReport r = prune(t.ds, t.labels.data(), t.labels.size(), o);
    EXPECT_TRUE(std::isnan(r.threshold));
    EXPECT_EQ(r.kept, 12);
}

TEST(GroupDispersion, AutomaticThresholdIsOtsusSplit) {
    // Five groups of 4: Gini 0, 0, 0.375 (3/1), 0.625, 0.625.
    const Dataset ds =
        hand_dataset(discrete(3), {HandEpisode{{0, 0, 0, 0, 1, 1, 1, 1, 0, 0, 0, 1, 0, 1, 2, 2, 2, 2, 1, 0}}});
    const std::vector<int32_t> labels{0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4};
    const PruneReport r = prune(ds, labels.data(), labels.size(), group_options(-1.0));
    // Splits: {0,0}|{.375,.625,.625}: 2*3*(0-.5417)^2 = 1.76; {0,0,.375}|{.625,.625}: 6*(.125-.625)^2 = 1.5.
    EXPECT_DOUBLE_EQ(r.threshold, 0.0);
    EXPECT_EQ(r.kept, 8);
    // All scores equal: Otsu has no split, nothing is removed.
    const ThreeGroups same;
    const std::vector<int32_t> one_group(12, 0);
    const PruneReport flat = prune(same.ds, one_group.data(), one_group.size(), group_options(-1.0));
    EXPECT_TRUE(std::isnan(flat.threshold));
    EXPECT_EQ(flat.kept, 12);
}

TEST(GroupDispersion, ContinuousActionsVarianceAndGaussianEntropy) {
    // 1-D actions: group 0 = {0, 2} (variance 1), group 1 = {0, 0.2} (0.01),
    // group 2 = {1, 1} (0). Entropy: 1/2 log(2 pi e (var + ridge)), the ridge
    // 1e-6 var + 1e-12.
    HandEpisode e;
    e.continuous = {{0.0f}, {2.0f}, {0.0f}, {0.2f}, {1.0f}, {1.0f}};
    const Dataset ds = hand_dataset(testing::continuous(1), {e});
    const std::vector<int32_t> labels{0, 0, 1, 1, 2, 2};
    PruneReport r = prune(ds, labels.data(), labels.size(), group_options(50.0));
    EXPECT_DOUBLE_EQ(r.groups[0].score, 1.0);
    EXPECT_NEAR(r.groups[1].score, 0.01, 1e-9);  // 0.2f is not exactly 0.2
    EXPECT_EQ(r.groups[2].score, 0.0);
    EXPECT_EQ(r.keep, (std::vector<uint8_t>{0, 0, 1, 1, 1, 1}));
    PruneOptions o = group_options(50.0);
    o.measure = Dispersion::entropy;
    r = prune(ds, labels.data(), labels.size(), o);
    constexpr double kTwoPiE = 17.079468445347132;
    EXPECT_NEAR(r.groups[0].score, 0.5 * std::log(kTwoPiE * (1.0 + 1e-6 + 1e-12)), 1e-12);
    EXPECT_NEAR(r.groups[2].score, 0.5 * std::log(kTwoPiE * 1e-12), 1e-9);  // identical samples: far below
    EXPECT_LT(r.groups[2].score, r.groups[1].score);
    EXPECT_EQ(r.keep, (std::vector<uint8_t>{0, 0, 1, 1, 1, 1}));
}

// Outcome dispersion: two episodes whose observations are s_t = t (episode
// 0) and s_t = 10 t (episode 1). With H = 2 the outcome of the transition
// at step t is s_{t+2}, or the episode's last observation.
TEST(OutcomeDispersion, JudgesObservationsHorizonStepsAhead) {
    HandEpisode a{{0, 0, 0, 0}};  // s_0 .. s_4 = 0 .. 4
    HandEpisode b{{1, 1, 1, 1}};
    for (int t = 0; t <= 4; ++t) b.obs.push_back({10.0f * static_cast<float>(t)});
    const Dataset ds = hand_dataset(discrete(2), {a, b});
    // Group 0: steps 0 and 1 of episode 0 -> outcomes s_2 = 2, s_3 = 3 (var 0.25).
    // Group 1: steps 2 and 3 of episode 0 -> s_4 = 4 and, past the end, s_4 = 4 (var 0).
    // Group 2: steps 0 and 3 of episode 1 -> s_2 = 20 and the last s_4 = 40 (var 100).
    // Group 3: steps 1 and 2 of episode 1 -> 30, 40 (var 25).
    const std::vector<int32_t> labels{0, 0, 1, 1, 2, 3, 3, 2};
    PruneOptions o = group_options(50.0);
    o.method = PruneMethod::outcome_dispersion;
    o.horizon = 2;
    const PruneReport r = prune(ds, labels.data(), labels.size(), o);
    EXPECT_DOUBLE_EQ(r.groups[0].score, 0.25);
    EXPECT_DOUBLE_EQ(r.groups[1].score, 0.0);
    EXPECT_DOUBLE_EQ(r.groups[2].score, 100.0);
    EXPECT_DOUBLE_EQ(r.groups[3].score, 25.0);
    EXPECT_DOUBLE_EQ(r.threshold, 12.625);  // median of 0, 0.25, 25, 100
    EXPECT_EQ(r.groups[2].decision, GroupDecision::removed);
    EXPECT_EQ(r.groups[3].decision, GroupDecision::removed);
    EXPECT_EQ(r.keep, (std::vector<uint8_t>{1, 1, 1, 1, 0, 0, 0, 0}));
    // The action dispersion of every group is 0 here: only outcomes differ.
}

TEST(PruneChecks, BadLabelsAndOptionsAreClearErrors) {
    const ThreeGroups t;
    std::vector<int32_t> labels = t.labels;
    labels[5] = -1;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "labels[5] is -1",
                        prune(t.ds, labels.data(), labels.size(), group_options(50)));
    labels[5] = 12;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "labels[5] is 12; labels are group ids in [0, 12)",
                        prune(t.ds, labels.data(), labels.size(), group_options(50)));
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "n is 11 but the dataset holds 12",
                        prune(t.ds, t.labels.data(), 11, group_options(50)));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "labels is NULL", prune(t.ds, nullptr, 12, group_options(50)));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.remove_above_percentile is nan",
                        prune(t.ds, t.labels.data(), 12, group_options(std::nan(""))));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.remove_above_percentile is 100.5",
                        prune(t.ds, t.labels.data(), 12, group_options(100.5)));
    PruneOptions o = group_options(50);
    o.horizon = 0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.horizon is 0", prune(t.ds, t.labels.data(), 12, o));
    o = group_options(50);
    o.gamma = 1.5;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.gamma is 1.5", prune(t.ds, t.labels.data(), 12, o));
    o = group_options(50);
    o.min_group_size = 0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.min_group_size is 0",
                        prune(t.ds, t.labels.data(), 12, o));
    o = group_options(50);
    o.gate_percentile = -3;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.gate_percentile is -3",
                        prune(t.ds, t.labels.data(), 12, o));
}

TEST(PruneChecks, AnEmptyDatasetGivesAnEmptyReport) {
    const Dataset ds(discrete(2));
    const PruneReport r = prune(ds, nullptr, 0, group_options(50));
    EXPECT_TRUE(r.keep.empty());
    EXPECT_TRUE(r.groups.empty());
    EXPECT_EQ(r.kept, 0);
}

TEST(PruneChecks, ProgressCanCancel) {
    const ThreeGroups t;
    PruneOptions o = group_options(50);
    int calls = 0;
    o.progress = Progress([&](const ProgressReport& p) {
        EXPECT_STREQ(p.stage, "prune");
        ++calls;
        return p.done == 0;
    });
    EXPECT_PIDAIL_ERROR(ErrorKind::cancelled, "cancelled pruning", prune(t.ds, t.labels.data(), 12, o));
    EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace pidail
