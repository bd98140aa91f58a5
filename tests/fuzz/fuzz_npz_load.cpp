// libFuzzer target: the .npz dataset loader on arbitrary bytes.
//
// Every input must either load or be rejected with pidail::Error. Anything
// else -- a crash, a sanitizer report, another exception (std::bad_alloc
// included: under the memory limit below no allocation may be that large) --
// is a finding, so only pidail::Error is caught.
//
// Built with -fsanitize=fuzzer by tests/fuzz/CMakeLists.txt when PIDAIL_FUZZ
// is ON (clang); in every build the same entry point also runs the committed
// corpus through replay_npz_load (replay_main.cpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "data/npz.hpp"
#include "fuzz_options.hpp"
#include "fuzz_target.hpp"

std::string pidail::fuzz::run_input(const uint8_t* data, size_t size) {
    const Dataset ds = load_npz_from_memory(data, size, fuzz_load_options(FileFormat::npz));
    return std::to_string(ds.size()) + " transitions, " + std::to_string(ds.episode_count()) + " episodes";
}
