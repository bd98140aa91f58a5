/**
 * @file dataset.h
 * @brief Demonstration datasets: episodes of transitions, stored by column.
 *
 * A dataset holds transitions (s, a, r, s', terminated, truncated) grouped into
 * episodes. Each transition also carries its episode id, its time step within
 * the episode, the id of the demonstrator who acted, and, for synthetic data,
 * whether the action deviated from what the clean expert would have done
 * (the ground truth that lets pruning be scored).
 *
 * Invariants every dataset keeps, whether built, selected, appended or loaded:
 * - the transitions of one episode are contiguous and their steps increase;
 * - only the last transition of an episode may be terminated or truncated,
 *   never both;
 * - observations, continuous actions and rewards are finite; discrete actions
 *   lie in [0, action_count).
 *
 * A dataset handle may be read (view, select, save) from several threads at once
 * while no thread changes it (add_episode, append).
 */
#ifndef PIDAIL_DATASET_H
#define PIDAIL_DATASET_H

#include "pidail/base.h"

PIDAIL_EXTERN_C_BEGIN

/** Opaque dataset handle; release with pidail_dataset_free(). */
typedef struct pidail_dataset pidail_dataset;

/** Whether actions are indices into a finite set or real vectors. */
typedef enum pidail_action_kind {
    PIDAIL_ACTION_DISCRETE = 0,  /**< one int32 index per step, in [0, action_count) */
    PIDAIL_ACTION_CONTINUOUS = 1 /**< action_dim floats per step */
} pidail_action_kind;

/**
 * Create an empty dataset.
 *
 * @param out                 receives the new handle on success
 * @param obs_dim             length of an observation vector, 1 .. 1048576
 * @param kind                ::PIDAIL_ACTION_DISCRETE or ::PIDAIL_ACTION_CONTINUOUS
 * @param action_dim_or_count number of discrete actions, or the length of a
 *                            continuous action vector; 1 .. 1048576
 * @return ::PIDAIL_OK, or ::PIDAIL_EINVAL naming the bad argument
 */
PIDAIL_API pidail_status pidail_dataset_create(pidail_dataset** out, int32_t obs_dim, pidail_action_kind kind,
                                               int32_t action_dim_or_count);

/**
 * Append one episode of `steps` transitions.
 *
 * @param ds          the dataset
 * @param steps       T, the number of actions taken; at least 1
 * @param obs         T+1 observations s_0 .. s_T, row-major, T+1 by obs_dim
 * @param actions     T actions: int32 indices (discrete) or T by action_dim floats
 * @param rewards     T rewards, r_t received after action a_t
 * @param terminated  true when s_T is a terminal state; false when the episode
 *                    was cut short (time limit, end of recording): truncated
 * @param demonstrator_id  who acted, 0 or more (several demonstrators may share a dataset)
 * @param deviated    NULL, or T flags (0 or 1): whether a_t deviated from the
 *                    clean expert. A dataset either has these flags for every
 *                    episode or for none: mixing is ::PIDAIL_EINVAL.
 *
 * The new episode's id is one more than the largest id in the dataset (0 for
 * the first). Every value is checked before anything is stored: a NaN or
 * infinite observation, action or reward, an action out of range or a flag
 * other than 0 or 1 fails with ::PIDAIL_EINVAL naming the row and column, and
 * the dataset is unchanged.
 */
PIDAIL_API pidail_status pidail_dataset_add_episode(pidail_dataset* ds, int64_t steps, const float* obs,
                                                    const void* actions, const float* rewards, bool terminated,
                                                    int32_t demonstrator_id, const uint8_t* deviated);

/**
 * Borrowed, read-only columns of a dataset. Every pointer stays valid until the
 * dataset is changed (add_episode, append) or freed. Arrays are indexed by
 * transition, 0 .. size-1; matrices are row-major. Pointers may be NULL when
 * size is 0.
 */
typedef struct pidail_dataset_view {
    uint32_t struct_size;            /**< set by the caller: sizeof(pidail_dataset_view) */
    int64_t size;                    /**< number of transitions */
    int32_t obs_dim;                 /**< observation length */
    int32_t action_dim;              /**< 1 for discrete actions, else the vector length */
    int32_t action_count;            /**< number of discrete actions; 0 for continuous */
    pidail_action_kind kind;         /**< discrete or continuous */
    const float* obs;                /**< size x obs_dim: s_t */
    const float* next_obs;           /**< size x obs_dim: s_{t+1} */
    const int32_t* discrete_actions; /**< size indices; NULL for continuous datasets */
    const float* continuous_actions; /**< size x action_dim; NULL for discrete datasets */
    const float* rewards;            /**< size rewards */
    const uint8_t* terminated;       /**< 1 where s_{t+1} is terminal */
    const uint8_t* truncated;        /**< 1 where the episode was cut after this step */
    const int64_t* episode;          /**< episode id of each transition */
    const int64_t* step;             /**< t, the time step within the episode */
    const int32_t* demonstrator;     /**< demonstrator id of each transition */
    const uint8_t* deviated;         /**< ground-truth flags, NULL when unknown */
    int64_t episode_count;           /**< number of distinct episodes */
} pidail_dataset_view;

