#include "data/hdf5_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <new>

#include "core/checked_math.hpp"
#include "core/error.hpp"
#include "core/file_status.hpp"
#include "data/hdf5_import.hpp"
#include "data/npy.hpp"

namespace pidail {
namespace {

// Elements per block when a read goes through a conversion buffer: large
// enough that HDF5's per-call overhead vanishes, small enough (2 MiB of
// doubles) to stay out of the memory plan's way.
constexpr uint64_t kBlockElements = uint64_t{1} << 18;
// A chunk-aligned block may grow to cover whole chunks, up to this size.
constexpr uint64_t kMaxBlockElements = uint64_t{1} << 24;

constexpr unsigned char kSignature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};

bool file_has_signature(std::FILE* f) {
    // The superblock sits at 0 or, after a user block, at 512, 1024, 2048...
    for (uint64_t offset = 0;; offset = offset == 0 ? 512 : offset * 2) {
        if (offset > static_cast<uint64_t>(std::numeric_limits<long>::max())) return false;
        if (std::fseek(f, static_cast<long>(offset), SEEK_SET) != 0) return false;
        unsigned char magic[sizeof kSignature];
        if (std::fread(magic, 1, sizeof magic, f) != sizeof magic) return false;
        if (std::memcmp(magic, kSignature, sizeof magic) == 0) return true;
    }
}

// The innermost message on this thread's HDF5 error stack (the place where
// HDF5 first noticed the problem, e.g. "truncated file: eof = ..."), which
// is then cleared.
std::string hdf5_reason() {
    // The callback runs inside HDF5's C code (holding its global lock), so it
    // only records a pointer; the string is built after H5Ewalk2 returns and
    // before the stack is cleared, while the description is still alive.
    const char* innermost = nullptr;
    auto walk = [](unsigned n, const H5E_error2_t* err, void* data) -> herr_t {
        if (n == 0) *static_cast<const char**>(data) = err->desc;
        return 0;
    };
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, walk, &innermost);
    std::string reason = innermost != nullptr ? innermost : "";
    H5Eclear2(H5E_DEFAULT);
    return reason.empty() ? "unknown HDF5 error" : reason;
}

std::string member_name(hid_t type, unsigned index) {
    char* raw = H5Tget_member_name(type, index);
    if (raw == nullptr) return std::string();
    std::string name(raw);
    H5free_memory(raw);
    return name;
}

// numpy's name for an HDF5 element type, for messages.
std::string describe_type(hid_t type, Hdf5ValueClass* value_class) {
    const size_t bits = H5Tget_size(type) * 8;
    *value_class = Hdf5ValueClass::other;
    switch (H5Tget_class(type)) {
        case H5T_INTEGER:
            *value_class = Hdf5ValueClass::integer;
            return (H5Tget_sign(type) == H5T_SGN_NONE ? "uint" : "int") + std::to_string(bits);
        case H5T_FLOAT: *value_class = Hdf5ValueClass::floating; return "float" + std::to_string(bits);
        case H5T_ENUM: {
            Hdf5Handle base(H5Tget_super(type), H5Tclose);
            if (!base || H5Tget_class(base.get()) != H5T_INTEGER) return "enum";
            *value_class = Hdf5ValueClass::enumeration;
            if (H5Tget_nmembers(type) == 2 && member_name(type, 0) == "FALSE" && member_name(type, 1) == "TRUE") {
                return "bool";
            }
            return "enum of int" + std::to_string(bits);
        }
        case H5T_STRING: return "string";
        case H5T_COMPOUND: return "compound (structured or complex)";
        case H5T_OPAQUE: return "opaque";
        case H5T_VLEN: return "variable-length";
        case H5T_ARRAY: return "array";
        case H5T_REFERENCE: return "reference";
        case H5T_BITFIELD: return "bitfield";
        default: return "unknown";
    }
}

}  // namespace

Hdf5Handle& Hdf5Handle::operator=(Hdf5Handle&& other) noexcept {
    if (this != &other) {
        reset();
        id_ = other.id_;
        close_ = other.close_;
        other.id_ = -1;
    }
    return *this;
}

void Hdf5Handle::reset() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = -1;
}

uint64_t Hdf5ArrayInfo::row_elements() const {
    uint64_t n = 1;
    for (size_t i = 1; i < dims.size(); ++i) n *= dims[i];  // bounded by `elements`, checked
    return n;
}

