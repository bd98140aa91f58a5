// Caller-sized output and callback structs (src/capi/outputs.hpp) on a
// test-only struct whose first released layout ended after `a`: an older
// caller's shorter struct is accepted and written only as far as it goes;
// a callbacks table that short reads as zero beyond it.
#include "capi/outputs.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "core/error.hpp"

extern "C" {
typedef struct pidail_test_out {
    uint32_t struct_size;
    int32_t a;  // the first release ended here
    double b;   // appended later
} pidail_test_out;
}

namespace pidail::capi {

template <>
constexpr size_t kFirstReleasedSize<pidail_test_out> = offsetof(pidail_test_out, a) + sizeof(int32_t);

namespace {

constexpr unsigned char kGuard = 0xA5;

// A struct's bytes and guard bytes after it, all preset to kGuard.
struct Buffer {
    alignas(pidail_test_out) unsigned char bytes[sizeof(pidail_test_out) + 16];
    explicit Buffer(uint32_t size) {
        std::memset(bytes, kGuard, sizeof bytes);
        std::memcpy(bytes, &size, sizeof size);
    }
    pidail_test_out* out() { return static_cast<pidail_test_out*>(static_cast<void*>(bytes)); }
    bool untouched_from(size_t first) const {
        for (size_t i = first; i < sizeof bytes; ++i) {
            if (bytes[i] != kGuard) return false;
        }
        return true;
    }
};

std::string message_of(uint32_t size) {
    Buffer b(size);
    try {
        check_out_size(b.out(), "pidail_test_out");
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::bad_def);
        return e.what();
    }
    return "";
}

TEST(OutputStructs, AnOlderShorterLayoutIsWrittenOnlyAsFarAsItGoes) {
    Buffer b(8);
    check_out_size(b.out(), "pidail_test_out");
    write_out(b.out(), pidail_test_out{sizeof(pidail_test_out), 42, 2.5});
    EXPECT_EQ(b.out()->struct_size, 8u);
    EXPECT_EQ(b.out()->a, 42);
    EXPECT_TRUE(b.untouched_from(8));
}

TEST(OutputStructs, TheCurrentLayoutGetsEveryField) {
    Buffer b(sizeof(pidail_test_out));
    write_out(b.out(), pidail_test_out{0, 42, 2.5});
    EXPECT_EQ(b.out()->struct_size, sizeof(pidail_test_out));
    EXPECT_EQ(b.out()->b, 2.5);
    EXPECT_TRUE(b.untouched_from(sizeof(pidail_test_out)));
}

TEST(OutputStructs, SizesOutsideTheReleasedLayoutsAreRefused) {
    EXPECT_EQ(message_of(0), "out->struct_size is 0: set it to sizeof(pidail_test_out) or use its _init()");
    EXPECT_EQ(message_of(4), "out->struct_size is 4; a pidail_test_out has 8 to 16 bytes");
    EXPECT_NE(message_of(24).find("the header is newer than the library"), std::string::npos);
    EXPECT_EQ(message_of(8), "");
    EXPECT_EQ(message_of(16), "");
}

TEST(CallbackTables, AShorterTableReadsAsZeroBeyondItsEnd) {
    Buffer b(8);
    b.out()->a = 7;
    const pidail_test_out read = read_caller_struct(b.out(), "callbacks", "pidail_test_out");
    EXPECT_EQ(read.a, 7);
    EXPECT_EQ(read.b, 0.0);  // not the guard bytes beyond the caller's struct
    b.out()->struct_size = 3;
    EXPECT_THROW((void)read_caller_struct(b.out(), "callbacks", "pidail_test_out"), Error);
}

}  // namespace
}  // namespace pidail::capi
