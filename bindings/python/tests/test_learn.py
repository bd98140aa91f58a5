"""Demonstrators, learners and evaluation: real scores, options over the library's defaults, lifetimes."""
import gc
import os
import tempfile
import unittest

import numpy as np

import pidail


class DemoTest(unittest.TestCase):
    def test_the_expert_balances_to_the_limit(self):
        with pidail.make("CartPole-v1") as env:
            expert = pidail.expert("CartPole-v1")
            self.assertEqual(expert.observation_dim, 4)
            self.assertEqual(expert.action_space, pidail.Discrete(2))
            result = pidail.evaluate(expert, env, 10, seed=1000)
        self.assertIsInstance(result, pidail.EvalResult)
        self.assertEqual(result.episodes, 10)
        self.assertEqual(result.mean_return, 500.0)
        self.assertEqual(result.stderr_return, 0.0)
        self.assertEqual(result.mean_length, 500.0)
        with self.assertRaises(pidail.NotFoundError):
            pidail.expert("Nope-v0")

    def test_collect_marks_the_noisy_steps(self):
        with pidail.make("CartPole-v1") as env:
            expert = pidail.expert("CartPole-v1")
            clean = pidail.collect(env, expert, 3, seed=7)
            noisy = pidail.collect(env, expert, 3, seed=7, noise=pidail.Noise("epsilon", epsilon=0.5, seed=1),
                                   demonstrator_id=2)
        self.assertEqual(len(clean), 1500)
        self.assertFalse(clean.deviated.any())
        self.assertTrue(clean.truncated[-1])
        self.assertGreater(noisy.deviated.mean(), 0.1)
        np.testing.assert_array_equal(noisy.demonstrator, 2)
        # Where the noise did not act, the action is the expert's own.
        agree = expert.act_batch(noisy.obs) == noisy.actions
        np.testing.assert_array_equal(agree, ~noisy.deviated)

    def test_noise_options_fill_over_the_library_defaults(self):
        noise = pidail.Noise("indecisive", epsilon=0.8)
        values = noise.as_dict()
        self.assertEqual(values["kind"], pidail.NoiseKind.INDECISIVE)
        self.assertEqual(values["epsilon"], 0.8)
        self.assertEqual(values["regions"], 20)  # the library's default, not restated here
        self.assertEqual(values["region_fraction"], 0.5)
        with self.assertRaises(TypeError) as caught:
            pidail.Noise("epsilon", epsilom=0.1)
        self.assertIn("'epsilom'", str(caught.exception))
        with pidail.make("CartPole-v1") as env, self.assertRaises(pidail.InvalidArgumentError) as caught:
            pidail.collect(env, pidail.expert("CartPole-v1"), 1, noise=pidail.Noise("epsilon", epsilon=2.0))
        self.assertIn("epsilon", caught.exception.message)


class BehaviorCloningTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.env = pidail.make("CartPole-v1")
        cls.demos = pidail.collect(cls.env, pidail.expert("CartPole-v1"), 10, seed=0)

    @classmethod
    def tearDownClass(cls):
        cls.env.close()

    def test_a_clone_of_the_expert_scores_the_limit(self):
        policy = pidail.bc(self.demos, epochs=8)
        self.assertEqual(pidail.evaluate(policy, self.env, 20, seed=1000).mean_return, 500.0)

    def test_same_seed_same_policy_and_options_change_it(self):
        obs = self.demos.obs[:500]
        a = pidail.bc(self.demos, epochs=1, seed=3).act_batch(obs)
        b = pidail.bc(self.demos, epochs=1, seed=3).act_batch(obs)
        np.testing.assert_array_equal(a, b)
        relu = pidail.bc(self.demos, epochs=1, seed=3, hidden=(8,), activation="relu", batch_size=64)
        self.assertEqual(relu.observation_dim, 4)
        with self.assertRaises(pidail.InvalidArgumentError):
            pidail.bc(self.demos, hidden=(8,) * 9)
        with self.assertRaises(pidail.InvalidArgumentError):
            pidail.bc(self.demos, activation="sigmoid")
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            pidail.bc(self.demos, learning_rate=-1.0)
        self.assertIn("learning_rate", caught.exception.message)

    def test_progress_with_evaluation(self):
        records = []
        with pidail.make("CartPole-v1") as eval_env:
            pidail.bc(self.demos, epochs=3, eval_env=eval_env, eval_episodes=2, eval_every=1, progress=records.append)
        self.assertEqual([r.done for r in records], [1, 2, 3])
        self.assertTrue(all(r.stage == "bc" and r.total == 3 for r in records))
        self.assertIn("loss", records[0].metrics)
        self.assertIn("eval_return", records[-1].metrics)
        with self.assertRaises(pidail.CancelledError):
            pidail.bc(self.demos, epochs=5, progress=lambda p: p.done >= 2)

        def interrupt(p):
            raise KeyboardInterrupt

        with self.assertRaises(KeyboardInterrupt):
            pidail.bc(self.demos, epochs=5, progress=interrupt)

    def test_save_load_and_batch_layouts(self):
        policy = pidail.bc(self.demos, epochs=2)
        obs = self.demos.obs[:300]
        expected = policy.act_batch(obs)
        self.assertEqual(expected.dtype, np.int32)
        np.testing.assert_array_equal(policy.act_batch(np.asfortranarray(obs)), expected)
        np.testing.assert_array_equal(policy.act_batch(obs.astype(np.float64)), expected)
        self.assertEqual([policy.act(o) for o in obs[:20]], expected[:20].tolist())
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "policy.npz")
            policy.save(path)
            loaded = pidail.Policy.load(path)
            np.testing.assert_array_equal(loaded.act_batch(obs), expected)
            with np.load(path) as npz:
                self.assertTrue(npz.files)
        with self.assertRaises(pidail.ShapeError):
            policy.act(np.zeros(3))

    def test_tabular_learners(self):
        states = pidail.kmeans(self.demos.obs, k=200, standardize=True, seed=0)
        policy = pidail.tabular(self.demos, states)
        del states
        gc.collect()
        self.assertGreater(pidail.evaluate(policy, self.env, 10, seed=0).mean_return, 100.0)
        grid = pidail.tabular(self.demos, grid_bins=6, q_steps=2000, env=self.env, seed=1)
        self.assertEqual(pidail.evaluate(grid, self.env, 3).episodes, 3)
        with self.assertRaises(TypeError):
            pidail.tabular(self.demos, grid_bins=6, hidden=(4,))


class ValueLearningTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with pidail.make("CartPole-v1") as env:
            cls.demos = pidail.collect(env, pidail.expert("CartPole-v1"), 5, seed=0)

    def test_dqfd_learns_from_the_demonstrations(self):
        with pidail.make("CartPole-v1") as env:
            policy = pidail.dqfd(env, self.demos, total_steps=1000, pretrain_steps=2000, hidden=(64, 64), seed=0)
            self.assertGreater(pidail.evaluate(policy, env, 10, seed=1000).mean_return, 400.0)

    def test_sqil_learns_from_the_demonstrations(self):
        with pidail.make("CartPole-v1") as env:
            policy = pidail.sqil(env, self.demos, total_steps=5000, hidden=(64, 64), seed=0)
            self.assertGreater(pidail.evaluate(policy, env, 10, seed=1000).mean_return, 400.0)

    def test_vector_environments_and_double_dqn(self):
        with pidail.VecEnv("CartPole-v1", 4) as vec, pidail.make("CartPole-v1") as eval_env:
            stages = []
            dq = pidail.dqfd(vec, self.demos, total_steps=500, pretrain_steps=100, hidden=(32,),
                             eval_env=eval_env, eval_every=250, eval_episodes=1, progress=lambda p: stages.append(p))
            self.assertTrue(any("eval_return" in p.metrics for p in stages))
            self.assertEqual(stages[-1].stage, "dqfd")
            sq = pidail.sqil(vec, self.demos, total_steps=500, hidden=(32,))
            dqn = pidail.dqfd(eval_env, None, total_steps=300, epsilon_start=1.0, hidden=(16,))
            for policy in (dq, sq, dqn):
                self.assertEqual(pidail.evaluate(policy, eval_env, 1).episodes, 1)

    def test_deleting_the_env_before_its_policy_is_safe(self):
        env = pidail.make("CartPole-v1")
        eval_env = pidail.make("CartPole-v1")
        policy = pidail.dqfd(env, self.demos, total_steps=300, pretrain_steps=50, hidden=(16,), eval_env=eval_env,
                             eval_every=100, eval_episodes=1)
        demos = self.demos.copy()
        policy2 = pidail.sqil(env, demos, total_steps=300, hidden=(16,))
        del env, eval_env, demos
        gc.collect()
        obs = np.zeros(4, np.float32)
        self.assertIn(policy.act(obs), (0, 1))
        self.assertIn(policy2.act(obs), (0, 1))
        with pidail.make("CartPole-v1") as fresh:
            self.assertEqual(pidail.evaluate(policy, fresh, 2).episodes, 2)

    def test_options_are_checked(self):
        with pidail.make("CartPole-v1") as env:
            with self.assertRaises(TypeError) as caught:
                pidail.dqfd(env, self.demos, total_step=10)
            self.assertIn("'total_step'", str(caught.exception))
            with self.assertRaises(TypeError):
                pidail.sqil(env, self.demos, margin=0.5)  # a DQfD option
            with self.assertRaises(pidail.InvalidArgumentError):
                pidail.dqfd(env, self.demos, batch_size=1)
            with self.assertRaises(pidail.InvalidArgumentError) as caught:
                pidail.dqfd(env, self.demos, total_steps=10, eval_env=env)
            self.assertIn("eval", caught.exception.message)

    def test_objects_of_the_wrong_kind_never_reach_c(self):
        with pidail.VecEnv("CartPole-v1", 2) as vec, pidail.make("CartPole-v1") as env:
            expert = pidail.expert("CartPole-v1")
            with self.assertRaises(TypeError) as caught:
                pidail.evaluate(expert, vec, 1)
            self.assertIn("Env", str(caught.exception))
            with self.assertRaises(TypeError):
                pidail.collect(vec, expert, 1)
            with self.assertRaises(TypeError):
                pidail.collect(env, self.demos, 1)
            with self.assertRaises(TypeError):
                pidail.bc(self.demos, epochs=1, eval_env=vec)
            with self.assertRaises(TypeError):
                pidail.bc(self.demos.obs)


if __name__ == "__main__":
    unittest.main()
