#include "data/hdf5_checks.hpp"

#include <algorithm>
#include <cmath>

#include "core/checked_math.hpp"
#include "data/dataset.hpp"
#include "data/npy.hpp"

namespace pidail {

std::optional<Hdf5ArrayInfo> find_array(const Hdf5File& file, const std::string& name, bool space_value) {
    switch (file.kind_of(name)) {
        case Hdf5NodeKind::dataset: return file.array_info(name);
        case Hdf5NodeKind::missing: return std::nullopt;
        case Hdf5NodeKind::group:
            if (space_value) fail_composite_space(file, name);
            fail(ErrorKind::format, file.where(), name, " is a group; expected a dataset");
        case Hdf5NodeKind::other: break;
    }
    fail(ErrorKind::format, file.where(), name, " is neither a dataset nor a group");
}

void expect_rows(const Hdf5File& file, const Hdf5ArrayInfo& info, uint64_t rows, const std::string& expected) {
    if (info.dims.empty() || info.dims[0] != rows) {
        fail(ErrorKind::format, file.where(), info.name, " has ",
             info.dims.empty() ? std::string("no rows (a scalar)") : std::to_string(info.dims[0]) + " rows", expected);
    }
}

void require_numeric(const Hdf5File& file, std::initializer_list<const Hdf5ArrayInfo*> arrays) {
    for (const Hdf5ArrayInfo* info : arrays) {
        if (info->value_class == Hdf5ValueClass::other) {
            fail(ErrorKind::unsupported, file.where(), info->name, " has dtype ", info->dtype,
                 "; only numeric arrays (integers, floats, bools) are read: strings such as Text spaces, "
                 "JPEG-encoded images and compound types are not");
        }
    }
}

int32_t row_width(const Hdf5File& file, const Hdf5ArrayInfo& info) {
    uint64_t width = 1;
    bool fits = true;
    for (size_t i = 1; i < info.dims.size() && fits; ++i) fits = checked_mul(width, info.dims[i], &width);
    if (!fits || width < 1 || width > static_cast<uint64_t>(kMaxDatasetDim)) {
        fail(ErrorKind::format, file.where(), info.name, " has shape ", describe_shape(info.dims),
             "; its rows must hold between 1 and ", kMaxDatasetDim, " values");
    }
    return static_cast<int32_t>(width);
}

int32_t read_uncounted_actions(const Hdf5File& file, const Hdf5ArrayInfo& info, const std::string& missing_space,
                               int32_t* out) {
    int64_t largest = 0;
    file.visit_integers(info, [&](const int64_t* values, uint64_t first, uint64_t n) {
        for (uint64_t i = 0; i < n; ++i) {
            if (values[i] < 0 || values[i] >= kMaxDatasetDim) {
                fail(ErrorKind::format, file.where(), Hdf5File::element_name(info, first + i), " is ", values[i], "; ",
                     missing_space, "discrete actions must lie in [0, ", kMaxDatasetDim, ")");
            }
            largest = std::max(largest, values[i]);
            if (out != nullptr) out[first + i] = static_cast<int32_t>(values[i]);
        }
    });
    return static_cast<int32_t>(largest + 1);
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
