/**
 * @file prune.h
 * @brief Pruning inconsistent demonstrations: the four PIDAIL pruners.
 *
 * Given a dataset and one cluster label per transition (from cluster.h, or
 * the caller's own grouping), a pruner decides which transitions to keep and
 * says why for every group. Group dispersion and outcome dispersion remove
 * whole groups whose actions, or whose observations H steps later, are too
 * dispersed; action value and action frequency thin groups out, keeping
 * their best or most common actions. Where the dataset carries the
 * ground-truth `deviated` flags, pidail_prune_report_quality() scores the
 * decisions. docs/pruning.md states every semantic choice with a worked
 * example per pruner.
 */
#ifndef PIDAIL_PRUNE_H
#define PIDAIL_PRUNE_H

#include "pidail/base.h"
#include "pidail/cluster.h"
#include "pidail/dataset.h"

PIDAIL_EXTERN_C_BEGIN

/** Which pruner runs. */
typedef enum pidail_prune_method {
    PIDAIL_PRUNE_GROUP_DISPERSION = 0,   /**< remove groups whose actions disperse most */
    PIDAIL_PRUNE_OUTCOME_DISPERSION = 1, /**< remove groups whose observations `horizon` steps later disperse most */
    PIDAIL_PRUNE_ACTION_VALUE = 2,       /**< keep each group's highest-value actions */
    PIDAIL_PRUNE_ACTION_FREQUENCY = 3    /**< keep each group's most common actions */
} pidail_prune_method;

/** How a group's spread is measured. */
typedef enum pidail_dispersion {
    PIDAIL_DISPERSION_VARIANCE = 0, /**< discrete: Gini impurity 1 - sum p^2; vectors: mean per-dimension variance */
    PIDAIL_DISPERSION_ENTROPY = 1   /**< discrete: -sum p ln p; vectors: Gaussian entropy 1/2 log det(2 pi e S) */
} pidail_dispersion;

/** Where the action value pruner's Q comes from. */
typedef enum pidail_value_source {
    PIDAIL_VALUE_RETURNS = 0, /**< the discounted return-to-go along each recorded episode */
    PIDAIL_VALUE_FITTED_Q = 1 /**< Q(s, a) of a Q function fitted to the dataset alone: offline double
                                   DQN for discrete actions, fitted Q evaluation of the demonstrators
                                   for continuous ones (docs/pruning.md) */
} pidail_value_source;

/** How a pruner chooses its cut. */
typedef enum pidail_threshold {
    PIDAIL_THRESHOLD_PERCENTILE = 0, /**< the fixed share in remove_above_percentile or keep_percent */
    PIDAIL_THRESHOLD_OTSU = 1        /**< automatic: Otsu's split of what the pruner compares (group scores;
                                          a group's action counts, Q values or distances to its mean
                                          action), needing no share from the caller */
} pidail_threshold;

/**
 * Options of pidail_prune(); fill with pidail_prune_def_init().
 *
 * Which pruner reads which field:
 *
 * | field                     | group disp. | outcome disp. | action value          | action frequency |
 * |---------------------------|-------------|---------------|-----------------------|------------------|
 * | measure                   | yes         | yes           | gate only             | gate only        |
 * | threshold                 | yes         | yes           | continuous only       | yes              |
 * | remove_above_percentile   | yes         | yes           | -                     | -                |
 * | keep_percent              | -           | -             | continuous only       | yes              |
 * | gate_percentile           | -           | -             | yes                   | yes              |
 * | horizon                   | -           | yes           | -                     | -                |
 * | value_source, gamma       | -           | -             | yes                   | -                |
 * | seed, fitted_q_steps      | -           | -             | fitted Q only         | -                |
 *
 * Every pruner reads min_group_size, threads and progress. Discrete action value keeps each group's best action and
 * reads no share. Every field but fitted_q_steps (checked when the fitted Q is asked for) is checked whichever pruner
 * runs, so a bad value never waits for the day another pruner reads it.
 */
