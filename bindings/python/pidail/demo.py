"""Demonstrators: noise that makes them inconsistent, and collecting their demonstrations."""
from ._call import call, ptr_of
from ._cdata import out_handle
from ._enums import NoiseKind
from ._lib import ffi, lib
from ._options import integer, make_def, read_def, seed as seed_value
from .dataset import Dataset
from .env import Env
from .policy import Policy


class Noise:
    """How pidail.collect makes a demonstrator inconsistent (docs/demonstrators.md).

    ``Noise(kind="indecisive", epsilon=0.8, seed=0)``; kind is "none",
    "epsilon", "gaussian" or "indecisive" (or a NoiseKind). Other options,
    over the library's defaults: epsilon (0.1), sigma (0.1), region_fraction
    (0.5), regions (20), seed (0), deviation_norm (0: sigma * sqrt(dim)),
    region_episodes (10). Names and types are checked when the Noise is made
    (TypeError, InvalidArgumentError); ranges by the library when it is used.
    """

    def __init__(self, kind="none", **options):
        self._options = dict(options, kind=kind)
        self._def = self._build()  # names and types are checked now, not at collect time

    def _build(self):
        value, _ = make_def("pidail_noise_def", self._options, "Noise")
        return value

    @property
    def kind(self):
        return NoiseKind(self._def.kind)

    def as_dict(self):
        """Every field of the noise, defaults included."""
        return read_def(self._def)

    def __repr__(self):
        fields = ", ".join(f"{k}={v!r}" for k, v in self.as_dict().items() if k != "kind")
        return f"Noise(kind={self.kind.name.lower()!r}, {fields})"


def collect(env, policy, episodes, seed=0, noise=None, demonstrator_id=0):
    """Roll `policy` out in `env` for `episodes` episodes into a Dataset with deviated flags.

    Episode e starts from ``env.reset(seed + e)``. `noise` is None (clean), a
    :class:`Noise`, or a dict of Noise's keywords. Host environments and host
    policies may be used; an exception they raise is re-raised here.
    """
    if isinstance(noise, dict):
        noise = Noise(**noise)
    if noise is not None and not isinstance(noise, Noise):
        raise TypeError(f"noise must be None, a Noise or a dict, not {type(noise).__name__}")
    out = out_handle("pidail_dataset")
    call(
        lib.pidail_collect,
        ptr_of(env, Env, "env"),
        ptr_of(policy, Policy, "policy"),
        ffi.NULL if noise is None else noise._def,
        integer(episodes, "episodes", "int32_t"),
        seed_value(seed),
        integer(demonstrator_id, "demonstrator_id", "int32_t"),
        out,
        guards=env._guards() + policy._guards(),
    )
    return Dataset._from_handle(out[0])
