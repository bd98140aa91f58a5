"""Datasets: building, zero-copy read-only views, their lifetimes across changes, files."""
import gc
import os
import tempfile
import unittest

import numpy as np

import pidail
from pidail import _arrays
from pidail._cdata import address

from . import _support


def _episode(steps, obs_dim=3, seed=0, action_count=2):
    rng = np.random.default_rng(seed)
    obs = rng.normal(size=(steps + 1, obs_dim)).astype(np.float32)
    actions = rng.integers(0, action_count, size=steps).astype(np.int32)
    rewards = rng.normal(size=steps).astype(np.float32)
    deviated = rng.integers(0, 2, size=steps).astype(bool)
    return obs, actions, rewards, deviated


class BuildAndReadTest(unittest.TestCase):
    def test_columns_hold_what_was_added(self):
        ds = pidail.Dataset(3, discrete=True, actions=2)
        obs, actions, rewards, deviated = _episode(5)
        ds.add_episode(obs, actions, rewards, True, demonstrator_id=4, deviated=deviated)
        obs2, actions2, rewards2, deviated2 = _episode(3, seed=1)
        ds.add_episode(obs2, actions2, rewards2, False, deviated=deviated2)
        self.assertEqual(len(ds), 8)
        self.assertEqual(ds.episode_count, 2)
        self.assertEqual((ds.obs_dim, ds.action_count, ds.action_dim), (3, 2, 1))
        self.assertTrue(ds.is_discrete)
        np.testing.assert_array_equal(ds.obs, np.concatenate([obs[:-1], obs2[:-1]]))
        np.testing.assert_array_equal(ds.next_obs, np.concatenate([obs[1:], obs2[1:]]))
        np.testing.assert_array_equal(ds.actions, np.concatenate([actions, actions2]))
        np.testing.assert_array_equal(ds.rewards, np.concatenate([rewards, rewards2]))
        np.testing.assert_array_equal(ds.episode, [0] * 5 + [1] * 3)
        np.testing.assert_array_equal(ds.step, [0, 1, 2, 3, 4, 0, 1, 2])
        np.testing.assert_array_equal(ds.demonstrator, [4] * 5 + [0] * 3)
        np.testing.assert_array_equal(ds.terminated, [0, 0, 0, 0, 1, 0, 0, 0])
        np.testing.assert_array_equal(ds.truncated, [0, 0, 0, 0, 0, 0, 0, 1])
        np.testing.assert_array_equal(ds.deviated, np.concatenate([deviated, deviated2]))
        self.assertEqual(ds.terminated.dtype, np.bool_)
        self.assertEqual(ds.obs.dtype, np.float32)
        self.assertEqual(ds.episode.dtype, np.int64)

    def test_continuous_actions_and_conversions(self):
        ds = pidail.Dataset.continuous(2, 3)
        obs = np.arange(12, dtype=np.float64).reshape(6, 2)  # float64: converted
        actions = np.ones((5, 3), order="F")  # Fortran float64: converted
        ds.add_episode(obs, actions, [1, 2, 3, 4, 5], False)
        self.assertFalse(ds.is_discrete)
        self.assertEqual(ds.actions.shape, (5, 3))
        self.assertEqual(ds.action_count, 0)
        np.testing.assert_array_equal(ds.obs, obs[:-1].astype(np.float32))
        self.assertIsNone(ds.deviated)
        self.assertFalse(ds.has_deviated)
        self.assertNotIn("deviated", ds.to_dict())

    def test_arrays_of_the_right_dtype_and_layout_are_passed_without_a_copy(self):
        obs = np.zeros((4, 3), dtype=np.float32)
        self.assertIs(_arrays.contiguous(obs, np.float32, "obs"), obs)
        flags = np.zeros(4, dtype=bool)
        self.assertTrue(np.shares_memory(_arrays.flags(flags, "deviated"), flags))
        self.assertIsNot(_arrays.contiguous(obs.astype(np.float64), np.float32, "obs"), obs)
        fortran = np.asfortranarray(np.arange(12, dtype=np.float32).reshape(4, 3))
        converted = _arrays.contiguous(fortran, np.float32, "obs")
        self.assertTrue(converted.flags.c_contiguous)
        np.testing.assert_array_equal(converted, fortran)

    def test_shapes_the_c_api_cannot_check_are_checked_here(self):
        ds = pidail.Dataset(3, actions=2)
        obs, actions, rewards, _ = _episode(4)
        with self.assertRaises(pidail.ShapeError) as caught:
            ds.add_episode(obs[:, :2], actions, rewards, True)
        self.assertIn("obs", caught.exception.message)
        with self.assertRaises(pidail.ShapeError):
            ds.add_episode(obs, actions[:3], rewards, True)
        with self.assertRaises(pidail.ShapeError):
            ds.add_episode(obs, actions, rewards[:2], True)
        with self.assertRaises(pidail.ShapeError):
            ds.add_episode(obs, actions, rewards, True, deviated=[1])
        with self.assertRaises(pidail.InvalidArgumentError):
            ds.add_episode(obs, actions.astype(np.float32) + 0.5, rewards, True)
        self.assertEqual(len(ds), 0)

    def test_mixing_episodes_with_and_without_flags_is_refused_by_the_library(self):
        ds = pidail.Dataset(3, actions=2)
        obs, actions, rewards, deviated = _episode(4)
        ds.add_episode(obs, actions, rewards, True, deviated=deviated)
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            ds.add_episode(obs, actions, rewards, True)
        self.assertIn("deviated", caught.exception.message)


