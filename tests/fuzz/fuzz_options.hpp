// The load options the dataset fuzz targets and their corpus checks share.
#pragma once

#include <cstdint>

#include "data/load_options.hpp"

namespace pidail {

// 64 MiB: far above any committed seed, and low enough that the fuzzer does
// not spend its time (and its RSS limit) on large but legal datasets.
constexpr uint64_t kFuzzMemoryLimit = uint64_t{64} << 20;

inline LoadOptions fuzz_load_options(FileFormat format) {
    LoadOptions options;
    options.format = format;
    options.memory_limit = kFuzzMemoryLimit;
    return options;
}

}  // namespace pidail