typedef struct pidail_prune_def {
    uint32_t struct_size;             /**< set by pidail_prune_def_init() */
    pidail_prune_method method;       /**< default ::PIDAIL_PRUNE_GROUP_DISPERSION */
    pidail_dispersion measure;        /**< default ::PIDAIL_DISPERSION_VARIANCE */
    pidail_threshold threshold;       /**< default ::PIDAIL_THRESHOLD_PERCENTILE */
    double remove_above_percentile;   /**< group and outcome dispersion with ::PIDAIL_THRESHOLD_PERCENTILE:
                                           remove the groups scoring above this percentile of the scored
                                           groups' scores, 0 .. 100; default 80 (about a fifth removed) */
    double keep_percent;              /**< action frequency, and continuous action value, with
                                           ::PIDAIL_THRESHOLD_PERCENTILE: keep about this percent of each
                                           thinned group (its most common actions, its highest Q values, its
                                           actions nearest the mean), 0 .. 100; 0 keeps only the best;
                                           default 80 */
    double gate_percentile;           /**< action value and frequency: thin only the groups whose action
                                           dispersion is above this percentile of the scored groups'
                                           (the research code's gate), 0 .. 100; 0 (default) thins every group */
    int32_t horizon;                  /**< outcome dispersion: steps ahead, >= 1; default 10 */
    int32_t min_group_size;           /**< groups with fewer transitions are kept whole and not scored;
                                           >= 1, default 10 */
    pidail_value_source value_source; /**< action value: default ::PIDAIL_VALUE_RETURNS */
    double gamma;                     /**< action value: discount of the returns or of the fitted Q, 0 .. 1;
                                           default 0.99 */
    uint64_t seed;                    /**< ::PIDAIL_VALUE_FITTED_Q: the fit's weights and batches; default 0 */
    int64_t fitted_q_steps;           /**< ::PIDAIL_VALUE_FITTED_Q: gradient steps of the fit, >= 1;
                                           default 5,000 */
    int32_t threads;                  /**< 0 (default): one per core, at most 256; results do not depend on it */
    pidail_progress_fn progress;      /**< optional; stage "prune", done and total count group steps */
    void* user_data;                  /**< passed to progress */
} pidail_prune_def;

/** What happened to one group. */
typedef enum pidail_group_decision {
    PIDAIL_GROUP_KEPT = 0,      /**< scored and kept whole */
    PIDAIL_GROUP_REMOVED = 1,   /**< removed whole (group and outcome dispersion) */
    PIDAIL_GROUP_THINNED = 2,   /**< some of its transitions removed (action value and frequency) */
    PIDAIL_GROUP_TOO_SMALL = 3, /**< fewer than min_group_size transitions: kept whole, not scored */
    PIDAIL_GROUP_EMPTY = 4      /**< a label value no transition has */
} pidail_group_decision;

/** One group of a prune report; read with pidail_prune_report_group(). */
typedef struct pidail_prune_group {
    uint32_t struct_size;           /**< sizeof the caller's struct; set it before the call */
    int64_t size;                   /**< transitions with this label */
    int64_t kept;                   /**< of them kept */
    double score;                   /**< group and outcome dispersion: the dispersion judged; action value
                                         and frequency: the group's action dispersion; 0 when not scored */
    bool pruned;                    /**< whether any of its transitions were removed */
    pidail_group_decision decision; /**< what happened, and why */
    double cut;                     /**< what its transitions were compared with (docs/pruning.md): the
                                         removal threshold; the best action's mean Q or the Q threshold;
                                         the smallest kept action count or the distance threshold; NaN
                                         when nothing was compared */
} pidail_prune_group;

/** How well the removals match the ground truth; "positive" means removed. */
typedef struct pidail_prune_quality {
    uint32_t struct_size; /**< sizeof the caller's struct; set it before the call */
    int64_t true_pos;     /**< removed and deviated */
    int64_t false_pos;    /**< removed, did not deviate */
    int64_t true_neg;     /**< kept, did not deviate */
    int64_t false_neg;    /**< kept and deviated */
    double precision;     /**< true_pos / removed; 0 when nothing was removed */
    double recall;        /**< true_pos / deviated; 0 when nothing deviated */
    double f1;            /**< harmonic mean of precision and recall; 0 when both are 0 */
} pidail_prune_quality;

/** Opaque result of pidail_prune(); release with pidail_prune_report_free(). */
typedef struct pidail_prune_report pidail_prune_report;

/** Fill `def` with the defaults; see pidail_kmeans_def_init() for `size`. */
PIDAIL_API pidail_status pidail_prune_def_init(pidail_prune_def* def, size_t size);
/** pidail_prune_def_init() with the size of the struct `def` points to. */
#define PIDAIL_PRUNE_DEF_INIT(def) pidail_prune_def_init((def), sizeof *(def))

