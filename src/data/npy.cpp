#include "data/npy.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "core/checked_math.hpp"
#include "core/error.hpp"

namespace pidail {
namespace {

constexpr uint8_t kMagic[6] = {0x93, 'N', 'U', 'M', 'P', 'Y'};

bool machine_is_big_endian() {
    const uint16_t probe = 1;
    uint8_t first = 0;
    std::memcpy(&first, &probe, 1);
    return first == 0;
}

// A cursor over the Python dict literal of the header, e.g.
// {'descr': '<f4', 'fortran_order': False, 'shape': (3, 4), }
class HeaderText {
public:
    HeaderText(const char* text, size_t size, const std::string& key) : p_(text), end_(text + size), key_(key) {}

    void skip_space() {
        while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\n' || *p_ == '\r')) ++p_;
    }
    bool accept(char c) {
        skip_space();
        if (p_ < end_ && *p_ == c) {
            ++p_;
            return true;
        }
        return false;
    }
    void expect(char c) {
        if (!accept(c)) bad("expected '", c, "'");
    }
    bool at(char c) {
        skip_space();
        return p_ < end_ && *p_ == c;
    }
    std::string string_literal() {
        skip_space();
        if (p_ >= end_ || (*p_ != '\'' && *p_ != '"')) bad("expected a quoted string");
        const char quote = *p_++;
        std::string out;
        while (p_ < end_ && *p_ != quote) out.push_back(*p_++);
        if (p_ >= end_) bad("unterminated string");
        ++p_;
        return out;
    }
    bool boolean() {
        skip_space();
        if (consume_word("True")) return true;
        if (consume_word("False")) return false;
        bad("expected True or False");
    }
    uint64_t integer() {
        skip_space();
        if (p_ >= end_ || *p_ < '0' || *p_ > '9') bad("expected a non-negative integer");
        uint64_t value = 0;
        while (p_ < end_ && *p_ >= '0' && *p_ <= '9') {
            if (!checked_mul(value, 10, &value) || !checked_add(value, static_cast<uint64_t>(*p_ - '0'), &value)) {
                bad("dimension too large");
            }
            ++p_;
        }
        // Python 2 era writers appended L to long integers.
        if (p_ < end_ && *p_ == 'L') ++p_;
        return value;
    }
    bool at_end() {
        skip_space();
        return p_ == end_;
    }
    template <class... Parts>
    [[noreturn]] void bad(Parts&&... parts) {
        fail(ErrorKind::format, "'", key_, "': malformed .npy header: ", std::forward<Parts>(parts)...);
    }

private:
    bool consume_word(const char* word) {
        const size_t n = std::strlen(word);
        if (static_cast<size_t>(end_ - p_) >= n && std::memcmp(p_, word, n) == 0) {
            p_ += n;
            return true;
        }
        return false;
    }
    const char* p_;
    const char* end_;
    const std::string& key_;
};

NpyDType parse_descr(const std::string& descr, const std::string& key) {
    if (descr.size() < 3) fail(ErrorKind::format, "'", key, "': unsupported dtype '", descr, "'");
    NpyDType dt;
    const char order = descr[0];
    if (order == '<') {
        dt.big_endian = false;
    } else if (order == '>') {
        dt.big_endian = true;
    } else if (order == '|' || order == '=') {
        dt.big_endian = machine_is_big_endian();
    } else {
        fail(ErrorKind::format, "'", key, "': unsupported dtype '", descr, "'");
    }
    dt.kind = descr[1];
    const std::string digits = descr.substr(2);
    if (digits != "1" && digits != "2" && digits != "4" && digits != "8") {
        fail(ErrorKind::format, "'", key, "': unsupported dtype '", descr, "'");
    }
    dt.size = digits[0] - '0';
    const bool ok = (dt.kind == 'b' && dt.size == 1) || dt.kind == 'i' || dt.kind == 'u' ||
                    (dt.kind == 'f' && (dt.size == 4 || dt.size == 8));
    if (!ok) {
        fail(ErrorKind::format, "'", key, "': dtype '", descr,
             "' is not supported (bool, integers, float32 and float64 are)");
    }
    return dt;
}

template <class T>
T load(const uint8_t* p, bool swap) {
    uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, p, sizeof(T));
    if (swap) {
        for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    }
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
}

// Stores one source value into the target type or explains why it cannot.
template <class Src>
void store(Src v, NpyTarget target, void* dst, uint64_t i, uint64_t index, const std::string& key) {
    switch (target) {
        case NpyTarget::float32: {
            if constexpr (std::is_floating_point_v<Src>) {
                if (std::isfinite(v) &&
                    std::fabs(static_cast<double>(v)) > static_cast<double>(std::numeric_limits<float>::max())) {
                    fail(ErrorKind::format, "'", key, "'[", index, "] is ", static_cast<double>(v),
                         ", outside the float32 range");
                }
            }
            static_cast<float*>(dst)[i] = static_cast<float>(v);
            return;
        }
        case NpyTarget::float64: static_cast<double*>(dst)[i] = static_cast<double>(v); return;
        case NpyTarget::int32:
        case NpyTarget::int64: {
            if constexpr (std::is_integral_v<Src>) {
                const bool to32 = target == NpyTarget::int32;
                const int64_t lo = to32 ? std::numeric_limits<int32_t>::min() : std::numeric_limits<int64_t>::min();
                const int64_t hi = to32 ? std::numeric_limits<int32_t>::max() : std::numeric_limits<int64_t>::max();
                bool fits;
                if constexpr (std::is_signed_v<Src>) {
                    fits = static_cast<int64_t>(v) >= lo && static_cast<int64_t>(v) <= hi;
                } else {
                    fits = static_cast<uint64_t>(v) <= static_cast<uint64_t>(hi);
                }
                if (!fits) {
                    fail(ErrorKind::format, "'", key, "'[", index, "] is ", +v, ", outside the ",
                         to32 ? "int32" : "int64", " range");
                }
                // int8 elements are numbers, not characters: sign-extend them.
                if (to32) {
                    static_cast<int32_t*>(dst)[i] = static_cast<int32_t>(v);  // NOLINT(bugprone-signed-char-misuse)
                } else {
                    static_cast<int64_t*>(dst)[i] = static_cast<int64_t>(v);  // NOLINT(bugprone-signed-char-misuse)
                }
                return;
            }
            break;
        }
        case NpyTarget::flag: {
            if constexpr (std::is_integral_v<Src>) {
                if (v != 0 && v != 1) {
                    fail(ErrorKind::format, "'", key, "'[", index, "] is ", +v, "; flags must be 0 or 1");
                }
                static_cast<uint8_t*>(dst)[i] = static_cast<uint8_t>(v);
                return;
            }
            break;
        }
    }
    fail(ErrorKind::internal, "conversion to an unsupported target for '", key, "'");
}

template <class Src>
void convert_all(const uint8_t* src, uint64_t count, bool swap, NpyTarget target, void* dst, uint64_t first_index,
                 const std::string& key) {
    for (uint64_t i = 0; i < count; ++i) {
        store(load<Src>(src + i * sizeof(Src), swap), target, dst, i, first_index + i, key);
    }
}

}  // namespace