Hdf5ErrorPrintingOff::Hdf5ErrorPrintingOff() {
    // As HDF5's own H5E_BEGIN_TRY does: ask which form of handler is set,
    // since each form can only be read back by its own getter.
    if (H5Eauto_is_v2(H5E_DEFAULT, &saved_is_v2_) < 0) saved_is_v2_ = 1;
#ifndef H5_NO_DEPRECATED_SYMBOLS
    if (!saved_is_v2_) {
        if (H5Eget_auto1(&saved_v1_, &saved_data_) < 0) saved_v1_ = nullptr;
        H5Eset_auto1(nullptr, nullptr);
        return;
    }
#endif
    if (H5Eget_auto2(H5E_DEFAULT, &saved_v2_, &saved_data_) < 0) saved_v2_ = nullptr;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

Hdf5ErrorPrintingOff::~Hdf5ErrorPrintingOff() {
#ifndef H5_NO_DEPRECATED_SYMBOLS
    if (!saved_is_v2_) {
        H5Eset_auto1(saved_v1_, saved_data_);
        return;
    }
#endif
    H5Eset_auto2(H5E_DEFAULT, saved_v2_, saved_data_);
}

// Declared in hdf5_import.hpp: the signature is looked for here, without
// HDF5, so that probing any file is cheap and never throws.
bool is_hdf5_file(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) return false;
    const bool found = file_has_signature(f);
    std::fclose(f);
    return found;
}

Hdf5File::Hdf5File(const std::string& path) : path_(path) {
    if (existing_path_kind(path) == PathKind::directory)
        fail(ErrorKind::format, "'", path, "' is a folder, not an HDF5 file");
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) fail(ErrorKind::io, "cannot read '", path, "': ", std::strerror(errno));
    const bool signed_file = file_has_signature(f);
    std::fclose(f);
    if (!signed_file) {
        fail(ErrorKind::format, "'", path, "' is not an HDF5 file (no HDF5 signature at offset 0, 512, 1024, ...)");
    }
    file_ = Hdf5Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file_) {
        fail(ErrorKind::format, "'", path, "' is not a readable HDF5 file: ", hdf5_reason());
    }
}

std::string Hdf5File::where() const {
    return "'" + path_ + "': ";
}

void Hdf5File::fail_hdf5(const std::string& what) const {
    fail(ErrorKind::format, where(), what, ": ", hdf5_reason());
}

Hdf5NodeKind Hdf5File::kind_of(const std::string& name) const {
    // H5Lexists fails, rather than answering no, when an intermediate group
    // is missing, so each prefix of the path is asked in turn.
    for (size_t slash = name.find('/');; slash = name.find('/', slash + 1)) {
        const std::string prefix = name.substr(0, slash);
        const htri_t exists = H5Lexists(file_.get(), prefix.c_str(), H5P_DEFAULT);
        if (exists < 0) fail_hdf5("cannot look up '" + prefix + "'");
        if (exists == 0) return Hdf5NodeKind::missing;
        if (slash == std::string::npos) break;
    }
    H5L_info_t link{};
    if (H5Lget_info(file_.get(), name.c_str(), &link, H5P_DEFAULT) < 0) {
        fail_hdf5("cannot read the link '" + name + "'");
    }
    if (link.type != H5L_TYPE_HARD && link.type != H5L_TYPE_SOFT) {
        fail(ErrorKind::format, where(), "'", name, "' is an external or user-defined link; it is not followed");
    }
    const htri_t target = H5Oexists_by_name(file_.get(), name.c_str(), H5P_DEFAULT);
    if (target < 0) fail_hdf5("cannot look up '" + name + "'");
    if (target == 0) return Hdf5NodeKind::missing;  // a dangling soft link
    Hdf5Handle object(H5Oopen(file_.get(), name.c_str(), H5P_DEFAULT), H5Oclose);
    if (!object) fail_hdf5("cannot open '" + name + "'");
    switch (H5Iget_type(object.get())) {
        case H5I_GROUP: return Hdf5NodeKind::group;
        case H5I_DATASET: return Hdf5NodeKind::dataset;
        default: return Hdf5NodeKind::other;
    }
}

