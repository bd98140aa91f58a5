// Checks the Minari and D4RL importers share, phrased in the file's own terms
// (the HDF5 key and the element's indices), so that a bad value is reported
// where the user can find it rather than at its position in our columns.
#pragma once

#include <cstdint>

#include "data/hdf5_file.hpp"

namespace pidail {

// Elements per row of `info` as an observation or action width: the product
// of its trailing dimensions (1 for a 1-D array), which must lie in
// [1, 1048576]; Error(format) otherwise.
int32_t row_width(const Hdf5File& file, const Hdf5ArrayInfo& info);

// Error(format) naming the first NaN or infinite element of `values`, which
// holds all of `info`'s elements.
void require_finite(const Hdf5File& file, const Hdf5ArrayInfo& info, const float* values);

// Error(unsupported) for an observation or action stored as a group, which
// is how h5py writers store Dict and Tuple spaces.
[[noreturn]] void fail_composite_space(const Hdf5File& file, const std::string& name);

}  // namespace pidail
