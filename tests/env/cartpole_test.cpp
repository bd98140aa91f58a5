// CartPole-v1 against Gymnasium's own recording (the golden file copied from
// the reference pages: gymnasium 1.4, numpy 1.24 with libm trigonometry):
// every reset state, every step's float64 state, float32 observation,
// reward and flags must be identical, bit for bit.
#include "env/cartpole.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "env/registry.hpp"

namespace pidail {
namespace {

nlohmann::json golden() {
    std::ifstream in(std::string(PIDAIL_FIXTURES_DIR) + "/env/cartpole_gymnasium_golden.json");
    EXPECT_TRUE(in.good()) << "fixture missing";
    return nlohmann::json::parse(in);
}

uint32_t bits(float f) {
    uint32_t u = 0;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

TEST(CartPole, MatchesGymnasiumGoldenRecordingBitForBit) {
    const nlohmann::json g = golden();
    int steps_checked = 0;
    for (const auto& episode : g["episodes"]) {
        CartPole env;
        float obs[4];
        env.reset(episode["seed"].get<uint64_t>(), obs);
        for (int i = 0; i < 4; ++i) {
            EXPECT_EQ(bits(obs[i]), episode["reset_obs_f32_bits"][i].get<uint32_t>());
            EXPECT_EQ(env.physics()[i], episode["reset_state64"][i].get<double>());
        }
        for (const auto& step : episode["steps"]) {
            const StepResult r = env.step_discrete(step["action"].get<int32_t>(), obs);
            for (int i = 0; i < 4; ++i) {
                ASSERT_EQ(env.physics()[i], step["state64"][i].get<double>())
                    << "seed " << episode["seed"] << " step " << step["t"] << " component " << i;
                EXPECT_EQ(obs[i], step["obs"][i].get<float>());
            }
            EXPECT_EQ(r.reward, step["reward"].get<double>());
            EXPECT_EQ(r.terminated, step["terminated"].get<bool>());
            EXPECT_EQ(r.truncated, step["truncated"].get<bool>());
            ++steps_checked;
        }
        EXPECT_TRUE(env.episode_over());
    }
    EXPECT_EQ(steps_checked, 179);
}

TEST(CartPole, TruncatesAtTheTimeLimitAndEnforcesResets) {
    CartPoleOptions o;
    o.max_episode_steps = 3;
    CartPole env(o);
    float obs[4];
    EXPECT_PIDAIL_ERROR(ErrorKind::state, "never reset", env.step_discrete(0, obs));
    env.reset(1, obs);
    // Alternate pushes: three steps stay upright, the third is truncated.
    EXPECT_FALSE(env.step_discrete(0, obs).truncated);
    EXPECT_FALSE(env.step_discrete(1, obs).truncated);
    const StepResult last = env.step_discrete(0, obs);
    EXPECT_TRUE(last.truncated);
    EXPECT_FALSE(last.terminated);
    EXPECT_PIDAIL_ERROR(ErrorKind::state, "the episode ended after 3 steps", env.step_discrete(0, obs));
    env.reset(kSeedNone, obs);
    EXPECT_FALSE(env.episode_over());
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "action is 2", env.step_discrete(2, obs));
    const float bad[1] = {0.5f};
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "action[0] is 0.5", env.step(bad, 1, obs));
    const float one[1] = {1.0f};
    EXPECT_NO_THROW(env.step(one, 1, obs));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "action_len is 2", env.step(one, 2, obs));
}

TEST(CartPole, SuttonBartoRewardAndStateRoundTrip) {
    const std::unique_ptr<Env> env = make_env("CartPole-v1", "sutton_barto_reward=1");
    float obs[4];
    env->reset(3, obs);
    const std::vector<double> saved = env->state();
    ASSERT_EQ(saved.size(), 6u);
    double total = 0.0;
    StepResult r;
    std::vector<float> first;
    for (int t = 0; t < 200 && !env->episode_over(); ++t) {
        r = env->step_discrete(1, obs);
        total += r.reward;
        if (t == 0) first.assign(obs, obs + 4);
    }
    EXPECT_TRUE(r.terminated);
    EXPECT_EQ(total, -1.0);  // 0 per step, -1 on termination
    env->set_state(saved.data(), saved.size());
    env->step_discrete(1, obs);
    EXPECT_EQ(std::vector<float>(obs, obs + 4), first);
    std::vector<double> broken = saved;
    broken[4] = std::nan("");
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "state[4] is nan", env->set_state(broken.data(), 6));
    broken = saved;
    broken[1] = 7;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "(phase) is 7", env->set_state(broken.data(), 6));
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "len is 4 but a CartPole state has 6", env->set_state(saved.data(), 4));
    // A running episode cannot be past the termination thresholds; an
    // ended one can, and the state taken when it ended goes back in.
    const std::vector<double> current = env->state();
    broken = saved;
    broken[1] = 1;
    broken[4] = 0.3;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "state[4] (theta) is 0.3 with phase 1 (running)",
                        env->set_state(broken.data(), 6));
    broken[4] = 0.0;
    broken[2] = -2.5;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "state[2] (x) is -2.5 with phase 1",
                        env->set_state(broken.data(), 6));
    EXPECT_EQ(env->state(), current) << "a refused state changes nothing";
    broken[1] = 2;
    env->set_state(broken.data(), 6);
    EXPECT_EQ(env->state(), broken);
}

TEST(Registry, UnknownIdsAndOptionsNameTheValidOnes) {
    EXPECT_PIDAIL_ERROR(ErrorKind::not_found, "the built-in environments are CartPole-v1",
                        make_env("CartPole-v0", nullptr));
    EXPECT_PIDAIL_ERROR(ErrorKind::not_found, "its options are sutton_barto_reward, max_episode_steps",
                        make_env("CartPole-v1", "gravity=3"));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "max_episode_steps=-1 is out of range",
                        make_env("CartPole-v1", "max_episode_steps=-1"));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "sutton_barto_reward=yes is not a boolean",
                        make_env("CartPole-v1", "sutton_barto_reward=yes"));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "'max_episode_steps' is given twice",
                        make_env("CartPole-v1", "max_episode_steps=1,max_episode_steps=2"));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "'oops' is not key=value", make_env("CartPole-v1", "oops"));
    EXPECT_EQ(make_env("CartPole-v1", " max_episode_steps=7 , sutton_barto_reward=0 ")->max_episode_steps(), 7);
}

}  // namespace
}  // namespace pidail
