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
import itertools
import operator

import numpy as np

from . import _arrays
from . import spaces
from ._arrays import pointer
from ._call import Guard, Handle, call, wraps_handle
from ._cdata import address, callback, out_handle, sized, string, text
from ._enums import Status
from ._lib import ffi, lib
from ._options import integer, seed as seed_value
from .errors import InvalidArgumentError, StateError, UnsupportedError

#: reset() without reseeding (PIDAIL_SEED_NONE).
SEED_NONE = lib.PIDAIL_SEED_NONE


def format_options(options):
    """Keyword options as the C API's "key=value key=value" text (bools as 1/0).

    A value whose text holds a separator (space, comma, '=') would smuggle
    in another option, so it is an InvalidArgumentError naming the key.
    """
    parts = []
    for key, value in options.items():
        if isinstance(value, (bool, np.bool_)):
            value = int(value)
        text = str(value)
        if not text or any(c in text for c in " \t\n\r\f\v,=") or "\0" in text:
            raise InvalidArgumentError(
                Status.EINVAL, f"option {key}={text!r}: a value must be one word, without spaces, commas or '='"
            )
        parts.append(f"{key}={text}")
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
    """Keep `context` alive until the library's destroy callback; returns its user_data (the key as a pointer)."""
    key = next(_keys)
    LIVE_CALLBACKS[key] = context
    return ffi.cast("void *", key)


def unregister(user_data):
    """Forget the context of `user_data`: the library's destroy callback, and the cleanup after a failed create."""
    LIVE_CALLBACKS.pop(address(user_data), None)


# Host environments and host policies share it: the two structs' destroy fields have one type.
DESTROY = callback("pidail_env_callbacks", "destroy", unregister)


class _HostEnv:
    """The callbacks of a host-defined environment, and the Guard their exceptions go to."""

    def __init__(self, obj, obs_dim, action_space):
        self.obj = obj
        self.obs_dim = obs_dim
        self.action_space = action_space
        self.guard = Guard()
        # Should a callback fail outside its own handler, C sees an error status.
        self.c_reset = callback("pidail_env_callbacks", "reset", self._reset, Status.ERROR)
        self.c_step = callback("pidail_env_callbacks", "step", self._step, Status.ERROR)

    def _write_obs(self, obs, out):
        array = np.ascontiguousarray(obs, dtype=np.float32).reshape(-1)
        if array.size != self.obs_dim:
            raise ValueError(f"the host environment returned {array.size} observation values, expected {self.obs_dim}")
        ffi.memmove(out, array, 4 * self.obs_dim)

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
            if isinstance(self.action_space, spaces.Discrete):
                act = int(action[0])
            else:
                values = ffi.buffer(action, 4 * spaces.flat_size(self.action_space))
                act = np.frombuffer(values, np.float32).reshape(self.action_space.shape).copy()
            obs, reward, terminated, truncated = tuple(self.obj.step(act))[:4]
            self._write_obs(obs, obs_out)
            result.reward = float(reward)
            result.terminated = bool(terminated)
            result.truncated = bool(truncated)
            return Status.OK
        except BaseException as exc:  # noqa: BLE001
            self.guard.record(exc)
            return Status.ERROR


def _read_space(getter, ptr):
    """A space described by `getter` (an env's or a vector env's observation or action space)."""
    out = sized("pidail_space")
    call(getter, ptr, out)
    return spaces.from_c(out)


