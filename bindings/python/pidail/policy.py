"""Policies: built-in experts, trained networks and tables, and host policies from Python callables."""
import os

import numpy as np

from . import _arrays
from . import spaces
from ._arrays import pointer
from ._call import Guard, Handle, call, wraps_handle
from ._cdata import callback, out_handle, sized, text
from ._enums import Status
from ._lib import ffi, lib
from ._options import integer
from .env import DESTROY, _discrete_action, format_options, register, unregister


class _HostPolicy:
    """The act callback of a host policy, and the Guard its exceptions go to."""

    def __init__(self, fn, obs_dim, action_space):
        self.fn = fn
        self.obs_dim = obs_dim
        self.action_space = action_space
        self.action_len = spaces.flat_size(action_space)
        self.guard = Guard()
        # Should the callback fail outside its own handler, C sees an error status.
        self.c_act = callback("pidail_policy_callbacks", "act", self._act, Status.ERROR)

    def _act(self, user_data, obs, action_out):
        try:
            observation = np.frombuffer(ffi.buffer(obs, 4 * self.obs_dim), np.float32).copy()
            action = self.fn(observation)
            if isinstance(self.action_space, spaces.Discrete):
                action_out[0] = float(_discrete_action(action))
            else:
                values = np.ascontiguousarray(action, dtype=np.float32).reshape(-1)
                if values.size != self.action_len:
                    raise ValueError(f"the host policy returned {values.size} action values, expected {self.action_len}")
                ffi.memmove(action_out, values, 4 * self.action_len)
            return Status.OK
        except BaseException as exc:  # noqa: BLE001 - re-raised by the call that ran the callback
            self.guard.record(exc)
            return Status.ERROR


@wraps_handle("pidail_policy")
class Policy:
    """Whatever acts: maps an observation to an action.

    Discrete policies act with ints; box policies with float32 arrays.
    """

    def __init__(self, ptr, host=None):
        self._handle = Handle(ptr, lib.pidail_policy_free)
        self._host = host
        self.observation_dim = int(lib.pidail_policy_observation_dim(ptr))
        space = sized("pidail_space")
        call(lib.pidail_policy_action_space, ptr, space)
        self.action_space = spaces.from_c(space)
        self._action_len = spaces.flat_size(self.action_space)

    @classmethod
    def from_callable(cls, fn, observation_dim, action_space):
        """A policy whose actions come from ``fn(observation) -> action``.

        `fn` receives a float32 array of `observation_dim` values and returns an
        int (Discrete `action_space`) or an array of the Box's size. An
        exception it raises is re-raised by the pidail call that asked for the
        action. It cannot be saved (it lives in Python).
        """
        if not callable(fn):
            raise TypeError(f"fn must be callable, not {type(fn).__name__}")
        act_c, keep = spaces.to_c(action_space, "action_space")
        obs_dim = integer(observation_dim, "observation_dim", "int32_t")
        host = _HostPolicy(fn, obs_dim, spaces.from_c(act_c))
        callbacks = sized("pidail_policy_callbacks")
        callbacks.obs_dim = obs_dim
        callbacks.action_space = act_c[0]
        callbacks.act = host.c_act
        callbacks.destroy = DESTROY
        callbacks.user_data = register(host)
        out = out_handle("pidail_policy")
        try:
            call(lib.pidail_policy_create_custom, callbacks, out)
        except BaseException:
            unregister(callbacks.user_data)  # destroy is not called on failure
            raise
        del keep
        return cls(out[0], host)

    @classmethod
    def load(cls, path):
        """A policy saved with :meth:`save`; a missing file raises MissingFileError."""
        out = out_handle("pidail_policy")
        call(lib.pidail_policy_load, os.fsencode(os.fspath(path)), out, opens_file=True)
        return cls(out[0])

    def _ptr(self):
        return self._handle.ptr

    def _guards(self):
        return [self._host.guard] if self._host is not None else []

    @property
    def is_discrete(self):
        return isinstance(self.action_space, spaces.Discrete)

    def act(self, obs):
        """The action for one observation: an int (discrete) or a float32 array (box)."""
        values = _arrays.vector(obs, np.float32, self.observation_dim, "obs")
        action = np.empty(self._action_len, dtype=np.float32)
        call(
            lib.pidail_policy_act,
            self._ptr(),
            pointer(values),
            values.size,
            pointer(action),
            action.size,
            guards=self._guards(),
        )
        if self.is_discrete:
            return int(action[0])
        return action.reshape(self.action_space.shape)

    def act_batch(self, obs):
        """Actions for a (rows, observation_dim) matrix (any layout, no copy for float32):
        (rows,) int32 indices or (rows, action_dim) float32."""
        view, keep = _arrays.matrix(obs, "obs")
        actions = np.empty((view.rows, self._action_len), dtype=np.float32)
        call(
            lib.pidail_policy_act_batch,
            self._ptr(),
            view,
            pointer(actions),
            actions.size,
            guards=self._guards(),
        )
        del keep
        if self.is_discrete:
            return actions[:, 0].astype(np.int32)
        return actions

    def __call__(self, obs):
        return self.act(obs)

    def save(self, path):
        """Write a trained policy (network or table) as an .npz, atomically.

        Built-in experts and host policies raise :class:`pidail.UnsupportedError`.
        """
        call(lib.pidail_policy_save, self._ptr(), os.fsencode(os.fspath(path)))

    def __repr__(self):
        return f"<pidail.Policy: {self.observation_dim} observation values -> {self.action_space}>"


def expert(env_id, **options):
    """The built-in expert of an environment, its options as keywords.

    "CartPole-v1"; "LunarLander-v3" (continuous=True for the continuous lander, trained=True as
    well for its SAC policy); the robots "HopperODE-v0", "Walker2dODE-v0", "HalfCheetahODE-v0",
    "AntODE-v0", with checkpoint=STEPS for a policy saved partway through their training
    (docs/experts.md): ``pidail.expert("HopperODE-v0", checkpoint=50000)``.
    """
    out = out_handle("pidail_policy")
    call(lib.pidail_expert_make, text(env_id, "env_id"), text(format_options(options)), out)
    return Policy(out[0])
