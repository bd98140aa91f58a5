/*
 * dataset_roundtrip: build a small demonstration dataset through the C API,
 * save it as .npz, and check a dataset file against the same contents.
 *
 *   dataset_roundtrip write discrete|continuous OUT.npz
 *   dataset_roundtrip check discrete|continuous IN.npz
 *
 * `check` accepts any file with the right contents, however it was written:
 * tests/interop/numpy_roundtrip.py re-saves our files with numpy (float64,
 * int64, compressed, Fortran order) and writes one from scratch, and this
 * program must load each of them back to exactly the numbers below.
 *
 * The contents: 5 episodes, episode e has T = 3 + e steps;
 *   observation j of s_t   = e + 0.25 t + 0.125 j          (3 values)
 *   discrete action a_t    = (e + t) mod 3                 (3 choices)
 *   continuous action a_t  = (0.5 t - e, 0.25 j t)         (2 values)
 *   reward r_t             = 1 - 0.5 t
 *   terminated             = e is even (otherwise truncated)
 *   demonstrator           = e mod 2
 *   deviated               = (7 e + t) mod 4 == 0
 * All of these are exact in float32, so "equal" means bit-identical.
 */
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { EPISODES = 5, OBS_DIM = 3, ACTION_DIM = 2, ACTION_COUNT = 3, MAX_T = 3 + EPISODES };

static float obs_value(int e, int t, int j) {
    return (float)e + 0.25f * (float)t + 0.125f * (float)j;
}
static float continuous_action(int e, int t, int j) {
    return j == 0 ? 0.5f * (float)t - (float)e : 0.25f * (float)t;
}

static int fail(const char* what, pidail_status s) {
    fprintf(stderr, "dataset_roundtrip: %s failed: %s (%s)\n", what, pidail_last_error_message(),
            pidail_status_string(s));
    return 1;
}

static pidail_status build(int continuous, pidail_dataset** out) {
    pidail_dataset* ds = NULL;
    pidail_status s =
        pidail_dataset_create(&ds, OBS_DIM, continuous ? PIDAIL_ACTION_CONTINUOUS : PIDAIL_ACTION_DISCRETE,
                              continuous ? ACTION_DIM : ACTION_COUNT);
    if (s != PIDAIL_OK) return s;
    for (int e = 0; e < EPISODES && s == PIDAIL_OK; ++e) {
        const int steps = 3 + e;
        float obs[(MAX_T + 1) * OBS_DIM];
        int32_t discrete[MAX_T];
        float cont[MAX_T * ACTION_DIM];
        float rewards[MAX_T];
        uint8_t deviated[MAX_T];
        for (int t = 0; t <= steps; ++t) {
            for (int j = 0; j < OBS_DIM; ++j) obs[t * OBS_DIM + j] = obs_value(e, t, j);
        }
        for (int t = 0; t < steps; ++t) {
            discrete[t] = (e + t) % ACTION_COUNT;
            for (int j = 0; j < ACTION_DIM; ++j) cont[t * ACTION_DIM + j] = continuous_action(e, t, j);
            rewards[t] = 1.0f - 0.5f * (float)t;
            deviated[t] = (uint8_t)((7 * e + t) % 4 == 0);
        }
        s = pidail_dataset_add_episode(ds, steps, obs, continuous ? (const void*)cont : (const void*)discrete, rewards,
                                       e % 2 == 0, e % 2, deviated);
    }
    if (s != PIDAIL_OK) {
        pidail_dataset_free(ds);
        return s;
    }
    *out = ds;
    return PIDAIL_OK;
}

/* Compares every column of `got` with the contents described above. */
static int matches(const pidail_dataset* got, int continuous) {
    pidail_dataset_view v;
    memset(&v, 0, sizeof v);
    v.struct_size = sizeof v;
    if (pidail_dataset_view_get(got, &v) != PIDAIL_OK) return 0;
    int ok = v.obs_dim == OBS_DIM && v.episode_count == EPISODES && v.deviated != NULL &&
             v.kind == (continuous ? PIDAIL_ACTION_CONTINUOUS : PIDAIL_ACTION_DISCRETE) &&
             (continuous ? v.action_dim == ACTION_DIM : v.action_count == ACTION_COUNT);
    int64_t i = 0;
    for (int e = 0; ok && e < EPISODES; ++e) {
        const int steps = 3 + e;
        for (int t = 0; ok && t < steps; ++t, ++i) {
            if (i >= v.size) return 0;
            for (int j = 0; j < OBS_DIM; ++j) {
                ok = ok && v.obs[i * OBS_DIM + j] == obs_value(e, t, j) &&
                     v.next_obs[i * OBS_DIM + j] == obs_value(e, t + 1, j);
            }
            if (continuous) {
                for (int j = 0; j < ACTION_DIM; ++j) {
                    ok = ok && v.continuous_actions[i * ACTION_DIM + j] == continuous_action(e, t, j);
                }
            } else {
                ok = ok && v.discrete_actions[i] == (e + t) % ACTION_COUNT;
            }
            const int last = t == steps - 1;
            ok = ok && v.rewards[i] == 1.0f - 0.5f * (float)t && v.episode[i] == e && v.step[i] == t &&
                 v.demonstrator[i] == e % 2 && v.deviated[i] == ((7 * e + t) % 4 == 0) &&
                 v.terminated[i] == (last && e % 2 == 0) && v.truncated[i] == (last && e % 2 == 1);
            if (!ok)
                fprintf(stderr, "dataset_roundtrip: transition %lld (episode %d, step %d) differs\n", (long long)i, e,
                        t);
        }
    }
    return ok && i == v.size;
}

int main(int argc, char** argv) {
    if (argc != 4 || (strcmp(argv[2], "discrete") != 0 && strcmp(argv[2], "continuous") != 0) ||
        (strcmp(argv[1], "write") != 0 && strcmp(argv[1], "check") != 0)) {
        fprintf(stderr, "usage: dataset_roundtrip write|check discrete|continuous FILE.npz\n");
        return 2;
    }
    const int continuous = strcmp(argv[2], "continuous") == 0;
    pidail_dataset* ds = NULL;
    pidail_status s;
    if (strcmp(argv[1], "write") == 0) {
        s = build(continuous, &ds);
        if (s != PIDAIL_OK) return fail("building the dataset", s);
        s = pidail_dataset_save(ds, argv[3]);
        pidail_dataset_free(ds);
        if (s != PIDAIL_OK) return fail("pidail_dataset_save", s);
        printf("wrote %s (%s actions)\n", argv[3], argv[2]);
        return 0;
    }
    s = pidail_dataset_load(argv[3], NULL, &ds);
    if (s != PIDAIL_OK) return fail("pidail_dataset_load", s);
    const int ok = matches(ds, continuous);
    pidail_dataset_free(ds);
    printf("%s: %s\n", argv[3], ok ? "contents match" : "CONTENTS DIFFER");
    return ok ? 0 : 1;
}
