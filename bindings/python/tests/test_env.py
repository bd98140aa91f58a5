"""Environments: Gymnasium's tuples and types, the CartPole golden recording, spaces, state, render, vectors."""
import json
import unittest

import numpy as np

import pidail

from . import _support


class GymnasiumInterfaceTest(unittest.TestCase):
    def test_reset_and_step_return_gymnasiums_tuples(self):
        with pidail.make("CartPole-v1") as env:
            reset = env.reset(seed=0)
            self.assertIsInstance(reset, tuple)
            self.assertEqual(len(reset), 2)
            obs, info = reset
            self.assertIsInstance(obs, np.ndarray)
            self.assertEqual(obs.dtype, np.float32)
            self.assertEqual(obs.shape, (4,))
            self.assertEqual(info, {})
            step = env.step(1)
            self.assertEqual(len(step), 5)
            obs, reward, terminated, truncated, info = step
            self.assertEqual((obs.dtype, obs.shape), (np.float32, (4,)))
            self.assertIs(type(reward), float)
            self.assertIs(type(terminated), bool)
            self.assertIs(type(truncated), bool)
            self.assertIsInstance(info, dict)
            self.assertEqual(reward, 1.0)
            self.assertTrue(env.observation_space.contains(obs))

    def test_spaces(self):
        env = pidail.Env("CartPole-v1")
        self.assertEqual(env.action_space, pidail.Discrete(2))
        box = env.observation_space
        self.assertIsInstance(box, pidail.Box)
        self.assertEqual(box.shape, (4,))
        self.assertEqual(box.dtype, np.float32)
        np.testing.assert_allclose(box.high, [4.8, np.inf, 0.41887903, np.inf], rtol=1e-6)
        np.testing.assert_array_equal(box.low, -box.high)
        rng = np.random.default_rng(0)
        for _ in range(20):
            self.assertTrue(box.contains(box.sample(rng)))
            self.assertIn(env.action_space.sample(rng), env.action_space)
        self.assertFalse(box.contains(np.array([10.0, 0, 0, 0], np.float32)))
        self.assertFalse(box.contains(np.zeros(3)))
        self.assertFalse(env.action_space.contains(2))
        self.assertFalse(env.action_space.contains(1.0))
        self.assertTrue(env.action_space.contains(np.int64(1)))
        env.close()

    def test_actions_are_checked(self):
        with pidail.make("CartPole-v1") as env:
            env.reset(seed=0)
            for action in (np.int64(0), np.array(1), np.array([0], np.int32)):
                env.step(action)
            with self.assertRaises(pidail.InvalidArgumentError):
                env.step(0.5)
            with self.assertRaises(pidail.InvalidArgumentError) as caught:
                env.step(2)
            self.assertIn("action", caught.exception.message)
            with self.assertRaises(pidail.UnsupportedError):
                env.reset(seed=1, options={"low": -0.1})

    def test_seeding(self):
        with pidail.make("CartPole-v1") as env, pidail.make("CartPole-v1") as fresh:
            first, _ = env.reset(seed=3)
            second, _ = env.reset()
            self.assertFalse(np.array_equal(first, second), "seed=None continues the stream")
            np.testing.assert_array_equal(env.reset(seed=3)[0], first)
            np.testing.assert_array_equal(fresh.reset()[0], env.reset(seed=0)[0], "never seeded: as seed 0")
            with self.assertRaises(pidail.InvalidArgumentError):
                env.reset(seed=-1)
            with self.assertRaises(pidail.InvalidArgumentError):
                env.reset(seed=pidail.SEED_NONE)

    def test_time_limit_truncates(self):
        expert = pidail.expert("CartPole-v1")
        with pidail.make("CartPole-v1", max_episode_steps=12) as env:
            obs, _ = env.reset(seed=0)
            for t in range(12):
                obs, reward, terminated, truncated, _ = env.step(expert.act(obs))
                self.assertFalse(terminated)
                self.assertEqual(truncated, t == 11)
            with self.assertRaises(pidail.StateError):
                env.step(0)

    def test_options_reach_the_library(self):
        with pidail.make("CartPole-v1", sutton_barto_reward=True) as env:
            env.reset(seed=0)
            self.assertEqual(env.step(0)[1], 0.0)
        with self.assertRaises(pidail.NotFoundError) as caught:
            pidail.make("CartPole-v1", gravity=3)
        self.assertIn("gravity", caught.exception.message)

    def test_close_is_idempotent_and_final(self):
        env = pidail.make("CartPole-v1")
        with env:
            env.reset(seed=0)
        self.assertTrue(env.closed)
        env.close()
        with self.assertRaises(pidail.StateError):
            env.reset(seed=0)


