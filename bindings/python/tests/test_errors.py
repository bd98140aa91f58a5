"""Errors carry the library's status and its message naming the argument, as the matching class."""
import os
import tempfile
import unittest

import numpy as np

import pidail


class ErrorMappingTest(unittest.TestCase):
    def test_invalid_argument_carries_status_and_message_naming_the_argument(self):
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            pidail.Dataset(0, actions=2)
        error = caught.exception
        self.assertIsInstance(error, pidail.Error)
        self.assertIsInstance(error, ValueError)
        self.assertIs(error.status, pidail.Status.EINVAL)
        self.assertIn("obs_dim", error.message)
        self.assertIn("0", error.message)
        self.assertIn("obs_dim", str(error))
        self.assertIn("EINVAL", str(error))

    def test_a_nul_inside_a_string_argument_is_refused_by_name(self):
        # C would see the string cut at the NUL: "default\0x" read as "default".
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            pidail.make("CartPole-v1\0x")
        self.assertIn("id is 'CartPole-v1\\x00x'", caught.exception.message)
        self.assertIs(caught.exception.status, pidail.Status.EINVAL)
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            pidail.expert("CartPole-v1\0")
        self.assertIn("env_id", caught.exception.message)
        with self.assertRaises(pidail.InvalidArgumentError):
            pidail.check_experiment('{"name": "a"}\0{"seeds": 0}')

    def test_a_bad_value_inside_an_array_is_named_by_row_and_column(self):
        ds = pidail.Dataset(2, actions=3)
        obs = np.zeros((3, 2), dtype=np.float32)
        obs[1, 0] = np.nan
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            ds.add_episode(obs, [0, 1], [0.0, 0.0], True)
        self.assertIn("obs[1][0]", caught.exception.message)
        self.assertEqual(len(ds), 0, "a failed call changes nothing")

    def test_missing_file_is_a_file_not_found_error(self):
        with tempfile.TemporaryDirectory() as tmp:
            missing = os.path.join(tmp, "missing.npz")
            with self.assertRaises(FileNotFoundError) as caught:
                pidail.Dataset.load(missing)
            self.assertIsInstance(caught.exception, pidail.NotFoundError)
            self.assertIsInstance(caught.exception, LookupError)
            self.assertIs(caught.exception.status, pidail.Status.ENOTFOUND)
            self.assertIn(missing, caught.exception.message)
            with self.assertRaises(pidail.MissingFileError):
                pidail.Policy.load(missing)

    def test_unknown_id_is_not_found_and_lists_the_valid_ones(self):
        with self.assertRaises(pidail.NotFoundError) as caught:
            pidail.make("Nope-v0")
        self.assertNotIsInstance(caught.exception, FileNotFoundError)
        self.assertIn("Nope-v0", caught.exception.message)
        self.assertIn("CartPole-v1", caught.exception.message)

    def test_state_error_before_reset(self):
        with pidail.make("CartPole-v1") as env:
            with self.assertRaises(pidail.StateError) as caught:
                env.step(0)
            self.assertIsInstance(caught.exception, RuntimeError)
            self.assertIs(caught.exception.status, pidail.Status.ESTATE)
            self.assertIn("reset", caught.exception.message)

    def test_unsupported(self):
        with tempfile.TemporaryDirectory() as tmp:
            with self.assertRaises(pidail.UnsupportedError) as caught:
                pidail.expert("CartPole-v1").save(os.path.join(tmp, "expert.npz"))
            self.assertIs(caught.exception.status, pidail.Status.EUNSUPPORTED)
            self.assertEqual(os.listdir(tmp), [], "a failed save writes nothing")

    def test_memory_limit_is_a_memory_error(self):
        x = np.random.default_rng(0).normal(size=(3000, 2)).astype(np.float32)
        with self.assertRaises(MemoryError) as caught:
            pidail.agglomerative(x, linkage="average", memory_limit=1000)
        self.assertIsInstance(caught.exception, pidail.NoMemoryError)
        self.assertIs(caught.exception.status, pidail.Status.ENOMEM)

    def test_shape_error_from_the_library(self):
        ds = pidail.Dataset(2, actions=2)
        ds.add_episode(np.zeros((3, 2)), [0, 1], [0.0, 0.0], True)
        with self.assertRaises(pidail.ShapeError) as caught:
            pidail.prune(ds, np.zeros(5, dtype=np.int32))
        self.assertIs(caught.exception.status, pidail.Status.ESHAPE)

    def test_format_error_names_the_file_contents(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "bad.npz")
            np.savez(path, obs=np.zeros((3, 2), np.float32))
            with self.assertRaises(pidail.FormatError) as caught:
                pidail.Dataset.load(path)
            self.assertIs(caught.exception.status, pidail.Status.EFORMAT)
            self.assertTrue(caught.exception.message)

    def test_experiment_config_error_names_the_field_path(self):
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            pidail.check_experiment({"pruners": [{"remove_above_percentile": 120}]})
        self.assertIn("config.pruners[0].remove_above_percentile is 120", caught.exception.message)
        # 0.1's pruner key is refused with its replacements named.
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            pidail.check_experiment({"pruners": [{"percentile": 80}]})
        self.assertIn("config.pruners[0].percentile", caught.exception.message)
        for replacement in ("remove_above_percentile", "keep_percent", "otsu"):
            self.assertIn(replacement, caught.exception.message)

    def test_learner_errors_name_the_nested_field(self):
        demos = pidail.Dataset(4, actions=2)
        demos.add_episode(np.zeros((4, 4)), [0, 1, 0], [1.0, 1.0, 1.0], True)
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            pidail.bc(demos, learning_rate=-1.0)
        self.assertIn("def.optimizer.learning_rate is -1", caught.exception.message)
        with pidail.make("CartPole-v1") as env:
            for options, path in (
                (dict(batch_size=1), "def.off_policy.replay.batch_size is 1"),
                (dict(target_update=0), "def.off_policy.target.update_every is 0"),
                (dict(target_tau=2.0), "def.off_policy.target.tau is 2"),
            ):
                with self.subTest(**options), self.assertRaises(pidail.InvalidArgumentError) as caught:
                    pidail.dqfd(env, demos, **options)
                self.assertIn(path, caught.exception.message)
            with self.assertRaises(pidail.InvalidArgumentError) as caught:
                pidail.sqil(env, demos, buffer_size=0)
            self.assertIn("def.off_policy.replay.buffer_size is 0", caught.exception.message)

    def test_every_status_has_its_class(self):
        from pidail.errors import error_for

        expected = {
            pidail.Status.EINVAL: (pidail.InvalidArgumentError, ValueError),
            pidail.Status.EDEF: (pidail.DefError, ValueError),
            pidail.Status.ENOMEM: (pidail.NoMemoryError, MemoryError),
            pidail.Status.ESHAPE: (pidail.ShapeError, ValueError),
            pidail.Status.ESTATE: (pidail.StateError, RuntimeError),
            pidail.Status.EIO: (pidail.InputOutputError, OSError),
            pidail.Status.EFORMAT: (pidail.FormatError, ValueError),
            pidail.Status.ENOTFOUND: (pidail.NotFoundError, LookupError),
            pidail.Status.EUNSUPPORTED: (pidail.UnsupportedError, pidail.Error),
            pidail.Status.ECANCELLED: (pidail.CancelledError, pidail.Error),
            pidail.Status.ENUMERIC: (pidail.NumericError, ArithmeticError),
            pidail.Status.EINTERNAL: (pidail.InternalError, RuntimeError),
            pidail.Status.ERROR: (pidail.Error, Exception),
        }
        self.assertEqual(set(expected), set(pidail.Status) - {pidail.Status.OK})
        for status, (cls, builtin) in expected.items():
            error = error_for(status, "message")
            self.assertIs(type(error), cls)
            self.assertIsInstance(error, builtin)
            self.assertIs(error.status, status)
        self.assertIsInstance(error_for(pidail.Status.ENOTFOUND, "m", opens_file=True), FileNotFoundError)
        newer = error_for(-99, "from a newer library")
        self.assertIs(newer.status, pidail.Status.ERROR)
        self.assertIn("-99", newer.message)


