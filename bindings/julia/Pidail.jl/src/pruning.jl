# The four pruners, their reports, and the one-call pipelines (cluster, prune, select). Group
# labels are 1-based at this surface: `prune` takes labels in 1:n and hands pidail label - 1, and
# `group(report, g)` numbers groups from 1 (group g is label g).

"""
    PruneReport

What a pruner decided: which transitions to keep ([`keep_mask`](@ref), [`nkept`](@ref)) and,
per group, why ([`group`](@ref), [`groups`](@ref)); [`quality`](@ref) scores the removals
against a dataset's deviated flags. `length(r)` is the number of transitions pruned over. It
keeps a reference to the dataset it pruned, which `quality(r)` uses.
"""
mutable struct PruneReport <: Handle{pidail_prune_report}
    ptr::Ptr{pidail_prune_report}
    dataset::Dataset   # the dataset pruned; pidail's report does not need it, `quality(r)` does
    PruneReport(ptr::Ptr{pidail_prune_report}, ds::Dataset) = owned(new(ptr, ds))
end

"""One group's line of a prune report; `group` is its 1-based number (its label)."""
struct PruneGroup
    group::Int
    size::Int
    kept::Int
    score::Float64
    pruned::Bool
    decision::GroupDecision
    cut::Float64
end

"""How well the removals match the ground truth ("positive" means removed)."""
struct PruneQuality
    true_pos::Int
    false_pos::Int
    true_neg::Int
    false_neg::Int
    precision::Float64
    recall::Float64
    f1::Float64
end

# pidail 0.1's one `percentile` field meant a removal percentile, a percent kept, or Otsu when
# negative; 0.2 split it, and a caller still passing it is told which field it became.
removed_option(::Type{pidail_prune_def}, name::Symbol) =
    name === :percentile ?
    string("`percentile` was removed in pidail 0.2; use `remove_above_percentile` (group and outcome ",
           "dispersion), `keep_percent` (action frequency and continuous action value) or ",
           "`threshold = THRESHOLD_OTSU` (what `percentile = -1` meant)") : nothing

"""
    prune(ds, labels; method = PRUNE_GROUP_DISPERSION, measure = DISPERSION_VARIANCE,
          threshold = THRESHOLD_PERCENTILE, remove_above_percentile = 80, keep_percent = 80,
          gate_percentile = 0, horizon = 10, min_group_size = 10, value_source = VALUE_RETURNS,
          gamma = 0.99, seed = 0, fitted_q_steps = 5000, threads = 0, progress = nothing) -> PruneReport
    prune(ds, c::Clustering; ...)

Run a pruner over `ds` grouped by `labels`: one 1-based group label per transition (cluster
labels are). Unnamed options keep pidail's defaults; `docs/pruning.md` states what each means.
Group and outcome dispersion remove the groups scoring above `remove_above_percentile`; action
frequency and continuous action value keep about `keep_percent` percent of each thinned group;
`threshold = THRESHOLD_OTSU` picks the cut by Otsu's method instead. pidail 0.1's `percentile`
is refused with an `ArgumentError` naming these replacements.
"""
function prune(ds::Dataset, group_labels::AbstractVector{<:Integer}; progress = nothing, options...)
    c_labels = Vector{Int32}(undef, length(group_labels))
    for (i, l) in enumerate(group_labels)
        if l < 1
            throw(ArgumentError(string("labels[", i, "] is ", l, "; group labels are 1-based")))
        end
        c_labels[i] = Int32(l - 1)
    end
    box = progress_box(progress)
    def_ref = Ref(with_progress(with_options(defaults(pidail_prune_def), options, "prune"), box))
    out = out_ref(PruneReport)
    status = GC.@preserve box begin
        pidail_prune(ds, c_labels, Csize_t(length(c_labels)), def_ref, out)
    end
    rethrow_pending(box)
    check(status, :pidail_prune)
    return PruneReport(take_pointer(out, :pidail_prune), ds)
end

prune(ds::Dataset, c::Clustering; options...) = prune(ds, labels(c); options...)

"""
    keep_mask(r) -> Vector{Bool}

One flag per transition: whether the pruner kept it (index it into the dataset: `ds[keep_mask(r)]`).
"""
function keep_mask(r::PruneReport)
    mask = GC.@preserve r begin
        n = Int(pidail_prune_report_size(r))
        p = pidail_prune_report_keep(r)
        copy_flags(p, n)
    end
    return mask
end

"""`length(r)`: the number of transitions pruned over (the dataset's size)."""
Base.length(r::PruneReport) = Int(pidail_prune_report_size(r))

"""
    nkept(r) -> Int

The number of transitions kept.
"""
nkept(r::PruneReport) = Int(pidail_prune_report_kept(r))

"""
    ngroups(r) -> Int

The number of groups: the largest label (labels no transition has are empty groups).
"""
ngroups(r::PruneReport) = Int(pidail_prune_report_group_count(r))

"""
    threshold(r) -> Float64

The threshold across groups: the removal threshold of group and outcome dispersion, the gate of
action value and frequency; `NaN` when there was none.
"""
threshold(r::PruneReport) = pidail_prune_report_threshold(r)

