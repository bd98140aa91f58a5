/* Dataset helpers shared by the dataset tests: deterministic episodes, deep
 * snapshots of a dataset's view, and comparisons. Public API only. */
#ifndef PIDAIL_TESTS_CAPI_FIXTURES_H
#define PIDAIL_TESTS_CAPI_FIXTURES_H

#include <pidail/pidail.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

/* An address no library call may write into an out-parameter: a failed call
 * must leave the caller's pointer at this value. */
static inline pidail_dataset* fixture_sentinel_(void) {
    static union {
        long double ld;
        void* p;
        long long ll;
    } storage;
    return (pidail_dataset*)(void*)&storage;
}
#define SENTINEL_DATASET (fixture_sentinel_())

/* One episode's input arrays, owned by the struct. */
typedef struct episode {
    int64_t steps;
    int32_t obs_dim;
    pidail_action_kind kind;
    int32_t action_dim;   /* continuous: floats per action; discrete: 1 */
    int32_t action_count; /* discrete: number of actions; continuous: 0 */
    float* obs;           /* (steps + 1) x obs_dim */
    int32_t* discrete_actions;
    float* continuous_actions;
    float* rewards;
    uint8_t* deviated;
} episode;

static inline void* fixture_alloc_(size_t bytes) {
    void* p = calloc(bytes == 0 ? 1 : bytes, 1);
    REQUIRE(p != NULL);
    return p;
}

/* Fills an episode whose every value depends on `seed`, so different episodes
 * and different rows are told apart by their contents. */
static inline void episode_make(episode* e, int64_t steps, int32_t obs_dim, pidail_action_kind kind,
                                int32_t dim_or_count, int32_t seed) {
    int64_t t;
    int32_t j;
    memset(e, 0, sizeof *e);
    e->steps = steps;
    e->obs_dim = obs_dim;
    e->kind = kind;
    e->action_dim = kind == PIDAIL_ACTION_DISCRETE ? 1 : dim_or_count;
    e->action_count = kind == PIDAIL_ACTION_DISCRETE ? dim_or_count : 0;
    e->obs = (float*)fixture_alloc_(sizeof(float) * (size_t)(steps + 1) * (size_t)obs_dim);
    for (t = 0; t <= steps; ++t) {
        for (j = 0; j < obs_dim; ++j) {
            e->obs[t * obs_dim + j] = (float)seed * 1000.0f + (float)t * 10.0f + (float)j * 0.125f;
        }
    }
    if (kind == PIDAIL_ACTION_DISCRETE) {
        e->discrete_actions = (int32_t*)fixture_alloc_(sizeof(int32_t) * (size_t)steps);
        for (t = 0; t < steps; ++t) e->discrete_actions[t] = (int32_t)((t + seed) % dim_or_count);
    } else {
        e->continuous_actions = (float*)fixture_alloc_(sizeof(float) * (size_t)steps * (size_t)dim_or_count);
        for (t = 0; t < steps; ++t) {
            for (j = 0; j < dim_or_count; ++j) {
                e->continuous_actions[t * dim_or_count + j] = (float)seed - (float)t * 0.5f + (float)j * 0.0625f;
            }
        }
    }
    e->rewards = (float*)fixture_alloc_(sizeof(float) * (size_t)steps);
    e->deviated = (uint8_t*)fixture_alloc_((size_t)steps);
    for (t = 0; t < steps; ++t) {
        e->rewards[t] = (float)seed * 0.5f + (float)t * 0.25f - 1.0f;
        e->deviated[t] = (uint8_t)((t + seed) % 3 == 0);
    }
}

static inline const void* episode_actions(const episode* e) {
    return e->kind == PIDAIL_ACTION_DISCRETE ? (const void*)e->discrete_actions : (const void*)e->continuous_actions;
}

static inline void episode_free(episode* e) {
    free(e->obs);
    free(e->discrete_actions);
    free(e->continuous_actions);
    free(e->rewards);
    free(e->deviated);
    memset(e, 0, sizeof *e);
}

