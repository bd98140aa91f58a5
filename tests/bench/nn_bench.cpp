// Neural-network training and inference throughput on one thread (the
// internal C++ API: the learners' API comes later), for the cases the
// learners issue compares with PyTorch (tests/bench/compare/compare_nn_torch.py
// runs this and PyTorch in the same run and prints the ratios):
//   8 -> 64 -> 64 -> 4 tanh, softmax cross-entropy, batch 256, Adam step;
//   27 -> 256 -> 256 -> 8 ReLU, MSE, batch 256, Adam step;
//   8 -> 64 -> 64 -> 4 tanh, batch-1 forward (an action).
#include <benchmark/benchmark.h>

#include <vector>

#include "core/random.hpp"
#include "nn/adam.hpp"
#include "nn/losses.hpp"
#include "nn/mlp.hpp"

namespace {

using pidail::Activation;
using Matrix = Eigen::MatrixXf;

Matrix random_batch(int rows, int cols, pidail::Rng& rng) {
    Matrix m(rows, cols);
    for (int j = 0; j < cols; ++j) {
        for (int i = 0; i < rows; ++i) m(i, j) = static_cast<float>(2.0 * rng.uniform01() - 1.0);
    }
    return m;
}

void BM_TrainCrossEntropy(benchmark::State& state) {
    pidail::Rng rng(1, 0);
    pidail::Mlp net({8, 64, 64, 4}, Activation::tanh);
    net.initialise(pidail::Init::orthogonal, rng, 0.01f);
    pidail::Adam adam(net.parameter_count(), pidail::AdamOptions{});
    const Matrix x = random_batch(8, 256, rng);
    std::vector<int32_t> targets(256);
    for (int32_t& t : targets) t = static_cast<int32_t>(rng.below(4));
    Matrix grad(4, 256);
    for (auto _ : state) {
        const Matrix& logits = net.forward(x);
        grad.setZero();
        benchmark::DoNotOptimize(pidail::cross_entropy<float>(logits, targets.data(), 1.0f, grad));
        net.backward(grad);
        adam.step(net.parameters(), net.gradients());
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrainCrossEntropy);

void BM_TrainMse(benchmark::State& state) {
    pidail::Rng rng(2, 0);
    pidail::Mlp net({27, 256, 256, 8}, Activation::relu);
    net.initialise(pidail::Init::orthogonal, rng, 1.0f);
    pidail::Adam adam(net.parameter_count(), pidail::AdamOptions{});
    const Matrix x = random_batch(27, 256, rng);
    const Matrix y = random_batch(8, 256, rng);
    Matrix grad(8, 256);
    for (auto _ : state) {
        const Matrix& out = net.forward(x);
        grad.setZero();
        benchmark::DoNotOptimize(pidail::mse<float>(out, y, 1.0f, grad));
        net.backward(grad);
        adam.step(net.parameters(), net.gradients());
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrainMse);

// One observation through the network, as acting does: the 64 x 64 tanh
// net of BC's benchmarks, and (argument 256) the 256 x 256 ReLU net of the
// value learners and SAC.
void BM_ActOne(benchmark::State& state) {
    pidail::Rng rng(3, 0);
    const auto width = static_cast<int32_t>(state.range(0));
    pidail::Mlp net({8, width, width, 4}, width > 64 ? Activation::relu : Activation::tanh);
    net.initialise(pidail::Init::orthogonal, rng, 0.01f);
    std::vector<float> scratch(static_cast<size_t>(net.scratch_size()));
    float obs[8] = {0.1f, -0.2f, 0.3f, 0.0f, 0.5f, -0.6f, 0.7f, 0.8f};
    float out[4];
    for (auto _ : state) {
        net.forward_one(obs, out, scratch.data());
        benchmark::DoNotOptimize(out);
        obs[0] += 1e-7f;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ActOne)->Arg(64)->Arg(256);

}  // namespace

BENCHMARK_MAIN();
