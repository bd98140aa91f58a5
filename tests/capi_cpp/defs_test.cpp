// The def-struct helpers of the C API (src/capi/defs.hpp), on a test-only
// struct whose first released layout ended after `a`: def_init accepts every
// size from that layout to the current one and writes only that many bytes;
// read_def fills a smaller caller's missing tail with the defaults.
#include "capi/defs.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

#include "core/error.hpp"
#include "pidail/errors.h"
#include "pidail/version.h"

extern "C" {
typedef struct pidail_test_def {
    uint32_t struct_size;
    int32_t a;  // the first release ended here
    double b;   // appended later
} pidail_test_def;
}

namespace pidail::capi {

// A struct that grew after its first release declares that release's size.
template <>
constexpr size_t kFirstReleasedSize<pidail_test_def> = offsetof(pidail_test_def, a) + sizeof(int32_t);

template <>
struct DefTraits<pidail_test_def> {
    static constexpr const char* name = "pidail_test_def";
    static pidail_test_def defaults() {
        pidail_test_def d{};
        d.struct_size = sizeof d;
        d.a = 7;
        d.b = 2.5;
        return d;
    }
};

}  // namespace pidail::capi

// The exported initialiser, as a real def defines it.
PIDAIL_DEFINE_DEF_INIT(test);