std::string NpyDType::descr() const {
    std::string out;
    out.push_back(size == 1 ? '|' : (big_endian ? '>' : '<'));
    out.push_back(kind);
    out += std::to_string(size);
    return out;
}

size_t npy_header_total_bytes(const uint8_t* p, size_t available, const std::string& key) {
    if (available < 10 || std::memcmp(p, kMagic, sizeof kMagic) != 0) {
        fail(ErrorKind::format, "'", key, "' is not a .npy array (bad magic bytes)");
    }
    const uint8_t major = p[6];
    const uint8_t minor = p[7];
    if (major < 1 || major > 3 || minor != 0) {
        fail(ErrorKind::format, "'", key, "': .npy format version ", int{major}, ".", int{minor},
             " is not supported (1.0, 2.0 and 3.0 are)");
    }
    size_t prefix = 10;
    size_t text = static_cast<size_t>(p[8]) | static_cast<size_t>(p[9]) << 8;
    if (major >= 2) {
        if (available < 12) fail(ErrorKind::format, "'", key, "': truncated .npy header");
        prefix = 12;
        text |= static_cast<size_t>(p[10]) << 16 | static_cast<size_t>(p[11]) << 24;
    }
    if (text > kMaxNpyHeaderText) {
        fail(ErrorKind::format, "'", key, "': .npy header of ", text, " bytes exceeds the limit of ",
             kMaxNpyHeaderText);
    }
    return prefix + text;
}

NpyHeader parse_npy_header(const uint8_t* bytes, size_t size, const std::string& key) {
    const size_t total = npy_header_total_bytes(bytes, size, key);
    if (size < total) fail(ErrorKind::format, "'", key, "': truncated .npy header");
    const size_t prefix = bytes[6] == 1 ? 10 : 12;
    HeaderText h(reinterpret_cast<const char*>(bytes + prefix), total - prefix, key);

    NpyHeader out;
    out.header_bytes = total;
    bool have_descr = false, have_order = false, have_shape = false;
    h.expect('{');
    while (!h.accept('}')) {
        const std::string name = h.string_literal();
        h.expect(':');
        if (name == "descr" && !have_descr) {
            if (h.at('[')) h.bad("structured dtypes are not supported");
            out.dtype = parse_descr(h.string_literal(), key);
            have_descr = true;
        } else if (name == "fortran_order" && !have_order) {
            out.fortran_order = h.boolean();
            have_order = true;
        } else if (name == "shape" && !have_shape) {
            h.expect('(');
            while (!h.accept(')')) {
                out.shape.push_back(h.integer());
                if (out.shape.size() > 32) h.bad("more than 32 dimensions");
                if (!h.accept(',')) {
                    h.expect(')');
                    break;
                }
            }
            have_shape = true;
        } else {
            h.bad("unexpected or repeated key '", name, "'");
        }
        if (!h.accept(',')) {
            h.expect('}');
            break;
        }
    }
    if (!h.at_end()) h.bad("text after the closing brace");
    if (!have_descr || !have_order || !have_shape) h.bad("'descr', 'fortran_order' and 'shape' are required");

    uint64_t count = 1;
    for (const uint64_t d : out.shape) {
        if (!checked_mul(count, d, &count)) h.bad("the shape's element count overflows");
    }
    out.element_count = count;
    if (!checked_mul(count, static_cast<uint64_t>(out.dtype.size), &out.data_bytes)) {
        h.bad("the shape's byte count overflows");
    }
    return out;
}

