// One PPO minibatch update on one thread: actor and critic forward, the
// clipped-surrogate loss with the value and entropy terms, the backward
// passes, the global gradient-norm clip and Adam, on a fixed batch (the
// internal API; tests/bench/compare/compare_ppo_torch.py times the same
// update in PyTorch in the same run and prints the ratios). Cases:
//   discrete_64:    CartPole's 4 observations, 2 actions, pi/vf 64x64 tanh;
//   continuous_64:  17 observations, 6-dim Gaussian, pi/vf 64x64 tanh
//                   (SB3's default networks on a HalfCheetah-sized task);
//   continuous_256: the same with pi/vf 256x256 ReLU (rl-baselines3-zoo's
//                   HalfCheetah and Hopper PPO networks).
// Batch 64 (SB3's default) in every case.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/random.hpp"
#include "learn/ppo_model.hpp"

namespace {

using pidail::Activation;
using pidail::ActorCritic;
using pidail::PpoMinibatch;

struct Case {
    int obs;
    int actions;
    bool discrete;
    int width;
    Activation activation;
};

void run(benchmark::State& state, const Case& c) {
    pidail::Rng rng(7, 0);
    const pidail::Space space = c.discrete
                                    ? pidail::Space::discrete(c.actions)
                                    : pidail::Space::box(std::vector<float>(static_cast<size_t>(c.actions), -1.0f),
                                                         std::vector<float>(static_cast<size_t>(c.actions), 1.0f));
    ActorCritic<float> model(c.obs, space, {c.width, c.width}, c.activation, {c.width, c.width}, c.activation, 0.0);
    model.initialise(rng);
    pidail::PpoOptimizer optimizer(model);
    const int b = 64;
    PpoMinibatch<float> batch;
    batch.obs.resize(c.obs, b);
    batch.actions.resize(c.discrete ? 1 : c.actions, b);
    for (int j = 0; j < b; ++j) {
        for (int i = 0; i < c.obs; ++i) batch.obs(i, j) = static_cast<float>(2.0 * rng.uniform01() - 1.0);
        for (int i = 0; i < batch.actions.rows(); ++i) {
            batch.actions(i, j) = c.discrete ? static_cast<float>(rng.below(static_cast<uint64_t>(c.actions)))
                                             : static_cast<float>(2.0 * rng.uniform01() - 1.0);
        }
        batch.old_log_prob.push_back(c.discrete ? -0.69 : -1.5 * c.actions + 0.3 * rng.uniform01());
        batch.old_values.push_back(rng.uniform01());
        batch.advantages.push_back(2.0 * rng.uniform01() - 1.0);
        batch.returns.push_back(rng.uniform01());
    }
    pidail::PpoLossSettings s;  // SB3's: clip 0.2, no value clipping, ent 0, vf 0.5
    for (auto _ : state) {
        benchmark::DoNotOptimize(pidail::ppo_loss(model, batch, s).total);
        optimizer.step(model, 3e-4, 0.5);
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_PpoUpdate_discrete_64(benchmark::State& state) {
    run(state, {4, 2, true, 64, Activation::tanh});
}
BENCHMARK(BM_PpoUpdate_discrete_64);

void BM_PpoUpdate_continuous_64(benchmark::State& state) {
    run(state, {17, 6, false, 64, Activation::tanh});
}
BENCHMARK(BM_PpoUpdate_continuous_64);

void BM_PpoUpdate_continuous_256(benchmark::State& state) {
    run(state, {17, 6, false, 256, Activation::relu});
}
BENCHMARK(BM_PpoUpdate_continuous_256);

}  // namespace

BENCHMARK_MAIN();
