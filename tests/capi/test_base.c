/* Base API: pinned status codes, status strings, versions, and the
 * thread-local last-error message. */
#define _POSIX_C_SOURCE 200809L

#include <limits.h>
#include <pidail/pidail.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "check.h"

/* A failure whose message names `obs_dim` and its value. */
static pidail_status fail_with_obs_dim(int32_t obs_dim) {
    pidail_dataset* ds = NULL;
    const pidail_status s = pidail_dataset_create(&ds, obs_dim, PIDAIL_ACTION_DISCRETE, 2);
    if (s == PIDAIL_OK) pidail_dataset_free(ds);
    return s;
}

static void test_last_error_starts_empty(void) {
    /* Must run before any other pidail call on the main thread. */
    const char* m = pidail_last_error_message();
    CHECK(m != NULL);
    CHECK(m != NULL && m[0] == '\0');
}

static void test_status_values_are_pinned(void) {
    CHECK(sizeof(pidail_status) == 4);
    CHECK((pidail_status)-1 < 0);
    CHECK(PIDAIL_OK == 0);
    CHECK(PIDAIL_ERROR == -1);
    CHECK(PIDAIL_EINVAL == -2);
    CHECK(PIDAIL_EDEF == -3);
    CHECK(PIDAIL_ENOMEM == -4);
    CHECK(PIDAIL_ESHAPE == -5);
    CHECK(PIDAIL_ESTATE == -6);
    CHECK(PIDAIL_EIO == -7);
    CHECK(PIDAIL_EFORMAT == -8);
    CHECK(PIDAIL_ENOTFOUND == -9);
    CHECK(PIDAIL_EUNSUPPORTED == -10);
    CHECK(PIDAIL_ECANCELLED == -11);
    CHECK(PIDAIL_ENUMERIC == -12);
    CHECK(PIDAIL_EINTERNAL == -13);
}

static void test_status_strings(void) {
    static const pidail_status codes[] = {PIDAIL_OK,       PIDAIL_ERROR,     PIDAIL_EINVAL,       PIDAIL_EDEF,
                                          PIDAIL_ENOMEM,   PIDAIL_ESHAPE,    PIDAIL_ESTATE,       PIDAIL_EIO,
                                          PIDAIL_EFORMAT,  PIDAIL_ENOTFOUND, PIDAIL_EUNSUPPORTED, PIDAIL_ECANCELLED,
                                          PIDAIL_ENUMERIC, PIDAIL_EINTERNAL};
    static const pidail_status unknown[] = {1, 2, 100, -14, -100, INT32_MIN, INT32_MAX};
    const size_t n = sizeof codes / sizeof codes[0];
    size_t i, j;
    for (i = 0; i < n; ++i) {
        const char* s = pidail_status_string(codes[i]);
        CHECK(s != NULL);
        if (s == NULL) continue;
        CHECK(s[0] != '\0');
        CHECK(strcmp(s, "unknown status") != 0);
        /* A constant: the same pointer every time. */
        CHECK(pidail_status_string(codes[i]) == s);
        for (j = 0; j < i; ++j) {
            const char* other = pidail_status_string(codes[j]);
            if (other != NULL) CHECK(strcmp(s, other) != 0);
        }
    }
    CHECK(strcmp(pidail_status_string(PIDAIL_EINVAL), "invalid argument") == 0);
    for (i = 0; i < sizeof unknown / sizeof unknown[0]; ++i) {
        const char* s = pidail_status_string(unknown[i]);
        CHECK(s != NULL && strcmp(s, "unknown status") == 0);
    }
}

static void test_version(void) {
    char expected[64];
    const char* s = pidail_version_string();
    CHECK(PIDAIL_VERSION_NUMBER == PIDAIL_VERSION_MAJOR * 10000 + PIDAIL_VERSION_MINOR * 100 + PIDAIL_VERSION_PATCH);
    CHECK(pidail_version_number() == (uint32_t)PIDAIL_VERSION_NUMBER);
    CHECK(s != NULL);
    CHECK(s != NULL && strcmp(s, PIDAIL_VERSION_STRING) == 0);
    snprintf(expected, sizeof expected, "%d.%d.%d", PIDAIL_VERSION_MAJOR, PIDAIL_VERSION_MINOR, PIDAIL_VERSION_PATCH);
    CHECK(strcmp(PIDAIL_VERSION_STRING, expected) == 0);
    CHECK(pidail_version_string() == s); /* a static string */
    CHECK(PIDAIL_VERSION_MINOR < 100 && PIDAIL_VERSION_PATCH < 100);
}

static void test_abi_version(void) {
    const uint32_t want =
        PIDAIL_VERSION_MAJOR == 0 ? (uint32_t)PIDAIL_VERSION_MINOR : (uint32_t)PIDAIL_VERSION_MAJOR << 16;
    CHECK(pidail_abi_version() == PIDAIL_ABI_VERSION);
    CHECK(PIDAIL_ABI_VERSION == want);
    CHECK((PIDAIL_ABI_VERSION >> 16) == (uint32_t)PIDAIL_VERSION_MAJOR);
}