class ZeroCopyViewTest(unittest.TestCase):
    def setUp(self):
        self.ds = pidail.Dataset(3, actions=2)
        obs, actions, rewards, deviated = _episode(6)
        self.ds.add_episode(obs, actions, rewards, True, deviated=deviated)

    def test_views_point_at_the_library_memory(self):
        view = self.ds._view()
        self.assertEqual(self.ds.obs.ctypes.data, address(view.obs))
        self.assertEqual(self.ds.next_obs.ctypes.data, address(view.next_obs))
        self.assertEqual(self.ds.actions.ctypes.data, address(view.discrete_actions))
        self.assertEqual(self.ds.rewards.ctypes.data, address(view.rewards))
        self.assertEqual(self.ds.deviated.ctypes.data, address(view.deviated))
        self.assertEqual(self.ds.episode.ctypes.data, address(view.episode))
        for key, array in self.ds.to_dict().items():
            with self.subTest(column=key):
                self.assertFalse(array.flags.writeable)
                self.assertFalse(array.flags.owndata)

    def test_views_are_read_only_and_cannot_be_made_writable(self):
        obs = self.ds.obs
        with self.assertRaises(ValueError):
            obs[0, 0] = 1.0
        with self.assertRaises(ValueError):
            obs.flags.writeable = True

    def test_views_outlive_the_dataset(self):
        obs, deviated = self.ds.obs, self.ds.deviated
        expected = obs.copy(), deviated.copy()
        del self.ds
        gc.collect()
        np.testing.assert_array_equal(obs, expected[0])
        np.testing.assert_array_equal(deviated, expected[1])
        tail = obs[2:, 1]
        del obs
        gc.collect()
        np.testing.assert_array_equal(tail, expected[0][2:, 1])

    def test_a_change_leaves_earlier_views_as_valid_snapshots(self):
        before = self.ds.obs
        snapshot = before.copy()
        obs, actions, rewards, deviated = _episode(50, seed=3)
        for _ in range(20):  # enough growth for the library to move its columns
            self.ds.add_episode(obs, actions, rewards, True, deviated=deviated)
        gc.collect()
        np.testing.assert_array_equal(before, snapshot)
        self.assertEqual(len(before), 6)
        after = self.ds.obs
        self.assertEqual(len(after), 6 + 20 * 50)
        np.testing.assert_array_equal(after[:6], snapshot)
        self.assertEqual(after.ctypes.data, address(self.ds._view().obs))

    def test_no_copy_is_made_when_no_view_is_alive(self):
        handle = self.ds._handle
        obs, actions, rewards, deviated = _episode(4, seed=5)
        self.ds.add_episode(obs, actions, rewards, True, deviated=deviated)
        self.assertIs(self.ds._handle, handle)
        view = self.ds.rewards
        self.ds.add_episode(obs, actions, rewards, True, deviated=deviated)
        self.assertIsNot(self.ds._handle, handle, "a live view moves the dataset onto a copy")
        self.assertEqual(len(view), 10)
        del view
        moved = self.ds._handle
        self.ds.add_episode(obs, actions, rewards, True, deviated=deviated)
        self.assertIs(self.ds._handle, moved)
        self.assertEqual(len(self.ds), 18)

    def test_append_also_protects_views(self):
        other = pidail.Dataset(3, actions=2)
        obs, actions, rewards, deviated = _episode(7, seed=9)
        other.add_episode(obs, actions, rewards, False, deviated=deviated)
        episodes = self.ds.episode
        self.ds.append(other)
        np.testing.assert_array_equal(episodes, [0] * 6)
        np.testing.assert_array_equal(self.ds.episode, [0] * 6 + [1] * 7)
        with self.assertRaises(pidail.InvalidArgumentError):
            self.ds.append(self.ds)


