# Finding and opening libpidail, looking up its functions, and checking that its binary interface
# is the one these bindings were written for. See the top of src/Pidail.jl for why calls go
# through looked-up pointers.

"""The ABI generation these bindings were written for: pidail 0.1 (`PIDAIL_ABI_VERSION`)."""
const ABI_VERSION = UInt32(1)

"""pidail's `PIDAIL_SEED_NONE`: `reset!` without reseeding continues the random stream."""
const SEED_NONE = typemax(UInt64)

# The handle `Libdl.dlopen` returned and the path it was opened from; set by `load_library!`.
const LIBRARY_HANDLE = Ref{Ptr{Cvoid}}(C_NULL)
const LIBRARY_PATH = Ref{String}("")

# name => function pointer in the open library; filled by `load_library!`, read-only afterwards
# (so concurrent reads from several threads are safe).
const FUNCTION_POINTERS = Dict{Symbol,Ptr{Cvoid}}()

# Every C function the package calls. `load_library!` resolves each one when the module
# initialises; the structural checker verifies this list equals the set of ccalled names.
const C_FUNCTIONS = (
    :pidail_kmeans_def_init, :pidail_agglomerative_def_init, :pidail_kmeans_fit,
    :pidail_agglomerative_fit, :pidail_clustering_size, :pidail_clustering_count, :pidail_clustering_dim,
    :pidail_clustering_labels, :pidail_clustering_inertia, :pidail_clustering_centers,
    :pidail_clustering_dendrogram, :pidail_clustering_cut, :pidail_clustering_predict,
    :pidail_clustering_free, :pidail_dataset_observations, :pidail_dataset_create,
    :pidail_dataset_add_episode, :pidail_dataset_view_get, :pidail_dataset_select,
    :pidail_dataset_append, :pidail_dataset_save, :pidail_dataset_load_def_init,
    :pidail_dataset_load_ex, :pidail_dataset_load, :pidail_dataset_free, :pidail_expert_make,
    :pidail_noise_def_init, :pidail_collect, :pidail_env_make, :pidail_env_observation_space,
    :pidail_env_action_space, :pidail_env_reset, :pidail_env_step, :pidail_env_step_discrete,
    :pidail_env_get_state, :pidail_env_set_state, :pidail_env_render, :pidail_env_free,
    :pidail_env_create_custom, :pidail_vec_env_make, :pidail_vec_env_size, :pidail_vec_env_observation_space, :pidail_vec_env_action_space, :pidail_vec_env_reset,
    :pidail_vec_env_step, :pidail_vec_env_free, :pidail_last_error_message, :pidail_clear_error,
    :pidail_status_string, :pidail_experiment_check, :pidail_experiment_run,
    :pidail_policy_observation_dim, :pidail_policy_action_space, :pidail_policy_act,
    :pidail_policy_act_discrete, :pidail_policy_act_batch, :pidail_policy_save,
    :pidail_policy_load, :pidail_policy_free, :pidail_policy_create_custom, :pidail_bc_def_init,
    :pidail_bc_train, :pidail_tabular_def_init, :pidail_tabular_train, :pidail_dqfd_def_init,
    :pidail_dqfd_train, :pidail_sqil_def_init, :pidail_sqil_train, :pidail_dqfd_train_vec,
    :pidail_sqil_train_vec, :pidail_evaluate, :pidail_prune_def_init, :pidail_prune,
    :pidail_prune_report_keep, :pidail_prune_report_size, :pidail_prune_report_kept,
    :pidail_prune_report_group_count, :pidail_prune_report_threshold, :pidail_prune_report_group,
    :pidail_prune_report_quality, :pidail_prune_report_free, :pidail_prune_with_kmeans,
    :pidail_prune_with_agglomerative, :pidail_version_number, :pidail_version_string,
    :pidail_abi_version,
)

"""
    cfn(name) -> Ptr{Cvoid}

The address of the C function `name` in the loaded library: the first argument of every ccall.
"""
@inline cfn(name::Symbol) = FUNCTION_POINTERS[name]::Ptr{Cvoid}

