"""Demonstration datasets: episodes of transitions, read as numpy arrays without copies.

Reading: ``ds.obs``, ``ds.actions``, ... (and :meth:`Dataset.to_dict`) are
read-only numpy arrays on the library's own memory; no copy is made. Each
array keeps the library's storage alive by itself, so it stays valid after the
Dataset object is deleted.

Changing: :meth:`Dataset.add_episode` and :meth:`Dataset.append` may move the
library's columns, which would leave those arrays pointing at freed memory.
The binding prevents that: when arrays of the current contents are still
alive, a change first moves the Dataset onto a fresh copy of its contents and
changes that, while the arrays keep the old storage. So arrays taken before a
change are snapshots of the contents at the time they were taken — they never
dangle and never change under you — and arrays taken after it show the new
contents. The copy happens only when such arrays are alive; drop them before
adding many episodes to avoid it.
"""
import os
import weakref

import numpy as np

from . import _arrays
from ._arrays import pointer
from ._call import Handle, call, ptr_of, wraps_handle
from ._cdata import out_handle, sized
from ._enums import ActionKind
from ._lib import ffi, lib
from ._options import boolean, integer, make_def
from .errors import InvalidArgumentError, ShapeError


def _path(path):
    return os.fsencode(os.fspath(path))


@wraps_handle("pidail_dataset")
class Dataset:
    """Transitions (s, a, r, s', terminated, truncated) grouped into episodes.

    ``Dataset(obs_dim, discrete=True, actions=n)`` makes an empty dataset with
    observations of `obs_dim` floats and `n` discrete actions, or with
    ``discrete=False``, continuous actions of `n` floats. Datasets also come
    from :func:`pidail.collect`, :meth:`load`, :meth:`select` and pruning.
    """

    def __init__(self, obs_dim, discrete=True, actions=None):
        if actions is None:
            raise TypeError("Dataset() needs actions=: the number of discrete actions, or the continuous action length")
        kind = ActionKind.DISCRETE if discrete else ActionKind.CONTINUOUS
        out = out_handle("pidail_dataset")
        call(
            lib.pidail_dataset_create,
            out,
            integer(obs_dim, "obs_dim", "int32_t"),
            int(kind),
            integer(actions, "actions", "int32_t"),
        )
        self._adopt(out[0])

    @classmethod
    def discrete(cls, obs_dim, action_count):
        """An empty dataset with `action_count` discrete actions."""
        return cls(obs_dim, discrete=True, actions=action_count)

    @classmethod
    def continuous(cls, obs_dim, action_dim):
        """An empty dataset with continuous actions of `action_dim` floats."""
        return cls(obs_dim, discrete=False, actions=action_dim)

    @classmethod
    def _from_handle(cls, ptr):
        self = cls.__new__(cls)
        self._adopt(ptr)
        return self

    def _adopt(self, ptr):
        self._handle = Handle(ptr, lib.pidail_dataset_free)
        # Owner objects of arrays exported from this handle; see the module's docstring.
        self._exports = weakref.WeakSet()

    def _ptr(self):
        return self._handle.ptr

    # ------------------------------------------------------------------ reading

    def _view(self):
        """The library's pidail_dataset_view of the current contents (borrowed pointers)."""
        view = sized("pidail_dataset_view")
        call(lib.pidail_dataset_view_get, self._ptr(), view)
        return view

    def _column(self, address, shape, dtype):
        return _arrays.borrow(self._handle, address, shape, dtype, self._exports)

    def __len__(self):
        return int(self._view().size)

    @property
    def size(self):
        """Number of transitions."""
        return len(self)

    @property
    def obs_dim(self):
        return int(self._view().obs_dim)

    @property
    def action_kind(self):
        """ActionKind.DISCRETE or ActionKind.CONTINUOUS."""
        return ActionKind(self._view().kind)

    @property
    def is_discrete(self):
        return self.action_kind == ActionKind.DISCRETE

    @property
    def action_dim(self):
        """1 for discrete actions, else the action vector's length."""
        return int(self._view().action_dim)

    @property
    def action_count(self):
        """Number of discrete actions; 0 for continuous ones."""
        return int(self._view().action_count)

    @property
    def episode_count(self):
        return int(self._view().episode_count)

    @property
    def has_deviated(self):
        """Whether the dataset carries ground-truth deviated flags."""
        return bool(self._view().deviated)

    @property
    def obs(self):
        """s_t, (size, obs_dim) float32, read-only and borrowed."""
        v = self._view()
        return self._column(v.obs, (v.size, v.obs_dim), np.float32)

    @property
    def next_obs(self):
        """s_{t+1}, (size, obs_dim) float32."""
        v = self._view()
        return self._column(v.next_obs, (v.size, v.obs_dim), np.float32)

    @property
    def actions(self):
        """Discrete: (size,) int32 indices; continuous: (size, action_dim) float32."""
        v = self._view()
        if v.kind == ActionKind.DISCRETE:
            return self._column(v.discrete_actions, (v.size,), np.int32)
        return self._column(v.continuous_actions, (v.size, v.action_dim), np.float32)

    @property
    def rewards(self):
        """(size,) float32."""
        v = self._view()
        return self._column(v.rewards, (v.size,), np.float32)

    @property
    def terminated(self):
        """(size,) bool: s_{t+1} is terminal."""
        v = self._view()
        return self._column(v.terminated, (v.size,), np.bool_)

    @property
    def truncated(self):
        """(size,) bool: the episode was cut after this step."""
        v = self._view()
        return self._column(v.truncated, (v.size,), np.bool_)

    @property
    def episode(self):
        """(size,) int64 episode ids."""
        v = self._view()
        return self._column(v.episode, (v.size,), np.int64)

    @property
    def step(self):
        """(size,) int64 time steps within the episode."""
        v = self._view()
        return self._column(v.step, (v.size,), np.int64)

    @property
    def demonstrator(self):
        """(size,) int32 demonstrator ids."""
        v = self._view()
        return self._column(v.demonstrator, (v.size,), np.int32)

    @property
    def deviated(self):
        """(size,) bool ground-truth flags, or None when the dataset has none."""
        v = self._view()
        if not v.deviated:
            return None
        return self._column(v.deviated, (v.size,), np.bool_)

    def to_dict(self, copy=False):
        """Every column by its .npz key (docs/formats.md); borrowed views, or copies with copy=True.

        "deviated" is present only when the dataset has the flags.
        """
        columns = {
            "obs": self.obs,
            "next_obs": self.next_obs,
            "actions": self.actions,
            "rewards": self.rewards,
            "terminated": self.terminated,
            "truncated": self.truncated,
            "episode": self.episode,
            "step": self.step,
            "demonstrator": self.demonstrator,
        }
        deviated = self.deviated
        if deviated is not None:
            columns["deviated"] = deviated
        if copy:
            columns = {key: np.array(value) for key, value in columns.items()}
        return columns

    def __repr__(self):
        v = self._view()
        kind = f"{v.action_count} discrete actions" if v.kind == ActionKind.DISCRETE else f"{v.action_dim}-D actions"
        return f"<pidail.Dataset: {v.size} transitions in {v.episode_count} episodes, obs_dim {v.obs_dim}, {kind}>"

    # ---------------------------------------------------------------- changing

    def _before_change(self):
        """Move onto a private copy if arrays of the current contents are alive (module docstring)."""
        if len(self._exports) == 0:
            return
        keep = np.ones(len(self), dtype=np.uint8)
        out = out_handle("pidail_dataset")
        call(lib.pidail_dataset_select, self._ptr(), pointer(keep), keep.size, out)
        self._adopt(out[0])  # the arrays keep the old handle alive through their owners

    def add_episode(self, obs, actions, rewards, terminated, demonstrator_id=0, deviated=None):
        """Append one episode of T steps.

        Args:
            obs: T+1 observations s_0 .. s_T, shape (T+1, obs_dim).
            actions: T actions: integers (discrete) or shape (T, action_dim) (continuous).
            rewards: T rewards.
            terminated: whether s_T is terminal (False: the episode was truncated).
            demonstrator_id: who acted, 0 or more.
            deviated: None, or T flags saying whether a_t deviated from the clean expert.

        Arrays already C-contiguous of the right dtype (float32 obs and rewards,
        int32 or float32 actions, bool or uint8 flags) are passed without a copy.
        The library checks every value first; on error the dataset is unchanged.
        """
        v = self._view()
        obs = _arrays.contiguous(obs, np.float32, "obs")
        if obs.ndim == 1 and v.obs_dim == 1:
            obs = obs.reshape(-1, 1)
        if obs.ndim != 2 or obs.shape[1] != v.obs_dim or obs.shape[0] < 2:
            raise ShapeError.here(f"obs has shape {obs.shape}; expected (T+1, {v.obs_dim}) with T >= 1")
        steps = obs.shape[0] - 1
        if v.kind == ActionKind.DISCRETE:
            acts = _arrays.integers(actions, np.int32, "actions").reshape(-1)
            expected = (steps,)
        else:
            acts = _arrays.contiguous(actions, np.float32, "actions")
            if acts.ndim == 1 and v.action_dim == 1:
                acts = acts.reshape(-1, 1)
            expected = (steps, v.action_dim)
        if acts.shape != expected:
            raise ShapeError.here(f"actions has shape {np.shape(actions)}; expected {expected} for {steps} steps")
        rews = _arrays.vector(rewards, np.float32, steps, "rewards")
        flags = None
        if deviated is not None:
            flags = _arrays.flags(deviated, "deviated").reshape(-1)
            if flags.size != steps:
                raise ShapeError.here(f"deviated has {flags.size} values, expected {steps}")
        terminated = boolean(terminated, "terminated")
        self._before_change()
        call(
            lib.pidail_dataset_add_episode,
            self._ptr(),
            steps,
            pointer(obs),
            pointer(acts),
            pointer(rews),
            terminated,
            integer(demonstrator_id, "demonstrator_id", "int32_t"),
            ffi.NULL if flags is None else pointer(flags),
        )

    def append(self, other):
        """Append every transition of `other` (episode ids shifted after this dataset's)."""
        if not isinstance(other, Dataset):
            raise TypeError(f"append() takes a Dataset, not {type(other).__name__}")
        if other is self:
            raise InvalidArgumentError.here("append(): a dataset cannot be appended to itself; append a select() copy")
        self._before_change()
        call(lib.pidail_dataset_append, self._ptr(), ptr_of(other, Dataset, "other"))

    # --------------------------------------------------------------- new datasets

    def select(self, keep):
        """A new dataset of the transitions whose `keep` flag is set (bool or 0/1 array of len(self))."""
        mask = _arrays.flags(keep, "keep").reshape(-1)
        out = out_handle("pidail_dataset")
        call(lib.pidail_dataset_select, self._ptr(), pointer(mask), mask.size, out)
        return Dataset._from_handle(out[0])

    def copy(self):
        """An independent copy."""
        return self.select(np.ones(len(self), dtype=np.uint8))

    # ----------------------------------------------------------------------- files

    def save(self, path):
        """Write an .npz numpy reads (docs/formats.md), atomically."""
        call(lib.pidail_dataset_save, self._ptr(), _path(path))

    @classmethod
    def load(cls, path, **options):
        """Read a pidail .npz, a Minari HDF5 dataset or a D4RL HDF5 file (pidail_dataset_load).

        Options, over the library's defaults (the fields of pidail_dataset_load_def):
            format: "auto" (default: from the file's first bytes and structure), "npz",
                "minari", "d4rl", or a FileFormat.
            memory_limit: most bytes the loaded arrays may take (default 0: half of the
                machine's physical memory).
            max_episode_steps: D4RL files without timeouts: also end an episode after this
                many steps (default 0: only at terminals).

        A missing file raises :class:`pidail.MissingFileError` (a FileNotFoundError);
        a memory_limit the file exceeds, :class:`pidail.NoMemoryError`. (pidail 0.1's
        ``load_ex`` is gone with ``pidail_dataset_load_ex``: ``load`` takes the options.)
        """
        load_def = make_def("pidail_dataset_load_def", options, "load")[0] if options else ffi.NULL
        out = out_handle("pidail_dataset")
        call(lib.pidail_dataset_load, _path(path), load_def, out, opens_file=True)
        return cls._from_handle(out[0])
