"""
    Pidail

Julia bindings of pidail, the library that prunes inconsistent demonstrations before imitation
learning: demonstration datasets, k-means and agglomerative clustering, the four pruners,
environments with Gymnasium's semantics (built-in, host-defined, vectorised), built-in experts and
noisy demonstrators, behavior cloning, tabular learners, DQfD, SQIL, SAC, continuous SQIL, PPO,
GAIL, evaluation and experiments.

Conventions at the Julia surface:

- cluster labels, predicted labels and prune-report group numbers are 1-based (`1:nclusters(c)`);
  labels handed to [`prune`](@ref) are 1-based too and converted back for the C library;
- discrete *actions* are values of the action space, `0:n-1`, exactly as Gymnasium and the C
  library define them, not indices (a CartPole action is 0 or 1);
- matrices hold one point or observation per row (`size(x) == (points, features)`) and pass to C
  without a copy when they are `Matrix{Float32}`, a strided view of one, or its `transpose`;
- every failure of the library throws a [`PidailError`](@ref) carrying its [`Status`](@ref) and the
  library's message; options are keyword arguments layered over the library's own defaults.

Set `PIDAIL_LIBRARY` (a path to `libpidail.so`) or `PIDAIL_LIB_DIR` (its folder) before `using
Pidail`, or install pidail where the system loader finds it.
"""
module Pidail

# ----------------------------------------------------------------------------------------------
# How this package calls C. The raw layer in src/generated/ is generated from the public headers
# by bindings/generate/emit_julia.py (run `/usr/bin/python3 bindings/generate/generate.py`; never
# edit those files): types.jl mirrors the constants, enums, handle types and structs, ccalls.jl
# has one thin function per C function, named like it, and conventions.jl says which `_def_init`
# fills each def and which `_free` releases each handle. Every call into libpidail is one of the
# ccalls.jl functions, each written in exactly one form:
#
#     pidail_name(arg1, arg2) = ccall(cfn(:pidail_name), ReturnType, (ArgType1, ArgType2), arg1, arg2)
#
# `cfn(:pidail_name)` returns the function pointer that `__init__` looked up, once, with
# `Libdl.dlsym` in the library it opened (src/library.jl), so each ccall is an indirect call through
# a pointer. Why not `ccall((:pidail_name, libpidail), ...)`: on Julia 1.6 the library half of that
# pair must be a constant when the method is compiled, but which file to load is only known when
# the module initialises (PIDAIL_LIBRARY, PIDAIL_LIB_DIR or the loader's search). Calling through a
# looked-up pointer works on every Julia release, needs no `@eval`, and lets `__init__` report every
# missing symbol at once instead of failing later at a first call.
#
# Rules the structural checker (tests/bindings/check_julia.py) relies on and verifies:
#   - ccall appears only in src/generated/ccalls.jl, in the form above (no `@ccall`, no `(:name,
#     lib)` pairs), each function passing exactly its own arguments, in order;
#   - C types map to Julia as: int32_t/enum/pidail_status -> Int32 (an @enum value passes as its
#     integer), uint32_t -> UInt32, int64_t -> Int64, uint64_t -> UInt64, size_t -> Csize_t,
#     double -> Float64, float -> Float32, bool -> Bool, const char* -> Cstring, T* -> Ptr{T} (a
#     `Ref` passes as a pointer to its value, `C_NULL` as NULL), handle -> Ptr{pidail_<handle>},
#     function pointer -> Ptr{Cvoid}; struct fields of enum type have their @enum type;
#   - the hand-written files call the raw functions with as many arguments as C takes, check every
#     status they return (`check(status, :pidail_name)`), rethrow what callbacks stored, and never
#     call a `_free` or `_def_init` function by name (handles.jl and options.jl dispatch on type).
#
# Memory: a handle object passed for a `Ptr{pidail_<handle>}` is converted by `Base.unsafe_convert`
# (src/handles.jl), so ccall keeps it alive for the call, and a handle of another type is refused
# with a MethodError; Julia memory reached through a pointer stored in a struct (a def's `init`,
# a space's bounds, a matrix view's data, a callback box in `user_data`) is kept alive with
# `GC.@preserve` around the call.
# ----------------------------------------------------------------------------------------------

import Libdl
using LinearAlgebra: Adjoint, Transpose

include("generated/types.jl")
include("errors.jl")
include("library.jl")
include("generated/ccalls.jl")
include("generated/conventions.jl")
include("options.jl")
include("handles.jl")
include("spaces.jl")
include("callbacks.jl")
include("matrices.jl")
include("datasets.jl")
include("clustering.jl")
include("pruning.jl")
include("envs.jl")
include("policies.jl")
include("demonstrators.jl")
include("learners.jl")
include("ppo.jl")
include("gail.jl")
include("experiments.jl")

# The C enums (`Status` among them) and their constants are exported where they are generated,
# src/generated/types.jl, so that a new enum of the headers is exported without an edit here.
# errors and the library
export PidailError, ClosedHandleError, status_string, last_error_message, clear_error
export library_version, library_version_number, abi_version, library_path
# handles and values
export Dataset, Clustering, PruneReport, Env, VecEnv, Policy
export Space, Discrete, Box, Progress, BorrowedArray, PruneGroup, PruneQuality, EvalResult
# datasets
export add_episode!, observations, next_observations, actions, rewards, terminated, truncated
export episode_ids, time_steps, demonstrator_ids, deviated, episode_count, observation_dim
export action_kind, action_dim, action_count, borrow, select_transitions, save_dataset, load_dataset
# clustering
export kmeans, agglomerative, labels, nclusters, nfeatures, inertia, centers, dendrogram, cut, predict
# pruning
export prune, prune_with_kmeans, prune_with_agglomerative, keep_mask, nkept, ngroups, threshold
export group, groups, quality
# environments and policies
export reset!, step!, observation_space, action_space, get_state, set_state!, render, host_env
export info, info_names
export act, save_policy, load_policy, host_policy
# demonstrators, learners, experiments
export expert, collect_demonstrations, train_bc, train_tabular, train_dqfd, train_sqil, train_sac, evaluate
export train_sqil_sac
export train_ppo
export train_gail, GAIL_PRESETS
export check_experiment, run_experiment

function __init__()
    load_library!()
    return nothing
end

end # module