class CartPoleGoldenTest(unittest.TestCase):
    """Gymnasium's own recording: the reset observations bit for bit, then every step."""

    @classmethod
    def setUpClass(cls):
        path = _support.reference_file("cartpole_gymnasium_golden.json")
        if path is None:
            raise unittest.SkipTest("cartpole_gymnasium_golden.json not found (tests/fixtures/env or shared/reference)")
        cls.golden = json.loads(path.read_text())

    def test_first_observation_of_seed_0_matches_gymnasium(self):
        episode = next(e for e in self.golden["episodes"] if e["seed"] == 0)
        with pidail.make("CartPole-v1") as env:
            obs, _ = env.reset(seed=0)
        np.testing.assert_array_equal(obs.view(np.uint32), np.array(episode["reset_obs_f32_bits"], np.uint32))
        np.testing.assert_array_equal(obs, np.array(episode["reset_obs"], np.float32))

    def test_every_recorded_episode_replays_exactly(self):
        with pidail.make("CartPole-v1") as env:
            for episode in self.golden["episodes"]:
                with self.subTest(seed=episode["seed"]):
                    obs, _ = env.reset(seed=episode["seed"])
                    np.testing.assert_array_equal(obs.view(np.uint32), episode["reset_obs_f32_bits"])
                    total = 0.0
                    for step in episode["steps"]:
                        obs, reward, terminated, truncated, _ = env.step(step["action"])
                        np.testing.assert_array_equal(obs, np.array(step["obs"], np.float32))
                        self.assertEqual(reward, step["reward"])
                        self.assertEqual(terminated, step["terminated"])
                        self.assertEqual(truncated, step["truncated"])
                        total += reward
                    self.assertEqual(len(episode["steps"]), episode["num_steps"])
                    self.assertEqual(total, episode["return"])


class StateAndRenderTest(unittest.TestCase):
    def test_get_and_set_state_restore_the_episode(self):
        with pidail.make("CartPole-v1") as env:
            env.reset(seed=4)
            env.step(0)
            state = env.get_state()
            self.assertEqual(state.dtype, np.float64)
            after = [env.step(a)[0] for a in (1, 1, 0)]
            env.set_state(state)
            again = [env.step(a)[0] for a in (1, 1, 0)]
            np.testing.assert_array_equal(np.array(after), np.array(again))
            with self.assertRaises(pidail.ShapeError):
                env.set_state(state[:-1])

    def test_lunar_lander_state_and_box_actions(self):
        with pidail.make("LunarLander-v3", continuous=True) as env:
            self.assertIsInstance(env.action_space, pidail.Box)
            self.assertEqual(env.observation_space.shape, (8,))
            env.reset(seed=1)
            env.step(np.array([0.5, 0.0], np.float32))
            state = env.get_state()
            after = env.step([0.0, 1.0])[0]
            env.set_state(state)
            np.testing.assert_array_equal(env.step([0.0, 1.0])[0], after)
            with self.assertRaises(pidail.ShapeError):
                env.step([0.0, 1.0, 2.0])

    def test_render(self):
        with pidail.make("CartPole-v1") as env:
            with self.assertRaises(pidail.StateError):
                env.render()
            env.reset(seed=0)
            image = env.render()
            self.assertEqual(image.shape, (400, 600, 3))
            self.assertEqual(image.dtype, np.uint8)
            self.assertGreater(len(np.unique(image.reshape(-1, 3), axis=0)), 2, "cart, pole and track are drawn")
            env.render_width, env.render_height = 120, 80
            small = env.render()
            self.assertEqual(small.shape, (80, 120, 3))
            self.assertEqual(tuple(small[0, 0]), (255, 255, 255), "a white background")


