// pidail's clusterers against scikit-learn 1.2 and scipy 1.10 on the same
// float32 data (fixtures from tests/fixtures/make_cluster_fixtures.py):
// agglomerative partitions identical for every metric x linkage and cut,
// dendrogram distances equal to scipy's linkage matrix, k-means from the
// same initial centres with the same labels, iterations and inertia.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cluster/clustering.hpp"
#include "cluster_fixtures.hpp"

namespace pidail {
namespace {

using test::json_rows;
using test::read_cluster_fixture;
using test::row_major;
using test::same_partition;

Metric metric_of(const std::string& s) {
    if (s == "l2") return Metric::l2;
    if (s == "l1") return Metric::l1;
    return Metric::cosine;
}

Linkage linkage_of(const std::string& s) {
    if (s == "single") return Linkage::single;
    if (s == "complete") return Linkage::complete;
    if (s == "average") return Linkage::average;
    return Linkage::ward;
}

std::vector<int32_t> json_labels(const nlohmann::json& j) {
    return j.get<std::vector<int32_t>>();
}

TEST(SklearnAgreement, AgglomerativeEveryMetricLinkageAndCut) {
    const nlohmann::json fixture = read_cluster_fixture("agglomerative.json");
    int cases = 0;
    for (const auto& data : fixture.at("datasets")) {
        int64_t n = 0, d = 0;
        const std::vector<float> x = json_rows(data.at("x"), n, d);
        const bool ties = data.at("has_ties").get<bool>();
        for (const auto& c : data.at("cases")) {
            const std::string what = data.at("name").get<std::string>() + " " + c.at("metric").get<std::string>() +
                                     " " + c.at("linkage").get<std::string>();
            AgglomerativeOptions o;
            o.metric = metric_of(c.at("metric"));
            o.linkage = linkage_of(c.at("linkage"));
            const Clustering fit = Clustering::fit_agglomerative(row_major(x, n, d), o, false, CutRequest{0.0, 2});
            const auto& z = fit.dendrogram();
            const auto& expected = c.at("linkage_matrix");
            ASSERT_EQ(z.size(), expected.size()) << what;
            // Distances: stored in float32 (complete, average) or computed in
            // double (single, Ward); scipy's are double.
            for (size_t i = 0; i < z.size(); ++i) {
                const double want = expected[i][2].get<double>();
                EXPECT_NEAR(z[i].distance, want, 2e-6 * std::max(1.0, std::fabs(want))) << what << " merge " << i;
                if (!ties) {
                    EXPECT_EQ(z[i].size, expected[i][3].get<int64_t>()) << what << " merge " << i;
                }
            }
            for (const auto& cut : c.at("cuts")) {
                CutRequest r;
                if (cut.at("n_clusters").is_null()) {
                    r.distance_threshold = cut.at("distance_threshold").get<double>();
                    r.n_clusters = 0;
                } else {
                    r.n_clusters = cut.at("n_clusters").get<int64_t>();
                }
                const Clustering cut_fit = fit.cut(r, "t", "k");
                EXPECT_TRUE(same_partition(cut_fit.labels(), json_labels(cut.at("labels"))))
                    << what << " cut " << cut.dump().substr(0, 80);
                // The same cut requested at fit time gives the same labels.
                const Clustering direct = Clustering::fit_agglomerative(row_major(x, n, d), o, false, r);
                EXPECT_EQ(direct.labels(), cut_fit.labels()) << what;
                ++cases;
            }
        }
    }
    EXPECT_GE(cases, 200);
}

TEST(SklearnAgreement, KMeansFromTheSameInitialCentres) {
    const nlohmann::json fixture = read_cluster_fixture("kmeans.json");
    for (const auto& data : fixture.at("datasets")) {
        const std::string name = data.at("name");
        int64_t n = 0, d = 0, k = 0, dk = 0;
        const std::vector<float> x = json_rows(data.at("x"), n, d);
        for (KMeansAlgorithm algorithm : {KMeansAlgorithm::lloyd, KMeansAlgorithm::hamerly}) {
            KMeansOptions o;
            o.k = data.at("k").get<int32_t>();
            o.init = json_rows(data.at("init"), k, dk);
            o.algorithm = algorithm;
            const Clustering fit = Clustering::fit_kmeans(row_major(x, n, d), o, false);
            const auto& want = data.at("from_init");
            EXPECT_EQ(fit.labels(), json_labels(want.at("labels"))) << name;
            EXPECT_EQ(fit.iterations(), want.at("n_iter").get<int32_t>()) << name;
            const double inertia = want.at("inertia_f64").get<double>();
            EXPECT_NEAR(fit.inertia(), inertia, 1e-6 * inertia) << name;
            const std::vector<float> centers = fit.centers();
            const auto& want_centers = want.at("centers");
            for (size_t i = 0; i < centers.size(); ++i) {
                const double c = want_centers[i / static_cast<size_t>(d)][i % static_cast<size_t>(d)].get<double>();
                EXPECT_NEAR(centers[i], c, 1e-4 * std::max(1.0, std::fabs(c))) << name << " centre value " << i;
            }
        }
    }
}

TEST(SklearnAgreement, StandardizedKMeansFromTheSameInitialCentres) {
    const nlohmann::json fixture = read_cluster_fixture("kmeans.json");
    for (const auto& data : fixture.at("datasets")) {
        const std::string name = data.at("name");
        int64_t n = 0, d = 0, k = 0, dk = 0;
        const std::vector<float> x = json_rows(data.at("x"), n, d);
        const auto& want = data.at("standardized");
        KMeansOptions o;
        o.k = data.at("k").get<int32_t>();
        o.init = json_rows(want.at("init_raw"), k, dk);
        const Clustering fit = Clustering::fit_kmeans(row_major(x, n, d), o, true);
        EXPECT_TRUE(same_partition(fit.labels(), json_labels(want.at("labels")))) << name;
        const double inertia = want.at("inertia").get<double>();
        EXPECT_NEAR(fit.inertia(), inertia, 1e-5 * inertia) << name;
    }
}

// Random choices differ from scikit-learn's, so single runs cannot be
// compared; the mean inertia over the same number of seeds can.
TEST(SklearnAgreement, KMeansPlusPlusTenRestartsIsNoWorseThanSklearn) {
    const nlohmann::json fixture = read_cluster_fixture("kmeans.json");
    for (const auto& data : fixture.at("datasets")) {
        const std::string name = data.at("name");
        int64_t n = 0, d = 0;
        const std::vector<float> x = json_rows(data.at("x"), n, d);
        const auto inertias = data.at("kmeanspp_n_init_10").at("inertias").get<std::vector<double>>();
        double sklearn_mean = 0.0;
        double ours_mean = 0.0;
        for (size_t seed = 0; seed < inertias.size(); ++seed) {
            KMeansOptions o;
            o.k = data.at("k").get<int32_t>();
            o.n_init = 10;
            o.seed = seed;
            ours_mean += Clustering::fit_kmeans(row_major(x, n, d), o, false).inertia();
            sklearn_mean += inertias[seed];
        }
        EXPECT_LE(ours_mean, sklearn_mean * 1.005)
            << name << ": pidail's mean inertia " << ours_mean / static_cast<double>(inertias.size())
            << ", scikit-learn's " << sklearn_mean / static_cast<double>(inertias.size());
    }
}

}  // namespace
}  // namespace pidail
