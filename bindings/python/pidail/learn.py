"""Learners (behavior cloning, tabular, DQfD, SQIL) and evaluation.

Options are keywords over the library's own defaults (docs/learning.md), so
``bc(demos)`` trains exactly what ``pidail_bc_train(demos, NULL, ...)`` does.
Shared keywords:

- ``hidden=(64, 64)`` and ``activation="tanh" | "relu"``: the network;
- ``eval_env=Env``, ``eval_episodes``, ``eval_every``, ``eval_seed``:
  evaluation during training (reported to progress as "eval_return");
- ``progress=callable``: see :mod:`pidail.progress`.

Unknown keywords are a TypeError naming them.
"""
import ctypes
import dataclasses

from . import _structs as S
from ._call import call, ptr_of
from ._lib import lib
from ._options import EVAL_KEYWORDS, NETWORK_KEYWORDS, integer, make_def, seed as seed_value, set_eval, set_network
from .cluster import Clustering
from .dataset import Dataset
from .env import Env, VecEnv
from .policy import Policy
from .progress import guard_of, hook, install


@dataclasses.dataclass(frozen=True)
class EvalResult:
    """What evaluate() measured: returns over `episodes` seeded episodes."""

    episodes: int
    mean_return: float
    std_return: float
    stderr_return: float
    mean_length: float


def _learner_def(struct_type, init, options, where, network=True, evaluation=True):
    """(def, progress hook, guards of the eval env) with the shared keywords applied."""
    progress_hook = hook(options.pop("progress", None))
    extra = (NETWORK_KEYWORDS if network else ()) + (EVAL_KEYWORDS if evaluation else ())
    value = make_def(struct_type, init, options, where, extra=extra)
    guards = [guard_of(progress_hook)]
    if network:
        set_network(value.network, options.get("hidden"), options.get("activation"))
    if evaluation:
        eval_env = options.get("eval_env")
        set_eval(value.eval, eval_env, options.get("eval_episodes"), options.get("eval_every"), options.get("eval_seed"))
        if eval_env is not None:
            guards += eval_env._guards()
    install(value, progress_hook)
    return value, progress_hook, guards


def bc(dataset, **options):
    """Behavior cloning on `dataset` (the `imitation` library's loss and defaults).

    Options (library defaults): hidden (32, 32), activation "tanh", epochs 10,
    batch_size 32, learning_rate 1e-3, ent_weight 1e-3, l2_weight 0,
    normalize_observations True, seed 0, max_grad_norm 0, the eval_* keywords
    (eval_every counts epochs), progress.
    """
    bc_def, progress_hook, guards = _learner_def(S.BCDef, lib.pidail_bc_def_init, options, "bc")
    out = ctypes.c_void_p()
    call(lib.pidail_bc_train, ptr_of(dataset, Dataset, "dataset"), ctypes.byref(bc_def), ctypes.byref(out), guards=guards)
    del progress_hook
    return Policy(out.value)


def tabular(dataset, states=None, env=None, **options):
    """A tabular policy over a discretisation: the clusters of `states` or a grid (grid_bins > 0).

    Args:
        states: a Clustering fitted to observations like the dataset's (copied
            into the policy), or None with grid_bins > 0.
        env: for Q-learning (q_steps > 0), and for continuous actions' bounds.
        **options: grid_bins (0), learning_rate (0.1), gamma (0.99), epsilon
            (0.1), q_steps (0: tabular BC), seed (0), progress.
    """
    if states is not None and not isinstance(states, Clustering):
        raise TypeError(f"states must be a Clustering or None, not {type(states).__name__}")
    tab_def, progress_hook, guards = _learner_def(
        S.TabularDef, lib.pidail_tabular_def_init, options, "tabular", network=False, evaluation=False
    )
    if env is not None:
        guards += env._guards()
    out = ctypes.c_void_p()
    call(
        lib.pidail_tabular_train,
        ptr_of(dataset, Dataset, "dataset"),
        None if states is None else states._ptr(),
        ctypes.byref(tab_def),
        None if env is None else ptr_of(env, Env, "env"),
        ctypes.byref(out),
        guards=guards,
    )
    del progress_hook
    return Policy(out.value)


def dqfd(env, demos=None, **options):
    """Deep Q-learning from demonstrations; with `demos` None, double DQN.

    `env` is an Env (built-in or host-defined) or a VecEnv. Options (library
    defaults): hidden (256, 256), activation "relu", dueling True, total_steps
    100000, pretrain_steps 10000, batch_size 64, learning_rate 5e-4, gamma
    0.99, n_step 10, margin 0.8, lambda_n 1, lambda_e 1, lambda_l2 1e-5,
    target_update 500, target_tau 1, buffer_size 100000, per_alpha 0.4,
    per_beta0 0.6, per_eps 1e-3, demo_bonus 1, epsilon_start 0.1, epsilon_end
    0.01, epsilon_decay_steps 10000, train_every 1, seed 0, max_grad_norm 10,
    the eval_* keywords (eval_every counts environment steps), progress.
    """
    dq_def, progress_hook, guards = _learner_def(S.DQfDDef, lib.pidail_dqfd_def_init, options, "dqfd")
    train = lib.pidail_dqfd_train_vec if isinstance(env, VecEnv) else lib.pidail_dqfd_train
    out = ctypes.c_void_p()
    call(
        train,
        ptr_of(env, (Env, VecEnv), "env"),
        None if demos is None else ptr_of(demos, Dataset, "demos"),
        ctypes.byref(dq_def),
        ctypes.byref(out),
        guards=guards + env._guards(),
    )
    del progress_hook
    return Policy(out.value)


def sqil(env, demos, **options):
    """SQIL as soft Q-learning (reward 1 for demonstrations, 0 for the agent's own).

    `env` is an Env or a VecEnv. Options (library defaults): hidden (256,
    256), activation "relu", total_steps 100000, batch_size 64, learning_rate
    5e-4, gamma 0.99, temperature 1, target_update 500, target_tau 1,
    buffer_size 100000, train_every 1, seed 0, max_grad_norm 10, the eval_*
    keywords, progress.
    """
    sq_def, progress_hook, guards = _learner_def(S.SQILDef, lib.pidail_sqil_def_init, options, "sqil")
    train = lib.pidail_sqil_train_vec if isinstance(env, VecEnv) else lib.pidail_sqil_train
    out = ctypes.c_void_p()
    call(
        train,
        ptr_of(env, (Env, VecEnv), "env"),
        ptr_of(demos, Dataset, "demos"),
        ctypes.byref(sq_def),
        ctypes.byref(out),
        guards=guards + env._guards(),
    )
    del progress_hook
    return Policy(out.value)


def evaluate(policy, env, episodes, seed=0):
    """Play `episodes` deterministic episodes, episode i from env.reset(seed + i): an EvalResult."""
    out = S.sized(S.EvalResult)
    call(
        lib.pidail_evaluate,
        ptr_of(policy, Policy, "policy"),
        ptr_of(env, Env, "env"),
        integer(episodes, "episodes", ctypes.c_int32),
        seed_value(seed),
        ctypes.byref(out),
        guards=policy._guards() + env._guards(),
    )
    return EvalResult(
        int(out.episodes), float(out.mean_return), float(out.std_return), float(out.stderr_return), float(out.mean_length)
    )