/**
 * Run a pruner over `ds` grouped by `labels`.
 *
 * @param ds     the demonstrations
 * @param labels one group id per transition, each in [0, n) (cluster labels are)
 * @param n      length of `labels`: must equal the dataset's size (else ::PIDAIL_ESHAPE)
 * @param def    options, or NULL for defaults
 * @param out    receives the report on success
 * @return ::PIDAIL_OK; ::PIDAIL_EINVAL for a bad option or a label out of range
 *         (named with its index); ::PIDAIL_ESHAPE for a label array of the wrong
 *         length; ::PIDAIL_ECANCELLED on request
 */
PIDAIL_API pidail_status pidail_prune(const pidail_dataset* ds, const int32_t* labels, size_t n,
                                      const pidail_prune_def* def, pidail_prune_report** out);

/** One flag per transition, 1 = keep, valid until `r` is freed; NULL for NULL. */
PIDAIL_API const uint8_t* pidail_prune_report_keep(const pidail_prune_report* r);

/** Number of transitions pruned over (the dataset's size); 0 for NULL. */
PIDAIL_API int64_t pidail_prune_report_size(const pidail_prune_report* r);

/** Number of transitions kept; 0 for NULL. */
PIDAIL_API int64_t pidail_prune_report_kept(const pidail_prune_report* r);

/** Number of groups: the largest label + 1 (labels no transition has are empty groups); 0 for NULL. */
PIDAIL_API int32_t pidail_prune_report_group_count(const pidail_prune_report* r);

/**
 * The threshold across groups: the removal threshold of group and outcome
 * dispersion (the percentile or Otsu's split of the scores), the gate of action
 * value and frequency; NaN when there was none (no scored group, no gate, or
 * no Otsu split) or for NULL.
 */
PIDAIL_API double pidail_prune_report_threshold(const pidail_prune_report* r);

/**
 * Read one group's line of the report.
 *
 * @param r   the report
 * @param g   group id, 0 .. group count - 1
 * @param out receives the group; set out->struct_size first
 */
PIDAIL_API pidail_status pidail_prune_report_group(const pidail_prune_report* r, int32_t g, pidail_prune_group* out);

/**
 * Score the removals against the dataset's `deviated` flags.
 *
 * @param r   the report
 * @param ds  the dataset that was pruned (same size, else ::PIDAIL_ESHAPE)
 * @param out receives the counts and ratios; set out->struct_size first
 * @return ::PIDAIL_EUNSUPPORTED when `ds` has no deviated flags
 */
PIDAIL_API pidail_status pidail_prune_report_quality(const pidail_prune_report* r, const pidail_dataset* ds,
                                                     pidail_prune_quality* out);

/** Release a report; NULL is a no-op. */
PIDAIL_API void pidail_prune_report_free(pidail_prune_report* r);

/**
 * Cluster the dataset's observations with k-means, prune, and copy the kept
 * transitions into a new dataset: the whole method in one call.
 *
 * @param ds         the demonstrations (not empty)
 * @param kmeans     clusterer options, or NULL for the defaults with k = 100
 *                   (the paper's), or one cluster per transition below 100;
 *                   k = 0 in a def asks for that same k (so that a def can set
 *                   a seed or a progress callback and keep it)
 * @param prune      pruner options, or NULL for defaults
 * @param pruned_out receives the kept transitions (episode ids and steps kept)
 * @param report_out receives the report, or NULL when not wanted
 * @return as pidail_kmeans_fit() and pidail_prune(); nothing is set on failure
 */
PIDAIL_API pidail_status pidail_prune_with_kmeans(const pidail_dataset* ds, const pidail_kmeans_def* kmeans,
                                                  const pidail_prune_def* prune, pidail_dataset** pruned_out,
                                                  pidail_prune_report** report_out);

/**
 * pidail_prune_with_kmeans() with agglomerative clustering.
 *
 * @param ds            the demonstrations (not empty)
 * @param agglomerative clusterer options, or NULL for Ward linkage cut into 100 clusters
 *                      (fewer below 100 transitions); a def with n_clusters = 0 and
 *                      distance_threshold = 0 is cut into that same count
 * @param prune         pruner options, or NULL for defaults
 * @param pruned_out    receives the kept transitions
 * @param report_out    receives the report, or NULL when not wanted
 */
PIDAIL_API pidail_status pidail_prune_with_agglomerative(const pidail_dataset* ds,
                                                         const pidail_agglomerative_def* agglomerative,
                                                         const pidail_prune_def* prune, pidail_dataset** pruned_out,
                                                         pidail_prune_report** report_out);

PIDAIL_EXTERN_C_END

#endif /* PIDAIL_PRUNE_H */
