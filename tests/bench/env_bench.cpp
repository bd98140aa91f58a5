// Environment stepping through the public C API (pidail/env.h, and
// pidail/demo.h for the LunarLander expert): CartPole-v1 one env at a time
// (with the reset every episode needs) and as a vector env of 1,024 copies
// on 2 threads; LunarLander-v3 on one core. Gymnasium is not installable
// here (no PyPI); its figures from the reference pages, measured on this
// machine class, are the anchor: 8.7e4 steps/s single, 1.6e7 for its numpy
// CartPoleVectorEnv of 1,024.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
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

// The legged robots, one core, uniform random actions from a fixed stream,
// resetting when an episode ends (the cost of a reset included, as in a
// training loop). Arguments: robot, and for the fast variant the physics
// steps per env step (0: the model's own). MuJoCo 2.2.2's C API on the same
// tasks runs in tests/compare/legged/legged_speed_vs_mujoco, which prints
// both in one run.
const char* const kLeggedIds[] = {"HopperODE-v0", "Walker2dODE-v0", "HalfCheetahODE-v0", "AntODE-v0"};

struct RandomActions {
    uint64_t s = 0x9E3779B97F4A7C15ull;
    float next() {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<float>(static_cast<double>(s >> 11) * 0x1.0p-53 * 2.0 - 1.0);
    }
};

void BM_LeggedStep(benchmark::State& state) {
    const char* id = kLeggedIds[state.range(0)];
    char options[64] = "";
    if (state.range(1) > 0)
        std::snprintf(options, sizeof options, "physics_steps=%d", static_cast<int>(state.range(1)));
    pidail_env* env = nullptr;
    if (pidail_env_make(id, options, &env) != PIDAIL_OK) std::abort();
    pidail_space obs_space{};
    obs_space.struct_size = sizeof obs_space;
    pidail_space act_space{};
    act_space.struct_size = sizeof act_space;
    pidail_env_observation_space(env, &obs_space);
    pidail_env_action_space(env, &act_space);
    std::vector<float> obs(static_cast<size_t>(obs_space.dim));
    std::vector<float> action(static_cast<size_t>(act_space.dim));
    pidail_step_result r{};
    r.struct_size = sizeof r;
    pidail_env_reset(env, 0, obs.data(), obs.size());
    RandomActions rng;
    int64_t steps = 0;
    for (auto _ : state) {
        for (float& a : action) a = rng.next();
        if (pidail_env_step(env, action.data(), action.size(), obs.data(), obs.size(), &r) != PIDAIL_OK) std::abort();
        if (r.terminated || r.truncated) pidail_env_reset(env, PIDAIL_SEED_NONE, obs.data(), obs.size());
        ++steps;
    }
    state.SetItemsProcessed(steps);
    state.SetLabel(std::string(id) + (options[0] != 0 ? std::string(" ") + options : std::string()));
    pidail_env_free(env);
}
BENCHMARK(BM_LeggedStep)->Args({0, 0})->Args({1, 0})->Args({2, 0})->Args({3, 0})->Args({2, 1})->Args({2, 2});

// 64 copies stepped together on 1 or 2 threads (the goal: 2 threads at
// least 1.6 times the single env's rate).
void BM_LeggedVector(benchmark::State& state) {
    const char* id = kLeggedIds[state.range(0)];
    const auto threads = static_cast<int32_t>(state.range(1));
    constexpr int32_t n = 64;
    pidail_vec_env* v = nullptr;
    if (pidail_vec_env_make(id, nullptr, n, threads, &v) != PIDAIL_OK) {
        std::fprintf(stderr, "%s: %s\n", id, pidail_last_error_message());
        std::abort();
    }
    pidail_space obs_space{};
    obs_space.struct_size = sizeof obs_space;
    pidail_space act_space{};
    act_space.struct_size = sizeof act_space;
    pidail_vec_env_observation_space(v, &obs_space);
    pidail_vec_env_action_space(v, &act_space);
    std::vector<float> obs(static_cast<size_t>(n * obs_space.dim));
    std::vector<float> actions(static_cast<size_t>(n * act_space.dim));
    std::vector<double> rewards(n);
    std::vector<uint8_t> terminated(n);
    std::vector<uint8_t> truncated(n);
    pidail_vec_env_reset(v, 0, obs.data(), obs.size());
    RandomActions rng;
    for (auto _ : state) {
        for (float& a : actions) a = rng.next();
        if (pidail_vec_env_step(v, actions.data(), actions.size(), obs.data(), obs.size(), rewards.data(),
                                terminated.data(), truncated.data(), n) != PIDAIL_OK) {
            std::fprintf(stderr, "%s: %s\n", id, pidail_last_error_message());
            std::abort();
        }
    }
    state.SetItemsProcessed(state.iterations() * n);
    state.SetLabel(id);
    pidail_vec_env_free(v);
}
BENCHMARK(BM_LeggedVector)->ArgsProduct({{0, 1, 2, 3}, {1, 2}})->UseRealTime()->Unit(benchmark::kMillisecond);

// The long physics check (registered with --long): a million random-action
// steps per robot through the C API; any failure (a non-finite value, a
// divergence: PIDAIL_ENUMERIC) aborts with the step and the message. The
// short version runs in ctest (tests/env/legged_test.cpp).
void BM_LeggedMillion(benchmark::State& state) {
    const char* id = kLeggedIds[state.range(0)];
    for (auto _ : state) {
        pidail_env* env = nullptr;
        if (pidail_env_make(id, nullptr, &env) != PIDAIL_OK) std::abort();
        pidail_space act_space{};
        act_space.struct_size = sizeof act_space;
        pidail_env_action_space(env, &act_space);
        std::vector<float> obs(256);
        std::vector<float> action(static_cast<size_t>(act_space.dim));
        pidail_step_result r{};
        r.struct_size = sizeof r;
        pidail_env_reset(env, 1, obs.data(), obs.size());
        RandomActions rng;
        for (int64_t t = 0; t < 1000000; ++t) {
            for (float& a : action) a = rng.next();
            const pidail_status status = pidail_env_step(env, action.data(), action.size(), obs.data(), obs.size(), &r);
            if (status != PIDAIL_OK) {
                std::fprintf(stderr, "%s: step %lld failed: %s\n", id, static_cast<long long>(t),
                             pidail_last_error_message());
                std::abort();
            }
            if (r.terminated || r.truncated) pidail_env_reset(env, PIDAIL_SEED_NONE, obs.data(), obs.size());
        }
        pidail_env_free(env);
    }
    state.SetItemsProcessed(1000000);
    state.SetLabel(id);
}

}  // namespace

int main(int argc, char** argv) {
    int kept = 1;
    bool long_runs = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--long") == 0) {
            long_runs = true;
        } else {
            argv[kept++] = argv[i];
        }
    }
    argc = kept;
    if (long_runs) {
        benchmark::RegisterBenchmark("BM_LeggedMillion", BM_LeggedMillion)
            ->DenseRange(0, 3)
            ->Iterations(1)
            ->Unit(benchmark::kSecond);
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
