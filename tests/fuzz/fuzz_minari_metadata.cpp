// libFuzzer target: a Minari data/metadata.json on arbitrary bytes -- the
// pre-pass that turns Python's Infinity/-Infinity/NaN into null
// (python_json), the JSON parse, and the parse of the double-encoded
// observation and action spaces (minari_metadata).
//
// This is pidail's own code from end to end, so every input must either
// parse or be rejected with pidail::Error; nothing else is caught.
//
// Built with -fsanitize=fuzzer by tests/fuzz/CMakeLists.txt when PIDAIL_FUZZ
// is ON (clang); in every build the committed seeds run through
// replay_minari_metadata (replay_main.cpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "data/minari_metadata.hpp"
#include "fuzz_target.hpp"

namespace {

std::string describe(const pidail::MinariSpace& space) {
    if (space.absent) return "absent";
    std::string s = space.type;
    if (space.type == "Discrete") {
        s += "(n=" + std::to_string(space.n) + ", start=" + std::to_string(space.start) + ")";
    } else if (!space.shape.empty()) {
        s += "(";
        for (size_t i = 0; i < space.shape.size(); ++i) s += (i ? ", " : "") + std::to_string(space.shape[i]);
        s += ")";
    }
    return s;
}

}  // namespace

std::string pidail::fuzz::run_input(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const MinariMetadata meta = parse_minari_metadata(text, "metadata.json");
    return "data_format '" + meta.data_format + "', observations " + describe(meta.observation_space) + ", actions " +
           describe(meta.action_space);
}
