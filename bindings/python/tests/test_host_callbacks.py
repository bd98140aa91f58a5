"""Host environments and host policies written in Python, and exceptions raised inside them."""
import gc
import unittest

import numpy as np

import pidail
from pidail import env as env_module


class Corridor:
    """examples/c/host_environment.c's task: positions 0 .. 20 from 10; 0 pays 1 and ends, 20 ends."""

    observation_space = pidail.Box(0.0, 1.0, (1,))
    action_space = pidail.Discrete(2)

    def __init__(self, fail_at_step=None, fail_on_reset=False, obs_size=1):
        self.position = 10
        self.steps = 0
        self.seeds = []
        self.fail_at_step = fail_at_step
        self.fail_on_reset = fail_on_reset
        self.obs_size = obs_size

    def _obs(self):
        return np.full(self.obs_size, self.position / 20.0)

    def reset(self, seed=None, options=None):
        if self.fail_on_reset:
            raise KeyError("no level loaded")
        self.seeds.append(seed)
        self.position = 10
        return self._obs(), {}

    def step(self, action):
        self.steps += 1
        if self.steps == self.fail_at_step:
            raise RuntimeError(f"the simulator crashed at step {self.steps}")
        self.position += 1 if action > 0.5 else -1
        done = self.position in (0, 20)
        return self._obs(), 1.0 if self.position == 0 else 0.0, done, False, {}


def walk_left(obs):
    return 0


