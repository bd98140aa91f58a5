// The subcommands of the pidail program. Each returns the process exit code.
#pragma once

#include <string>
#include <vector>

namespace pidail::cli {

using Args = std::vector<std::string>;

int run_demo(const Args& args);
int run_dataset(const Args& args);
int run_render(const Args& args);
int run_experiment(const Args& args);
int run_evaluate(const Args& args);

// Runs an experiment from its JSON text into out_dir with a progress bar
// (Ctrl-C stops cleanly), prints the summary and draws the plots.
int run_experiment_file(const std::string& config_path, const std::string& text, const std::string& out_dir,
                        bool plots);

// Prints "pidail <what>: <library message>" to stderr and returns 1.
int report_failure(const std::string& what, int status);

}  // namespace pidail::cli
