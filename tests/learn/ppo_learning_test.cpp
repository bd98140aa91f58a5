// PPO learning within a budget, seeded, with the returns asserted:
// CartPole-v1 with rl-baselines3-zoo's tuned settings, and Pendulum-v1
// (continuous actions) against random play's return of about -1200.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "env/registry.hpp"
#include "learn/evaluate.hpp"
#include "learn/ppo.hpp"

namespace pidail {
namespace {

std::unique_ptr<VectorEnv> vector_env(const char* id, int copies) {
    std::vector<std::unique_ptr<Env>> envs;
    for (int i = 0; i < copies; ++i) envs.push_back(make_env(id, nullptr));
    return std::make_unique<VectorEnv>(std::move(envs), 1);
}

// rl-baselines3-zoo's hyperparams/ppo.yml for CartPole-v1.
PpoOptions zoo_cartpole(uint64_t seed, int64_t steps) {
    PpoOptions o;
    o.total_steps = steps;
    o.n_steps = 32;
    o.batch_size = 256;
    o.gae_lambda = 0.8;
    o.gamma = 0.98;
    o.n_epochs = 20;
    o.ent_coef = 0.0;
    o.learning_rate = 1e-3;
    o.learning_rate_schedule = ScheduleShape::linear;
    o.clip_range = 0.2;
    o.clip_range_schedule = ScheduleShape::linear;
    o.seed = seed;
    return o;
}

TEST(PpoLearning, CartPoleReaches500With8EnvsIn100kSteps) {
    const std::unique_ptr<VectorEnv> vec = vector_env("CartPole-v1", 8);
    const std::unique_ptr<Env> eval = make_env("CartPole-v1", nullptr);
    const auto start = std::chrono::steady_clock::now();
    const PpoResult r = train_ppo(*vec, zoo_cartpole(0, 100000));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const EvalResult e = evaluate(*r.policy, *eval, 20, 1000);
    std::printf("PPO on CartPole-v1, 8 envs, 100k steps, seed 0: %.1f +- %.1f over 20 episodes (%.1f s)\n",
                e.mean_return, e.std_return, seconds);
    EXPECT_GE(e.mean_return, 475.0);
}

// rl-baselines3-zoo's Pendulum-v1 settings without gSDE (which pidail does
// not have), with observation normalisation: 4 envs, n_steps 1024, gamma
// 0.9, lr 1e-3, 10 epochs of minibatches of 64.
TEST(PpoLearning, PendulumImprovesClearlyOverRandomPlay) {
    const std::unique_ptr<VectorEnv> vec = vector_env("Pendulum-v1", 4);
    const std::unique_ptr<Env> eval = make_env("Pendulum-v1", nullptr);
    PpoOptions o;
    o.total_steps = 100000;
    o.n_steps = 1024;
    o.gamma = 0.9;
    o.gae_lambda = 0.95;
    o.learning_rate = 1e-3;
    o.normalize_observations = true;
    o.seed = 0;
    const auto start = std::chrono::steady_clock::now();
    const PpoResult r = train_ppo(*vec, o);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const EvalResult e = evaluate(*r.policy, *eval, 20, 1000);
    std::printf("PPO on Pendulum-v1, 4 envs, 100k steps, seed 0: %.1f +- %.1f (train %.1f; %.1f s)\n", e.mean_return,
                e.std_return, r.train_return, seconds);
    EXPECT_GE(e.mean_return, -500.0);
}

}  // namespace
}  // namespace pidail
