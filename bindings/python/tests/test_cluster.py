"""Clustering: any numpy layout without copies, results, dendrograms, cuts, and scikit-learn agreement."""
import gc
import unittest

import numpy as np

import pidail
from pidail import _arrays
from pidail._cdata import address
from pidail._lib import lib

from . import _support

try:  # Debian's python3-sklearn, when installed
    import sklearn.cluster as sk_cluster
except ImportError:
    sk_cluster = None

try:
    import scipy.cluster.hierarchy as sp_hierarchy
except ImportError:
    sp_hierarchy = None


def _layouts(x):
    """The same points as C, Fortran, column-slice and row-strided float32 arrays."""
    rows, cols = x.shape
    wide = np.zeros((rows, cols + 3), dtype=np.float32)
    wide[:, 1 : 1 + cols] = x
    tall = np.zeros((2 * rows, cols), dtype=np.float32)
    tall[::2] = x
    fortran_wide = np.asfortranarray(np.zeros((rows + 2, cols), dtype=np.float32))
    fortran_wide[1 : rows + 1] = x
    return {
        "C": np.ascontiguousarray(x),
        "Fortran": np.asfortranarray(x),
        "column slice": wide[:, 1 : 1 + cols],
        "every other row": tall[::2],
        "Fortran row slice": fortran_wide[1 : rows + 1],
    }


class MatrixViewTest(unittest.TestCase):
    def test_float32_layouts_pass_through_their_strides(self):
        x, _ = _support.blobs()
        rows, cols = x.shape
        expected = {
            "C": (cols, 1),
            "Fortran": (1, rows),
            "column slice": (cols + 3, 1),
            "every other row": (2 * cols, 1),
            "Fortran row slice": (1, rows + 2),
        }
        for name, array in _layouts(x).items():
            with self.subTest(layout=name):
                view, kept = _arrays.matrix(array, "x")
                self.assertIs(kept, array, "no copy")
                self.assertEqual(address(view.data), array.ctypes.data)
                self.assertEqual((view.row_stride, view.col_stride), expected[name])

    def test_other_dtypes_and_negative_strides_are_copied_once(self):
        x, _ = _support.blobs()
        for array in (x.astype(np.float64), x[::-1], np.broadcast_to(x[:1], x.shape)):
            view, kept = _arrays.matrix(array, "x")
            self.assertEqual(kept.dtype, np.float32)
            self.assertTrue(kept.flags.c_contiguous)
            self.assertEqual((view.row_stride, view.col_stride), (x.shape[1], 1))
        with self.assertRaises(pidail.ShapeError):
            _arrays.matrix(np.zeros(5), "x")


class KMeansTest(unittest.TestCase):
    def test_finds_the_groups_and_returns_borrowed_labels(self):
        x, truth = _support.blobs()
        c = pidail.kmeans(x, k=3, seed=0)
        self.assertEqual(c.count, 3)
        self.assertEqual(len(c), len(x))
        self.assertTrue(_support.same_partition(c.labels, truth))
        labels = c.labels
        self.assertEqual(labels.dtype, np.int32)
        self.assertFalse(labels.flags.writeable)
        self.assertEqual(labels.ctypes.data, address(lib.pidail_clustering_labels(c._ptr())))
        self.assertEqual(c.centers.shape, (3, 2))
        self.assertEqual(c.dim, 2, "the clustering knows its features")
        self.assertEqual(c.centers.dtype, np.float32)
        np.testing.assert_array_equal(c.predict(x), labels)
        inertia = sum(float(np.sum((x[labels == j] - c.centers[j]) ** 2)) for j in range(3))
        self.assertAlmostEqual(c.inertia, inertia, delta=1e-3 * inertia)
        with self.assertRaises(pidail.UnsupportedError):
            c.dendrogram

    def test_every_layout_gives_identical_results(self):
        x, _ = _support.blobs(n_per=60, seed=3)
        reference = pidail.kmeans(x, k=4, seed=7, standardize=True)
        for name, array in _layouts(x).items():
            with self.subTest(layout=name):
                c = pidail.kmeans(array, k=4, seed=7, standardize=True)
                np.testing.assert_array_equal(c.labels, reference.labels)
                np.testing.assert_array_equal(c.centers, reference.centers)
                self.assertEqual(c.inertia, reference.inertia)
        as_float64 = pidail.kmeans(x.astype(np.float64), k=4, seed=7, standardize=True)
        np.testing.assert_array_equal(as_float64.labels, reference.labels)

    def test_initial_centres_and_seeds(self):
        x, truth = _support.blobs()
        init = np.array([[0, 10], [10, 0], [0, 0]], dtype=np.float32)
        c = pidail.kmeans(x, k=3, init=init)
        # Blob 0 sits at init[2], blob 1 at init[1], blob 2 at init[0]: labels index the centres.
        np.testing.assert_array_equal(c.labels, np.array([2, 1, 0])[truth])
        with self.assertRaises(pidail.InvalidArgumentError):
            pidail.kmeans(x, k=2, init=init)
        a = pidail.kmeans(x, k=5, seed=1)
        b = pidail.kmeans(x, k=5, seed=1)
        np.testing.assert_array_equal(a.labels, b.labels)

    def test_labels_outlive_the_clustering(self):
        x, truth = _support.blobs()
        labels = pidail.kmeans(x, k=3).labels
        gc.collect()
        self.assertTrue(_support.same_partition(labels, truth))


