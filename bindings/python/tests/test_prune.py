"""Pruning: reports, their borrowed keep mask, quality against the ground truth, lifetimes."""
import gc
import unittest

import numpy as np

import pidail
from pidail._cdata import address
from pidail._lib import lib

from . import _support


class PruneTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.demos = _support.noisy_cartpole()
        cls.clustering = pidail.kmeans(cls.demos.obs, k=50, standardize=True, seed=0)

    def test_report_and_its_borrowed_mask(self):
        report = pidail.prune(self.demos, self.clustering, method="group_dispersion", remove_above_percentile=80)
        keep = report.keep
        self.assertEqual(keep.dtype, np.bool_)
        self.assertEqual(keep.shape, (len(self.demos),))
        self.assertFalse(keep.flags.writeable)
        self.assertEqual(keep.ctypes.data, address(lib.pidail_prune_report_keep(report._ptr())))
        self.assertEqual(report.kept, int(keep.sum()))
        self.assertEqual(len(report), len(self.demos))
        groups = report.groups
        self.assertEqual(len(groups), report.group_count)
        self.assertEqual(report.group_count, 50)
        self.assertEqual(sum(g.size for g in groups), len(self.demos))
        self.assertEqual(sum(g.kept for g in groups), report.kept)
        labels = self.clustering.labels
        for g, group in enumerate(groups):
            self.assertIsInstance(group.decision, pidail.GroupDecision)
            self.assertEqual(group.size, int(np.sum(labels == g)))
            if group.decision == pidail.GroupDecision.REMOVED:
                self.assertEqual(group.kept, 0)
                self.assertGreater(group.score, report.threshold)
            elif group.decision == pidail.GroupDecision.KEPT:
                self.assertEqual(group.kept, group.size)
                self.assertLessEqual(group.score, report.threshold)
        removed = [g for g in groups if g.decision == pidail.GroupDecision.REMOVED]
        self.assertTrue(removed, "the 80th percentile removes some of 50 scored groups")

    def test_quality_matches_the_mask_and_beats_chance(self):
        report = pidail.prune(self.demos, self.clustering.labels, method="group_dispersion", remove_above_percentile=80)
        q = report.quality(self.demos)
        removed = ~report.keep
        deviated = self.demos.deviated
        self.assertEqual(q.true_pos, int(np.sum(removed & deviated)))
        self.assertEqual(q.false_pos, int(np.sum(removed & ~deviated)))
        self.assertEqual(q.false_neg, int(np.sum(~removed & deviated)))
        self.assertEqual(q.true_pos + q.false_pos + q.true_neg + q.false_neg, len(self.demos))
        self.assertAlmostEqual(q.precision, q.true_pos / removed.sum())
        self.assertAlmostEqual(q.recall, q.true_pos / deviated.sum())
        self.assertAlmostEqual(q.f1, 2 * q.precision * q.recall / (q.precision + q.recall))
        # Removing at random would find deviated steps at their base rate and in proportion to what it removes.
        self.assertGreater(q.precision, float(deviated.mean()))
        self.assertGreater(q.recall, float(removed.mean()))

    def test_every_method_runs_with_its_options(self):
        for method, options in (
            ("group_dispersion", dict(measure="entropy")),
            ("outcome_dispersion", dict(horizon=5)),
            ("action_value", dict(gamma=0.9)),
            ("action_value", dict(value_source="fitted_q", fitted_q_steps=100)),
            ("action_frequency", dict(keep_percent=60)),
            ("action_frequency", dict(threshold="otsu", gate_percentile=50)),
            (pidail.PruneMethod.GROUP_DISPERSION, dict(threshold=pidail.Threshold.OTSU)),
            ("outcome_dispersion", dict(threshold="percentile", remove_above_percentile=90)),
        ):
            with self.subTest(method=method, **options):
                report = pidail.prune(self.demos, self.clustering, method=method, **options)
                self.assertGreater(report.kept, 0)
                self.assertLess(report.kept, len(self.demos))

    def test_label_errors_come_from_the_library(self):
        labels = np.array(self.clustering.labels)
        labels[7] = -1
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            pidail.prune(self.demos, labels)
        self.assertIn("7", caught.exception.message)
        with self.assertRaises(pidail.ShapeError):
            pidail.prune(self.demos, labels[:-1])
        with self.assertRaises(pidail.InvalidArgumentError):
            pidail.prune(self.demos, labels.astype(np.float32))

    def test_option_errors_name_the_field_and_the_value(self):
        for options, field in (
            (dict(remove_above_percentile=101), "def.remove_above_percentile is 101"),
            (dict(keep_percent=-1), "def.keep_percent is -1"),
            (dict(gate_percentile=120), "def.gate_percentile is 120"),
        ):
            with self.subTest(**options), self.assertRaises(pidail.InvalidArgumentError) as caught:
                pidail.prune(self.demos, self.clustering, **options)
            self.assertIn(field, caught.exception.message)
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            pidail.prune(self.demos, self.clustering, threshold="median")
        self.assertIn("'median'", caught.exception.message)
        self.assertIn("'otsu'", caught.exception.message)

    def test_the_shares_and_the_threshold_are_separate_options(self):
        shares = pidail.prune(self.demos, self.clustering, method="group_dispersion", remove_above_percentile=50)
        default = pidail.prune(self.demos, self.clustering, method="group_dispersion")
        self.assertLess(shares.kept, default.kept, "removing above the 50th percentile removes more than the 80th")
        # keep_percent is for the thinning pruners only: the group pruners do not read it.
        ignored = pidail.prune(self.demos, self.clustering, method="group_dispersion", keep_percent=10)
        np.testing.assert_array_equal(ignored.keep, default.keep)
        thin = pidail.prune(self.demos, self.clustering, method="action_frequency", keep_percent=30)
        thick = pidail.prune(self.demos, self.clustering, method="action_frequency", keep_percent=90)
        self.assertLess(thin.kept, thick.kept)
        otsu = pidail.prune(self.demos, self.clustering, method="group_dispersion", threshold="otsu")
        self.assertTrue(np.isfinite(otsu.threshold))
        self.assertNotEqual(otsu.threshold, default.threshold)

    def test_the_removed_percentile_option_names_its_replacements(self):
        for value, call in (
            (80, lambda: pidail.prune(self.demos, self.clustering, percentile=80)),
            (-1, lambda: pidail.prune_with_kmeans(self.demos, kmeans=dict(k=5), percentile=-1)),
            (60.0, lambda: pidail.prune_with_agglomerative(self.demos, percentile=60.0)),
        ):
            with self.subTest(percentile=value), self.assertRaises(TypeError) as caught:
                call()
            message = str(caught.exception)
            self.assertIn("unexpected keyword argument 'percentile'", message)
            self.assertIn(f"(percentile={value!r})", message)
            for replacement in ("remove_above_percentile=", "keep_percent=", 'threshold="otsu"'):
                self.assertIn(replacement, message)

    def test_quality_needs_the_ground_truth(self):
        clean = pidail.Dataset(1, actions=2)
        clean.add_episode(np.zeros((13, 1)), np.arange(12) % 2, np.ones(12), True)
        report = pidail.prune(clean, np.zeros(12, np.int32))
        with self.assertRaises(pidail.UnsupportedError):
            report.quality(clean)

    def test_progress_reports_the_prune_stage(self):
        stages = set()
        pidail.prune(self.demos, self.clustering, progress=lambda p: stages.add(p.stage))
        self.assertEqual(stages, {"prune"})


