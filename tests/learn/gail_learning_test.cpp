// GAIL learning within a budget, seeded, with the return asserted: CartPole-v1
// from 20 episodes of the built-in expert (500 each), with the generator on
// rl-baselines3-zoo's PPO settings for CartPole, against random play's ~22.
// (CartPole ends episodes on failure and softplus rewards are positive, so
// surviving pays whatever the discriminator says — imitation's "variable
// horizon" caveat; the discriminator still has to shape the rest.)
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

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

}  // namespace
}  // namespace pidail
