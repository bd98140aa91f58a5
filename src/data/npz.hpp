// pidail's .npz dataset layout (docs/formats.md): one .npy member per column
// plus two scalar members, format_version and action_count.
#pragma once

#include <cstddef>
#include <string>

#include "data/dataset.hpp"
#include "data/load_options.hpp"

namespace pidail {

// The layout version written into `format_version` and the only one read.
constexpr int kNpzFormatVersion = 1;

// Writes `ds` to `path` atomically (uncompressed members, as np.savez).
void save_npz(const Dataset& ds, const std::string& path);

// Reads a dataset from an .npz file; bad contents are Error(format), a missing
// file Error(not_found), arrays beyond the memory limit Error(out_of_memory).
Dataset load_npz(const std::string& path, const LoadOptions& options);

// The same from bytes in memory (the fuzz target's entry).
Dataset load_npz_from_memory(const void* data, size_t size, const LoadOptions& options);

}  // namespace pidail
