// LunarLander-v3 against Gymnasium's recording (gymnasium 1.4 on pybox2d
// 2.3.10: reset observations and the first 30 heuristic steps for five
// seeds, discrete and continuous). Box2D 2.4 rounds differently from 2.3,
// so the reset observation must agree within 1e-3 and the first steps
// closely; the heuristic expert's returns must reach Gymnasium's level.
#include "env/lunar_lander.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "core/random.hpp"
#include "demo/lunar_lander_expert.hpp"
#include "env/registry.hpp"

namespace pidail {
namespace {

nlohmann::json recording() {
    std::ifstream in(std::string(PIDAIL_FIXTURES_DIR) + "/env/lunar_lander_gymnasium_start.json");
    EXPECT_TRUE(in.good()) << "fixture missing";
    return nlohmann::json::parse(in);
}

TEST(LunarLander, ResetAndFirstStepsFollowGymnasium) {
    const nlohmann::json rec = recording();
    ASSERT_EQ(rec["episodes"].size(), 10u);
    for (const auto& e : rec["episodes"]) {
        LunarLanderOptions o;
        o.continuous = e["continuous"].get<bool>();
        LunarLander env(o);
        const LunarLanderExpert expert(o.continuous);
        float obs[8];
        env.reset(e["seed"].get<uint64_t>(), obs);
        const std::vector<double> want = e["reset_obs"].get<std::vector<double>>();
        for (size_t i = 0; i < want.size(); ++i) {
            EXPECT_NEAR(obs[i], want[i], 1e-3) << "seed " << e["seed"] << " reset obs " << i;
        }
        // Replay Gymnasium's actions and track how far the states drift.
        double worst_5 = 0.0;
        double worst_30 = 0.0;
        int step = 0;
        for (const auto& s : e["steps"]) {
            std::vector<float> action;
            if (o.continuous) {
                for (const auto& v : s["action"]) action.push_back(v.get<float>());
            } else {
                action.push_back(static_cast<float>(s["action"].get<int>()));
            }
            env.step(action.data(), action.size(), obs);
            const std::vector<double> g = s["obs"].get<std::vector<double>>();
            double diff = 0.0;
            for (size_t i = 0; i < 6; ++i) diff = std::max(diff, std::fabs(static_cast<double>(obs[i]) - g[i]));
            ++step;
            if (step <= 5) worst_5 = std::max(worst_5, diff);
            worst_30 = std::max(worst_30, diff);
            if (env.episode_over()) break;
        }
        std::printf("seed %d %s: largest observation difference %.2e over 5 steps, %.2e over %d\n",
                    e["seed"].get<int>(), o.continuous ? "continuous" : "discrete", worst_5, worst_30, step);
        EXPECT_LT(worst_5, 1e-3);
        EXPECT_LT(worst_30, 5e-2);
    }
}

struct Returns {
    double mean = 0.0, std = 0.0;
};

Returns heuristic_returns(bool continuous, int episodes) {
    LunarLanderOptions o;
    o.continuous = continuous;
    LunarLander env(o);
    const LunarLanderExpert expert(continuous);
    std::vector<double> returns;
    float obs[8];
    float action[2];
    for (int i = 0; i < episodes; ++i) {
        env.reset(static_cast<uint64_t>(1000 + i), obs);
        double total = 0.0;
        while (!env.episode_over()) {
            expert.act(obs, action);
            total += env.step(action, continuous ? 2 : 1, obs).reward;
        }
        returns.push_back(total);
    }
    Returns r;
    for (const double v : returns) r.mean += v / episodes;
    for (const double v : returns) r.std += (v - r.mean) * (v - r.mean) / episodes;
    r.std = std::sqrt(r.std);
    return r;
}

TEST(LunarLander, HeuristicExpertLandsLikeGymnasiums) {
    const Returns discrete = heuristic_returns(false, 100);
    const Returns continuous = heuristic_returns(true, 100);
    std::printf("heuristic over 100 seeds: discrete %.1f +- %.1f, continuous %.1f +- %.1f\n", discrete.mean,
                discrete.std, continuous.mean, continuous.std);
    EXPECT_GE(discrete.mean, 200.0);
    EXPECT_GE(continuous.mean, 250.0);
}

// A uniformly random policy, 200 episodes from reset(1000 + i).
Returns random_returns(bool continuous) {
    LunarLanderOptions o;
    o.continuous = continuous;
    LunarLander env(o);
    Rng rng(99, 0);
    std::vector<double> returns;
    float obs[8];
    float action[2];
    for (int i = 0; i < 200; ++i) {
        env.reset(static_cast<uint64_t>(1000 + i), obs);
        double total = 0.0;
        while (!env.episode_over()) {
            if (continuous) {
                action[0] = static_cast<float>(2.0 * rng.uniform01() - 1.0);
                action[1] = static_cast<float>(2.0 * rng.uniform01() - 1.0);
            } else {
                action[0] = static_cast<float>(rng.below(4));
            }
            total += env.step(action, continuous ? 2 : 1, obs).reward;
        }
        returns.push_back(total);
    }
    Returns r;
    for (const double v : returns) r.mean += v / 200.0;
    for (const double v : returns) r.std += (v - r.mean) * (v - r.mean) / 200.0;
    r.std = std::sqrt(r.std);
    return r;
}

TEST(LunarLander, RandomPolicyScoresLikeGymnasiums) {
    // Gymnasium with pybox2d over reset(seed=1000+i), i < 200: -175.6 +- 101.5
    // (discrete), -209.8 +- 120.4 (continuous). Box2D 2.4 lets a randomly
    // driven lander tumble past half a turn more often (5-6 % of episodes,
    // whose returns the -100 |angle| shaping drives to -600 .. -1000), so the
    // means are lower by 10-15 % (docs/environments.md); within a quarter.
    const Returns discrete = random_returns(false);
    const Returns continuous = random_returns(true);
    std::printf("random policy over 200 seeds: discrete %.1f +- %.1f, continuous %.1f +- %.1f\n", discrete.mean,
                discrete.std, continuous.mean, continuous.std);
    EXPECT_NEAR(discrete.mean, -175.6, 0.25 * 175.6);
    EXPECT_NEAR(continuous.mean, -209.8, 0.25 * 209.8);
}

TEST(LunarLander, OptionsAreChecked) {
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "gravity=-12 must lie strictly between -12 and 0",
                        make_env("LunarLander-v3", "gravity=-12"));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "wind_power=25 is out of range",
                        make_env("LunarLander-v3", "wind_power=25"));
    EXPECT_PIDAIL_ERROR(ErrorKind::not_found, "its options are continuous, gravity", make_env("LunarLander-v3", "x=1"));
    const std::unique_ptr<Env> c = make_env("LunarLander-v3", "continuous=1 enable_wind=1");
    EXPECT_EQ(c->action_space().kind, SpaceKind::box);
    EXPECT_EQ(c->max_episode_steps(), 1000);
    float obs[8];
    c->reset(3, obs);
    const float too_big[2] = {5.0f, -5.0f};  // clipped to [-1, 1], as Gymnasium does
    EXPECT_NO_THROW(c->step(too_big, 2, obs));
}

