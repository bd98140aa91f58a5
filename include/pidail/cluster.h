/**
 * @file cluster.h
 * @brief Grouping similar observations: k-means and agglomerative clustering.
 *
 * PIDAIL looks for a demonstrator's inconsistency within groups of similar
 * states, so every pruner starts from cluster labels. Both clusterers take a
 * ::pidail_matrix_view (row-major or column-major, any strides) of float32
 * points and return a ::pidail_clustering handle holding one label per point.
 *
 * Results follow scikit-learn's KMeans and AgglomerativeClustering (and
 * scipy's linkage matrix), so a threshold or k tuned with those carries over;
 * docs/clustering.md states every semantic choice. The same def and seed give
 * bit-identical results whatever the number of threads.
 */
#ifndef PIDAIL_CLUSTER_H
#define PIDAIL_CLUSTER_H

#include "pidail/base.h"

PIDAIL_EXTERN_C_BEGIN

/** Distance between two points, for agglomerative clustering. */
typedef enum pidail_metric {
    PIDAIL_METRIC_L2 = 0,    /**< Euclidean distance */
    PIDAIL_METRIC_L1 = 1,    /**< Manhattan (cityblock) distance */
    PIDAIL_METRIC_COSINE = 2 /**< 1 - cos(angle); points must not be all zero */
} pidail_metric;

/** How the distance between two clusters follows from their points'. */
typedef enum pidail_linkage {
    PIDAIL_LINKAGE_SINGLE = 0,   /**< closest pair of points */
    PIDAIL_LINKAGE_COMPLETE = 1, /**< farthest pair of points */
    PIDAIL_LINKAGE_AVERAGE = 2,  /**< mean over all pairs (UPGMA) */
    PIDAIL_LINKAGE_WARD = 3      /**< least increase of within-cluster variance; L2 only */
} pidail_linkage;

/** Which k-means iteration runs; all give Lloyd's result. */
typedef enum pidail_kmeans_algorithm {
    PIDAIL_KMEANS_AUTO = 0,   /**< Hamerly's bounds where they pay, else Lloyd */
    PIDAIL_KMEANS_LLOYD = 1,  /**< every distance every iteration, as matrix products */
    PIDAIL_KMEANS_HAMERLY = 2 /**< Lloyd with Hamerly's bounds skipping points that cannot move */
} pidail_kmeans_algorithm;

/** Options of pidail_kmeans_fit(); fill with pidail_kmeans_def_init(). */
typedef struct pidail_kmeans_def {
    uint32_t struct_size;              /**< set by pidail_kmeans_def_init() */
    int32_t k;                         /**< clusters, 1 .. rows; default 8 */
    int32_t n_init;                    /**< k-means++ restarts, the lowest inertia kept; default 10 */
    int32_t max_iter;                  /**< iterations per run, at least 1; default 300 */
    double tol;                        /**< stop when the squared centre movement summed over centres is at
                                            most tol times the mean feature variance (scikit-learn's
                                            meaning); >= 0, default 1e-4 */
    uint64_t seed;                     /**< every random choice comes from it; default 0 */
    bool standardize;                  /**< cluster z-scores of the features (constant features are only
                                            centred); predict applies the same scaling; default false */
    int32_t threads;                   /**< 0 (default): one per core, at most 256; results do not depend on it */
    pidail_progress_fn progress;       /**< optional; stage "kmeans", one call per iteration; before
                                            each run's iterations, when seeding is long (n x k large),
                                            stage "kmeans_seeding" every few milliseconds (done =
                                            centres chosen, total = k, metric "run") */
    void* user_data;                   /**< passed to progress */
    pidail_kmeans_algorithm algorithm; /**< default ::PIDAIL_KMEANS_AUTO */
    const float* init;                 /**< optional k x cols row-major initial centres in the input's
                                            feature space, instead of k-means++ (n_init is then moot:
                                            one run); default NULL */
} pidail_kmeans_def;

