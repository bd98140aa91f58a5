// Reading the scikit-learn fixtures (tests/fixtures/cluster/*.json) and
// comparing partitions, for the cluster tests.
#pragma once

#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "cluster/points.hpp"

namespace pidail::test {

inline nlohmann::json read_cluster_fixture(const std::string& file) {
    std::ifstream in(std::string(PIDAIL_FIXTURES_DIR) + "/cluster/" + file);
    return nlohmann::json::parse(in);
}

// A JSON array of rows as float32 points (the fixtures hold exact float32
// values, so the cast is exact).
inline std::vector<float> json_rows(const nlohmann::json& rows, int64_t& n, int64_t& d) {
    n = static_cast<int64_t>(rows.size());
    d = static_cast<int64_t>(rows.at(0).size());
    std::vector<float> values;
    for (const auto& row : rows) {
        for (const auto& v : row) values.push_back(static_cast<float>(v.get<double>()));
    }
    return values;
}

inline StridedPoints row_major(const std::vector<float>& values, int64_t n, int64_t d) {
    return StridedPoints{values.data(), n, d, d, 1};
}

// Whether two labelings describe the same partition (adjusted Rand index 1):
// a one-to-one correspondence between their labels.
inline bool same_partition(const std::vector<int32_t>& a, const std::vector<int32_t>& b) {
    if (a.size() != b.size()) return false;
    std::map<int32_t, int32_t> forward, backward;
    for (size_t i = 0; i < a.size(); ++i) {
        auto [f, fnew] = forward.emplace(a[i], b[i]);
        auto [g, gnew] = backward.emplace(b[i], a[i]);
        if (f->second != b[i] || g->second != a[i]) return false;
    }
    return true;
}

}  // namespace pidail::test