std::vector<std::string> Hdf5File::root_names() const {
    struct Collected {
        std::vector<std::string> names;
        bool out_of_memory = false;
    } collected;
    // The callback runs inside HDF5's C code, so nothing may be thrown
    // through it; a failed allocation stops the iteration and is rethrown.
    auto add = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
        auto* c = static_cast<Collected*>(data);
        try {
            c->names.emplace_back(name);
        } catch (const std::bad_alloc&) {
            c->out_of_memory = true;
            return -1;
        }
        return 0;
    };
    const herr_t status = H5Literate(file_.get(), H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, add, &collected);
    if (collected.out_of_memory) {
        H5Eclear2(H5E_DEFAULT);
        throw std::bad_alloc();
    }
    if (status < 0) fail_hdf5("cannot list the root group");
    return std::move(collected.names);
}

Hdf5Handle Hdf5File::open_dataset(const std::string& name) const {
    Hdf5Handle dataset(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!dataset) fail_hdf5("cannot open the dataset '" + name + "'");
    return dataset;
}

void Hdf5File::require_filters(const std::string& name, hid_t dataset) const {
    // A missing filter would only surface at the first read, as a message
    // about HDF5's plugin folder; name the filter up front instead.
    const Hdf5Handle create(H5Dget_create_plist(dataset), H5Pclose);
    if (!create) fail_hdf5("cannot read the storage properties of '" + name + "'");
    const int count = H5Pget_nfilters(create.get());
    for (int i = 0; i < count; ++i) {
        unsigned flags = 0;
        size_t values = 0;
        char filter_name[64] = {};
        unsigned config = 0;
        const H5Z_filter_t id = H5Pget_filter2(create.get(), static_cast<unsigned>(i), &flags, &values, nullptr,
                                               sizeof filter_name, filter_name, &config);
        if (id < 0) fail_hdf5("cannot read the filters of '" + name + "'");
        if (H5Zfilter_avail(id) <= 0) {
            H5Eclear2(H5E_DEFAULT);
            fail(ErrorKind::format, where(), name, " is stored with the HDF5 filter '", filter_name, "' (id ", id,
                 "), which this HDF5 library does not have; save the file again with gzip compression");
        }
    }
}

Hdf5ArrayInfo Hdf5File::array_info(const std::string& name) const {
    Hdf5ArrayInfo info;
    info.name = name;
    const Hdf5Handle dataset = open_dataset(name);
    const Hdf5Handle space(H5Dget_space(dataset.get()), H5Sclose);
    if (!space) fail_hdf5("cannot read the shape of '" + name + "'");
    const H5S_class_t space_class = H5Sget_simple_extent_type(space.get());
    if (space_class == H5S_NULL) fail(ErrorKind::format, where(), name, " is an empty (null) dataspace");
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) fail_hdf5("cannot read the rank of '" + name + "'");
    if (static_cast<size_t>(rank) > kMaxHdf5Rank) {
        fail(ErrorKind::format, where(), name, " has ", rank, " dimensions; at most ", kMaxHdf5Rank, " are read");
    }
    hsize_t dims[kMaxHdf5Rank] = {};
    if (rank > 0 && H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0) {
        fail_hdf5("cannot read the shape of '" + name + "'");
    }
    info.elements = 1;
    for (int i = 0; i < rank; ++i) {
        info.dims.push_back(dims[i]);
        if (!checked_mul(info.elements, dims[i], &info.elements)) {
            fail(ErrorKind::format, where(), name, " has shape ", describe_shape(info.dims),
                 ", whose element count overflows");
        }
    }
    require_filters(name, dataset.get());
    const Hdf5Handle type(H5Dget_type(dataset.get()), H5Tclose);
    if (!type) fail_hdf5("cannot read the element type of '" + name + "'");
    info.element_bytes = H5Tget_size(type.get());
    info.dtype = describe_type(type.get(), &info.value_class);
    // A corrupt type message can claim numbers hundreds of kilobytes wide;
    // libhdf5 then overruns its buffers while converting them (found by
    // fuzzing), so such types are refused before any read.
    if (info.value_class != Hdf5ValueClass::other && (info.element_bytes == 0 || info.element_bytes > 8)) {
        fail(ErrorKind::format, where(), name, " has ", info.element_bytes, "-byte ", info.dtype,
             " elements; numbers of 1 to 8 bytes are read");
    }
    uint64_t bytes = 0;
    if (!checked_mul(info.elements, info.element_bytes, &bytes)) {
        fail(ErrorKind::format, where(), name, " has shape ", describe_shape(info.dims), " of ", info.dtype,
             ", whose byte count overflows");
    }
    require_small_chunks(info, dataset.get());
    return info;
}

