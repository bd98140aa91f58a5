# k-means and agglomerative clustering of float32 points, one point per row. Labels are 1-based
# here (`1:nclusters(c)`); pidail's are 0-based, so every label crossing the boundary is shifted.

"""
    Clustering

The result of [`kmeans`](@ref) or [`agglomerative`](@ref): one label per point. `length(c)` is
the number of points; see [`labels`](@ref), [`nclusters`](@ref), [`inertia`](@ref),
[`centers`](@ref), [`predict`](@ref), and for agglomerative clusterings [`dendrogram`](@ref) and
[`cut`](@ref).
"""
mutable struct Clustering <: Handle{pidail_clustering}
    ptr::Ptr{pidail_clustering}
    Clustering(ptr::Ptr{pidail_clustering}) = owned(new(ptr))
end

"""
The agglomerative defaults with `options` applied. A `distance_threshold` given without
`n_clusters` cuts by distance alone (the default `n_clusters = 2` is cleared), as in scikit-learn.
"""
function agglomerative_def_with(options, context::AbstractString)
    def = defaults(pidail_agglomerative_def)
    if haskey(options, :distance_threshold) && !haskey(options, :n_clusters)
        def = with_fields(def, (n_clusters = 0,))
    end
    return with_options(def, options, context)
end

"""A def with its progress callback fields pointing at `box` (cleared without one)."""
with_progress(def, box) = with_fields(def, (progress = progress_c_function(box), user_data = box_pointer(box)))

"""The row-major view of a dataset's observations, borrowed from it: keep `ds` preserved."""
function dataset_observations(ds::Dataset)
    out = Ref(zeroed(pidail_matrix_view))
    status = pidail_dataset_observations(ds, out)
    check(status, :pidail_dataset_observations)
    return out[]
end

"""
    kmeans(x; k = 8, n_init = 10, max_iter = 300, tol = 1e-4, seed = 0, standardize = false,
           threads = 0, algorithm = KMEANS_AUTO, init = nothing, progress = nothing) -> Clustering
    kmeans(ds::Dataset; ...)

k-means of the rows of `x` (points by features; `Matrix{Float32}`, strided views and transposes
pass without a copy), or of a dataset's observations, with scikit-learn's semantics: k-means++
seeding, `n_init` restarts keeping the lowest inertia. Unnamed options keep pidail's defaults.
`init` gives `k` initial centres as a `k` by features matrix; `progress` is called once per
iteration with a [`Progress`](@ref).
"""
function kmeans(x::AbstractMatrix; init = nothing, progress = nothing, options...)
    view, root = matrix_view(x)
    return fit_kmeans(view, root, init, progress, options)
end

function kmeans(ds::Dataset; init = nothing, progress = nothing, options...)
    return fit_kmeans(dataset_observations(ds), ds, init, progress, options)
end

function fit_kmeans(view::pidail_matrix_view, root, init, progress, options)
    def = with_options(defaults(pidail_kmeans_def), options, "kmeans")
    init_rows = nothing
    if init !== nothing
        # pidail reads k x cols floats from `init`: check the shape here.
        if size(init) != (Int(def.k), Int(view.cols))
            throw(DimensionMismatch(string("init is ", size(init), "; k = ", def.k, " centres of ",
                                           view.cols, " features need ", (Int(def.k), Int(view.cols)))))
        end
        init_rows = row_major(init)
    end
    box = progress_box(progress)
    init_pointer = init_rows === nothing ? Ptr{Float32}(C_NULL) : pointer(init_rows)
    def_ref = Ref(with_fields(with_progress(def, box), (init = init_pointer,)))
    view_ref = Ref(view)
    out = out_ref(Clustering)
    status = GC.@preserve root box init_rows begin
        pidail_kmeans_fit(view_ref, def_ref, out)
    end
    rethrow_pending(box)
    check(status, :pidail_kmeans_fit)
    return Clustering(take_pointer(out, :pidail_kmeans_fit))
end

"""
    agglomerative(x; metric = METRIC_L2, linkage = LINKAGE_WARD, n_clusters = 2,
                  distance_threshold = 0, standardize = false, threads = 0, memory_limit = 0,
                  progress = nothing) -> Clustering
    agglomerative(ds::Dataset; ...)

Hierarchical clustering of the rows of `x` (or of a dataset's observations) with scikit-learn's
semantics, cut into `n_clusters` or where linkage distances reach `distance_threshold` (given
alone, it replaces the default `n_clusters = 2`; both at once is an error, as in scikit-learn). The whole dendrogram is kept: see [`dendrogram`](@ref), [`cut`](@ref).
"""
function agglomerative(x::AbstractMatrix; progress = nothing, options...)
    view, root = matrix_view(x)
    return fit_agglomerative(view, root, progress, options)
end

function agglomerative(ds::Dataset; progress = nothing, options...)
    return fit_agglomerative(dataset_observations(ds), ds, progress, options)