@wraps_handle("pidail_env")
class Env:
    """A pidail environment with Gymnasium's interface.

    ``Env(id, **options)``: a built-in environment ("CartPole-v1",
    "LunarLander-v3", and the legged robots on ODE "HopperODE-v0",
    "Walker2dODE-v0", "HalfCheetahODE-v0", "AntODE-v0"); options are the C
    API's (``max_episode_steps=200``, ``continuous=True``,
    ``terminate_when_unhealthy=False``, ...). ``render_width`` and
    ``render_height`` (default 600 x 400) set the size :meth:`render` draws.
    :meth:`info` is Gymnasium's info dict of the last reset or step.
    """

    metadata = {"render_modes": ["rgb_array"]}
    render_mode = "rgb_array"

    def __init__(self, id, render_width=600, render_height=400, **options):
        out = out_handle("pidail_env")
        call(lib.pidail_env_make, text(id, "id"), text(format_options(options)), out)
        self._setup(out[0], id, None)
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
        callbacks = sized("pidail_env_callbacks")
        callbacks.observation_space = obs_c[0]
        callbacks.action_space = act_c[0]
        callbacks.max_episode_steps = integer(max_episode_steps, "max_episode_steps", "int32_t")
        callbacks.reset = host.c_reset
        callbacks.step = host.c_step
        callbacks.destroy = DESTROY
        callbacks.user_data = register(host)
        out = out_handle("pidail_env")
        try:
            call(lib.pidail_env_create_custom, callbacks, out)
        except BaseException:
            unregister(callbacks.user_data)  # destroy is not called on failure
            raise
        del keep_obs, keep_act
        self = cls.__new__(cls)
        self._setup(out[0], getattr(getattr(obj, "spec", None), "id", None) or type(obj).__name__, host)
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
        self._info_names = self._read_info_names()

    def _space(self, getter):
        return _read_space(getter, self._ptr())

    def _read_info_names(self):
        """The names of the info values, once: the strings live as long as the C environment."""
        count = ffi.new("size_t *")
        call(lib.pidail_env_info_names, self._ptr(), ffi.NULL, 0, count)
        if count[0] == 0:
            return ()
        names = ffi.new("const char *[]", count[0])
        call(lib.pidail_env_info_names, self._ptr(), names, count[0], count)
        return tuple(string(names[i]) for i in range(count[0]))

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
    def info_names(self):
        """The names :meth:`info` reports, in the library's order (a tuple; empty when there are none)."""
        return self._info_names

    @property
    def is_host_defined(self):
        return self._host is not None

    def reset(self, seed=None, options=None):
        """Start an episode: (observation float32 array, info dict).

        A seed gives Gymnasium's initial state for that seed; None continues
        the environment's random stream (never seeded: as seed 0). The info
        dict is :meth:`info` (empty for environments that report none).
        """
        _no_reset_options(options)
        obs = np.empty(self._obs_dim, dtype=np.float32)
        call(lib.pidail_env_reset, self._ptr(), reset_seed(seed), pointer(obs), obs.size, guards=self._guards())
        return obs, self.info() if self._info_names else {}

    def step(self, action):
        """One step: (observation, reward float, terminated bool, truncated bool, info dict).

        The info dict is :meth:`info` (empty for environments that report none).
        """
        obs = np.empty(self._obs_dim, dtype=np.float32)
        result = sized("pidail_step_result")
        if isinstance(self.action_space, spaces.Discrete):
            index = _discrete_action(action)
            call(
                lib.pidail_env_step_discrete,
                self._ptr(),
                index,
                pointer(obs),
                obs.size,
                result,
                guards=self._guards(),
            )
        else:
            values = _arrays.vector(action, np.float32, self._action_len, "action")
            call(
                lib.pidail_env_step,
                self._ptr(),
                pointer(values),
                values.size,
                pointer(obs),
                obs.size,
                result,
                guards=self._guards(),
            )
        info = self.info() if self._info_names else {}
        return obs, float(result.reward), bool(result.terminated), bool(result.truncated), info

    def info(self):
        """Gymnasium's info dict of the last reset or step: ``{name: float}``.

        The legged robots report their reward terms (``reward_forward``,
        ``reward_ctrl``, ``reward_survive``, Ant's ``reward_contact``; a step's
        reward is their sum) and positions and velocities (``x_position``,
        ``x_velocity``, ...); a reset reports the positions and 0 for the
        step-only values. CartPole, LunarLander and host environments report
        nothing: ``{}``. Keys are in :attr:`info_names`' order.
        """
        names = self._info_names
        if not names:
            self._ptr()  # a closed environment is still an error
            return {}
        values = np.empty(len(names), dtype=np.float64)
        count = ffi.new("size_t *")
        call(lib.pidail_env_info, self._ptr(), pointer(values), values.size, count)
        return dict(zip(names, values[: count[0]].tolist()))

    def render(self):
        """The current state as Gymnasium's rgb_array shows it: uint8 (render_height, render_width, 3)."""
        width = integer(self.render_width, "render_width", "int32_t")
        height = integer(self.render_height, "render_height", "int32_t")
        if width < 1 or height < 1:
            raise InvalidArgumentError.here(f"render size {width} x {height} must be positive")
        rgb = np.empty((height, width, 3), dtype=np.uint8)
        call(lib.pidail_env_render, self._ptr(), pointer(rgb), rgb.size, width, height)
        return rgb

    def get_state(self):
        """The whole dynamic state as a float64 array (see docs/environments.md)."""
        length = ffi.new("size_t *")
        call(lib.pidail_env_get_state, self._ptr(), ffi.NULL, 0, length)
        state = np.empty(length[0], dtype=np.float64)
        call(lib.pidail_env_get_state, self._ptr(), pointer(state), state.size, length)
        return state[: length[0]]

    def set_state(self, state):
        """Restore a state from get_state() of an environment with the same id and options."""
        values = _arrays.contiguous(state, np.float64, "state").reshape(-1)
        call(lib.pidail_env_set_state, self._ptr(), pointer(values), values.size)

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
    return integer(operator.index(array.reshape(())[()]), "action", "int32_t")


def make(id, **options):
    """Gymnasium-style constructor: ``pidail.make("CartPole-v1", max_episode_steps=200)``."""
    return Env(id, **options)


@wraps_handle("pidail_vec_env")
class VecEnv:
    """`num_envs` copies of a built-in environment, stepped together, resetting themselves.

    Gymnasium's vector interface with "next step" autoreset: a copy whose
    episode ended on the previous step returns its first observation with
    reward 0 and both flags False, ignoring its action.
    """

    def __init__(self, id, num_envs, threads=0, **options):
        out = out_handle("pidail_vec_env")
        call(
            lib.pidail_vec_env_make,
            text(id, "id"),
            text(format_options(options)),
            integer(num_envs, "num_envs", "int32_t"),
            integer(threads, "threads", "int32_t"),
            out,
        )
        self._handle = Handle(out[0], lib.pidail_vec_env_free)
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
        call(lib.pidail_vec_env_reset, self._ptr(), reset_seed(seed), pointer(obs), obs.size)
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
            pointer(flat),
            flat.size,
            pointer(obs),
            obs.size,
            pointer(rewards),
            pointer(terminated.view(np.uint8)),  # the C flags are 0/1 bytes: numpy's bool layout
            pointer(truncated.view(np.uint8)),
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
