// Action value and action frequency on hand-built datasets: which
// transitions of a group stay, ties, the gate, automatic cuts, continuous
// actions, and the paper's variance property (section 4.3).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/random.hpp"
#include "prune/group_measures.hpp"
#include "prune/groups.hpp"
#include "prune/prune.hpp"
#include "prune_datasets.hpp"

namespace pidail {
namespace {

using testing::continuous;
using testing::discrete;
using testing::hand_dataset;
using testing::HandEpisode;

// keep_percent < 0: the automatic (Otsu) cut.
PruneOptions within(PruneMethod method, double keep_percent) {
    PruneOptions o;
    o.method = method;
    if (keep_percent < 0.0) {
        o.threshold = Threshold::otsu;
    } else {
        o.keep_percent = keep_percent;
    }
    o.min_group_size = 1;
    return o;
}

std::vector<uint8_t> keep_of(const Dataset& ds, const std::vector<int32_t>& labels, const PruneOptions& o) {
    return prune(ds, labels.data(), labels.size(), o).keep;
}

// One group, actions with counts 5 (action 2), 3 (action 0), 2 (action 1).
struct Counts532 {
    Dataset ds = hand_dataset(discrete(3), {HandEpisode{{2, 0, 2, 1, 2, 0, 2, 1, 0, 2}}});
    std::vector<int32_t> labels = std::vector<int32_t>(10, 0);
};

TEST(ActionFrequency, KeepsTheMostFrequentActionsUntilTheirShareReachesX) {
    const Counts532 t;
    auto kept_actions = [&](double x) {
        const PruneReport r = prune(t.ds, t.labels.data(), 10, within(PruneMethod::action_frequency, x));
        std::vector<int> present(3, 0);
        for (size_t i = 0; i < 10; ++i) {
            if (r.keep[i] != 0) present[static_cast<size_t>(t.ds.columns().discrete_actions[i])] = 1;
        }
        return present;
    };
    EXPECT_EQ(kept_actions(0.0), (std::vector<int>{0, 0, 1}));   // the mode only
    EXPECT_EQ(kept_actions(50.0), (std::vector<int>{0, 0, 1}));  // 5/10 reaches 50 %
    EXPECT_EQ(kept_actions(50.1), (std::vector<int>{1, 0, 1}));
    EXPECT_EQ(kept_actions(80.0), (std::vector<int>{1, 0, 1}));  // 8/10 reaches 80 %
    EXPECT_EQ(kept_actions(80.5), (std::vector<int>{1, 1, 1}));
    const PruneReport r = prune(t.ds, t.labels.data(), 10, within(PruneMethod::action_frequency, 60.0));
    EXPECT_EQ(r.groups[0].decision, GroupDecision::thinned);
    EXPECT_EQ(r.groups[0].kept, 8);
    EXPECT_DOUBLE_EQ(r.groups[0].cut, 3.0);  // the smallest kept count
    EXPECT_NEAR(r.groups[0].score, 1.0 - (0.25 + 0.09 + 0.04), 1e-15);
}

TEST(ActionFrequency, EquallyFrequentActionsAreKeptTogether) {
    // Counts 4, 4, 2: even X = 0 keeps both modes.
    const Dataset ds = hand_dataset(discrete(3), {HandEpisode{{0, 1, 0, 1, 0, 1, 0, 1, 2, 2}}});
    const std::vector<int32_t> labels(10, 0);
    const PruneReport r = prune(ds, labels.data(), 10, within(PruneMethod::action_frequency, 0.0));
    EXPECT_EQ(r.kept, 8);
    EXPECT_EQ(r.keep, (std::vector<uint8_t>{1, 1, 1, 1, 1, 1, 1, 1, 0, 0}));
}

TEST(ActionFrequency, AutomaticKeepsTheActionsAboveOtsusSplitOfCounts) {
    // Counts 6, 5, 1, 1: the split between 1 and 5 keeps actions 0 and 1.
    const Dataset ds = hand_dataset(discrete(4), {HandEpisode{{0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 3}}});
    const std::vector<int32_t> labels(13, 0);
    const PruneReport r = prune(ds, labels.data(), 13, within(PruneMethod::action_frequency, -1.0));
    EXPECT_EQ(r.kept, 11);
    EXPECT_DOUBLE_EQ(r.groups[0].cut, 5.0);
}

TEST(ActionFrequency, ContinuousKeepsActionsNearestTheGroupMean) {
    // 1-D actions 0, 1, 2, 3, 14: mean 4, distances 4, 3, 2, 1, 10.
    HandEpisode e;
    e.continuous = {{0.0f}, {1.0f}, {2.0f}, {3.0f}, {14.0f}};
    const Dataset ds = hand_dataset(continuous(1), {e});
    const std::vector<int32_t> labels(5, 0);
    const PruneReport r = prune(ds, labels.data(), 5, within(PruneMethod::action_frequency, 50.0));
    EXPECT_DOUBLE_EQ(r.groups[0].cut, 3.0);  // median distance
    EXPECT_EQ(r.keep, (std::vector<uint8_t>{0, 1, 1, 1, 0}));
    // Automatic: Otsu splits the distances {1, 2, 3, 4} | {10}.
    const PruneReport a = prune(ds, labels.data(), 5, within(PruneMethod::action_frequency, -1.0));
    EXPECT_DOUBLE_EQ(a.groups[0].cut, 4.0);
    EXPECT_EQ(a.keep, (std::vector<uint8_t>{1, 1, 1, 1, 0}));
}

TEST(ActionFrequency, GateThinsOnlyTheMostDispersedGroups) {
    // Group 0: counts 3/1 (Gini 0.375); group 1: 2/2 (0.5); group 2: 4/0 (0).
    const Dataset ds = hand_dataset(discrete(2), {HandEpisode{{0, 0, 0, 1, 0, 1, 0, 1, 1, 1, 1, 1}}});
    const std::vector<int32_t> labels{0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2};
    PruneOptions o = within(PruneMethod::action_frequency, 0.0);
    o.gate_percentile = 50.0;  // median dispersion 0.375: only group 1 is above it
    const PruneReport r = prune(ds, labels.data(), labels.size(), o);
    EXPECT_DOUBLE_EQ(r.threshold, 0.375);
    EXPECT_EQ(r.groups[0].decision, GroupDecision::kept);
    EXPECT_EQ(r.groups[0].kept, 4);
    EXPECT_EQ(r.groups[1].decision, GroupDecision::kept);  // its two modes tie: nothing removed
    EXPECT_EQ(r.groups[2].decision, GroupDecision::kept);
    o.gate_percentile = 0.0;  // no gate: group 0 loses its minority action
    const PruneReport all = prune(ds, labels.data(), labels.size(), o);
    EXPECT_TRUE(std::isnan(all.threshold));
    EXPECT_EQ(all.groups[0].decision, GroupDecision::thinned);
    EXPECT_EQ(all.groups[0].kept, 3);
}

TEST(ActionValue, DiscreteKeepsTheGroupsBestActionByMeanReturn) {
    // One episode of 4 steps, rewards 1, 0, 0, 8, gamma 0.5:
    // returns-to-go 1 + 0.5 * 2 = 2, 0 + 0.5 * 4 = 2, 0 + 0.5 * 8 = 4, 8.
    HandEpisode e{{0, 1, 1, 0}, {}, {1.0f, 0.0f, 0.0f, 8.0f}};
    const Dataset ds = hand_dataset(discrete(2), {e});
    const std::vector<int32_t> labels(4, 0);
    PruneOptions o = within(PruneMethod::action_value, 80.0);
    o.gamma = 0.5;
    // Mean Q: action 0 (2 + 8) / 2 = 5, action 1 (2 + 4) / 2 = 3.
    const PruneReport r = prune(ds, labels.data(), 4, o);
    EXPECT_EQ(r.keep, (std::vector<uint8_t>{1, 0, 0, 1}));
    EXPECT_DOUBLE_EQ(r.groups[0].cut, 5.0);
    EXPECT_EQ(r.groups[0].decision, GroupDecision::thinned);
}

TEST(ActionValue, DiscreteTiesKeepEveryBestAction) {
    // Every reward 1 and gamma 0: Q = 1 everywhere.
    const Dataset ds = hand_dataset(discrete(3), {HandEpisode{{0, 1, 2, 1}}});
    const std::vector<int32_t> labels(4, 0);
    PruneOptions o = within(PruneMethod::action_value, 80.0);
    o.gamma = 0.0;
    EXPECT_EQ(keep_of(ds, labels, o), (std::vector<uint8_t>{1, 1, 1, 1}));
}

TEST(ActionValue, ContinuousKeepsTheTopXPercentByQ) {
    // Rewards 1 every step, gamma 1: Q = 5, 4, 3, 2, 1 along the episode.
    HandEpisode e;
    e.continuous = {{0.0f}, {0.1f}, {0.2f}, {0.3f}, {0.4f}};
    const Dataset ds = hand_dataset(continuous(1), {e});
    const std::vector<int32_t> labels(5, 0);
    PruneOptions o = within(PruneMethod::action_value, 40.0);
    o.gamma = 1.0;
    // Top 40 %: Q >= 60th percentile of (1..5) = 3.4.
    const PruneReport r = prune(ds, labels.data(), 5, o);
    EXPECT_DOUBLE_EQ(r.groups[0].cut, 3.4);
    EXPECT_EQ(r.keep, (std::vector<uint8_t>{1, 1, 0, 0, 0}));
    o.keep_percent = 0.0;  // the best only
    EXPECT_EQ(keep_of(ds, labels, o), (std::vector<uint8_t>{1, 0, 0, 0, 0}));
    o.keep_percent = 100.0;
    EXPECT_EQ(keep_of(ds, labels, o), (std::vector<uint8_t>{1, 1, 1, 1, 1}));
}

// Random groups with a dominant action and noise, discrete and continuous.
Dataset noisy_dataset(ActionKind kind, uint64_t seed, std::vector<int32_t>& labels) {
    Rng rng(seed, 0);
    const int32_t groups = 40;
    HandEpisode e;
    for (int32_t i = 0; i < 2000; ++i) {
        const auto g = static_cast<int32_t>(rng.below(groups));
        labels.push_back(g);
        if (kind == ActionKind::discrete) {
            e.discrete.push_back(rng.uniform01() < 0.7 ? g % 4 : static_cast<int32_t>(rng.below(4)));
        } else {
            std::vector<float> a(3);
            for (float& v : a) v = static_cast<float>(g % 5) + static_cast<float>(rng.uniform01() * 3.0 - 1.5);
            e.continuous.push_back(a);
        }
    }
    return hand_dataset(kind == ActionKind::discrete ? discrete(4) : continuous(3), {e});
}

TEST(ActionFrequency, NeverRaisesAGroupsActionVariance) {
    for (const ActionKind kind : {ActionKind::discrete, ActionKind::continuous}) {
        for (const double x : {0.0, 30.0, 50.0, 80.0, 95.0, -1.0}) {
            std::vector<int32_t> labels;
            const Dataset ds = noisy_dataset(kind, 7, labels);
            PruneOptions o = within(PruneMethod::action_frequency, x);
            const PruneReport r = prune(ds, labels.data(), labels.size(), o);
            const GroupIndex index(labels.data(), labels.size(), "labels");
            for (int32_t g = 0; g < index.count(); ++g) {
                std::vector<int64_t> kept;
                for (int64_t i = 0; i < index.size(g); ++i) {
                    if (r.keep[static_cast<size_t>(index.members(g)[i])] != 0) kept.push_back(index.members(g)[i]);
                }
                const double before = action_dispersion(ds, index.members(g), index.size(g), Dispersion::variance);
                const double after =
                    action_dispersion(ds, kept.data(), static_cast<int64_t>(kept.size()), Dispersion::variance);
                EXPECT_LE(after, before + 1e-12) << "group " << g << ", X = " << x;
                EXPECT_GT(kept.size(), 0u);
            }
            EXPECT_LT(r.kept, static_cast<int64_t>(labels.size())) << "X = " << x << " removed nothing";
        }
    }
}

TEST(PruneDeterminism, SameReportWhateverTheThreadCount) {
    const PruneMethod methods[] = {PruneMethod::group_dispersion, PruneMethod::outcome_dispersion,
                                   PruneMethod::action_value, PruneMethod::action_frequency};
    for (const ActionKind kind : {ActionKind::discrete, ActionKind::continuous}) {
        std::vector<int32_t> labels;
        const Dataset ds = noisy_dataset(kind, 11, labels);
        for (const PruneMethod m : methods) {
            for (const Dispersion d : {Dispersion::variance, Dispersion::entropy}) {
                PruneOptions o = within(m, 70.0);
                o.measure = d;
                o.threads = 1;
                const PruneReport one = prune(ds, labels.data(), labels.size(), o);
                for (const int32_t threads : {2, 7}) {
                    o.threads = threads;
                    const PruneReport many = prune(ds, labels.data(), labels.size(), o);
                    EXPECT_EQ(one.keep, many.keep);
                    ASSERT_EQ(one.groups.size(), many.groups.size());
                    for (size_t g = 0; g < one.groups.size(); ++g) {
                        EXPECT_EQ(one.groups[g].score, many.groups[g].score);
                        EXPECT_EQ(one.groups[g].kept, many.groups[g].kept);
                    }
                }
            }
        }
    }
}

}  // namespace
}  // namespace pidail
