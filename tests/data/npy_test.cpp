// Tests of the .npy header reader/writer and element conversion (src/data/npy.hpp).
//
// The reference bytes come from numpy itself: tests/fixtures/npz/npy_reference.json
// is written by tests/fuzz/make_npz_corpus.py (numpy 1.24.2 here) and holds
// numpy's headers for many dtypes and shapes (format 1.0, 2.0 and 3.0, C and
// Fortran order) and numpy's element bytes for every dtype pidail reads, in
// both byte orders, with the values and numpy's float32 casts of them.
#include "data/npy.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "core/checked_math.hpp"
#include "core/error.hpp"
#include "expect_pidail_error.hpp"

namespace pidail {
namespace {

using ::testing::HasSubstr;
using json = nlohmann::json;

bool host_is_big_endian() {
    const uint16_t probe = 1;
    uint8_t first = 0;
    std::memcpy(&first, &probe, 1);
    return first == 0;
}

const json& reference() {
    static const json j = [] {
        std::ifstream in(PIDAIL_FIXTURES_DIR "/npz/npy_reference.json");
        if (!in) throw std::runtime_error("cannot open " PIDAIL_FIXTURES_DIR "/npz/npy_reference.json");
        return json::parse(in);
    }();
    return j;
}

std::vector<uint8_t> from_hex(const std::string& hex) {
    std::vector<uint8_t> out;
    for (size_t i = 0; i + 1 < hex.size(); i += 2) {
        out.push_back(static_cast<uint8_t>(std::stoi(hex.substr(i, 2), nullptr, 16)));
    }
    return out;
}

std::vector<uint8_t> header_bytes(const json& h) {
    std::vector<uint8_t> out = from_hex(h.at("preamble_hex").get<std::string>());
    const std::string text = h.at("text").get<std::string>();
    out.insert(out.end(), text.begin(), text.end());
    return out;
}

// The dtype a numpy descr such as "<f4" or "|b1" stands for.
NpyDType dtype(const std::string& descr) {
    NpyDType dt;
    dt.big_endian = descr[0] == '>' || (descr[0] != '<' && host_is_big_endian());
    dt.kind = descr[1];
    dt.size = std::stoi(descr.substr(2));
    return dt;
}

NpyDType native(char kind, int size) {
    NpyDType dt;
    dt.kind = kind;
    dt.size = size;
    dt.big_endian = host_is_big_endian();
    return dt;
}

NpyDType swapped(char kind, int size) {
    NpyDType dt = native(kind, size);
    dt.big_endian = !dt.big_endian;
    return dt;
}

std::vector<uint64_t> shape_of(const json& h) {
    return h.at("shape").get<std::vector<uint64_t>>();
}

std::string describe(const json& h) {
    return h.at("descr").get<std::string>() + " shape " + h.at("shape").dump() + " fortran " +
           h.at("fortran_order").dump() + " version " + h.at("version").dump();
}

// A .npy header around `text`, padded like numpy's (to a multiple of 64,
// ending in a newline).
std::vector<uint8_t> npy_with_text(const std::string& text, int major = 1) {
    const size_t prefix = major == 1 ? 10 : 12;
    size_t length = text.size() + 1;
    length += (64 - (prefix + length) % 64) % 64;
    std::vector<uint8_t> out = {0x93, 'N', 'U', 'M', 'P', 'Y', static_cast<uint8_t>(major), 0};
    out.push_back(static_cast<uint8_t>(length & 0xff));
    out.push_back(static_cast<uint8_t>((length >> 8) & 0xff));
    if (major != 1) {
        out.push_back(static_cast<uint8_t>((length >> 16) & 0xff));
        out.push_back(static_cast<uint8_t>((length >> 24) & 0xff));
    }
    out.insert(out.end(), text.begin(), text.end());
    out.insert(out.end(), length - 1 - text.size(), ' ');
    out.push_back('\n');
    return out;
}

NpyHeader parse(const std::vector<uint8_t>& bytes, const std::string& key = "obs") {
    return parse_npy_header(bytes.data(), bytes.size(), key);
}

NpyHeader parse_text(const std::string& text) {
    return parse(npy_with_text(text));
}

std::string header_text(const std::string& descr, const std::string& shape, const std::string& order = "False") {
    return "{'descr': '" + descr + "', 'fortran_order': " + order + ", 'shape': " + shape + ", }";
}

// ---- headers --------------------------------------------------------------

TEST(NpyHeader, ParsesEveryHeaderNumpyWrote) {
    const json& headers = reference().at("headers");
    ASSERT_GT(headers.size(), 200u);
    int overflowing = 0;
    for (const json& h : headers) {
        SCOPED_TRACE(describe(h));
        const std::vector<uint8_t> bytes = header_bytes(h);
        const NpyDType want = dtype(h.at("descr").get<std::string>());
        EXPECT_EQ(npy_header_total_bytes(bytes.data(), std::min<size_t>(bytes.size(), kNpyPreambleBytes), "obs"),
                  bytes.size());
        uint64_t count = 1;
        bool overflows = false;
        for (const uint64_t d : shape_of(h)) overflows = overflows || !checked_mul(count, d, &count);
        uint64_t data_bytes = 0;
        overflows = overflows || !checked_mul(count, static_cast<uint64_t>(want.size), &data_bytes);
        if (overflows) {
            // numpy writes such headers; no file can hold their data.
            EXPECT_PIDAIL_ERROR(ErrorKind::format, "overflows", parse(bytes));
            ++overflowing;
            continue;
        }
        const NpyHeader got = parse(bytes);
        EXPECT_EQ(got.dtype.kind, want.kind);
        EXPECT_EQ(got.dtype.size, want.size);
        if (want.size > 1) {
            EXPECT_EQ(got.dtype.big_endian, want.big_endian);
        }
        EXPECT_EQ(got.fortran_order, h.at("fortran_order").get<bool>());
        EXPECT_EQ(got.shape, shape_of(h));
        EXPECT_EQ(got.header_bytes, bytes.size());
        EXPECT_EQ(got.header_bytes % 64, 0u);
        EXPECT_EQ(got.element_count, count);
        EXPECT_EQ(got.data_bytes, data_bytes);
    }
    EXPECT_GT(overflowing, 0);
}

TEST(NpyHeader, MakeHeaderEqualsNumpysBytes) {
    int compared = 0;
    for (const json& h : reference().at("headers")) {
        if (h.at("fortran_order").get<bool>() || h.at("version") != json::array({1, 0})) continue;
        SCOPED_TRACE(describe(h));
        const std::vector<uint8_t> numpy = header_bytes(h);
        const std::string ours = make_npy_header(dtype(h.at("descr").get<std::string>()), shape_of(h));
        EXPECT_EQ(ours, std::string(numpy.begin(), numpy.end()));
        ++compared;
    }
    // Every dtype and shape of the reference, including the shapes whose
    // header sits on a 64-byte boundary.
    EXPECT_GT(compared, 200);
}

TEST(NpyHeader, ReadsVersion2And3Headers) {
    int seen = 0;
    for (const json& h : reference().at("headers")) {
        const int major = h.at("version").at(0).get<int>();
        if (major == 1) continue;
        SCOPED_TRACE(describe(h));
        const std::vector<uint8_t> bytes = header_bytes(h);
        ASSERT_EQ(bytes[6], major);
        const NpyHeader got = parse(bytes);
        EXPECT_EQ(got.header_bytes, bytes.size());
        EXPECT_EQ(got.shape, shape_of(h));
        // The 4-byte length field must be there.
        EXPECT_PIDAIL_ERROR(ErrorKind::format, "'obs': truncated .npy header",
                            npy_header_total_bytes(bytes.data(), 11, "obs"));
        ++seen;
    }
    EXPECT_GT(seen, 20);
}

TEST(NpyHeader, AcceptsEquivalentSpellings) {
    // Any key order, either quote, no trailing commas, other white space,
    // Python 2 long suffixes, native and not-applicable byte orders.
    NpyHeader h = parse_text("{'shape': (3, 4), 'fortran_order': True, 'descr': '<f8'}");
    EXPECT_EQ(h.dtype.kind, 'f');
    EXPECT_EQ(h.dtype.size, 8);
    EXPECT_TRUE(h.fortran_order);
    EXPECT_EQ(h.shape, (std::vector<uint64_t>{3, 4}));

    h = parse_text("{\"descr\": \"<i4\", \"fortran_order\": False, \"shape\": (7,)}");
    EXPECT_EQ(h.shape, (std::vector<uint64_t>{7}));
    h = parse_text("{'descr':'<i4','fortran_order':False,'shape':(3,4)}");
    EXPECT_EQ(h.element_count, 12u);
    h = parse_text("{\t'descr' : '>u2' ,\r\n 'fortran_order' : False , 'shape' : ( 2 , 5 , ) , }");
    EXPECT_TRUE(h.dtype.big_endian);
    EXPECT_EQ(h.shape, (std::vector<uint64_t>{2, 5}));
    h = parse_text(header_text("<i8", "(3L, 4L)"));
    EXPECT_EQ(h.shape, (std::vector<uint64_t>{3, 4}));
    h = parse_text(header_text("=f4", "()"));
    EXPECT_EQ(h.dtype.big_endian, host_is_big_endian());
    EXPECT_TRUE(h.shape.empty());
    EXPECT_EQ(h.element_count, 1u);
    EXPECT_EQ(h.data_bytes, 4u);
    h = parse_text(header_text("|i4", "(0, 9)"));
    EXPECT_EQ(h.dtype.big_endian, host_is_big_endian());
    EXPECT_EQ(h.element_count, 0u);
    // The largest single dimension of bytes still has a byte count.
    h = parse_text(header_text("|u1", "(18446744073709551615,)"));
    EXPECT_EQ(h.data_bytes, std::numeric_limits<uint64_t>::max());
    // Exactly numpy's header limit is allowed.
    std::vector<uint8_t> at_limit = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, 0x10, 0x27};
    EXPECT_EQ(npy_header_total_bytes(at_limit.data(), at_limit.size(), "obs"), 10u + kMaxNpyHeaderText);
    // A version 2.0 header of the same text reads the same.
    h = parse(npy_with_text(header_text("<f4", "(5, 3)"), 2));
    EXPECT_EQ(h.shape, (std::vector<uint64_t>{5, 3}));
    EXPECT_EQ(h.header_bytes % 64, 0u);
}

TEST(NpyHeader, RejectsBadPreambles) {
    const std::vector<uint8_t> good = npy_with_text(header_text("<f4", "(5, 3)"));
    std::vector<uint8_t> b = good;
    b[0] = 0x92;
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'obs' is not a .npy array (bad magic bytes)", parse(b));
    b = good;
    b[5] = 'X';
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "bad magic bytes", parse(b));
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "bad magic bytes", npy_header_total_bytes(good.data(), 9, "obs"));
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "bad magic bytes", npy_header_total_bytes(good.data(), 0, "obs"));
    for (const auto& [major, minor] :
         std::vector<std::pair<uint8_t, uint8_t>>{{0, 0}, {4, 0}, {1, 1}, {9, 0}, {2, 5}, {255, 255}}) {
        b = good;
        b[6] = major;
        b[7] = minor;
        EXPECT_PIDAIL_ERROR(ErrorKind::format,
                            ".npy format version " + std::to_string(major) + "." + std::to_string(minor) +
                                " is not supported (1.0, 2.0 and 3.0 are)",
                            parse(b));
    }
    // Version 2.0 and 3.0 lengths take 4 bytes.
    for (const uint8_t major : {2, 3}) {
        b = npy_with_text(header_text("<f4", "(5, 3)"), major);
        EXPECT_PIDAIL_ERROR(ErrorKind::format, "truncated .npy header", npy_header_total_bytes(b.data(), 10, "obs"));
        EXPECT_EQ(npy_header_total_bytes(b.data(), 12, "obs"), b.size());
    }
    // Over numpy's 10000-byte limit, in either length field.
    const std::vector<uint8_t> v1_long = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, 0x11, 0x27};
    EXPECT_PIDAIL_ERROR(ErrorKind::format, ".npy header of 10001 bytes exceeds the limit of 10000",
                        npy_header_total_bytes(v1_long.data(), v1_long.size(), "obs"));
    const std::vector<uint8_t> v2_long = {0x93, 'N', 'U', 'M', 'P', 'Y', 2, 0, 0x00, 0x00, 0x01, 0x00};
    EXPECT_PIDAIL_ERROR(ErrorKind::format, ".npy header of 65536 bytes exceeds the limit of 10000",
                        npy_header_total_bytes(v2_long.data(), v2_long.size(), "obs"));
    const std::vector<uint8_t> v3_huge = {0x93, 'N', 'U', 'M', 'P', 'Y', 3, 0, 0xff, 0xff, 0xff, 0xff};
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "exceeds the limit of 10000",
                        npy_header_total_bytes(v3_huge.data(), v3_huge.size(), "obs"));
    // Fewer bytes than the header says it has.
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'obs': truncated .npy header",
                        parse_npy_header(good.data(), good.size() - 1, "obs"));
}

