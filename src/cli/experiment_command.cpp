// `pidail experiment CONFIG [--out DIR] [--no-plots]`: run the
// with/without-pruning comparison a JSON file describes (docs/experiments.md),
// with a progress bar; Ctrl-C stops after writing what finished.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "cli/progress_bar.hpp"
#define PIDAIL_EXPERIMENTAL  // pidail experiment runs the experimental tier
#include "pidail/pidail.h"

namespace pidail::cli {

namespace {

int32_t on_progress(const pidail_progress* p, void* user_data) {
    auto* bar = static_cast<ProgressBar*>(user_data);
    bar->update(p->done, p->total);
    return interrupt_requested() ? 1 : 0;
}

}  // namespace

std::string plot_script() {
    if (const char* env = std::getenv("PIDAIL_PLOT_SCRIPT")) return env;
    std::ifstream in(PIDAIL_SOURCE_DIR "/scripts/plot_experiment.py");
    if (in) return PIDAIL_SOURCE_DIR "/scripts/plot_experiment.py";
    return PIDAIL_DATA_DIR "/plot_experiment.py";
}

void draw_plots(const std::string& dir) {
    const std::string script = plot_script();
    const std::string command = "/usr/bin/python3 '" + script + "' '" + dir + "' > /dev/null 2>&1";
    if (std::system(command.c_str()) == 0) {
        std::printf("Plots (unpruned blue, pruned orange, bands of one standard error): %s/plots/\n", dir.c_str());
    } else {
        std::printf(
            "Plots were not drawn (they need /usr/bin/python3 with matplotlib): run\n  /usr/bin/python3 %s %s\n",
            script.c_str(), dir.c_str());
    }
}

int run_experiment_file(const std::string& config_path, const std::string& text, const std::string& out_dir,
                        bool plots) {
    ProgressBar bar("runs");
    catch_interrupt();
    const pidail_status s =
        pidail_experiment_run(text.c_str(), config_path.c_str(), out_dir.c_str(), on_progress, &bar);
    bar.finish();
    if (s != PIDAIL_OK && s != PIDAIL_ECANCELLED) return report_failure("experiment", s);
    if (s == PIDAIL_ECANCELLED) {
        std::printf("Stopped%s: %s\n\n", interrupt_requested() ? " by Ctrl-C" : "", pidail_last_error_message());
    }
    std::ifstream summary(out_dir + "/summary.md");
    std::stringstream md;
    md << summary.rdbuf();
    std::printf("%s\n", md.str().c_str());
    std::printf("Results: %s/ (summary.md, runs.csv, curves.csv, results.json, config.json)\n", out_dir.c_str());
    if (plots) draw_plots(out_dir);
    return s == PIDAIL_OK ? 0 : 130;
}

int run_experiment(const Args& args) {
    std::string config;
    std::string out_dir;
    bool plots = true;
    for (size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--out" && i + 1 < args.size()) {
            out_dir = args[++i];
        } else if (args[i] == "--no-plots") {
            plots = false;
        } else if (config.empty() && !args[i].empty() && args[i][0] != '-') {
            config = args[i];
        } else {
            std::fprintf(stderr, "pidail experiment: unknown or incomplete argument '%s'\n", args[i].c_str());
            return 2;
        }
    }
    if (config.empty()) {
        std::fprintf(stderr, "usage: pidail experiment CONFIG.json [--out DIR] [--no-plots]\n");
        return 2;
    }
    std::ifstream in(config);
    if (!in) {
        std::fprintf(stderr, "pidail experiment: cannot read '%s'\n", config.c_str());
        return 1;
    }
    std::stringstream text;
    text << in.rdbuf();
    if (out_dir.empty()) {
        const size_t slash = config.find_last_of('/');
        const std::string base = config.substr(slash == std::string::npos ? 0 : slash + 1);
        out_dir = "results/" + base.substr(0, base.rfind(".json"));
    }
    const pidail_status s = pidail_experiment_check(text.str().c_str(), config.c_str());
    if (s != PIDAIL_OK) return report_failure("experiment", s);
    return run_experiment_file(config, text.str(), out_dir, plots);
}

}  // namespace pidail::cli
