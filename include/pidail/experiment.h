/**
 * @file experiment.h
 * @brief The with/without-pruning experiment: demonstrations, clustering,
 * pruning and a learner, over seeds, with learning curves and a summary.
 *
 * A JSON configuration (docs/experiments.md) names the environment, the
 * demonstrators and their noise, the clusterers, the pruners, the learner,
 * the seeds and the evaluation schedule; every field has a default. For
 * each seed the learner is trained on all demonstrations and, from the
 * same seed, on what each clusterer x pruner keeps; the results folder gets
 * config.json, runs.csv, curves.csv, results.json and summary.md.
 *
 * This header is pidail's experimental tier (docs/design.md, "Stability tiers"):
 * its functions and the configuration's fields may change in any minor
 * release, and PIDAIL_ABI_VERSION does not cover them. Define
 * PIDAIL_EXPERIMENTAL before including it (or pidail.h) to say you accept
 * that.
 */
#ifndef PIDAIL_EXPERIMENT_H
#define PIDAIL_EXPERIMENT_H

#ifndef PIDAIL_EXPERIMENTAL
#error "pidail/experiment.h is the experimental tier: define PIDAIL_EXPERIMENTAL before including it (docs/design.md)"
#endif

#include "pidail/base.h"

PIDAIL_EXTERN_C_BEGIN

/**
 * Check an experiment configuration without running it.
 *
 * @param config_json the configuration's JSON text
 * @param source      names it in messages (a file name, say), or NULL
 * @return ::PIDAIL_EINVAL naming the field's path for anything invalid, including a number out of
 *         double's range; also for a text over 4 MiB or nested more than 32 lists and objects deep
 */
PIDAIL_API pidail_status pidail_experiment_check(const char* config_json, const char* source);

/**
 * Run an experiment and write its results folder.
 *
 * @param config_json the configuration's JSON text
 * @param source      names it in messages, or NULL
 * @param output_dir  the results folder, created if missing; files in it are replaced atomically
 * @param progress    optional; stage "experiment", done = runs finished, total = runs planned (also
 *                    reported during each run); a non-zero return stops the experiment: the runs
 *                    finished so far are written and the call returns ::PIDAIL_ECANCELLED
 * @param user_data   passed to progress
 */
PIDAIL_API pidail_status pidail_experiment_run(const char* config_json, const char* source, const char* output_dir,
                                               pidail_progress_fn progress, void* user_data);

PIDAIL_EXTERN_C_END

#endif /* PIDAIL_EXPERIMENT_H */
