/*
 * prune_demonstrations: the PIDAIL method on synthetic demonstrations from
 * an inconsistent demonstrator, with every pruner of the C API.
 *
 *   prune_demonstrations
 *
 * The demonstrator moves a point on the plane towards the origin with one of
 * four actions (left, right, down, up) and knows the right one — except in
 * the upper-right quadrant, where it is unsure and acts at random 60 % of the
 * time. Every step records whether the action deviated from the expert's, so
 * pruning can be scored. The states are clustered with k-means, each pruner
 * runs on the labels, and a table shows how much each kept and how well its
 * removals match the deviations (precision, recall, F1). Finally the one-call
 * pipeline (cluster + prune + select) produces the cleaned dataset. Exits
 * non-zero on any error, printing pidail's message.
 */
#include <math.h>
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CHECK(call)                                                          \
    do {                                                                     \
        pidail_status status_ = (call);                                      \
        if (status_ != PIDAIL_OK) {                                          \
            fprintf(stderr, "%s: %s\n", #call, pidail_last_error_message()); \
            return 1;                                                        \
        }                                                                    \
    } while (0)

enum { EPISODES = 200, STEPS = 40, OBS = 2, ACTIONS = 4 };

/* A small portable generator (splitmix64), so the data is the same everywhere. */
static unsigned long long rng_state = 2026u;
static double uniform01(void) {
    unsigned long long z = (rng_state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

/* The expert: step along the axis with the larger distance to the origin. */
static int32_t expert_action(const float* s) {
    if (fabsf(s[0]) >= fabsf(s[1])) return s[0] > 0 ? 0 : 1; /* left : right */
    return s[1] > 0 ? 2 : 3;                                 /* down : up */
}

static pidail_status demonstrations(pidail_dataset** out) {
    static float obs[(STEPS + 1) * OBS];
    static int32_t actions[STEPS];
    static float rewards[STEPS];
    static uint8_t deviated[STEPS];
    static const float move[ACTIONS][OBS] = {{-0.25f, 0}, {0.25f, 0}, {0, -0.25f}, {0, 0.25f}};
    pidail_status s = pidail_dataset_create(out, OBS, PIDAIL_ACTION_DISCRETE, ACTIONS);
    for (int e = 0; e < EPISODES && s == PIDAIL_OK; ++e) {
        obs[0] = (float)(uniform01() * 8.0 - 4.0);
        obs[1] = (float)(uniform01() * 8.0 - 4.0);
        for (int t = 0; t < STEPS; ++t) {
            const float* here = obs + t * OBS;
            const int32_t best = expert_action(here);
            const int unsure = here[0] > 0.5f && here[1] > 0.5f;
            int32_t a = best;
            if (unsure && uniform01() < 0.6) a = (int32_t)(uniform01() * ACTIONS);
            actions[t] = a;
            deviated[t] = (uint8_t)(a != best);
            rewards[t] = -(fabsf(here[0]) + fabsf(here[1]));
            obs[(t + 1) * OBS] = here[0] + move[a][0];
            obs[(t + 1) * OBS + 1] = here[1] + move[a][1];
        }
        s = pidail_dataset_add_episode(*out, STEPS, obs, actions, rewards, false, 0, deviated);
    }
    return s;
}

int main(void) {
    static const struct {
        const char* name;
        pidail_prune_method method;
        pidail_threshold threshold;
        double percent; /* removed above (group pruners) or kept (thinning pruners) */
    } pruners[] = {
        {"group dispersion", PIDAIL_PRUNE_GROUP_DISPERSION, PIDAIL_THRESHOLD_PERCENTILE, 80.0},
        {"group dispersion, auto", PIDAIL_PRUNE_GROUP_DISPERSION, PIDAIL_THRESHOLD_OTSU, 0.0},
        {"outcome dispersion", PIDAIL_PRUNE_OUTCOME_DISPERSION, PIDAIL_THRESHOLD_PERCENTILE, 80.0},
        {"action value", PIDAIL_PRUNE_ACTION_VALUE, PIDAIL_THRESHOLD_PERCENTILE, 80.0},
        {"action frequency", PIDAIL_PRUNE_ACTION_FREQUENCY, PIDAIL_THRESHOLD_PERCENTILE, 50.0},
    };
    pidail_dataset* ds = NULL;
    pidail_matrix_view states;
    pidail_kmeans_def km;
    pidail_clustering* clusters = NULL;
    pidail_dataset* cleaned = NULL;
    pidail_prune_def def;
    int64_t size;
    CHECK(demonstrations(&ds));
    CHECK(pidail_dataset_observations(ds, &states));
    size = states.rows;

    PIDAIL_KMEANS_DEF_INIT(&km);
    km.k = 64;
    km.seed = 1;
    CHECK(pidail_kmeans_fit(&states, &km, &clusters));
    printf("%lld transitions, %d k-means groups\n\n", (long long)size, (int)pidail_clustering_count(clusters));
    printf("%-24s %8s %10s %7s %7s\n", "pruner", "kept", "precision", "recall", "F1");

    for (size_t i = 0; i < sizeof pruners / sizeof pruners[0]; ++i) {
        pidail_prune_report* report = NULL;
        pidail_prune_quality q;
        memset(&q, 0, sizeof q);
        q.struct_size = sizeof q;
        PIDAIL_PRUNE_DEF_INIT(&def);
        def.method = pruners[i].method;
        def.threshold = pruners[i].threshold;
        if (pruners[i].threshold == PIDAIL_THRESHOLD_PERCENTILE) {
            def.remove_above_percentile = pruners[i].percent;
            def.keep_percent = pruners[i].percent;
        }
        def.gamma = 0.9;
        CHECK(pidail_prune(ds, pidail_clustering_labels(clusters), (size_t)size, &def, &report));
        CHECK(pidail_prune_report_quality(report, ds, &q));
        printf("%-24s %7.1f%% %10.3f %7.3f %7.3f\n", pruners[i].name,
               100.0 * (double)pidail_prune_report_kept(report) / (double)size, q.precision, q.recall, q.f1);
        pidail_prune_report_free(report);
    }

    /* The one-call form: cluster, prune with the defaults, select. */
    km.k = 64;
    CHECK(pidail_prune_with_kmeans(ds, &km, NULL, &cleaned, NULL));
    {
        pidail_dataset_view v;
        memset(&v, 0, sizeof v);
        v.struct_size = sizeof v;
        CHECK(pidail_dataset_view_get(cleaned, &v));
        printf("\npidail_prune_with_kmeans: %lld of %lld transitions kept\n", (long long)v.size, (long long)size);
    }
    pidail_dataset_free(cleaned);
    pidail_clustering_free(clusters);
    pidail_dataset_free(ds);
    return 0;
}
