/* The pruning API from C: defs, every pruner through pidail_prune, the
 * report's accessors, quality against deviated flags, the one-call
 * pipelines, and bad inputs (clear status, message naming the argument,
 * out-parameters untouched). Public headers only. */
#include <math.h>
#include <pidail/pidail.h>
#include <stdint.h>
#include <string.h>

#include "check.h"

/* One episode of 12 steps, observations s_t = t (t < 6) or 100 + t, actions
 * 0 in the first half and 0 1 0 1 0 0 in the second; steps 7 and 9 (the 1s)
 * deviated. */
static pidail_dataset* two_halves(int with_deviated) {
    float obs[13];
    int32_t actions[12];
    float rewards[12];
    uint8_t deviated[12];
    int t;
    pidail_dataset* ds = NULL;
    for (t = 0; t <= 12; ++t) obs[t] = t < 6 ? (float)t : 100.0f + (float)t;
    for (t = 0; t < 12; ++t) {
        actions[t] = (t == 7 || t == 9) ? 1 : 0;
        rewards[t] = 1.0f;
        deviated[t] = (uint8_t)actions[t];
    }
    REQUIRE_STATUS(pidail_dataset_create(&ds, 1, PIDAIL_ACTION_DISCRETE, 2), PIDAIL_OK);
    REQUIRE_STATUS(pidail_dataset_add_episode(ds, 12, obs, actions, rewards, true, 0, with_deviated ? deviated : NULL),
                   PIDAIL_OK);
    return ds;
}

static const int32_t kHalves[12] = {0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1};

static void test_def_init_and_defaults(void) {
    pidail_prune_def def;
    memset(&def, 0xab, sizeof def);
    REQUIRE_STATUS(PIDAIL_PRUNE_DEF_INIT(&def), PIDAIL_OK);
    CHECK(def.struct_size == sizeof def);
    CHECK(def.method == PIDAIL_PRUNE_GROUP_DISPERSION);
    CHECK(def.measure == PIDAIL_DISPERSION_VARIANCE);
    CHECK(def.threshold == PIDAIL_THRESHOLD_PERCENTILE);
    CHECK(def.remove_above_percentile == 80.0);
    CHECK(def.keep_percent == 80.0);
    CHECK(def.horizon == 10);
    CHECK(def.min_group_size == 10);
    CHECK(def.value_source == PIDAIL_VALUE_RETURNS);
    CHECK(def.gamma == 0.99);
    CHECK(def.threads == 0);
    CHECK(def.progress == NULL);
    CHECK(def.gate_percentile == 0.0);
    CHECK_STATUS(pidail_prune_def_init(&def, 3), PIDAIL_EDEF);
    CHECK_MESSAGE_HAS("pidail_prune_def");
    CHECK_STATUS(pidail_prune_def_init(NULL, sizeof def), PIDAIL_EINVAL);
}

