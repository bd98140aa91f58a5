"""Learners (behavior cloning, tabular, DQfD, SQIL, SAC, continuous SQIL) and evaluation.

Options are keywords over the library's own defaults (docs/learning.md), so
``bc(demos)`` trains exactly what ``pidail_bc_train(demos, NULL, ...)`` does.
Shared keywords:

- ``hidden=(64, 64)`` and ``activation="tanh" | "relu"``: the network;
- ``learning_rate``, ``max_grad_norm``: Adam (the def's ``optimizer`` part);
- ``eval_env=Env``, ``eval_episodes``, ``eval_every``, ``eval_seed``:
  evaluation during training (reported to progress as "eval_return");
- ``progress=callable``: see :mod:`pidail.progress`.

The keywords are the fields of each learner's def, its nested parts' fields
by their own names (see :mod:`pidail._options`). DQfD, SQIL and SAC hold their
shared options in one part, ``off_policy`` (network, optimizer, replay
``buffer_size``/``batch_size``, target network, schedule
``total_steps``/``train_every``, ``gamma``, ``seed``, eval), whose fields are
keywords like the def's own; the target network's are ``target_update`` and
``target_tau``. Continuous SQIL's def holds a whole SAC def as its ``sac``
part, whose fields (its off_policy part's among them) are keywords the same
way. Unknown keywords are a TypeError naming them; the library's
messages name the C field's path (``def.off_policy.replay.batch_size is 1``).
"""
import dataclasses

from ._call import call, guards_of, ptr_of
from ._cdata import out_handle, record, sized
from ._lib import ffi, lib
from ._options import integer, make_def, seed as seed_value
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


def _learner_def(struct, options, where, init=None):
    """(def, objects to keep alive during the call, guards) from the keywords, progress included."""
    progress_hook = hook(options.pop("progress", None))
    value, referenced = make_def(struct, options, where, init)
    install(value, progress_hook)
    return value, (progress_hook, referenced), [guard_of(progress_hook)] + guards_of(referenced)


def bc(dataset, **options):
    """Behavior cloning on `dataset` (the `imitation` library's loss and defaults).

    Options (library defaults): hidden (32, 32), activation "tanh", epochs 10,
    batch_size 32, learning_rate 1e-3 and max_grad_norm 0 (no clipping) of
    the optimizer, ent_weight 1e-3, l2_weight 0, normalize_observations True,
    seed 0, the eval_* keywords (eval_every counts epochs), progress.
    """
    bc_def, keep, guards = _learner_def("pidail_bc_def", options, "bc")
    out = out_handle("pidail_policy")
    call(lib.pidail_bc_train, ptr_of(dataset, Dataset, "dataset"), bc_def, out, guards=guards, uses=keep[1])
    del keep
    return Policy(out[0])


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
    tab_def, keep, guards = _learner_def("pidail_tabular_def", options, "tabular")
    if env is not None:
        guards += env._guards()
    out = out_handle("pidail_policy")
    call(
        lib.pidail_tabular_train,
        ptr_of(dataset, Dataset, "dataset"),
        ffi.NULL if states is None else states._ptr(),
        tab_def,
        ffi.NULL if env is None else ptr_of(env, Env, "env"),
        out,
        guards=guards,
        uses=keep[1],
    )
    del keep
    return Policy(out[0])


def dqfd(env, demos=None, **options):
    """Deep Q-learning from demonstrations; with `demos` None, double DQN.

    `env` is an Env (built-in or host-defined) or a VecEnv. Options (library
    defaults), first those of the def's off_policy part: hidden (256, 256),
    activation "relu", learning_rate 5e-4, max_grad_norm 10, buffer_size
    100000, batch_size 64, target_update 500 (gradient steps), target_tau 1
    (a copy), total_steps 100000, train_every 1, gamma 0.99, seed 0, the
    eval_* keywords (eval_every counts environment steps); then DQfD's own:
    dueling True, pretrain_steps 10000, n_step 10, margin 0.8, lambda_n 1,
    lambda_e 1, lambda_l2 1e-5, per_alpha 0.4, per_beta0 0.6, per_eps 1e-3,
    demo_bonus 1, epsilon_start 0.1, epsilon_end 0.01, epsilon_decay_steps
    10000; and progress.
    """
    dq_def, keep, guards = _learner_def("pidail_dqfd_def", options, "dqfd")
    train = lib.pidail_dqfd_train_vec if isinstance(env, VecEnv) else lib.pidail_dqfd_train
    out = out_handle("pidail_policy")
    call(
        train,
        ptr_of(env, (Env, VecEnv), "env"),
        ffi.NULL if demos is None else ptr_of(demos, Dataset, "demos"),
        dq_def,
        out,
        guards=guards + env._guards(),
        uses=keep[1],
    )
    del keep
    return Policy(out[0])