std::string describe_shape(const std::vector<uint64_t>& shape) {
    std::string s = "(";
    for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
    return s + (shape.size() == 1 ? ",)" : ")");
}

std::string make_npy_header(const NpyDType& dtype, const std::vector<uint64_t>& shape) {
    std::string dict =
        "{'descr': '" + dtype.descr() + "', 'fortran_order': False, 'shape': " + describe_shape(shape) + ", }";
    // As numpy does (checked against numpy 1.24.2): leave room for the first
    // dimension to grow to 21 digits in place, then pad with spaces and end
    // with a newline so that magic (6) + version (2) + length (2) + text is a
    // multiple of 64, padding a full 64 when it already is one.
    if (!shape.empty()) {
        const size_t digits = std::to_string(shape[0]).size();
        if (digits < 21) dict.append(21 - digits, ' ');
    }
    dict.append(64 - (10 + dict.size() + 1) % 64, ' ');
    dict.push_back('\n');
    const size_t text = dict.size();

    std::string out(reinterpret_cast<const char*>(kMagic), sizeof kMagic);
    out.push_back('\x01');
    out.push_back('\x00');
    out.push_back(static_cast<char>(text & 0xff));
    out.push_back(static_cast<char>((text >> 8) & 0xff));
    return out + dict;
}

bool npy_dtype_converts_to(const NpyDType& dtype, NpyTarget target) {
    switch (target) {
        case NpyTarget::float32:
        case NpyTarget::float64: return true;
        case NpyTarget::int32:
        case NpyTarget::int64: return dtype.kind == 'i' || dtype.kind == 'u';
        case NpyTarget::flag: return dtype.kind != 'f';
    }
    return false;
}

bool npy_dtype_is_native(const NpyDType& dtype, NpyTarget target) {
    if (dtype.size > 1 && dtype.big_endian != machine_is_big_endian()) return false;
    switch (target) {
        case NpyTarget::float32: return dtype.kind == 'f' && dtype.size == 4;
        case NpyTarget::float64: return dtype.kind == 'f' && dtype.size == 8;
        case NpyTarget::int32: return dtype.kind == 'i' && dtype.size == 4;
        case NpyTarget::int64: return dtype.kind == 'i' && dtype.size == 8;
        // Native bools may still hold bytes other than 0 and 1; the dataset
        // checks flag values after loading.
        case NpyTarget::flag: return dtype.kind == 'b' || (dtype.kind == 'u' && dtype.size == 1);
    }
    return false;
}

void convert_npy_elements(const uint8_t* src, uint64_t count, const NpyDType& dt, NpyTarget target, void* dst,
                          uint64_t first_index, const std::string& key) {
    if (!npy_dtype_converts_to(dt, target)) {
        fail(ErrorKind::format, "'", key, "' has dtype '", dt.descr(), "', which cannot hold ",
             target == NpyTarget::flag ? "flags" : "integers");
    }
    const bool swap = dt.size > 1 && dt.big_endian != machine_is_big_endian();
    switch (dt.kind) {
        case 'b':
        case 'u':
            switch (dt.size) {
                case 1: return convert_all<uint8_t>(src, count, swap, target, dst, first_index, key);
                case 2: return convert_all<uint16_t>(src, count, swap, target, dst, first_index, key);
                case 4: return convert_all<uint32_t>(src, count, swap, target, dst, first_index, key);
                case 8: return convert_all<uint64_t>(src, count, swap, target, dst, first_index, key);
            }
            break;
        case 'i':
            switch (dt.size) {
                case 1: return convert_all<int8_t>(src, count, swap, target, dst, first_index, key);
                case 2: return convert_all<int16_t>(src, count, swap, target, dst, first_index, key);
                case 4: return convert_all<int32_t>(src, count, swap, target, dst, first_index, key);
                case 8: return convert_all<int64_t>(src, count, swap, target, dst, first_index, key);
            }
            break;
        case 'f':
            if (dt.size == 4) return convert_all<float>(src, count, swap, target, dst, first_index, key);
            if (dt.size == 8) return convert_all<double>(src, count, swap, target, dst, first_index, key);
            break;
    }
    fail(ErrorKind::internal, "unhandled dtype '", dt.descr(), "' for '", key, "'");
}

}  // namespace pidail
