# The with/without-pruning experiment, configured by JSON (docs/experiments.md). EXPERIMENTAL:
# the C runner is pidail's experimental tier (pidail/experiment.h, usable only with
# PIDAIL_EXPERIMENTAL defined; docs/design.md, "Stability tiers"): its functions and configuration
# may change in a minor release, unlike the rest of the API.

"""
    check_experiment(config_json; source = nothing)

Check an experiment configuration (its JSON text) without running it; an invalid field throws a
`PidailError` (`EINVAL`) whose message names the field's path, e.g.
`config.pruners[0].horizon is 0`. `source` names the configuration in messages (a file name).

!!! warning "Experimental"
    The experiment runner is pidail's experimental tier (`pidail/experiment.h`, behind
    `PIDAIL_EXPERIMENTAL`): it and its configuration may change in any minor release.
"""
function check_experiment(config_json::AbstractString; source::Union{Nothing,AbstractString} = nothing)
    status = pidail_experiment_check(config_json, source === nothing ? C_NULL : source)
    check(status, :pidail_experiment_check)
    return nothing
end

"""
    run_experiment(config_json, output_dir; source = nothing, progress = nothing) -> String

Run an experiment and write its results folder (`config.json`, `runs.csv`, `curves.csv`,
`results.json`, `summary.md`); returns `output_dir`. `progress` sees stage "experiment" with
`done` runs of `total` (and each run's inner reports); returning `false` stops it, after the runs
finished so far are written (the call then throws `ECANCELLED`).

!!! warning "Experimental"
    The experiment runner is pidail's experimental tier (`pidail/experiment.h`, behind
    `PIDAIL_EXPERIMENTAL`): it and its configuration may change in any minor release.
"""
function run_experiment(config_json::AbstractString, output_dir::AbstractString;
                        source::Union{Nothing,AbstractString} = nothing, progress = nothing)
    box = progress_box(progress)
    status = GC.@preserve box begin
        pidail_experiment_run(config_json, source === nothing ? C_NULL : source, output_dir, progress_c_function(box),
                              box_pointer(box))
    end
    rethrow_pending(box)
    check(status, :pidail_experiment_run)
    return String(output_dir)
end
