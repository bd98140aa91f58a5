// Gymnasium's check_env, for every built-in environment: the same seed gives
// the same trajectory, reset(kSeedNone) continues the stream instead of
// repeating it, observations are finite and inside the observation space,
// spaces are well formed, and the state round-trips.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "core/random.hpp"
#include "env/registry.hpp"

namespace pidail {
namespace {

// Every built-in id with its defaults, plus the option sets that change
// the dynamics.
struct Variant {
    std::string id;
    std::string options;
};

// How gtest names a variant in its output (and ctest's test list).
void PrintTo(const Variant& v, std::ostream* os) {
    *os << v.id << (v.options.empty() ? "" : " ") << v.options;
}

std::vector<Variant> variants() {
    std::vector<Variant> out;
    for (const std::string& id : env_ids()) out.push_back({id, ""});
    out.push_back({"LunarLander-v3", "continuous=1"});
    out.push_back({"LunarLander-v3", "enable_wind=1 wind_power=20 turbulence_power=2 gravity=-11"});
    out.push_back({"AntODE-v0", "include_cfrc_ext_in_observation=1"});
    out.push_back({"HopperODE-v0", "exclude_current_positions_from_observation=0 terminate_when_unhealthy=0"});
    return out;
}

class EnvChecker : public ::testing::TestWithParam<Variant> {
protected:
    std::unique_ptr<Env> make() const { return make_env(GetParam().id, GetParam().options.c_str()); }
};

// A seeded random policy's actions, valid for the space.
std::vector<float> random_action(const Space& s, Rng& rng) {
    if (s.kind == SpaceKind::discrete) return {static_cast<float>(rng.below(static_cast<uint64_t>(s.n)))};
    std::vector<float> a(static_cast<size_t>(s.dim));
    for (int32_t j = 0; j < s.dim; ++j) {
        const auto low = static_cast<double>(s.low[static_cast<size_t>(j)]);
        const auto high = static_cast<double>(s.high[static_cast<size_t>(j)]);
        const double lo = std::isfinite(low) ? low : -1.0;
        const double hi = std::isfinite(high) ? high : 1.0;
        a[static_cast<size_t>(j)] = static_cast<float>(lo + (hi - lo) * rng.uniform01());
    }
    return a;
}

struct Trace {
    std::vector<float> obs;
    std::vector<double> rewards;
    std::vector<int> flags;
};

Trace roll(Env& env, uint64_t seed, uint64_t policy_seed, int steps) {
    Trace t;
    Rng rng(policy_seed, 0);
    std::vector<float> obs(static_cast<size_t>(env.obs_dim()));
    env.reset(seed, obs.data());
    t.obs.insert(t.obs.end(), obs.begin(), obs.end());
    for (int i = 0; i < steps; ++i) {
        if (env.episode_over()) env.reset(kSeedNone, obs.data());
        const std::vector<float> a = random_action(env.action_space(), rng);
        const StepResult r = env.step(a.data(), a.size(), obs.data());
        t.obs.insert(t.obs.end(), obs.begin(), obs.end());
        t.rewards.push_back(r.reward);
        t.flags.push_back((r.terminated ? 1 : 0) + (r.truncated ? 2 : 0));
    }
    return t;
}

TEST_P(EnvChecker, SpacesAreWellFormed) {
    const std::unique_ptr<Env> env = make();
    check_space(env->observation_space(), "observation_space");
    check_space(env->action_space(), "action_space");
    EXPECT_EQ(env->observation_space().kind, SpaceKind::box);
    EXPECT_GE(env->max_episode_steps(), 0);
}

TEST_P(EnvChecker, SameSeedSameTrajectoryAndObservationsInsideTheSpace) {
    const std::unique_ptr<Env> a = make();
    const std::unique_ptr<Env> b = make();
    const Trace ta = roll(*a, 42, 7, 600);
    const Trace tb = roll(*b, 42, 7, 600);
    EXPECT_EQ(ta.obs, tb.obs);
    EXPECT_EQ(ta.rewards, tb.rewards);
    EXPECT_EQ(ta.flags, tb.flags);
    const Space& s = a->observation_space();
    for (size_t i = 0; i < ta.obs.size(); i += static_cast<size_t>(s.dim)) {
        for (int32_t j = 0; j < s.dim; ++j) ASSERT_TRUE(std::isfinite(ta.obs[i + static_cast<size_t>(j)]));
        // Gymnasium's check_env samples observations against the space; a
        // terminating step may leave the space (CartPole's x past 4.8 cannot
        // happen before termination at 2.4), so every one must be inside.
        ASSERT_TRUE(s.contains(&ta.obs[i])) << "observation " << i / static_cast<size_t>(s.dim);
    }
    for (const double r : ta.rewards) ASSERT_TRUE(std::isfinite(r));
    const Trace other = roll(*a, 43, 7, 600);
    EXPECT_NE(other.obs, ta.obs);
}

TEST_P(EnvChecker, ResetWithoutSeedContinuesTheStream) {
    const std::unique_ptr<Env> env = make();
    std::vector<float> first(static_cast<size_t>(env->obs_dim()));
    std::vector<float> second(first.size());
    std::vector<float> again(first.size());
    env->reset(5, first.data());
    env->reset(kSeedNone, second.data());
    EXPECT_NE(first, second);
    env->reset(5, again.data());
    EXPECT_EQ(first, again);
}

TEST_P(EnvChecker, StateRoundTripsMidEpisode) {
    const std::unique_ptr<Env> env = make();
    if (!env->has_state()) GTEST_SKIP() << GetParam().id << " cannot restore its state (see its header)";
    Rng rng(3, 0);
    std::vector<float> obs(static_cast<size_t>(env->obs_dim()));
    env->reset(11, obs.data());
    for (int i = 0; i < 5 && !env->episode_over(); ++i) {
        const std::vector<float> a = random_action(env->action_space(), rng);
        env->step(a.data(), a.size(), obs.data());
    }
    const std::vector<double> saved = env->state();
    const std::vector<float> a = random_action(env->action_space(), rng);
    std::vector<float> next(obs.size());
    std::vector<float> replay(obs.size());
    if (env->episode_over()) GTEST_SKIP() << "episode ended early";
    const StepResult r1 = env->step(a.data(), a.size(), next.data());
    env->set_state(saved.data(), saved.size());
    const StepResult r2 = env->step(a.data(), a.size(), replay.data());
    EXPECT_EQ(next, replay);
    EXPECT_EQ(r1.reward, r2.reward);
}

// Test names may not contain '-'.
std::string env_test_name(const ::testing::TestParamInfo<Variant>& param) {
    std::string name = param.param.id + "_" + param.param.options;
    for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    return name;
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, EnvChecker, ::testing::ValuesIn(variants()), env_test_name);

}  // namespace
}  // namespace pidail
