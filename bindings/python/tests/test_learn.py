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
        self.assertIn("def.optimizer.learning_rate is -1", caught.exception.message)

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
            with self.assertRaises(pidail.InvalidArgumentError) as caught:
                pidail.dqfd(env, self.demos, batch_size=1)
            self.assertIn("def.off_policy.replay.batch_size is 1", caught.exception.message)
            with self.assertRaises(pidail.InvalidArgumentError) as caught:
                pidail.dqfd(env, self.demos, total_steps=10, eval_env=env)
            self.assertIn("def.off_policy.eval.env", caught.exception.message)

    def test_the_off_policy_part_takes_the_known_keywords(self):
        from pidail._options import make_def, read_def

        for struct, where in (("pidail_dqfd_def", "dqfd"), ("pidail_sqil_def", "sqil")):
            with self.subTest(struct=struct):
                defaults = read_def(make_def(struct, {}, where)[0])
                # The library's defaults (learn.h), read through the 0.1 keywords.
                self.assertEqual(defaults["hidden"], (256, 256))
                self.assertEqual(defaults["learning_rate"], 5e-4)
                self.assertEqual(defaults["max_grad_norm"], 10.0)
                self.assertEqual((defaults["buffer_size"], defaults["batch_size"]), (100000, 64))
                self.assertEqual((defaults["target_update"], defaults["target_tau"]), (500, 1.0))
                self.assertEqual((defaults["total_steps"], defaults["train_every"]), (100000, 1))
                self.assertEqual((defaults["gamma"], defaults["seed"]), (0.99, 0))
                self.assertIn("eval_every", defaults)
                options = dict(hidden=(16,), learning_rate=1e-3, max_grad_norm=5.0, buffer_size=5000, batch_size=32,
                               target_update=100, target_tau=0.5, total_steps=2000, train_every=4, gamma=0.9, seed=7,
                               eval_episodes=3, eval_seed=11)
                value, _ = make_def(struct, options, where)
                part = value.off_policy
                self.assertEqual((part.network.n_hidden, part.network.hidden[0]), (1, 16))
                self.assertEqual((part.optimizer.learning_rate, part.optimizer.max_grad_norm), (1e-3, 5.0))
                self.assertEqual((part.replay.buffer_size, part.replay.batch_size), (5000, 32))
                self.assertEqual((part.target.update_every, part.target.tau), (100, 0.5))
                self.assertEqual((part.schedule.total_steps, part.schedule.train_every), (2000, 4))
                self.assertEqual((part.gamma, part.seed, part.eval.episodes, part.eval.seed), (0.9, 7, 3, 11))
                # The part, or one of its parts, can also be given whole, with the C field names.
                value, _ = make_def(struct, dict(off_policy=dict(target=dict(update_every=50), gamma=0.5)), where)
                self.assertEqual((value.off_policy.target.update_every, value.off_policy.gamma), (50, 0.5))
                self.assertEqual(value.off_policy.target.tau, 1.0)
                for c_name in ("update_every", "tau", "off_policy_seed"):
                    with self.assertRaises(TypeError) as caught:
                        make_def(struct, {c_name: 1}, where)
                    self.assertIn(repr(c_name), str(caught.exception))
                    self.assertIn("target_update", str(caught.exception))

    def test_sac_takes_the_off_policy_keywords_and_its_own(self):
        from pidail._options import make_def, read_def

        defaults = read_def(make_def("pidail_sac_def", {}, "sac")[0])
        # SB3's SAC defaults, as the library fills them.
        self.assertEqual((defaults["hidden"], int(defaults["activation"])), ((256, 256), 1))  # ReLU
        self.assertEqual((defaults["learning_rate"], defaults["max_grad_norm"]), (3e-4, 0.0))
        self.assertEqual((defaults["buffer_size"], defaults["batch_size"]), (1000000, 256))
        self.assertEqual((defaults["target_update"], defaults["target_tau"]), (1, 0.005))
        self.assertEqual((defaults["total_steps"], defaults["train_every"], defaults["gamma"]), (100000, 1, 0.99))
        self.assertEqual((defaults["learning_starts"], defaults["gradient_steps"]), (100, 1))
        self.assertEqual((defaults["learn_ent_coef"], defaults["ent_coef"]), (True, 1.0))
        self.assertEqual((defaults["auto_target_entropy"], defaults["target_entropy"]), (True, 0.0))
        value, _ = make_def("pidail_sac_def", dict(ent_coef=0.2, learn_ent_coef=False, target_tau=0.01,
                                                   gradient_steps=4, auto_target_entropy=False,
                                                   target_entropy=-3.0), "sac")
        self.assertEqual((value.ent_coef, value.learn_ent_coef, value.off_policy.target.tau), (0.2, False, 0.01))
        self.assertEqual((value.gradient_steps, value.auto_target_entropy, value.target_entropy), (4, False, -3.0))

    def test_bc_reads_the_optimizer_keywords(self):
        from pidail._options import make_def, read_def

        value, _ = make_def("pidail_bc_def", dict(learning_rate=3e-4, max_grad_norm=1.0), "bc")
        self.assertEqual((value.optimizer.learning_rate, value.optimizer.max_grad_norm), (3e-4, 1.0))
        defaults = read_def(make_def("pidail_bc_def", {}, "bc")[0])
        self.assertEqual((defaults["learning_rate"], defaults["max_grad_norm"]), (1e-3, 0.0))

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


