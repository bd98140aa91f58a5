// Environment stepping through the public C API (pidail/env.h, and
// pidail/demo.h for the LunarLander expert): CartPole-v1 one env at a time
// (with the reset every episode needs) and as a vector env of 1,024 copies
// on 2 threads; LunarLander-v3 on one core. Gymnasium is not installable
// here (no PyPI); its figures from the reference pages, measured on this
// machine class, are the anchor: 8.7e4 steps/s single, 1.6e7 for its numpy
// CartPoleVectorEnv of 1,024.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "pidail/demo.h"
#include "pidail/env.h"
#include "pidail/errors.h"

namespace {

void BM_CartPoleStep(benchmark::State& state) {
    pidail_env* env = nullptr;
    if (pidail_env_make("CartPole-v1", nullptr, &env) != PIDAIL_OK) std::abort();
    float obs[4];
    pidail_step_result r{};
    r.struct_size = sizeof r;
    pidail_env_reset(env, 0, obs, 4);
    int64_t steps = 0;
    for (auto _ : state) {
        // A cheap policy that balances the pole: episodes run to the 500-step
        // limit, so resets are part of the measured mix.
        const int32_t action = obs[2] + 0.5f * obs[3] > 0.0f ? 1 : 0;
        if (pidail_env_step_discrete(env, action, obs, 4, &r) != PIDAIL_OK) std::abort();
        if (r.terminated || r.truncated) pidail_env_reset(env, PIDAIL_SEED_NONE, obs, 4);
        ++steps;
    }
    state.SetItemsProcessed(steps);
    pidail_env_free(env);
}
BENCHMARK(BM_CartPoleStep);

void BM_CartPoleVector(benchmark::State& state) {
    const auto n = static_cast<int32_t>(state.range(0));
    const auto threads = static_cast<int32_t>(state.range(1));
    pidail_vec_env* v = nullptr;
    if (pidail_vec_env_make("CartPole-v1", nullptr, n, threads, &v) != PIDAIL_OK) std::abort();
    std::vector<float> obs(static_cast<size_t>(n) * 4);
    std::vector<float> actions(static_cast<size_t>(n));
    std::vector<double> rewards(static_cast<size_t>(n));
    std::vector<uint8_t> terminated(static_cast<size_t>(n));
    std::vector<uint8_t> truncated(static_cast<size_t>(n));
    pidail_vec_env_reset(v, 0, obs.data(), obs.size());
    for (auto _ : state) {
        for (int32_t i = 0; i < n; ++i) {
            actions[static_cast<size_t>(i)] = obs[static_cast<size_t>(i) * 4 + 2] > 0.0f ? 1.0f : 0.0f;
        }
        if (pidail_vec_env_step(v, actions.data(), actions.size(), obs.data(), obs.size(), rewards.data(),
                                terminated.data(), truncated.data(), static_cast<size_t>(n)) != PIDAIL_OK) {
            std::abort();
        }
    }
    state.SetItemsProcessed(state.iterations() * n);
    pidail_vec_env_free(v);
}
BENCHMARK(BM_CartPoleVector)->Args({1024, 1})->Args({1024, 2})->Args({64, 2})->UseRealTime();

// LunarLander-v3 on one core, driven by the built-in heuristic expert (its
// cost included), resetting when an episode ends. Gymnasium with pybox2d:
// 4.0e4 steps/s discrete, 2.8e4 continuous on this machine class.
void BM_LunarLanderStep(benchmark::State& state) {
    const bool continuous = state.range(0) != 0;
    pidail_env* env = nullptr;
    pidail_policy* expert = nullptr;
    const char* options = continuous ? "continuous=1" : nullptr;
    if (pidail_env_make("LunarLander-v3", options, &env) != PIDAIL_OK) std::abort();
    if (pidail_expert_make("LunarLander-v3", options, &expert) != PIDAIL_OK) std::abort();
    float obs[8];
    float action[2];
    pidail_step_result r{};
    r.struct_size = sizeof r;
    uint64_t seed = 0;
    pidail_env_reset(env, seed++, obs, 8);
    int64_t steps = 0;
    for (auto _ : state) {
        pidail_policy_act(expert, obs, 8, action, 2);
        if (pidail_env_step(env, action, continuous ? 2 : 1, obs, 8, &r) != PIDAIL_OK) std::abort();
        if (r.terminated || r.truncated) pidail_env_reset(env, seed++, obs, 8);
        ++steps;
    }
    state.SetItemsProcessed(steps);
    pidail_policy_free(expert);
    pidail_env_free(env);
}
BENCHMARK(BM_LunarLanderStep)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
