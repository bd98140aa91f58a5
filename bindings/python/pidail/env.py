"""Environments with Gymnasium's method names and return tuples.

``Env("CartPole-v1")`` (or :func:`make`) wraps a built-in environment;
``Env.from_python(obj)`` wraps any Python object with Gymnasium-style
``reset(seed=...)`` and ``step(action)`` so that pidail's collect, evaluate
and learners can drive it. ``VecEnv`` steps n copies of a built-in one.

An exception raised inside a host environment's reset or step is stored, the
callback tells the library it failed, and the exception is raised again from
the pidail call that ran it (``env.step``, ``pidail.collect``,
``pidail.evaluate``, ...): nothing raised in a callback is lost.
"""
import ctypes
import itertools
import operator

import numpy as np

from . import _arrays
from . import _structs as S
from . import spaces
from ._call import Guard, Handle, call
from ._lib import lib
from ._options import integer, seed as seed_value
from .enums import Status
from .errors import InvalidArgumentError, StateError, UnsupportedError

#: reset() without reseeding (PIDAIL_SEED_NONE).
SEED_NONE = 2**64 - 1


def format_options(options):
    """Keyword options as the C API's "key=value key=value" text (bools as 1/0)."""
    parts = []
    for key, value in options.items():
        if isinstance(value, (bool, np.bool_)):
            value = int(value)
        parts.append(f"{key}={value}")
    return " ".join(parts) if parts else None


def reset_seed(seed):
    """A reset seed for C: PIDAIL_SEED_NONE for None."""
    if seed is None:
        return SEED_NONE
    value = seed_value(seed)
    if value == SEED_NONE:
        raise InvalidArgumentError.here(f"seed={seed} is reserved for 'no seed'; pass seed=None")
    return value


def _no_reset_options(options):
    if options:
        raise UnsupportedError.here(f"reset(options={options!r}): pidail environments take no reset options")


# Host environments and policies whose C handle is alive, by the key passed as user_data. The
# library calls DESTROY when it really frees the handle (which may be after the Python wrapper is
# gone, when another handle depends on it), so the callbacks stay valid exactly as long as needed.
LIVE_CALLBACKS = {}
_keys = itertools.count(1)  # next() on a count is atomic under the GIL: keys are unique across threads


def register(context):
    """Keep `context` alive until the library's destroy callback; returns its user_data key."""
    key = next(_keys)
    LIVE_CALLBACKS[key] = context
    return key


def _destroy(user_data):
    LIVE_CALLBACKS.pop(user_data, None)


DESTROY = S.DestroyFn(_destroy)


class _HostEnv:
    """The callbacks of a host-defined environment, and the Guard their exceptions go to."""

    def __init__(self, obj, obs_dim, action_space):
        self.obj = obj
        self.obs_dim = obs_dim
        self.action_space = action_space
        self.guard = Guard()
        self.c_reset = S.EnvResetFn(self._reset)
        self.c_step = S.EnvStepFn(self._step)

    def _write_obs(self, obs, out):
        array = np.asarray(obs, dtype=np.float32).reshape(-1)
        if array.size != self.obs_dim:
            raise ValueError(f"the host environment returned {array.size} observation values, expected {self.obs_dim}")
        ctypes.memmove(out, array.ctypes.data, 4 * self.obs_dim)

    def _reset(self, user_data, seed, obs_out):
        try:
            result = self.obj.reset(seed=None if seed == SEED_NONE else int(seed))
            self._write_obs(result[0] if isinstance(result, tuple) else result, obs_out)
            return Status.OK
        except BaseException as exc:  # noqa: BLE001 - re-raised by the call that ran the callback
            self.guard.record(exc)
            return Status.ERROR

    def _step(self, user_data, action, obs_out, result):
        try:
            values = (ctypes.c_float * spaces.flat_size(self.action_space)).from_address(action)
            if isinstance(self.action_space, spaces.Discrete):
                act = int(values[0])
            else:
                act = np.array(values, dtype=np.float32).reshape(self.action_space.shape)
            obs, reward, terminated, truncated = tuple(self.obj.step(act))[:4]
            self._write_obs(obs, obs_out)
            out = result.contents
            out.reward = float(reward)
            out.terminated = bool(terminated)
            out.truncated = bool(truncated)
            return Status.OK
        except BaseException as exc:  # noqa: BLE001
            self.guard.record(exc)
            return Status.ERROR


def _read_space(getter, ptr):
    """A space described by `getter` (an env's or a vector env's observation or action space)."""
    out = S.sized(S.Space)
    call(getter, ptr, ctypes.byref(out))
    return spaces.from_c(out)


