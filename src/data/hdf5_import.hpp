// Importers for the two HDF5 layouts the field publishes demonstrations in:
// Minari (one group per episode, T+1 observations) and D4RL (flat arrays
// split into episodes by terminals and timeouts). docs/formats.md describes
// the keys read and the rules applied.
#pragma once

#include <string>

#include "data/dataset.hpp"
#include "data/load_options.hpp"

namespace pidail {

// Whether `path` is an HDF5 file (by its signature, honouring user blocks).
bool is_hdf5_file(const std::string& path);

// Whether an HDF5 file has Minari's layout (root groups named episode_<i>).
bool hdf5_has_minari_layout(const std::string& path);

// `path` is a Minari main_data.hdf5, or a Minari dataset folder holding
// data/main_data.hdf5 (or main_data.hdf5). metadata.json beside the HDF5 file,
// when present, gives the action space.
Dataset load_minari(const std::string& path, const LoadOptions& options);

// `path` is a D4RL HDF5 file.
Dataset load_d4rl(const std::string& path, const LoadOptions& options);

}  // namespace pidail