static void test_group_dispersion_report(void) {
    pidail_dataset* ds = two_halves(1);
    pidail_prune_def def;
    pidail_prune_report* r = NULL;
    pidail_prune_group g;
    pidail_prune_quality q;
    const uint8_t* keep;
    int t;
    PIDAIL_PRUNE_DEF_INIT(&def);
    def.remove_above_percentile = 50.0;
    def.min_group_size = 1;
    REQUIRE_STATUS(pidail_prune(ds, kHalves, 12, &def, &r), PIDAIL_OK);
    CHECK(pidail_prune_report_size(r) == 12);
    CHECK(pidail_prune_report_kept(r) == 6);
    CHECK(pidail_prune_report_group_count(r) == 2);
    /* Gini of the mixed half: 1 - (4/6)^2 - (2/6)^2 = 4/9; the median of 0 and 4/9. */
    CHECK(fabs(pidail_prune_report_threshold(r) - 2.0 / 9.0) < 1e-15);
    keep = pidail_prune_report_keep(r);
    REQUIRE(keep != NULL);
    for (t = 0; t < 12; ++t) CHECK(keep[t] == (t < 6 ? 1 : 0));

    memset(&g, 0, sizeof g);
    g.struct_size = sizeof g;
    REQUIRE_STATUS(pidail_prune_report_group(r, 1, &g), PIDAIL_OK);
    CHECK(g.size == 6 && g.kept == 0 && g.pruned);
    CHECK(g.decision == PIDAIL_GROUP_REMOVED);
    CHECK(fabs(g.score - 4.0 / 9.0) < 1e-15);
    CHECK(fabs(g.cut - 2.0 / 9.0) < 1e-15);
    REQUIRE_STATUS(pidail_prune_report_group(r, 0, &g), PIDAIL_OK);
    CHECK(g.decision == PIDAIL_GROUP_KEPT && !g.pruned && g.score == 0.0);

    CHECK_STATUS(pidail_prune_report_group(r, 2, &g), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("g is 2; the report has groups 0 .. 1");
    CHECK_STATUS(pidail_prune_report_group(r, -1, &g), PIDAIL_EINVAL);
    g.struct_size = 8;
    CHECK_STATUS(pidail_prune_report_group(r, 0, &g), PIDAIL_EDEF);
    CHECK_MESSAGE_HAS("sizeof(pidail_prune_group)");

    /* Removed: steps 6..11, of which 7 and 9 deviated. */
    memset(&q, 0, sizeof q);
    q.struct_size = sizeof q;
    REQUIRE_STATUS(pidail_prune_report_quality(r, ds, &q), PIDAIL_OK);
    CHECK(q.true_pos == 2 && q.false_pos == 4 && q.true_neg == 6 && q.false_neg == 0);
    CHECK(fabs(q.precision - 1.0 / 3.0) < 1e-15 && q.recall == 1.0);
    CHECK(fabs(q.f1 - 0.5) < 1e-15);
    pidail_prune_report_free(r);
    pidail_dataset_free(ds);
}

static void test_every_method_runs(void) {
    pidail_dataset* ds = two_halves(0);
    pidail_prune_def def;
    pidail_prune_report* r = NULL;
    int method, measure;
    for (method = 0; method < 4; ++method) {
        for (measure = 0; measure < 2; ++measure) {
            PIDAIL_PRUNE_DEF_INIT(&def);
            def.method = (pidail_prune_method)method;
            def.measure = (pidail_dispersion)measure;
            def.min_group_size = 1;
            def.horizon = 3;
            def.remove_above_percentile = 0.0;
            def.keep_percent = 0.0;
            r = NULL;
            REQUIRE_STATUS(pidail_prune(ds, kHalves, 12, &def, &r), PIDAIL_OK);
            CHECK(pidail_prune_report_size(r) == 12);
            /* Every pruner removes something from the mixed half at X = 0. */
            CHECK(pidail_prune_report_kept(r) < 12);
            CHECK(pidail_prune_report_kept(r) >= 6);
            pidail_prune_report_free(r);
        }
    }
    /* Action frequency at X = 0 keeps the mode of the mixed half: its four 0s. */
    PIDAIL_PRUNE_DEF_INIT(&def);
    def.method = PIDAIL_PRUNE_ACTION_FREQUENCY;
    def.keep_percent = 0.0;
    def.min_group_size = 1;
    REQUIRE_STATUS(pidail_prune(ds, kHalves, 12, &def, &r), PIDAIL_OK);
    CHECK(pidail_prune_report_kept(r) == 10);
    pidail_prune_report_free(r);
    /* NULL def: min_group_size 10 leaves both groups of 6 whole. */
    REQUIRE_STATUS(pidail_prune(ds, kHalves, 12, NULL, &r), PIDAIL_OK);
    CHECK(pidail_prune_report_kept(r) == 12);
    pidail_prune_report_free(r);
    pidail_dataset_free(ds);
}

static void test_bad_inputs(void) {
    pidail_dataset* ds = two_halves(0);
    pidail_prune_def def;
    pidail_prune_report* r = SENTINEL(pidail_prune_report);
    pidail_prune_quality q;
    int32_t labels[12];
    memcpy(labels, kHalves, sizeof labels);
    PIDAIL_PRUNE_DEF_INIT(&def);

    CHECK_STATUS(pidail_prune(NULL, kHalves, 12, &def, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("ds is NULL");
    CHECK_STATUS(pidail_prune(ds, kHalves, 12, &def, NULL), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("out is NULL");
    CHECK_STATUS(pidail_prune(ds, NULL, 12, &def, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("labels is NULL");
    CHECK_STATUS(pidail_prune(ds, kHalves, 11, &def, &r), PIDAIL_ESHAPE);
    CHECK_MESSAGE_HAS("n is 11 but the dataset holds 12");
    labels[3] = 12;
    CHECK_STATUS(pidail_prune(ds, labels, 12, &def, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("labels[3] is 12");
    labels[3] = -7;
    CHECK_STATUS(pidail_prune(ds, labels, 12, &def, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("labels[3] is -7");

    def.method = (pidail_prune_method)9;
    CHECK_STATUS(pidail_prune(ds, kHalves, 12, &def, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def->method is 9");
    PIDAIL_PRUNE_DEF_INIT(&def);
    def.measure = (pidail_dispersion)-1;
    CHECK_STATUS(pidail_prune(ds, kHalves, 12, &def, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def->measure is -1");
    PIDAIL_PRUNE_DEF_INIT(&def);
    def.value_source = (pidail_value_source)2;
    CHECK_STATUS(pidail_prune(ds, kHalves, 12, &def, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def->value_source is 2");
    PIDAIL_PRUNE_DEF_INIT(&def);
    CHECK(def.fitted_q_steps == 5000 && def.seed == 0);
    def.method = PIDAIL_PRUNE_ACTION_VALUE;
    def.value_source = PIDAIL_VALUE_FITTED_Q;
    def.fitted_q_steps = 0;
    CHECK_STATUS(pidail_prune(ds, kHalves, 12, &def, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.fitted_q_steps is 0");
    /* A short fit runs and thins the groups by its values. */
    def.fitted_q_steps = 200;
    def.min_group_size = 2;
    def.keep_percent = 50.0;
    REQUIRE_STATUS(pidail_prune(ds, kHalves, 12, &def, &r), PIDAIL_OK);
    CHECK(pidail_prune_report_kept(r) > 0 && pidail_prune_report_kept(r) < 12);
    pidail_prune_report_free(r);
    r = SENTINEL(pidail_prune_report);
    PIDAIL_PRUNE_DEF_INIT(&def);
    def.remove_above_percentile = NAN;
    CHECK_STATUS(pidail_prune(ds, kHalves, 12, &def, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.remove_above_percentile is nan");
    PIDAIL_PRUNE_DEF_INIT(&def);
    def.gamma = -0.1;
    CHECK_STATUS(pidail_prune(ds, kHalves, 12, &def, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.gamma is -0.1");
    PIDAIL_PRUNE_DEF_INIT(&def);
    def.threads = -2;
    CHECK_STATUS(pidail_prune(ds, kHalves, 12, &def, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.threads is -2");
    def.struct_size = 0;
    CHECK_STATUS(pidail_prune(ds, kHalves, 12, &def, &r), PIDAIL_EDEF);
    CHECK(r == SENTINEL(pidail_prune_report));

    /* Quality needs deviated flags and the same dataset. */
    PIDAIL_PRUNE_DEF_INIT(&def);
    r = NULL;
    REQUIRE_STATUS(pidail_prune(ds, kHalves, 12, &def, &r), PIDAIL_OK);
    memset(&q, 0, sizeof q);
    q.struct_size = sizeof q;
    CHECK_STATUS(pidail_prune_report_quality(r, ds, &q), PIDAIL_EUNSUPPORTED);
    CHECK_MESSAGE_HAS("no deviated flags");
    {
        pidail_dataset* other = two_halves(1);
        pidail_dataset* half = NULL;
        uint8_t keep[12] = {1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0};
        REQUIRE_STATUS(pidail_dataset_select(other, keep, 12, &half), PIDAIL_OK);
        CHECK_STATUS(pidail_prune_report_quality(r, half, &q), PIDAIL_ESHAPE);
        CHECK_MESSAGE_HAS("ds holds 6 transitions but the report is of 12");
        pidail_dataset_free(half);
        pidail_dataset_free(other);
    }
    pidail_prune_report_free(r);

    /* NULL handles. */
    CHECK(pidail_prune_report_keep(NULL) == NULL);
    CHECK(pidail_prune_report_kept(NULL) == 0);
    CHECK(pidail_prune_report_size(NULL) == 0);
    CHECK(pidail_prune_report_group_count(NULL) == 0);
    CHECK(isnan(pidail_prune_report_threshold(NULL)));
    pidail_prune_report_free(NULL);
    pidail_dataset_free(ds);
}

static int cancel_at_once(const pidail_progress* p, void* user_data) {
    int* calls = (int*)user_data;
    ++*calls;
    return strcmp(p->stage, "prune") == 0;
}

static void test_cancel(void) {
    pidail_dataset* ds = two_halves(0);
    pidail_prune_def def;
    pidail_prune_report* r = SENTINEL(pidail_prune_report);
    int calls = 0;
    PIDAIL_PRUNE_DEF_INIT(&def);
    def.progress = cancel_at_once;
    def.user_data = &calls;
    CHECK_STATUS(pidail_prune(ds, kHalves, 12, &def, &r), PIDAIL_ECANCELLED);
    CHECK(calls == 1);
    CHECK(r == SENTINEL(pidail_prune_report));
    pidail_dataset_free(ds);
}

static void test_pipelines(void) {
    pidail_dataset* ds = two_halves(1);
    pidail_dataset* pruned = SENTINEL(pidail_dataset);
    pidail_prune_report* r = SENTINEL(pidail_prune_report);
    pidail_kmeans_def km;
    pidail_agglomerative_def ag;
    pidail_prune_def def;
    pidail_dataset_view v;

    PIDAIL_KMEANS_DEF_INIT(&km);
    km.k = 2;
    PIDAIL_PRUNE_DEF_INIT(&def);
    def.remove_above_percentile = 50.0;
    def.min_group_size = 1;
    REQUIRE_STATUS(pidail_prune_with_kmeans(ds, &km, &def, &pruned, &r), PIDAIL_OK);
    CHECK(pidail_prune_report_kept(r) == 6);
    memset(&v, 0, sizeof v);
    v.struct_size = sizeof v;
    REQUIRE_STATUS(pidail_dataset_view_get(pruned, &v), PIDAIL_OK);
    CHECK(v.size == 6 && v.obs[5] == 5.0f && v.deviated != NULL);
    pidail_dataset_free(pruned);
    pidail_prune_report_free(r);

    PIDAIL_AGGLOMERATIVE_DEF_INIT(&ag);
    ag.linkage = PIDAIL_LINKAGE_AVERAGE;
    ag.n_clusters = 2;
    pruned = NULL;
    REQUIRE_STATUS(pidail_prune_with_agglomerative(ds, &ag, &def, &pruned, NULL), PIDAIL_OK);
    REQUIRE_STATUS(pidail_dataset_view_get(pruned, &v), PIDAIL_OK);
    CHECK(v.size == 6);
    pidail_dataset_free(pruned);

    /* NULL defs: k = 12 (one cluster per transition below 100): every group is
       a single transition, below min_group_size 10, so everything is kept. */
    pruned = NULL;
    REQUIRE_STATUS(pidail_prune_with_kmeans(ds, NULL, NULL, &pruned, NULL), PIDAIL_OK);
    REQUIRE_STATUS(pidail_dataset_view_get(pruned, &v), PIDAIL_OK);
    CHECK(v.size == 12);
    pidail_dataset_free(pruned);
    pruned = NULL;
    REQUIRE_STATUS(pidail_prune_with_agglomerative(ds, NULL, NULL, &pruned, NULL), PIDAIL_OK);
    pidail_dataset_free(pruned);

    /* A def asking for no particular k or cut (here with a seed of its own)
       gets the same clusters as NULL: one per transition. */
    {
        pidail_kmeans_def auto_km;
        pidail_agglomerative_def auto_ag;
        REQUIRE_STATUS(PIDAIL_KMEANS_DEF_INIT(&auto_km), PIDAIL_OK);
        auto_km.k = 0;
        auto_km.seed = 5;
        pruned = NULL;
        r = NULL;
        REQUIRE_STATUS(pidail_prune_with_kmeans(ds, &auto_km, NULL, &pruned, &r), PIDAIL_OK);
        CHECK(pidail_prune_report_group_count(r) == 12 && pidail_prune_report_kept(r) == 12);
        pidail_prune_report_free(r);
        pidail_dataset_free(pruned);
        REQUIRE_STATUS(PIDAIL_AGGLOMERATIVE_DEF_INIT(&auto_ag), PIDAIL_OK);
        auto_ag.n_clusters = 0;
        pruned = NULL;
        r = NULL;
        REQUIRE_STATUS(pidail_prune_with_agglomerative(ds, &auto_ag, NULL, &pruned, &r), PIDAIL_OK);
        CHECK(pidail_prune_report_group_count(r) == 12);
        pidail_prune_report_free(r);
        pidail_dataset_free(pruned);
    }

    /* Failures leave both outputs alone. */
    pruned = SENTINEL(pidail_dataset);
    r = SENTINEL(pidail_prune_report);
    km.k = 13;
    CHECK_STATUS(pidail_prune_with_kmeans(ds, &km, &def, &pruned, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("k");
    CHECK(pruned == SENTINEL(pidail_dataset) && r == SENTINEL(pidail_prune_report));
    km.k = 2;
    def.horizon = 0;
    CHECK_STATUS(pidail_prune_with_kmeans(ds, &km, &def, &pruned, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("prune.horizon is 0");
    CHECK(pruned == SENTINEL(pidail_dataset) && r == SENTINEL(pidail_prune_report));
    CHECK_STATUS(pidail_prune_with_kmeans(ds, &km, NULL, NULL, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("pruned_out is NULL");
    CHECK_STATUS(pidail_prune_with_agglomerative(NULL, &ag, NULL, &pruned, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("ds is NULL");
    ag.metric = PIDAIL_METRIC_L1;
    ag.linkage = PIDAIL_LINKAGE_WARD;
    CHECK_STATUS(pidail_prune_with_agglomerative(ds, &ag, NULL, &pruned, &r), PIDAIL_EINVAL);
    CHECK(pruned == SENTINEL(pidail_dataset) && r == SENTINEL(pidail_prune_report));
    pidail_dataset_free(ds);
}

int main(void) {
    RUN(test_def_init_and_defaults);
    RUN(test_group_dispersion_report);
    RUN(test_every_method_runs);
    RUN(test_bad_inputs);
    RUN(test_cancel);
    RUN(test_pipelines);
    return check_summary();
}
