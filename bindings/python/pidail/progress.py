"""Progress callbacks of long calls.

Every long call (clustering, pruning, training, collecting through a learner,
experiments) takes ``progress=callable``. The callable receives a
:class:`Progress` record and decides whether to go on:

- returning ``None`` or ``False`` (any falsy value) continues;
- returning ``True`` (any truthy value) stops the work: the call raises
  :class:`pidail.CancelledError` and produces nothing;
- raising an exception also stops the work, and the call re-raises that same
  exception (so Ctrl-C during a long call, which Python delivers inside the
  callback as KeyboardInterrupt, stops it cleanly).

The record is a copy: keep it as long as you like. A learner's report right
after an evaluation (the one carrying "eval_return") also holds the policy just
evaluated, as :attr:`Progress.policy`: a :class:`pidail.Policy` of its own
(pidail_policy_clone of the handle the library lends for the callback), so it
stays valid after the callback and the call: act with it, evaluate it, or save
it as a checkpoint of the run.
"""
import dataclasses
import typing

from ._call import Guard, call
from ._cdata import out_handle, string
from ._lib import ffi, lib
from .policy import Policy


@dataclasses.dataclass(frozen=True)
class Progress:
    """What a long call reported.

    Attributes:
        stage: "kmeans", "kmeans_seeding", "agglomerative", "prune", "bc", "dqfd", "sqil", "sac", "sqil_sac",
            "ppo", "gail", "tabular", "experiment", ...
        done: units finished (iterations, epochs, steps, runs).
        total: units planned; 0 when unknown.
        metrics: named values, e.g. {"loss": 0.12, "eval_return": 500.0}.
        policy: in a learner's report that carries "eval_return", the policy just evaluated (a
            :class:`pidail.Policy` of its own, valid after the callback); None in every other report.
    """

    stage: str
    done: int
    total: int
    metrics: dict
    policy: typing.Optional[Policy] = None

    @property
    def fraction(self):
        """done / total, or None when the total is unknown."""
        return self.done / self.total if self.total > 0 else None


#: The bytes of a pidail_progress up to and including its `policy` (a library reporting a smaller
#: struct_size predates the field, and its reports have none).
_POLICY_END = ffi.offsetof("pidail_progress", "policy") + ffi.sizeof("pidail_policy *")


def _lent_policy(p):
    """A Policy of our own on the handle the report lends, or None when it lends none."""
    if p.struct_size < _POLICY_END or p.policy == ffi.NULL:
        return None
    out = out_handle("pidail_policy")
    call(lib.pidail_policy_clone, p.policy, out)
    return Policy(out[0])


def _record(p):
    metrics = {}
    for i in range(p.n_metrics):
        metrics[string(p.metric_names[i]) or f"metric{i}"] = p.metric_values[i]
    return Progress(string(p.stage), int(p.done), int(p.total), metrics, _lent_policy(p))


class ProgressHook:
    """A Python progress callable as a C pidail_progress_fn, with its Guard."""

    def __init__(self, fn):
        if not callable(fn):
            raise TypeError(f"progress must be callable, not {type(fn).__name__}")
        self.fn = fn
        self.guard = Guard()
        # Kept alive by this hook, which the caller holds until the call returns. Should the
        # trampoline itself fail, C sees 1: stop.
        self.c_function = ffi.callback("pidail_progress_fn", self._trampoline, 1)

    def _trampoline(self, progress, user_data):
        try:
            return 1 if self.fn(_record(progress)) else 0
        except BaseException as exc:  # noqa: BLE001 - every exception must reach the caller, Ctrl-C included
            self.guard.record(exc)
            return 1


def hook(fn):
    """A ProgressHook for `fn`, or None when `fn` is None."""
    return None if fn is None else ProgressHook(fn)


def _progress_path(struct):
    """The field names leading to the struct that holds `struct`'s progress callback and user_data.

    () for a def with its own ``progress`` (most of them); ("off_policy",) for
    DQfD's, SQIL's and SAC's, whose callback is in their shared part. Read from the
    cdef: the first struct, depth first, with a ``progress`` field.
    """
    fields = dict(struct.fields)
    if "progress" in fields:
        return ()
    for name, f in struct.fields:
        if f.type.kind == "struct":
            inner = _progress_path(f.type)
            if inner is not None:
                return (name,) + inner
    return None


def install(def_value, progress_hook):
    """Point a def's progress callback at the hook (left NULL without one)."""
    if progress_hook is None:
        return
    path = _progress_path(ffi.typeof(def_value).item)
    if path is None:  # only a header change can do this: a binding bug, caught by the tests
        raise TypeError(f"pidail: {ffi.typeof(def_value).item.cname} has no progress callback")
    holder = def_value
    for name in path:
        holder = getattr(holder, name)
    holder.progress = progress_hook.c_function
    holder.user_data = ffi.NULL


def guard_of(progress_hook):
    return None if progress_hook is None else progress_hook.guard


def function_of(progress_hook):
    """The C function to pass for a hook: NULL without one."""
    return ffi.NULL if progress_hook is None else progress_hook.c_function
