// `pidail demo`: the main job, grown stage by stage as the library grows.
//
// Today it exercises the dataset stage end to end: a demonstrator who knows
// the task but is indecisive in one part of the state space records episodes
// on a small corridor task; the dataset is saved as .npz, loaded back and
// checked column by column; and the transitions the ground truth marks as
// deviated are removed with pidail_dataset_select, the step the pruners will
// take without ground truth.
#include <sys/stat.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "pidail/pidail.h"

namespace pidail::cli {
namespace {

// SplitMix64: a tiny, fully specified generator, so the demo prints the same
// numbers on every machine for a given seed.
class SplitMix64 {
public:
    explicit SplitMix64(uint64_t seed) : state_(seed) {}
    uint64_t next() {
        uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

private:
    uint64_t state_;
};

// The corridor: position x in [-1, 1], goal at 0. Action 0 steps left, 1
// steps right. Reaching |x| < 0.05 ends the episode (+1); each step costs 0.01;
// 60 steps truncate it.
constexpr float kStep = 0.05f;
constexpr int kMaxSteps = 60;
// Right of this the demonstrator is unsure and often acts at random.
constexpr float kIndecisiveFrom = 0.4f;
constexpr double kIndecisiveRandomProbability = 0.5;

int32_t expert_action(float x) {
    return x > 0 ? 0 : 1;
}

struct Recorded {
    std::vector<float> obs;
    std::vector<int32_t> actions;
    std::vector<float> rewards;
    std::vector<uint8_t> deviated;
    bool terminated = false;
};

Recorded record_episode(SplitMix64& rng) {
    Recorded ep;
    float x = static_cast<float>(rng.uniform() * 2.0 - 1.0);
    if (std::fabs(x) < 0.1f) x = x < 0 ? -0.1f : 0.1f;
    ep.obs.push_back(x);
    for (int t = 0; t < kMaxSteps; ++t) {
        const int32_t best = expert_action(x);
        int32_t a = best;
        if (x > kIndecisiveFrom && rng.uniform() < kIndecisiveRandomProbability) {
            a = static_cast<int32_t>(rng.next() & 1u);
        }
        x = std::fmin(1.0f, std::fmax(-1.0f, x + (a == 1 ? kStep : -kStep)));
        const bool arrived = std::fabs(x) < 0.05f;
        ep.actions.push_back(a);
        ep.deviated.push_back(a != best);
        ep.rewards.push_back(arrived ? 1.0f : -0.01f);
        ep.obs.push_back(x);
        if (arrived) {
            ep.terminated = true;
            break;
        }
    }
    return ep;
}

struct Summary {
    int64_t transitions = 0, episodes = 0, deviated = 0;
    int64_t indecisive = 0, indecisive_toward_goal = 0, elsewhere = 0, elsewhere_toward_goal = 0;
};

Summary summarise(const pidail_dataset* ds) {
    pidail_dataset_view v{};
    v.struct_size = sizeof v;
    pidail_dataset_view_get(ds, &v);
    Summary s;
    s.transitions = v.size;
    s.episodes = v.episode_count;
    for (int64_t i = 0; i < v.size; ++i) {
        s.deviated += v.deviated ? v.deviated[i] : 0;
        const float x = v.obs[i];
        const bool toward = v.discrete_actions[i] == expert_action(x);
        if (x > kIndecisiveFrom) {
            ++s.indecisive;
            s.indecisive_toward_goal += toward;
        } else {
            ++s.elsewhere;
            s.elsewhere_toward_goal += toward;
        }
    }
    return s;
}

double percent(int64_t part, int64_t whole) {
    return whole > 0 ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

bool same_columns(const pidail_dataset* a, const pidail_dataset* b) {
    pidail_dataset_view x{}, y{};
    x.struct_size = y.struct_size = sizeof x;
    pidail_dataset_view_get(a, &x);
    pidail_dataset_view_get(b, &y);
    const size_t n = static_cast<size_t>(x.size);
    const size_t d = static_cast<size_t>(x.obs_dim);
    return x.size == y.size && x.obs_dim == y.obs_dim && x.action_count == y.action_count &&
           std::memcmp(x.obs, y.obs, n * d * sizeof(float)) == 0 &&
           std::memcmp(x.next_obs, y.next_obs, n * d * sizeof(float)) == 0 &&
           std::memcmp(x.discrete_actions, y.discrete_actions, n * sizeof(int32_t)) == 0 &&
           std::memcmp(x.rewards, y.rewards, n * sizeof(float)) == 0 &&
           std::memcmp(x.terminated, y.terminated, n) == 0 && std::memcmp(x.truncated, y.truncated, n) == 0 &&
           std::memcmp(x.episode, y.episode, n * sizeof(int64_t)) == 0 &&
           std::memcmp(x.step, y.step, n * sizeof(int64_t)) == 0 &&
           std::memcmp(x.demonstrator, y.demonstrator, n * sizeof(int32_t)) == 0 && y.deviated != nullptr &&
           std::memcmp(x.deviated, y.deviated, n) == 0;
}

void print_row(const char* name, const Summary& s) {
    std::printf("  %-22s %8lld %8lld %9.1f%% %12.1f%% %12.1f%%\n", name, static_cast<long long>(s.transitions),
                static_cast<long long>(s.episodes), percent(s.deviated, s.transitions),
                percent(s.indecisive_toward_goal, s.indecisive), percent(s.elsewhere_toward_goal, s.elsewhere));
}

}  // namespace

int run_demo(const Args& args) {
    std::string out_dir = "pidail-demo";
    int episodes = 200;
    uint64_t seed = 0;
    for (size_t i = 0; i < args.size(); ++i) {
        const bool has_value = i + 1 < args.size();
        if (args[i] == "--out" && has_value) {
            out_dir = args[++i];
        } else if (args[i] == "--episodes" && has_value) {
            episodes = std::atoi(args[++i].c_str());
        } else if (args[i] == "--seed" && has_value) {
            seed = std::strtoull(args[++i].c_str(), nullptr, 10);
        } else {
            std::fprintf(stderr, "pidail demo: unknown or incomplete argument '%s'\n", args[i].c_str());
            return 2;
        }
    }
    if (episodes < 1 || episodes > 1000000) {
        std::fprintf(stderr, "pidail demo: --episodes must lie in [1, 1000000]\n");
        return 2;
    }
    mkdir(out_dir.c_str(), 0777);  // an existing folder is fine; a real problem shows at save time
    const std::string path = out_dir + "/corridor-demos.npz";

    std::printf("pidail %s demo: inconsistent demonstrations on a corridor task\n\n", pidail_version_string());
    std::printf("A demonstrator walks to the goal at x = 0 but, right of x = %.1f, acts at random half the time.\n",
                static_cast<double>(kIndecisiveFrom));

    pidail_dataset* ds = nullptr;
    pidail_status s = pidail_dataset_create(&ds, 1, PIDAIL_ACTION_DISCRETE, 2);
    if (s != PIDAIL_OK) return report_failure("demo", s);
    SplitMix64 rng(seed);
    for (int e = 0; e < episodes && s == PIDAIL_OK; ++e) {
        const Recorded ep = record_episode(rng);
        s = pidail_dataset_add_episode(ds, static_cast<int64_t>(ep.actions.size()), ep.obs.data(), ep.actions.data(),
                                       ep.rewards.data(), ep.terminated, 0, ep.deviated.data());
    }
    if (s == PIDAIL_OK) s = pidail_dataset_save(ds, path.c_str());
    pidail_dataset* loaded = nullptr;
    if (s == PIDAIL_OK) s = pidail_dataset_load(path.c_str(), &loaded);
    if (s != PIDAIL_OK) {
        pidail_dataset_free(ds);
        return report_failure("demo", s);
    }
    const bool identical = same_columns(ds, loaded);
    struct stat info {};
    stat(path.c_str(), &info);
    std::printf("Recorded %d episodes (seed %llu), saved %s (%lld bytes), loaded it back: %s.\n\n", episodes,
                static_cast<unsigned long long>(seed), path.c_str(), static_cast<long long>(info.st_size),
                identical ? "every column identical" : "MISMATCH");

    pidail_dataset_view v{};
    v.struct_size = sizeof v;
    pidail_dataset_view_get(loaded, &v);
    std::vector<uint8_t> keep(static_cast<size_t>(v.size));
    for (size_t i = 0; i < keep.size(); ++i) keep[i] = v.deviated[i] == 0;
    pidail_dataset* consistent = nullptr;
    s = pidail_dataset_select(loaded, keep.data(), keep.size(), &consistent);
    if (s != PIDAIL_OK) {
        pidail_dataset_free(ds);
        pidail_dataset_free(loaded);
        return report_failure("demo", s);
    }

    std::printf("  %-22s %8s %8s %10s %13s %13s\n", "dataset", "steps", "episodes", "deviated", "toward goal",
                "toward goal");
    std::printf("  %-22s %8s %8s %10s %13s %13s\n", "", "", "", "", "(x > 0.4)", "(elsewhere)");
    print_row("as recorded", summarise(loaded));
    print_row("deviations removed", summarise(consistent));
    std::printf(
        "\nThe indecisive region shows as actions that disagree among similar states. Removing the\n"
        "deviated steps (here with the recorded ground truth) leaves consistent demonstrations; the\n"
        "select call keeps episode ids and steps, so learners still see where the gaps are.\n");

    pidail_dataset_free(consistent);
    pidail_dataset_free(loaded);
    pidail_dataset_free(ds);
    return identical ? 0 : 1;
}

}  // namespace pidail::cli
