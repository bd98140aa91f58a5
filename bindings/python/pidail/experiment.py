"""JSON-configured experiments: learning with and without pruning (docs/experiments.md).

Experimental: this is pidail's experimental tier (pidail/experiment.h, which
C code includes only after defining PIDAIL_EXPERIMENTAL; docs/design.md,
"Stability tiers"). These functions and the configuration's fields may change
in any release, also within a minor series, and PIDAIL_ABI_VERSION does not
cover them. The rest of the package is the stable tier.
"""
import json
import os
import pathlib

from ._call import call
from ._cdata import text
from ._lib import ffi, lib
from .progress import function_of, guard_of, hook


def _config_text(config):
    """A config dict (serialised to JSON) or JSON text, as bytes for C."""
    if isinstance(config, (bytes, bytearray)):
        if b"\0" in config:
            from .errors import InvalidArgumentError

            raise InvalidArgumentError.here("config holds a NUL byte, which would end the C string early")
        return bytes(config)
    if isinstance(config, str):
        return text(config, "config")
    if isinstance(config, dict):
        return json.dumps(config).encode()
    raise TypeError(f"config must be a dict or JSON text, not {type(config).__name__}")


def _source(source):
    return ffi.NULL if source is None else text(str(source), "source")


def check_experiment(config, source=None):
    """Check a configuration without running it; InvalidArgumentError names the bad field's path.

    Experimental (see the module's docstring). `source` names the
    configuration in messages (a file name, say). A pruner's 0.1 key
    ``percentile`` is refused with a message naming its replacements
    (``remove_above_percentile``, ``keep_percent``, ``"threshold": "otsu"``).
    """
    call(lib.pidail_experiment_check, _config_text(config), _source(source))


def run_experiment(config, output_dir, progress=None, source=None):
    """Run an experiment and write its results folder; returns the folder as a Path.

    Experimental (see the module's docstring). The folder gets config.json,
    runs.csv, curves.csv, results.json and summary.md. `progress` sees stage
    "experiment" (done = runs finished); cancelling writes the finished runs
    and raises CancelledError.
    """
    progress_hook = hook(progress)
    call(
        lib.pidail_experiment_run,
        _config_text(config),
        _source(source),
        os.fsencode(os.fspath(output_dir)),
        function_of(progress_hook),
        ffi.NULL,
        guards=[guard_of(progress_hook)],
    )
    return pathlib.Path(output_dir)