end

function fit_agglomerative(view::pidail_matrix_view, root, progress, options)
    box = progress_box(progress)
    def_ref = Ref(with_progress(agglomerative_def_with(options, "agglomerative"), box))
    view_ref = Ref(view)
    out = out_ref(Clustering)
    status = GC.@preserve root box begin
        pidail_agglomerative_fit(view_ref, def_ref, out)
    end
    rethrow_pending(box)
    check(status, :pidail_agglomerative_fit)
    return Clustering(take_pointer(out, :pidail_agglomerative_fit))
end

"""`length(c)`: the number of points clustered."""
Base.length(c::Clustering) = Int(pidail_clustering_size(c))

"""
    nclusters(c) -> Int

The number of clusters.
"""
nclusters(c::Clustering) = Int(pidail_clustering_count(c))

"""
    nfeatures(c) -> Int

The number of features of the points clustered: the width of [`centers`](@ref) and of the points
[`predict`](@ref) takes.
"""
nfeatures(c::Clustering) = Int(pidail_clustering_dim(c))

"""
    labels(c) -> Vector{Int}

One label per point, 1-based: in `1:nclusters(c)`. k-means labels number the centres (row `l` of
`centers(c)`); agglomerative labels number the clusters in order of each one's first point.
"""
function labels(c::Clustering)
    result = GC.@preserve c begin
        n = Int(pidail_clustering_size(c))
        p = pidail_clustering_labels(c)
        Int[Int(unsafe_load(p, i)) + 1 for i in 1:n]
    end
    return result
end

"""
    inertia(c) -> Float64

The sum of squared distances from each point to its cluster's centre (k-means) or mean
(agglomerative), in the space clustered (z-scores when `standardize` was set).
"""
inertia(c::Clustering) = pidail_clustering_inertia(c)

"""
    centers(c) -> Matrix{Float32}

The cluster centres, one per row (row `l` belongs to label `l`), in the input's feature space.
"""
function centers(c::Clustering)
    count = nclusters(c)
    buffer = Vector{Float32}(undef, count * nfeatures(c))
    status = pidail_clustering_centers(c, buffer, Csize_t(length(buffer)))
    check(status, :pidail_clustering_centers)
    return from_row_major(buffer, count, nfeatures(c))
end

"""
    dendrogram(c) -> Matrix{Float64}

The full dendrogram of an agglomerative clustering in scipy's linkage-matrix layout, kept as scipy
documents it (so it can be handed to tools that read it): `length(c) - 1` rows of
(cluster a, cluster b, distance, points in the merged cluster), with **0-based scipy cluster ids**:
ids below `length(c)` are the points 0 .. n-1, and row i (1-based here) creates cluster
`length(c) + i - 1`. A k-means clustering throws `EUNSUPPORTED`.
"""
function dendrogram(c::Clustering)
    merges = max(length(c) - 1, 0)
    buffer = Vector{Float64}(undef, 4 * merges)
    status = pidail_clustering_dendrogram(c, buffer, Csize_t(length(buffer)))
    check(status, :pidail_clustering_dendrogram)
    return from_row_major(buffer, merges, 4)
end

"""
    cut(c; distance_threshold = 0, n_clusters = 0) -> Clustering

The same dendrogram cut again, without recomputing it: by `distance_threshold` (undo merges at or
above it) or by `n_clusters`; set exactly one.
"""
function cut(c::Clustering; distance_threshold::Real = 0.0, n_clusters::Integer = 0)
    out = out_ref(Clustering)
    status = pidail_clustering_cut(c, Float64(distance_threshold), Int32(n_clusters), out)
    check(status, :pidail_clustering_cut)
    return Clustering(take_pointer(out, :pidail_clustering_cut))
end

"""
    predict(c, x) -> Vector{Int}
    predict(c, point::AbstractVector) -> Int

1-based labels of new points (rows of `x`): the nearest k-means centre, or the nearest cluster
mean of an agglomerative clustering, after the fit's standardisation.
"""
function predict(c::Clustering, x::AbstractMatrix)
    view, root = matrix_view(x)
    view_ref = Ref(view)
    result = Vector{Int32}(undef, Int(view.rows))
    status = GC.@preserve root begin
        pidail_clustering_predict(c, view_ref, result, Csize_t(length(result)))
    end
    check(status, :pidail_clustering_predict)
    return Int[Int(l) + 1 for l in result]
end

predict(c::Clustering, point::AbstractVector) = predict(c, reshape(Vector{Float32}(point), 1, :))[1]

function Base.show(io::IO, c::Clustering)
    if !isopen(c)
        print(io, "Clustering(closed)")
        return nothing
    end
    print(io, "Clustering(", length(c), " points of ", nfeatures(c), " features in ", nclusters(c), " clusters)")
    return nothing
end
