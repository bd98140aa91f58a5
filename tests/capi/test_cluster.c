/* Clustering through the public C API: def defaults and sizes, matrix views
 * in every layout, every rejected input (with *out left alone and a message
 * naming the argument), accessors, capacities, cuts, predict, progress and
 * cancelling, and the dataset's observation view. */
#include <math.h>
#include <pidail/pidail.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"

/* Three groups: points 0, 1, 4 near (0, 0); 2, 3, 5 near (10, 10); 6, 7 near (20, 0). */
#define N_POINTS 8
static const float kPoints[N_POINTS * 2] = {0.0f, 0.0f, 0.5f, 0.2f,  10.0f, 10.0f, 10.3f, 9.8f,
                                            0.2f, 0.4f, 9.9f, 10.1f, 20.0f, 0.0f,  20.5f, 0.3f};
static const int32_t kGroups[N_POINTS] = {0, 0, 1, 1, 0, 1, 2, 2};

static pidail_matrix_view row_major_view(const float* data, int64_t rows, int64_t cols) {
    pidail_matrix_view v;
    v.data = data;
    v.rows = rows;
    v.cols = cols;
    v.row_stride = cols;
    v.col_stride = 1;
    return v;
}

static pidail_matrix_view points_view(void) {
    return row_major_view(kPoints, N_POINTS, 2);
}

/* Whether two labelings are the same partition (a bijection between labels). */
static int same_partition(const int32_t* a, const int32_t* b, int64_t n) {
    int64_t i, j;
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j) {
            if ((a[i] == a[j]) != (b[i] == b[j])) return 0;
        }
    }
    return 1;
}

static pidail_kmeans_def kmeans_def(int32_t k) {
    pidail_kmeans_def d;
    REQUIRE_STATUS(PIDAIL_KMEANS_DEF_INIT(&d), PIDAIL_OK);
    d.k = k;
    d.n_init = 3;
    return d;
}

static pidail_agglomerative_def agglomerative_def(pidail_linkage linkage, int32_t n_clusters) {
    pidail_agglomerative_def d;
    REQUIRE_STATUS(PIDAIL_AGGLOMERATIVE_DEF_INIT(&d), PIDAIL_OK);
    d.linkage = linkage;
    d.n_clusters = n_clusters;
    return d;
}

/* ---- defs ----------------------------------------------------------------- */

static void test_def_defaults(void) {
    pidail_kmeans_def k;
    pidail_agglomerative_def a;
    memset(&k, 0x5A, sizeof k);
    memset(&a, 0x5A, sizeof a);
    REQUIRE_STATUS(pidail_kmeans_def_init(&k, sizeof k), PIDAIL_OK);
    CHECK(k.struct_size == sizeof k);
    CHECK(k.k == 8);
    CHECK(k.n_init == 10);
    CHECK(k.max_iter == 300);
    CHECK(k.tol == 1e-4);
    CHECK(k.seed == 0);
    CHECK(k.standardize == false);
    CHECK(k.threads == 0);
    CHECK(k.progress == NULL);
    CHECK(k.user_data == NULL);
    CHECK(k.algorithm == PIDAIL_KMEANS_AUTO);
    CHECK(k.init == NULL);

    REQUIRE_STATUS(pidail_agglomerative_def_init(&a, sizeof a), PIDAIL_OK);
    CHECK(a.struct_size == sizeof a);
    CHECK(a.metric == PIDAIL_METRIC_L2);
    CHECK(a.linkage == PIDAIL_LINKAGE_WARD);
    CHECK(a.distance_threshold == 0.0);
    CHECK(a.n_clusters == 2);
    CHECK(a.standardize == false);
    CHECK(a.threads == 0);
    CHECK(a.progress == NULL);
    CHECK(a.user_data == NULL);
    CHECK(a.memory_limit == 0);
}

typedef struct padded_kmeans_def {
    pidail_kmeans_def def;
    unsigned char tail[16];
} padded_kmeans_def;

typedef struct padded_agglomerative_def {
    pidail_agglomerative_def def;
    unsigned char tail[16];
} padded_agglomerative_def;