/* Adds `e`; with_deviated chooses between its flags and NULL. */
static inline pidail_status episode_add(pidail_dataset* ds, const episode* e, bool terminated, int32_t demonstrator,
                                        bool with_deviated) {
    return pidail_dataset_add_episode(ds, e->steps, e->obs, episode_actions(e), e->rewards, terminated, demonstrator,
                                      with_deviated ? e->deviated : NULL);
}

/* Creates a dataset and adds a fresh episode per entry of `lengths`, episode
 * i with seed seed0 + i, terminated when i is even, demonstrator i % 3. */
static inline pidail_dataset* dataset_make(int32_t obs_dim, pidail_action_kind kind, int32_t dim_or_count,
                                           const int64_t* lengths, int n_episodes, bool with_deviated, int32_t seed0) {
    pidail_dataset* ds = NULL;
    int i;
    REQUIRE_STATUS(pidail_dataset_create(&ds, obs_dim, kind, dim_or_count), PIDAIL_OK);
    for (i = 0; i < n_episodes; ++i) {
        episode e;
        episode_make(&e, lengths[i], obs_dim, kind, dim_or_count, seed0 + i);
        REQUIRE_STATUS(episode_add(ds, &e, i % 2 == 0, i % 3, with_deviated), PIDAIL_OK);
        episode_free(&e);
    }
    return ds;
}

static inline pidail_dataset_view view_of(const pidail_dataset* ds) {
    pidail_dataset_view v;
    memset(&v, 0, sizeof v);
    v.struct_size = sizeof v;
    REQUIRE_STATUS(pidail_dataset_view_get(ds, &v), PIDAIL_OK);
    return v;
}

/* Whether two arrays of `bytes` bytes hold the same bytes; with bytes == 0
 * the pointers may be anything. */
static inline int same_bytes_(const void* a, const void* b, size_t bytes) {
    if (bytes == 0) return 1;
    if (a == NULL || b == NULL) return 0;
    return memcmp(a, b, bytes) == 0;
}

/* Whether two views describe the same dataset: shape, counts and every
 * column's bytes (floats compared bit for bit). */
static inline int views_equal(const pidail_dataset_view* a, const pidail_dataset_view* b) {
    size_t n, rows, acts;
    if (a->size != b->size || a->obs_dim != b->obs_dim || a->action_dim != b->action_dim ||
        a->action_count != b->action_count || a->kind != b->kind || a->episode_count != b->episode_count) {
        return 0;
    }
    n = (size_t)a->size;
    rows = n * (size_t)a->obs_dim;
    acts = n * (size_t)a->action_dim;
    if ((a->discrete_actions == NULL) != (b->discrete_actions == NULL) && n > 0) return 0;
    if ((a->continuous_actions == NULL) != (b->continuous_actions == NULL) && n > 0) return 0;
    if ((a->deviated == NULL) != (b->deviated == NULL) && n > 0) return 0;
    return same_bytes_(a->obs, b->obs, rows * sizeof(float)) &&
           same_bytes_(a->next_obs, b->next_obs, rows * sizeof(float)) &&
           (a->kind == PIDAIL_ACTION_DISCRETE
                ? same_bytes_(a->discrete_actions, b->discrete_actions, n * sizeof(int32_t))
                : same_bytes_(a->continuous_actions, b->continuous_actions, acts * sizeof(float))) &&
           same_bytes_(a->rewards, b->rewards, n * sizeof(float)) && same_bytes_(a->terminated, b->terminated, n) &&
           same_bytes_(a->truncated, b->truncated, n) && same_bytes_(a->episode, b->episode, n * sizeof(int64_t)) &&
           same_bytes_(a->step, b->step, n * sizeof(int64_t)) &&
           same_bytes_(a->demonstrator, b->demonstrator, n * sizeof(int32_t)) &&
           (a->deviated == NULL || same_bytes_(a->deviated, b->deviated, n));
}

