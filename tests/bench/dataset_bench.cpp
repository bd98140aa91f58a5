// Dataset stage throughput: building a dataset episode by episode, selecting
// a subset, and saving/loading .npz. tests/bench/compare_npz_numpy.py runs the
// save and load cases beside numpy's np.savez / np.load and prints the ratio.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "data/dataset.hpp"
#include "data/npz.hpp"

namespace {

constexpr int32_t kObsDim = 8;  // LunarLander-sized observations
constexpr int64_t kEpisodeSteps = 500;

// A discrete dataset of `transitions` transitions in 500-step episodes, with
// ground-truth flags: the shape of the paper's recorded demonstrations.
pidail::Dataset make_dataset(int64_t transitions) {
    pidail::DatasetShape shape;
    shape.obs_dim = kObsDim;
    shape.kind = pidail::ActionKind::discrete;
    shape.action_count = 4;
    pidail::Dataset ds(shape);
    std::vector<float> obs((kEpisodeSteps + 1) * kObsDim);
    std::vector<int32_t> actions(kEpisodeSteps);
    std::vector<float> rewards(kEpisodeSteps);
    std::vector<uint8_t> deviated(kEpisodeSteps);
    for (size_t i = 0; i < obs.size(); ++i) obs[i] = static_cast<float>(i % 97) * 0.01f;
    for (int64_t t = 0; t < kEpisodeSteps; ++t) {
        actions[t] = static_cast<int32_t>(t % 4);
        rewards[t] = 1.0f;
        deviated[t] = t % 7 == 0;
    }
    for (int64_t done = 0; done < transitions; done += kEpisodeSteps) {
        pidail::EpisodeInput ep;
        ep.steps = std::min(kEpisodeSteps, transitions - done);
        ep.obs = obs.data();
        ep.discrete_actions = actions.data();
        ep.rewards = rewards.data();
        ep.deviated = deviated.data();
        ds.add_episode(ep);
    }
    return ds;
}

std::string scratch_path(const char* name) {
    return std::string("/tmp/pidail-bench-") + std::to_string(getpid()) + "-" + name + ".npz";
}

void BM_AddEpisodes(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(make_dataset(state.range(0)).size());
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_AddEpisodes)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_Select(benchmark::State& state) {
    const pidail::Dataset ds = make_dataset(state.range(0));
    std::vector<uint8_t> keep(static_cast<size_t>(ds.size()));
    for (size_t i = 0; i < keep.size(); ++i) keep[i] = i % 3 != 0;
    for (auto _ : state) benchmark::DoNotOptimize(ds.select(keep.data(), keep.size()).size());
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Select)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_NpzSave(benchmark::State& state) {
    const pidail::Dataset ds = make_dataset(state.range(0));
    const std::string path = scratch_path("save");
    for (auto _ : state) pidail::save_npz(ds, path);
    std::remove(path.c_str());
    state.SetBytesProcessed(state.iterations() * state.range(0) *
                            static_cast<int64_t>(ds.shape().bytes_per_transition()));
}
BENCHMARK(BM_NpzSave)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_NpzLoad(benchmark::State& state) {
    const pidail::Dataset ds = make_dataset(state.range(0));
    const std::string path = scratch_path("load");
    pidail::save_npz(ds, path);
    for (auto _ : state) benchmark::DoNotOptimize(pidail::load_npz(path, pidail::LoadOptions{}).size());
    std::remove(path.c_str());
    state.SetBytesProcessed(state.iterations() * state.range(0) *
                            static_cast<int64_t>(ds.shape().bytes_per_transition()));
}
BENCHMARK(BM_NpzLoad)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
