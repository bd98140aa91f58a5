// SAC throughput on one thread (the internal C++ API), for the learners
// issue's speed goal (tests/bench/compare/compare_sac_torch.py runs this and
// the same update in PyTorch in one run and prints the ratio):
//   BM_SacUpdate/obs/act: one gradient step on a batch of 256 with SB3's
//     networks (2 x 256 ReLU actor and twin critics): the soft targets
//     through the actor and the target critics, the temperature, the
//     critics' loss, backward and Adam, the actor's loss through the updated
//     critics, backward and Adam, the Polyak update. 17 / 6 is
//     HalfCheetah's size, 3 / 1 Pendulum's;
//   BM_SacTrainingLoop/<env>: SAC with the defaults on Pendulum-v1 and the
//     four ODE robots, 1,100 steps (100 random ones first), env steps and
//     updates per second (each step: act, step, store, one update).
#include <benchmark/benchmark.h>

#include <memory>

#include "core/random.hpp"
#include "env/registry.hpp"
#include "learn/sac/sac.hpp"
#include "learn/sac/sac_agent.hpp"

namespace {

pidail::SacBatch random_batch(int32_t obs_dim, int32_t act_dim, int32_t size, pidail::Rng& rng) {
    pidail::SacBatch b;
    b.obs.resize(obs_dim, size);
    b.next_obs.resize(obs_dim, size);
    b.actions.resize(act_dim, size);
    b.rewards.resize(size);
    b.terminated.assign(static_cast<size_t>(size), 0);
    for (Eigen::Index i = 0; i < b.obs.size(); ++i) {
        b.obs.data()[i] = static_cast<float>(2.0 * rng.uniform01() - 1.0);
        b.next_obs.data()[i] = static_cast<float>(2.0 * rng.uniform01() - 1.0);
    }
    for (Eigen::Index i = 0; i < b.actions.size(); ++i)
        b.actions.data()[i] = static_cast<float>(2.0 * rng.uniform01() - 1.0);
    for (int32_t j = 0; j < size; ++j) b.rewards(j) = static_cast<float>(rng.uniform01() - 0.5);
    return b;
}

void BM_SacUpdate(benchmark::State& state) {
    const auto obs_dim = static_cast<int32_t>(state.range(0));
    const auto act_dim = static_cast<int32_t>(state.range(1));
    const pidail::SacOptions o;  // SB3's: 2 x 256 ReLU, batch 256, lr 3e-4, tau 0.005, learned temperature
    pidail::Rng rng(1, 0);
    pidail::SacAgent agent(obs_dim, act_dim, o, -static_cast<double>(act_dim), rng);
    const pidail::SacBatch batch = random_batch(obs_dim, act_dim, o.batch_size, rng);
    for (int i = 0; i < 3; ++i) agent.update(batch, rng);  // buffers sized, caches warm
    for (auto _ : state) benchmark::DoNotOptimize(agent.update(batch, rng));
    state.SetItemsProcessed(state.iterations());
}
// Real time: the comparison script times PyTorch by the wall clock.
BENCHMARK(BM_SacUpdate)->Args({17, 6})->Args({3, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SacTrainingLoop(benchmark::State& state, const char* id) {
    const std::unique_ptr<pidail::Env> env = pidail::make_env(id, nullptr);
    pidail::SacOptions o;
    o.total_steps = 1100;  // 100 random steps, then 1,000 steps with one update each
    int64_t updates = 0;
    for (auto _ : state) updates += pidail::train_sac(*env, o).updates;
    state.SetItemsProcessed(state.iterations() * o.total_steps);
    state.counters["updates_per_second"] =
        benchmark::Counter(static_cast<double>(updates), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_SacTrainingLoop, pendulum, "Pendulum-v1")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_SacTrainingLoop, hopper, "HopperODE-v0")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_SacTrainingLoop, walker2d, "Walker2dODE-v0")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_SacTrainingLoop, halfcheetah, "HalfCheetahODE-v0")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_SacTrainingLoop, ant, "AntODE-v0")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
