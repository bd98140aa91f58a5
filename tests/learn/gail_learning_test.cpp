// GAIL learning within a budget, seeded, with the result asserted:
// - CartPole-v1 from 20 episodes of the built-in expert (500 each), the
//   generator on rl-baselines3-zoo's PPO settings for CartPole, against
//   random play's ~22. CartPole ends episodes on failure and softplus
//   rewards are positive, so surviving pays whatever the discriminator says
//   (imitation's "variable horizon" caveat): this shows the loop runs and
//   learns at speed, not that it imitates;
// - so also a fixed-horizon task with no env reward at all, where only the
//   demonstrations can say what to do: the policy must copy the
//   demonstrator's rule, and the opposite rule from opposite demonstrations.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "core/random.hpp"
#include "demo/collect.hpp"
#include "demo/experts.hpp"
#include "env/registry.hpp"
#include "learn/evaluate.hpp"
#include "learn/gail.hpp"

namespace pidail {
namespace {

TEST(GailLearning, CartPoleFromTwentyExpertEpisodesReaches400In100kSteps) {
    const std::unique_ptr<Env> demo_env = make_env("CartPole-v1", nullptr);
    const std::unique_ptr<Policy> expert = make_expert("CartPole-v1", nullptr);
    const Dataset demos = collect(*demo_env, *expert, NoiseOptions{}, 20, 1000, 0);
    std::vector<std::unique_ptr<Env>> envs;
    for (int i = 0; i < 8; ++i) envs.push_back(make_env("CartPole-v1", nullptr));
    VectorEnv vec(std::move(envs), 1);
    const std::unique_ptr<Env> eval = make_env("CartPole-v1", nullptr);

    GailOptions o;
    // rl-baselines3-zoo's hyperparams/ppo.yml for CartPole-v1.
    o.ppo.total_steps = 100000;
    o.ppo.n_steps = 32;
    o.ppo.batch_size = 256;
    o.ppo.gae_lambda = 0.8;
    o.ppo.gamma = 0.98;
    o.ppo.n_epochs = 20;
    o.ppo.learning_rate = 1e-3;
    o.ppo.learning_rate_schedule = ScheduleShape::linear;
    o.ppo.clip_range_schedule = ScheduleShape::linear;
    o.ppo.seed = 0;
    o.reward_net.normalize_input = true;
    o.demo_batch_size = 256;  // one rollout's worth, as many as the replay holds
    o.n_disc_updates_per_round = 2;

    const auto start = std::chrono::steady_clock::now();
    const GailResult r = train_gail(vec, demos, o);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const EvalResult e = evaluate(*r.policy, *eval, 20, 5000);
    std::printf(
        "GAIL on CartPole-v1, 20 expert episodes, 8 envs, 100k steps, seed 0: %.1f +- %.1f over 20 "
        "episodes (%.1f s; last disc loss %.3f, acc %.2f)\n",
        e.mean_return, e.std_return, seconds, r.disc.loss, r.disc.accuracy);
    EXPECT_GE(e.mean_return, 400.0);
}

// x uniform in [-1, 1] every step, 20 steps an episode, reward 0: nothing
// but a discriminator can make one action better than the other.
class SignEnv final : public Env {
public:
    SignEnv() : Env(Space::box({-1.0f}, {1.0f}), Space::discrete(2), 20) {}

protected:
    void reset_model(uint64_t seed, float* obs) override {
        if (seed != kSeedNone) rng_ = Rng(seed, 3);
        obs[0] = next_x();
    }
    StepResult step_model(const float*, int32_t, float* obs) override {
        obs[0] = next_x();
        return StepResult{};
    }
    size_t model_state_size() const override { return 0; }
    void model_state(double*) const override {}
    void set_model_state(const double*, size_t, int64_t, bool) override {}

private:
    float next_x() { return static_cast<float>(2.0 * rng_.uniform01() - 1.0); }
    Rng rng_{0, 3};
};

// 50 episodes of the rule a = [x > 0] (or its opposite), all cut off by the limit.
Dataset sign_demos(bool opposite) {
    Dataset d(DatasetShape{1, ActionKind::discrete, 1, 2});
    Rng rng(77);
    std::vector<float> obs(21);
    std::vector<int32_t> actions(20);
    std::vector<float> rewards(20, 0.0f);
    for (int e = 0; e < 50; ++e) {
        for (float& x : obs) x = static_cast<float>(2.0 * rng.uniform01() - 1.0);
        for (int t = 0; t < 20; ++t) actions[static_cast<size_t>(t)] = (obs[static_cast<size_t>(t)] > 0.0f) != opposite;
        EpisodeInput in;
        in.steps = 20;
        in.obs = obs.data();
        in.discrete_actions = actions.data();
        in.rewards = rewards.data();
        in.terminated = false;
        d.add_episode(in);
    }
    return d;
}

// The share of 41 states x in [-1, 1] (0 left out) where the policy follows the rule.
double agreement(const Policy& p, bool opposite) {
    int right = 0;
    int total = 0;
    for (int i = -20; i <= 20; ++i) {
        if (i == 0) continue;
        const float x = 0.05f * static_cast<float>(i);
        right += (p.act_discrete(&x) == 1) == ((x > 0.0f) != opposite) ? 1 : 0;
        ++total;
    }
    return static_cast<double>(right) / total;
}

TEST(GailLearning, CopiesTheDemonstratorsRuleWhereTheEnvRewardsNothing) {
    for (const bool opposite : {false, true}) {
        const Dataset demos = sign_demos(opposite);
        SignEnv env;
        GailOptions o;
        o.ppo.total_steps = 20480;
        o.ppo.n_steps = 512;
        o.ppo.batch_size = 128;
        o.ppo.gamma = 0.0;  // each step's reward is all there is to it
        o.ppo.learning_rate = 3e-3;
        o.ppo.seed = 5;
        o.demo_batch_size = 256;
        o.n_disc_updates_per_round = 4;
        const GailResult r = train_gail(env, demos, o);
        const double a = agreement(*r.policy, opposite);
        std::printf("GAIL on a rewardless sign task, %s rule: agrees with it on %.0f%% of the states\n",
                    opposite ? "opposite" : "plain", 100.0 * a);
        EXPECT_GE(a, 0.9);
    }
}

}  // namespace
}  // namespace pidail