void Hdf5File::require_small_chunks(const Hdf5ArrayInfo& info, hid_t dataset) const {
    const Hdf5Handle create(H5Dget_create_plist(dataset), H5Pclose);
    if (!create) fail_hdf5("cannot read the storage properties of '" + info.name + "'");
    const H5D_layout_t layout = H5Pget_layout(create.get());
    if (layout < 0) fail_hdf5("cannot read the storage layout of '" + info.name + "'");
    if (layout != H5D_CHUNKED) return;
    hsize_t chunk[kMaxHdf5Rank] = {};
    const int rank = H5Pget_chunk(create.get(), static_cast<int>(kMaxHdf5Rank), chunk);
    if (rank < 0) fail_hdf5("cannot read the chunk shape of '" + info.name + "'");
    // A chunk rank that disagrees with the dataspace makes libhdf5 allocate
    // without bound while reading (found by fuzzing): refuse it first.
    if (static_cast<size_t>(rank) != info.dims.size()) {
        fail(ErrorKind::format, where(), info.name, " has ", info.dims.size(), " dimensions but chunks of ", rank);
    }
    std::vector<uint64_t> chunk_dims(chunk, chunk + std::min<size_t>(static_cast<size_t>(rank), kMaxHdf5Rank));
    uint64_t bytes = info.element_bytes;
    bool fits = true;
    for (const uint64_t d : chunk_dims) fits = fits && checked_mul(bytes, d, &bytes);
    if (!fits || bytes > kMaxHdf5ChunkBytes) {
        fail(ErrorKind::format, where(), info.name, " is stored in chunks of shape ", describe_shape(chunk_dims),
             " of ", info.dtype, " (", fits ? std::to_string(bytes) : std::string("an overflowing number of"),
             " bytes each); pidail reads chunks of at most ", kMaxHdf5ChunkBytes, " bytes (", kMaxHdf5ChunkBytes >> 20,
             " MiB), because HDF5 allocates a whole chunk to read any part of it");
    }
}

std::string Hdf5File::element_name(const Hdf5ArrayInfo& info, uint64_t index) {
    std::string indices;
    for (size_t i = info.dims.size(); i-- > 0;) {
        const uint64_t extent = info.dims[i] == 0 ? 1 : info.dims[i];
        indices = "[" + std::to_string(index % extent) + "]" + indices;
        index /= extent;
    }
    return info.name + indices;
}

void Hdf5File::read_rows(const Hdf5ArrayInfo& info, hid_t dataset, hid_t memory_type, uint64_t first_row, uint64_t rows,
                         void* out) const {
    if (info.dims.empty()) {
        if (H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0) {
            fail_hdf5("cannot read '" + info.name + "'");
        }
        return;
    }
    const int rank = static_cast<int>(info.dims.size());
    hsize_t start[kMaxHdf5Rank] = {};
    hsize_t count[kMaxHdf5Rank] = {};
    start[0] = first_row;
    count[0] = rows;
    for (int i = 1; i < rank; ++i) count[i] = info.dims[static_cast<size_t>(i)];
    const Hdf5Handle file_space(H5Dget_space(dataset), H5Sclose);
    if (!file_space || H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0) {
        fail_hdf5("cannot select rows of '" + info.name + "'");
    }
    const Hdf5Handle memory_space(H5Screate_simple(rank, count, nullptr), H5Sclose);
    if (!memory_space) fail_hdf5("cannot describe a block of '" + info.name + "'");
    if (H5Dread(dataset, memory_type, memory_space.get(), file_space.get(), H5P_DEFAULT, out) < 0) {
        fail_hdf5("cannot read rows " + std::to_string(first_row) + " to " + std::to_string(first_row + rows - 1) +
                  " of '" + info.name + "'");
    }
}

