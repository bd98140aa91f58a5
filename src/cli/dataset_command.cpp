// `pidail dataset info|convert`: inspect and convert demonstration files.
#include <cstdio>
#include <set>

#include "cli/commands.hpp"
#include "pidail/pidail.h"

namespace pidail::cli {
namespace {

void describe(const char* path, const pidail_dataset_view& v) {
    int64_t terminated = 0, truncated = 0, deviated = 0;
    double reward_sum = 0;
    std::set<int32_t> demonstrators;
    for (int64_t i = 0; i < v.size; ++i) {
        terminated += v.terminated[i];
        truncated += v.truncated[i];
        reward_sum += static_cast<double>(v.rewards[i]);
        demonstrators.insert(v.demonstrator[i]);
        if (v.deviated) deviated += v.deviated[i];
    }
    std::printf("file           %s\n", path);
    std::printf("transitions    %lld\n", static_cast<long long>(v.size));
    std::printf("episodes       %lld (%lld terminated, %lld truncated)\n", static_cast<long long>(v.episode_count),
                static_cast<long long>(terminated), static_cast<long long>(truncated));
    std::printf("observations   %d floats\n", v.obs_dim);
    if (v.kind == PIDAIL_ACTION_DISCRETE) {
        std::printf("actions        discrete, %d choices\n", v.action_count);
    } else {
        std::printf("actions        continuous, %d floats\n", v.action_dim);
    }
    std::printf("demonstrators  %zu\n", demonstrators.size());
    if (v.episode_count > 0) {
        std::printf("mean return    %.4g per episode\n", reward_sum / static_cast<double>(v.episode_count));
    }
    if (v.deviated) {
        std::printf("deviated       %lld of %lld (%.1f%%), ground truth known\n", static_cast<long long>(deviated),
                    static_cast<long long>(v.size),
                    v.size ? 100.0 * static_cast<double>(deviated) / static_cast<double>(v.size) : 0.0);
    } else {
        std::printf("deviated       unknown (no ground truth)\n");
    }
}

}  // namespace

int run_dataset(const Args& args) {
    if (args.size() == 2 && args[0] == "info") {
        pidail_dataset* ds = nullptr;
        const pidail_status s = pidail_dataset_load(args[1].c_str(), NULL, &ds);
        if (s != PIDAIL_OK) return report_failure("dataset info", s);
        pidail_dataset_view v{};
        v.struct_size = sizeof v;
        pidail_dataset_view_get(ds, &v);
        describe(args[1].c_str(), v);
        pidail_dataset_free(ds);
        return 0;
    }
    if (args.size() == 3 && args[0] == "convert") {
        pidail_dataset* ds = nullptr;
        pidail_status s = pidail_dataset_load(args[1].c_str(), NULL, &ds);
        if (s != PIDAIL_OK) return report_failure("dataset convert", s);
        s = pidail_dataset_save(ds, args[2].c_str());
        pidail_dataset_free(ds);
        if (s != PIDAIL_OK) return report_failure("dataset convert", s);
        std::printf("wrote %s\n", args[2].c_str());
        return 0;
    }
    std::fputs("usage: pidail dataset info FILE\n       pidail dataset convert IN OUT.npz\n", stderr);
    return 2;
}

}  // namespace pidail::cli