class Reach:
    """A point on [-1, 1] from -0.5 moves by the action (a box of [-0.5, 0.5]); the reward is minus
    its distance to 0.5. Only the time limit ends an episode (tests/capi/test_sac.c's task)."""

    observation_space = pidail.Box(-1.0, 1.0, (1,))
    action_space = pidail.Box(-0.5, 0.5, (1,))

    def reset(self, seed=None, options=None):
        self.x = -0.5
        return np.array([self.x], np.float32), {}

    def step(self, action):
        self.x = float(np.clip(self.x + float(action[0]), -1.0, 1.0))
        return np.array([self.x], np.float32), -abs(self.x - 0.5), False, False, {}


class SacTest(unittest.TestCase):
    def test_sac_learns_pendulum_in_a_short_run(self):
        with pidail.make("Pendulum-v1") as env, pidail.make("Pendulum-v1") as eval_env:
            seen = []
            policy = pidail.sac(env, total_steps=4000, hidden=(32, 32), learning_rate=1e-3, seed=0,
                                eval_env=eval_env, eval_every=2000, eval_episodes=2, progress=seen.append)
            score = pidail.evaluate(policy, eval_env, 10, seed=1000).mean_return
        self.assertGreater(score, -600.0)  # random play: about -1200
        self.assertEqual({p.stage for p in seen}, {"sac"})
        self.assertEqual(list(seen[0].metrics)[:3], ["loss", "actor_loss", "ent_coef"])
        self.assertEqual(sum("eval_return" in p.metrics for p in seen), 2)
        self.assertLess(seen[-1].metrics["ent_coef"], 1.0)
        self.assertEqual(policy.action_space, pidail.Box([-2.0], [2.0]))

    def test_actions_stay_in_the_bounds_and_survive_files(self):
        with pidail.make("Pendulum-v1") as env:
            policy = pidail.sac(env, total_steps=300, learning_starts=50, batch_size=32, hidden=(16,), seed=4)
            again = pidail.sac(env, total_steps=300, learning_starts=50, batch_size=32, hidden=(16,), seed=4)
        obs = np.random.default_rng(0).uniform(-8, 8, size=(50, 3)).astype(np.float32)
        actions = policy.act_batch(obs)
        self.assertEqual(actions.shape, (50, 1))
        self.assertTrue(np.all((actions >= -2.0) & (actions <= 2.0)))
        np.testing.assert_array_equal(again.act_batch(obs), actions)  # the same seed, the same policy
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "sac.npz")
            policy.save(path)
            np.testing.assert_array_equal(pidail.Policy.load(path).act_batch(obs), actions)
            with np.load(path) as z:
                self.assertEqual((int(z["policy_format_version"]), int(z["action_squash"])), (2, 1))

    def test_vector_envs_and_host_envs(self):
        with pidail.VecEnv("LunarLander-v3", 2, continuous=True) as vec:
            policy = pidail.sac(vec, total_steps=200, batch_size=32, hidden=(8,))
        self.assertEqual(policy.observation_dim, 8)
        with pidail.Env.from_python(Reach(), max_episode_steps=10) as host:
            policy = pidail.sac(host, total_steps=2000, batch_size=64, hidden=(32, 32), learning_rate=1e-3, seed=7)
        # Left of the goal it moves right, right of it left, within the host's bounds.
        self.assertGreater(policy.act([-0.6])[0], 0.25)
        self.assertLess(policy.act([0.95])[0], -0.2)
        self.assertTrue(np.all(np.abs(policy.act_batch(np.linspace(-1, 1, 21)[:, None])) <= 0.5))

    def test_bad_options_are_named(self):
        with pidail.make("Pendulum-v1") as env, pidail.make("CartPole-v1") as cartpole:
            for options, message in ((dict(learning_starts=-1), "def.learning_starts is -1"),
                                     (dict(gradient_steps=0), "def.gradient_steps is 0"),
                                     (dict(ent_coef=0.0), "def.ent_coef is 0"),
                                     (dict(target_entropy=float("nan")), "def.target_entropy is nan"),
                                     (dict(batch_size=1), "def.off_policy.replay.batch_size is 1"),
                                     (dict(target_tau=1.5), "def.off_policy.target.tau is 1.5")):
                with self.subTest(options=options), self.assertRaises(pidail.InvalidArgumentError) as caught:
                    pidail.sac(env, **options)
                self.assertIn(message, caught.exception.message)
            with self.assertRaises(TypeError) as caught:
                pidail.sac(env, temperature=1.0)  # SQIL's option
            self.assertIn("'temperature'", str(caught.exception))
            with self.assertRaises(pidail.ShapeError) as caught:
                pidail.sac(cartpole)
            self.assertIn("SAC needs box actions", caught.exception.message)
            with self.assertRaises(pidail.CancelledError):
                pidail.sac(env, total_steps=500, progress=lambda p: True)


