// pidail::Rng: pinned outputs (the stream of a seed is part of what makes
// results reproducible across versions and platforms), determinism per
// (seed, stream), independence of streams, and the ranges and uniformity of
// below() and uniform01().
#include "core/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

namespace pidail {
namespace {

std::vector<uint64_t> draws(uint64_t seed, uint64_t stream, int count) {
    Rng rng(seed, stream);
    std::vector<uint64_t> out;
    for (int i = 0; i < count; ++i) out.push_back(rng.next());
    return out;
}

// Pearson's statistic of `counts` against equal expected counts.
double chi_square(const std::vector<int64_t>& counts, int64_t draws_total) {
    const double expected = static_cast<double>(draws_total) / static_cast<double>(counts.size());
    double chi2 = 0.0;
    for (int64_t c : counts) {
        const double diff = static_cast<double>(c) - expected;
        chi2 += diff * diff / expected;
    }
    return chi2;
}

// Reference values from an independent implementation of the documented
// algorithm (splitmix64 seeding with the stream mixed in, then
// xoshiro256**); a change here changes every seeded result users have.
TEST(Rng, PinnedOutputs) {
    EXPECT_EQ(draws(0, 0, 4), (std::vector<uint64_t>{0xfb5405f7bd79c540ULL, 0x780c98e26cea5883ULL,
                                                     0x2a146e0980febc66ULL, 0x4851477db8791fcaULL}));
    EXPECT_EQ(draws(42, 7, 4), (std::vector<uint64_t>{0x288439a8e1597adeULL, 0x076f68cc322b2a29ULL,
                                                      0x23fbf922f231f4ccULL, 0x8841cc3abd0c844dULL}));
}

TEST(Rng, SameSeedAndStreamGiveTheSameSequence) {
    for (uint64_t seed : {uint64_t{0}, uint64_t{1}, uint64_t{12345}, ~uint64_t{0}}) {
        for (uint64_t stream : {uint64_t{0}, uint64_t{3}, ~uint64_t{0}}) {
            EXPECT_EQ(draws(seed, stream, 1000), draws(seed, stream, 1000)) << seed << "/" << stream;
        }
    }
    // The derived draws as well.
    Rng a(9, 2), b(9, 2);
    for (int i = 0; i < 1000; ++i) {
        ASSERT_EQ(a.below(1000003), b.below(1000003)) << i;
        ASSERT_EQ(a.uniform01(), b.uniform01()) << i;
    }
}

TEST(Rng, DifferentStreamsAndSeedsDiffer) {
    // Sixteen streams of one seed, sixteen seeds of one stream, and the
    // pairs (s, t + 1) / (s + 1, t) that a naive seed + stream would equate:
    // no two first-64-draw sequences share a single value.
    std::set<uint64_t> seen;
    size_t total = 0;
    auto add = [&](uint64_t seed, uint64_t stream) {
        for (uint64_t v : draws(seed, stream, 64)) {
            seen.insert(v);
            ++total;
        }
    };
    for (uint64_t stream = 0; stream < 16; ++stream) add(7, stream);
    for (uint64_t seed = 100; seed < 116; ++seed) add(seed, 0);
    add(1000, 1);
    add(1001, 0);
    EXPECT_EQ(seen.size(), total);
    EXPECT_NE(draws(5, 0, 8), draws(5, 1, 8));
    EXPECT_NE(draws(5, 1, 8), draws(6, 0, 8));
}

TEST(Rng, BelowStaysInRange) {
    Rng rng(3, 0);
    for (uint64_t bound : {uint64_t{1}, uint64_t{2}, uint64_t{3}, uint64_t{7}, uint64_t{10}, uint64_t{1000},
                           (uint64_t{1} << 32) + 1, (uint64_t{1} << 63) + 1, ~uint64_t{0}}) {
        uint64_t largest = 0;
        for (int i = 0; i < 2000; ++i) {
            const uint64_t v = rng.below(bound);
            ASSERT_LT(v, bound) << "bound " << bound;
            largest = std::max(largest, v);
        }
        // Small bounds are covered up to their last value (0 for bound 1).
        if (bound <= 10) {
            EXPECT_EQ(largest, bound - 1) << "bound " << bound;
        }
    }
}

TEST(Rng, BelowIsRoughlyUniform) {
    Rng rng(11, 4);
    for (uint64_t bound : {uint64_t{2}, uint64_t{10}, uint64_t{97}}) {
        std::vector<int64_t> counts(bound, 0);
        const int64_t n = 200 * static_cast<int64_t>(bound) + 20000;
        for (int64_t i = 0; i < n; ++i) ++counts[rng.below(bound)];
        // bound - 1 degrees of freedom; these limits are far out in the tail
        // (p < 1e-6), so only a real bias fails them.
        const double limit = 3.0 * static_cast<double>(bound) + 30.0;
        EXPECT_LT(chi_square(counts, n), limit) << "bound " << bound;
    }
}

TEST(Rng, BelowHasNoModuloBiasForHugeBounds) {
    // bound = 3 * 2^62: next() % bound would land in the lowest third twice
    // as often as in either other third (1/2 against 1/4 each).
    const uint64_t third = uint64_t{1} << 62;
    const uint64_t bound = 3 * third;
    Rng rng(21, 0);
    std::vector<int64_t> counts(3, 0);
    const int64_t n = 30000;
    for (int64_t i = 0; i < n; ++i) ++counts[rng.below(bound) / third];
    EXPECT_LT(chi_square(counts, n), 25.0) << counts[0] << " " << counts[1] << " " << counts[2];
}

TEST(Rng, Uniform01IsInTheHalfOpenUnitInterval) {
    Rng rng(8, 1);
    const int n = 100000;
    double sum = 0.0;
    double lowest = 1.0, highest = 0.0;
    std::vector<int64_t> deciles(10, 0);
    for (int i = 0; i < n; ++i) {
        const double u = rng.uniform01();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        sum += u;
        lowest = std::min(lowest, u);
        highest = std::max(highest, u);
        ++deciles[static_cast<size_t>(u * 10.0)];
    }
    EXPECT_NEAR(sum / n, 0.5, 0.005);
    EXPECT_LT(lowest, 1e-3);
    EXPECT_GT(highest, 1.0 - 1e-3);
    EXPECT_LT(chi_square(deciles, n), 40.0);
}

TEST(Rng, Uniform01UsesFiftyThreeBits) {
    // Multiples of 2^-53: the value times 2^53 is an integer below 2^53.
    Rng rng(2, 2);
    bool low_bits_seen = false;
    for (int i = 0; i < 1000; ++i) {
        const double scaled = rng.uniform01() * 0x1.0p53;
        const auto as_int = static_cast<uint64_t>(scaled);
        ASSERT_EQ(static_cast<double>(as_int), scaled);
        ASSERT_LT(as_int, uint64_t{1} << 53);
        low_bits_seen = low_bits_seen || (as_int & 0xff) != 0;
    }
    EXPECT_TRUE(low_bits_seen);  // not 32 bits shifted up
}

// Both values of every Box-Muller pair: mean 0, variance 1, tails of a
// normal, an odd count filled, the same seed the same draws in float and
// double.
TEST(Rng, StandardNormalsAreNormal) {
    Rng rng(6, 1);
    const int64_t n = 200001;
    std::vector<double> v(static_cast<size_t>(n));
    standard_normals(rng, v.data(), n);
    double sum = 0.0;
    double squares = 0.0;
    int64_t beyond_two = 0;
    for (const double x : v) {
        sum += x;
        squares += x * x;
        beyond_two += std::fabs(x) > 2.0 ? 1 : 0;
    }
    EXPECT_NEAR(sum / n, 0.0, 0.01);
    EXPECT_NEAR(squares / n, 1.0, 0.01);
    EXPECT_NEAR(static_cast<double>(beyond_two) / n, 0.0455, 0.003);
    EXPECT_NE(v.back(), 0.0);
    Rng a(8, 0);
    Rng b(8, 0);
    std::vector<float> f(7);
    std::vector<double> d(7);
    standard_normals(a, f.data(), 7);
    standard_normals(b, d.data(), 7);
    for (size_t i = 0; i < 7; ++i) EXPECT_EQ(f[i], static_cast<float>(d[i]));
}

}  // namespace
}  // namespace pidail
