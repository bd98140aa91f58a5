"""On-policy learners: PPO.

Options are keywords over the library's defaults (stable-baselines3's PPO,
learn.h's ``pidail_ppo_def``), named as :mod:`pidail._options` derives them
from the def's fields: the def's own (``total_steps``, ``n_steps``,
``batch_size``, ``n_epochs``, ``gamma``, ``gae_lambda``, ``clip_range``,
``clip_range_vf``, ``ent_coef``, ``vf_coef``, ``target_kl``,
``log_std_init``, ``normalize_observations``, ``normalize_rewards``,
``clip_observations``, ``clip_rewards``, ``seed``, and the schedules
``learning_rate_schedule`` / ``clip_range_schedule``, ``"constant"`` or
``"linear"``), the optimizer's ``learning_rate`` and ``max_grad_norm``, the
two networks' ``policy_network_hidden`` / ``policy_network_activation`` and
``value_network_hidden`` / ``value_network_activation``, and the evaluation's
``eval_env``, ``eval_episodes``, ``eval_every``, ``eval_seed``.
"""
from ._call import call, ptr_of
from ._cdata import out_handle
from ._lib import lib
from .env import Env, VecEnv
from .learn import _learner_def
from .policy import Policy


def ppo(env, **options):
    """Proximal policy optimisation in `env`, an Env (built-in or host-defined) or a VecEnv.

    Discrete actions: a categorical policy (acting by argmax); continuous: a
    diagonal Gaussian with a state-independent log-std (acting by its mean).
    With a VecEnv every copy acts each step and ``n_steps`` counts per copy.
    Defaults: 2 x 64 tanh actor and critic, learning_rate 3e-4,
    max_grad_norm 0.5, total_steps 100000, n_steps 2048, batch_size 64,
    n_epochs 10, gamma 0.99, gae_lambda 0.95, clip_range 0.2, no value
    clipping, ent_coef 0, vf_coef 0.5, no normalisation, seed 0. ``progress``
    sees stage "ppo" after every rollout's update (metrics "loss",
    "policy_loss", "value_loss", "entropy_loss", "approx_kl",
    "clip_fraction", "train_return", and "eval_return" after an evaluation).
    """
    ppo_def, keep, guards = _learner_def("pidail_ppo_def", options, "ppo")
    train = lib.pidail_ppo_train_vec if isinstance(env, VecEnv) else lib.pidail_ppo_train
    out = out_handle("pidail_policy")
    call(train, ptr_of(env, (Env, VecEnv), "env"), ppo_def, out, guards=guards + env._guards())
    del keep
    return Policy(out[0])
