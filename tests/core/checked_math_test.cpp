// checked_mul / checked_add at the edges of uint64_t.
#include "core/checked_math.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

namespace pidail {
namespace {

constexpr uint64_t kMax = std::numeric_limits<uint64_t>::max();
constexpr uint64_t k2to32 = uint64_t{1} << 32;

TEST(CheckedMul, ZeroTimesAnythingIsZero) {
    uint64_t out = 123;
    ASSERT_TRUE(checked_mul(0, kMax, &out));
    EXPECT_EQ(out, 0u);
    out = 123;
    ASSERT_TRUE(checked_mul(kMax, 0, &out));
    EXPECT_EQ(out, 0u);
    out = 123;
    ASSERT_TRUE(checked_mul(0, 0, &out));
    EXPECT_EQ(out, 0u);
}

TEST(CheckedMul, OneTimesMaxIsMax) {
    uint64_t out = 0;
    ASSERT_TRUE(checked_mul(1, kMax, &out));
    EXPECT_EQ(out, kMax);
    out = 0;
    ASSERT_TRUE(checked_mul(kMax, 1, &out));
    EXPECT_EQ(out, kMax);
}

TEST(CheckedMul, LargestProductsThatFit) {
    uint64_t out = 0;
    // kMax = 3 * 5 * 17 * 257 * 641 * 65537 * 6700417, so this is exact.
    ASSERT_TRUE(checked_mul(3, kMax / 3, &out));
    EXPECT_EQ(out, kMax);
    ASSERT_TRUE(checked_mul(2, kMax / 2, &out));
    EXPECT_EQ(out, kMax - 1);
    ASSERT_TRUE(checked_mul(k2to32 - 1, k2to32 + 1, &out));
    EXPECT_EQ(out, kMax);
    ASSERT_TRUE(checked_mul(k2to32, k2to32 - 1, &out));
    EXPECT_EQ(out, kMax - (k2to32 - 1));
}

TEST(CheckedMul, SmallestProductsThatOverflow) {
    uint64_t out = 0;
    EXPECT_FALSE(checked_mul(2, kMax / 2 + 1, &out));
    EXPECT_FALSE(checked_mul(kMax / 2 + 1, 2, &out));
    EXPECT_FALSE(checked_mul(k2to32, k2to32, &out));
    EXPECT_FALSE(checked_mul(3, kMax / 3 + 1, &out));
    EXPECT_FALSE(checked_mul(kMax, kMax, &out));
    EXPECT_FALSE(checked_mul(kMax, 2, &out));
}

TEST(CheckedMul, OrdinaryProducts) {
    uint64_t out = 0;
    ASSERT_TRUE(checked_mul(6, 7, &out));
    EXPECT_EQ(out, 42u);
    ASSERT_TRUE(checked_mul(uint64_t{1} << 62, 2, &out));
    EXPECT_EQ(out, uint64_t{1} << 63);
    EXPECT_FALSE(checked_mul(uint64_t{1} << 62, 4, &out));
}

TEST(CheckedAdd, ZeroPlusMaxIsMax) {
    uint64_t out = 0;
    ASSERT_TRUE(checked_add(0, kMax, &out));
    EXPECT_EQ(out, kMax);
    out = 0;
    ASSERT_TRUE(checked_add(kMax, 0, &out));
    EXPECT_EQ(out, kMax);
    out = 1;
    ASSERT_TRUE(checked_add(0, 0, &out));
    EXPECT_EQ(out, 0u);
}

TEST(CheckedAdd, LargestSumsThatFit) {
    uint64_t out = 0;
    ASSERT_TRUE(checked_add(kMax / 2, kMax / 2 + 1, &out));
    EXPECT_EQ(out, kMax);
    ASSERT_TRUE(checked_add(kMax - 1, 1, &out));
    EXPECT_EQ(out, kMax);
    ASSERT_TRUE(checked_add(1, kMax - 1, &out));
    EXPECT_EQ(out, kMax);
}

TEST(CheckedAdd, SmallestSumsThatOverflow) {
    uint64_t out = 0;
    EXPECT_FALSE(checked_add(kMax, 1, &out));
    EXPECT_FALSE(checked_add(1, kMax, &out));
    EXPECT_FALSE(checked_add(kMax / 2 + 1, kMax / 2 + 1, &out));
    EXPECT_FALSE(checked_add(kMax, kMax, &out));
}

TEST(CheckedAdd, OrdinarySums) {
    uint64_t out = 0;
    ASSERT_TRUE(checked_add(40, 2, &out));
    EXPECT_EQ(out, 42u);
    ASSERT_TRUE(checked_add(uint64_t{1} << 63, (uint64_t{1} << 63) - 1, &out));
    EXPECT_EQ(out, kMax);
    EXPECT_FALSE(checked_add(uint64_t{1} << 63, uint64_t{1} << 63, &out));
}

}  // namespace
}  // namespace pidail
