// numpy's SeedSequence + PCG64 + Generator, bit for bit against values numpy
// 1.24 produced (tests/fixtures/make_env_fixtures.py).
#include "env/numpy_random.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

namespace pidail {
namespace {

nlohmann::json reference() {
    std::ifstream in(std::string(PIDAIL_FIXTURES_DIR) + "/env/numpy_random.json");
    EXPECT_TRUE(in.good()) << "fixture missing";
    return nlohmann::json::parse(in);
}

uint64_t u64(const nlohmann::json& v) {
    return std::stoull(v.get<std::string>());
}

TEST(NumpyRandom, SeedSequenceStateMatchesNumpy) {
    const nlohmann::json ref = reference();  // the loop must not outlive it
    for (const auto& c : ref["cases"]) {
        const auto seed = c["seed"].get<uint64_t>();
        const std::vector<uint64_t> state = seed_sequence_state(seed, 4);
        ASSERT_EQ(state.size(), 4u);
        for (size_t i = 0; i < 4; ++i) EXPECT_EQ(state[i], u64(c["state"][i])) << "seed " << seed << " word " << i;
    }
}

TEST(NumpyRandom, Pcg64RawOutputsMatchNumpy) {
    const nlohmann::json ref = reference();  // the loop must not outlive it
    for (const auto& c : ref["cases"]) {
        NumpyPcg64 rng(c["seed"].get<uint64_t>());
        for (const auto& v : c["raw"]) EXPECT_EQ(rng.next_u64(), u64(v)) << "seed " << c["seed"];
    }
}

TEST(NumpyRandom, RandomAndUniformMatchNumpyBitForBit) {
    const nlohmann::json ref = reference();  // the loop must not outlive it
    for (const auto& c : ref["cases"]) {
        NumpyPcg64 a(c["seed"].get<uint64_t>());
        for (const auto& v : c["random"]) EXPECT_EQ(a.next_double(), v.get<double>());
        NumpyPcg64 b(c["seed"].get<uint64_t>());
        for (const auto& v : c["uniform"]) EXPECT_EQ(b.uniform(-0.05, 0.05), v.get<double>());
    }
}

TEST(NumpyRandom, IntegersShareBufferedHalfWordsLikeNumpy) {
    const nlohmann::json ref = reference();  // the loop must not outlive it
    for (const auto& c : ref["cases"]) {
        NumpyPcg64 rng(c["seed"].get<uint64_t>());
        for (const auto& step : c["mixed"]) {
            if (step["op"] == "random") {
                EXPECT_EQ(rng.next_double(), step["value"].get<double>());
            } else {
                EXPECT_EQ(rng.integers(step["low"].get<int64_t>(), step["high"].get<int64_t>()),
                          step["value"].get<int64_t>())
                    << "seed " << c["seed"] << " range [" << step["low"] << ", " << step["high"] << ")";
            }
        }
    }
}

TEST(NumpyRandom, StateRoundTripsMidStream) {
    NumpyPcg64 a(77);
    (void)a.integers(0, 10);  // leaves a buffered half-word
    const NumpyPcg64::State s = a.state();
    NumpyPcg64 b(1);
    b.set_state(s);
    for (int i = 0; i < 5; ++i) {
        EXPECT_EQ(a.integers(0, 1000), b.integers(0, 1000));
        EXPECT_EQ(a.next_double(), b.next_double());
    }
}

}  // namespace
}  // namespace pidail
