// Throughput of the value learners with their default network (2 x 256
// ReLU, dueling for DQfD) and batch (64), on CartPole with 10 expert
// episodes of demonstrations:
//   gradient updates per second (DQfD pretraining: the full loss with
//   prioritised sampling and 10-step windows, no environment);
//   environment steps per second of the whole training loop, one update
//   per step (acting, storing, sampling, updating) for DQfD and SQIL.
#include <benchmark/benchmark.h>

#include "demo/collect.hpp"
#include "demo/experts.hpp"
#include "env/registry.hpp"
#include "learn/value_learners.hpp"

namespace {

struct Setup {
    std::unique_ptr<pidail::Env> env = pidail::make_env("CartPole-v1", nullptr);
    std::unique_ptr<pidail::Policy> expert = pidail::make_expert("CartPole-v1", nullptr);
    pidail::Dataset demos = pidail::collect(*env, *expert, pidail::NoiseOptions{}, 10, 0, 0);
};

void BM_DqfdUpdates(benchmark::State& state) {
    Setup s;
    pidail::DqfdOptions o;
    o.total_steps = 0;
    o.pretrain_steps = 1000;
    for (auto _ : state) benchmark::DoNotOptimize(pidail::train_dqfd(*s.env, &s.demos, o).updates);
    state.SetItemsProcessed(state.iterations() * o.pretrain_steps);
}
BENCHMARK(BM_DqfdUpdates)->Unit(benchmark::kMillisecond);

void BM_DqfdTrainingLoop(benchmark::State& state) {
    Setup s;
    pidail::DqfdOptions o;
    o.total_steps = 1000;
    o.pretrain_steps = 0;
    for (auto _ : state) benchmark::DoNotOptimize(pidail::train_dqfd(*s.env, &s.demos, o).updates);
    state.SetItemsProcessed(state.iterations() * o.total_steps);
}
BENCHMARK(BM_DqfdTrainingLoop)->Unit(benchmark::kMillisecond);

void BM_SqilTrainingLoop(benchmark::State& state) {
    Setup s;
    pidail::SqilOptions o;
    o.total_steps = 1000;
    for (auto _ : state) benchmark::DoNotOptimize(pidail::train_sqil(*s.env, s.demos, o).updates);
    state.SetItemsProcessed(state.iterations() * o.total_steps);
}
BENCHMARK(BM_SqilTrainingLoop)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