class HostEnvironmentTest(unittest.TestCase):
    def test_the_wrapped_object_is_driven_with_gymnasium_calls(self):
        corridor = Corridor()
        with pidail.Env.from_python(corridor, max_episode_steps=100) as env:
            self.assertTrue(env.is_host_defined)
            self.assertEqual(env.action_space, pidail.Discrete(2))
            obs, info = env.reset(seed=5)
            self.assertEqual(corridor.seeds, [5])
            np.testing.assert_array_equal(obs, [0.5])
            self.assertEqual(obs.dtype, np.float32)
            obs, reward, terminated, truncated, _ = env.step(1)
            self.assertEqual(corridor.position, 11)
            np.testing.assert_array_equal(obs, np.float32([0.55]))
            self.assertEqual((reward, terminated, truncated), (0.0, False, False))
            env.reset()
            self.assertEqual(corridor.seeds[-1], None, "seed=None reaches the host as None")
            with self.assertRaises(pidail.UnsupportedError):
                env.get_state()
            with self.assertRaises(pidail.UnsupportedError):
                env.render()

    def test_the_whole_pipeline_matches_the_c_example(self):
        env = pidail.Env.from_python(Corridor(), max_episode_steps=100)
        demonstrator = pidail.Policy.from_callable(walk_left, 1, pidail.Discrete(2))
        self.assertEqual(demonstrator.act([0.3]), 0)
        np.testing.assert_array_equal(demonstrator.act_batch(np.zeros((3, 1))), [0, 0, 0])
        demos = pidail.collect(env, demonstrator, 100, seed=0, noise=pidail.Noise("epsilon", epsilon=0.45))
        kept, report = pidail.prune_with_kmeans(demos, kmeans=dict(k=19), method="action_frequency", keep_percent=60)
        quality = report.quality(demos)
        # examples/c/host_environment.c prints these for the same task, demonstrator and seeds.
        self.assertEqual(len(demos), 1832)
        self.assertEqual(report.kept, 1417)
        self.assertEqual((round(quality.precision, 2), round(quality.recall, 2)), (1.0, 1.0))
        for data in (demos, kept):
            policy = pidail.bc(data, epochs=5)
            self.assertEqual(pidail.evaluate(policy, env, 20, seed=0).mean_return, 1.0)
        env.close()

    def test_exceptions_in_step_are_re_raised_by_the_call_that_ran_them(self):
        env = pidail.Env.from_python(Corridor(fail_at_step=3), max_episode_steps=100)
        env.reset(seed=0)
        env.step(0)
        env.step(0)
        with self.assertRaises(RuntimeError) as caught:
            env.step(0)
        self.assertIn("crashed at step 3", str(caught.exception))
        self.assertTrue(any("pidail_env_step" in note for note in caught.exception.__notes__))
        with self.assertRaises(pidail.StateError, msg="the failed step ended the episode"):
            env.step(0)

        crashing = pidail.Env.from_python(Corridor(fail_at_step=50), max_episode_steps=100)
        demonstrator = pidail.Policy.from_callable(walk_left, 1, pidail.Discrete(2))
        with self.assertRaises(RuntimeError) as caught:
            pidail.collect(crashing, demonstrator, 10, noise=dict(kind="epsilon", epsilon=0.9))
        self.assertIn("step 50", str(caught.exception))
        crashing_again = pidail.Env.from_python(Corridor(fail_at_step=25), max_episode_steps=100)
        with self.assertRaises(RuntimeError) as caught:
            pidail.evaluate(demonstrator, crashing_again, 10)
        self.assertIn("step 25", str(caught.exception))

    def test_exceptions_in_reset_and_bad_observations_are_re_raised(self):
        with pidail.Env.from_python(Corridor(fail_on_reset=True), max_episode_steps=10) as env:
            with self.assertRaises(KeyError):
                env.reset(seed=0)
        with pidail.Env.from_python(Corridor(obs_size=2), Corridor.observation_space, max_episode_steps=10) as env:
            with self.assertRaises(ValueError) as caught:
                env.reset(seed=0)
            self.assertIn("expected 1", str(caught.exception))

    def test_exceptions_in_a_host_policy_are_re_raised(self):
        calls = []

        def flaky(obs):
            calls.append(obs.copy())
            if len(calls) == 5:
                raise ZeroDivisionError("the host's agent failed")
            return 1

        policy = pidail.Policy.from_callable(flaky, 4, pidail.Discrete(2))
        with pidail.make("CartPole-v1") as env:
            with self.assertRaises(ZeroDivisionError):
                pidail.collect(env, policy, 2)
            self.assertEqual(calls[0].dtype, np.float32)
            self.assertEqual(calls[0].shape, (4,))
            result = pidail.evaluate(policy, env, 2, seed=0)  # it works again afterwards
            self.assertEqual(result.episodes, 2)
        bad = pidail.Policy.from_callable(lambda obs: 7, 4, pidail.Discrete(2))
        with self.assertRaises(pidail.InvalidArgumentError):
            bad.act(np.zeros(4))
        not_an_index = pidail.Policy.from_callable(lambda obs: 0.5, 4, pidail.Discrete(2))
        with self.assertRaises(pidail.InvalidArgumentError):
            not_an_index.act(np.zeros(4))

    def test_box_actions_reach_the_host_as_arrays(self):
        received = []

        class Drift:
            observation_space = pidail.Box(-10.0, 10.0, (2,))
            action_space = pidail.Box(-1.0, 1.0, (2,))

            def reset(self, seed=None):
                self.x = np.zeros(2)
                return self.x, {}

            def step(self, action):
                received.append(action)
                self.x = self.x + action
                return self.x, -float(np.abs(self.x).sum()), False, False, {}

        with pidail.Env.from_python(Drift(), max_episode_steps=5) as env:
            env.reset(seed=0)
            obs, reward, *_ = env.step([0.25, -0.5])
            np.testing.assert_array_equal(received[0], np.float32([0.25, -0.5]))
            self.assertEqual(received[0].dtype, np.float32)
            np.testing.assert_array_equal(obs, np.float32([0.25, -0.5]))
            self.assertEqual(reward, -0.75)
            policy = pidail.Policy.from_callable(lambda o: -0.5 * o, 2, env.action_space)
            demos = pidail.collect(env, policy, 3, noise=pidail.Noise("gaussian", sigma=0.2))
            self.assertEqual(len(demos), 15)
            self.assertEqual(demos.actions.shape, (15, 2))

    def test_callbacks_live_exactly_as_long_as_the_c_handle(self):
        before = set(env_module.LIVE_CALLBACKS)
        env = pidail.Env.from_python(Corridor(), max_episode_steps=10)
        policy = pidail.Policy.from_callable(walk_left, 1, pidail.Discrete(2))
        self.assertEqual(len(set(env_module.LIVE_CALLBACKS) - before), 2)
        env.close()
        del policy
        gc.collect()
        self.assertEqual(set(env_module.LIVE_CALLBACKS), before)

    def test_a_host_env_dropped_during_training_stays_usable_to_the_library(self):
        env = pidail.Env.from_python(Corridor(), max_episode_steps=100)
        demonstrator = pidail.Policy.from_callable(walk_left, 1, pidail.Discrete(2))
        demos = pidail.collect(env, demonstrator, 5)
        del demonstrator
        policy = pidail.dqfd(env, demos, total_steps=300, pretrain_steps=50, hidden=(16,), seed=1)
        del env
        gc.collect()
        with pidail.Env.from_python(Corridor(), max_episode_steps=100) as again:
            self.assertEqual(pidail.evaluate(policy, again, 2).episodes, 2)

    def test_closing_an_object_a_running_call_uses_raises_instead_of_freeing_it(self):
        # A progress callback closes the training env, then the evaluation env (held only by the
        # def): each close raises StateError, which stops the training, and both envs stay usable.
        for which in ("env", "eval_env"):
            with pidail.make("Pendulum-v1") as env, pidail.make("Pendulum-v1") as eval_env:
                target = env if which == "env" else eval_env

                def close_it(progress):
                    target.close()

                with self.assertRaises(pidail.StateError) as caught:
                    pidail.sac(env, total_steps=300, learning_starts=100, hidden=(8,), eval_env=eval_env,
                               eval_every=100, eval_episodes=1, progress=close_it)
                self.assertIn("in use by a running pidail call", str(caught.exception))
                self.assertFalse(target.closed)
                self.assertEqual(pidail.evaluate(pidail.expert("CartPole-v1"), pidail.make("CartPole-v1"), 1).episodes,
                                 1)
                obs, _ = target.reset(seed=3)
                self.assertEqual(obs.shape, (3,))
            self.assertTrue(target.closed)  # after the call, closing works


if __name__ == "__main__":
    unittest.main()