class SelectAndFilesTest(unittest.TestCase):
    def test_select_keeps_ids_steps_and_flags(self):
        demos = _support.noisy_cartpole()
        keep = np.zeros(len(demos), dtype=bool)
        keep[::3] = True
        kept = demos.select(keep)
        self.assertEqual(len(kept), int(keep.sum()))
        np.testing.assert_array_equal(kept.obs, demos.obs[keep])
        np.testing.assert_array_equal(kept.step, demos.step[keep])
        np.testing.assert_array_equal(kept.episode, demos.episode[keep])
        np.testing.assert_array_equal(kept.deviated, demos.deviated[keep])
        with self.assertRaises(pidail.ShapeError):
            demos.select(keep[:-1])
        self.assertEqual(len(demos.select(np.zeros(len(demos), bool))), 0)

    def test_save_and_load_round_trip_and_numpy_reads_the_file(self):
        demos = _support.noisy_cartpole()
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "demos.npz")
            demos.save(path)
            loaded = pidail.Dataset.load(path)
            for key, column in demos.to_dict().items():
                with self.subTest(column=key):
                    np.testing.assert_array_equal(loaded.to_dict()[key], column)
            with np.load(path) as npz:
                np.testing.assert_array_equal(npz["obs"], demos.obs)
                np.testing.assert_array_equal(npz["deviated"], demos.deviated)
            again = pidail.Dataset.load(path, format="npz", max_episode_steps=0)
            self.assertEqual(len(again), len(demos))
            same = pidail.Dataset.load(path, format=pidail.FileFormat.AUTO)
            self.assertEqual(len(same), len(demos))
            with self.assertRaises(pidail.NoMemoryError) as caught:
                pidail.Dataset.load(path, memory_limit=1000)
            self.assertIn("1000", caught.exception.message)
            with self.assertRaises(ValueError) as caught:
                pidail.Dataset.load(path, format="csv")
            self.assertIn("'csv'", str(caught.exception))
            with self.assertRaises(TypeError) as caught:
                pidail.Dataset.load(path, fmt="npz")
            self.assertIn("'fmt'", str(caught.exception))
            self.assertIn("format", str(caught.exception))
            with self.assertRaises(pidail.MissingFileError):
                pidail.Dataset.load(os.path.join(tmp, "missing.npz"), format="npz")
        self.assertFalse(hasattr(pidail.Dataset, "load_ex"), "0.2 removed pidail_dataset_load_ex; load takes the options")

    def test_copy_is_independent(self):
        demos = _support.noisy_cartpole()
        copy = demos.copy()
        obs, actions, rewards, _ = _episode(3, obs_dim=4)
        copy.add_episode(obs, actions, rewards, True, deviated=[0, 1, 0])
        self.assertEqual(len(copy), len(demos) + 3)
        self.assertEqual(copy.episode_count, demos.episode_count + 1)

    def test_to_dict_copy(self):
        demos = _support.noisy_cartpole()
        columns = demos.to_dict(copy=True)
        self.assertEqual(
            set(columns),
            {"obs", "next_obs", "actions", "rewards", "terminated", "truncated", "episode", "step", "demonstrator", "deviated"},
        )
        self.assertTrue(columns["obs"].flags.writeable)
        self.assertFalse(np.shares_memory(columns["obs"], demos.obs))


if __name__ == "__main__":
    unittest.main()
