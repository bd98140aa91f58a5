/* pidail_dataset_view_get: the struct_size check, and what every column
 * holds for datasets built episode by episode. */
#define _POSIX_C_SOURCE 200809L

#include <pidail/pidail.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"

/* A view with room after it, to catch writes past the size the caller gave. */
typedef struct padded_view {
    pidail_dataset_view view;
    unsigned char tail[64];
} padded_view;

static void expect_view_rejected(const pidail_dataset* ds, uint32_t struct_size) {
    padded_view pv;
    padded_view before;
    char expected[64];
    memset(&pv, 0xA5, sizeof pv);
    pv.view.struct_size = struct_size;
    memcpy(&before, &pv, sizeof pv);
    snprintf(expected, sizeof expected, "struct_size is %u", (unsigned)struct_size);
    pidail_clear_error();
    CHECK_STATUS(pidail_dataset_view_get(ds, &pv.view), PIDAIL_EDEF);
    CHECK_MESSAGE_HAS("pidail_dataset_view_get");
    CHECK_MESSAGE_HAS(expected);
    CHECK(memcmp(&pv, &before, sizeof pv) == 0); /* nothing written, not even struct_size */
}

static void test_struct_size_checked(void) {
    static const int64_t lengths[] = {2};
    pidail_dataset* ds = dataset_make(2, PIDAIL_ACTION_DISCRETE, 2, lengths, 1, false, 1);
    expect_view_rejected(ds, 0);
    expect_view_rejected(ds, 1);
    expect_view_rejected(ds, 4);
    expect_view_rejected(ds, (uint32_t)sizeof(pidail_dataset_view) - 8);
    expect_view_rejected(ds, (uint32_t)sizeof(pidail_dataset_view) - 1);
    expect_view_rejected(ds, (uint32_t)sizeof(pidail_dataset_view) + 1);
    expect_view_rejected(ds, (uint32_t)sizeof(pidail_dataset_view) + 8);
    expect_view_rejected(ds, UINT32_MAX);
    pidail_dataset_free(ds);
}

static void test_exact_size_fills_nothing_beyond(void) {
    static const int64_t lengths[] = {2};
    pidail_dataset* ds = dataset_make(2, PIDAIL_ACTION_DISCRETE, 2, lengths, 1, false, 1);
    padded_view pv;
    unsigned char tail[sizeof pv.tail];
    memset(&pv, 0xA5, sizeof pv);
    memcpy(tail, pv.tail, sizeof tail);
    pv.view.struct_size = sizeof pv.view;
    CHECK_STATUS(pidail_dataset_view_get(ds, &pv.view), PIDAIL_OK);
    CHECK(pv.view.struct_size == sizeof pv.view);
    CHECK(pv.view.size == 2);
    CHECK(memcmp(pv.tail, tail, sizeof tail) == 0);
    pidail_dataset_free(ds);
}