TEST(NpyHeader, RejectsMalformedText) {
    const std::string f4 = "'descr': '<f4', 'fortran_order': False";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"", "expected '{'"},
        {"['descr', '<f4']", "expected '{'"},
        {"{'descr': '<f4', 'shape': (5, 3), }", "'descr', 'fortran_order' and 'shape' are required"},
        {"{'fortran_order': False, 'shape': (5, 3), }", "'descr', 'fortran_order' and 'shape' are required"},
        {"{" + f4 + ", }", "'descr', 'fortran_order' and 'shape' are required"},
        {"{}", "'descr', 'fortran_order' and 'shape' are required"},
        {"{" + f4 + ", 'shape': (5, 3), 'extra': 1, }", "unexpected or repeated key 'extra'"},
        {"{" + f4 + ", 'shape': (5, 3), 'descr': '<f4', }", "unexpected or repeated key 'descr'"},
        {"{" + f4 + ", 'shape': (5, 3), 'sha", "unterminated string"},
        {"{'descr': '<f4", "unterminated string"},
        {"{" + f4 + ", 'shape': (5, 3), } garbage", "text after the closing brace"},
        {"{" + f4 + ", 'shape': (5, 3), }}", "text after the closing brace"},
        {"{'descr' '<f4', 'fortran_order': False, 'shape': (5, 3), }", "expected ':'"},
        {"{descr: '<f4'}", "expected a quoted string"},
        {"{'descr': <f4, 'fortran_order': False, 'shape': (5, 3), }", "expected a quoted string"},
        {"{'descr': '<f4', 'fortran_order': 0, 'shape': (5, 3), }", "expected True or False"},
        {"{'descr': '<f4', 'fortran_order': false, 'shape': (5, 3), }", "expected True or False"},
        {"{" + f4 + ", 'shape': (-5, 3), }", "expected a non-negative integer"},
        {"{" + f4 + ", 'shape': (5.0, 3), }", "expected ')'"},
        {"{" + f4 + ", 'shape': (5 3), }", "expected ')'"},
        {"{" + f4 + ", 'shape': [5, 3], }", "expected '('"},
        {"{" + f4 + ", 'shape': (5, 3), 'x'", "expected ':'"},
        {"{" + f4 + ", 'shape': (5, 3) 'x': 1}", "expected '}'"},
        {"{" + f4 + ", 'shape': (18446744073709551616,), }", "dimension too large"},
        {"{" + f4 + ", 'shape': (100000000000000000000, 3), }", "dimension too large"},
    };
    for (const auto& [text, fragment] : cases) {
        SCOPED_TRACE(text);
        EXPECT_PIDAIL_ERROR(ErrorKind::format, "'obs': malformed .npy header: " + fragment, parse_text(text));
    }
    std::string dims = "(";
    for (int i = 0; i < 33; ++i) dims += "1, ";
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "more than 32 dimensions", parse_text(header_text("<f4", dims + ")")));
    std::string dims32 = "(";
    for (int i = 0; i < 32; ++i) dims32 += "1, ";
    EXPECT_EQ(parse_text(header_text("<f4", dims32 + ")")).shape.size(), 32u);
}

