// pidail::Error, pidail::message and pidail::fail.
#include "core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace pidail {
namespace {

const std::vector<ErrorKind>& all_kinds() {
    static const std::vector<ErrorKind> kinds = {
        ErrorKind::invalid_argument,
        ErrorKind::bad_def,
        ErrorKind::out_of_memory,
        ErrorKind::shape,
        ErrorKind::state,
        ErrorKind::io,
        ErrorKind::format,
        ErrorKind::not_found,
        ErrorKind::unsupported,
        ErrorKind::cancelled,
        ErrorKind::numeric,
        ErrorKind::internal,
        ErrorKind::host,
    };
    return kinds;
}

TEST(Error, CarriesKindAndMessage) {
    for (const ErrorKind kind : all_kinds()) {
        const Error e(kind, "the message");
        EXPECT_EQ(e.kind(), kind);
        EXPECT_STREQ(e.what(), "the message");
    }
}

TEST(Error, IsARuntimeError) {
    try {
        throw Error(ErrorKind::shape, "rows differ");
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "rows differ");
        return;
    }
    FAIL() << "pidail::Error was not caught as std::runtime_error";
}

TEST(Message, ConcatenatesMixedParts) {
    const std::string name = "obs";
    EXPECT_EQ(message(name, "[", 3, "][", uint64_t{7}, "] is ", int64_t{-12}, " ", 'x', " ", true),
              "obs[3][7] is -12 x 1");
    EXPECT_EQ(message("just text"), "just text");
    EXPECT_EQ(message(std::numeric_limits<int64_t>::max()), "9223372036854775807");
    EXPECT_EQ(message(std::numeric_limits<uint64_t>::max()), "18446744073709551615");
}

TEST(Message, ShortFloatsAreNotPadded) {
    EXPECT_EQ(message(0.5f), "0.5");
    EXPECT_EQ(message(2.0f), "2");
    EXPECT_EQ(message(-1.25), "-1.25");
    EXPECT_EQ(message(0.1f), "0.100000001");
    EXPECT_EQ(message(1e-30f), "1e-30");
}

// Nine significant digits identify every float, so a bad value one ulp away
// from a good one still reads differently and parses back to itself.
TEST(Message, FloatsRoundTrip) {
    const std::vector<float> values = {
        0.1f,
        1.0f / 3.0f,
        std::nextafter(1.0f, 2.0f),
        std::nextafter(1.0f, 0.0f),
        16777217.0f,  // rounds to 16777216
        123456.789f,
        -7.654321e-12f,
        std::numeric_limits<float>::max(),
        std::numeric_limits<float>::min(),
        std::numeric_limits<float>::denorm_min(),
        std::numeric_limits<float>::epsilon(),
    };
    for (const float v : values) {
        const std::string text = message(v);
        char* end = nullptr;
        const float parsed = std::strtof(text.c_str(), &end);
        EXPECT_EQ(*end, '\0') << text;
        EXPECT_EQ(parsed, v) << "'" << text << "' does not parse back to the float it shows";
    }
    EXPECT_NE(message(std::nextafter(1.0f, 2.0f)), message(1.0f));
    EXPECT_NE(message(std::nextafter(0.1f, 1.0f)), message(0.1f));
}

TEST(Message, NonFiniteFloats) {
    EXPECT_EQ(message(std::numeric_limits<float>::infinity()), "inf");
    EXPECT_EQ(message(-std::numeric_limits<float>::infinity()), "-inf");
    EXPECT_EQ(message(std::numeric_limits<float>::quiet_NaN()), "nan");
}

TEST(Fail, ThrowsErrorWithKindAndFormattedMessage) {
    for (const ErrorKind kind : all_kinds()) {
        try {
            fail(kind, "value ", 42, " of '", std::string("x"), "' is ", 0.25f);
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), kind);
            EXPECT_STREQ(e.what(), "value 42 of 'x' is 0.25");
            continue;
        }
        ADD_FAILURE() << "fail() returned";
    }
}

TEST(Fail, MessageAloneIsAllowed) {
    try {
        fail(ErrorKind::state, "poisoned");
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::state);
        EXPECT_STREQ(e.what(), "poisoned");
        return;
    }
    FAIL() << "fail() returned";
}

}  // namespace
}  // namespace pidail
