// What every fuzz target in this folder provides. Each fuzz_<name>.cpp
// defines run_input; fuzz_entry.cpp wraps it in LLVMFuzzerTestOneInput for
// every target. libFuzzer drives that, and replay_main.cpp (compiled once per
// target, as replay_<name>) drives both over committed files in every build.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

// Runs one input and returns 0. Only pidail::Error is caught: a crash, a
// sanitizer report or any other exception (std::bad_alloc included, since
// every target sets limits under which no allocation may be that large) is a
// finding.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace pidail::fuzz {

// The target's code on one input, without the catch: returns a short
// description of what the input was accepted as ("5 transitions, 2
// episodes"), or throws pidail::Error when it is rejected.
std::string run_input(const uint8_t* data, size_t size);

}  // namespace pidail::fuzz
