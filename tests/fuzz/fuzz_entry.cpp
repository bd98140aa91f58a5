// libFuzzer's entry point, the same for every target: run the target's
// run_input() and treat pidail::Error as a clean rejection. Anything else
// (a crash, a sanitizer report, another exception) is a finding.
#include "core/error.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        // Keep the description alive so the work behind it is not optimised away.
        const std::string accepted = pidail::fuzz::run_input(data, size);
        volatile size_t sink = accepted.size();
        static_cast<void>(sink);
    } catch (const pidail::Error&) {
        // A clean rejection.
    }
    return 0;
}
