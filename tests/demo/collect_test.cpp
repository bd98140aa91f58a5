// The CartPole expert and collect(): the expert balances from every seed;
// collected datasets hold what happened, step for step, with the deviated
// flags exactly where the noise changed the demonstrator's action.
#include "demo/collect.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "demo/cartpole_expert.hpp"
#include "demo/experts.hpp"
#include "env/cartpole.hpp"
#include "env/registry.hpp"

namespace pidail {
namespace {

TEST(CartPoleExpert, BalancesToTheLimitFromTenThousandSeeds) {
    const CartPoleExpert expert;
    CartPole env;
    float obs[4];
    int short_episodes = 0;
    for (uint64_t seed = 0; seed < 10000; ++seed) {
        env.reset(seed, obs);
        int steps = 0;
        StepResult r;
        while (!env.episode_over()) {
            r = env.step_discrete(expert.act_discrete(obs), obs);
            ++steps;
        }
        short_episodes += steps < 500 || r.terminated;
    }
    EXPECT_EQ(short_episodes, 0);
}

TEST(Collect, RecordsEpisodesAsTheyHappened) {
    const std::unique_ptr<Env> env = make_env("CartPole-v1", "max_episode_steps=50");
    const std::unique_ptr<Policy> expert = make_expert("CartPole-v1", nullptr);
    const Dataset ds = collect(*env, *expert, NoiseOptions{}, 3, 10, 4);
    ASSERT_EQ(ds.size(), 150);
    EXPECT_EQ(ds.episode_count(), 3);
    ASSERT_TRUE(ds.has_deviated());
    const DatasetColumns& c = ds.columns();
    for (int64_t i = 0; i < ds.size(); ++i) {
        EXPECT_EQ(c.deviated[static_cast<size_t>(i)], 0);
        EXPECT_EQ(c.demonstrator[static_cast<size_t>(i)], 4);
        EXPECT_EQ(c.rewards[static_cast<size_t>(i)], 1.0f);
    }
    EXPECT_EQ(c.truncated[49], 1);
    EXPECT_EQ(c.terminated[49], 0);
    // Replaying episode 1 (seed 11) by hand gives the same transitions.
    CartPoleOptions o;
    o.max_episode_steps = 50;
    CartPole replay(o);
    float obs[4];
    replay.reset(11, obs);
    for (int t = 0; t < 50; ++t) {
        const size_t i = 50 + static_cast<size_t>(t);
        for (int j = 0; j < 4; ++j) ASSERT_EQ(c.obs[i * 4 + static_cast<size_t>(j)], obs[j]);
        const int32_t a = expert->act_discrete(obs);
        EXPECT_EQ(c.discrete_actions[i], a);
        replay.step_discrete(a, obs);
        for (int j = 0; j < 4; ++j) ASSERT_EQ(c.next_obs[i * 4 + static_cast<size_t>(j)], obs[j]);
    }
}

TEST(Collect, EpsilonNoiseFlagsExactlyTheChangedActions) {
    const std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    const CartPoleExpert expert;
    NoiseOptions noise;
    noise.kind = NoiseKind::epsilon;
    noise.epsilon = 0.3;
    noise.seed = 5;
    const Dataset ds = collect(*env, expert, noise, 20, 0, 1);
    const DatasetColumns& c = ds.columns();
    int64_t deviated = 0;
    for (int64_t i = 0; i < ds.size(); ++i) {
        const size_t at = static_cast<size_t>(i);
        const bool differs = c.discrete_actions[at] != expert.act_discrete(&c.obs[at * 4]);
        EXPECT_EQ(c.deviated[at] != 0, differs) << "transition " << i;
        deviated += differs;
    }
    // A random action equals the expert's half the time: about 15 % deviate.
    const double share = static_cast<double>(deviated) / static_cast<double>(ds.size());
    EXPECT_GT(share, 0.10);
    EXPECT_LT(share, 0.20);
    // The same seeds give the same dataset; another noise seed another one.
    const std::unique_ptr<Env> env2 = make_env("CartPole-v1", nullptr);
    const Dataset again = collect(*env2, expert, noise, 20, 0, 1);
    EXPECT_EQ(again.columns().discrete_actions, c.discrete_actions);
    EXPECT_EQ(again.columns().obs, c.obs);
    noise.seed = 6;
    const Dataset other = collect(*env2, expert, noise, 20, 0, 1);
    EXPECT_NE(other.columns().discrete_actions, c.discrete_actions);
}

TEST(Collect, BadRequestsAreClearErrors) {
    const CartPoleExpert expert;
    const std::unique_ptr<Env> unlimited = make_env("CartPole-v1", "max_episode_steps=0");
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "no time limit", collect(*unlimited, expert, {}, 1, 0, 0));
    const std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    NoiseOptions noise;
    noise.kind = NoiseKind::epsilon;
    noise.epsilon = 1.5;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "noise.epsilon is 1.5", collect(*env, expert, noise, 1, 0, 0));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "episodes is -1", collect(*env, expert, {}, -1, 0, 0));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "demonstrator_id is -2", collect(*env, expert, {}, 1, 0, -2));
    EXPECT_PIDAIL_ERROR(ErrorKind::not_found, "built-in experts exist for CartPole-v1",
                        make_expert("LunarLander-v9", nullptr));
    EXPECT_EQ(collect(*env, expert, {}, 0, 0, 0).size(), 0);
}