class AgglomerativeTest(unittest.TestCase):
    def test_dendrogram_layout_and_cuts(self):
        x, truth = _support.blobs()
        c = pidail.agglomerative(x, n_clusters=3)
        self.assertEqual(c.count, 3)
        self.assertTrue(_support.same_partition(c.labels, truth))
        z = c.dendrogram
        self.assertEqual(z.shape, (len(x) - 1, 4))
        self.assertEqual(z.dtype, np.float64)
        self.assertTrue(np.all(np.diff(z[:, 2]) >= 0), "rows sorted by distance")
        self.assertEqual(z[-1, 3], len(x))
        self.assertTrue(np.all(z[:, 0] < z[:, 1]))
        recut = c.cut(n_clusters=5)
        fresh = pidail.agglomerative(x, n_clusters=5)
        np.testing.assert_array_equal(recut.labels, fresh.labels)
        threshold = float(z[-3, 2] + z[-2, 2]) / 2  # between the last two merges: 3 clusters
        by_distance = c.cut(threshold=threshold)
        np.testing.assert_array_equal(by_distance.labels, c.labels)
        direct = pidail.agglomerative(x, distance_threshold=threshold)
        np.testing.assert_array_equal(direct.labels, c.labels)
        with self.assertRaises(pidail.InvalidArgumentError):
            c.cut()
        with self.assertRaises(pidail.InvalidArgumentError):
            c.cut(threshold=1.0, n_clusters=2)
        self.assertEqual(c.centers.shape, (3, 2))
        np.testing.assert_array_equal(c.predict(x), c.labels)

    def test_every_layout_gives_identical_results(self):
        x, _ = _support.blobs(n_per=30, seed=5)
        reference = pidail.agglomerative(x, linkage="average", metric="l1", n_clusters=4)
        for name, array in _layouts(x).items():
            with self.subTest(layout=name):
                c = pidail.agglomerative(array, linkage="average", metric="l1", n_clusters=4)
                np.testing.assert_array_equal(c.labels, reference.labels)
                np.testing.assert_array_equal(c.dendrogram, reference.dendrogram)

    def test_ward_with_another_metric_is_refused_by_the_library(self):
        x, _ = _support.blobs()
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            pidail.agglomerative(x, metric="cosine", linkage="ward")
        self.assertIn("Ward", caught.exception.message)

    @unittest.skipIf(sp_hierarchy is None, "scipy is not importable")
    def test_dendrogram_matches_scipy_linkage(self):
        x, _ = _support.blobs(n_per=15, seed=2)
        for linkage, metric in (("ward", "l2"), ("complete", "l1"), ("average", "cosine"), ("single", "l2")):
            with self.subTest(linkage=linkage, metric=metric):
                ours = pidail.agglomerative(x, linkage=linkage, metric=metric, n_clusters=2).dendrogram
                scipy_metric = {"l2": "euclidean", "l1": "cityblock", "cosine": "cosine"}[metric]
                theirs = sp_hierarchy.linkage(x.astype(np.float64), method=linkage, metric=scipy_metric)
                np.testing.assert_allclose(ours[:, 2], theirs[:, 2], rtol=1e-5, atol=1e-6)
                np.testing.assert_array_equal(ours[:, 3], theirs[:, 3])


@unittest.skipIf(sk_cluster is None, "scikit-learn (python3-sklearn) is not importable")
class ScikitLearnAgreementTest(unittest.TestCase):
    def setUp(self):
        rng = np.random.default_rng(11)
        self.x = rng.normal(size=(80, 3)).astype(np.float32)

    def test_agglomerative_labels_match(self):
        for linkage in ("ward", "complete", "average", "single"):
            for n in (2, 5, 9):
                with self.subTest(linkage=linkage, n_clusters=n):
                    ours = pidail.agglomerative(self.x, linkage=linkage, n_clusters=n).labels
                    theirs = sk_cluster.AgglomerativeClustering(n_clusters=n, linkage=linkage).fit(self.x).labels_
                    self.assertTrue(_support.same_partition(ours, theirs))

    def test_kmeans_from_the_same_initial_centres_matches(self):
        init = self.x[:6].copy()
        ours = pidail.kmeans(self.x, k=6, init=init)
        theirs = sk_cluster.KMeans(n_clusters=6, init=init, n_init=1).fit(self.x)
        np.testing.assert_array_equal(ours.labels, theirs.labels_)
        self.assertAlmostEqual(ours.inertia, theirs.inertia_, delta=1e-5 * theirs.inertia_)
        np.testing.assert_allclose(ours.centers, theirs.cluster_centers_, rtol=1e-4, atol=1e-5)


class ProgressTest(unittest.TestCase):
    def test_records_reach_the_callback(self):
        x, _ = _support.blobs()
        seen = []
        pidail.kmeans(x, k=3, n_init=2, progress=seen.append)
        self.assertTrue(seen)
        self.assertEqual(seen[0].stage, "kmeans")
        self.assertIn("iteration", seen[0].metrics)
        self.assertGreater(seen[-1].done, 0)
        self.assertEqual(seen[-1].total, 2 * 300)

    def test_returning_true_cancels(self):
        x, _ = _support.blobs()
        with self.assertRaises(pidail.CancelledError) as caught:
            pidail.agglomerative(x, progress=lambda p: True)
        self.assertIs(caught.exception.status, pidail.Status.ECANCELLED)

    def test_an_exception_in_the_callback_is_re_raised(self):
        x, _ = _support.blobs()

        class Stop(Exception):
            pass

        def progress(p):
            if p.done >= 2:
                raise Stop(p.done)

        with self.assertRaises(Stop) as caught:
            pidail.kmeans(x, k=3, n_init=3, tol=0.0, progress=progress)
        self.assertEqual(caught.exception.args[0], 2)
        with self.assertRaises(TypeError):
            pidail.kmeans(x, k=3, progress="not callable")


if __name__ == "__main__":
    unittest.main()
