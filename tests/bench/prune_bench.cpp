// Pruning throughput through the public C API (pidail/prune.h only): the
// issue's case of 1,000,000 transitions in 1,000 groups with 27-dimensional
// observations and 8-dimensional continuous actions, and the same with 4
// discrete actions; every pruner and measure, 2 threads.
//
// Data: 1,000 episodes of 1,000 steps; observations and actions uniform in
// [-1, 1), rewards in [0, 1), group labels uniform over 1,000 groups (so a
// group's members come from every episode, the worst case for locality).
//
// Extra flag, taken before Google Benchmark's own:
//   --threads=N   def.threads (default 2)
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "pidail/dataset.h"
#include "pidail/errors.h"
#include "pidail/prune.h"
#include "splitmix.hpp"

namespace {

constexpr int64_t kEpisodes = 1000;
constexpr int64_t kSteps = 1000;
constexpr int32_t kObsDim = 27;
constexpr int32_t kActionDim = 8;
constexpr int32_t kActions = 4;
constexpr int32_t kGroups = 1000;
int32_t g_threads = 2;

using Rng = pidail::bench::SplitMix;

struct Data {
    pidail_dataset* ds = nullptr;
    std::vector<int32_t> labels;
};

Data make(bool discrete) {
    Data d;
    Rng rng{discrete ? 1u : 2u};
    if (pidail_dataset_create(&d.ds, kObsDim, discrete ? PIDAIL_ACTION_DISCRETE : PIDAIL_ACTION_CONTINUOUS,
                              discrete ? kActions : kActionDim) != PIDAIL_OK) {
        std::abort();
    }
    std::vector<float> obs(static_cast<size_t>((kSteps + 1) * kObsDim));
    std::vector<float> continuous(static_cast<size_t>(kSteps * kActionDim));
    std::vector<int32_t> actions(static_cast<size_t>(kSteps));
    std::vector<float> rewards(static_cast<size_t>(kSteps));
    for (int64_t e = 0; e < kEpisodes; ++e) {
        for (float& v : obs) v = 2.0f * rng.uniform_float() - 1.0f;
        for (float& v : continuous) v = 2.0f * rng.uniform_float() - 1.0f;
        for (int32_t& a : actions) a = static_cast<int32_t>(rng.next() % kActions);
        for (float& r : rewards) r = rng.uniform_float();
        const void* acts = discrete ? static_cast<const void*>(actions.data()) : continuous.data();
        if (pidail_dataset_add_episode(d.ds, kSteps, obs.data(), acts, rewards.data(), true, 0, nullptr) != PIDAIL_OK) {
            std::abort();
        }
    }
    d.labels.resize(static_cast<size_t>(kEpisodes * kSteps));
    for (int32_t& l : d.labels) l = static_cast<int32_t>(rng.next() % kGroups);
    return d;
}

const Data& data(bool discrete) {
    static const Data continuous_data = make(false);
    static const Data discrete_data = make(true);
    return discrete ? discrete_data : continuous_data;
}

void BM_Prune(benchmark::State& state, bool discrete, pidail_prune_method method, pidail_dispersion measure) {
    const Data& d = data(discrete);
    pidail_prune_def def;
    PIDAIL_PRUNE_DEF_INIT(&def);
    def.method = method;
    def.measure = measure;
    def.threads = g_threads;
    int64_t kept = 0;
    for (auto _ : state) {
        pidail_prune_report* r = nullptr;
        if (pidail_prune(d.ds, d.labels.data(), d.labels.size(), &def, &r) != PIDAIL_OK) {
            state.SkipWithError(pidail_last_error_message());
            return;
        }
        kept = pidail_prune_report_kept(r);
        pidail_prune_report_free(r);
    }
    state.counters["kept"] = static_cast<double>(kept);
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(d.labels.size()));
}

void register_all() {
    struct Method {
        const char* name;
        pidail_prune_method method;
    };
    const Method methods[] = {{"group_dispersion", PIDAIL_PRUNE_GROUP_DISPERSION},
                              {"outcome_dispersion", PIDAIL_PRUNE_OUTCOME_DISPERSION},
                              {"action_value", PIDAIL_PRUNE_ACTION_VALUE},
                              {"action_frequency", PIDAIL_PRUNE_ACTION_FREQUENCY}};
    for (const bool discrete : {false, true}) {
        for (const Method& m : methods) {
            for (const pidail_dispersion measure : {PIDAIL_DISPERSION_VARIANCE, PIDAIL_DISPERSION_ENTROPY}) {
                const std::string name = std::string("BM_Prune/") + (discrete ? "discrete4/" : "continuous8/") +
                                         m.name + (measure == PIDAIL_DISPERSION_VARIANCE ? "/variance" : "/entropy");
                benchmark::RegisterBenchmark(name.c_str(), BM_Prune, discrete, m.method, measure)
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
            }
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<char*> rest;
    for (int i = 0; i < argc; ++i) {
        if (std::strncmp(argv[i], "--threads=", 10) == 0) {
            g_threads = std::atoi(argv[i] + 10);
        } else {
            rest.push_back(argv[i]);
        }
    }
    int rest_argc = static_cast<int>(rest.size());
    benchmark::Initialize(&rest_argc, rest.data());
    register_all();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
