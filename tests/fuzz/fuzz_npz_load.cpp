// libFuzzer target: the .npz dataset loader on arbitrary bytes.
//
// Every input must either load or be rejected with pidail::Error. Anything
// else -- a crash, a sanitizer report, another exception (std::bad_alloc
// included: under the memory limit below no allocation may be that large) --
// is a finding, so only pidail::Error is caught.
//
// Built with -fsanitize=fuzzer by tests/fuzz/CMakeLists.txt when PIDAIL_FUZZ
// is ON (clang); in every build the same entry point also runs the committed
// corpus through replay_npz_corpus (replay_main.cpp).
#include <cstddef>
#include <cstdint>

#include "core/error.hpp"
#include "data/npz.hpp"
#include "fuzz_options.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const pidail::Dataset ds = pidail::load_npz_from_memory(data, size, pidail::fuzz_load_options());
        // Touch the result so a loaded dataset is really walked once.
        volatile int64_t sink = ds.size() + ds.episode_count();
        (void)sink;
    } catch (const pidail::Error&) {
        // A clean rejection.
    }
    return 0;
}
