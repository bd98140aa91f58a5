// The exception barrier of the C API: every ErrorKind becomes its status
// code, other exceptions become PIDAIL_ENOMEM or PIDAIL_EINTERNAL, and the
// thread-local message is prefixed with the C function's name.
#include "capi/barrier.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "pidail/errors.h"

namespace pidail::capi {
namespace {

using ::testing::HasSubstr;

std::string last_message() {
    return pidail_last_error_message();
}

// guarded() must itself never throw.
constexpr auto kNothing = [] {};
constexpr auto kThrowInt = [] { throw 1; };
static_assert(noexcept(guarded("f", kNothing)));
static_assert(noexcept(guarded("f", kThrowInt)));

const std::vector<std::pair<ErrorKind, pidail_status>>& kind_table() {
    static const std::vector<std::pair<ErrorKind, pidail_status>> table = {
        {ErrorKind::invalid_argument, PIDAIL_EINVAL},
        {ErrorKind::bad_def, PIDAIL_EDEF},
        {ErrorKind::out_of_memory, PIDAIL_ENOMEM},
        {ErrorKind::shape, PIDAIL_ESHAPE},
        {ErrorKind::state, PIDAIL_ESTATE},
        {ErrorKind::io, PIDAIL_EIO},
        {ErrorKind::format, PIDAIL_EFORMAT},
        {ErrorKind::not_found, PIDAIL_ENOTFOUND},
        {ErrorKind::unsupported, PIDAIL_EUNSUPPORTED},
        {ErrorKind::cancelled, PIDAIL_ECANCELLED},
        {ErrorKind::numeric, PIDAIL_ENUMERIC},
        {ErrorKind::internal, PIDAIL_EINTERNAL},
        {ErrorKind::host, PIDAIL_ERROR},
    };
    return table;
}

TEST(Barrier, StatusOfMapsEveryKind) {
    for (const auto& [kind, status] : kind_table()) {
        EXPECT_EQ(status_of(kind), status) << "ErrorKind " << static_cast<int>(kind);
    }
    // A value outside the enumeration is a bug, not a crash.
    EXPECT_EQ(status_of(static_cast<ErrorKind>(97)), PIDAIL_EINTERNAL);
}

TEST(Barrier, HostStatusesKeepTheirMeaning) {
    // Each code a host's callback may return comes back as itself...
    for (const auto& [kind, status] : kind_table()) EXPECT_EQ(status_of(kind_of(status)), status) << status;
    // ...and a generic or foreign failure is the host's, not a bug in pidail.
    EXPECT_EQ(kind_of(PIDAIL_ERROR), ErrorKind::host);
    EXPECT_EQ(kind_of(1), ErrorKind::host);
    EXPECT_EQ(kind_of(-1000), ErrorKind::host);
    EXPECT_EQ(status_of(kind_of(-1000)), PIDAIL_ERROR);
}

TEST(Barrier, EveryErrorKindBecomesItsStatus) {
    for (const auto& [kind, status] : kind_table()) {
        const ErrorKind thrown = kind;
        const pidail_status got = guarded("pidail_thing_do", [&] { fail(thrown, "value ", 3, " is bad"); });
        EXPECT_EQ(got, status) << "ErrorKind " << static_cast<int>(kind);
        EXPECT_EQ(last_message(), "pidail_thing_do: value 3 is bad");
    }
}

TEST(Barrier, BadAllocBecomesEnomem) {
    EXPECT_EQ(guarded("pidail_alloc", [] { throw std::bad_alloc(); }), PIDAIL_ENOMEM);
    EXPECT_EQ(last_message(), "pidail_alloc: out of memory");
    // Derived classes too.
    EXPECT_EQ(guarded("pidail_alloc_array", [] { throw std::bad_array_new_length(); }), PIDAIL_ENOMEM);
    EXPECT_EQ(last_message(), "pidail_alloc_array: out of memory");
}

TEST(Barrier, StandardExceptionsBecomeEinternalWithTheirMessage) {
    EXPECT_EQ(guarded("pidail_run", [] { throw std::runtime_error("disk on fire"); }), PIDAIL_EINTERNAL);
    EXPECT_EQ(last_message(), "pidail_run: disk on fire");
    EXPECT_EQ(guarded("pidail_index", [] { (void)std::vector<int>(2).at(5); }), PIDAIL_EINTERNAL);
    EXPECT_THAT(last_message(), ::testing::StartsWith("pidail_index: "));
    EXPECT_GT(last_message().size(), std::string("pidail_index: ").size());
}

TEST(Barrier, AnythingElseBecomesEinternal) {
    EXPECT_EQ(guarded("pidail_weird", [] { throw 42; }), PIDAIL_EINTERNAL);
    EXPECT_EQ(last_message(), "pidail_weird: unknown exception");
    EXPECT_EQ(guarded("pidail_weirder", [] { throw "a C string"; }), PIDAIL_EINTERNAL);
    EXPECT_EQ(last_message(), "pidail_weirder: unknown exception");
}

TEST(Barrier, SuccessRunsTheBodyOnceAndLeavesTheLastMessage) {
    ASSERT_EQ(guarded("pidail_first", [] { fail(ErrorKind::shape, "rows differ"); }), PIDAIL_ESHAPE);
    int runs = 0;
    EXPECT_EQ(guarded("pidail_second", [&] { ++runs; }), PIDAIL_OK);
    EXPECT_EQ(runs, 1);
    EXPECT_EQ(last_message(), "pidail_first: rows differ");
    pidail_clear_error();
    EXPECT_EQ(last_message(), "");
    EXPECT_EQ(guarded("pidail_third", [] {}), PIDAIL_OK);
    EXPECT_EQ(last_message(), "");
}

TEST(Barrier, ALaterFailureReplacesTheMessage) {
    ASSERT_EQ(guarded("pidail_a", [] { fail(ErrorKind::io, "a long first message about the disk"); }), PIDAIL_EIO);
    ASSERT_EQ(guarded("pidail_b", [] { fail(ErrorKind::state, "b"); }), PIDAIL_ESTATE);
    EXPECT_EQ(last_message(), "pidail_b: b");
}

TEST(Barrier, MessagesAreThreadLocal) {
    ASSERT_EQ(guarded("pidail_main", [] { fail(ErrorKind::numeric, "main thread"); }), PIDAIL_ENUMERIC);
    std::string other_before;
    std::string other_after;
    pidail_status other_status = PIDAIL_OK;
    std::thread t([&] {
        other_before = last_message();
        other_status = guarded("pidail_worker", [] { fail(ErrorKind::cancelled, "worker thread"); });
        other_after = last_message();
    });
    t.join();
    EXPECT_EQ(other_before, "");
    EXPECT_EQ(other_status, PIDAIL_ECANCELLED);
    EXPECT_EQ(other_after, "pidail_worker: worker thread");
    EXPECT_EQ(last_message(), "pidail_main: main thread");
}

TEST(Barrier, ReportRecordsAndReturnsTheStatus) {
    EXPECT_EQ(report("pidail_direct", PIDAIL_ENOTFOUND, "no key 'x'"), PIDAIL_ENOTFOUND);
    EXPECT_EQ(last_message(), "pidail_direct: no key 'x'");
}

TEST(Barrier, RequireNonNull) {
    const int value = 1;
    EXPECT_NO_THROW(require_non_null(&value, "value"));
    try {
        require_non_null(static_cast<const double*>(nullptr), "out");
        FAIL() << "NULL was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::invalid_argument);
        EXPECT_STREQ(e.what(), "out is NULL");
    }
    EXPECT_EQ(guarded("pidail_null", [] { require_non_null(static_cast<const int*>(nullptr), "ds"); }), PIDAIL_EINVAL);
    EXPECT_EQ(last_message(), "pidail_null: ds is NULL");
}

TEST(Barrier, RequirePath) {
    EXPECT_EQ(require_path("/tmp/a.npz", "path"), "/tmp/a.npz");
    EXPECT_EQ(require_path(" ", "path"), " ");
    for (const char* bad : {static_cast<const char*>(nullptr), ""}) {
        try {
            (void)require_path(bad, "file");
            FAIL() << "a bad path was accepted";
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::invalid_argument);
            EXPECT_STREQ(e.what(), bad == nullptr ? "file is NULL" : "file is an empty string");
        }
    }
}

}  // namespace
}  // namespace pidail::capi