static void test_def_sizes(void) {
    static const size_t extra[] = {0, 1, 3};
    padded_kmeans_def pk, pk_before;
    padded_agglomerative_def pa, pa_before;
    size_t sizes[6];
    size_t i;
    for (i = 0; i < 3; ++i) sizes[i] = extra[i];
    sizes[3] = sizeof(pidail_kmeans_def) - 1;
    sizes[4] = sizeof(pidail_kmeans_def) + 1;
    sizes[5] = SIZE_MAX;
    for (i = 0; i < 6; ++i) {
        memset(&pk, 0x5A, sizeof pk);
        memcpy(&pk_before, &pk, sizeof pk);
        pidail_clear_error();
        CHECK_STATUS(pidail_kmeans_def_init(&pk.def, sizes[i]), PIDAIL_EDEF);
        CHECK_MESSAGE_HAS("pidail_kmeans_def_init");
        CHECK_MESSAGE_HAS("size is");
        CHECK(memcmp(&pk, &pk_before, sizeof pk) == 0);
    }
    sizes[3] = sizeof(pidail_agglomerative_def) - 1;
    sizes[4] = sizeof(pidail_agglomerative_def) + 1;
    for (i = 0; i < 6; ++i) {
        memset(&pa, 0x5A, sizeof pa);
        memcpy(&pa_before, &pa, sizeof pa);
        CHECK_STATUS(pidail_agglomerative_def_init(&pa.def, sizes[i]), PIDAIL_EDEF);
        CHECK_MESSAGE_HAS("pidail_agglomerative_def_init");
        CHECK(memcmp(&pa, &pa_before, sizeof pa) == 0);
    }
    CHECK_STATUS(pidail_kmeans_def_init(NULL, sizeof(pidail_kmeans_def)), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def is NULL");
    CHECK_STATUS(pidail_agglomerative_def_init(NULL, sizeof(pidail_agglomerative_def)), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def is NULL");

    /* The exact size writes exactly the struct, not the tail. */
    memset(&pk, 0x5A, sizeof pk);
    memcpy(&pk_before, &pk, sizeof pk);
    CHECK_STATUS(pidail_kmeans_def_init(&pk.def, sizeof pk.def), PIDAIL_OK);
    CHECK(memcmp(pk.tail, pk_before.tail, sizeof pk.tail) == 0);

    /* A def whose struct_size was never set is refused by the fits. */
    {
        pidail_matrix_view x = points_view();
        pidail_kmeans_def k = kmeans_def(2);
        pidail_agglomerative_def a = agglomerative_def(PIDAIL_LINKAGE_SINGLE, 2);
        pidail_clustering* out = SENTINEL(pidail_clustering);
        k.struct_size = 0;
        CHECK_STATUS(pidail_kmeans_fit(&x, &k, &out), PIDAIL_EDEF);
        CHECK_MESSAGE_HAS("struct_size");
        CHECK(out == SENTINEL(pidail_clustering));
        a.struct_size = (uint32_t)sizeof a + 8;
        CHECK_STATUS(pidail_agglomerative_fit(&x, &a, &out), PIDAIL_EDEF);
        CHECK_MESSAGE_HAS("struct_size");
        CHECK(out == SENTINEL(pidail_clustering));
    }
}

static void test_null_def_means_defaults(void) {
    pidail_matrix_view x = points_view();
    pidail_clustering* c = NULL;
    /* k-means: k = 8 = the number of points, so every point alone. */
    REQUIRE_STATUS(pidail_kmeans_fit(&x, NULL, &c), PIDAIL_OK);
    CHECK(pidail_clustering_count(c) == 8);
    CHECK(pidail_clustering_dim(c) == x.cols);
    CHECK(pidail_clustering_inertia(c) == 0.0);
    pidail_clustering_free(c);
    /* Agglomerative: Ward, 2 clusters. */
    c = NULL;
    REQUIRE_STATUS(pidail_agglomerative_fit(&x, NULL, &c), PIDAIL_OK);
    CHECK(pidail_clustering_count(c) == 2);
    CHECK(pidail_clustering_dim(c) == x.cols);
    CHECK(pidail_clustering_size(c) == N_POINTS);
    pidail_clustering_free(c);
}

/* ---- views in every layout ------------------------------------------------ */

/* The same points as a column-major array and as rows padded to 5 floats
 * whose padding holds NaN (which must never be read). */
static float g_column_major[N_POINTS * 2];
static float g_padded[N_POINTS * 5];

static void make_layouts(pidail_matrix_view* col, pidail_matrix_view* padded) {
    int i, j;
    for (i = 0; i < N_POINTS; ++i) {
        for (j = 0; j < 5; ++j) g_padded[i * 5 + j] = (float)NAN;
        for (j = 0; j < 2; ++j) {
            g_column_major[j * N_POINTS + i] = kPoints[i * 2 + j];
            g_padded[i * 5 + j] = kPoints[i * 2 + j];
        }
    }
    col->data = g_column_major;
    col->rows = N_POINTS;
    col->cols = 2;
    col->row_stride = 1;
    col->col_stride = N_POINTS;
    *padded = row_major_view(g_padded, N_POINTS, 2);
    padded->row_stride = 5;
}

static void check_same_labels(pidail_clustering* a, pidail_clustering* b) {
    CHECK(pidail_clustering_size(a) == pidail_clustering_size(b));
    CHECK(pidail_clustering_count(a) == pidail_clustering_count(b));
    CHECK(memcmp(pidail_clustering_labels(a), pidail_clustering_labels(b), sizeof(int32_t) * N_POINTS) == 0);
    CHECK(pidail_clustering_inertia(a) == pidail_clustering_inertia(b));
}

static void test_kmeans_in_every_layout(void) {
    pidail_matrix_view row = points_view(), col, padded;
    pidail_kmeans_def d = kmeans_def(3);
    pidail_clustering *a = NULL, *b = NULL, *c = NULL;
    float centres[6];
    make_layouts(&col, &padded);
    REQUIRE_STATUS(pidail_kmeans_fit(&row, &d, &a), PIDAIL_OK);
    REQUIRE_STATUS(pidail_kmeans_fit(&col, &d, &b), PIDAIL_OK);
    REQUIRE_STATUS(pidail_kmeans_fit(&padded, &d, &c), PIDAIL_OK);
    CHECK(pidail_clustering_size(a) == N_POINTS);
    CHECK(pidail_clustering_count(a) == 3);
    CHECK(same_partition(pidail_clustering_labels(a), kGroups, N_POINTS));
    CHECK(pidail_clustering_inertia(a) > 0.0 && isfinite(pidail_clustering_inertia(a)));
    check_same_labels(a, b);
    check_same_labels(a, c);
    /* Centres in the caller's units: the group of point 6 has mean (20.25, 0.15). */
    REQUIRE_STATUS(pidail_clustering_centers(a, centres, 6), PIDAIL_OK);
    {
        const int32_t l = pidail_clustering_labels(a)[6];
        CHECK(fabsf(centres[l * 2] - 20.25f) < 1e-4f);
        CHECK(fabsf(centres[l * 2 + 1] - 0.15f) < 1e-4f);
    }
    pidail_clustering_free(a);
    pidail_clustering_free(b);
    pidail_clustering_free(c);
}

static void test_agglomerative_in_every_layout(void) {
    static const pidail_linkage linkages[] = {PIDAIL_LINKAGE_SINGLE, PIDAIL_LINKAGE_COMPLETE, PIDAIL_LINKAGE_AVERAGE,
                                              PIDAIL_LINKAGE_WARD};
    pidail_matrix_view row = points_view(), col, padded;
    size_t i;
    make_layouts(&col, &padded);
    for (i = 0; i < 4; ++i) {
        pidail_agglomerative_def d = agglomerative_def(linkages[i], 3);
        pidail_clustering *a = NULL, *b = NULL, *c = NULL;
        double za[4 * (N_POINTS - 1)], zb[4 * (N_POINTS - 1)];
        REQUIRE_STATUS(pidail_agglomerative_fit(&row, &d, &a), PIDAIL_OK);
        REQUIRE_STATUS(pidail_agglomerative_fit(&col, &d, &b), PIDAIL_OK);
        REQUIRE_STATUS(pidail_agglomerative_fit(&padded, &d, &c), PIDAIL_OK);
        CHECK(pidail_clustering_count(a) == 3);
        /* Agglomerative labels are numbered by first point: exactly kGroups. */
        CHECK(memcmp(pidail_clustering_labels(a), kGroups, sizeof kGroups) == 0);
        check_same_labels(a, b);
        check_same_labels(a, c);
        CHECK_STATUS(pidail_clustering_dendrogram(a, za, 4 * (N_POINTS - 1)), PIDAIL_OK);
        CHECK_STATUS(pidail_clustering_dendrogram(b, zb, 4 * (N_POINTS - 1)), PIDAIL_OK);
        CHECK(memcmp(za, zb, sizeof za) == 0);
        CHECK(za[4 * (N_POINTS - 2) + 3] == N_POINTS); /* the last merge holds every point */
        pidail_clustering_free(a);
        pidail_clustering_free(b);
        pidail_clustering_free(c);
    }
}

/* ---- rejected views --------------------------------------------------------- */

typedef pidail_status (*fit_fn)(const pidail_matrix_view* x, pidail_clustering** out);

static pidail_status fit_kmeans2(const pidail_matrix_view* x, pidail_clustering** out) {
    pidail_kmeans_def d = kmeans_def(2);
    return pidail_kmeans_fit(x, &d, out);
}

static pidail_status fit_single2(const pidail_matrix_view* x, pidail_clustering** out) {
    pidail_agglomerative_def d = agglomerative_def(PIDAIL_LINKAGE_SINGLE, 2);
    return pidail_agglomerative_fit(x, &d, out);
}

static pidail_status fit_ward2(const pidail_matrix_view* x, pidail_clustering** out) {
    pidail_agglomerative_def d = agglomerative_def(PIDAIL_LINKAGE_WARD, 2);
    return pidail_agglomerative_fit(x, &d, out);
}

static void expect_fit_fails(fit_fn fit, const pidail_matrix_view* x, pidail_status want, const char* function,
                             const char* fragment) {
    pidail_clustering* out = SENTINEL(pidail_clustering);
    pidail_clear_error();
    CHECK_STATUS(fit(x, &out), want);
    CHECK_MESSAGE_HAS(function);
    CHECK_MESSAGE_HAS(fragment);
    CHECK(out == SENTINEL(pidail_clustering));
}

static void test_rejected_views(void) {
    static const fit_fn fits[] = {fit_kmeans2, fit_single2, fit_ward2};
    static const char* const names[] = {"pidail_kmeans_fit", "pidail_agglomerative_fit", "pidail_agglomerative_fit"};
    static float bad[N_POINTS * 2];
    const float square[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    size_t f;
    for (f = 0; f < 3; ++f) {
        pidail_matrix_view x;
        pidail_clustering* out = SENTINEL(pidail_clustering);
        const char* fn = names[f];

        /* NULL view and NULL out. */
        expect_fit_fails(fits[f], NULL, PIDAIL_EINVAL, fn, "x is NULL");
        x = points_view();
        pidail_clear_error();
        CHECK_STATUS(fits[f](&x, NULL), PIDAIL_EINVAL);
        CHECK_MESSAGE_HAS("out is NULL");

        x.data = NULL;
        expect_fit_fails(fits[f], &x, PIDAIL_EINVAL, fn, "x->data is NULL");
        x = points_view();
        x.rows = 0;
        expect_fit_fails(fits[f], &x, PIDAIL_EINVAL, fn, "x->rows is 0");
        x.rows = -3;
        expect_fit_fails(fits[f], &x, PIDAIL_EINVAL, fn, "x->rows is -3");
        x = points_view();
        x.cols = 0;
        x.row_stride = 1;
        expect_fit_fails(fits[f], &x, PIDAIL_EINVAL, fn, "x->cols is 0");

        /* Non-finite values, named by row and column. */
        memcpy(bad, kPoints, sizeof bad);
        bad[2 * 2 + 1] = (float)NAN;
        x = row_major_view(bad, N_POINTS, 2);
        expect_fit_fails(fits[f], &x, PIDAIL_EINVAL, fn, "row 2, column 1");
        memcpy(bad, kPoints, sizeof bad);
        bad[5 * 2 + 0] = (float)INFINITY;
        expect_fit_fails(fits[f], &x, PIDAIL_EINVAL, fn, "row 5, column 0");
        bad[5 * 2 + 0] = -(float)INFINITY;
        expect_fit_fails(fits[f], &x, PIDAIL_EINVAL, fn, "row 5, column 0");

        /* Impossible strides. */
        x = points_view();
        x.row_stride = 0;
        expect_fit_fails(fits[f], &x, PIDAIL_ESHAPE, fn, "row_stride 0");
        x = points_view();
        x.col_stride = 0;
        expect_fit_fails(fits[f], &x, PIDAIL_ESHAPE, fn, "col_stride 0");
        x = points_view();
        x.row_stride = -2;
        expect_fit_fails(fits[f], &x, PIDAIL_ESHAPE, fn, "row_stride -2");
        x = points_view();
        x.col_stride = -1;
        expect_fit_fails(fits[f], &x, PIDAIL_ESHAPE, fn, "col_stride -1");
        x = row_major_view(square, 3, 3);
        x.row_stride = 1;
        x.col_stride = 1;
        expect_fit_fails(fits[f], &x, PIDAIL_ESHAPE, fn, "overlapping");
        x.row_stride = 1;
        x.col_stride = 2;
        expect_fit_fails(fits[f], &x, PIDAIL_ESHAPE, fn, "overlapping");
        x.row_stride = 2;
        x.col_stride = 1;
        expect_fit_fails(fits[f], &x, PIDAIL_ESHAPE, fn, "overlapping");
        x = points_view();
        x.row_stride = INT64_MAX / 2;
        expect_fit_fails(fits[f], &x, PIDAIL_ESHAPE, fn, "address space");

        /* Edge layouts that are fine: one row with any col_stride, one column
         * with any row_stride. */
        x = row_major_view(square, 1, 3);
        x.row_stride = 1;
        x.col_stride = 3;
        out = NULL;
        if (f == 0) {
            pidail_kmeans_def d = kmeans_def(1);
            CHECK_STATUS(pidail_kmeans_fit(&x, &d, &out), PIDAIL_OK);
        } else {
            pidail_agglomerative_def d = agglomerative_def(PIDAIL_LINKAGE_SINGLE, 1);
            CHECK_STATUS(pidail_agglomerative_fit(&x, &d, &out), PIDAIL_OK);
        }
        pidail_clustering_free(out);
        x = row_major_view(square, 3, 1);
        x.row_stride = 3; /* the first column: 1, 4, 7 */
        out = NULL;
        CHECK_STATUS(fits[f](&x, &out), PIDAIL_OK);
        CHECK(pidail_clustering_size(out) == 3);
        pidail_clustering_free(out);
    }
}

/* ---- rejected options ------------------------------------------------------- */

static void expect_kmeans_fails(const pidail_kmeans_def* d, pidail_status want, const char* fragment) {
    pidail_matrix_view x = points_view();
    pidail_clustering* out = SENTINEL(pidail_clustering);
    pidail_clear_error();
    CHECK_STATUS(pidail_kmeans_fit(&x, d, &out), want);
    CHECK_MESSAGE_HAS("pidail_kmeans_fit");
    CHECK_MESSAGE_HAS(fragment);
    CHECK(out == SENTINEL(pidail_clustering));
}

static void test_kmeans_rejected_options(void) {
    pidail_kmeans_def d;
    int32_t as_int;
    const float init_nan[4] = {0, 0, (float)NAN, 1};
    d = kmeans_def(0);
    expect_kmeans_fails(&d, PIDAIL_EINVAL, "def->k is 0");
    d = kmeans_def(-1);
    expect_kmeans_fails(&d, PIDAIL_EINVAL, "def->k is -1");
    d = kmeans_def(N_POINTS + 1);
    expect_kmeans_fails(&d, PIDAIL_EINVAL, "def->k is 9");
    d = kmeans_def(2);
    d.n_init = 0;
    expect_kmeans_fails(&d, PIDAIL_EINVAL, "def->n_init is 0");
    d = kmeans_def(2);
    d.max_iter = 0;
    expect_kmeans_fails(&d, PIDAIL_EINVAL, "def->max_iter is 0");
    d = kmeans_def(2);
    d.tol = -1.0;
    expect_kmeans_fails(&d, PIDAIL_EINVAL, "def->tol is -1");
    d.tol = NAN;
    expect_kmeans_fails(&d, PIDAIL_EINVAL, "def->tol");
    d = kmeans_def(2);
    d.threads = -1;
    expect_kmeans_fails(&d, PIDAIL_EINVAL, "def->threads is -1");
    d = kmeans_def(2);
    as_int = 99;
    memcpy(&d.algorithm, &as_int, sizeof as_int);
    expect_kmeans_fails(&d, PIDAIL_EINVAL, "def->algorithm is 99");
    as_int = -1;
    memcpy(&d.algorithm, &as_int, sizeof as_int);
    expect_kmeans_fails(&d, PIDAIL_EINVAL, "def->algorithm is -1");
    d = kmeans_def(2);
    d.init = init_nan;
    expect_kmeans_fails(&d, PIDAIL_EINVAL, "def->init");
    /* A wrong k with init centres is an error about k: the library must not
       read k rows from an array that holds two (ASan would see it). */
    d = kmeans_def(2);
    d.init = init_nan;
    d.k = 1000000;
    expect_kmeans_fails(&d, PIDAIL_EINVAL, "def->k is 1000000");
}

static void expect_agglomerative_fails(const pidail_matrix_view* x, const pidail_agglomerative_def* d,
                                       pidail_status want, const char* fragment) {
    pidail_clustering* out = SENTINEL(pidail_clustering);
    pidail_clear_error();
    CHECK_STATUS(pidail_agglomerative_fit(x, d, &out), want);
    CHECK_MESSAGE_HAS("pidail_agglomerative_fit");
    CHECK_MESSAGE_HAS(fragment);
    CHECK(out == SENTINEL(pidail_clustering));
}

static void test_agglomerative_rejected_options(void) {
    pidail_matrix_view x = points_view();
    pidail_agglomerative_def d;
    int32_t as_int;
    static float with_zero[N_POINTS * 2];
    /* The cut. */
    d = agglomerative_def(PIDAIL_LINKAGE_SINGLE, 0);
    d.distance_threshold = -1.0;
    expect_agglomerative_fails(&x, &d, PIDAIL_EINVAL, "def->distance_threshold is -1");
    d.distance_threshold = NAN;
    expect_agglomerative_fails(&x, &d, PIDAIL_EINVAL, "def->distance_threshold");
    d = agglomerative_def(PIDAIL_LINKAGE_SINGLE, 3);
    d.distance_threshold = 2.0;
    expect_agglomerative_fails(&x, &d, PIDAIL_EINVAL, "set exactly one");
    d = agglomerative_def(PIDAIL_LINKAGE_SINGLE, 0);
    expect_agglomerative_fails(&x, &d, PIDAIL_EINVAL, "def->n_clusters is 0");
    d = agglomerative_def(PIDAIL_LINKAGE_SINGLE, N_POINTS + 1);
    expect_agglomerative_fails(&x, &d, PIDAIL_EINVAL, "def->n_clusters is 9");
    d = agglomerative_def(PIDAIL_LINKAGE_SINGLE, -2);
    expect_agglomerative_fails(&x, &d, PIDAIL_EINVAL, "def->n_clusters is -2");

    /* Enums out of range. */
    d = agglomerative_def(PIDAIL_LINKAGE_SINGLE, 2);
    as_int = 99;
    memcpy(&d.linkage, &as_int, sizeof as_int);
    expect_agglomerative_fails(&x, &d, PIDAIL_EINVAL, "def->linkage is 99");
    d = agglomerative_def(PIDAIL_LINKAGE_SINGLE, 2);
    memcpy(&d.metric, &as_int, sizeof as_int);
    expect_agglomerative_fails(&x, &d, PIDAIL_EINVAL, "def->metric is 99");
    as_int = -1;
    memcpy(&d.metric, &as_int, sizeof as_int);
    expect_agglomerative_fails(&x, &d, PIDAIL_EINVAL, "def->metric is -1");

    /* Ward needs L2. */
    d = agglomerative_def(PIDAIL_LINKAGE_WARD, 2);
    d.metric = PIDAIL_METRIC_L1;
    expect_agglomerative_fails(&x, &d, PIDAIL_EINVAL, "Ward");
    d.metric = PIDAIL_METRIC_COSINE;
    expect_agglomerative_fails(&x, &d, PIDAIL_EINVAL, "def->metric is cosine");

    /* Cosine and an all-zero point (point 0 of kPoints is (0, 0)). */
    d = agglomerative_def(PIDAIL_LINKAGE_AVERAGE, 2);
    d.metric = PIDAIL_METRIC_COSINE;
    expect_agglomerative_fails(&x, &d, PIDAIL_EINVAL, "row 0");
    memcpy(with_zero, kPoints, sizeof with_zero);
    with_zero[0] = 1.0f;
    with_zero[6] = 0.0f;
    with_zero[7] = 0.0f; /* point 3 */
    {
        pidail_matrix_view z = row_major_view(with_zero, N_POINTS, 2);
        expect_agglomerative_fails(&z, &d, PIDAIL_EINVAL, "row 3");
    }

    /* The memory limit of complete and average linkage: 8 points need 3 tiles of 64 bytes. */
    d = agglomerative_def(PIDAIL_LINKAGE_COMPLETE, 2);
    d.memory_limit = 100;
    expect_agglomerative_fails(&x, &d, PIDAIL_ENOMEM, "k-means");
    expect_agglomerative_fails(&x, &d, PIDAIL_ENOMEM, "memory_limit");
    d.memory_limit = 192;
    {
        pidail_clustering* c = NULL;
        CHECK_STATUS(pidail_agglomerative_fit(&x, &d, &c), PIDAIL_OK);
        pidail_clustering_free(c);
        d = agglomerative_def(PIDAIL_LINKAGE_SINGLE, 2);
        d.memory_limit = 1; /* no matrix: the limit does not apply */
        c = NULL;
        CHECK_STATUS(pidail_agglomerative_fit(&x, &d, &c), PIDAIL_OK);
        pidail_clustering_free(c);
    }

    d = agglomerative_def(PIDAIL_LINKAGE_SINGLE, 2);
    d.threads = -1;
    expect_agglomerative_fails(&x, &d, PIDAIL_EINVAL, "def->threads is -1");
}

/* ---- accessors, capacities -------------------------------------------------- */

static void test_null_handles(void) {
    float centres[4];
    double z[4];
    int32_t labels[1];
    pidail_clustering* out = SENTINEL(pidail_clustering);
    pidail_matrix_view x = points_view();
    CHECK(pidail_clustering_size(NULL) == 0);
    CHECK(pidail_clustering_count(NULL) == 0);
    CHECK(pidail_clustering_dim(NULL) == 0);
    CHECK(pidail_clustering_labels(NULL) == NULL);
    CHECK(isnan(pidail_clustering_inertia(NULL)));
    pidail_clustering_free(NULL);
    CHECK_STATUS(pidail_clustering_centers(NULL, centres, 4), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("c is NULL");
    CHECK_STATUS(pidail_clustering_dendrogram(NULL, z, 4), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("c is NULL");
    CHECK_STATUS(pidail_clustering_cut(NULL, 1.0, 0, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("c is NULL");
    CHECK(out == SENTINEL(pidail_clustering));
    CHECK_STATUS(pidail_clustering_predict(NULL, &x, labels, 1), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("c is NULL");
}

static void test_capacities(void) {
    pidail_matrix_view x = points_view();
    pidail_kmeans_def kd = kmeans_def(3);
    pidail_agglomerative_def ad = agglomerative_def(PIDAIL_LINKAGE_AVERAGE, 3);
    pidail_clustering *k = NULL, *a = NULL;
    float centres[7];
    double z[4 * (N_POINTS - 1)];
    int32_t labels[N_POINTS];
    size_t i;
    REQUIRE_STATUS(pidail_kmeans_fit(&x, &kd, &k), PIDAIL_OK);
    REQUIRE_STATUS(pidail_agglomerative_fit(&x, &ad, &a), PIDAIL_OK);

    for (i = 0; i < 7; ++i) centres[i] = -7.0f;
    CHECK_STATUS(pidail_clustering_centers(k, centres, 5), PIDAIL_ESHAPE);
    CHECK_MESSAGE_HAS("pidail_clustering_centers");
    CHECK_MESSAGE_HAS("capacity is 5");
    CHECK_STATUS(pidail_clustering_centers(a, centres, 0), PIDAIL_ESHAPE);
    for (i = 0; i < 7; ++i) CHECK(centres[i] == -7.0f); /* nothing written */
    CHECK_STATUS(pidail_clustering_centers(k, NULL, 6), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("out is NULL");
    CHECK_STATUS(pidail_clustering_centers(k, centres, 6), PIDAIL_OK);
    CHECK(centres[6] == -7.0f); /* exactly count x cols written */
    CHECK_STATUS(pidail_clustering_centers(a, centres, 7), PIDAIL_OK);

    for (i = 0; i < 4 * (N_POINTS - 1); ++i) z[i] = -1.0;
    CHECK_STATUS(pidail_clustering_dendrogram(a, z, 4 * (N_POINTS - 1) - 1), PIDAIL_ESHAPE);
    CHECK_MESSAGE_HAS("pidail_clustering_dendrogram");
    CHECK_MESSAGE_HAS("capacity is 27");
    for (i = 0; i < 4 * (N_POINTS - 1); ++i) CHECK(z[i] == -1.0);
    CHECK_STATUS(pidail_clustering_dendrogram(a, NULL, 28), PIDAIL_EINVAL);
    CHECK_STATUS(pidail_clustering_dendrogram(a, z, 4 * (N_POINTS - 1)), PIDAIL_OK);

    for (i = 0; i < N_POINTS; ++i) labels[i] = -5;
    CHECK_STATUS(pidail_clustering_predict(k, &x, labels, N_POINTS - 1), PIDAIL_ESHAPE);
    CHECK_MESSAGE_HAS("pidail_clustering_predict");
    CHECK_MESSAGE_HAS("capacity is 7");
    CHECK_STATUS(pidail_clustering_predict(a, &x, labels, 0), PIDAIL_ESHAPE);
    for (i = 0; i < N_POINTS; ++i) CHECK(labels[i] == -5);
    CHECK_STATUS(pidail_clustering_predict(k, &x, NULL, N_POINTS), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("labels_out is NULL");
    CHECK_STATUS(pidail_clustering_predict(k, NULL, labels, N_POINTS), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("x is NULL");

    pidail_clustering_free(k);
    pidail_clustering_free(a);
}

static void test_kmeans_has_no_dendrogram(void) {
    pidail_matrix_view x = points_view();
    pidail_kmeans_def d = kmeans_def(3);
    pidail_clustering* k = NULL;
    pidail_clustering* out = SENTINEL(pidail_clustering);
    double z[4 * (N_POINTS - 1)];
    REQUIRE_STATUS(pidail_kmeans_fit(&x, &d, &k), PIDAIL_OK);
    CHECK_STATUS(pidail_clustering_dendrogram(k, z, 4 * (N_POINTS - 1)), PIDAIL_EUNSUPPORTED);
    CHECK_MESSAGE_HAS("k-means");
    CHECK_STATUS(pidail_clustering_cut(k, 1.0, 0, &out), PIDAIL_EUNSUPPORTED);
    CHECK_MESSAGE_HAS("pidail_clustering_cut");
    CHECK(out == SENTINEL(pidail_clustering));
    pidail_clustering_free(k);
}

/* ---- cuts and predict ------------------------------------------------------- */

static void test_cut_again(void) {
    /* 1-D points 0, 1, 10, 11, 30; single linkage joins at 1, 1, 9, 19. */
    static const float line[5] = {0, 1, 10, 11, 30};
    static const double want_z[16] = {0, 1, 1, 2, 2, 3, 1, 2, 5, 6, 9, 4, 4, 7, 19, 5};
    static const int32_t three[5] = {0, 0, 1, 1, 2};
    pidail_matrix_view x = row_major_view(line, 5, 1);
    pidail_agglomerative_def d = agglomerative_def(PIDAIL_LINKAGE_SINGLE, 2);
    pidail_clustering *c = NULL, *cut = NULL, *out = SENTINEL(pidail_clustering);
    double z[16];
    REQUIRE_STATUS(pidail_agglomerative_fit(&x, &d, &c), PIDAIL_OK);
    CHECK(pidail_clustering_count(c) == 2);
    CHECK_STATUS(pidail_clustering_dendrogram(c, z, 16), PIDAIL_OK);
    CHECK(memcmp(z, want_z, sizeof z) == 0);

    REQUIRE_STATUS(pidail_clustering_cut(c, 9.5, 0, &cut), PIDAIL_OK);
    CHECK(pidail_clustering_count(cut) == 2);
    pidail_clustering_free(cut);
    cut = NULL;
    REQUIRE_STATUS(pidail_clustering_cut(c, 9.0, 0, &cut), PIDAIL_OK); /* the merge at 9 is undone */
    CHECK(pidail_clustering_count(cut) == 3);
    CHECK(memcmp(pidail_clustering_labels(cut), three, sizeof three) == 0);
    CHECK(pidail_clustering_inertia(cut) == 1.0);
    pidail_clustering_free(cut);
    cut = NULL;
    REQUIRE_STATUS(pidail_clustering_cut(c, 0.0, 4, &cut), PIDAIL_OK);
    CHECK(pidail_clustering_count(cut) == 4);
    CHECK(pidail_clustering_count(c) == 2); /* the original is unchanged */

    CHECK_STATUS(pidail_clustering_cut(c, 0.0, 0, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("n_clusters");
    CHECK_STATUS(pidail_clustering_cut(c, 1.0, 1, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("set exactly one");
    CHECK_STATUS(pidail_clustering_cut(c, -1.0, 0, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("distance_threshold is -1");
    CHECK_STATUS(pidail_clustering_cut(c, 0.0, 6, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("n_clusters is 6");
    CHECK_STATUS(pidail_clustering_cut(c, 1.0, 0, NULL), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("out is NULL");
    CHECK(out == SENTINEL(pidail_clustering));

    /* A cut outlives the clustering it was cut from. */
    pidail_clustering_free(c);
    CHECK_STATUS(pidail_clustering_dendrogram(cut, z, 16), PIDAIL_OK);
    CHECK(memcmp(z, want_z, sizeof z) == 0);
    {
        pidail_clustering* again = NULL;
        CHECK_STATUS(pidail_clustering_cut(cut, 1.5, 0, &again), PIDAIL_OK);
        CHECK(pidail_clustering_count(again) == 3);
        pidail_clustering_free(again);
    }
    pidail_clustering_free(cut);
}

static void test_predict(void) {
    pidail_matrix_view x = points_view(), col, padded;
    pidail_kmeans_def kd = kmeans_def(3);
    pidail_agglomerative_def ad = agglomerative_def(PIDAIL_LINKAGE_COMPLETE, 3);
    pidail_clustering *k = NULL, *a = NULL;
    int32_t labels[N_POINTS];
    const float queries[4] = {19, 1, 1, 1};
    const float three_cols[6] = {1, 2, 3, 4, 5, 6};
    float with_nan[4] = {0, 0, 0, 0};
    pidail_matrix_view q = row_major_view(queries, 2, 2);
    pidail_matrix_view wide = row_major_view(three_cols, 2, 3);
    pidail_matrix_view nan_view = row_major_view(with_nan, 2, 2);
    make_layouts(&col, &padded);
    kd.standardize = true;
    REQUIRE_STATUS(pidail_kmeans_fit(&x, &kd, &k), PIDAIL_OK);
    REQUIRE_STATUS(pidail_agglomerative_fit(&x, &ad, &a), PIDAIL_OK);

    CHECK_STATUS(pidail_clustering_predict(k, &x, labels, N_POINTS), PIDAIL_OK);
    CHECK(memcmp(labels, pidail_clustering_labels(k), sizeof labels) == 0);
    memset(labels, 0xff, sizeof labels);
    CHECK_STATUS(pidail_clustering_predict(k, &col, labels, N_POINTS), PIDAIL_OK);
    CHECK(memcmp(labels, pidail_clustering_labels(k), sizeof labels) == 0);
    CHECK_STATUS(pidail_clustering_predict(a, &padded, labels, N_POINTS), PIDAIL_OK);
    CHECK(memcmp(labels, pidail_clustering_labels(a), sizeof labels) == 0);

    CHECK_STATUS(pidail_clustering_predict(k, &q, labels, 2), PIDAIL_OK);
    CHECK(labels[0] == pidail_clustering_labels(k)[6]);
    CHECK(labels[1] == pidail_clustering_labels(k)[0]);
    CHECK_STATUS(pidail_clustering_predict(a, &q, labels, 2), PIDAIL_OK);
    CHECK(labels[0] == 2 && labels[1] == 0);

    CHECK_STATUS(pidail_clustering_predict(k, &wide, labels, 2), PIDAIL_ESHAPE);
    CHECK_MESSAGE_HAS("x->cols is 3");
    CHECK_STATUS(pidail_clustering_predict(a, &wide, labels, 2), PIDAIL_ESHAPE);
    with_nan[3] = (float)NAN;
    CHECK_STATUS(pidail_clustering_predict(k, &nan_view, labels, 2), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("row 1, column 1");
    nan_view.row_stride = 0;
    CHECK_STATUS(pidail_clustering_predict(k, &nan_view, labels, 2), PIDAIL_ESHAPE);

    pidail_clustering_free(k);
    pidail_clustering_free(a);
}

/* ---- progress ---------------------------------------------------------------- */

typedef struct progress_log {
    int calls;
    int cancel_at; /* return 1 on this call (1-based); 0: never */
    int stage_ok;
    int64_t last_done;
    int64_t last_total;
} progress_log;

static int32_t log_progress(const pidail_progress* p, void* user_data) {
    progress_log* log = (progress_log*)user_data;
    ++log->calls;
    if (p == NULL || p->stage == NULL) {
        log->stage_ok = 0;
        return 1;
    }
    if (strcmp(p->stage, "kmeans") != 0 && strcmp(p->stage, "agglomerative") != 0) log->stage_ok = 0;
    if (p->struct_size != sizeof *p) log->stage_ok = 0;
    log->last_done = p->done;
    log->last_total = p->total;
    return log->calls == log->cancel_at ? 1 : 0;
}

static void test_progress_and_cancel(void) {
    pidail_matrix_view x = points_view();
    pidail_kmeans_def kd = kmeans_def(3);
    pidail_agglomerative_def ad = agglomerative_def(PIDAIL_LINKAGE_WARD, 3);
    pidail_clustering* c = NULL;
    pidail_clustering* out = SENTINEL(pidail_clustering);
    progress_log log;

    memset(&log, 0, sizeof log);
    log.stage_ok = 1;
    kd.progress = log_progress;
    kd.user_data = &log;
    kd.max_iter = 20;
    REQUIRE_STATUS(pidail_kmeans_fit(&x, &kd, &c), PIDAIL_OK);
    CHECK(log.calls >= 3); /* at least one iteration per restart */
    CHECK(log.stage_ok);
    CHECK(log.last_done == log.calls);
    CHECK(log.last_total == 3 * 20);
    pidail_clustering_free(c);

    memset(&log, 0, sizeof log);
    log.stage_ok = 1;
    log.cancel_at = 1;
    pidail_clear_error();
    CHECK_STATUS(pidail_kmeans_fit(&x, &kd, &out), PIDAIL_ECANCELLED);
    CHECK_MESSAGE_HAS("cancelled");
    CHECK(out == SENTINEL(pidail_clustering));
    CHECK(log.calls == 1);

    memset(&log, 0, sizeof log);
    log.stage_ok = 1;
    ad.progress = log_progress;
    ad.user_data = &log;
    c = NULL;
    REQUIRE_STATUS(pidail_agglomerative_fit(&x, &ad, &c), PIDAIL_OK);
    CHECK(log.calls >= 1);
    CHECK(log.stage_ok);
    CHECK(log.last_done == N_POINTS - 1);
    CHECK(log.last_total == N_POINTS - 1);
    pidail_clustering_free(c);

    memset(&log, 0, sizeof log);
    log.stage_ok = 1;
    log.cancel_at = 1;
    pidail_clear_error();
    CHECK_STATUS(pidail_agglomerative_fit(&x, &ad, &out), PIDAIL_ECANCELLED);
    CHECK_MESSAGE_HAS("pidail_agglomerative_fit");
    CHECK_MESSAGE_HAS("cancelled");
    CHECK(out == SENTINEL(pidail_clustering));
}

/* ---- the dataset's observations -------------------------------------------- */

static void test_dataset_observations(void) {
    static const int64_t lengths[2] = {5, 7};
    pidail_dataset* ds = dataset_make(3, PIDAIL_ACTION_DISCRETE, 4, lengths, 2, false, 1);
    pidail_dataset* empty = NULL;
    pidail_dataset_view dv = view_of(ds);
    pidail_matrix_view x;
    pidail_kmeans_def d = kmeans_def(2);
    pidail_clustering* c = NULL;
    pidail_clustering* out = SENTINEL(pidail_clustering);

    memset(&x, 0, sizeof x);
    REQUIRE_STATUS(pidail_dataset_observations(ds, &x), PIDAIL_OK);
    CHECK(x.rows == 12);
    CHECK(x.rows == dv.size);
    CHECK(x.cols == 3);
    CHECK(x.row_stride == 3);
    CHECK(x.col_stride == 1);
    CHECK(x.data == dv.obs);
    CHECK(memcmp(x.data, dv.obs, sizeof(float) * 12 * 3) == 0);

    /* Clustering the observations: the two episodes are far apart
     * (fixture observations start at seed * 1000). */
    REQUIRE_STATUS(pidail_kmeans_fit(&x, &d, &c), PIDAIL_OK);
    CHECK(pidail_clustering_size(c) == 12);
    {
        const int32_t* l = pidail_clustering_labels(c);
        int i, ok = 1;
        for (i = 0; i < 12; ++i) ok = ok && (l[i] == l[0]) == (i < 5);
        CHECK(ok);
    }
    pidail_clustering_free(c);

    CHECK_STATUS(pidail_dataset_observations(NULL, &x), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("ds is NULL");
    CHECK_STATUS(pidail_dataset_observations(ds, NULL), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("out is NULL");

    /* An empty dataset gives an empty view, which the clusterers refuse. */
    REQUIRE_STATUS(pidail_dataset_create(&empty, 2, PIDAIL_ACTION_DISCRETE, 2), PIDAIL_OK);
    REQUIRE_STATUS(pidail_dataset_observations(empty, &x), PIDAIL_OK);
    CHECK(x.rows == 0);
    CHECK(x.cols == 2);
    CHECK_STATUS(pidail_kmeans_fit(&x, &d, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("x->rows is 0");
    CHECK(out == SENTINEL(pidail_clustering));
    pidail_dataset_free(empty);
    pidail_dataset_free(ds);
}

int main(void) {
    RUN(test_def_defaults);
    RUN(test_def_sizes);
    RUN(test_null_def_means_defaults);
    RUN(test_kmeans_in_every_layout);
    RUN(test_agglomerative_in_every_layout);
    RUN(test_rejected_views);
    RUN(test_kmeans_rejected_options);
    RUN(test_agglomerative_rejected_options);
    RUN(test_null_handles);
    RUN(test_capacities);
    RUN(test_kmeans_has_no_dendrogram);
    RUN(test_cut_again);
    RUN(test_predict);
    RUN(test_progress_and_cancel);
    RUN(test_dataset_observations);
    return check_summary();
}