class OptionErrorTest(unittest.TestCase):
    """Checks the binding makes before C: keyword names, enum spellings, representable values."""

    def test_unknown_keyword_is_a_type_error_naming_it(self):
        x = np.zeros((5, 2), np.float32)
        with self.assertRaises(TypeError) as caught:
            pidail.kmeans(x, k=2, clusters=3)
        self.assertIn("'clusters'", str(caught.exception))
        with self.assertRaises(TypeError) as caught:
            pidail.bc(pidail.Dataset(2, actions=2), epoch=3, hiden=(4,))
        self.assertIn("'epoch'", str(caught.exception))
        self.assertIn("'hiden'", str(caught.exception))
        with self.assertRaises(TypeError):
            pidail.Noise("epsilon", epsilonn=0.3)

    def test_bad_enum_spelling_names_the_value_and_the_choices(self):
        x = np.zeros((5, 2), np.float32)
        with self.assertRaises(ValueError) as caught:
            pidail.agglomerative(x, metric="l3")
        message = str(caught.exception)
        self.assertIn("'l3'", message)
        self.assertIn("'cosine'", message)
        with self.assertRaises(ValueError) as caught:
            pidail.agglomerative(x, linkage="centroid")
        self.assertIn("'centroid'", str(caught.exception))

    def test_enum_members_strings_and_values_are_all_accepted(self):
        x, _ = np.random.default_rng(1).normal(size=(30, 2)).astype(np.float32), None
        by_member = pidail.agglomerative(x, metric=pidail.Metric.L1, linkage=pidail.Linkage.AVERAGE, n_clusters=3)
        by_name = pidail.agglomerative(x, metric="L1", linkage="average", n_clusters=3)
        by_value = pidail.agglomerative(x, metric=1, linkage=2, n_clusters=3)
        np.testing.assert_array_equal(by_member.labels, by_name.labels)
        np.testing.assert_array_equal(by_member.labels, by_value.labels)

    def test_values_ctypes_would_wrap_are_refused(self):
        x = np.zeros((5, 2), np.float32)
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            pidail.kmeans(x, k=2**32 + 2)
        self.assertIn("k=", caught.exception.message)
        with self.assertRaises(pidail.InvalidArgumentError):
            pidail.kmeans(x, k=2, seed=-1)
        with self.assertRaises(pidail.InvalidArgumentError):
            pidail.kmeans(x, k=2.0)
        with self.assertRaises(pidail.InvalidArgumentError):
            pidail.kmeans(x, k=2, standardize="yes")


if __name__ == "__main__":
    unittest.main()