void Hdf5File::visit_blocks(const Hdf5ArrayInfo& info, hid_t memory_type, size_t element_bytes,
                            const std::function<void(const void*, uint64_t, uint64_t)>& block) const {
    if (info.elements == 0) return;
    const Hdf5Handle dataset = open_dataset(info.name);
    const uint64_t total_rows = info.dims.empty() ? 1 : info.dims[0];
    const uint64_t row = info.row_elements();
    uint64_t block_rows = std::max<uint64_t>(1, kBlockElements / row);
    // Reading part of a compressed chunk inflates the whole chunk, so blocks
    // cover whole chunks along the rows when that stays affordable.
    const Hdf5Handle create(H5Dget_create_plist(dataset.get()), H5Pclose);
    if (create && H5Pget_layout(create.get()) == H5D_CHUNKED && !info.dims.empty()) {
        hsize_t chunk[kMaxHdf5Rank] = {};
        if (H5Pget_chunk(create.get(), static_cast<int>(kMaxHdf5Rank), chunk) > 0 && chunk[0] > 0) {
            const uint64_t aligned = (block_rows + chunk[0] - 1) / chunk[0] * chunk[0];
            if (aligned <= kMaxBlockElements / row) block_rows = aligned;
        }
    }
    H5Eclear2(H5E_DEFAULT);
    block_rows = std::min(block_rows, total_rows);
    std::vector<unsigned char> buffer(block_rows * row * element_bytes);
    for (uint64_t first = 0; first < total_rows; first += block_rows) {
        const uint64_t rows = std::min(block_rows, total_rows - first);
        read_rows(info, dataset.get(), memory_type, first, rows, buffer.data());
        block(buffer.data(), first * row, rows * row);
    }
}

void Hdf5File::read_floats(const Hdf5ArrayInfo& info, float* out) const {
    if (info.value_class == Hdf5ValueClass::other) {
        fail(ErrorKind::format, where(), info.name, " has dtype ", info.dtype, "; expected numbers");
    }
    if (info.value_class == Hdf5ValueClass::floating && info.element_bytes > sizeof(float)) {
        // HDF5 would turn an out-of-range double into an infinity; convert
        // here instead, so such a value is reported as what it is.
        visit_blocks(info, H5T_NATIVE_DOUBLE, sizeof(double), [&](const void* raw, uint64_t first, uint64_t n) {
            const auto* values = static_cast<const double*>(raw);
            for (uint64_t i = 0; i < n; ++i) {
                const double v = values[i];
                if (std::isfinite(v) && std::fabs(v) > static_cast<double>(std::numeric_limits<float>::max())) {
                    fail(ErrorKind::format, where(), element_name(info, first + i), " is ", v,
                         ", outside the float32 range");
                }
                out[first + i] = static_cast<float>(v);
            }
        });
        return;
    }
    // Every other numeric type fits a float without overflow: one read,
    // straight into the column.
    if (info.elements == 0) return;
    const Hdf5Handle dataset = open_dataset(info.name);
    if (H5Dread(dataset.get(), H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0) {
        fail_hdf5("cannot read '" + info.name + "'");
    }
}

void Hdf5File::visit_integers(const Hdf5ArrayInfo& info, const IntegerSink& sink) const {
    if (!info.is_integral()) {
        fail(ErrorKind::format, where(), info.name, " has dtype ", info.dtype, "; expected integers");
    }
    visit_blocks(info, H5T_NATIVE_INT64, sizeof(int64_t), [&](const void* raw, uint64_t first, uint64_t n) {
        sink(static_cast<const int64_t*>(raw), first, n);
    });
}

void Hdf5File::read_flags(const Hdf5ArrayInfo& info, uint8_t* out) const {
    if (info.is_integral()) {
        visit_integers(info, [&](const int64_t* values, uint64_t first, uint64_t n) {
            for (uint64_t i = 0; i < n; ++i) {
                if (values[i] != 0 && values[i] != 1) {
                    fail(ErrorKind::format, where(), element_name(info, first + i), " is ", values[i],
                         "; a flag must be 0 or 1");
                }
                out[first + i] = static_cast<uint8_t>(values[i]);
            }
        });
        return;
    }
    if (info.value_class != Hdf5ValueClass::floating) {
        fail(ErrorKind::format, where(), info.name, " has dtype ", info.dtype, "; expected bool flags");
    }
    visit_blocks(info, H5T_NATIVE_DOUBLE, sizeof(double), [&](const void* raw, uint64_t first, uint64_t n) {
        const auto* values = static_cast<const double*>(raw);
        for (uint64_t i = 0; i < n; ++i) {
            if (std::isnan(values[i])) {
                fail(ErrorKind::format, where(), element_name(info, first + i), " is NaN; a flag must be a number");
            }
            out[first + i] = values[i] != 0.0 ? 1 : 0;
        }
    });
}

}  // namespace pidail