class SqilSacTest(unittest.TestCase):
    """Continuous SQIL from a quickly trained SAC policy's Pendulum demonstrations, with small budgets."""

    @classmethod
    def setUpClass(cls):
        with pidail.make("Pendulum-v1") as env:
            demonstrator = pidail.sac(env, total_steps=1000, hidden=(32,), seed=0)
            cls.demos = pidail.collect(env, demonstrator, 2, seed=0)

    @staticmethod
    def small(**options):
        return dict(dict(total_steps=800, learning_starts=200, hidden=(32, 32), batch_size=64, seed=3), **options)

    def test_the_sac_part_takes_sac_s_keywords_beside_demo_fraction(self):
        from pidail._options import make_def, read_def

        defaults = read_def(make_def("pidail_sqil_sac_def", {}, "sqil_sac")[0])
        sac_defaults = read_def(make_def("pidail_sac_def", {}, "sac")[0])
        self.assertEqual(defaults.pop("demo_fraction"), 0.5)  # imitation's
        self.assertEqual(defaults, sac_defaults)  # the sac part's fields, by SAC's keywords and defaults
        value, _ = make_def("pidail_sqil_sac_def", dict(hidden=(16,), target_tau=0.01, ent_coef=0.2, seed=5,
                                                        demo_fraction=0.25), "sqil_sac")
        self.assertEqual((value.sac.off_policy.network.n_hidden, value.sac.off_policy.network.hidden[0]), (1, 16))
        self.assertEqual((value.sac.off_policy.target.tau, value.sac.ent_coef), (0.01, 0.2))
        self.assertEqual((value.sac.off_policy.seed, value.demo_fraction), (5, 0.25))
        self.assertEqual(value.sac.struct_size, pidail._lib.ffi.sizeof("pidail_sac_def"))  # filled by _init
        value, _ = make_def("pidail_sqil_sac_def", dict(sac=dict(learning_starts=7)), "sqil_sac")
        self.assertEqual(value.sac.learning_starts, 7)

    def test_same_seed_same_actions_within_the_bounds(self):
        with pidail.make("Pendulum-v1") as env:
            seen = []
            policy = pidail.sqil_sac(env, self.demos, progress=seen.append, **self.small())
            again = pidail.sqil_sac(env, self.demos, **self.small())
            other = pidail.sqil_sac(env, self.demos, **self.small(demo_fraction=0.25))
        self.assertEqual({p.stage for p in seen}, {"sqil_sac"})
        self.assertEqual(list(seen[0].metrics)[:3], ["loss", "actor_loss", "ent_coef"])
        obs = np.random.default_rng(0).uniform(-1, 1, size=(50, 3)).astype(np.float32)
        actions = policy.act_batch(obs)
        self.assertEqual(actions.shape, (50, 1))
        self.assertTrue(np.all((actions >= -2.0) & (actions <= 2.0)))
        np.testing.assert_array_equal(again.act_batch(obs), actions)
        self.assertFalse(np.array_equal(other.act_batch(obs), actions))
        self.assertEqual(policy.action_space, pidail.Box([-2.0], [2.0]))

    def test_vector_envs(self):
        with pidail.VecEnv("Pendulum-v1", 2) as vec:
            policy = pidail.sqil_sac(vec, self.demos, total_steps=200, batch_size=32, hidden=(8,))
        self.assertEqual(policy.observation_dim, 3)

    def test_bad_options_and_inputs_are_named(self):
        with pidail.make("Pendulum-v1") as env, pidail.make("CartPole-v1") as cartpole:
            for options, message in ((dict(demo_fraction=0.0), "def.demo_fraction is 0"),
                                     (dict(demo_fraction=1.0), "def.demo_fraction is 1"),
                                     (dict(demo_fraction=float("nan")), "def.demo_fraction is nan"),
                                     (dict(learning_starts=-1), "def.sac.learning_starts is -1"),
                                     (dict(batch_size=1), "def.sac.off_policy.replay.batch_size is 1")):
                with self.subTest(options=options), self.assertRaises(pidail.InvalidArgumentError) as caught:
                    pidail.sqil_sac(env, self.demos, **options)
                self.assertIn(message, caught.exception.message)
            with self.assertRaises(TypeError) as caught:
                pidail.sqil_sac(env, self.demos, temperature=1.0)  # discrete SQIL's option
            self.assertIn("'temperature'", str(caught.exception))
            with self.assertRaises(TypeError):
                pidail.sqil_sac(env, None)
            with self.assertRaises(pidail.ShapeError):
                pidail.sqil_sac(cartpole, self.demos)
            with self.assertRaises(pidail.CancelledError):
                pidail.sqil_sac(env, self.demos, progress=lambda p: True, **self.small())

    def test_progress_lends_the_evaluated_policy_which_outlives_the_call(self):
        kept, others = [], []

        def keep(p):
            if "eval_return" in p.metrics:
                self.assertIsInstance(p.policy, pidail.Policy)
                kept.append((p.done, p.policy))
            else:
                others.append(p.policy)

        with pidail.make("Pendulum-v1") as env, pidail.make("Pendulum-v1") as eval_env:
            policy = pidail.sqil_sac(env, self.demos, eval_env=eval_env, eval_every=400, eval_episodes=1,
                                     progress=keep, **self.small())
            gc.collect()
            self.assertEqual([done for done, _ in kept], [400, 800])
            self.assertTrue(others and all(p is None for p in others))
            obs = np.random.default_rng(1).uniform(-1, 1, size=(20, 3)).astype(np.float32)
            first, last = kept[0][1], kept[-1][1]
            # Each kept policy still acts after training, as the policy evaluated then did.
            self.assertTrue(np.all(np.abs(first.act_batch(obs)) <= 2.0))
            self.assertEqual(pidail.evaluate(first, eval_env, 1).episodes, 1)
            np.testing.assert_array_equal(last.act_batch(obs), policy.act_batch(obs))
            del policy
            gc.collect()
            with tempfile.TemporaryDirectory() as d:
                path = os.path.join(d, "checkpoint.npz")
                first.save(path)
                np.testing.assert_array_equal(pidail.Policy.load(path).act_batch(obs), first.act_batch(obs))
        # Records made by hand need no policy.
        self.assertIsNone(pidail.Progress("sqil_sac", 1, 2, {}).policy)


if __name__ == "__main__":
    unittest.main()
