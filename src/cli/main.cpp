// pidail: the command-line front end of the library. It uses only the public
// C API, as any other host program would.
#include <cstdio>
#include <cstring>

#include "cli/commands.hpp"
#include "pidail/pidail.h"

namespace {

void print_usage(std::FILE* to) {
    std::fputs(
        "usage: pidail <command> [arguments]\n"
        "\n"
        "commands:\n"
        "  demo [--out DIR] [--seeds N] [--quick] [--no-plots]\n"
        "        the main job: inconsistent demonstrations on CartPole and LunarLander, every\n"
        "        pruner after k-means and agglomerative clustering, BC with and without pruning\n"
        "  dataset info FILE        describe a dataset (.npz, Minari or D4RL HDF5)\n"
        "  dataset convert IN OUT   load IN (any supported format) and save it as OUT (.npz)\n"
        "  experiment CONFIG.json [--out DIR] [--no-plots]\n"
        "        compare learning with and without pruning as the config describes\n"
        "        (docs/experiments.md); results, summary and plots in DIR\n"
        "  render ENV_ID [--options S] [--seed S] [--size WxH] [--frames N] [--out DIR]\n"
        "        play an episode of a built-in environment with its expert, one PNG per frame\n"
        "  evaluate ENV_ID [--policy FILE|expert] [--expert-options S] [--options S] [--episodes N] [--seed S]\n"
        "        score a policy file or a built-in expert (a robot's checkpoint=STEPS) over seeded episodes\n"
        "  version                  print the library version\n"
        "  help                     print this text\n",
        to);
}

}  // namespace

namespace pidail::cli {

int report_failure(const std::string& what, int status) {
    std::fprintf(stderr, "pidail %s: %s (%s)\n", what.c_str(), pidail_last_error_message(),
                 pidail_status_string(status));
    return 1;
}

}  // namespace pidail::cli

int main(int argc, char** argv) {
    if (argc < 2) {
        print_usage(stderr);
        return 2;
    }
    const std::string command = argv[1];
    const pidail::cli::Args rest(argv + 2, argv + argc);
    if (command == "demo") return pidail::cli::run_demo(rest);
    if (command == "dataset") return pidail::cli::run_dataset(rest);
    if (command == "render") return pidail::cli::run_render(rest);
    if (command == "experiment") return pidail::cli::run_experiment(rest);
    if (command == "evaluate") return pidail::cli::run_evaluate(rest);
    if (command == "version" || command == "--version") {
        std::printf("pidail %s (ABI %u)\n", pidail_version_string(), pidail_abi_version());
        return 0;
    }
    if (command == "help" || command == "--help" || command == "-h") {
        print_usage(stdout);
        return 0;
    }
    std::fprintf(stderr, "pidail: unknown command '%s'\n\n", command.c_str());
    print_usage(stderr);
    return 2;
}
