/* A tiny assertion harness for the C API tests.
 *
 *   CHECK(cond)                    count a failure when cond is false
 *   CHECK_STATUS(call, expected)   run call, compare its pidail_status
 *   CHECK_MESSAGE_HAS(fragment)    the thread's last error message contains fragment
 *   REQUIRE(cond), REQUIRE_STATUS  the same, but stop the program on failure
 *                                  (for preconditions whose failure would crash later checks)
 *   RUN(test_function)             run a void(void) test, naming it in the output
 *   return check_summary();        print the totals; 0 when every check passed
 *
 * Every failure prints file:line, the expression and, for statuses, both status
 * strings and pidail_last_error_message(). The counters are not thread-safe:
 * checks run on the main thread only (worker threads record, the main thread checks).
 */
#ifndef PIDAIL_TESTS_CAPI_CHECK_H
#define PIDAIL_TESTS_CAPI_CHECK_H

#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int check_total_ = 0;
static int check_failed_ = 0;
static const char* check_current_test_ = "";

static inline void check_fail_header_(const char* file, int line) {
    ++check_failed_;
    fprintf(stderr, "%s:%d: FAILED in %s\n", file, line, check_current_test_);
}

static inline int check_true_(int ok, const char* expression, const char* file, int line) {
    ++check_total_;
    if (!ok) {
        check_fail_header_(file, line);
        fprintf(stderr, "    CHECK(%s)\n    last error: \"%s\"\n", expression, pidail_last_error_message());
    }
    return ok;
}

static inline int check_status_(pidail_status got, pidail_status want, const char* call, const char* expected,
                                const char* file, int line) {
    ++check_total_;
    if (got != want) {
        check_fail_header_(file, line);
        fprintf(stderr, "    CHECK_STATUS(%s, %s)\n    got %d (%s), expected %d (%s)\n    last error: \"%s\"\n", call,
                expected, (int)got, pidail_status_string(got), (int)want, pidail_status_string(want),
                pidail_last_error_message());
        return 0;
    }
    return 1;
}

static inline int check_message_has_(const char* fragment, const char* file, int line) {
    const char* message = pidail_last_error_message();
    ++check_total_;
    if (message == NULL || strstr(message, fragment) == NULL) {
        check_fail_header_(file, line);
        fprintf(stderr, "    CHECK_MESSAGE_HAS(\"%s\")\n    last error: \"%s\"\n", fragment,
                message ? message : "(NULL)");
        return 0;
    }
    return 1;
}

static inline int check_summary(void) {
    if (check_failed_ == 0) {
        printf("all %d checks passed\n", check_total_);
        return EXIT_SUCCESS;
    }
    printf("%d of %d checks FAILED\n", check_failed_, check_total_);
    return EXIT_FAILURE;
}

static inline void check_abort_(void) {
    fprintf(stderr, "    (required check failed: stopping)\n");
    (void)check_summary();
    exit(EXIT_FAILURE);
}

/* An address no library call may write into an out-parameter: a failed call
 * must leave the caller's pointer at this value. SENTINEL(pidail_env) etc. */
static inline void* check_sentinel_(void) {
    static union {
        long double ld;
        void* p;
        long long ll;
    } storage;
    return &storage;
}
#define SENTINEL(type) ((type*)check_sentinel_())

#define CHECK(cond) check_true_(!!(cond), #cond, __FILE__, __LINE__)
#define CHECK_STATUS(call, expected) check_status_((call), (expected), #call, #expected, __FILE__, __LINE__)
#define CHECK_MESSAGE_HAS(fragment) check_message_has_((fragment), __FILE__, __LINE__)
#define REQUIRE(cond)                     \
    do {                                  \
        if (!CHECK(cond)) check_abort_(); \
    } while (0)
#define REQUIRE_STATUS(call, expected)                     \
    do {                                                   \
        if (!CHECK_STATUS(call, expected)) check_abort_(); \
    } while (0)
#define RUN(test)                    \
    do {                             \
        check_current_test_ = #test; \
        test();                      \
        check_current_test_ = "";    \
    } while (0)

#endif /* PIDAIL_TESTS_CAPI_CHECK_H */
