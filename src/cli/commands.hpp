// The subcommands of the pidail program. Each returns the process exit code.
#pragma once

#include <string>
#include <vector>

namespace pidail::cli {

using Args = std::vector<std::string>;

int run_demo(const Args& args);
int run_dataset(const Args& args);
int run_render(const Args& args);

// Prints "pidail <what>: <library message>" to stderr and returns 1.
int report_failure(const std::string& what, int status);

}  // namespace pidail::cli