TEST(NpyHeader, RejectsOverflowingShapes) {
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "the shape's element count overflows",
                        parse_text(header_text("<f4", "(4294967296, 4294967296, 2)")));
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "the shape's element count overflows",
                        parse_text(header_text("|b1", "(18446744073709551615, 2)")));
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "the shape's byte count overflows",
                        parse_text(header_text("<f4", "(4611686018427387904,)")));
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "the shape's byte count overflows",
                        parse_text(header_text("<u2", "(18446744073709551615,)")));
    // A zero anywhere makes the product 0, however large the rest.
    EXPECT_EQ(parse_text(header_text("<f8", "(18446744073709551615, 0, 18446744073709551615)")).data_bytes, 0u);
}

TEST(NpyHeader, RejectsUnsupportedDtypes) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"|O", "unsupported dtype '|O'"},
        {"<U5", "unsupported dtype '<U5'"},
        {"|S3", "unsupported dtype '|S3'"},
        {"|V8", "dtype '|V8' is not supported"},
        {"<c8", "dtype '<c8' is not supported"},
        {"<c16", "unsupported dtype '<c16'"},
        {"<f2", "dtype '<f2' is not supported"},
        {"<f16", "unsupported dtype '<f16'"},
        {"<M8[s]", "unsupported dtype '<M8[s]'"},
        {"<m8", "dtype '<m8' is not supported"},
        {"<i3", "unsupported dtype '<i3'"},
        {"<i16", "unsupported dtype '<i16'"},
        {"|b2", "dtype '|b2' is not supported"},
        {"xi4", "unsupported dtype 'xi4'"},
        {"", "unsupported dtype ''"},
        {"<f", "unsupported dtype '<f'"},
    };
    for (const auto& [descr, fragment] : cases) {
        SCOPED_TRACE(descr);
        EXPECT_PIDAIL_ERROR(ErrorKind::format, "'obs': " + fragment, parse_text(header_text(descr, "(5, 3)")));
    }
    // A structured dtype is a list of fields, the way numpy writes it.
    EXPECT_PIDAIL_ERROR(
        ErrorKind::format, "structured dtypes are not supported",
        parse_text("{'descr': [('a', '<f4'), ('b', '<f4')], 'fortran_order': False, 'shape': (5, 3), }"));
}

