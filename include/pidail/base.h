/**
 * @file base.h
 * @brief Types and conventions shared by every part of the pidail C API.
 *
 * Conventions that hold for every function in the library:
 *
 * - A fallible function returns a ::pidail_status. ::PIDAIL_OK is 0; errors are
 *   negative and never renumbered (see errors.h). After a failure,
 *   pidail_last_error_message() on the same thread names the argument and the
 *   value that was wrong.
 * - A failed call changes nothing: out-parameters are written only on success,
 *   handles keep their previous contents, files on disk are left as they were.
 * - Handles are opaque. `_free(NULL)` is a no-op. The library never hands the
 *   caller memory to release with `free()`; arrays a handle owns are borrowed
 *   `const` pointers valid until the handle is changed or freed.
 * - Options come in definition structs ("defs") whose first member is
 *   `uint32_t struct_size`. Fill one with its `pidail_<x>_def_init(&def, sizeof def)`
 *   function (or the `PIDAIL_<X>_DEF_INIT(&def)` macro), change the fields you
 *   care about, and pass it; a NULL def means "all defaults". Fields are only
 *   ever appended, so a def compiled against an older header stays valid: the
 *   fields it lacks take their defaults.
 * - Thread safety: distinct handles may be used from distinct threads at the
 *   same time; one handle must be used by one thread at a time, except that
 *   functions documented as read-only may be called concurrently. `_free` may
 *   be called from any thread. Error messages are thread-local.
 * - No C++ exception ever leaves the library.
 */
#ifndef PIDAIL_BASE_H
#define PIDAIL_BASE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/** @cond PIDAIL_INTERNAL_MACROS */
#if defined(_WIN32) && !defined(PIDAIL_STATIC)
#if defined(PIDAIL_BUILDING_LIBRARY)
#define PIDAIL_API __declspec(dllexport)
#else
#define PIDAIL_API __declspec(dllimport)
#endif
#elif defined(__GNUC__)
#define PIDAIL_API __attribute__((visibility("default")))
#else
#define PIDAIL_API
#endif

#ifdef __cplusplus
#define PIDAIL_EXTERN_C_BEGIN extern "C" {
#define PIDAIL_EXTERN_C_END }
#else
#define PIDAIL_EXTERN_C_BEGIN
#define PIDAIL_EXTERN_C_END
#endif
/** @endcond */

PIDAIL_EXTERN_C_BEGIN

/** Result of every fallible call: ::PIDAIL_OK (0) or a negative error code from errors.h. */
typedef int32_t pidail_status;

struct pidail_policy;

/**
 * What a long-running call reports to its progress callback.
 *
 * The struct and the arrays it points to are valid only during the callback.
 * Fields after `metric_values` arrived in later versions: read one only when
 * `struct_size` covers it.
 */
typedef struct pidail_progress {
    uint32_t struct_size;            /**< sizeof(pidail_progress) as the library was built */
    const char* stage;               /**< "kmeans", "bc", "dqfd", "collect", ... */
    int64_t done;                    /**< units finished: iterations, epochs, steps */
    int64_t total;                   /**< units planned; 0 when unknown */
    int32_t n_metrics;               /**< number of entries in the two arrays below */
    const char* const* metric_names; /**< e.g. "loss", "eval_return" */
    const double* metric_values;     /**< one value per name */
    /** In a learner's report that carries "eval_return": the policy it just
        evaluated, lent for the callback (act with it, evaluate it, save it
        with pidail_policy_save() as a checkpoint of the run, or keep it
        with pidail_policy_clone(); pidail_policy_free() on the lent handle
        does nothing); NULL in every other report. The handle is spent once
        the callback returns: in a later callback of the same call every use
        is ::PIDAIL_ESTATE, and after the call it is freed. Added after 0.2. The callback must not step or
        reset the training environment itself (evaluate in an env of its
        own). */
    const struct pidail_policy* policy;
} pidail_progress;

/**
 * Progress callback of long calls. Return 0 to continue; any other value stops
 * the work, and the call returns ::PIDAIL_ECANCELLED without producing output.
 * Like every callback pidail takes (host environments and policies too), it is
 * called only on the thread that made the call running it, never on one of
 * pidail's worker threads, so hosts whose runtimes restrict foreign calls to
 * their own threads may pass one.
 */
typedef int32_t (*pidail_progress_fn)(const pidail_progress* progress, void* user_data);

/**
 * A borrowed read-only matrix of floats. Element (i, j) is
 * `data[i * row_stride + j * col_stride]`; strides count elements, not bytes,
 * so a C array has `row_stride = cols, col_stride = 1` and a Julia
 * (column-major) array `row_stride = 1, col_stride = rows`. Strides must be
 * at least 1 and the rows must not overlap one another.
 */
typedef struct pidail_matrix_view {
    const float* data;  /**< element (0, 0) */
    int64_t rows;       /**< number of points */
    int64_t cols;       /**< features per point */
    int64_t row_stride; /**< elements from (i, j) to (i + 1, j) */
    int64_t col_stride; /**< elements from (i, j) to (i, j + 1) */
} pidail_matrix_view;

PIDAIL_EXTERN_C_END

#endif /* PIDAIL_BASE_H */
