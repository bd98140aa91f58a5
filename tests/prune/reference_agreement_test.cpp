// The pruners' building blocks against numpy: percentiles, per-dimension
// variance, the ridged Gaussian entropy, categorical dispersion and Otsu's
// split (tests/fixtures/make_prune_fixtures.py made the values).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "prune/dispersion.hpp"
#include "prune/thresholds.hpp"

namespace pidail {
namespace {

nlohmann::json reference() {
    std::ifstream in(std::string(PIDAIL_FIXTURES_DIR) + "/prune/numpy_reference.json");
    EXPECT_TRUE(in.good()) << "fixture missing";
    return nlohmann::json::parse(in);
}

TEST(ReferenceAgreement, PercentileMatchesNumpyBitForBit) {
    const nlohmann::json ref = reference();
    ASSERT_GE(ref["percentiles"].size(), 40u);
    for (const auto& c : ref["percentiles"]) {
        const std::vector<double> values = c["values"].get<std::vector<double>>();
        const double p = c["p"].get<double>();
        EXPECT_EQ(percentile(values, p), c["expected"].get<double>()) << "p = " << p << ", n = " << values.size();
    }
}

TEST(ReferenceAgreement, VectorDispersionMatchesNumpy) {
    const nlohmann::json ref = reference();
    for (const auto& g : ref["groups"]) {
        std::vector<std::vector<float>> rows;
        for (const auto& r : g["rows"]) {
            std::vector<float> row;
            for (const auto& v : r) row.push_back(static_cast<float>(v.get<double>()));
            rows.push_back(row);
        }
        std::vector<const float*> pointers;
        for (const auto& r : rows) pointers.push_back(r.data());
        const VectorGroup group{pointers.data(), static_cast<int64_t>(rows.size()),
                                static_cast<int32_t>(rows[0].size())};
        const double variance = g["variance"].get<double>();
        const double entropy = g["entropy"].get<double>();
        EXPECT_NEAR(vector_dispersion(group, Dispersion::variance), variance, 1e-12 * std::fabs(variance));
        // Rank-deficient groups (rank 1 and 2 of dimension 2 and 6) depend on
        // the ridge; full-rank ones hardly at all. Both must agree.
        EXPECT_NEAR(vector_dispersion(group, Dispersion::entropy), entropy, 1e-9 * std::fabs(entropy) + 1e-9)
            << rows.size() << " x " << rows[0].size();
    }
}

TEST(ReferenceAgreement, CategoricalDispersionMatchesNumpy) {
    const nlohmann::json ref = reference();
    for (const auto& c : ref["categorical"]) {
        const std::vector<int64_t> counts = c["counts"].get<std::vector<int64_t>>();
        EXPECT_NEAR(categorical_dispersion(counts, Dispersion::variance), c["gini"].get<double>(), 1e-15);
        EXPECT_NEAR(categorical_dispersion(counts, Dispersion::entropy), c["entropy"].get<double>(), 1e-15);
    }
}

TEST(ReferenceAgreement, OtsuMatchesBruteForce) {
    const nlohmann::json ref = reference();
    for (const auto& c : ref["otsu"]) {
        const std::optional<double> split = otsu_threshold(c["values"].get<std::vector<double>>());
        ASSERT_TRUE(split.has_value());
        EXPECT_EQ(*split, c["split"].get<double>());
    }
}

}  // namespace
}  // namespace pidail