TEST(NpyDType, Descr) {
    EXPECT_EQ(native('f', 4).descr(), host_is_big_endian() ? ">f4" : "<f4");
    NpyDType dt;
    dt.kind = 'i';
    dt.size = 8;
    dt.big_endian = true;
    EXPECT_EQ(dt.descr(), ">i8");
    dt.big_endian = false;
    EXPECT_EQ(dt.descr(), "<i8");
    dt.kind = 'b';
    dt.size = 1;
    dt.big_endian = true;
    EXPECT_EQ(dt.descr(), "|b1");
    dt.kind = 'u';
    EXPECT_EQ(dt.descr(), "|u1");
    // The header pidail writes reads back as itself.
    for (const char* descr : {"<f4", ">f8", "|b1", "<i4", ">u2", "<i8", "|i1"}) {
        SCOPED_TRACE(descr);
        const std::string header = make_npy_header(dtype(descr), {6, 2});
        const std::vector<uint8_t> bytes(header.begin(), header.end());
        const NpyHeader h = parse(bytes);
        EXPECT_EQ(h.dtype.descr(), descr);
        EXPECT_EQ(h.shape, (std::vector<uint64_t>{6, 2}));
        EXPECT_FALSE(h.fortran_order);
        EXPECT_EQ(h.header_bytes, header.size());
    }
}