def sqil(env, demos, **options):
    """SQIL as soft Q-learning (reward 1 for demonstrations, 0 for the agent's own).

    `env` is an Env or a VecEnv. Options (library defaults): the off_policy
    part's, as for :func:`dqfd` (hidden (256, 256), activation "relu",
    learning_rate 5e-4, max_grad_norm 10, buffer_size 100000, batch_size 64,
    half demonstrations and half agent transitions, target_update 500,
    target_tau 1, total_steps 100000, train_every 1, gamma 0.99, seed 0, the
    eval_* keywords); temperature 1; progress.
    """
    sq_def, keep, guards = _learner_def("pidail_sqil_def", options, "sqil")
    train = lib.pidail_sqil_train_vec if isinstance(env, VecEnv) else lib.pidail_sqil_train
    out = out_handle("pidail_policy")
    call(
        train,
        ptr_of(env, (Env, VecEnv), "env"),
        ptr_of(demos, Dataset, "demos"),
        sq_def,
        out,
        guards=guards + env._guards(),
        uses=keep[1],
    )
    del keep
    return Policy(out[0])


def sac(env, **options):
    """Soft Actor-Critic for box actions with finite bounds, with stable-baselines3's defaults.

    `env` is an Env (built-in or host-defined) or a VecEnv. The policy acts
    deterministically: tanh of the Gaussian's mean, on the action bounds.
    Options (library defaults), first those of the off_policy part: hidden
    (256, 256) for the actor and each critic, activation "relu",
    learning_rate 3e-4 (actor, critics and temperature), max_grad_norm 0,
    buffer_size 1000000, batch_size 256, target_update 1 (gradient steps),
    target_tau 0.005, total_steps 100000, train_every 1, gamma 0.99, seed 0,
    the eval_* keywords (eval_every counts environment steps); then SAC's
    own: learning_starts 100 (random actions, no training), gradient_steps
    1, learn_ent_coef True, ent_coef 1 (the temperature, or its start when
    learned), auto_target_entropy True (-dim(A)), target_entropy 0 (used
    when auto_target_entropy is False); and progress (stage "sac", metrics
    "loss", "actor_loss", "ent_coef" and, after an evaluation, "eval_return").
    """
    sac_def, keep, guards = _learner_def("pidail_sac_def", options, "sac")
    train = lib.pidail_sac_train_vec if isinstance(env, VecEnv) else lib.pidail_sac_train
    out = out_handle("pidail_policy")
    call(train, ptr_of(env, (Env, VecEnv), "env"), sac_def, out, guards=guards + env._guards(), uses=keep[1])
    del keep
    return Policy(out[0])


def sqil_sac(env, demos, **options):
    """SQIL for box actions: SAC on batches of demonstrations rewarded 1 and the agent's own transitions rewarded 0.

    The `imitation` library's SQIL with SAC: :func:`sac` except that every
    batch is `demo_fraction` demonstrated transitions, rewarded 1, and the
    rest the agent's own, rewarded 0 whatever the env paid (the env's reward
    is never learned from). `env` is an Env (built-in or host-defined) or a
    VecEnv with box actions of finite bounds; `demos` a Dataset with the
    env's spaces and continuous actions inside its bounds (not empty). The
    policy acts deterministically. Options (library defaults): the fields of
    the def's ``sac`` part, SAC's with SAC's defaults, as for :func:`sac`
    (hidden (256, 256), learning_rate 3e-4, buffer_size 1000000, batch_size
    256, target_tau 0.005, total_steps 100000, learning_starts 100, ent_coef
    1, the eval_* keywords, ...); demo_fraction 0.5 (the share of every batch
    drawn from the demonstrations, strictly between 0 and 1); and progress
    (stage "sqil_sac", SAC's metrics). The library's messages name the
    ``sac`` part's fields by their path: ``def.sac.off_policy.replay.batch_size``.
    """
    sq_def, keep, guards = _learner_def("pidail_sqil_sac_def", options, "sqil_sac")
    train = lib.pidail_sqil_sac_train_vec if isinstance(env, VecEnv) else lib.pidail_sqil_sac_train
    out = out_handle("pidail_policy")
    call(
        train,
        ptr_of(env, (Env, VecEnv), "env"),
        ptr_of(demos, Dataset, "demos"),
        sq_def,
        out,
        guards=guards + env._guards(),
        uses=keep[1],
    )
    del keep
    return Policy(out[0])


def evaluate(policy, env, episodes, seed=0):
    """Play `episodes` deterministic episodes, episode i from env.reset(seed + i): an EvalResult."""
    out = sized("pidail_eval_result")
    call(
        lib.pidail_evaluate,
        ptr_of(policy, Policy, "policy"),
        ptr_of(env, Env, "env"),
        integer(episodes, "episodes", "int32_t"),
        seed_value(seed),
        out,
        guards=policy._guards() + env._guards(),
    )
    return record(EvalResult, out)