TEST(LunarLander, AFreshLanderRestoresItsOwnState) {
    const std::unique_ptr<Env> env = make_env("LunarLander-v3", nullptr);
    const std::vector<double> fresh = env->state();
    EXPECT_NO_THROW(env->set_state(fresh.data(), fresh.size()));
    EXPECT_EQ(env->state(), fresh);
}

TEST(LunarLander, StateReplaysTheEpisodeExactly) {
    const char* options = "continuous=1 enable_wind=1";
    const std::unique_ptr<Env> env = make_env("LunarLander-v3", options);
    const LunarLanderExpert expert(true);
    float obs[8];
    float action[2];
    env->reset(21, obs);
    for (int t = 0; t < 60; ++t) {
        expert.act(obs, action);
        env->step(action, 2, obs);
    }
    const std::vector<double> saved = env->state();
    EXPECT_EQ(saved.size(), 2u + 11u + 120u);
    // The original continues for 40 steps; record what it did and saw.
    std::vector<float> actions;
    std::vector<float> seen;
    std::vector<double> rewards;
    for (int t = 0; t < 40 && !env->episode_over(); ++t) {
        expert.act(obs, action);
        actions.insert(actions.end(), action, action + 2);
        rewards.push_back(env->step(action, 2, obs).reward);
        seen.insert(seen.end(), obs, obs + 8);
    }
    // Another lander, restored to the saved state, must do exactly the same.
    const std::unique_ptr<Env> other = make_env("LunarLander-v3", options);
    other->set_state(saved.data(), saved.size());
    EXPECT_EQ(other->state(), saved);
    for (size_t t = 0; t < rewards.size(); ++t) {
        const StepResult r = other->step(&actions[2 * t], 2, obs);
        ASSERT_EQ(r.reward, rewards[t]) << "step " << t;
        ASSERT_EQ(std::vector<float>(obs, obs + 8), std::vector<float>(&seen[8 * t], &seen[8 * t] + 8));
    }
    std::vector<double> broken = saved;
    broken[9] = 2.0;  // the increment's low half made even
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "a PCG64 increment is odd",
                        other->set_state(broken.data(), broken.size()));
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "a LunarLander state after 60 steps has 133 values",
                        other->set_state(saved.data(), saved.size() - 1));
    // A running episode that claims no reset would leave no world to step.
    std::vector<double> unreset(saved.begin(), saved.begin() + 13);
    unreset[0] = 0.0;   // no steps
    unreset[12] = 0.0;  // no reset, but the phase still says running
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "state[12] (reset happened) is 0",
                        other->set_state(unreset.data(), unreset.size()));
}

}  // namespace
}  // namespace pidail