// ---- element conversion -----------------------------------------------------

const char* target_name(NpyTarget t) {
    switch (t) {
        case NpyTarget::float32: return "float32";
        case NpyTarget::float64: return "float64";
        case NpyTarget::int32: return "int32";
        case NpyTarget::int64: return "int64";
        case NpyTarget::flag: return "flag";
    }
    return "?";
}

// An integer JSON value as sign and magnitude, so the whole uint64 and int64
// ranges compare exactly.
struct IntValue {
    bool negative;
    uint64_t magnitude;
    int64_t as_int64() const {
        return negative ? -static_cast<int64_t>(magnitude - 1) - 1 : static_cast<int64_t>(magnitude);
    }
    bool within(int64_t lo, int64_t hi) const {
        if (negative) return as_int64() >= lo;
        return magnitude <= static_cast<uint64_t>(hi);
    }
};

IntValue int_value(const json& v) {
    if (v.is_number_unsigned()) return {false, v.get<uint64_t>()};
    const int64_t i = v.get<int64_t>();
    if (i >= 0) return {false, static_cast<uint64_t>(i)};
    return {true, static_cast<uint64_t>(-(i + 1)) + 1};
}

float float_of_hex(const json& v) {
    const std::string s = v.get<std::string>();
    return static_cast<float>(std::strtod(s.c_str(), nullptr));
}

