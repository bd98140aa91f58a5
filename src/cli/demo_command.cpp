// `pidail demo`: the main job. With no input files, it shows what pruning
// inconsistent demonstrations does: on CartPole and on LunarLander, an
// indecisive demonstrator (the expert, but acting at random much of the
// time in some regions of the state space) records demonstrations; every
// pruner, after k-means and after agglomerative clustering, removes what
// looks inconsistent; behavior cloning learns from all the demonstrations
// and from each pruned set, from the same seeds; the summary tables say,
// per setting, whether pruning helped, hurt or made no clear difference.
// It also saves one CartPole dataset, to show what the demonstrations are.
#include <sys/stat.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cli/commands.hpp"
#include "pidail/pidail.h"

namespace pidail::cli {
namespace {

struct DemoSettings {
    int seeds = 5;
    int episodes = 20;  // demonstration episodes per seed
    int epochs = 10;    // BC
};

// The clusterers and pruners every demo experiment compares.
std::string comparison(int k) {
    const std::string n = std::to_string(k);
    return R"("clusterers": [{"kind": "kmeans", "k": )" + n +
           R"(}, {"kind": "agglomerative", "linkage": "average", "n_clusters": )" + n +
           R"(}],
  "pruners": [{"method": "group_dispersion", "remove_above_percentile": 80},
              {"method": "outcome_dispersion", "remove_above_percentile": 80, "horizon": 10},
              {"method": "action_value", "keep_percent": 0},
              {"method": "action_frequency", "keep_percent": 80}])";
}

std::string config(const std::string& name, const std::string& env, double p, const DemoSettings& s) {
    return R"({
  "name": ")" +
           name + R"(",
  "env": {"id": ")" +
           env + R"("},
  "demonstrators": [{"episodes": )" +
           std::to_string(s.episodes) + R"(, "noise": {"kind": "indecisive", "epsilon": )" + std::to_string(p) +
           R"(, "regions": 20, "region_fraction": 0.5}}],
  )" + comparison(50) +
           R"(,
  "learner": {"kind": "bc", "epochs": )" +
           std::to_string(s.epochs) +
           R"(},
  "seeds": )" +
           std::to_string(s.seeds) +
           R"(,
  "evaluation": {"episodes": 10, "final_episodes": 50}
})";
}

int save_sample(const std::string& path, const DemoSettings& s) {
    pidail_env* env = nullptr;
    pidail_policy* expert = nullptr;
    pidail_dataset* ds = nullptr;
    pidail_noise_def noise;
    pidail_status st = pidail_env_make("CartPole-v1", nullptr, &env);
    if (st == PIDAIL_OK) st = pidail_expert_make("CartPole-v1", nullptr, &expert);
    if (st == PIDAIL_OK) st = PIDAIL_NOISE_DEF_INIT(&noise);
    if (st == PIDAIL_OK) {
        noise.kind = PIDAIL_NOISE_INDECISIVE;
        noise.epsilon = 0.8;
        st = pidail_collect(env, expert, &noise, s.episodes, 0, 0, &ds);
    }
    if (st == PIDAIL_OK) st = pidail_dataset_save(ds, path.c_str());
    pidail_dataset_free(ds);
    pidail_policy_free(expert);
    pidail_env_free(env);
    return st == PIDAIL_OK ? 0 : report_failure("demo", st);
}

}  // namespace

int run_demo(const Args& args) {
    std::string out_dir = "pidail-demo";
    DemoSettings s;
    bool plots = true;
    for (size_t i = 0; i < args.size(); ++i) {
        const bool has_value = i + 1 < args.size();
        if (args[i] == "--out" && has_value) {
            out_dir = args[++i];
        } else if (args[i] == "--seeds" && has_value) {
            s.seeds = std::atoi(args[++i].c_str());
        } else if (args[i] == "--quick") {
            s = DemoSettings{2, 5, 3};
        } else if (args[i] == "--no-plots") {
            plots = false;
        } else {
            std::fprintf(stderr, "pidail demo: unknown or incomplete argument '%s'\n", args[i].c_str());
            return 2;
        }
    }
    if (s.seeds < 1 || s.seeds > 1000) {
        std::fprintf(stderr, "pidail demo: --seeds must lie in [1, 1000]\n");
        return 2;
    }
    mkdir(out_dir.c_str(), 0777);  // an existing folder is fine; a real problem shows when writing
    std::printf(
        "pidail %s demo: pruning inconsistent demonstrations before behavior cloning\n\n"
        "An indecisive demonstrator knows the task (it is the built-in expert) but, in half of 20 regions of\n"
        "the state space, acts at random most of the time (p = 0.8 on CartPole, 0.5 on LunarLander). Each\n"
        "pruner removes what looks inconsistent after clustering the states; BC (imitation's defaults) then\n"
        "learns from everything and from each pruned set, from the same seeds: %d seeds, %d demonstration\n"
        "episodes each. Verdicts need the paired difference to exceed two standard errors.\n\n",
        pidail_version_string(), s.seeds, s.episodes);
    const std::string sample = out_dir + "/cartpole-demonstrations.npz";
    if (save_sample(sample, s) != 0) return 1;
    std::printf("The CartPole demonstrations of seed 0: %s\n\n", sample.c_str());
    const struct {
        const char* name;
        const char* env;
        double p;
        const char* folder;
    } runs[] = {{"CartPole-v1, indecisive demonstrator, BC", "CartPole-v1", 0.8, "cartpole"},
                {"LunarLander-v3, indecisive demonstrator, BC", "LunarLander-v3", 0.5, "lunarlander"}};
    int status = 0;
    for (const auto& r : runs) {
        const std::string text = config(r.name, r.env, r.p, s);
        status =
            run_experiment_file(std::string("built-in ") + r.folder + " config", text, out_dir + "/" + r.folder, plots);
        std::printf("\n");
        if (status != 0) return status;
    }
    std::printf("Each folder also holds config.json: run it again with `pidail experiment %s/cartpole/config.json`.\n",
                out_dir.c_str());
    return status;
}

}  // namespace pidail::cli
