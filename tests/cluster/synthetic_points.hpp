// Deterministic synthetic point sets for the cluster unit tests: blobs
// around given centres, with their true labels.
#pragma once

#include <cstdint>
#include <vector>

#include "core/random.hpp"

namespace pidail::test {

struct Blobs {
    int64_t n = 0;
    int64_t d = 0;
    std::vector<float> values;   // n x d, row-major
    std::vector<int32_t> truth;  // the blob of each point
};

// `per_blob` points around each centre (all of one dimension), point i of
// the whole set in blob i % centres.size(), offset from its centre by a sum
// of two uniforms in [-spread, spread] per feature (triangular noise).
inline Blobs make_blobs(const std::vector<std::vector<float>>& centres, int64_t per_blob, float spread, uint64_t seed) {
    Blobs b;
    const auto k = static_cast<int64_t>(centres.size());
    b.n = per_blob * k;
    b.d = static_cast<int64_t>(centres.at(0).size());
    Rng rng(seed, 99);
    for (int64_t i = 0; i < b.n; ++i) {
        const auto c = static_cast<int32_t>(i % k);
        b.truth.push_back(c);
        for (int64_t j = 0; j < b.d; ++j) {
            const double noise = (rng.uniform01() + rng.uniform01() - 1.0) * static_cast<double>(spread);
            const double centre = centres[static_cast<size_t>(c)][static_cast<size_t>(j)];
            b.values.push_back(static_cast<float>(centre + noise));
        }
    }
    return b;
}

}  // namespace pidail::test