class Env:
    """A pidail environment with Gymnasium's interface.

    ``Env(id, **options)``: a built-in environment ("CartPole-v1",
    "LunarLander-v3"); options are the C API's (``max_episode_steps=200``,
    ``continuous=True``, ``enable_wind=True``, ...). ``render_width`` and
    ``render_height`` (default 600 x 400) set the size :meth:`render` draws.
    """

    metadata = {"render_modes": ["rgb_array"]}
    render_mode = "rgb_array"

    def __init__(self, id, render_width=600, render_height=400, **options):
        out = ctypes.c_void_p()
        text = format_options(options)
        call(lib.pidail_env_make, id.encode(), None if text is None else text.encode(), ctypes.byref(out))
        self._setup(out.value, id, None)
        self.render_width = render_width
        self.render_height = render_height
        self.options = dict(options)

    @classmethod
    def from_python(cls, obj, observation_space=None, action_space=None, max_episode_steps=None):
        """Wrap a Python environment with Gymnasium's reset/step so pidail can run it.

        Args:
            obj: has ``reset(seed=None) -> (obs, info)`` and
                ``step(action) -> (obs, reward, terminated, truncated, info)``;
                discrete actions arrive as ints, box actions as float32 arrays.
            observation_space: a Box (default: ``obj.observation_space``).
            action_space: a Box or Discrete (default: ``obj.action_space``).
            max_episode_steps: the time limit pidail enforces (default:
                ``obj.spec.max_episode_steps`` when present, else none; collect
                and evaluate need one).
        """
        observation_space = observation_space if observation_space is not None else obj.observation_space
        action_space = action_space if action_space is not None else obj.action_space
        if max_episode_steps is None:
            spec = getattr(obj, "spec", None)
            max_episode_steps = getattr(spec, "max_episode_steps", None) or 0
        obs_c, keep_obs = spaces.to_c(observation_space, "observation_space")
        act_c, keep_act = spaces.to_c(action_space, "action_space")
        host = _HostEnv(obj, int(obs_c.dim), spaces.from_c(act_c))
        callbacks = S.sized(S.EnvCallbacks)
        callbacks.observation_space = obs_c
        callbacks.action_space = act_c
        callbacks.max_episode_steps = integer(max_episode_steps, "max_episode_steps", ctypes.c_int32)
        callbacks.reset = host.c_reset
        callbacks.step = host.c_step
        callbacks.destroy = DESTROY
        key = register(host)
        callbacks.user_data = key
        out = ctypes.c_void_p()
        try:
            call(lib.pidail_env_create_custom, ctypes.byref(callbacks), ctypes.byref(out))
        except BaseException:
            LIVE_CALLBACKS.pop(key, None)  # destroy is not called on failure
            raise
        del keep_obs, keep_act
        self = cls.__new__(cls)
        self._setup(out.value, getattr(getattr(obj, "spec", None), "id", None) or type(obj).__name__, host)
        self.render_width, self.render_height = 600, 400
        self.options = {}
        return self

    def _setup(self, ptr, id, host):
        self._handle = Handle(ptr, lib.pidail_env_free)
        self._host = host
        self.id = id
        self.observation_space = self._space(lib.pidail_env_observation_space)
        self.action_space = self._space(lib.pidail_env_action_space)
        self._obs_dim = spaces.flat_size(self.observation_space)
        self._action_len = spaces.flat_size(self.action_space)

    def _space(self, getter):
        return _read_space(getter, self._ptr())

    def _ptr(self):
        if self._handle.closed:
            raise StateError.here(f"the environment {self.id} is closed")
        return self._handle.ptr

    def _guards(self):
        return [self._host.guard] if self._host is not None else []

    @property
    def unwrapped(self):
        return self

    @property
    def is_host_defined(self):
        return self._host is not None

    def reset(self, seed=None, options=None):
        """Start an episode: (observation float32 array, info dict).

        A seed gives Gymnasium's initial state for that seed; None continues
        the environment's random stream (never seeded: as seed 0).
        """
        _no_reset_options(options)
        obs = np.empty(self._obs_dim, dtype=np.float32)
        call(lib.pidail_env_reset, self._ptr(), reset_seed(seed), obs.ctypes.data, obs.size, guards=self._guards())
        return obs, {}

    def step(self, action):
        """One step: (observation, reward float, terminated bool, truncated bool, info dict)."""
        obs = np.empty(self._obs_dim, dtype=np.float32)
        result = S.sized(S.StepResult)
        if isinstance(self.action_space, spaces.Discrete):
            index = _discrete_action(action)
            call(
                lib.pidail_env_step_discrete,
                self._ptr(),
                index,
                obs.ctypes.data,
                obs.size,
                ctypes.byref(result),
                guards=self._guards(),
            )
        else:
            values = _arrays.vector(action, np.float32, self._action_len, "action")
            call(
                lib.pidail_env_step,
                self._ptr(),
                values.ctypes.data,
                values.size,
                obs.ctypes.data,
                obs.size,
                ctypes.byref(result),
                guards=self._guards(),
            )
        return obs, float(result.reward), bool(result.terminated), bool(result.truncated), {}

    def render(self):
        """The current state as Gymnasium's rgb_array shows it: uint8 (render_height, render_width, 3)."""
        width = integer(self.render_width, "render_width", ctypes.c_int32)
        height = integer(self.render_height, "render_height", ctypes.c_int32)
        if width < 1 or height < 1:
            raise InvalidArgumentError.here(f"render size {width} x {height} must be positive")
        rgb = np.empty((height, width, 3), dtype=np.uint8)
        call(lib.pidail_env_render, self._ptr(), rgb.ctypes.data, rgb.size, width, height)
        return rgb

    def get_state(self):
        """The whole dynamic state as a float64 array (see docs/environments.md)."""
        length = ctypes.c_size_t()
        call(lib.pidail_env_get_state, self._ptr(), None, 0, ctypes.byref(length))
        state = np.empty(length.value, dtype=np.float64)
        call(lib.pidail_env_get_state, self._ptr(), state.ctypes.data, state.size, ctypes.byref(length))
        return state[: length.value]

    def set_state(self, state):
        """Restore a state from get_state() of an environment with the same id and options."""
        values = _arrays.contiguous(state, np.float64, "state").reshape(-1)
        call(lib.pidail_env_set_state, self._ptr(), values.ctypes.data, values.size)

    def close(self):
        """Release the environment; calling it again does nothing."""
        self._handle.close()

    @property
    def closed(self):
        return self._handle.closed

    def __enter__(self):
        return self

    def __exit__(self, *exc_info):
        self.close()
        return False

    def __repr__(self):
        state = " (closed)" if self.closed else ""
        return f"<pidail.Env {self.id}{state}: obs {self.observation_space}, actions {self.action_space}>"