/**
 * Fill `out` with borrowed pointers into `ds`. Set `out->struct_size` to
 * `sizeof *out` first: any size from the first released layout (this one, in
 * 0.2) up to the library's own is accepted, and only that many bytes are
 * written; other sizes are ::PIDAIL_EDEF. Read-only.
 */
PIDAIL_API pidail_status pidail_dataset_view_get(const pidail_dataset* ds, pidail_dataset_view* out);

/**
 * A new dataset holding the transitions whose `keep` flag is non-zero, in
 * order. `n` must equal the dataset's size. Episode ids and steps are kept as
 * they were, so later learners see where pruning left gaps; the ground-truth
 * flags and demonstrator ids go along. Keeping nothing gives an empty dataset.
 */
PIDAIL_API pidail_status pidail_dataset_select(const pidail_dataset* ds, const uint8_t* keep, size_t n,
                                               pidail_dataset** out);

/**
 * Append every transition of `src` to `dst`. Both must have the same
 * observation length, action kind and action dimension or count, and both or
 * neither must carry ground-truth flags. Episode ids of `src` are shifted by
 * one more than the largest id in `dst`, so episodes from different sources
 * never merge. On failure `dst` is unchanged. `src` may not be `dst`.
 */
PIDAIL_API pidail_status pidail_dataset_append(pidail_dataset* dst, const pidail_dataset* src);

/**
 * Save as `.npz` (the layout in docs/formats.md; numpy reads it with
 * `numpy.load`). The write is atomic: the data goes to a temporary file in the
 * same directory, is flushed to disk and then renamed over `path`, so a failed
 * save leaves any existing file intact. Read-only on `ds`.
 */
PIDAIL_API pidail_status pidail_dataset_save(const pidail_dataset* ds, const char* path);

/** File formats pidail_dataset_load() reads. */
typedef enum pidail_file_format {
    PIDAIL_FORMAT_AUTO = 0,   /**< decide from the file's first bytes and structure */
    PIDAIL_FORMAT_NPZ = 1,    /**< pidail's `.npz` layout (docs/formats.md) */
    PIDAIL_FORMAT_MINARI = 2, /**< a Minari HDF5 dataset: main_data.hdf5 or its dataset folder */
    PIDAIL_FORMAT_D4RL = 3    /**< a flat D4RL HDF5 file */
} pidail_file_format;

/** Options of pidail_dataset_load(). */
typedef struct pidail_dataset_load_def {
    uint32_t struct_size;      /**< set by pidail_dataset_load_def_init() */
    pidail_file_format format; /**< default ::PIDAIL_FORMAT_AUTO */
    uint64_t memory_limit;     /**< most bytes the loaded arrays may take; 0 (default):
                                    half of the machine's physical memory */
    int64_t max_episode_steps; /**< D4RL files without `timeouts`: also end an episode
                                    after this many steps; 0 (default): only at terminals */
} pidail_dataset_load_def;

/**
 * Fill `def` with the defaults. `size` must be `sizeof *def` as the caller
 * compiled it (a smaller, older struct is accepted); anything else is
 * ::PIDAIL_EDEF and `def` is untouched.
 */
PIDAIL_API pidail_status pidail_dataset_load_def_init(pidail_dataset_load_def* def, size_t size);

/** pidail_dataset_load_def_init() with the size of the struct `def` points to. */
#define PIDAIL_DATASET_LOAD_DEF_INIT(def) pidail_dataset_load_def_init((def), sizeof *(def))

/**
 * Load a dataset from `path`: a pidail `.npz`, a Minari HDF5 dataset or a D4RL
 * HDF5 file (docs/formats.md lists the keys read and how episodes are formed).
 * `def` may be NULL for defaults. A missing file is ::PIDAIL_ENOTFOUND, an
 * unreadable one ::PIDAIL_EIO, malformed contents ::PIDAIL_EFORMAT, arrays
 * beyond the memory limit ::PIDAIL_ENOMEM; every value is checked as
 * pidail_dataset_add_episode() checks it.
 */
PIDAIL_API pidail_status pidail_dataset_load(const char* path, const pidail_dataset_load_def* def,
                                             pidail_dataset** out);

/**
 * A row-major view of the dataset's observations s_t (size rows, obs_dim
 * columns), borrowed: valid until `ds` is changed or freed. Clusterers
 * (cluster.h) and batch acting (pidail_policy_act_batch()) take it as is.
 */
PIDAIL_API pidail_status pidail_dataset_observations(const pidail_dataset* ds, pidail_matrix_view* out);

/** Release a dataset. NULL is a no-op. */
PIDAIL_API void pidail_dataset_free(pidail_dataset* ds);

PIDAIL_EXTERN_C_END

#endif /* PIDAIL_DATASET_H */
