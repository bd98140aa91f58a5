"""On-policy learners: PPO, and GAIL with a PPO generator.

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

GAIL's keywords are PPO's (the generator's, from its embedded
``pidail_ppo_def``) plus the discriminator's: ``network_hidden`` and
``network_activation`` (its hidden layers), ``use_next_obs``, ``use_done``,
``normalize_input``, ``disc_learning_rate``, ``disc_max_grad_norm``,
``demo_batch_size``, ``n_disc_updates_per_round`` and
``gen_replay_buffer_capacity``.
"""
from ._call import call, ptr_of
from ._cdata import out_handle, text
from ._lib import lib
from .env import Env, VecEnv
from .dataset import Dataset
from .learn import _learner_def
from .policy import Policy

#: The names :func:`gail` takes as ``preset`` (learn.h's pidail_gail_def_preset()).
GAIL_PRESETS = ("default", "docs_cartpole", "hopper", "walker2d", "halfcheetah", "ant")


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
    call(train, ptr_of(env, (Env, VecEnv), "env"), ppo_def, out, guards=guards + env._guards(), uses=keep[1])
    del keep
    return Policy(out[0])


def gail(env, demos, preset=None, **options):
    """GAIL (the `imitation` library's algorithm) in `env`, an Env or a VecEnv, imitating the Dataset `demos`.

    Rounds of one PPO rollout whose rewards are the discriminator's
    softplus(logit), then ``n_disc_updates_per_round`` discriminator updates
    on ``demo_batch_size`` demonstrated transitions against as many from the
    newest ``gen_replay_buffer_capacity`` generator transitions, then PPO's
    update, until ``total_steps``. Keywords are written over `preset` (one of
    :data:`GAIL_PRESETS`, e.g. "docs_cartpole"; None: the defaults, imitation's
    AdversarialTrainer on SB3's PPO: 2 x 32 ReLU discriminator, Adam 1e-3,
    demo_batch_size 1024, 2 updates a round, a replay of one rollout).
    ``progress`` sees stage "gail" after every round (metrics "disc_loss",
    "disc_acc", "disc_acc_expert", "disc_acc_gen", "gen_reward",
    "policy_loss", "value_loss", "entropy_loss", "approx_kl",
    "train_return", and "eval_return" after an evaluation on the env's true
    reward). Returns the generator's deterministic Policy.
    """
    init = None
    if preset is not None:
        if not isinstance(preset, str):
            raise TypeError(f"preset must be a str or None, not {type(preset).__name__}")
        name = text(preset, "preset")

        def init(value, size):
            call(lib.pidail_gail_def_preset, value, size, name)

    gail_def, keep, guards = _learner_def("pidail_gail_def", options, "gail", init)
    train = lib.pidail_gail_train_vec if isinstance(env, VecEnv) else lib.pidail_gail_train
    out = out_handle("pidail_policy")
    call(
        train,
        ptr_of(env, (Env, VecEnv), "env"),
        ptr_of(demos, Dataset, "demos"),
        gail_def,
        out,
        guards=guards + env._guards(),
        uses=keep[1],
    )
    del keep
    return Policy(out[0])
