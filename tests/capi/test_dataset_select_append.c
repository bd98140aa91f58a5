/* pidail_dataset_select and pidail_dataset_append: argument checks, what is
 * carried over, episode ids, and "on failure nothing changes". */
#define _POSIX_C_SOURCE 200809L

#include <pidail/pidail.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"

/* ---- select ----------------------------------------------------------------- */

static void test_select_argument_checks(void) {
    static const int64_t lengths[] = {3, 2};
    pidail_dataset* ds = dataset_make(2, PIDAIL_ACTION_DISCRETE, 3, lengths, 2, true, 1);
    uint8_t keep[8] = {1, 1, 1, 1, 1, 1, 1, 1};
    pidail_dataset* out = SENTINEL_DATASET;
    snapshot s;
    snapshot_take(ds, &s);

    CHECK_STATUS(pidail_dataset_select(NULL, keep, 5, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("ds is NULL");
    CHECK(out == SENTINEL_DATASET);
    CHECK_STATUS(pidail_dataset_select(ds, keep, 5, NULL), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("out is NULL");

    pidail_clear_error();
    CHECK_STATUS(pidail_dataset_select(ds, keep, 4, &out), PIDAIL_ESHAPE);
    CHECK_MESSAGE_HAS("pidail_dataset_select");
    CHECK_MESSAGE_HAS("n is 4");
    CHECK_MESSAGE_HAS("5");
    CHECK(out == SENTINEL_DATASET);
    CHECK_STATUS(pidail_dataset_select(ds, keep, 6, &out), PIDAIL_ESHAPE);
    CHECK_MESSAGE_HAS("n is 6");
    CHECK(out == SENTINEL_DATASET);
    CHECK_STATUS(pidail_dataset_select(ds, keep, 0, &out), PIDAIL_ESHAPE);
    CHECK(out == SENTINEL_DATASET);
    CHECK_STATUS(pidail_dataset_select(ds, keep, SIZE_MAX, &out), PIDAIL_ESHAPE);
    CHECK(out == SENTINEL_DATASET);

    CHECK_STATUS(pidail_dataset_select(ds, NULL, 5, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("keep is NULL");
    CHECK(out == SENTINEL_DATASET);
    CHECK(dataset_unchanged(ds, &s));
    snapshot_free(&s);
    pidail_dataset_free(ds);
}

static void test_select_keep_none(void) {
    static const int64_t lengths[] = {3, 2, 4};
    pidail_dataset* ds = dataset_make(3, PIDAIL_ACTION_CONTINUOUS, 2, lengths, 3, true, 4);
    uint8_t keep[9];
    pidail_dataset* out = NULL;
    pidail_dataset_view v;
    snapshot s;
    memset(keep, 0, sizeof keep);
    snapshot_take(ds, &s);
    REQUIRE_STATUS(pidail_dataset_select(ds, keep, 9, &out), PIDAIL_OK);
    REQUIRE(out != NULL && out != ds);
    v = view_of(out);
    CHECK(v.size == 0);
    CHECK(v.episode_count == 0);
    CHECK(v.obs_dim == 3);
    CHECK(v.kind == PIDAIL_ACTION_CONTINUOUS);
    CHECK(v.action_dim == 2);
    CHECK(v.action_count == 0);
    CHECK(dataset_unchanged(ds, &s));
    pidail_dataset_free(out);
    snapshot_free(&s);
    pidail_dataset_free(ds);
}

static void test_select_of_empty_dataset(void) {
    pidail_dataset* ds = NULL;
    pidail_dataset* out = NULL;
    REQUIRE_STATUS(pidail_dataset_create(&ds, 2, PIDAIL_ACTION_DISCRETE, 4), PIDAIL_OK);
    /* n == size == 0: no flag is read, so keep may be NULL. */
    REQUIRE_STATUS(pidail_dataset_select(ds, NULL, 0, &out), PIDAIL_OK);
    CHECK(view_of(out).size == 0);
    CHECK(view_of(out).action_count == 4);
    pidail_dataset_free(out);
    pidail_dataset_free(ds);
}

static void test_select_keep_all_is_a_copy(void) {
    static const int64_t lengths[] = {2, 3};
    pidail_dataset* ds = dataset_make(2, PIDAIL_ACTION_DISCRETE, 3, lengths, 2, true, 12);
    uint8_t keep[5];
    pidail_dataset* out = NULL;
    snapshot s;
    memset(keep, 1, sizeof keep);
    REQUIRE_STATUS(pidail_dataset_select(ds, keep, 5, &out), PIDAIL_OK);
    CHECK(datasets_equal(ds, out));
    /* The selection owns its data: it outlives the source. */
    snapshot_take(ds, &s);
    pidail_dataset_free(ds);
    CHECK(dataset_matches(out, &s));
    CHECK(view_of(out).obs != s.original.obs);
    snapshot_free(&s);
    pidail_dataset_free(out);
}

static void test_select_keeps_ids_steps_and_flags(void) {
    /* Episode 0: 4 steps, keep steps 0, 2, 3 (its terminated last step kept).
       Episode 1: 2 steps, keep nothing.
       Episode 2: 3 steps, keep step 1 only (its terminal step dropped). */
    static const int64_t lengths[] = {4, 2, 3};
    static const uint8_t keep[9] = {1, 0, 7, 1, 0, 0, 0, 255, 0}; /* any non-zero keeps */
    static const int64_t source_rows[4] = {0, 2, 3, 7};
    pidail_dataset* ds = dataset_make(2, PIDAIL_ACTION_DISCRETE, 3, lengths, 3, true, 40);
    pidail_dataset* out = SENTINEL_DATASET;
    pidail_dataset_view a, b;
    snapshot s;
    int k;
    snapshot_take(ds, &s);
    REQUIRE_STATUS(pidail_dataset_select(ds, keep, 9, &out), PIDAIL_OK);
    REQUIRE(out != SENTINEL_DATASET && out != NULL);
    a = view_of(ds);
    b = view_of(out);
    CHECK(b.size == 4);
    CHECK(b.episode_count == 2);
    CHECK(b.obs_dim == a.obs_dim && b.kind == a.kind && b.action_count == a.action_count);
    REQUIRE(b.deviated != NULL);
    for (k = 0; k < 4; ++k) {
        const int64_t r = source_rows[k];
        CHECK(memcmp(b.obs + 2 * k, a.obs + 2 * r, 2 * sizeof(float)) == 0);
        CHECK(memcmp(b.next_obs + 2 * k, a.next_obs + 2 * r, 2 * sizeof(float)) == 0);
        CHECK(b.discrete_actions[k] == a.discrete_actions[r]);
        CHECK(b.rewards[k] == a.rewards[r]);
        CHECK(b.episode[k] == a.episode[r]);
        CHECK(b.step[k] == a.step[r]);
        CHECK(b.demonstrator[k] == a.demonstrator[r]);
        CHECK(b.deviated[k] == a.deviated[r]);
        CHECK(b.terminated[k] == a.terminated[r]);
        CHECK(b.truncated[k] == a.truncated[r]);
    }
    /* Literal expectations: ids keep their gap (no episode 1), steps theirs. */
    CHECK(b.episode[0] == 0 && b.episode[1] == 0 && b.episode[2] == 0 && b.episode[3] == 2);
    CHECK(b.step[0] == 0 && b.step[1] == 2 && b.step[2] == 3 && b.step[3] == 1);
    CHECK(b.demonstrator[3] == 2);
    CHECK(b.terminated[2] == 1);                        /* episode 0's terminal step was kept */
    CHECK(b.terminated[3] == 0 && b.truncated[3] == 0); /* episode 2's was not */
    CHECK(dataset_unchanged(ds, &s));

    /* A new episode after a selection gets the largest id plus one. */
    {
        episode e;
        episode_make(&e, 2, 2, PIDAIL_ACTION_DISCRETE, 3, 99);
        CHECK_STATUS(episode_add(out, &e, true, 0, true), PIDAIL_OK);
        b = view_of(out);
        CHECK(b.size == 6);
        CHECK(b.episode[4] == 3 && b.episode[5] == 3);
        CHECK(b.episode_count == 3);
        episode_free(&e);
    }
    snapshot_free(&s);
    pidail_dataset_free(out);
    pidail_dataset_free(ds);
}

static void test_select_without_deviated(void) {
    static const int64_t lengths[] = {3, 3};
    static const uint8_t keep[6] = {0, 1, 0, 1, 0, 1};
    pidail_dataset* ds = dataset_make(1, PIDAIL_ACTION_CONTINUOUS, 2, lengths, 2, false, 5);
    pidail_dataset* out = NULL;
    pidail_dataset_view b;
    REQUIRE_STATUS(pidail_dataset_select(ds, keep, 6, &out), PIDAIL_OK);
    b = view_of(out);
    CHECK(b.size == 3);
    CHECK(b.deviated == NULL);
    CHECK(b.continuous_actions != NULL && b.discrete_actions == NULL);
    CHECK(b.episode_count == 2);
    CHECK(b.step[0] == 1 && b.step[1] == 0 && b.step[2] == 2);
    CHECK(b.truncated[2] == 1); /* episode 1 (odd) was truncated at its last step */
    pidail_dataset_free(out);
    pidail_dataset_free(ds);
}

/* ---- append ------------------------------------------------------------------ */

static void expect_append_fails(pidail_dataset* dst, const pidail_dataset* src, pidail_status want,
                                const char* fragment) {
    snapshot d, s;
    snapshot_take(dst, &d);
    snapshot_take(src, &s);
    pidail_clear_error();
    CHECK_STATUS(pidail_dataset_append(dst, src), want);
    CHECK_MESSAGE_HAS("pidail_dataset_append");
    CHECK_MESSAGE_HAS(fragment);
    CHECK(dataset_unchanged(dst, &d));
    CHECK(dataset_unchanged(src, &s));
    snapshot_free(&d);
    snapshot_free(&s);
}

static void test_append_null_and_self(void) {
    static const int64_t lengths[] = {2};
    pidail_dataset* ds = dataset_make(2, PIDAIL_ACTION_DISCRETE, 2, lengths, 1, false, 1);
    snapshot s;
    snapshot_take(ds, &s);
    CHECK_STATUS(pidail_dataset_append(NULL, ds), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("dst is NULL");
    CHECK_STATUS(pidail_dataset_append(ds, NULL), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("src is NULL");
    CHECK(dataset_unchanged(ds, &s));
    snapshot_free(&s);
    expect_append_fails(ds, ds, PIDAIL_EINVAL, "same");
    pidail_dataset_free(ds);

    /* Appending an empty dataset to itself is refused all the same. */
    REQUIRE_STATUS(pidail_dataset_create(&ds, 1, PIDAIL_ACTION_CONTINUOUS, 1), PIDAIL_OK);
    expect_append_fails(ds, ds, PIDAIL_EINVAL, "same");
    pidail_dataset_free(ds);
}

static void test_append_shape_mismatches(void) {
    static const int64_t lengths[] = {3, 1};
    pidail_dataset* dst = dataset_make(3, PIDAIL_ACTION_DISCRETE, 4, lengths, 2, false, 1);
    pidail_dataset* cdst = dataset_make(3, PIDAIL_ACTION_CONTINUOUS, 4, lengths, 2, false, 2);
    pidail_dataset* src;

    src = dataset_make(2, PIDAIL_ACTION_DISCRETE, 4, lengths, 2, false, 3); /* obs_dim */
    expect_append_fails(dst, src, PIDAIL_ESHAPE, "obs_dim");
    pidail_dataset_free(src);

    src = dataset_make(3, PIDAIL_ACTION_CONTINUOUS, 4, lengths, 2, false, 3); /* kind, same number */
    expect_append_fails(dst, src, PIDAIL_ESHAPE, "continuous");
    expect_append_fails(cdst, dst, PIDAIL_ESHAPE, "discrete");
    pidail_dataset_free(src);

    src = dataset_make(3, PIDAIL_ACTION_DISCRETE, 5, lengths, 2, false, 3); /* action count */
    expect_append_fails(dst, src, PIDAIL_ESHAPE, "count 5");
    pidail_dataset_free(src);

    src = dataset_make(3, PIDAIL_ACTION_CONTINUOUS, 2, lengths, 2, false, 3); /* action dim */
    expect_append_fails(cdst, src, PIDAIL_ESHAPE, "dimension 2");
    pidail_dataset_free(src);

    /* An empty source must still have the same shape. */
    REQUIRE_STATUS(pidail_dataset_create(&src, 4, PIDAIL_ACTION_DISCRETE, 4), PIDAIL_OK);
    expect_append_fails(dst, src, PIDAIL_ESHAPE, "obs_dim");
    pidail_dataset_free(src);
    /* And an empty destination too. */
    REQUIRE_STATUS(pidail_dataset_create(&src, 3, PIDAIL_ACTION_DISCRETE, 3), PIDAIL_OK);
    expect_append_fails(src, dst, PIDAIL_ESHAPE, "count");
    pidail_dataset_free(src);

    pidail_dataset_free(cdst);
    pidail_dataset_free(dst);
}

static void test_append_deviated_mismatch(void) {
    static const int64_t lengths[] = {2, 2};
    pidail_dataset* flagged = dataset_make(2, PIDAIL_ACTION_DISCRETE, 3, lengths, 2, true, 1);
    pidail_dataset* plain = dataset_make(2, PIDAIL_ACTION_DISCRETE, 3, lengths, 2, false, 2);
    expect_append_fails(flagged, plain, PIDAIL_EINVAL, "deviated");
    expect_append_fails(plain, flagged, PIDAIL_EINVAL, "deviated");
    pidail_dataset_free(plain);
    pidail_dataset_free(flagged);
}

static void test_append_shifts_episode_ids(void) {
    /* dst: episodes 0, 1, 2, of which a selection keeps 0 and 2 only, so its
       largest id (2) is above its episode count (2). */
    static const int64_t dst_lengths[] = {2, 1, 2};
    static const uint8_t keep[5] = {1, 1, 0, 1, 0};
    static const int64_t src_lengths[] = {1, 3};
    pidail_dataset* full = dataset_make(2, PIDAIL_ACTION_CONTINUOUS, 1, dst_lengths, 3, true, 1);
    pidail_dataset* dst = NULL;
    pidail_dataset* src = dataset_make(2, PIDAIL_ACTION_CONTINUOUS, 1, src_lengths, 2, true, 50);
    pidail_dataset_view d0, s0, v;
    snapshot src_before, dst_before;
    int64_t i;
    REQUIRE_STATUS(pidail_dataset_select(full, keep, 5, &dst), PIDAIL_OK);
    d0 = view_of(dst);
    CHECK(d0.size == 3 && d0.episode_count == 2 && d0.episode[2] == 2);
    snapshot_take(dst, &dst_before);
    snapshot_take(src, &src_before);
    s0 = src_before.copy;

    REQUIRE_STATUS(pidail_dataset_append(dst, src), PIDAIL_OK);
    v = view_of(dst);
    CHECK(v.size == d0.size + s0.size);
    CHECK(v.episode_count == 4);
    REQUIRE(v.deviated != NULL);
    /* dst's own rows are untouched... */
    for (i = 0; i < d0.size; ++i) {
        CHECK(v.episode[i] == dst_before.copy.episode[i]);
        CHECK(v.step[i] == dst_before.copy.step[i]);
        CHECK(v.continuous_actions[i] == dst_before.copy.continuous_actions[i]);
        CHECK(v.deviated[i] == dst_before.copy.deviated[i]);
    }
    /* ...and src's follow with ids shifted past dst's largest (2): 3 and 4. */
    for (i = 0; i < s0.size; ++i) {
        const int64_t r = d0.size + i;
        CHECK(v.episode[r] == s0.episode[i] + 3);
        CHECK(v.step[r] == s0.step[i]);
        CHECK(memcmp(v.obs + 2 * r, s0.obs + 2 * i, 2 * sizeof(float)) == 0);
        CHECK(memcmp(v.next_obs + 2 * r, s0.next_obs + 2 * i, 2 * sizeof(float)) == 0);
        CHECK(v.continuous_actions[r] == s0.continuous_actions[i]);
        CHECK(v.rewards[r] == s0.rewards[i]);
        CHECK(v.terminated[r] == s0.terminated[i]);
        CHECK(v.truncated[r] == s0.truncated[i]);
        CHECK(v.demonstrator[r] == s0.demonstrator[i]);
        CHECK(v.deviated[r] == s0.deviated[i]);
    }
    CHECK(v.episode[3] == 3);
    CHECK(v.episode[4] == 4 && v.episode[6] == 4);
    CHECK(dataset_matches(src, &src_before)); /* src is read, not changed */

    /* Appending again shifts past the new largest id (4). */
    REQUIRE_STATUS(pidail_dataset_append(dst, src), PIDAIL_OK);
    v = view_of(dst);
    CHECK(v.size == d0.size + 2 * s0.size);
    CHECK(v.episode_count == 6);
    CHECK(v.episode[7] == 5 && v.episode[8] == 6);

    snapshot_free(&src_before);
    snapshot_free(&dst_before);
    pidail_dataset_free(src);
    pidail_dataset_free(dst);
    pidail_dataset_free(full);
}

static void test_append_to_empty(void) {
    static const int64_t lengths[] = {2, 3};
    pidail_dataset* src = dataset_make(3, PIDAIL_ACTION_DISCRETE, 2, lengths, 2, true, 8);
    pidail_dataset* dst = NULL;
    REQUIRE_STATUS(pidail_dataset_create(&dst, 3, PIDAIL_ACTION_DISCRETE, 2), PIDAIL_OK);
    CHECK(view_of(dst).deviated == NULL);
    /* An empty dst takes src's flags and src's ids unshifted (0 and 1). */
    REQUIRE_STATUS(pidail_dataset_append(dst, src), PIDAIL_OK);
    CHECK(datasets_equal(dst, src));
    CHECK(view_of(dst).deviated != NULL);
    CHECK(view_of(dst).episode_count == 2);
    pidail_dataset_free(dst);
    pidail_dataset_free(src);

    /* The same without flags, continuous. */
    src = dataset_make(1, PIDAIL_ACTION_CONTINUOUS, 2, lengths, 2, false, 9);
    REQUIRE_STATUS(pidail_dataset_create(&dst, 1, PIDAIL_ACTION_CONTINUOUS, 2), PIDAIL_OK);
    REQUIRE_STATUS(pidail_dataset_append(dst, src), PIDAIL_OK);
    CHECK(datasets_equal(dst, src));
    CHECK(view_of(dst).deviated == NULL);
    pidail_dataset_free(dst);
    pidail_dataset_free(src);
}

static void test_append_empty_source(void) {
    static const int64_t lengths[] = {2, 3};
    pidail_dataset* dst = dataset_make(2, PIDAIL_ACTION_DISCRETE, 2, lengths, 2, true, 3);
    pidail_dataset* src = NULL;
    snapshot s;
    snapshot_take(dst, &s);
    REQUIRE_STATUS(pidail_dataset_create(&src, 2, PIDAIL_ACTION_DISCRETE, 2), PIDAIL_OK);
    CHECK_STATUS(pidail_dataset_append(dst, src), PIDAIL_OK);
    CHECK(dataset_matches(dst, &s));
    CHECK(view_of(dst).deviated != NULL);
    snapshot_free(&s);
    pidail_dataset_free(src);
    pidail_dataset_free(dst);
}

int main(void) {
    RUN(test_select_argument_checks);
    RUN(test_select_keep_none);
    RUN(test_select_of_empty_dataset);
    RUN(test_select_keep_all_is_a_copy);
    RUN(test_select_keeps_ids_steps_and_flags);
    RUN(test_select_without_deviated);
    RUN(test_append_null_and_self);
    RUN(test_append_shape_mismatches);
    RUN(test_append_deviated_mismatch);
    RUN(test_append_shifts_episode_ids);
    RUN(test_append_to_empty);
    RUN(test_append_empty_source);
    return check_summary();
}