uint32_t bits(float f) {
    uint32_t u = 0;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

TEST(NpyConvert, NumpyBytesOfEveryDtypeToEveryTarget) {
    const json& arrays = reference().at("arrays");
    std::set<std::string> descrs;
    for (const json& a : arrays) {
        const std::string descr = a.at("descr").get<std::string>();
        descrs.insert(descr);
        const NpyDType dt = dtype(descr);
        const std::vector<uint8_t> data = from_hex(a.at("data_hex").get<std::string>());
        const json& values = a.at("values");
        const uint64_t n = values.size();
        ASSERT_EQ(data.size(), n * static_cast<uint64_t>(dt.size)) << descr;
        for (const NpyTarget target :
             {NpyTarget::float32, NpyTarget::float64, NpyTarget::int32, NpyTarget::int64, NpyTarget::flag}) {
            SCOPED_TRACE(descr + " to " + target_name(target));
            const uint64_t first = 100;  // where this chunk starts in the whole array
            if (!npy_dtype_converts_to(dt, target)) {
                std::vector<uint8_t> sink(n * 8);
                EXPECT_PIDAIL_ERROR(
                    ErrorKind::format,
                    target == NpyTarget::flag ? "which cannot hold flags" : "which cannot hold integers",
                    convert_npy_elements(data.data(), n, dt, target, sink.data(), first, "col"));
                continue;
            }
            switch (target) {
                case NpyTarget::float32: {
                    std::vector<float> out(n);
                    convert_npy_elements(data.data(), n, dt, target, out.data(), first, "col");
                    for (uint64_t i = 0; i < n; ++i) {
                        EXPECT_EQ(bits(out[i]), bits(float_of_hex(a.at("float32").at(i)))) << "element " << i;
                    }
                    break;
                }
                case NpyTarget::float64: {
                    // Floats widen exactly (the values are numpy's, as hex
                    // doubles); integers round to nearest, as numpy's astype.
                    std::vector<double> out(n);
                    convert_npy_elements(data.data(), n, dt, target, out.data(), first, "col");
                    for (uint64_t i = 0; i < n; ++i) {
                        const json& v = values[i];
                        double want = 0.0;
                        if (v.is_string()) {
                            want = std::strtod(v.get<std::string>().c_str(), nullptr);
                        } else if (v.is_boolean()) {
                            want = v.get<bool>() ? 1.0 : 0.0;
                        } else {
                            const IntValue iv = int_value(v);
                            want = iv.negative ? static_cast<double>(iv.as_int64()) : static_cast<double>(iv.magnitude);
                        }
                        if (std::isnan(want)) {
                            EXPECT_TRUE(std::isnan(out[i])) << "element " << i;
                        } else {
                            EXPECT_EQ(out[i], want) << "element " << i;
                        }
                    }
                    break;
                }
                case NpyTarget::int32:
                case NpyTarget::int64: {
                    const bool to32 = target == NpyTarget::int32;
                    const int64_t lo = to32 ? std::numeric_limits<int32_t>::min() : std::numeric_limits<int64_t>::min();
                    const int64_t hi = to32 ? std::numeric_limits<int32_t>::max() : std::numeric_limits<int64_t>::max();
                    uint64_t bad = n;
                    for (uint64_t i = 0; i < n && bad == n; ++i) {
                        if (!int_value(values[i]).within(lo, hi)) bad = i;
                    }
                    std::vector<int64_t> out64(n);
                    std::vector<int32_t> out32(n);
                    void* dst = to32 ? static_cast<void*>(out32.data()) : static_cast<void*>(out64.data());
                    if (bad < n) {
                        EXPECT_PIDAIL_ERROR(ErrorKind::format,
                                            "'col'[" + std::to_string(first + bad) + "] is " + values[bad].dump() +
                                                ", outside the " + (to32 ? "int32" : "int64") + " range",
                                            convert_npy_elements(data.data(), n, dt, target, dst, first, "col"));
                    } else {
                        convert_npy_elements(data.data(), n, dt, target, dst, first, "col");
                        for (uint64_t i = 0; i < n; ++i) {
                            const int64_t want = int_value(values[i]).as_int64();
                            EXPECT_EQ(to32 ? out32[i] : out64[i], want) << "element " << i;
                        }
                    }
                    break;
                }
                case NpyTarget::flag: {
                    uint64_t bad = n;
                    for (uint64_t i = 0; i < n && bad == n; ++i) {
                        const json& v = values[i];
                        const bool ok = v.is_boolean() || (int_value(v).magnitude <= 1 && !int_value(v).negative);
                        if (!ok) bad = i;
                    }
                    std::vector<uint8_t> out(n, 0xEE);
                    if (bad < n) {
                        EXPECT_PIDAIL_ERROR(ErrorKind::format,
                                            "'col'[" + std::to_string(first + bad) + "] is " + values[bad].dump() +
                                                "; flags must be 0 or 1",
                                            convert_npy_elements(data.data(), n, dt, target, out.data(), first, "col"));
                    } else {
                        convert_npy_elements(data.data(), n, dt, target, out.data(), first, "col");
                        for (uint64_t i = 0; i < n; ++i) {
                            const json& v = values[i];
                            EXPECT_EQ(out[i], v.is_boolean() ? v.get<bool>() : int_value(v).magnitude)
                                << "element " << i;
                        }
                    }
                    break;
                }
            }
        }
    }
    // Both byte orders of every width pidail reads.
    for (const char* d : {"<f4", ">f4", "<f8", ">f8", "|b1", "|i1", "|u1", "<i2", ">i2", "<u2", ">u2", "<i4", ">i4",
                          "<u4", ">u4", "<i8", ">i8", "<u8", ">u8"}) {
        EXPECT_EQ(descrs.count(d), 1u) << d;
    }
}

template <class T>
std::vector<uint8_t> raw(const std::vector<T>& values, bool swap = false) {
    std::vector<uint8_t> out(values.size() * sizeof(T));
    std::memcpy(out.data(), values.data(), out.size());
    if (swap) {
        for (size_t i = 0; i < values.size(); ++i) {
            uint8_t* p = out.data() + i * sizeof(T);
            for (size_t k = 0; k < sizeof(T) / 2; ++k) std::swap(p[k], p[sizeof(T) - 1 - k]);
        }
    }
    return out;
}

TEST(NpyConvert, RangeErrorsNameTheElement) {
    std::vector<int32_t> i32(4);
    std::vector<int64_t> i64(4);
    std::vector<float> f32(6);
    std::vector<uint8_t> flags(4);

    auto b = raw<int64_t>({0, 2147483647, 2147483648LL});
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'a'[12] is 2147483648, outside the int32 range",
                        convert_npy_elements(b.data(), 3, native('i', 8), NpyTarget::int32, i32.data(), 10, "a"));
    b = raw<int64_t>({-2147483648LL, -2147483649LL});
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'a'[1] is -2147483649, outside the int32 range",
                        convert_npy_elements(b.data(), 2, native('i', 8), NpyTarget::int32, i32.data(), 0, "a"));
    b = raw<uint32_t>({4294967295u});
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'a'[0] is 4294967295, outside the int32 range",
                        convert_npy_elements(b.data(), 1, native('u', 4), NpyTarget::int32, i32.data(), 0, "a"));
    b = raw<uint64_t>({9223372036854775807ULL, 9223372036854775808ULL});
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'a'[1] is 9223372036854775808, outside the int64 range",
                        convert_npy_elements(b.data(), 2, native('u', 8), NpyTarget::int64, i64.data(), 0, "a"));
    // The check sees the swapped value, not the file's bytes.
    b = raw<int64_t>({1099511627776LL}, true);
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'a'[0] is 1099511627776, outside the int32 range",
                        convert_npy_elements(b.data(), 1, swapped('i', 8), NpyTarget::int32, i32.data(), 0, "a"));
    b = raw<int16_t>({256}, true);
    convert_npy_elements(b.data(), 1, swapped('i', 2), NpyTarget::int32, i32.data(), 0, "a");
    EXPECT_EQ(i32[0], 256);

    b = raw<int8_t>({0, 1, -1});
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'f'[2] is -1; flags must be 0 or 1",
                        convert_npy_elements(b.data(), 3, native('i', 1), NpyTarget::flag, flags.data(), 0, "f"));
    b = raw<uint16_t>({1, 2}, true);
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'f'[1] is 2; flags must be 0 or 1",
                        convert_npy_elements(b.data(), 2, swapped('u', 2), NpyTarget::flag, flags.data(), 0, "f"));
    b = raw<uint8_t>({1, 0, 7});
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'f'[2] is 7; flags must be 0 or 1",
                        convert_npy_elements(b.data(), 3, native('b', 1), NpyTarget::flag, flags.data(), 0, "f"));

    const double flt_max = std::numeric_limits<float>::max();
    b = raw<double>({1.0, 1e300});
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'o'[1] is 1e+300, outside the float32 range",
                        convert_npy_elements(b.data(), 2, native('f', 8), NpyTarget::float32, f32.data(), 0, "o"));
    b = raw<double>({-1e300}, true);
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'o'[0] is -1e+300, outside the float32 range",
                        convert_npy_elements(b.data(), 1, swapped('f', 8), NpyTarget::float32, f32.data(), 0, "o"));
    b = raw<double>({std::nextafter(flt_max, 1e308)});
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "outside the float32 range",
                        convert_npy_elements(b.data(), 1, native('f', 8), NpyTarget::float32, f32.data(), 0, "o"));
    // Non-finite values pass (the dataset rejects them by column and row),
    // as do the float32 extremes.
    b = raw<double>({flt_max, -flt_max, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 1e-300});
    convert_npy_elements(b.data(), 6, native('f', 8), NpyTarget::float32, f32.data(), 0, "o");
    EXPECT_EQ(f32[0], std::numeric_limits<float>::max());
    EXPECT_EQ(f32[1], -std::numeric_limits<float>::max());
    EXPECT_TRUE(std::isnan(f32[2]));
    EXPECT_EQ(f32[3], std::numeric_limits<float>::infinity());
    EXPECT_EQ(f32[4], -std::numeric_limits<float>::infinity());
    EXPECT_EQ(f32[5], 0.0f);

    // Floats never become integers or flags.
    b = raw<float>({1.0f});
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'a' has dtype '" + native('f', 4).descr() + "', which cannot hold integers",
                        convert_npy_elements(b.data(), 1, native('f', 4), NpyTarget::int32, i32.data(), 0, "a"));
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "which cannot hold integers",
                        convert_npy_elements(b.data(), 1, native('f', 4), NpyTarget::int64, i64.data(), 0, "a"));
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "which cannot hold flags",
                        convert_npy_elements(b.data(), 1, native('f', 4), NpyTarget::flag, flags.data(), 0, "a"));
    b = raw<uint8_t>({1});
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'a' has dtype '|b1', which cannot hold integers",
                        convert_npy_elements(b.data(), 1, native('b', 1), NpyTarget::int64, i64.data(), 0, "a"));

    // Nothing to convert writes nothing.
    std::vector<float> untouched = {42.0f};
    convert_npy_elements(nullptr, 0, native('f', 8), NpyTarget::float32, untouched.data(), 0, "o");
    EXPECT_EQ(untouched[0], 42.0f);
}