class LeggedRobotsTest(unittest.TestCase):
    """The legged robots on ODE: spaces, seeded stepping, and the info values beside the reward."""

    ROBOTS = {
        "HopperODE-v0": (3, 11),
        "Walker2dODE-v0": (6, 17),
        "HalfCheetahODE-v0": (6, 17),
        "AntODE-v0": (8, 27),
    }

    def test_each_robot_steps_and_its_reward_is_the_sum_of_the_reward_terms(self):
        for id, (action_dim, obs_dim) in self.ROBOTS.items():
            with self.subTest(id=id), pidail.make(id) as env:
                self.assertEqual(env.action_space, pidail.Box(-1.0, 1.0, (action_dim,)))
                self.assertEqual(env.observation_space.shape, (obs_dim,))
                names = env.info_names
                self.assertIn("x_position", names)
                self.assertIn("reward_forward", names)
                self.assertIn("reward_ctrl", names)
                obs, reset_info = env.reset(seed=3)
                self.assertEqual((obs.dtype, obs.shape), (np.float32, (obs_dim,)))
                info = env.info()
                self.assertEqual(reset_info, info, "reset returns the info dict, as Gymnasium's does")
                self.assertEqual(tuple(info), names)
                self.assertTrue(all(type(v) is float for v in info.values()))
                self.assertEqual(info["reward_forward"], 0.0, "a reset reports 0 for the reward terms")
                rng = np.random.default_rng(7)
                for _ in range(5):
                    obs, reward, terminated, truncated, step_info = env.step(env.action_space.sample(rng))
                    self.assertEqual(obs.shape, (obs_dim,))
                    self.assertTrue(np.all(np.isfinite(obs)))
                    info = env.info()
                    self.assertEqual(step_info, info)
                    terms = sum(v for k, v in info.items() if k.startswith("reward_"))
                    self.assertAlmostEqual(reward, terms, delta=1e-9 * max(1.0, abs(reward)))
                    self.assertNotEqual(info["x_velocity"], 0.0)
                    if terminated or truncated:
                        break

    def test_a_seed_gives_the_same_info(self):
        with pidail.make("HalfCheetahODE-v0") as a, pidail.make("HalfCheetahODE-v0") as b:
            a.reset(seed=11)
            b.reset(seed=11)
            action = np.linspace(-1.0, 1.0, 6, dtype=np.float32)
            a.step(action)
            b.step(action)
            self.assertEqual(a.info(), b.info())

    def test_ant_with_contact_forces_observes_105_values(self):
        with pidail.make("AntODE-v0", include_cfrc_ext_in_observation=True) as env:
            self.assertEqual(env.observation_space.shape, (105,))
            obs, _ = env.reset(seed=0)
            self.assertEqual(obs.shape, (105,))
            env.step(np.zeros(8, np.float32))
            self.assertIn("reward_contact", env.info())

    def test_an_option_value_cannot_smuggle_in_another_option(self):
        for value in ("0.001 max_episode_steps=1", "0.001,frame_skip=1000", "a=b", ""):
            with self.assertRaisesRegex(pidail.InvalidArgumentError, "ctrl_cost_weight"):
                pidail.make("HopperODE-v0", ctrl_cost_weight=value)

    def test_options_reach_the_robots_and_unknown_ones_are_named(self):
        with pidail.make("HopperODE-v0", terminate_when_unhealthy=False, max_episode_steps=0) as env:
            env.reset(seed=0)
            for _ in range(3):
                env.step(np.ones(3, np.float32))
        with self.assertRaises(pidail.NotFoundError) as caught:
            pidail.make("Walker2dODE-v0", bogus_weight=1.0)
        self.assertIn("bogus_weight", caught.exception.message)
        with self.assertRaises(pidail.NotFoundError) as caught:
            pidail.make("HalfCheetahODE-v0", healthy_reward=1.0)  # the cheetah is never unhealthy
        self.assertIn("healthy_reward", caught.exception.message)

    def test_environments_without_info_report_an_empty_dict(self):
        with pidail.make("CartPole-v1") as env:
            self.assertEqual(env.info_names, ())
            env.reset(seed=0)
            self.assertEqual(env.info(), {})
            env.step(0)
            self.assertEqual(env.info(), {})
        with pidail.make("LunarLander-v3") as lander:
            self.assertEqual(lander.info_names, ())

        class Still:
            observation_space = pidail.Box(-1.0, 1.0, (1,))
            action_space = pidail.Discrete(2)

            def reset(self, seed=None):
                return np.zeros(1, np.float32), {}

            def step(self, action):
                return np.zeros(1, np.float32), 0.0, False, False, {"ignored": 1.0}

        with pidail.Env.from_python(Still()) as host:
            host.reset(seed=0)
            host.step(1)
            self.assertEqual((host.info_names, host.info()), ((), {}))
        env = pidail.make("HopperODE-v0")
        env.close()
        with self.assertRaises(pidail.StateError):
            env.info()


