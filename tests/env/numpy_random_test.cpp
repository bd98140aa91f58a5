// numpy's SeedSequence + PCG64 + Generator (standard_normal's ziggurat
// included), bit for bit against values numpy 1.24 produced
// (tests/fixtures/make_env_fixtures.py).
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

TEST(NumpyRandom, StandardNormalMatchesNumpyBitForBit) {
    // 2000 ziggurat draws a seed, with uniform() and integers() among them
    // (the latter leaves a buffered half-word that standard_normal must not
    // consume); the fixture's script checks that they take the tail and
    // wedge branches, not only the rectangles.
    const nlohmann::json ref = reference();  // the loop must not outlive it
    const auto ops = ref["normal_stream_ops"].get<std::string>();
    for (const auto& c : ref["cases"]) {
        const auto& values = c["normal_stream"];
        ASSERT_EQ(values.size(), ops.size());
        NumpyPcg64 rng(c["seed"].get<uint64_t>());
        for (size_t k = 0; k < ops.size(); ++k) {
            if (ops[k] == 'n') {
                EXPECT_EQ(rng.standard_normal(), values[k].get<double>()) << "seed " << c["seed"] << " draw " << k;
            } else if (ops[k] == 'u') {
                EXPECT_EQ(rng.uniform(-0.1, 0.1), values[k].get<double>()) << "seed " << c["seed"] << " draw " << k;
            } else {
                ASSERT_EQ(ops[k], 'i');
                EXPECT_EQ(rng.integers(-9999, 9999), values[k].get<int64_t>()) << "seed " << c["seed"] << " draw " << k;
            }
        }
    }
}

TEST(NumpyRandom, StandardNormalTailRetryMatchesNumpy) {
    // A seed whose draws refuse a first candidate in the tail beyond r.
    const nlohmann::json ref = reference();
    const nlohmann::json& t = ref["tail_retry"];
    NumpyPcg64 rng(t["seed"].get<uint64_t>());
    size_t k = 0;
    for (const auto& v : t["normal"]) EXPECT_EQ(rng.standard_normal(), v.get<double>()) << "draw " << k++;
}

TEST(NumpyRandom, MujocoAntResetNoiseMatchesGymnasium) {
    // MujocoEnv.reset_model for Ant: uniform qpos noise, then normal qvel
    // noise, from the one generator.
    const nlohmann::json ref = reference();  // the loop must not outlive it
    for (const auto& c : ref["cases"]) {
        NumpyPcg64 rng(c["seed"].get<uint64_t>());
        const auto& reset = c["mujoco_ant_reset"];
        ASSERT_EQ(reset["qpos_noise"].size(), 15u);
        ASSERT_EQ(reset["qvel_noise"].size(), 14u);
        for (const auto& v : reset["qpos_noise"]) EXPECT_EQ(rng.uniform(-0.1, 0.1), v.get<double>());
        for (const auto& v : reset["qvel_noise"]) EXPECT_EQ(0.1 * rng.standard_normal(), v.get<double>());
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