"""
    group(r, g) -> PruneGroup

Group `g`'s line of the report, `g` in `1:ngroups(r)` (the group of label `g`).
"""
function group(r::PruneReport, g::Integer)
    count = ngroups(r)
    1 <= g <= count || throw(BoundsError(1:count, g))
    out = output_ref(pidail_prune_group)
    status = pidail_prune_report_group(r, Int32(g - 1), out)
    check(status, :pidail_prune_report_group)
    x = out[]
    return PruneGroup(Int(g), Int(x.size), Int(x.kept), x.score, x.pruned, x.decision, x.cut)
end

"""
    groups(r) -> Vector{PruneGroup}

Every group's line, in label order.
"""
groups(r::PruneReport) = PruneGroup[group(r, g) for g in 1:ngroups(r)]

"""
    quality(r, ds = the dataset pruned) -> PruneQuality

Score the removals against `ds`'s deviated flags (`EUNSUPPORTED` when it has none).
"""
function quality(r::PruneReport, ds::Dataset = r.dataset)
    out = output_ref(pidail_prune_quality)
    status = pidail_prune_report_quality(r, ds, out)
    check(status, :pidail_prune_report_quality)
    q = out[]
    return PruneQuality(Int(q.true_pos), Int(q.false_pos), Int(q.true_neg), Int(q.false_neg),
                        q.precision, q.recall, q.f1)
end

"""The C def of the pruner options given as a NamedTuple (or `nothing`: NULL, all defaults)."""
function prune_def_ref(options, box, context::AbstractString)
    if options === nothing && box === nothing
        return C_NULL
    end
    given = options === nothing ? NamedTuple() : options
    return Ref(with_progress(with_options(defaults(pidail_prune_def), given, context), box))
end

"""
    prune_with_kmeans(ds; kmeans = nothing, prune = nothing, progress = nothing, report = true)
        -> (kept::Dataset, report::Union{PruneReport,Nothing})

The whole method in one call: k-means of `ds`'s observations, a pruner, and the kept transitions
copied into a new dataset. `kmeans` and `prune` are NamedTuples of the options of
[`kmeans`](@ref) and [`prune`](@ref), e.g. `kmeans = (k = 50, standardize = true)`; `nothing`
keeps pidail's choice (for k-means: k = 100, or one cluster per transition below 100; `k = 0`
asks for the same). `progress` follows the clustering and the pruner.
"""
function prune_with_kmeans(ds::Dataset; kmeans = nothing, prune = nothing, progress = nothing, report::Bool = true)
    box = progress_box(progress)
    # k = 0 is the library's own choice, as no options are, and keeps the progress callback.
    kmeans_options = kmeans === nothing ? (k = 0,) : kmeans
    kmeans_def = with_options(defaults(pidail_kmeans_def), kmeans_options, "prune_with_kmeans(kmeans = ...)")
    kmeans_ref = Ref(with_progress(kmeans_def, box))
    prune_ref = prune_def_ref(prune, box, "prune_with_kmeans(prune = ...)")
    kept_out = out_ref(Dataset)
    report_out = out_ref(PruneReport)
    status = GC.@preserve box begin
        pidail_prune_with_kmeans(ds, kmeans_ref, prune_ref, kept_out, report ? report_out : C_NULL)
    end
    rethrow_pending(box)
    check(status, :pidail_prune_with_kmeans)
    return pipeline_result(ds, kept_out, report ? report_out : nothing, :pidail_prune_with_kmeans)
end

"""
    prune_with_agglomerative(ds; agglomerative = nothing, prune = nothing, progress = nothing,
                             report = true) -> (kept::Dataset, report::Union{PruneReport,Nothing})

[`prune_with_kmeans`](@ref) with agglomerative clustering; `agglomerative = nothing` is Ward
linkage cut into 100 clusters (fewer below 100 transitions).
"""
function prune_with_agglomerative(ds::Dataset; agglomerative = nothing, prune = nothing, progress = nothing,
                                  report::Bool = true)
    box = progress_box(progress)
    # Neither cut is the library's own choice, as no options are, and keeps the progress callback.
    agglomerative_options = agglomerative === nothing ? (n_clusters = 0, distance_threshold = 0.0) : agglomerative
    agglomerative_ref = Ref(with_progress(agglomerative_def_with(agglomerative_options,
                                                                 "prune_with_agglomerative(agglomerative = ...)"), box))
    prune_ref = prune_def_ref(prune, box, "prune_with_agglomerative(prune = ...)")
    kept_out = out_ref(Dataset)
    report_out = out_ref(PruneReport)
    status = GC.@preserve box begin
        pidail_prune_with_agglomerative(ds, agglomerative_ref, prune_ref, kept_out, report ? report_out : C_NULL)
    end
    rethrow_pending(box)
    check(status, :pidail_prune_with_agglomerative)
    return pipeline_result(ds, kept_out, report ? report_out : nothing, :pidail_prune_with_agglomerative)
end

function pipeline_result(ds::Dataset, kept_out, report_out, func::Symbol)
    kept = Dataset(take_pointer(kept_out, func))
    report = report_out === nothing ? nothing : PruneReport(take_pointer(report_out, func), ds)
    return kept, report
end

function Base.show(io::IO, r::PruneReport)
    if !isopen(r)
        print(io, "PruneReport(closed)")
        return nothing
    end
    print(io, "PruneReport(kept ", nkept(r), " of ", length(r), " transitions, ", ngroups(r), " groups)")
    return nothing
end