class VecEnvTest(unittest.TestCase):
    def test_spaces_come_from_the_vector_env(self):
        with pidail.VecEnv("LunarLander-v3", 2, continuous=1) as vec:
            with pidail.make("LunarLander-v3", continuous=1) as single:
                self.assertEqual(vec.single_observation_space, single.observation_space)
                self.assertEqual(vec.single_action_space, single.action_space)
            self.assertEqual(vec.single_action_space.shape, (2,))

    def test_shapes_and_agreement_with_single_copies(self):
        n = 4
        with pidail.VecEnv("CartPole-v1", n) as vec:
            self.assertEqual(vec.num_envs, n)
            self.assertEqual(vec.single_action_space, pidail.Discrete(2))
            self.assertEqual(vec.single_observation_space.shape, (4,))
            obs, info = vec.reset(seed=10)
            self.assertEqual((obs.shape, obs.dtype), ((n, 4), np.float32))
            self.assertEqual(info, {})
            singles = [pidail.make("CartPole-v1") for _ in range(n)]
            for i, env in enumerate(singles):
                np.testing.assert_array_equal(env.reset(seed=10 + i)[0], obs[i])
            actions = np.array([0, 1, 1, 0])
            obs, rewards, terminated, truncated, info = vec.step(actions)
            self.assertEqual((obs.shape, obs.dtype), ((n, 4), np.float32))
            self.assertEqual((rewards.shape, rewards.dtype), ((n,), np.float64))
            self.assertEqual((terminated.dtype, truncated.dtype), (np.bool_, np.bool_))
            for i, env in enumerate(singles):
                single_obs, reward, *_ = env.step(int(actions[i]))
                np.testing.assert_array_equal(single_obs, obs[i])
                self.assertEqual(reward, rewards[i])
            with self.assertRaises(pidail.InvalidArgumentError):
                vec.step([0, 1])
            for env in singles:
                env.close()

    def test_next_step_autoreset(self):
        with pidail.VecEnv("CartPole-v1", 2, max_episode_steps=3) as vec:
            vec.reset(seed=0)
            for _ in range(3):
                _, _, _, truncated, _ = vec.step([0, 1])
            self.assertTrue(truncated.all())
            obs, rewards, terminated, truncated, _ = vec.step([0, 1])
            np.testing.assert_array_equal(rewards, [0.0, 0.0])
            self.assertFalse(terminated.any() or truncated.any())


if __name__ == "__main__":
    unittest.main()
