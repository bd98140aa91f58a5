#include "data/hdf5_checks.hpp"

#include <cmath>

#include "core/checked_math.hpp"
#include "core/error.hpp"

namespace pidail {
namespace {

// The same bound Dataset puts on obs_dim and action_dim.
constexpr uint64_t kMaxWidth = uint64_t{1} << 20;

}  // namespace

int32_t row_width(const Hdf5File& file, const Hdf5ArrayInfo& info) {
    uint64_t width = 1;
    bool fits = true;
    for (size_t i = 1; i < info.dims.size() && fits; ++i) fits = checked_mul(width, info.dims[i], &width);
    if (!fits || width < 1 || width > kMaxWidth) {
        fail(ErrorKind::format, file.where(), info.name, " has shape ", info.describe_dims(),
             "; its rows must hold between 1 and ", kMaxWidth, " values");
    }
    return static_cast<int32_t>(width);
}

void require_finite(const Hdf5File& file, const Hdf5ArrayInfo& info, const float* values) {
    for (uint64_t i = 0; i < info.elements; ++i) {
        const float v = values[i];
        if (!std::isfinite(v)) {
            fail(ErrorKind::format, file.where(), Hdf5File::element_name(info, i), " is ",
                 std::isnan(v) ? "NaN" : (v > 0 ? "+Inf" : "-Inf"), "; values must be finite");
        }
    }
}

void fail_composite_space(const Hdf5File& file, const std::string& name) {
    fail(ErrorKind::unsupported, file.where(), name,
         " is a group, which is how Dict and Tuple spaces are stored; pidail reads flat arrays only: "
         "flatten the space first (e.g. gymnasium.wrappers.FlattenObservation, or "
         "gymnasium.spaces.flatten on each value) and save the dataset again");
}

}  // namespace pidail