// Gaussian noise on the continuous lander: every flag follows the stated
// rule, ||a - a*|| > sigma sqrt(2), with a* the expert's action recomputed
// from the recorded observation, and actions stay within bounds.
TEST(Collect, GaussianNoiseFlagsStepsFartherThanTheThreshold) {
    const std::unique_ptr<Env> env = make_env("LunarLander-v3", "continuous=1");
    const std::unique_ptr<Policy> expert = make_expert("LunarLander-v3", "continuous=1");
    NoiseOptions noise;
    noise.kind = NoiseKind::gaussian;
    noise.sigma = 0.3;
    noise.seed = 4;
    const Dataset ds = collect(*env, *expert, noise, 3, 0, 0);
    const DatasetColumns& c = ds.columns();
    int64_t flagged = 0;
    for (int64_t i = 0; i < ds.size(); ++i) {
        float clean[2];
        expert->act(&c.obs[static_cast<size_t>(i) * 8], clean);
        double norm2 = 0.0;
        for (int j = 0; j < 2; ++j) {
            const float a = c.continuous_actions[static_cast<size_t>(i) * 2 + static_cast<size_t>(j)];
            EXPECT_GE(a, -1.0f);
            EXPECT_LE(a, 1.0f);
            norm2 += (static_cast<double>(a) - static_cast<double>(clean[j])) *
                     (static_cast<double>(a) - static_cast<double>(clean[j]));
        }
        const bool off = std::sqrt(norm2) > 0.3 * std::sqrt(2.0);
        ASSERT_EQ(c.deviated[static_cast<size_t>(i)] != 0, off) << "step " << i;
        flagged += off ? 1 : 0;
    }
    // Unclipped, P(chi^2_2 > 2) = e^-1; clipping at the bounds the
    // heuristic often saturates makes it rarer.
    const double share = static_cast<double>(flagged) / static_cast<double>(ds.size());
    EXPECT_GT(share, 0.05);
    EXPECT_LT(share, 0.40);
    const std::unique_ptr<Env> discrete = make_env("CartPole-v1", nullptr);
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "noise.kind is Gaussian noise, which needs continuous actions",
                        collect(*discrete, *make_expert("CartPole-v1", nullptr), noise, 1, 0, 0));
    noise.sigma = 0.0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "noise.sigma is 0", collect(*env, *expert, noise, 1, 0, 0));
}

// The indecisive demonstrator: unsure nowhere, it is the expert; unsure
// everywhere, epsilon noise; in half its regions, in between. The same seed
// gives the same dataset.
TEST(Collect, IndecisiveRegionsDeviateOnlyWhereTheDemonstratorIsUnsure) {
    const std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    const CartPoleExpert expert;
    NoiseOptions noise;
    noise.kind = NoiseKind::indecisive;
    noise.epsilon = 0.6;
    noise.regions = 20;
    noise.seed = 3;
    auto deviated_share = [&](double fraction) {
        noise.region_fraction = fraction;
        const Dataset ds = collect(*env, expert, noise, 10, 0, 0);
        int64_t off = 0;
        for (const uint8_t d : ds.columns().deviated) off += d;
        return static_cast<double>(off) / static_cast<double>(ds.size());
    };
    const double none = deviated_share(0.0);
    const double all = deviated_share(1.0);
    const double half = deviated_share(0.5);
    std::printf("indecisive CartPole demonstrator, p = 0.6: deviated %.3f (f = 0), %.3f (f = 0.5), %.3f (f = 1)\n",
                none, half, all);
    EXPECT_EQ(none, 0.0);
    EXPECT_NEAR(all, 0.6 / 2.0, 0.05);  // a random CartPole action equals the expert's half the time
    EXPECT_GT(half, 0.02);
    EXPECT_LT(half, all);
    noise.region_fraction = 0.5;
    const Dataset a = collect(*env, expert, noise, 3, 0, 0);
    const Dataset b = collect(*env, expert, noise, 3, 0, 0);
    EXPECT_EQ(a.columns().discrete_actions, b.columns().discrete_actions);
    EXPECT_EQ(a.columns().deviated, b.columns().deviated);
    noise.regions = 0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "noise.regions is 0", collect(*env, expert, noise, 1, 0, 0));
    noise.regions = 20;
    noise.region_fraction = -0.5;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "noise.region_fraction is -0.5",
                        collect(*env, expert, noise, 1, 0, 0));
}

}  // namespace
}  // namespace pidail
