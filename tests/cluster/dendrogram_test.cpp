// make_dendrogram, cut_dendrogram and clusters_at_threshold on hand-built
// merge lists: scipy's renaming (points 0 .. n-1, merge i creates n + i,
// a < b), sizes, the stable sort by distance, labels numbered by first
// appearance, and scikit-learn's meaning of a distance threshold (merges at
// or above it are undone).
#include "cluster/dendrogram.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <ostream>
#include <vector>

namespace pidail {

// Printing and comparing merges, for readable failures.
inline bool operator==(const Merge& l, const Merge& r) {
    return l.a == r.a && l.b == r.b && l.distance == r.distance && l.size == r.size;
}
inline std::ostream& operator<<(std::ostream& out, const Merge& m) {
    return out << "(" << m.a << ", " << m.b << ", " << m.distance << ", " << m.size << ")";
}

namespace {

using Labels = std::vector<int32_t>;

TEST(MakeDendrogram, RenamesSlotsToScipyIds) {
    // Points 0..3: {0,1} at 1, {2,3} at 2, then the two pairs, named by
    // any of their points (1 and 3).
    const std::vector<Merge> z = make_dendrogram({{0, 1, 1.0}, {2, 3, 2.0}, {1, 3, 3.0}}, 4);
    EXPECT_EQ(z, (std::vector<Merge>{{0, 1, 1.0, 2}, {2, 3, 2.0, 2}, {4, 5, 3.0, 4}}));
}

TEST(MakeDendrogram, PutsTheSmallerIdFirst) {
    const std::vector<Merge> z = make_dendrogram({{3, 1, 0.5}, {2, 0, 0.7}, {0, 3, 0.9}}, 4);
    EXPECT_EQ(z, (std::vector<Merge>{{1, 3, 0.5, 2}, {0, 2, 0.7, 2}, {4, 5, 0.9, 4}}));
    // A point joining a cluster: the point's id is the smaller.
    const std::vector<Merge> chain = make_dendrogram({{0, 1, 1.0}, {1, 2, 2.0}, {3, 0, 4.0}}, 4);
    EXPECT_EQ(chain, (std::vector<Merge>{{0, 1, 1.0, 2}, {2, 4, 2.0, 3}, {3, 5, 4.0, 4}}));
}

TEST(MakeDendrogram, SortsByDistanceAndRenamesInSortedOrder) {
    // Found out of order: the ids follow the sorted order, not the found one.
    const std::vector<Merge> z = make_dendrogram({{1, 2, 0.7}, {0, 1, 0.5}, {4, 0, 1.0}, {3, 4, 0.6}}, 5);
    EXPECT_EQ(z, (std::vector<Merge>{{0, 1, 0.5, 2}, {3, 4, 0.6, 2}, {2, 5, 0.7, 3}, {6, 7, 1.0, 5}}));
}

TEST(MakeDendrogram, TiesKeepTheOrderFound) {
    // Equal distances: {2,3} was found first, so it is row 0 (id 5) and
    // {0,1} row 1 (id 6), whatever their point numbers.
    const std::vector<Merge> z = make_dendrogram({{2, 3, 1.0}, {0, 1, 1.0}, {4, 2, 1.0}, {0, 2, 1.0}}, 5);
    EXPECT_EQ(z, (std::vector<Merge>{{2, 3, 1.0, 2}, {0, 1, 1.0, 2}, {4, 5, 1.0, 3}, {6, 7, 1.0, 5}}));
    const std::vector<Merge> swapped = make_dendrogram({{0, 1, 1.0}, {2, 3, 1.0}, {4, 2, 1.0}, {0, 2, 1.0}}, 5);
    EXPECT_EQ(swapped, (std::vector<Merge>{{0, 1, 1.0, 2}, {2, 3, 1.0, 2}, {4, 6, 1.0, 3}, {5, 7, 1.0, 5}}));
}

TEST(MakeDendrogram, ZeroDistancesAndFewPoints) {
    EXPECT_TRUE(make_dendrogram({}, 1).empty());
    EXPECT_EQ(make_dendrogram({{1, 0, 0.0}}, 2), (std::vector<Merge>{{0, 1, 0.0, 2}}));
    EXPECT_EQ(make_dendrogram({{0, 1, 0.0}, {2, 1, 0.0}}, 3), (std::vector<Merge>{{0, 1, 0.0, 2}, {2, 3, 0.0, 3}}));
}

TEST(MakeDendrogram, SizesOfALongChain) {
    // Point i + 1 joins the growing cluster at distance i: sizes 2, 3, ...,
    // each row joining a point to the previous row's cluster.
    const int64_t n = 50;
    std::vector<SlotMerge> merges;
    for (int64_t i = n - 2; i >= 0; --i) merges.push_back({i + 1, 0, static_cast<double>(i)});
    const std::vector<Merge> z = make_dendrogram(merges, n);
    ASSERT_EQ(z.size(), static_cast<size_t>(n - 1));
    EXPECT_EQ(z[0], (Merge{0, 1, 0.0, 2}));
    for (int64_t i = 1; i < n - 1; ++i) {
        EXPECT_EQ(z[static_cast<size_t>(i)], (Merge{i + 1, n + i - 1, static_cast<double>(i), i + 2})) << i;
    }
}

// The five-point dendrogram of SortsByDistanceAndRenamesInSortedOrder:
// {0,1} at 0.5, {3,4} at 0.6, {0,1,2} at 0.7, everything at 1.0.
std::vector<Merge> five_points() {
    return make_dendrogram({{1, 2, 0.7}, {0, 1, 0.5}, {4, 0, 1.0}, {3, 4, 0.6}}, 5);
}

TEST(CutDendrogram, EveryClusterCount) {
    const std::vector<Merge> z = five_points();
    EXPECT_EQ(cut_dendrogram(z, 5, 5), (Labels{0, 1, 2, 3, 4}));
    EXPECT_EQ(cut_dendrogram(z, 5, 4), (Labels{0, 0, 1, 2, 3}));
    EXPECT_EQ(cut_dendrogram(z, 5, 3), (Labels{0, 0, 1, 2, 2}));
    EXPECT_EQ(cut_dendrogram(z, 5, 2), (Labels{0, 0, 0, 1, 1}));
    EXPECT_EQ(cut_dendrogram(z, 5, 1), (Labels{0, 0, 0, 0, 0}));
}

TEST(CutDendrogram, LabelsAreNumberedByFirstAppearance) {
    // {1,3} and {0,4}: point 0's cluster is 0, point 1's is 1, point 2 is 2.
    const std::vector<Merge> z = make_dendrogram({{1, 3, 0.1}, {4, 0, 0.2}, {2, 3, 0.3}, {0, 1, 0.4}}, 5);
    EXPECT_EQ(cut_dendrogram(z, 5, 4), (Labels{0, 1, 2, 1, 3}));
    EXPECT_EQ(cut_dendrogram(z, 5, 3), (Labels{0, 1, 2, 1, 0}));
    EXPECT_EQ(cut_dendrogram(z, 5, 2), (Labels{0, 1, 1, 1, 0}));
    // A late point merged first still takes its number from the earliest
    // point of its cluster.
    const std::vector<Merge> late = make_dendrogram({{3, 4, 0.1}, {0, 1, 0.2}, {0, 2, 0.3}, {0, 3, 0.4}}, 5);
    EXPECT_EQ(cut_dendrogram(late, 5, 4), (Labels{0, 1, 2, 3, 3}));
    EXPECT_EQ(cut_dendrogram(late, 5, 2), (Labels{0, 0, 0, 1, 1}));
}

TEST(CutDendrogram, OnePointAndTwoPoints) {
    EXPECT_EQ(cut_dendrogram({}, 1, 1), (Labels{0}));
    const std::vector<Merge> z = make_dendrogram({{1, 0, 3.0}}, 2);
    EXPECT_EQ(cut_dendrogram(z, 2, 2), (Labels{0, 1}));
    EXPECT_EQ(cut_dendrogram(z, 2, 1), (Labels{0, 0}));
}

TEST(ClustersAtThreshold, AtBelowAndAboveEachMergeDistance) {
    const std::vector<Merge> z = five_points();  // distances 0.5, 0.6, 0.7, 1.0
    EXPECT_EQ(clusters_at_threshold(z, 5, 0.1), 5);
    EXPECT_EQ(clusters_at_threshold(z, 5, 0.5), 5);  // the merge at 0.5 is undone
    EXPECT_EQ(clusters_at_threshold(z, 5, 0.55), 4);
    EXPECT_EQ(clusters_at_threshold(z, 5, 0.6), 4);
    EXPECT_EQ(clusters_at_threshold(z, 5, 0.65), 3);
    EXPECT_EQ(clusters_at_threshold(z, 5, 0.7), 3);
    EXPECT_EQ(clusters_at_threshold(z, 5, 0.71), 2);
    EXPECT_EQ(clusters_at_threshold(z, 5, 1.0), 2);
    EXPECT_EQ(clusters_at_threshold(z, 5, 1.0000001), 1);
    EXPECT_EQ(clusters_at_threshold(z, 5, 1e300), 1);
    // The cut it implies undoes exactly the merges at or above the threshold.
    EXPECT_EQ(cut_dendrogram(z, 5, clusters_at_threshold(z, 5, 0.65)), (Labels{0, 0, 1, 2, 2}));
}

TEST(ClustersAtThreshold, EqualDistances) {
    // Three merges at 2.0: any threshold up to 2 undoes them all.
    const std::vector<Merge> z = make_dendrogram({{0, 1, 2.0}, {1, 2, 2.0}, {2, 3, 2.0}}, 4);
    EXPECT_EQ(clusters_at_threshold(z, 4, 2.0), 4);
    EXPECT_EQ(clusters_at_threshold(z, 4, 1.5), 4);
    EXPECT_EQ(clusters_at_threshold(z, 4, 2.5), 1);
    // Zero-distance merges (duplicated points) are kept by any threshold > 0.
    const std::vector<Merge> zero = make_dendrogram({{0, 1, 0.0}, {1, 2, 0.0}, {2, 3, 5.0}}, 4);
    EXPECT_EQ(clusters_at_threshold(zero, 4, 1e-12), 2);
    EXPECT_EQ(clusters_at_threshold(zero, 4, 5.0), 2);
    EXPECT_EQ(clusters_at_threshold(zero, 4, 5.5), 1);
    EXPECT_EQ(clusters_at_threshold({}, 1, 1.0), 1);
}

}  // namespace
}  // namespace pidail