namespace pidail::capi {
namespace {

using ::testing::HasSubstr;

constexpr size_t kMin = kFirstReleasedSize<pidail_test_def>;
constexpr size_t kFull = sizeof(pidail_test_def);
constexpr unsigned char kGuard = 0xA5;

static_assert(kMin == 8 && kFull == 16, "the test struct has the layout the tests assume");

std::string last_message() {
    return pidail_last_error_message();
}

// Room for a def and guard bytes after it, all preset to kGuard.
struct Buffer {
    alignas(pidail_test_def) unsigned char bytes[kFull + 32];
    Buffer() { std::memset(bytes, kGuard, sizeof bytes); }
    pidail_test_def* def() { return static_cast<pidail_test_def*>(static_cast<void*>(bytes)); }
    bool untouched_from(size_t first) const {
        for (size_t i = first; i < sizeof bytes; ++i) {
            if (bytes[i] != kGuard) return false;
        }
        return true;
    }
};

// The defaults as def_init should write them for `size` bytes.
pidail_test_def expected_defaults(size_t size) {
    pidail_test_def d = DefTraits<pidail_test_def>::defaults();
    d.struct_size = static_cast<uint32_t>(size);
    return d;
}

TEST(DefInit, AcceptsEverySizeFromTheFirstLayoutToTheCurrentOne) {
    for (size_t size = kMin; size <= kFull; ++size) {
        SCOPED_TRACE(size);
        Buffer buf;
        ASSERT_EQ(pidail_test_def_init(buf.def(), size), PIDAIL_OK) << last_message();
        const pidail_test_def expected = expected_defaults(size);
        EXPECT_EQ(std::memcmp(buf.bytes, &expected, size), 0);
        EXPECT_TRUE(buf.untouched_from(size)) << "def_init wrote past the given size";
        uint32_t struct_size = 0;
        int32_t a = 0;
        std::memcpy(&struct_size, buf.bytes, sizeof struct_size);
        std::memcpy(&a, buf.bytes + offsetof(pidail_test_def, a), sizeof a);
        EXPECT_EQ(struct_size, size);
        EXPECT_EQ(a, 7);
    }
}

TEST(DefInit, CurrentSizeFillsEveryField) {
    pidail_test_def def;
    std::memset(&def, 0xFF, sizeof def);
    ASSERT_EQ(pidail_test_def_init(&def, sizeof def), PIDAIL_OK);
    EXPECT_EQ(def.struct_size, sizeof def);
    EXPECT_EQ(def.a, 7);
    EXPECT_EQ(def.b, 2.5);
}

TEST(DefInit, OldLayoutIntoAnExactlySizedBlock) {
    // A caller compiled against the first release allocates only kMin bytes;
    // under AddressSanitizer a write past them fails the test.
    void* block = std::malloc(kMin);
    ASSERT_NE(block, nullptr);
    const std::unique_ptr<void, decltype(&std::free)> owner(block, &std::free);
    ASSERT_EQ(pidail_test_def_init(static_cast<pidail_test_def*>(block), kMin), PIDAIL_OK);
    const pidail_test_def expected = expected_defaults(kMin);
    EXPECT_EQ(std::memcmp(block, &expected, kMin), 0);
}

TEST(DefInit, ZeroSizeIsABadDef) {
    Buffer buf;
    EXPECT_EQ(pidail_test_def_init(buf.def(), 0), PIDAIL_EDEF);
    EXPECT_EQ(last_message(),
              "pidail_test_def_init: size is 0: initialise the pidail_test_def with pidail_test_def_init()");
    EXPECT_TRUE(buf.untouched_from(0));
}

TEST(DefInit, TooSmallIsABadDef) {
    for (const size_t size : {size_t{1}, size_t{4}, kMin - 1}) {
        SCOPED_TRACE(size);
        Buffer buf;
        EXPECT_EQ(pidail_test_def_init(buf.def(), size), PIDAIL_EDEF);
        EXPECT_EQ(last_message(), "pidail_test_def_init: size is " + std::to_string(size) +
                                      "; a pidail_test_def has 8 to 16 bytes (uninitialised? use "
                                      "pidail_test_def_init())");
        EXPECT_TRUE(buf.untouched_from(0));
    }
}

TEST(DefInit, TooLargeIsABadDef) {
    for (const size_t size : {kFull + 1, size_t{1000}, std::numeric_limits<size_t>::max()}) {
        SCOPED_TRACE(size);
        Buffer buf;
        EXPECT_EQ(pidail_test_def_init(buf.def(), size), PIDAIL_EDEF);
        EXPECT_EQ(last_message(), "pidail_test_def_init: size is " + std::to_string(size) + " but pidail " +
                                      PIDAIL_VERSION_STRING +
                                      " knows pidail_test_def structs of at most 16 bytes: the header is "
                                      "newer than the library");
        EXPECT_TRUE(buf.untouched_from(0));
    }
}

TEST(DefInit, NullDefIsInvalid) {
    EXPECT_EQ(pidail_test_def_init(nullptr, kFull), PIDAIL_EINVAL);
    EXPECT_EQ(last_message(), "pidail_test_def_init: def is NULL");
}

TEST(DefInit, ReportsTheGivenFunctionName) {
    Buffer buf;
    EXPECT_EQ(def_init("pidail_other_def_init", buf.def(), 0), PIDAIL_EDEF);
    EXPECT_THAT(last_message(), ::testing::StartsWith("pidail_other_def_init: size is 0"));
    EXPECT_EQ(def_init("pidail_other_def_init", buf.def(), kFull), PIDAIL_OK);
    EXPECT_EQ(buf.def()->a, 7);
}

TEST(ReadDef, NullMeansDefaults) {
    const pidail_test_def d = read_def<pidail_test_def>(nullptr);
    EXPECT_EQ(d.struct_size, kFull);
    EXPECT_EQ(d.a, 7);
    EXPECT_EQ(d.b, 2.5);
}

TEST(ReadDef, CurrentLayoutIsCopied) {
    pidail_test_def user{};
    ASSERT_EQ(pidail_test_def_init(&user, sizeof user), PIDAIL_OK);
    user.a = -3;
    user.b = 0.125;
    const pidail_test_def d = read_def(&user);
    EXPECT_EQ(d.struct_size, kFull);
    EXPECT_EQ(d.a, -3);
    EXPECT_EQ(d.b, 0.125);
}

TEST(ReadDef, OldLayoutGetsTheDefaultTail) {
    // Exactly kMin bytes, as an old caller would have them: the missing `b`
    // must come from the defaults, and nothing past kMin may be read.
    void* block = std::malloc(kMin);
    ASSERT_NE(block, nullptr);
    const std::unique_ptr<void, decltype(&std::free)> owner(block, &std::free);
    const uint32_t size = kMin;
    const int32_t a = -11;
    std::memcpy(block, &size, sizeof size);
    std::memcpy(static_cast<unsigned char*>(block) + offsetof(pidail_test_def, a), &a, sizeof a);
    const pidail_test_def d = read_def(static_cast<const pidail_test_def*>(block));
    EXPECT_EQ(d.struct_size, kFull);
    EXPECT_EQ(d.a, -11);
    EXPECT_EQ(d.b, 2.5);
}

TEST(ReadDef, InitThenReadGivesTheDefaultsAtEverySize) {
    for (size_t size = kMin; size <= kFull; size += 8) {
        Buffer buf;
        ASSERT_EQ(pidail_test_def_init(buf.def(), size), PIDAIL_OK);
        const pidail_test_def d = read_def(buf.def());
        EXPECT_EQ(d.struct_size, kFull);
        EXPECT_EQ(d.a, 7);
        EXPECT_EQ(d.b, 2.5);
    }
}

// read_def throws; the shim's barrier turns that into PIDAIL_EDEF.
void expect_bad_struct_size(uint32_t size, const std::string& message) {
    SCOPED_TRACE(size);
    pidail_test_def user = DefTraits<pidail_test_def>::defaults();
    user.struct_size = size;
    try {
        (void)read_def(&user);
        FAIL() << "struct_size " << size << " was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::bad_def);
        EXPECT_EQ(std::string(e.what()), message);
    }
    EXPECT_EQ(guarded("pidail_thing_make", [&] { (void)read_def(&user); }), PIDAIL_EDEF);
    EXPECT_EQ(last_message(), "pidail_thing_make: " + message);
}

TEST(ReadDef, ChecksStructSize) {
    expect_bad_struct_size(0, "def->struct_size is 0: initialise the pidail_test_def with pidail_test_def_init()");
    expect_bad_struct_size(7,
                           "def->struct_size is 7; a pidail_test_def has 8 to 16 bytes (uninitialised? use "
                           "pidail_test_def_init())");
    expect_bad_struct_size(17, std::string("def->struct_size is 17 but pidail ") + PIDAIL_VERSION_STRING +
                                   " knows pidail_test_def structs of at most 16 bytes: the header is newer "
                                   "than the library");
    expect_bad_struct_size(0xA5A5A5A5u, std::string("def->struct_size is 2779096485 but pidail ") +
                                            PIDAIL_VERSION_STRING +
                                            " knows pidail_test_def structs of at most 16 bytes: the header "
                                            "is newer than the library");
}

}  // namespace
}  // namespace pidail::capi
