// Pendulum-v1 against Gymnasium's own recording (the golden file copied from
// the reference pages: gymnasium 1.4, numpy 1.24 with libm trigonometry):
// every reset state, every step's float64 state, float32 observation and
// float64 reward must be identical, bit for bit, over whole 200-step
// episodes with random torques.
#include "env/pendulum.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "env/registry.hpp"

namespace pidail {
namespace {

nlohmann::json golden() {
    std::ifstream in(std::string(PIDAIL_FIXTURES_DIR) + "/env/pendulum_gymnasium_golden.json");
    EXPECT_TRUE(in.good()) << "fixture missing";
    return nlohmann::json::parse(in);
}

TEST(Pendulum, MatchesGymnasiumGoldenRecordingBitForBit) {
    const nlohmann::json g = golden();
    int steps_checked = 0;
    for (const auto& episode : g["episodes"]) {
        Pendulum env;
        float obs[3];
        env.reset(episode["seed"].get<uint64_t>(), obs);
        for (int i = 0; i < 2; ++i) {
            EXPECT_EQ(obs[i], episode["reset_obs"][i].get<float>());
            EXPECT_EQ(env.physics()[i], episode["reset_state64"][i].get<double>());
        }
        for (const auto& step : episode["steps"]) {
            const float action = step["action"][0].get<float>();
            const StepResult r = env.step(&action, 1, obs);
            for (int i = 0; i < 2; ++i) {
                ASSERT_EQ(env.physics()[i], step["state64"][i].get<double>())
                    << "seed " << episode["seed"] << " step " << step["t"] << " component " << i;
            }
            for (int i = 0; i < 3; ++i) EXPECT_EQ(obs[i], step["obs"][i].get<float>()) << "step " << step["t"];
            ASSERT_EQ(r.reward, step["reward"].get<double>()) << "seed " << episode["seed"] << " step " << step["t"];
            EXPECT_EQ(r.terminated, step["terminated"].get<bool>());
            EXPECT_EQ(r.truncated, step["truncated"].get<bool>());
            ++steps_checked;
        }
    }
    EXPECT_EQ(steps_checked, 480);
}

TEST(Pendulum, SpacesOptionsAndStateAreGymnasiums) {
    auto env = make_env("Pendulum-v1", "g=9.81 max_episode_steps=50");
    EXPECT_EQ(env->observation_space().describe(), "Box(3)");
    EXPECT_EQ(env->action_space().high[0], 2.0f);
    EXPECT_EQ(env->max_episode_steps(), 50);
    EXPECT_THROW(make_env("Pendulum-v1", "g=nan"), Error);
    EXPECT_THROW(make_env("Pendulum-v1", "length=2"), Error);
    float obs[3];
    env->reset(4, obs);
    const std::vector<double> s = env->state();
    ASSERT_EQ(s.size(), 4u);
    const float push = 1.5f;
    env->step(&push, 1, obs);
    const float after[3] = {obs[0], obs[1], obs[2]};
    env->set_state(s.data(), s.size());
    env->step(&push, 1, obs);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(obs[i], after[i]);
    const double bad[4] = {0, 1, std::nan(""), 0};
    EXPECT_THROW(env->set_state(bad, 4), Error);
    std::vector<uint8_t> rgb(50 * 50 * 3);
    env->render(rgb.data(), 50, 50);
    EXPECT_EQ(rgb[0], 255);  // the white background in the corner
}

}  // namespace
}  // namespace pidail