static void test_message_names_the_argument(void) {
    pidail_dataset* ds = NULL;
    CHECK_STATUS(pidail_dataset_create(NULL, 3, PIDAIL_ACTION_DISCRETE, 2), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("pidail_dataset_create");
    CHECK_MESSAGE_HAS("out");
    CHECK_STATUS(pidail_dataset_create(&ds, -7, PIDAIL_ACTION_DISCRETE, 2), PIDAIL_EINVAL);
    CHECK(ds == NULL);
    CHECK_MESSAGE_HAS("obs_dim");
    CHECK_MESSAGE_HAS("-7");
}

static void test_clear_error(void) {
    CHECK_STATUS(fail_with_obs_dim(0), PIDAIL_EINVAL);
    CHECK(pidail_last_error_message()[0] != '\0');
    pidail_clear_error();
    CHECK(pidail_last_error_message() != NULL);
    CHECK(strcmp(pidail_last_error_message(), "") == 0);
    pidail_clear_error(); /* clearing twice is harmless */
    CHECK(strcmp(pidail_last_error_message(), "") == 0);
}

static void test_success_does_not_clear(void) {
    char before[512];
    pidail_dataset* ds = NULL;
    pidail_dataset_view v;
    CHECK_STATUS(fail_with_obs_dim(-42), PIDAIL_EINVAL);
    snprintf(before, sizeof before, "%s", pidail_last_error_message());
    CHECK(strstr(before, "-42") != NULL);
    REQUIRE_STATUS(pidail_dataset_create(&ds, 2, PIDAIL_ACTION_CONTINUOUS, 1), PIDAIL_OK);
    memset(&v, 0, sizeof v);
    v.struct_size = sizeof v;
    CHECK_STATUS(pidail_dataset_view_get(ds, &v), PIDAIL_OK);
    pidail_dataset_free(ds);
    (void)pidail_version_number();
    (void)pidail_status_string(PIDAIL_OK);
    CHECK(strcmp(pidail_last_error_message(), before) == 0);
    /* A later failure replaces the message. */
    CHECK_STATUS(fail_with_obs_dim(-43), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("-43");
    CHECK(strstr(pidail_last_error_message(), "-42") == NULL);
}

/* ---- thread-locality ------------------------------------------------------ */

typedef struct thread_record {
    int32_t bad_value; /* the obs_dim this thread fails with */
    int rounds;
    int initial_empty; /* its message was "" before its first failure */
    int statuses_ok;   /* every failure returned PIDAIL_EINVAL */
    int messages_own;  /* every message named this thread's own value */
    char last_message[512];
} thread_record;

static void* thread_body(void* arg) {
    thread_record* r = (thread_record*)arg;
    char own[32];
    int i;
    snprintf(own, sizeof own, "obs_dim is %d;", (int)r->bad_value);
    r->initial_empty = pidail_last_error_message() != NULL && pidail_last_error_message()[0] == '\0';
    r->statuses_ok = 1;
    r->messages_own = 1;
    for (i = 0; i < r->rounds; ++i) {
        if (fail_with_obs_dim(r->bad_value) != PIDAIL_EINVAL) r->statuses_ok = 0;
        if (strstr(pidail_last_error_message(), own) == NULL) r->messages_own = 0;
    }
    snprintf(r->last_message, sizeof r->last_message, "%s", pidail_last_error_message());
    return NULL;
}

static void test_failure_on_other_thread_keeps_this_message(void) {
    char mine[512];
    pthread_t thread;
    thread_record r;
    CHECK_STATUS(fail_with_obs_dim(-1111), PIDAIL_EINVAL);
    snprintf(mine, sizeof mine, "%s", pidail_last_error_message());
    memset(&r, 0, sizeof r);
    r.bad_value = -2222;
    r.rounds = 1;
    REQUIRE(pthread_create(&thread, NULL, thread_body, &r) == 0);
    REQUIRE(pthread_join(thread, NULL) == 0);
    CHECK(r.initial_empty); /* the main thread's failure is not visible there */
    CHECK(r.statuses_ok);
    CHECK(r.messages_own);
    CHECK(strstr(r.last_message, "-2222") != NULL);
    CHECK(strcmp(pidail_last_error_message(), mine) == 0);
    CHECK(strstr(pidail_last_error_message(), "-2222") == NULL);
}

static void test_cleared_message_stays_cleared_during_other_thread_failure(void) {
    pthread_t thread;
    thread_record r;
    CHECK_STATUS(fail_with_obs_dim(-5), PIDAIL_EINVAL);
    pidail_clear_error();
    memset(&r, 0, sizeof r);
    r.bad_value = -3333;
    r.rounds = 3;
    REQUIRE(pthread_create(&thread, NULL, thread_body, &r) == 0);
    REQUIRE(pthread_join(thread, NULL) == 0);
    CHECK(r.statuses_ok && r.messages_own);
    CHECK(strcmp(pidail_last_error_message(), "") == 0);
}

static void test_concurrent_failures_keep_their_own_messages(void) {
    enum { kThreads = 8 };
    pthread_t threads[kThreads];
    thread_record records[kThreads];
    int i;
    for (i = 0; i < kThreads; ++i) {
        memset(&records[i], 0, sizeof records[i]);
        records[i].bad_value = -100000 - i;
        records[i].rounds = 500;
        REQUIRE(pthread_create(&threads[i], NULL, thread_body, &records[i]) == 0);
    }
    for (i = 0; i < kThreads; ++i) REQUIRE(pthread_join(threads[i], NULL) == 0);
    for (i = 0; i < kThreads; ++i) {
        char own[32];
        snprintf(own, sizeof own, "%d", (int)records[i].bad_value);
        CHECK(records[i].initial_empty);
        CHECK(records[i].statuses_ok);
        CHECK(records[i].messages_own);
        CHECK(strstr(records[i].last_message, own) != NULL);
    }
}

int main(void) {
    RUN(test_last_error_starts_empty);
    RUN(test_status_values_are_pinned);
    RUN(test_status_strings);
    RUN(test_version);
    RUN(test_abi_version);
    RUN(test_message_names_the_argument);
    RUN(test_clear_error);
    RUN(test_success_does_not_clear);
    RUN(test_failure_on_other_thread_keeps_this_message);
    RUN(test_cleared_message_stays_cleared_during_other_thread_failure);
    RUN(test_concurrent_failures_keep_their_own_messages);
    return check_summary();
}