static inline int datasets_equal(const pidail_dataset* a, const pidail_dataset* b) {
    const pidail_dataset_view va = view_of(a);
    const pidail_dataset_view vb = view_of(b);
    return views_equal(&va, &vb);
}

/* A deep copy of a dataset's view, plus the borrowed pointers it had. */
typedef struct snapshot {
    pidail_dataset_view copy;     /* pointers into the copies below */
    pidail_dataset_view original; /* the borrowed pointers as they were */
    void* blocks[11];
} snapshot;

static inline void* snapshot_dup_(snapshot* s, int slot, const void* src, size_t bytes) {
    if (src == NULL) {
        s->blocks[slot] = NULL;
        return NULL;
    }
    s->blocks[slot] = fixture_alloc_(bytes);
    if (bytes > 0) memcpy(s->blocks[slot], src, bytes);
    return s->blocks[slot];
}

static inline void snapshot_take(const pidail_dataset* ds, snapshot* s) {
    const pidail_dataset_view v = view_of(ds);
    const size_t n = (size_t)v.size;
    const size_t rows = n * (size_t)v.obs_dim;
    s->original = v;
    s->copy = v;
    s->copy.obs = (const float*)snapshot_dup_(s, 0, v.obs, rows * sizeof(float));
    s->copy.next_obs = (const float*)snapshot_dup_(s, 1, v.next_obs, rows * sizeof(float));
    s->copy.discrete_actions = (const int32_t*)snapshot_dup_(s, 2, v.discrete_actions, n * sizeof(int32_t));
    s->copy.continuous_actions =
        (const float*)snapshot_dup_(s, 3, v.continuous_actions, n * (size_t)v.action_dim * sizeof(float));
    s->copy.rewards = (const float*)snapshot_dup_(s, 4, v.rewards, n * sizeof(float));
    s->copy.terminated = (const uint8_t*)snapshot_dup_(s, 5, v.terminated, n);
    s->copy.truncated = (const uint8_t*)snapshot_dup_(s, 6, v.truncated, n);
    s->copy.episode = (const int64_t*)snapshot_dup_(s, 7, v.episode, n * sizeof(int64_t));
    s->copy.step = (const int64_t*)snapshot_dup_(s, 8, v.step, n * sizeof(int64_t));
    s->copy.demonstrator = (const int32_t*)snapshot_dup_(s, 9, v.demonstrator, n * sizeof(int32_t));
    s->copy.deviated = (const uint8_t*)snapshot_dup_(s, 10, v.deviated, n);
}

static inline void snapshot_free(snapshot* s) {
    int i;
    for (i = 0; i < 11; ++i) free(s->blocks[i]);
    memset(s, 0, sizeof *s);
}

/* The dataset holds what it held when the snapshot was taken. */
static inline int dataset_matches(const pidail_dataset* ds, const snapshot* s) {
    const pidail_dataset_view v = view_of(ds);
    return views_equal(&v, &s->copy);
}

/* The dataset holds what it held, at the same addresses: a failed call
 * "changes nothing", so borrowed pointers taken before it stay valid. */
static inline int dataset_unchanged(const pidail_dataset* ds, const snapshot* s) {
    const pidail_dataset_view v = view_of(ds);
    const pidail_dataset_view* o = &s->original;
    return views_equal(&v, &s->copy) && v.obs == o->obs && v.next_obs == o->next_obs &&
           v.discrete_actions == o->discrete_actions && v.continuous_actions == o->continuous_actions &&
           v.rewards == o->rewards && v.terminated == o->terminated && v.truncated == o->truncated &&
           v.episode == o->episode && v.step == o->step && v.demonstrator == o->demonstrator &&
           v.deviated == o->deviated;
}

#endif /* PIDAIL_TESTS_CAPI_FIXTURES_H */