static void test_null_arguments(void) {
    static const int64_t lengths[] = {1};
    pidail_dataset* ds = dataset_make(1, PIDAIL_ACTION_CONTINUOUS, 1, lengths, 1, false, 1);
    pidail_dataset_view v;
    pidail_dataset_view before;
    memset(&v, 0x5A, sizeof v);
    v.struct_size = sizeof v;
    memcpy(&before, &v, sizeof v);
    CHECK_STATUS(pidail_dataset_view_get(NULL, &v), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("ds is NULL");
    CHECK(memcmp(&v, &before, sizeof v) == 0);
    CHECK_STATUS(pidail_dataset_view_get(ds, NULL), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("out is NULL");
    pidail_dataset_free(ds);
}

/* Checks every column of `v` against the episodes it was built from:
 * episode i has seed seed0 + i, lengths[i] steps, is terminated when i is
 * even (truncated otherwise), and has demonstrator i % 3 (dataset_make). */
static void check_columns(const pidail_dataset_view* v, const int64_t* lengths, int n_episodes, int32_t seed0,
                          bool with_deviated) {
    int64_t row = 0;
    int i;
    CHECK(v->obs != NULL && v->next_obs != NULL && v->rewards != NULL);
    CHECK(v->terminated != NULL && v->truncated != NULL);
    CHECK(v->episode != NULL && v->step != NULL && v->demonstrator != NULL);
    if (v->kind == PIDAIL_ACTION_DISCRETE) {
        CHECK(v->discrete_actions != NULL);
        CHECK(v->continuous_actions == NULL);
    } else {
        CHECK(v->discrete_actions == NULL);
        CHECK(v->continuous_actions != NULL);
    }
    CHECK((v->deviated != NULL) == with_deviated);
    CHECK(v->episode_count == n_episodes);
    for (i = 0; i < n_episodes; ++i) {
        episode e;
        int64_t t;
        const int32_t n = v->kind == PIDAIL_ACTION_DISCRETE ? v->action_count : v->action_dim;
        episode_make(&e, lengths[i], v->obs_dim, v->kind, n, seed0 + i);
        for (t = 0; t < e.steps; ++t, ++row) {
            const size_t d = (size_t)v->obs_dim;
            const int last = t == e.steps - 1;
            REQUIRE(row < v->size);
            /* obs row is s_t and next_obs row is s_{t+1}: T+1 observations
               become T aligned pairs. */
            CHECK(memcmp(v->obs + (size_t)row * d, e.obs + (size_t)t * d, d * sizeof(float)) == 0);
            CHECK(memcmp(v->next_obs + (size_t)row * d, e.obs + (size_t)(t + 1) * d, d * sizeof(float)) == 0);
            if (v->kind == PIDAIL_ACTION_DISCRETE) {
                CHECK(v->discrete_actions[row] == e.discrete_actions[t]);
            } else {
                const size_t a = (size_t)v->action_dim;
                CHECK(memcmp(v->continuous_actions + (size_t)row * a, e.continuous_actions + (size_t)t * a,
                             a * sizeof(float)) == 0);
            }
            CHECK(v->rewards[row] == e.rewards[t]);
            CHECK(v->episode[row] == i);
            CHECK(v->step[row] == t);
            CHECK(v->demonstrator[row] == i % 3);
            CHECK(v->terminated[row] == (last && i % 2 == 0 ? 1 : 0));
            CHECK(v->truncated[row] == (last && i % 2 == 1 ? 1 : 0));
            if (with_deviated && v->deviated != NULL) CHECK(v->deviated[row] == e.deviated[t]);
        }
        episode_free(&e);
    }
    CHECK(row == v->size);
}

static void test_discrete_columns(void) {
    static const int64_t lengths[] = {4, 1, 3};
    pidail_dataset* ds = dataset_make(3, PIDAIL_ACTION_DISCRETE, 5, lengths, 3, false, 7);
    const pidail_dataset_view v = view_of(ds);
    CHECK(v.struct_size == sizeof v);
    CHECK(v.size == 8);
    CHECK(v.obs_dim == 3);
    CHECK(v.kind == PIDAIL_ACTION_DISCRETE);
    CHECK(v.action_dim == 1);
    CHECK(v.action_count == 5);
    check_columns(&v, lengths, 3, 7, false);
    /* Spot-check the alignment with literal values: episode 1 has one step,
       so s_0 is obs row 4 and s_1 is next_obs row 4. */
    CHECK(v.obs[4 * 3 + 0] == 8000.0f);
    CHECK(v.next_obs[4 * 3 + 0] == 8010.0f);
    CHECK(v.next_obs[4 * 3 + 2] == 8010.25f);
    pidail_dataset_free(ds);
}

static void test_continuous_columns_with_deviated(void) {
    static const int64_t lengths[] = {2, 5, 1, 2};
    pidail_dataset* ds = dataset_make(2, PIDAIL_ACTION_CONTINUOUS, 3, lengths, 4, true, 30);
    const pidail_dataset_view v = view_of(ds);
    CHECK(v.size == 10);
    CHECK(v.obs_dim == 2);
    CHECK(v.kind == PIDAIL_ACTION_CONTINUOUS);
    CHECK(v.action_dim == 3);
    CHECK(v.action_count == 0);
    check_columns(&v, lengths, 4, 30, true);
    pidail_dataset_free(ds);
}

static void test_continuous_columns_without_deviated(void) {
    static const int64_t lengths[] = {3, 3};
    pidail_dataset* ds = dataset_make(1, PIDAIL_ACTION_CONTINUOUS, 1, lengths, 2, false, 2);
    const pidail_dataset_view v = view_of(ds);
    CHECK(v.deviated == NULL);
    check_columns(&v, lengths, 2, 2, false);
    pidail_dataset_free(ds);
}

static void test_discrete_with_deviated(void) {
    static const int64_t lengths[] = {6, 2};
    pidail_dataset* ds = dataset_make(4, PIDAIL_ACTION_DISCRETE, 2, lengths, 2, true, 4);
    const pidail_dataset_view v = view_of(ds);
    check_columns(&v, lengths, 2, 4, true);
    pidail_dataset_free(ds);
}

static void test_empty_view(void) {
    pidail_dataset* ds = NULL;
    pidail_dataset_view v;
    REQUIRE_STATUS(pidail_dataset_create(&ds, 6, PIDAIL_ACTION_CONTINUOUS, 2), PIDAIL_OK);
    v = view_of(ds);
    CHECK(v.size == 0);
    CHECK(v.episode_count == 0);
    CHECK(v.obs_dim == 6);
    CHECK(v.action_dim == 2);
    CHECK(v.action_count == 0);
    CHECK(v.kind == PIDAIL_ACTION_CONTINUOUS);
    CHECK(v.discrete_actions == NULL);
    CHECK(v.deviated == NULL);
    pidail_dataset_free(ds);
}

static void test_view_is_stable_while_unchanged(void) {
    static const int64_t lengths[] = {3, 2};
    pidail_dataset* ds = dataset_make(2, PIDAIL_ACTION_DISCRETE, 3, lengths, 2, true, 9);
    const pidail_dataset_view a = view_of(ds);
    const pidail_dataset_view b = view_of(ds);
    CHECK(a.obs == b.obs && a.next_obs == b.next_obs && a.discrete_actions == b.discrete_actions);
    CHECK(a.rewards == b.rewards && a.episode == b.episode && a.step == b.step && a.deviated == b.deviated);
    CHECK(views_equal(&a, &b));
    pidail_dataset_free(ds);
}

static void test_single_step_episodes(void) {
    static const int64_t lengths[] = {1, 1, 1};
    pidail_dataset* ds = dataset_make(1, PIDAIL_ACTION_DISCRETE, 1, lengths, 3, false, 0);
    const pidail_dataset_view v = view_of(ds);
    int i;
    CHECK(v.size == 3);
    CHECK(v.episode_count == 3);
    for (i = 0; i < 3; ++i) {
        CHECK(v.step[i] == 0);
        CHECK(v.episode[i] == i);
        CHECK(v.terminated[i] + v.truncated[i] == 1); /* one of the two, never both */
        CHECK(v.discrete_actions[i] == 0);
    }
    check_columns(&v, lengths, 3, 0, false);
    pidail_dataset_free(ds);
}

int main(void) {
    RUN(test_struct_size_checked);
    RUN(test_exact_size_fills_nothing_beyond);
    RUN(test_null_arguments);
    RUN(test_discrete_columns);
    RUN(test_continuous_columns_with_deviated);
    RUN(test_continuous_columns_without_deviated);
    RUN(test_discrete_with_deviated);
    RUN(test_empty_view);
    RUN(test_view_is_stable_while_unchanged);
    RUN(test_single_step_episodes);
    return check_summary();
}
