// The NumPy .npy array header (format versions 1.0, 2.0 and 3.0): parsing it
// from untrusted bytes with every size checked, writing it the way numpy does,
// and converting the raw element bytes that follow into our column types.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pidail {

// The element type of an array: numpy's kind letter and item size.
struct NpyDType {
    char kind = 'f';  // 'b' bool, 'i' signed, 'u' unsigned, 'f' float
    int size = 4;     // bytes per element
    bool big_endian = false;

    std::string descr() const;  // e.g. "<f4", "|b1"
};

struct NpyHeader {
    NpyDType dtype;
    bool fortran_order = false;
    std::vector<uint64_t> shape;  // empty for a scalar
    size_t header_bytes = 0;      // magic + version + length field + header text
    uint64_t element_count = 1;   // product of shape (1 for a scalar)
    uint64_t data_bytes = 0;      // element_count * dtype.size
};

// numpy refuses to read headers longer than this; so do we.
constexpr size_t kMaxNpyHeaderText = 10000;
// Bytes to read first: enough for the magic, version and longest length field.
constexpr size_t kNpyPreambleBytes = 12;

// How many header bytes follow the preamble, from the first
// kNpyPreambleBytes bytes (or fewer, for a short file). Throws
// Error(format) naming `key` when the magic, version or length is wrong.
size_t npy_header_total_bytes(const uint8_t* preamble, size_t available, const std::string& key);

// Parses the whole header (`bytes` holds at least npy_header_total_bytes()).
// Throws Error(format) naming `key` for anything numpy would not have written:
// an unknown or structured dtype, object arrays, a shape whose byte count
// overflows.
NpyHeader parse_npy_header(const uint8_t* bytes, size_t size, const std::string& key);

// A shape in Python's tuple notation, as numpy prints it and .npy headers
// store it: "(3, 4)", "(5,)", "()". Every loader's messages use it.
std::string describe_shape(const std::vector<uint64_t>& shape);

// The header numpy writes for a C-order array (format 1.0, padded with spaces
// so the data starts at a multiple of 64 bytes).
std::string make_npy_header(const NpyDType& dtype, const std::vector<uint64_t>& shape);

// What a raw element becomes. Integer targets are exact or fail (values must
// fit, flags must be 0 or 1); float32 targets round like numpy's astype
// (float64 and integers above 2^24 lose precision) but fail on a finite value
// outside the float32 range.
enum class NpyTarget { float32, float64, int32, int64, flag };

// Converts `count` elements of `dtype` starting at `src` into `dst` (an array
// of float, int32_t, int64_t or uint8_t as `target` says). `first_index` is the
// position of src[0] in the whole array, for error messages naming `key`.
void convert_npy_elements(const uint8_t* src, uint64_t count, const NpyDType& dtype, NpyTarget target, void* dst,
                          uint64_t first_index, const std::string& key);

// Whether `dtype` can be read into `target` at all (e.g. floats never become
// integer actions).
bool npy_dtype_converts_to(const NpyDType& dtype, NpyTarget target);

// Whether the bytes of `dtype` are already the in-memory form of `target` on
// this machine, so they can be read straight into the destination.
bool npy_dtype_is_native(const NpyDType& dtype, NpyTarget target);

}  // namespace pidail