def _discrete_action(action):
    """An int32 action index from an int, a numpy integer, or a one-element integer array."""
    array = np.asarray(action)
    if isinstance(action, (bool, np.bool_)) or array.dtype.kind not in "iu" or array.size != 1:
        raise InvalidArgumentError.here(f"action={action!r} must be an integer index")
    return integer(operator.index(array.reshape(())[()]), "action", ctypes.c_int32)


def make(id, **options):
    """Gymnasium-style constructor: ``pidail.make("CartPole-v1", max_episode_steps=200)``."""
    return Env(id, **options)


class VecEnv:
    """`num_envs` copies of a built-in environment, stepped together, resetting themselves.

    Gymnasium's vector interface with "next step" autoreset: a copy whose
    episode ended on the previous step returns its first observation with
    reward 0 and both flags False, ignoring its action.
    """

    def __init__(self, id, num_envs, threads=0, **options):
        text = format_options(options)
        encoded = None if text is None else text.encode()
        out = ctypes.c_void_p()
        call(
            lib.pidail_vec_env_make,
            id.encode(),
            encoded,
            integer(num_envs, "num_envs", ctypes.c_int32),
            integer(threads, "threads", ctypes.c_int32),
            ctypes.byref(out),
        )
        self._handle = Handle(out.value, lib.pidail_vec_env_free)
        self.id = id
        self.num_envs = int(lib.pidail_vec_env_size(self._ptr()))
        self.single_observation_space = self._space(lib.pidail_vec_env_observation_space)
        self.single_action_space = self._space(lib.pidail_vec_env_action_space)
        self._obs_dim = spaces.flat_size(self.single_observation_space)
        self._action_len = spaces.flat_size(self.single_action_space)

    def _space(self, getter):
        return _read_space(getter, self._ptr())

    def _ptr(self):
        if self._handle.closed:
            raise StateError.here(f"the vector environment {self.id} is closed")
        return self._handle.ptr

    def _guards(self):
        return []

    def reset(self, seed=None, options=None):
        """Reset every copy (copy i with seed + i): (observations (num_envs, obs_dim), info dict)."""
        _no_reset_options(options)
        obs = np.empty((self.num_envs, self._obs_dim), dtype=np.float32)
        call(lib.pidail_vec_env_reset, self._ptr(), reset_seed(seed), obs.ctypes.data, obs.size)
        return obs, {}

    def step(self, actions):
        """Step every copy: (obs (n, dim) float32, rewards (n,) float64, terminated (n,) bool, truncated (n,) bool, info)."""
        n = self.num_envs
        if isinstance(self.single_action_space, spaces.Discrete):
            indices = _arrays.integers(actions, np.int64, "actions").reshape(-1)
            flat = indices.astype(np.float32)
        else:
            flat = _arrays.contiguous(actions, np.float32, "actions").reshape(-1)
        if flat.size != n * self._action_len:
            raise InvalidArgumentError.here(
                f"actions has {flat.size} values, expected {n} actions of {self._action_len} value(s)"
            )
        obs = np.empty((n, self._obs_dim), dtype=np.float32)
        rewards = np.empty(n, dtype=np.float64)
        terminated = np.empty(n, dtype=np.bool_)
        truncated = np.empty(n, dtype=np.bool_)
        call(
            lib.pidail_vec_env_step,
            self._ptr(),
            flat.ctypes.data,
            flat.size,
            obs.ctypes.data,
            obs.size,
            rewards.ctypes.data,
            terminated.ctypes.data,
            truncated.ctypes.data,
            n,
        )
        return obs, rewards, terminated, truncated, {}

    def close(self):
        """Release the copies; calling it again does nothing."""
        self._handle.close()

    @property
    def closed(self):
        return self._handle.closed

    def __enter__(self):
        return self

    def __exit__(self, *exc_info):
        self.close()
        return False

    def __repr__(self):
        return f"<pidail.VecEnv {self.id} x {self.num_envs}>"