# File names a PIDAIL_LIB_DIR folder may hold, the SONAME of this ABI first.
function library_file_names()
    if Sys.iswindows()
        return ["pidail.dll", "libpidail.dll"]
    elseif Sys.isapple()
        return ["libpidail.0.1.dylib", "libpidail.dylib"]
    else
        return ["libpidail.so.0.1", "libpidail.so"]
    end
end

# The places to try, in order, and what they came from (for the error message).
function library_candidates()
    path = get(ENV, "PIDAIL_LIBRARY", "")
    if !isempty(path)
        return [path], "PIDAIL_LIBRARY"
    end
    dir = get(ENV, "PIDAIL_LIB_DIR", "")
    if !isempty(dir)
        return [joinpath(dir, name) for name in library_file_names()], "PIDAIL_LIB_DIR"
    end
    # A bare name: Libdl searches DL_LOAD_PATH, then the system loader's path (LD_LIBRARY_PATH,
    # the ld.so cache, ...), adding the platform's extension; the SONAME covers an installation
    # without the development symlink.
    names = Sys.islinux() ? ["libpidail", "libpidail.so.0.1"] : ["libpidail"]
    return names, "the system loader's search path"
end

"""
    load_library!()

Open libpidail (`PIDAIL_LIBRARY`, else `PIDAIL_LIB_DIR`, else the loader's search), resolve every
function in `C_FUNCTIONS`, and refuse a library whose ABI differs from `ABI_VERSION`. Called by
`__init__`; throws an `ErrorException` that says what was tried and why it failed.
"""
function load_library!()
    candidates, origin = library_candidates()
    failures = String[]
    for candidate in candidates
        handle = C_NULL
        try
            handle = Libdl.dlopen(candidate)
        catch err
            push!(failures, string("  ", candidate, ": ", sprint(showerror, err)))
        end
        handle == C_NULL && continue
        resolve_functions!(handle, candidate)
        check_abi(candidate)
        return nothing
    end
    error("Pidail could not load libpidail from ", origin, ":\n", join(failures, "\n"),
          "\nSet PIDAIL_LIBRARY to the library's path (for example build/release/src/libpidail.so) ",
          "or PIDAIL_LIB_DIR to its folder, or install pidail where the system loader finds it.")
end

function resolve_functions!(handle::Ptr{Cvoid}, path::AbstractString)
    pointers = Dict{Symbol,Ptr{Cvoid}}()
    missing_names = Symbol[]
    for name in C_FUNCTIONS
        p = Libdl.dlsym_e(handle, name)
        if p == C_NULL
            push!(missing_names, name)
        else
            pointers[name] = p
        end
    end
    if !isempty(missing_names)
        error("Pidail: ", path, " lacks ", length(missing_names), " function(s) these bindings call: ",
              join(missing_names, ", "), ". Is it an older or newer pidail than 0.1?")
    end
    empty!(FUNCTION_POINTERS)
    merge!(FUNCTION_POINTERS, pointers)
    LIBRARY_HANDLE[] = handle
    LIBRARY_PATH[] = path
    return nothing
end

function check_abi(path::AbstractString)
    found = abi_version()
    if found != ABI_VERSION
        error("Pidail: ", path, " is pidail ", library_version(), " with ABI version ", Int(found),
              ", but these bindings were written for ABI version ", Int(ABI_VERSION),
              " (pidail 0.1); load the pidail these bindings belong to, or update the bindings.")
    end
    return nothing
end

"""
    abi_version() -> UInt32

The loaded library's `PIDAIL_ABI_VERSION`; `__init__` refuses one that differs from
`Pidail.ABI_VERSION`.
"""
abi_version() = ccall(cfn(:pidail_abi_version), UInt32, ())

"""
    library_version_number() -> UInt32

The loaded library's `MAJOR * 10000 + MINOR * 100 + PATCH` (100 for 0.1.0).
"""
library_version_number() = ccall(cfn(:pidail_version_number), UInt32, ())

"""
    library_version() -> VersionNumber

The loaded library's version, e.g. `v"0.1.0"`.
"""
library_version() = VersionNumber(unsafe_string(ccall(cfn(:pidail_version_string), Cstring, ())))

"""
    library_path() -> String

The file libpidail was opened from (as given: an environment variable's value or a bare name the
loader resolved).
"""
library_path() = LIBRARY_PATH[]
