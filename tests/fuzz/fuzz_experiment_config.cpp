// libFuzzer target: an experiment configuration on arbitrary bytes -- the
// bounded JSON reader (size, nesting, numbers out of range), every field's
// type and range check, the names, and the resolved configuration written
// back as JSON, which must parse to the same configuration.
//
// All of it is pidail's own code, so every input must parse or be rejected
// with pidail::Error; nothing else is caught. In every build the committed
// seeds run through replay_experiment_config (replay_main.cpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "experiment/config.hpp"
#include "fuzz_target.hpp"

std::string pidail::fuzz::run_input(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const ExperimentConfig c = parse_experiment_config(text, "config.json");
    const std::string written = experiment_config_json(c);
    if (experiment_config_json(parse_experiment_config(written, "written")) != written) {
        fail(ErrorKind::internal, "the written configuration does not read back as itself");
    }
    return std::to_string(c.seeds.size()) + " seeds, " + std::to_string(c.clusterers.size()) + " clusterers, " +
           std::to_string(c.pruners.size()) + " pruners";
}
