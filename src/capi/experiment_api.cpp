// C shims for pidail/experiment.h: parse the configuration, run, write the
// results folder (also when cancelled, for what finished).
#include "capi/barrier.hpp"
#include "capi/progress_adapter.hpp"
#include "experiment/config.hpp"
#include "experiment/report.hpp"
#include "experiment/runner.hpp"
#define PIDAIL_EXPERIMENTAL  // this file implements the experimental tier
#include "pidail/experiment.h"

using pidail::capi::guarded;
using pidail::capi::require_non_null;

extern "C" {

PIDAIL_API pidail_status pidail_experiment_check(const char* config_json, const char* source) {
    return guarded(__func__, [&] {
        require_non_null(config_json, "config_json");
        pidail::validate_experiment(
            pidail::parse_experiment_config(config_json, source != nullptr ? source : "config"));
    });
}

PIDAIL_API pidail_status pidail_experiment_run(const char* config_json, const char* source, const char* output_dir,
                                               pidail_progress_fn progress, void* user_data) {
    return guarded(__func__, [&] {
        require_non_null(config_json, "config_json");
        require_non_null(output_dir, "output_dir");
        const pidail::ExperimentConfig c =
            pidail::parse_experiment_config(config_json, source != nullptr ? source : "config");
        const pidail::ExperimentResults r = pidail::run_experiment(c, pidail::capi::progress_from(progress, user_data));
        pidail::write_experiment_outputs(r, output_dir);
        if (!r.complete) {
            pidail::fail(pidail::ErrorKind::cancelled, "the progress callback stopped the experiment after ",
                         r.runs.size(), " of ", r.planned, " runs; their results are in '", output_dir, "'");
        }
    });
}

}  // extern "C"
