/* Building datasets: pidail_dataset_create and pidail_dataset_add_episode,
 * every invalid argument, and "a failed call changes nothing". */
#define _POSIX_C_SOURCE 200809L

#include <float.h>
#include <math.h>
#include <pidail/pidail.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"

/* ---- pidail_dataset_create ---------------------------------------------- */

/* A create that must fail with EINVAL, leave *out alone and name the argument
 * and its value as "<argument> is <value>". */
static void expect_create_fails(int32_t obs_dim, int kind, int32_t count, const char* argument, const char* value) {
    char expected[128];
    pidail_dataset* ds = SENTINEL_DATASET;
    snprintf(expected, sizeof expected, "%s is %s", argument, value);
    pidail_clear_error();
    CHECK_STATUS(pidail_dataset_create(&ds, obs_dim, (pidail_action_kind)kind, count), PIDAIL_EINVAL);
    CHECK(ds == SENTINEL_DATASET);
    CHECK_MESSAGE_HAS("pidail_dataset_create");
    CHECK_MESSAGE_HAS(expected);
}

static void test_create_null_out(void) {
    pidail_clear_error();
    CHECK_STATUS(pidail_dataset_create(NULL, 4, PIDAIL_ACTION_DISCRETE, 2), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("out");
    CHECK_MESSAGE_HAS("NULL");
    CHECK_STATUS(pidail_dataset_create(NULL, 4, PIDAIL_ACTION_CONTINUOUS, 2), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("out");
}

static void test_create_bad_obs_dim(void) {
    expect_create_fails(0, PIDAIL_ACTION_DISCRETE, 2, "obs_dim", "0");
    expect_create_fails(-1, PIDAIL_ACTION_DISCRETE, 2, "obs_dim", "-1");
    expect_create_fails(-1, PIDAIL_ACTION_CONTINUOUS, 2, "obs_dim", "-1");
    expect_create_fails(1048577, PIDAIL_ACTION_DISCRETE, 2, "obs_dim", "1048577");
    expect_create_fails(INT32_MAX, PIDAIL_ACTION_CONTINUOUS, 2, "obs_dim", "2147483647");
    expect_create_fails(INT32_MIN, PIDAIL_ACTION_DISCRETE, 2, "obs_dim", "-2147483648");
}

static void test_create_bad_kind(void) {
    expect_create_fails(3, 2, 2, "kind", "2");
    expect_create_fails(3, -1, 2, "kind", "-1");
    expect_create_fails(3, 1000, 2, "kind", "1000");
}

static void test_create_bad_count(void) {
    expect_create_fails(3, PIDAIL_ACTION_DISCRETE, 0, "action_dim_or_count", "0");
    expect_create_fails(3, PIDAIL_ACTION_DISCRETE, -1, "action_dim_or_count", "-1");
    expect_create_fails(3, PIDAIL_ACTION_DISCRETE, 1048577, "action_dim_or_count", "1048577");
    expect_create_fails(3, PIDAIL_ACTION_CONTINUOUS, 0, "action_dim_or_count", "0");
    expect_create_fails(3, PIDAIL_ACTION_CONTINUOUS, -5, "action_dim_or_count", "-5");
    expect_create_fails(3, PIDAIL_ACTION_CONTINUOUS, INT32_MAX, "action_dim_or_count", "2147483647");
}

static void check_empty_shape(int32_t obs_dim, pidail_action_kind kind, int32_t count) {
    pidail_dataset* ds = SENTINEL_DATASET;
    pidail_dataset_view v;
    REQUIRE_STATUS(pidail_dataset_create(&ds, obs_dim, kind, count), PIDAIL_OK);
    CHECK(ds != SENTINEL_DATASET && ds != NULL);
    v = view_of(ds);
    CHECK(v.struct_size == sizeof v);
    CHECK(v.size == 0);
    CHECK(v.episode_count == 0);
    CHECK(v.obs_dim == obs_dim);
    CHECK(v.kind == kind);
    if (kind == PIDAIL_ACTION_DISCRETE) {
        CHECK(v.action_dim == 1);
        CHECK(v.action_count == count);
    } else {
        CHECK(v.action_dim == count);
        CHECK(v.action_count == 0);
    }
    CHECK(v.deviated == NULL);
    pidail_dataset_free(ds);
}

static void test_create_valid_bounds(void) {
    check_empty_shape(1, PIDAIL_ACTION_DISCRETE, 1);
    check_empty_shape(1048576, PIDAIL_ACTION_DISCRETE, 1048576);
    check_empty_shape(1, PIDAIL_ACTION_CONTINUOUS, 1);
    check_empty_shape(1048576, PIDAIL_ACTION_CONTINUOUS, 1048576);
    check_empty_shape(4, PIDAIL_ACTION_DISCRETE, 2);
    check_empty_shape(17, PIDAIL_ACTION_CONTINUOUS, 6);
}

/* ---- pidail_dataset_add_episode ------------------------------------------ */

enum { kObsDim = 3, kCount = 4, kActDim = 2, kSteps = 5 };

typedef struct fixture {
    pidail_dataset* ds;
    snapshot before;
    episode ep; /* a valid episode to corrupt one value of */
} fixture;

/* A dataset holding two valid episodes (with or without deviated flags),
 * a snapshot of it, and a third valid episode ready to be corrupted. */
static void fixture_open(fixture* f, pidail_action_kind kind, bool with_deviated) {
    static const int64_t lengths[] = {3, 2};
    const int32_t n = kind == PIDAIL_ACTION_DISCRETE ? kCount : kActDim;
    f->ds = dataset_make(kObsDim, kind, n, lengths, 2, with_deviated, 10);
    snapshot_take(f->ds, &f->before);
    CHECK(f->before.original.size == 5);
    CHECK(f->before.original.episode_count == 2);
    episode_make(&f->ep, kSteps, kObsDim, kind, n, 20);
}

static void fixture_close(fixture* f) {
    episode_free(&f->ep);
    snapshot_free(&f->before);
    pidail_dataset_free(f->ds);
}

/* Adds f->ep (its deviated flags or NULL) and expects `want`, a message
 * holding `fragment` (and `detail` unless NULL), and the dataset untouched. */
static void expect_add_fails(fixture* f, pidail_status want, bool with_deviated, const char* fragment,
                             const char* detail) {
    pidail_clear_error();
    CHECK_STATUS(episode_add(f->ds, &f->ep, true, 1, with_deviated), want);
    CHECK_MESSAGE_HAS("pidail_dataset_add_episode");
    CHECK_MESSAGE_HAS(fragment);
    if (detail != NULL) CHECK_MESSAGE_HAS(detail);
    CHECK(dataset_unchanged(f->ds, &f->before));
}

static void test_add_null_arguments(void) {
    fixture f;
    fixture_open(&f, PIDAIL_ACTION_DISCRETE, false);
    pidail_clear_error();
    CHECK_STATUS(pidail_dataset_add_episode(NULL, kSteps, f.ep.obs, f.ep.discrete_actions, f.ep.rewards, true, 0, NULL),
                 PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("ds is NULL");
    CHECK(dataset_unchanged(f.ds, &f.before));
    CHECK_STATUS(pidail_dataset_add_episode(f.ds, kSteps, NULL, f.ep.discrete_actions, f.ep.rewards, true, 0, NULL),
                 PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("obs is NULL");
    CHECK(dataset_unchanged(f.ds, &f.before));
    CHECK_STATUS(pidail_dataset_add_episode(f.ds, kSteps, f.ep.obs, NULL, f.ep.rewards, true, 0, NULL), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("actions is NULL");
    CHECK(dataset_unchanged(f.ds, &f.before));
    CHECK_STATUS(pidail_dataset_add_episode(f.ds, kSteps, f.ep.obs, f.ep.discrete_actions, NULL, true, 0, NULL),
                 PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("rewards is NULL");
    CHECK(dataset_unchanged(f.ds, &f.before));
    fixture_close(&f);

    /* The same for a continuous dataset, whose actions are floats. */
    fixture_open(&f, PIDAIL_ACTION_CONTINUOUS, true);
    CHECK_STATUS(pidail_dataset_add_episode(f.ds, kSteps, f.ep.obs, NULL, f.ep.rewards, false, 0, f.ep.deviated),
                 PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("actions is NULL");
    CHECK(dataset_unchanged(f.ds, &f.before));
    CHECK_STATUS(
        pidail_dataset_add_episode(f.ds, kSteps, NULL, f.ep.continuous_actions, f.ep.rewards, false, 0, f.ep.deviated),
        PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("obs is NULL");
    CHECK(dataset_unchanged(f.ds, &f.before));
    fixture_close(&f);
}

static void test_add_bad_steps(void) {
    static const int64_t bad[] = {0, -1, -5, INT64_MIN};
    static const char* const text[] = {"steps is 0", "steps is -1", "steps is -5", "steps is -9223372036854775808"};
    fixture f;
    size_t i;
    fixture_open(&f, PIDAIL_ACTION_DISCRETE, false);
    for (i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        pidail_clear_error();
        CHECK_STATUS(
            pidail_dataset_add_episode(f.ds, bad[i], f.ep.obs, f.ep.discrete_actions, f.ep.rewards, true, 0, NULL),
            PIDAIL_EINVAL);
        CHECK_MESSAGE_HAS(text[i]);
        CHECK(dataset_unchanged(f.ds, &f.before));
    }
    /* A step count no memory could hold fails before any input is read
       (the arrays passed hold only kSteps steps). */
    CHECK_STATUS(
        pidail_dataset_add_episode(f.ds, INT64_MAX, f.ep.obs, f.ep.discrete_actions, f.ep.rewards, true, 0, NULL),
        PIDAIL_ENOMEM);
    CHECK_MESSAGE_HAS("steps");
    CHECK(dataset_unchanged(f.ds, &f.before));
    fixture_close(&f);
}

static void test_add_non_finite_obs(void) {
    fixture f;
    fixture_open(&f, PIDAIL_ACTION_DISCRETE, false);
    f.ep.obs[1 * kObsDim + 2] = NAN;
    expect_add_fails(&f, PIDAIL_EINVAL, false, "obs[1][2] is NaN", NULL);
    f.ep.obs[1 * kObsDim + 2] = 0.0f;
    /* The last row s_T is checked too. */
    f.ep.obs[kSteps * kObsDim + 0] = INFINITY;
    expect_add_fails(&f, PIDAIL_EINVAL, false, "obs[5][0] is +Inf", NULL);
    f.ep.obs[kSteps * kObsDim + 0] = 0.0f;
    f.ep.obs[0] = -INFINITY;
    expect_add_fails(&f, PIDAIL_EINVAL, false, "obs[0][0] is -Inf", NULL);
    f.ep.obs[0] = FLT_MAX; /* large but finite */
    f.ep.obs[1] = -FLT_MAX;
    f.ep.obs[2] = FLT_MIN / 4.0f; /* subnormal, finite */
    CHECK_STATUS(episode_add(f.ds, &f.ep, true, 1, false), PIDAIL_OK);
    CHECK(view_of(f.ds).size == 5 + kSteps);
    CHECK(view_of(f.ds).obs[5 * kObsDim] == FLT_MAX);
    fixture_close(&f);
}

static void test_add_non_finite_continuous_actions(void) {
    fixture f;
    fixture_open(&f, PIDAIL_ACTION_CONTINUOUS, false);
    f.ep.continuous_actions[2 * kActDim + 1] = NAN;
    expect_add_fails(&f, PIDAIL_EINVAL, false, "actions[2][1] is NaN", NULL);
    f.ep.continuous_actions[2 * kActDim + 1] = 0.5f;
    f.ep.continuous_actions[(kSteps - 1) * kActDim + 1] = INFINITY;
    expect_add_fails(&f, PIDAIL_EINVAL, false, "actions[4][1] is +Inf", NULL);
    f.ep.continuous_actions[(kSteps - 1) * kActDim + 1] = -INFINITY;
    expect_add_fails(&f, PIDAIL_EINVAL, false, "actions[4][1] is -Inf", NULL);
    f.ep.continuous_actions[(kSteps - 1) * kActDim + 1] = 1.0f;
    CHECK_STATUS(episode_add(f.ds, &f.ep, false, 0, false), PIDAIL_OK);
    fixture_close(&f);
}

static void test_add_non_finite_rewards(void) {
    fixture f;
    fixture_open(&f, PIDAIL_ACTION_CONTINUOUS, true);
    f.ep.rewards[0] = NAN;
    expect_add_fails(&f, PIDAIL_EINVAL, true, "rewards[0] is NaN", NULL);
    f.ep.rewards[0] = 0.0f;
    f.ep.rewards[kSteps - 1] = INFINITY;
    expect_add_fails(&f, PIDAIL_EINVAL, true, "rewards[4] is +Inf", NULL);
    f.ep.rewards[kSteps - 1] = -INFINITY;
    expect_add_fails(&f, PIDAIL_EINVAL, true, "rewards[4] is -Inf", NULL);
    fixture_close(&f);

    fixture_open(&f, PIDAIL_ACTION_DISCRETE, false);
    f.ep.rewards[2] = -NAN;
    expect_add_fails(&f, PIDAIL_EINVAL, false, "rewards[2] is NaN", NULL);
    fixture_close(&f);
}

static void test_add_discrete_action_out_of_range(void) {
    fixture f;
    fixture_open(&f, PIDAIL_ACTION_DISCRETE, true);
    f.ep.discrete_actions[2] = -1;
    expect_add_fails(&f, PIDAIL_EINVAL, true, "actions[2] is -1", NULL);
    f.ep.discrete_actions[2] = kCount;
    expect_add_fails(&f, PIDAIL_EINVAL, true, "actions[2] is 4", NULL);
    f.ep.discrete_actions[2] = INT32_MIN;
    expect_add_fails(&f, PIDAIL_EINVAL, true, "actions[2] is -2147483648", NULL);
    f.ep.discrete_actions[2] = 0;
    f.ep.discrete_actions[kSteps - 1] = kCount + 100;
    expect_add_fails(&f, PIDAIL_EINVAL, true, "actions[4] is 104", NULL);
    /* The bounds themselves are valid. */
    f.ep.discrete_actions[kSteps - 1] = kCount - 1;
    f.ep.discrete_actions[0] = 0;
    CHECK_STATUS(episode_add(f.ds, &f.ep, true, 0, true), PIDAIL_OK);
    CHECK(view_of(f.ds).discrete_actions[5] == 0);
    CHECK(view_of(f.ds).discrete_actions[5 + kSteps - 1] == kCount - 1);
    fixture_close(&f);
}

static void test_add_bad_deviated_flag(void) {
    fixture f;
    fixture_open(&f, PIDAIL_ACTION_DISCRETE, true);
    f.ep.deviated[1] = 2;
    expect_add_fails(&f, PIDAIL_EINVAL, true, "deviated[1] is 2", NULL);
    f.ep.deviated[1] = 0;
    f.ep.deviated[kSteps - 1] = 255;
    expect_add_fails(&f, PIDAIL_EINVAL, true, "deviated[4] is 255", NULL);
    fixture_close(&f);
}

static void test_add_negative_demonstrator(void) {
    fixture f;
    fixture_open(&f, PIDAIL_ACTION_CONTINUOUS, false);
    pidail_clear_error();
    CHECK_STATUS(
        pidail_dataset_add_episode(f.ds, kSteps, f.ep.obs, f.ep.continuous_actions, f.ep.rewards, true, -3, NULL),
        PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("demonstrator_id is -3");
    CHECK(dataset_unchanged(f.ds, &f.before));
    CHECK_STATUS(pidail_dataset_add_episode(f.ds, kSteps, f.ep.obs, f.ep.continuous_actions, f.ep.rewards, true,
                                            INT32_MIN, NULL),
                 PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("demonstrator_id");
    CHECK(dataset_unchanged(f.ds, &f.before));
    CHECK_STATUS(pidail_dataset_add_episode(f.ds, kSteps, f.ep.obs, f.ep.continuous_actions, f.ep.rewards, true,
                                            INT32_MAX, NULL),
                 PIDAIL_OK);
    CHECK(view_of(f.ds).demonstrator[5] == INT32_MAX);
    fixture_close(&f);
}

static void test_add_mixing_deviated(void) {
    fixture f;
    /* A dataset with flags refuses an episode without. */
    fixture_open(&f, PIDAIL_ACTION_DISCRETE, true);
    expect_add_fails(&f, PIDAIL_EINVAL, false, "deviated is NULL", NULL);
    CHECK(view_of(f.ds).deviated != NULL);
    fixture_close(&f);
    /* A dataset without flags refuses an episode with them. */
    fixture_open(&f, PIDAIL_ACTION_CONTINUOUS, false);
    expect_add_fails(&f, PIDAIL_EINVAL, true, "deviated is given", NULL);
    CHECK(view_of(f.ds).deviated == NULL);
    fixture_close(&f);
}

static void test_empty_dataset_takes_first_choice(void) {
    pidail_dataset* ds = NULL;
    episode e;
    pidail_dataset_view v;
    int64_t i;
    REQUIRE_STATUS(pidail_dataset_create(&ds, kObsDim, PIDAIL_ACTION_DISCRETE, kCount), PIDAIL_OK);
    episode_make(&e, kSteps, kObsDim, PIDAIL_ACTION_DISCRETE, kCount, 3);
    CHECK_STATUS(episode_add(ds, &e, false, 0, true), PIDAIL_OK);
    v = view_of(ds);
    REQUIRE(v.deviated != NULL);
    for (i = 0; i < kSteps; ++i) CHECK(v.deviated[i] == e.deviated[i]);
    CHECK_STATUS(episode_add(ds, &e, false, 0, false), PIDAIL_EINVAL);
    CHECK_STATUS(episode_add(ds, &e, false, 0, true), PIDAIL_OK);
    CHECK(view_of(ds).size == 2 * kSteps);
    CHECK(view_of(ds).episode_count == 2);
    episode_free(&e);
    pidail_dataset_free(ds);
}

static void test_add_copies_its_input(void) {
    pidail_dataset* ds = NULL;
    episode e;
    snapshot s;
    REQUIRE_STATUS(pidail_dataset_create(&ds, kObsDim, PIDAIL_ACTION_CONTINUOUS, kActDim), PIDAIL_OK);
    episode_make(&e, kSteps, kObsDim, PIDAIL_ACTION_CONTINUOUS, kActDim, 5);
    REQUIRE_STATUS(episode_add(ds, &e, true, 2, true), PIDAIL_OK);
    snapshot_take(ds, &s);
    memset(e.obs, 0, sizeof(float) * (kSteps + 1) * kObsDim);
    memset(e.continuous_actions, 0, sizeof(float) * kSteps * kActDim);
    memset(e.rewards, 0, sizeof(float) * kSteps);
    memset(e.deviated, 1, kSteps);
    episode_free(&e);
    CHECK(dataset_matches(ds, &s));
    CHECK(s.copy.obs[kObsDim + 1] == 5000.0f + 10.0f + 0.125f);
    snapshot_free(&s);
    pidail_dataset_free(ds);
}

static void test_new_episode_ids_count_up(void) {
    static const int64_t lengths[] = {2, 1, 3};
    pidail_dataset* ds = dataset_make(2, PIDAIL_ACTION_DISCRETE, 3, lengths, 3, false, 0);
    const pidail_dataset_view v = view_of(ds);
    CHECK(v.size == 6);
    CHECK(v.episode_count == 3);
    CHECK(v.episode[0] == 0 && v.episode[1] == 0);
    CHECK(v.episode[2] == 1);
    CHECK(v.episode[3] == 2 && v.episode[5] == 2);
    pidail_dataset_free(ds);
}

int main(void) {
    RUN(test_create_null_out);
    RUN(test_create_bad_obs_dim);
    RUN(test_create_bad_kind);
    RUN(test_create_bad_count);
    RUN(test_create_valid_bounds);
    RUN(test_add_null_arguments);
    RUN(test_add_bad_steps);
    RUN(test_add_non_finite_obs);
    RUN(test_add_non_finite_continuous_actions);
    RUN(test_add_non_finite_rewards);
    RUN(test_add_discrete_action_out_of_range);
    RUN(test_add_bad_deviated_flag);
    RUN(test_add_negative_demonstrator);
    RUN(test_add_mixing_deviated);
    RUN(test_empty_dataset_takes_first_choice);
    RUN(test_add_copies_its_input);
    RUN(test_new_episode_ids_count_up);
    pidail_dataset_free(NULL); /* a no-op */
    return check_summary();
}
