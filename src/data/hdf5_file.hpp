// A read-only view of an HDF5 file through the HDF5 C API, for the Minari and
// D4RL importers: RAII over every hid_t, HDF5's error printing silenced while
// the file is open (and the host's setting restored after), and every HDF5
// failure turned into pidail::Error naming the file and the object. Arrays
// are described before they are read, so callers can check shapes and the
// memory plan first; reads convert to our column types with values checked
// (a float64 beyond the float32 range is an error, never a silent infinity).
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pidail {

// Owns one HDF5 identifier and closes it with the matching H5*close.
class Hdf5Handle {
public:
    using Closer = herr_t (*)(hid_t);

    Hdf5Handle() = default;
    Hdf5Handle(hid_t id, Closer close) : id_(id), close_(close) {}
    Hdf5Handle(Hdf5Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
    Hdf5Handle& operator=(Hdf5Handle&& other) noexcept;
    Hdf5Handle(const Hdf5Handle&) = delete;
    Hdf5Handle& operator=(const Hdf5Handle&) = delete;
    ~Hdf5Handle() { reset(); }

    hid_t get() const { return id_; }
    explicit operator bool() const { return id_ >= 0; }
    void reset();

private:
    hid_t id_ = -1;
    Closer close_ = nullptr;
};

enum class Hdf5NodeKind { missing, group, dataset, other };

// How an array's elements are stored. h5py writes numpy bool as an enum over
// int8 (FALSE = 0, TRUE = 1); it counts as `enumeration`.
enum class Hdf5ValueClass { integer, floating, enumeration, other };

struct Hdf5ArrayInfo {
    std::string name;            // path inside the file, for messages
    std::vector<uint64_t> dims;  // empty for a scalar
    Hdf5ValueClass value_class = Hdf5ValueClass::other;
    size_t element_bytes = 0;  // size of one element in the file
    std::string dtype;         // e.g. "float64", "int8", "bool", "string"
    uint64_t elements = 0;     // product of dims (1 for a scalar)

    // Elements per row: the product of dims[1..] (1 for rank 0 or 1).
    uint64_t row_elements() const;
    bool is_integral() const {
        return value_class == Hdf5ValueClass::integer || value_class == Hdf5ValueClass::enumeration;
    }
};

// HDF5 allows 32 dimensions; no demonstration array needs more than this,
// and the cap keeps every size product small.
constexpr size_t kMaxHdf5Rank = 8;

// The largest chunk, in bytes, of an array that is read. To read any part of
// a chunk HDF5 allocates the whole chunk (inflating a compressed one into
// it), and a file may declare chunks of up to 4 GiB while holding almost
// nothing: the cap bounds what a small hostile file can make HDF5 allocate
// outside the memory plan. Writers' chunks are far smaller (h5py's automatic
// chunks are at most 1 MiB).
constexpr uint64_t kMaxHdf5ChunkBytes = uint64_t{256} << 20;

// Switches HDF5's automatic error printing off on the calling thread for its
// lifetime and then puts back whatever the host had set (HDF5's settings are
// per thread), so pidail never prints and a host using HDF5 itself keeps its
// own error handler.
class Hdf5ErrorPrintingOff {
public:
    Hdf5ErrorPrintingOff();
    ~Hdf5ErrorPrintingOff();
    Hdf5ErrorPrintingOff(const Hdf5ErrorPrintingOff&) = delete;
    Hdf5ErrorPrintingOff& operator=(const Hdf5ErrorPrintingOff&) = delete;

private:
    // The handler is of HDF5's 1.8 form unless a host installed one with the
    // deprecated H5Eset_auto1, which only H5Eget_auto1 can return.
    unsigned saved_is_v2_ = 1;
    H5E_auto2_t saved_v2_ = nullptr;
#ifndef H5_NO_DEPRECATED_SYMBOLS
    H5E_auto1_t saved_v1_ = nullptr;
#endif
    void* saved_data_ = nullptr;
};

class Hdf5File {
public:
    // Opens `path` read-only. A missing file is Error(not_found), an
    // unreadable one Error(io), anything that is not a sound HDF5 file
    // Error(format) with HDF5's own reason.
    explicit Hdf5File(const std::string& path);

    const std::string& path() const { return path_; }

    // What `name` (a path relative to the root) is. External links are not
    // followed: they are Error(format).
    Hdf5NodeKind kind_of(const std::string& name) const;

    // The names of the root group's members, in no particular order.
    std::vector<std::string> root_names() const;

    // Shape and element type of the dataset `name`; Error(format) when it
    // has more than kMaxHdf5Rank dimensions, its sizes overflow or its
    // chunks exceed kMaxHdf5ChunkBytes.
    Hdf5ArrayInfo array_info(const std::string& name) const;

    // Reads the whole array into out[0 .. info.elements), in C order. Numeric
    // element types only (Error(format) naming the dtype otherwise); a value
    // outside the float32 range is Error(format). NaN and infinities are
    // kept, for the caller's own check to report.
    void read_floats(const Hdf5ArrayInfo& info, float* out) const;

    // Visits every element of an integer or enum array as int64, in C order,
    // in bounded blocks: sink(values, index of values[0], count).
    using IntegerSink = std::function<void(const int64_t* values, uint64_t first, uint64_t count)>;
    void visit_integers(const Hdf5ArrayInfo& info, const IntegerSink& sink) const;

    // Reads flags into out[0 .. info.elements): bool, enum and integer arrays
    // must hold 0 or 1; float arrays (D4RL's kitchen terminals) are true
    // where != 0, and NaN is an error.
    void read_flags(const Hdf5ArrayInfo& info, uint8_t* out) const;

    // "'<path>': " — the prefix of every message about this file.
    std::string where() const;
    // "observations[3][1]" for element `index` of `info`.
    static std::string element_name(const Hdf5ArrayInfo& info, uint64_t index);

private:
    Hdf5Handle open_dataset(const std::string& name) const;
    // Error(format) when `dataset` needs a filter (compression) HDF5 lacks.
    void require_filters(const std::string& name, hid_t dataset) const;
    // Error(format) when a chunk of `info` (stored as `dataset`) holds more
    // than kMaxHdf5ChunkBytes.
    void require_small_chunks(const Hdf5ArrayInfo& info, hid_t dataset) const;
    // Reads the rows [first_row, first_row + rows) of `dataset` as `memory_type`.
    void read_rows(const Hdf5ArrayInfo& info, hid_t dataset, hid_t memory_type, uint64_t first_row, uint64_t rows,
                   void* out) const;
    // Calls block(values, first element, count) over the array read as
    // `memory_type` (elements of `element_bytes`), in row blocks aligned to
    // the dataset's chunks so that no compressed chunk is inflated twice.
    void visit_blocks(const Hdf5ArrayInfo& info, hid_t memory_type, size_t element_bytes,
                      const std::function<void(const void*, uint64_t, uint64_t)>& block) const;
    [[noreturn]] void fail_hdf5(const std::string& what) const;

    // First, so that printing is off before the file opens and back on only
    // after file_ has closed it.
    Hdf5ErrorPrintingOff quiet_;
    std::string path_;
    Hdf5Handle file_;
};

}  // namespace pidail