/** Options of pidail_agglomerative_fit(); fill with pidail_agglomerative_def_init(). */
typedef struct pidail_agglomerative_def {
    uint32_t struct_size;        /**< set by pidail_agglomerative_def_init() */
    pidail_metric metric;        /**< default ::PIDAIL_METRIC_L2 */
    pidail_linkage linkage;      /**< default ::PIDAIL_LINKAGE_WARD (Ward needs L2) */
    double distance_threshold;   /**< cut where linkage distances reach this value (merges at
                                      or above it are undone); > 0 with n_clusters = 0, or 0
                                      (default) to cut by n_clusters */
    int32_t n_clusters;          /**< clusters to cut into, 1 .. rows; default 2; 0 when
                                      cutting by distance_threshold */
    bool standardize;            /**< cluster z-scores of the features; default false */
    int32_t threads;             /**< 0 (default): one per core, at most 256; results do not depend on it */
    pidail_progress_fn progress; /**< optional; stage "agglomerative", done = merges */
    void* user_data;             /**< passed to progress */
    uint64_t memory_limit;       /**< most bytes the distance matrix of complete and average
                                      linkage may take; 0 (default): half the machine's memory */
} pidail_agglomerative_def;

/** Opaque result of a clustering; release with pidail_clustering_free(). */
typedef struct pidail_clustering pidail_clustering;

/**
 * Fill `def` with the defaults. `size` must be `sizeof *def` as the caller
 * compiled it (a smaller, older struct is accepted); anything else is
 * ::PIDAIL_EDEF and `def` is untouched.
 */
PIDAIL_API pidail_status pidail_kmeans_def_init(pidail_kmeans_def* def, size_t size);
/** pidail_kmeans_def_init() with the size of the struct `def` points to. */
#define PIDAIL_KMEANS_DEF_INIT(def) pidail_kmeans_def_init((def), sizeof *(def))

/** Fill `def` with the defaults; see pidail_kmeans_def_init() for `size`. */
PIDAIL_API pidail_status pidail_agglomerative_def_init(pidail_agglomerative_def* def, size_t size);
/** pidail_agglomerative_def_init() with the size of the struct `def` points to. */
#define PIDAIL_AGGLOMERATIVE_DEF_INIT(def) pidail_agglomerative_def_init((def), sizeof *(def))

/**
 * k-means: k-means++ seeding (scikit-learn's greedy variant, 2 + floor(ln k)
 * candidates per centre), Lloyd iterations, empty clusters re-seeded from the
 * points farthest from their centres; of `n_init` runs the lowest inertia wins.
 *
 * @param x   the points; finite values, at least one row and column
 * @param def options, or NULL for defaults
 * @param out receives the clustering on success
 * @return ::PIDAIL_OK; ::PIDAIL_EINVAL for a bad option or a NaN/Inf value (named
 *         by row and column); ::PIDAIL_ESHAPE for impossible strides;
 *         ::PIDAIL_ECANCELLED when the progress callback returned non-zero
 */
PIDAIL_API pidail_status pidail_kmeans_fit(const pidail_matrix_view* x, const pidail_kmeans_def* def,
                                           pidail_clustering** out);

/**
 * Agglomerative (hierarchical) clustering: builds the whole dendrogram, then
 * cuts it by `distance_threshold` or `n_clusters`. Complete and average linkage
 * keep a float32 distance matrix of about rows * rows / 2 entries (checked
 * against `memory_limit` before it is allocated: ::PIDAIL_ENOMEM); Ward and
 * single linkage work on the points with memory linear in rows.
 *
 * @param x   the points; finite values, at least one row and column
 * @param def options, or NULL for defaults (Ward linkage, 2 clusters)
 * @param out receives the clustering on success
 * @return ::PIDAIL_OK; ::PIDAIL_EINVAL for a bad option, Ward with a metric other
 *         than L2, NaN/Inf values or an all-zero point with the cosine metric;
 *         ::PIDAIL_ESHAPE for impossible strides; ::PIDAIL_ENOMEM when the matrix
 *         would exceed the limit; ::PIDAIL_ECANCELLED on request
 */
