// `pidail experiment CONFIG [--out DIR] [--no-plots]`: run the
// with/without-pruning comparison a JSON file describes (docs/experiments.md),
// with a progress bar; Ctrl-C stops after writing what finished.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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

// Reads at most one byte past the library's 4 MiB limit on a config, so
// that `pidail experiment /dev/zero` is refused instead of filling memory.
bool read_config(const std::string& path, std::string* text) {
    constexpr size_t kLimit = (size_t{4} << 20) + 1;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) {
        std::fprintf(stderr, "pidail experiment: cannot read '%s': %s\n", path.c_str(), std::strerror(errno));
        return false;
    }
    text->resize(kLimit);
    const size_t got = std::fread(&(*text)[0], 1, kLimit, f);
    const bool failed = std::ferror(f) != 0;
    const int error = errno;
    std::fclose(f);
    if (failed) {
        std::fprintf(stderr, "pidail experiment: cannot read '%s': %s\n", path.c_str(), std::strerror(error));
        return false;
    }
    if (got == kLimit) {
        std::fprintf(stderr, "pidail experiment: '%s' is larger than 4 MiB, the most an experiment config may be\n",
                     path.c_str());
        return false;
    }
    text->resize(got);
    return true;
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
    std::string text;
    if (!read_config(config, &text)) return 1;
    if (out_dir.empty()) {
        const size_t slash = config.find_last_of('/');
        const std::string base = config.substr(slash == std::string::npos ? 0 : slash + 1);
        out_dir = "results/" + base.substr(0, base.rfind(".json"));
    }
    const pidail_status s = pidail_experiment_check(text.c_str(), config.c_str());
    if (s != PIDAIL_OK) return report_failure("experiment", s);
    return run_experiment_file(config, text, out_dir, plots);
}

}  // namespace pidail::cli