TEST(NpyConvert, SwapsEveryWidth) {
    std::vector<float> f(2);
    auto b = raw<float>({1.5f, -2.0f}, true);
    convert_npy_elements(b.data(), 2, swapped('f', 4), NpyTarget::float32, f.data(), 0, "x");
    EXPECT_EQ(f, (std::vector<float>{1.5f, -2.0f}));
    b = raw<double>({0.25, -8.0}, true);
    convert_npy_elements(b.data(), 2, swapped('f', 8), NpyTarget::float32, f.data(), 0, "x");
    EXPECT_EQ(f, (std::vector<float>{0.25f, -8.0f}));
    std::vector<int64_t> i(2);
    b = raw<int64_t>({-3, 0x0102030405060708LL}, true);
    convert_npy_elements(b.data(), 2, swapped('i', 8), NpyTarget::int64, i.data(), 0, "x");
    EXPECT_EQ(i, (std::vector<int64_t>{-3, 0x0102030405060708LL}));
    b = raw<uint32_t>({0x01020304u, 7u}, true);
    convert_npy_elements(b.data(), 2, swapped('u', 4), NpyTarget::int64, i.data(), 0, "x");
    EXPECT_EQ(i, (std::vector<int64_t>{0x01020304, 7}));
    b = raw<int16_t>({-2, 513}, true);
    convert_npy_elements(b.data(), 2, swapped('i', 2), NpyTarget::int64, i.data(), 0, "x");
    EXPECT_EQ(i, (std::vector<int64_t>{-2, 513}));
    // Not swapped when the order is the host's.
    b = raw<int16_t>({-2, 513});
    convert_npy_elements(b.data(), 2, native('i', 2), NpyTarget::int64, i.data(), 0, "x");
    EXPECT_EQ(i, (std::vector<int64_t>{-2, 513}));
}

