"""GAIL through the Python binding: CartPole from the expert's demonstrations on a vector env, the
presets and keywords over the library's defaults, progress, determinism, and bad options."""
import unittest

import numpy as np

import pidail


def cartpole_demos(episodes):
    with pidail.make("CartPole-v1") as env:
        return pidail.collect(env, pidail.expert("CartPole-v1"), episodes, seed=500)


# rl-baselines3-zoo's PPO settings for CartPole as the generator.
ZOO = dict(n_steps=32, batch_size=256, gae_lambda=0.8, gamma=0.98, n_epochs=20, learning_rate=1e-3,
           learning_rate_schedule="linear", clip_range_schedule="linear")


class GailTest(unittest.TestCase):
    def test_cartpole_from_the_expert_on_a_vector_env(self):
        demos = cartpole_demos(10)
        with pidail.VecEnv("CartPole-v1", 8) as vec, pidail.make("CartPole-v1") as eval_env:
            reports = []
            policy = pidail.gail(vec, demos, total_steps=30000, seed=2, normalize_input=True, demo_batch_size=256,
                                 eval_env=eval_env, eval_every=10000, eval_episodes=2, progress=reports.append,
                                 **ZOO)
            self.assertEqual(reports[-1].stage, "gail")
            self.assertEqual(reports[-1].done, 30000)
            for name in ("disc_loss", "disc_acc", "disc_acc_expert", "disc_acc_gen", "gen_reward", "train_return"):
                self.assertIn(name, reports[-1].metrics)
            self.assertGreater(reports[-1].metrics["gen_reward"], 0.0)
            self.assertEqual(sum("eval_return" in r.metrics for r in reports), 3)
            self.assertGreater(pidail.evaluate(policy, eval_env, 10, seed=1000).mean_return, 150.0)

    def test_same_seed_same_policy(self):
        demos = cartpole_demos(2)

        def actions(seed):
            with pidail.make("CartPole-v1") as env:
                policy = pidail.gail(env, demos, total_steps=256, n_steps=64, batch_size=32, n_epochs=2, seed=seed,
                                     demo_batch_size=64, network_hidden=(8,), use_next_obs=True, use_done=True,
                                     policy_network_hidden=(16,), value_network_hidden=(16,))
                obs = np.random.default_rng(0).normal(size=(50, 4)).astype(np.float32)
                return policy.act_batch(obs)

        np.testing.assert_array_equal(actions(3), actions(3))

    def test_presets_and_keywords_reach_the_def(self):
        from pidail._options import make_def, read_def

        defaults = read_def(make_def("pidail_gail_def", {}, "gail")[0])
        self.assertEqual(defaults["network_hidden"], (32, 32))
        self.assertEqual(defaults["network_activation"], pidail.Activation.RELU)
        self.assertEqual((defaults["demo_batch_size"], defaults["n_disc_updates_per_round"]), (1024, 2))
        self.assertEqual((defaults["disc_learning_rate"], defaults["learning_rate"]), (1e-3, 3e-4))
        self.assertEqual(defaults["gen_replay_buffer_capacity"], 0)
        self.assertEqual(pidail.GAIL_PRESETS[1], "docs_cartpole")

        def preset(name):
            def init(value, size):
                pidail._lib.lib.pidail_gail_def_preset(value, size, name.encode())

            return read_def(make_def("pidail_gail_def", {"ent_coef": 0.5}, "gail", init)[0])

        docs = preset("docs_cartpole")
        self.assertEqual((docs["batch_size"], docs["learning_rate"], docs["gamma"], docs["n_epochs"]),
                         (64, 4e-4, 0.95, 5))
        self.assertTrue(docs["normalize_input"])
        self.assertEqual((docs["demo_batch_size"], docs["gen_replay_buffer_capacity"]), (1024, 512))
        self.assertEqual(docs["n_disc_updates_per_round"], 8)
        self.assertEqual(docs["ent_coef"], 0.5)  # a keyword over the preset
        self.assertEqual(preset("walker2d")["n_disc_updates_per_round"], 16)

    def test_bad_options(self):
        demos = cartpole_demos(1)
        with pidail.make("CartPole-v1") as env:
            with self.assertRaises(pidail.NotFoundError) as caught:
                pidail.gail(env, demos, preset="humanoid")
            self.assertIn("docs_cartpole", caught.exception.message)
            with self.assertRaises(TypeError):
                pidail.gail(env, demos, preset=3)
            with self.assertRaises(TypeError) as caught:
                pidail.gail(env, demos, hidden=(16,))
            self.assertIn("'hidden'", str(caught.exception))
            with self.assertRaises(pidail.InvalidArgumentError) as caught:
                pidail.gail(env, demos, demo_batch_size=0)
            self.assertIn("def.demo_batch_size is 0", caught.exception.message)
            with self.assertRaises(pidail.InvalidArgumentError) as caught:
                pidail.gail(env, demos, n_steps=0, demo_batch_size=64)
            self.assertIn("def.ppo.n_steps is 0", caught.exception.message)
            with self.assertRaises(TypeError):
                pidail.gail(env, None)
        with pidail.make("Pendulum-v1") as pendulum:
            with self.assertRaises(pidail.ShapeError) as caught:
                pidail.gail(pendulum, demos, demo_batch_size=64)
            self.assertIn("do not match the env's", caught.exception.message)


if __name__ == "__main__":
    unittest.main()
