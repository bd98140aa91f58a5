// The one-point labelling rule (what tabular policies act by and store)
// against Clustering::predict: the same label for every point of a random
// cloud, for k-means with and without standardisation and agglomerative
// L1 and cosine clusterings; and its documented edge cases.
#include "cluster/nearest_centre.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "cluster/clustering.hpp"
#include "core/random.hpp"
#include "synthetic_points.hpp"

namespace pidail {
namespace {

StridedPoints rows_of(const std::vector<float>& v, int64_t n, int32_t d) {
    return StridedPoints{v.data(), n, d, d, 1};
}

void expect_agrees_with_predict(const Clustering& c, const std::string& what) {
    Rng rng(12, 0);
    const int32_t d = c.cols();
    std::vector<float> probes;
    for (int i = 0; i < 2000 * d; ++i) probes.push_back(static_cast<float>(12.0 * rng.uniform01() - 4.0));
    const std::vector<int32_t> want = c.predict(rows_of(probes, 2000, d), "probes");
    const NearestCentre model = c.nearest_centre();
    ASSERT_EQ(model.count(), c.count()) << what;
    for (int64_t i = 0; i < 2000; ++i) {
        ASSERT_EQ(model.label_of(&probes[static_cast<size_t>(i * d)]), want[static_cast<size_t>(i)])
            << what << ", probe " << i;
    }
}

TEST(NearestCentre, GivesPredictsLabelForEveryPoint) {
    const test::Blobs b = test::make_blobs({{0, 0, 0}, {5, 0, 1}, {0, 6, 2}, {4, 4, 8}}, 150, 2.0f, 3);
    const StridedPoints x = rows_of(b.values, b.n, static_cast<int32_t>(b.d));
    KMeansOptions km;
    km.k = 12;
    km.n_init = 1;
    km.seed = 5;
    for (const bool standardize : {false, true}) {
        expect_agrees_with_predict(Clustering::fit_kmeans(x, km, standardize),
                                   standardize ? "k-means, standardised" : "k-means");
    }
    for (const Metric metric : {Metric::l1, Metric::cosine, Metric::l2}) {
        AgglomerativeOptions ag;
        ag.metric = metric;
        ag.linkage = Linkage::average;
        CutRequest cut;
        cut.n_clusters = 9;
        expect_agrees_with_predict(Clustering::fit_agglomerative(x, ag, true, cut), metric_name(metric));
    }
}

TEST(NearestCentre, TiesGoLowAndZeroNormsUnderCosineAreDissimilar) {
    const NearestCentre l2(FeatureScaling{}, {1.0f, 0.0f, -1.0f, 0.0f}, 2, Metric::l2);
    const float origin[2] = {0.0f, 0.0f};
    EXPECT_EQ(l2.label_of(origin), 0);  // equidistant: the lower label
    const NearestCentre cosine(FeatureScaling{}, {0.0f, 0.0f, 0.0f, 1.0f}, 2, Metric::cosine);
    const float up[2] = {0.0f, 2.0f};
    EXPECT_EQ(cosine.label_of(up), 1);      // the zero centre is dissimilar to everything
    EXPECT_EQ(cosine.label_of(origin), 0);  // a zero point: every similarity -inf, label 0
    const float nan[2] = {std::numeric_limits<float>::quiet_NaN(), 0.0f};
    EXPECT_EQ(l2.label_of(nan), 0);
    // Wider than the stack buffer: the same rule through the thread's buffer.
    std::vector<float> wide_centres(2 * 300, 0.0f);
    for (int j = 0; j < 300; ++j) wide_centres[300 + j] = 1.0f;
    FeatureScaling shift;
    shift.offset.assign(300, 1.0);
    shift.scale.assign(300, 1.0);
    const NearestCentre wide(shift, wide_centres, 300, Metric::l2);
    const std::vector<float> two(300, 2.0f);  // scaled to all ones
    EXPECT_EQ(wide.label_of(two.data()), 1);
}

}  // namespace
}  // namespace pidail