PIDAIL_API pidail_status pidail_agglomerative_fit(const pidail_matrix_view* x, const pidail_agglomerative_def* def,
                                                  pidail_clustering** out);

/** Number of points clustered; 0 for NULL. */
PIDAIL_API int64_t pidail_clustering_size(const pidail_clustering* c);

/** Number of features (columns) of the points clustered, which centres and predict use; 0 for NULL. */
PIDAIL_API int32_t pidail_clustering_dim(const pidail_clustering* c);
/** Number of clusters; 0 for NULL. */
PIDAIL_API int32_t pidail_clustering_count(const pidail_clustering* c);

/**
 * One label per point, in 0 .. count - 1, valid until `c` is freed; NULL for
 * NULL. k-means labels index the centres; agglomerative labels are numbered in
 * order of each cluster's first point.
 */
PIDAIL_API const int32_t* pidail_clustering_labels(const pidail_clustering* c);

/**
 * Sum of squared Euclidean distances from each point to its cluster's centre
 * (k-means) or mean (agglomerative), in the space clustered (z-scores when
 * standardize was set); NaN for NULL.
 */
PIDAIL_API double pidail_clustering_inertia(const pidail_clustering* c);

/**
 * Copy the count x cols cluster centres, row-major, in the input's feature
 * space: the k-means centres, or the agglomerative cluster means.
 *
 * @param c        the clustering
 * @param out      receives count * cols floats
 * @param capacity floats `out` can hold; ::PIDAIL_ESHAPE when below count * cols
 */
PIDAIL_API pidail_status pidail_clustering_centers(const pidail_clustering* c, float* out, size_t capacity);

/**
 * Copy the full dendrogram of an agglomerative clustering: rows - 1 rows of 4
 * doubles laid out as scipy's linkage matrix (cluster a, cluster b with a < b,
 * linkage distance, points in the merged cluster); clusters below `rows` are
 * points, row i creates cluster rows + i; rows sorted by distance.
 *
 * @param c        an agglomerative clustering
 * @param z_out    receives 4 * (rows - 1) doubles, row-major
 * @param capacity doubles `z_out` can hold; ::PIDAIL_ESHAPE when below 4 * (rows - 1)
 * @return ::PIDAIL_EUNSUPPORTED for a k-means clustering
 */
PIDAIL_API pidail_status pidail_clustering_dendrogram(const pidail_clustering* c, double* z_out, size_t capacity);

/**
 * A new clustering from the same dendrogram cut again, without recomputing it:
 * by `distance_threshold` (> 0, with `n_clusters` = 0) or by `n_clusters`
 * (1 .. rows, with `distance_threshold` = 0). Cost: linear in rows.
 *
 * @param c                  an agglomerative clustering
 * @param distance_threshold undo merges at or above this distance, or 0
 * @param n_clusters         clusters to cut into, or 0
 * @param out                receives the new clustering on success
 * @return ::PIDAIL_EUNSUPPORTED for a k-means clustering; ::PIDAIL_EINVAL when
 *         both or neither of the cut parameters are set
 */
PIDAIL_API pidail_status pidail_clustering_cut(const pidail_clustering* c, double distance_threshold,
                                               int32_t n_clusters, pidail_clustering** out);

/**
 * Label new points: the nearest k-means centre, or for agglomerative
 * clusterings the nearest cluster mean under the clustering's metric (after
 * the same standardisation as the fit).
 *
 * @param c          the clustering
 * @param x          points with the clustering's number of columns (else ::PIDAIL_ESHAPE)
 * @param labels_out receives x->rows labels
 * @param capacity   int32 values `labels_out` can hold
 */
PIDAIL_API pidail_status pidail_clustering_predict(const pidail_clustering* c, const pidail_matrix_view* x,
                                                   int32_t* labels_out, size_t capacity);

/** Release a clustering; NULL is a no-op. */
PIDAIL_API void pidail_clustering_free(pidail_clustering* c);

PIDAIL_EXTERN_C_END

#endif /* PIDAIL_CLUSTER_H */
