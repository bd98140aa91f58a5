// SAC throughput on one thread (the internal C++ API), for the learners
// issue's speed goal (tests/bench/compare/compare_sac_torch.py runs this and
// the same update in PyTorch in one run and prints the ratio):
//   BM_SacUpdate/obs/act: one gradient step on a batch of 256 with SB3's
//     networks (2 x 256 ReLU actor and twin critics): the soft targets
//     through the actor and the target critics, the temperature, the
//     critics' loss, backward and Adam, the actor's loss through the updated
//     critics, backward and Adam, the Polyak update. 17 / 6 is
//     HalfCheetah's size, 3 / 1 Pendulum's;
//   BM_SacTrainingLoop: SAC on Pendulum-v1 with the defaults, env steps per
//     second (each one: act, step, store, one update).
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

void BM_SacTrainingLoop(benchmark::State& state) {
    const std::unique_ptr<pidail::Env> env = pidail::make_env("Pendulum-v1", nullptr);
    pidail::SacOptions o;
    o.total_steps = 600;
    for (auto _ : state) benchmark::DoNotOptimize(pidail::train_sac(*env, o).updates);
    state.SetItemsProcessed(state.iterations() * o.total_steps);
}
BENCHMARK(BM_SacTrainingLoop)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
