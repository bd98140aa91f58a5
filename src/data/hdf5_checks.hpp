// Checks the Minari and D4RL importers share, phrased in the file's own terms
// (the HDF5 key and the element's indices), so that a bad value is reported
// where the user can find it rather than at its position in our columns.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>

#include "core/error.hpp"
#include "data/hdf5_file.hpp"

namespace pidail {

// The dataset `name`, or nothing when there is none (the caller knows why it
// is needed and says so). A group there is Error(unsupported) when
// `space_value` (an observation or action: a Dict or Tuple space) and
// Error(format) otherwise; any other kind of object is Error(format).
std::optional<Hdf5ArrayInfo> find_array(const Hdf5File& file, const std::string& name, bool space_value);

// Error(format) unless `info` has `rows` rows; the message is
// "<name> has <n> rows<expected>", so `expected` says what the count should
// have been and why.
void expect_rows(const Hdf5File& file, const Hdf5ArrayInfo& info, uint64_t rows, const std::string& expected);

// Error(unsupported) naming the first of `arrays` whose elements are not
// numbers (strings, compound or opaque types): the file is valid, but pidail
// has no column for such values.
void require_numeric(const Hdf5File& file, std::initializer_list<const Hdf5ArrayInfo*> arrays);

// Elements per row of `info` as an observation or action width: the product
// of its trailing dimensions (1 for a 1-D array), which must lie in
// [1, kMaxDatasetDim]; Error(format) otherwise.
int32_t row_width(const Hdf5File& file, const Hdf5ArrayInfo& info);

// Reads the integer actions of `info` when no action space gives their
// count: each must lie in [0, kMaxDatasetDim) (Error(format) naming the
// element otherwise; `missing_space` says, in the message, why no count was
// known). Stores them in out[0 .. info.elements) unless `out` is null, and
// returns the number of actions they need: the largest + 1.
int32_t read_uncounted_actions(const Hdf5File& file, const Hdf5ArrayInfo& info, const std::string& missing_space,
                               int32_t* out);

// Error(format) naming the first NaN or infinite element of `values`, which
// holds all of `info`'s elements.
void require_finite(const Hdf5File& file, const Hdf5ArrayInfo& info, const float* values);

// Error(unsupported) for an observation or action stored as a group, which
// is how h5py writers store Dict and Tuple spaces.
[[noreturn]] void fail_composite_space(const Hdf5File& file, const std::string& name);

// Runs `build` (a Dataset constructor or add_episode), which reports a bad
// value as Error(format) in terms of our columns, and puts the file and
// `context` (e.g. "episode_3: ") in front of such a message so that it says
// where the value came from. Other errors pass unchanged.
template <class Build>
auto with_file_context(const Hdf5File& file, const std::string& context, const Build& build) -> decltype(build()) {
    try {
        return build();
    } catch (const Error& err) {
        if (err.kind() != ErrorKind::format) throw;
        fail(ErrorKind::format, file.where(), context, err.what());
    }
}

}  // namespace pidail