class OneCallTest(unittest.TestCase):
    def test_prune_with_kmeans_equals_the_steps(self):
        demos = _support.noisy_cartpole()
        kept, report = pidail.prune_with_kmeans(
            demos, kmeans=dict(k=50, seed=0, standardize=True), method="group_dispersion", remove_above_percentile=80
        )
        clustering = pidail.kmeans(demos.obs, k=50, seed=0, standardize=True)
        steps = pidail.prune(demos, clustering, method="group_dispersion", remove_above_percentile=80)
        np.testing.assert_array_equal(report.keep, steps.keep)
        self.assertEqual(len(kept), report.kept)
        np.testing.assert_array_equal(kept.obs, demos.obs[report.keep])
        np.testing.assert_array_equal(kept.step, demos.step[report.keep])

    def test_defaults_and_stages(self):
        demos = _support.noisy_cartpole()
        stages = set()
        kept, report = pidail.prune_with_kmeans(demos, progress=lambda p: stages.add(p.stage))
        self.assertEqual(report.group_count, 100, "no k-means options: the paper's k = 100")
        self.assertEqual(stages, {"kmeans", "prune"}, "the library's own k (k = 0) still reports progress")
        _, same = pidail.prune_with_kmeans(demos, kmeans=dict(k=0))
        np.testing.assert_array_equal(same.keep, report.keep)
        stages.clear()
        _, agg = pidail.prune_with_agglomerative(
            _support.noisy_cartpole(episodes=3), progress=lambda p: stages.add(p.stage)
        )
        self.assertEqual(agg.group_count, 100, "no agglomerative options: Ward into 100 clusters")
        self.assertEqual(stages, {"agglomerative", "prune"})
        stages.clear()
        pidail.prune_with_kmeans(demos, kmeans=dict(k=20), progress=lambda p: stages.add(p.stage))
        self.assertEqual(stages, {"kmeans", "prune"})
        with self.assertRaises(TypeError):
            pidail.prune_with_kmeans(demos, kmeans=dict(clusters=5))

    def test_prune_with_agglomerative(self):
        demos = _support.noisy_cartpole(episodes=3)
        kept, report = pidail.prune_with_agglomerative(
            demos, agglomerative=dict(linkage="average", n_clusters=20), method="action_frequency"
        )
        self.assertEqual(report.group_count, 20)
        self.assertEqual(len(kept), report.kept)
        kept2, report2 = pidail.prune_with_agglomerative(demos, agglomerative=dict(distance_threshold=0.5))
        self.assertGreater(report2.group_count, 1)


class LifetimeTest(unittest.TestCase):
    def test_freeing_the_dataset_and_clustering_before_the_report_is_safe(self):
        demos = _support.noisy_cartpole(episodes=4).copy()
        clustering = pidail.kmeans(demos.obs, k=10)
        report = pidail.prune(demos, clustering)
        kept = demos.select(report.keep)
        keep, labels = report.keep, clustering.labels
        expected = keep.copy(), labels.copy()
        del demos, clustering
        gc.collect()
        np.testing.assert_array_equal(keep, expected[0])
        np.testing.assert_array_equal(labels, expected[1])
        self.assertEqual(len(report.groups), 10)
        del report
        gc.collect()
        np.testing.assert_array_equal(keep, expected[0])
        self.assertEqual(len(kept), int(expected[0].sum()))


if __name__ == "__main__":
    unittest.main()
