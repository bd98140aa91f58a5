"""PPO through the Python binding: learning on a vector env, a host env with continuous actions,
the keywords over the library's defaults, progress and evaluation, and bad options."""
import unittest

import numpy as np

import pidail


class PpoTest(unittest.TestCase):
    def test_cartpole_with_the_zoo_settings_on_a_vector_env(self):
        with pidail.VecEnv("CartPole-v1", 8) as vec, pidail.make("CartPole-v1") as eval_env:
            reports = []
            policy = pidail.ppo(vec, total_steps=30000, n_steps=32, batch_size=256, gae_lambda=0.8, gamma=0.98,
                                n_epochs=20, learning_rate=1e-3, learning_rate_schedule="linear",
                                clip_range_schedule="linear", seed=2, eval_env=eval_env, eval_every=10000,
                                eval_episodes=2, progress=reports.append)
            self.assertEqual(reports[-1].stage, "ppo")
            self.assertEqual(reports[-1].done, 30000)
            self.assertIn("approx_kl", reports[-1].metrics)
            self.assertEqual(sum("eval_return" in r.metrics for r in reports), 3)
            self.assertGreater(pidail.evaluate(policy, eval_env, 10, seed=1000).mean_return, 150.0)

    def test_same_seed_same_policy(self):
        def weights(seed):
            with pidail.make("Pendulum-v1") as env:
                policy = pidail.ppo(env, total_steps=512, n_steps=128, batch_size=32, n_epochs=2, seed=seed,
                                    normalize_observations=True, normalize_rewards=True,
                                    policy_network_hidden=(16,), value_network_hidden=(16,),
                                    value_network_activation="relu")
                obs = np.array([[0.5, -0.5, 1.0], [1.0, 0.0, -2.0]], np.float32)
                return policy.act_batch(obs)

        np.testing.assert_array_equal(weights(3), weights(3))
        self.assertFalse(np.array_equal(weights(3), weights(4)))

    def test_keywords_reach_the_def(self):
        from pidail._options import make_def, read_def

        defaults = read_def(make_def("pidail_ppo_def", {}, "ppo")[0])
        self.assertEqual(defaults["policy_network_hidden"], (64, 64))
        self.assertEqual(defaults["value_network_hidden"], (64, 64))
        self.assertEqual((defaults["n_steps"], defaults["batch_size"], defaults["n_epochs"]), (2048, 64, 10))
        self.assertEqual((defaults["learning_rate"], defaults["max_grad_norm"]), (3e-4, 0.5))
        self.assertEqual(defaults["learning_rate_schedule"], pidail.ScheduleShape.CONSTANT)
        changed = read_def(make_def("pidail_ppo_def", {"clip_range_schedule": "linear", "ent_coef": 0.01}, "ppo")[0])
        self.assertEqual(changed["clip_range_schedule"], pidail.ScheduleShape.LINEAR)
        self.assertEqual(changed["ent_coef"], 0.01)

    def test_bad_options(self):
        with pidail.make("CartPole-v1") as env:
            with self.assertRaises(TypeError) as caught:
                pidail.ppo(env, hidden=(16,))
            self.assertIn("'hidden'", str(caught.exception))
            with self.assertRaises(pidail.InvalidArgumentError) as caught:
                pidail.ppo(env, n_steps=0)
            self.assertIn("def.n_steps is 0", caught.exception.message)
            with self.assertRaises(pidail.InvalidArgumentError) as caught:
                pidail.ppo(env, gae_lambda=2.0)
            self.assertIn("def.gae_lambda is 2", caught.exception.message)
            with self.assertRaises(pidail.InvalidArgumentError) as caught:
                pidail.ppo(env, total_steps=10, eval_env=env)
            self.assertIn("def.eval.env is the training env", caught.exception.message)
            with self.assertRaises(pidail.InvalidArgumentError):
                pidail.ppo(env, learning_rate_schedule="cosine")
            with self.assertRaises(TypeError):
                pidail.ppo(pidail.Dataset(4, actions=2))


if __name__ == "__main__":
    unittest.main()
