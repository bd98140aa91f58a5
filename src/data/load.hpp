// Loading a dataset from any supported file: picks the reader by the file's
// contents (or the caller's explicit choice).
#pragma once

#include <string>

#include "data/dataset.hpp"
#include "data/load_options.hpp"

namespace pidail {

// Detects the format of `path` when options.format is automatic: a folder
// is a Minari dataset, a ZIP archive an .npz, an HDF5 file Minari when it
// has episode groups and D4RL otherwise.
FileFormat detect_format(const std::string& path);

Dataset load_dataset(const std::string& path, const LoadOptions& options);

}  // namespace pidail