TEST(NpyDType, ConvertibilityAndNativeLayout) {
    for (const char kind : {'b', 'i', 'u', 'f'}) {
        for (const int size : {1, 2, 4, 8}) {
            if ((kind == 'b' && size != 1) || (kind == 'f' && size < 4)) continue;
            const NpyDType dt = native(kind, size);
            SCOPED_TRACE(dt.descr());
            EXPECT_TRUE(npy_dtype_converts_to(dt, NpyTarget::float32));
            EXPECT_EQ(npy_dtype_converts_to(dt, NpyTarget::int32), kind == 'i' || kind == 'u');
            EXPECT_EQ(npy_dtype_converts_to(dt, NpyTarget::int64), kind == 'i' || kind == 'u');
            EXPECT_EQ(npy_dtype_converts_to(dt, NpyTarget::flag), kind != 'f');
            EXPECT_EQ(npy_dtype_is_native(dt, NpyTarget::float32), kind == 'f' && size == 4);
            EXPECT_EQ(npy_dtype_is_native(dt, NpyTarget::int32), kind == 'i' && size == 4);
            EXPECT_EQ(npy_dtype_is_native(dt, NpyTarget::int64), kind == 'i' && size == 8);
            EXPECT_EQ(npy_dtype_is_native(dt, NpyTarget::flag), size == 1 && (kind == 'b' || kind == 'u'));
            if (size > 1) {
                const NpyDType other = swapped(kind, size);
                for (const NpyTarget t : {NpyTarget::float32, NpyTarget::int32, NpyTarget::int64, NpyTarget::flag}) {
                    EXPECT_FALSE(npy_dtype_is_native(other, t)) << target_name(t);
                }
            }
        }
    }
}

}  // namespace
}  // namespace pidail
