"""k-means and agglomerative clustering of observations (scikit-learn's and scipy's semantics).

Input: any 2-D array of float32-compatible values. float32 arrays in C order,
Fortran order, or strided views (a column slice, every other row) pass to the
library through pidail_matrix_view's strides without a copy; other dtypes are
converted once. Options are keywords over the library's defaults
(docs/clustering.md), the fields of pidail_kmeans_def and
pidail_agglomerative_def; enum options take strings ("l2", "ward") or the
IntEnum members.
"""
import numpy as np

from . import _arrays
from ._arrays import pointer
from ._call import Handle, call, wraps_handle
from ._cdata import out_handle
from ._lib import lib
from ._options import integer, make_def, real
from .errors import InvalidArgumentError
from .progress import guard_of, hook, install


@wraps_handle("pidail_clustering")
class Clustering:
    """Labels of clustered points, and what the clusterer knows about the clusters.

    Attributes:
        labels: (n,) int32 labels, 0 .. count - 1, read-only and borrowed from the library.
        count: number of clusters.
        dim: number of features of the points clustered.
        inertia: sum of squared distances to the cluster centres, in the space clustered.
        kind: "kmeans" or "agglomerative".
    """

    def __init__(self, ptr, kind):
        self._handle = Handle(ptr, lib.pidail_clustering_free)
        self.kind = kind

    def _ptr(self):
        return self._handle.ptr

    def __len__(self):
        return int(lib.pidail_clustering_size(self._ptr()))

    @property
    def count(self):
        return int(lib.pidail_clustering_count(self._ptr()))

    @property
    def dim(self):
        """Number of features of the points clustered (and of the points predict takes)."""
        return int(lib.pidail_clustering_dim(self._ptr()))

    @property
    def labels(self):
        return _arrays.borrow(self._handle, lib.pidail_clustering_labels(self._ptr()), (len(self),), np.int32)

    @property
    def inertia(self):
        return float(lib.pidail_clustering_inertia(self._ptr()))

    @property
    def centers(self):
        """(count, features) float32 copy: the k-means centres or the agglomerative cluster means."""
        out = np.empty((self.count, self.dim), dtype=np.float32)
        call(lib.pidail_clustering_centers, self._ptr(), pointer(out), out.size)
        return out

    @property
    def dendrogram(self):
        """(n - 1, 4) float64 copy in scipy's linkage-matrix layout (agglomerative only).

        k-means clusterings raise :class:`pidail.UnsupportedError`.
        """
        rows = max(len(self) - 1, 0)
        out = np.empty((rows, 4), dtype=np.float64)
        call(lib.pidail_clustering_dendrogram, self._ptr(), pointer(out), out.size)
        return out

    def cut(self, threshold=None, n_clusters=None):
        """A new Clustering from the same dendrogram, cut by distance `threshold` or into `n_clusters`."""
        if (threshold is None) == (n_clusters is None):
            raise InvalidArgumentError.here("cut() takes exactly one of threshold= and n_clusters=")
        distance = 0.0 if threshold is None else real(threshold, "threshold")
        count = 0 if n_clusters is None else integer(n_clusters, "n_clusters", "int32_t")
        out = out_handle("pidail_clustering")
        call(lib.pidail_clustering_cut, self._ptr(), distance, count, out)
        return Clustering(out[0], self.kind)

    def predict(self, x):
        """Labels of new points (same features): nearest centre, after the fit's standardisation."""
        view, keep_alive = _arrays.matrix(x, "x")
        out = np.empty(view.rows, dtype=np.int32)
        call(lib.pidail_clustering_predict, self._ptr(), view, pointer(out), out.size)
        del keep_alive
        return out

    def __repr__(self):
        return f"<pidail.Clustering ({self.kind}): {len(self)} points in {self.count} clusters>"


def kmeans(x, k=None, *, progress=None, init=None, **options):
    """k-means with k-means++ seeding and restarts (scikit-learn's KMeans).

    Args:
        x: (points, features) array.
        k: clusters (library default 8; with `init`, its number of rows).
        progress: optional callable, see :mod:`pidail.progress`.
        init: optional (k, features) initial centres instead of k-means++.
        **options: n_init (10), max_iter (300), tol (1e-4), seed (0),
            standardize (False), threads (0: one per core), algorithm
            ("auto", "lloyd", "hamerly").

    Returns:
        Clustering.
    """
    options["k"] = k
    km_def, guards, keep = kmeans_def(options, progress, init, "kmeans")
    view, array = _arrays.matrix(x, "x")
    out = out_handle("pidail_clustering")
    call(lib.pidail_kmeans_fit, view, km_def, out, guards=guards)
    del array, keep
    return Clustering(out[0], "kmeans")


def kmeans_def(options, progress, init, where):
    """(pidail_kmeans_def, guards, objects to keep alive) from keywords."""
    centres = None
    if init is not None:
        centres = _arrays.contiguous(init, np.float32, "init")
        if options.get("k") is None and centres.ndim == 2:
            options["k"] = centres.shape[0]  # k follows from the initial centres
    km_def, keep = make_def("pidail_kmeans_def", options, where)
    if centres is not None:
        if centres.ndim != 2:
            raise InvalidArgumentError.here(f"init must be a 2-D (k, features) array, got shape {centres.shape}")
        if centres.shape[0] != km_def.k:
            raise InvalidArgumentError.here(f"init has {centres.shape[0]} centres but k is {km_def.k}")
        centres_buffer = pointer(centres)  # the def holds a raw pointer: keep the buffer alive
        km_def.init = centres_buffer
        keep.append(centres_buffer)
    progress_hook = hook(progress)
    install(km_def, progress_hook)
    keep.append(progress_hook)
    return km_def, [guard_of(progress_hook)], keep


def agglomerative(x, *, n_clusters=None, distance_threshold=None, progress=None, **options):
    """Agglomerative (hierarchical) clustering: the whole dendrogram, then a cut.

    Args:
        x: (points, features) array.
        n_clusters: clusters to cut into (library default 2), or
        distance_threshold: undo merges at or above this distance (then n_clusters is 0).
        progress: optional callable, see :mod:`pidail.progress`.
        **options: metric ("l2", "l1", "cosine"), linkage ("single",
            "complete", "average", "ward"; Ward needs L2), standardize,
            threads, memory_limit (bytes for the distance matrix of complete
            and average linkage).

    Returns:
        Clustering (with a dendrogram and cut()).
    """
    agg_def, guards, keep = agglomerative_def(options, n_clusters, distance_threshold, progress, "agglomerative")
    view, array = _arrays.matrix(x, "x")
    out = out_handle("pidail_clustering")
    call(lib.pidail_agglomerative_fit, view, agg_def, out, guards=guards)
    del array, keep
    return Clustering(out[0], "agglomerative")


def agglomerative_def(options, n_clusters, distance_threshold, progress, where):
    """(pidail_agglomerative_def, guards, objects to keep alive) from keywords."""
    options = dict(options)
    if distance_threshold is not None:
        # A threshold replaces the default cluster count, as the C API requires (exactly one is set).
        options["distance_threshold"] = distance_threshold
        options["n_clusters"] = 0 if n_clusters is None else n_clusters
    elif n_clusters is not None:
        options["n_clusters"] = n_clusters
    agg_def, keep = make_def("pidail_agglomerative_def", options, where)
    progress_hook = hook(progress)
    install(agg_def, progress_hook)
    return agg_def, [guard_of(progress_hook)], keep + [progress_hook]
