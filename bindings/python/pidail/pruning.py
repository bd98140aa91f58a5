"""The four PIDAIL pruners, their reports, and cluster + prune + select in one call.

``prune(dataset, labels, method=..., ...)`` takes one group label per
transition (a Clustering's labels, or your own) and returns a
:class:`PruneReport`; ``prune_with_kmeans`` / ``prune_with_agglomerative``
cluster the observations first and also return the kept transitions as a new
Dataset. Options are keywords over the library's defaults (docs/pruning.md),
the fields of pidail_prune_def:

- method: "group_dispersion" (default), "outcome_dispersion",
  "action_value", "action_frequency";
- measure: "variance" (default), "entropy";
- threshold: "percentile" (default: the fixed share below) or "otsu"
  (Otsu's automatic split of what the pruner compares);
- remove_above_percentile (80): group and outcome dispersion remove the
  groups scoring above this percentile of the scored groups' scores;
- keep_percent (80): action frequency and continuous action value keep
  about this percent of each thinned group;
- gate_percentile (0: thin every group): action value and frequency thin
  only the groups whose action dispersion is above this percentile;
- horizon (10): outcome dispersion's steps ahead;
- min_group_size (10): smaller groups are kept whole and not scored;
- value_source ("returns", "fitted_q"), gamma (0.99), seed (0),
  fitted_q_steps (5000): action value's Q;
- threads (0: one per core).

pidail 0.1's ``percentile`` is gone: ``percentile=X`` is
``remove_above_percentile=X`` for the group pruners and ``keep_percent=X``
for the thinning ones, and a negative one is ``threshold="otsu"``. Passing
``percentile=`` is a TypeError that says so.
"""
import dataclasses

import numpy as np

from . import _arrays
from ._arrays import pointer
from ._call import Handle, call, ptr_of, wraps_handle
from ._cdata import out_handle, record, sized
from ._enums import GroupDecision
from ._lib import lib
from ._options import integer, make_def
from .cluster import Clustering, agglomerative_def, kmeans_def
from .dataset import Dataset
from .progress import guard_of, hook, install


@dataclasses.dataclass(frozen=True)
class PruneGroup:
    """One group's line of a report (pidail_prune_group)."""

    size: int
    kept: int
    score: float
    pruned: bool
    decision: GroupDecision
    cut: float


@dataclasses.dataclass(frozen=True)
class PruneQuality:
    """Removals scored against the ground truth; "positive" means removed."""

    true_pos: int
    false_pos: int
    true_neg: int
    false_neg: int
    precision: float
    recall: float
    f1: float

    @property
    def removed(self):
        return self.true_pos + self.false_pos

    @property
    def deviated(self):
        return self.true_pos + self.false_neg


@wraps_handle("pidail_prune_report")
class PruneReport:
    """Which transitions a pruner keeps, and why, per group.

    Attributes:
        keep: (size,) bool mask, True = kept; read-only, borrowed from the library.
        kept: number of transitions kept.
        threshold: the removal threshold across groups (NaN when there was none).
        groups: one PruneGroup per group id.
    """

    def __init__(self, ptr):
        self._handle = Handle(ptr, lib.pidail_prune_report_free)

    def _ptr(self):
        return self._handle.ptr

    def __len__(self):
        return int(lib.pidail_prune_report_size(self._ptr()))

    @property
    def keep(self):
        # The flags are 0 or 1 bytes, which is numpy's bool layout: viewed as bool, no copy.
        return _arrays.borrow(self._handle, lib.pidail_prune_report_keep(self._ptr()), (len(self),), np.bool_)

    @property
    def kept(self):
        return int(lib.pidail_prune_report_kept(self._ptr()))

    @property
    def removed(self):
        return len(self) - self.kept

    @property
    def threshold(self):
        return float(lib.pidail_prune_report_threshold(self._ptr()))

    @property
    def group_count(self):
        return int(lib.pidail_prune_report_group_count(self._ptr()))

    def group(self, g):
        """The PruneGroup of group id `g`."""
        out = sized("pidail_prune_group")
        call(lib.pidail_prune_report_group, self._ptr(), integer(g, "g", "int32_t"), out)
        return record(PruneGroup, out)

    @property
    def groups(self):
        """Every group's PruneGroup, indexed by group id."""
        return [self.group(g) for g in range(self.group_count)]

    def quality(self, dataset):
        """Precision, recall and F1 of the removals against `dataset`'s deviated flags.

        `dataset` must be the one that was pruned; a dataset without the flags
        raises :class:`pidail.UnsupportedError`.
        """
        out = sized("pidail_prune_quality")
        call(lib.pidail_prune_report_quality, self._ptr(), ptr_of(dataset, Dataset, "dataset"), out)
        return record(PruneQuality, out)

    def __repr__(self):
        return f"<pidail.PruneReport: kept {self.kept} of {len(self)} in {self.group_count} groups>"


def _prune_def(options, progress_hook, where):
    prune_def, _ = make_def("pidail_prune_def", options, where)
    install(prune_def, progress_hook)
    return prune_def


def prune(dataset, labels, *, progress=None, **options):
    """Run a pruner over `dataset` grouped by `labels` (a Clustering or one int per transition)."""
    if isinstance(labels, Clustering):
        labels = labels.labels
    groups = _arrays.integers(labels, np.int32, "labels").reshape(-1)
    progress_hook = hook(progress)
    prune_def = _prune_def(options, progress_hook, "prune")
    out = out_handle("pidail_prune_report")
    call(
        lib.pidail_prune,
        ptr_of(dataset, Dataset, "dataset"),
        pointer(groups),
        groups.size,
        prune_def,
        out,
        guards=[guard_of(progress_hook)],
    )
    return PruneReport(out[0])


def _outputs():
    """Where the one-call pruners store the kept dataset and the report."""
    return out_handle("pidail_dataset"), out_handle("pidail_prune_report")


def _pair(pruned, report):
    return Dataset._from_handle(pruned[0]), PruneReport(report[0])


def prune_with_kmeans(dataset, *, kmeans=None, progress=None, **options):
    """Cluster the observations with k-means, prune, and keep: (pruned Dataset, PruneReport).

    Args:
        kmeans: dict of k-means options (k, n_init, seed, standardize, ...; see
            :func:`pidail.kmeans`), or None for the library's choice for this
            call: k = 100 (the paper's), one cluster per transition below 100;
            ``k=0`` in the dict asks for that same k. Note that ``{}`` means
            kmeans()'s defaults (k = 8) instead.
        progress: optional callable; sees the "kmeans" and "prune" stages.
        **options: pruner options, as for :func:`prune`.
    """
    progress_hook = hook(progress)
    prune_def = _prune_def(options, progress_hook, "prune_with_kmeans")
    # k = 0 is the library's choice, the same as no def, but keeps the callback.
    km_options = {"k": 0} if kmeans is None else dict(kmeans)
    init = km_options.pop("init", None)
    km_def, _, keep = kmeans_def(km_options, None, init, "prune_with_kmeans(kmeans=...)")
    install(km_def, progress_hook)
    pruned, report = _outputs()
    call(
        lib.pidail_prune_with_kmeans,
        ptr_of(dataset, Dataset, "dataset"),
        km_def,
        prune_def,
        pruned,
        report,
        guards=[guard_of(progress_hook)],
    )
    del keep
    return _pair(pruned, report)


def prune_with_agglomerative(dataset, *, agglomerative=None, progress=None, **options):
    """Cluster the observations agglomeratively, prune, and keep: (pruned Dataset, PruneReport).

    Args:
        agglomerative: dict of agglomerative options (metric, linkage,
            n_clusters or distance_threshold, standardize, ...; see
            :func:`pidail.agglomerative`), or None for the library's choice:
            Ward linkage cut into 100 clusters (fewer below 100 transitions).
        progress: optional callable; sees the "agglomerative" and "prune" stages.
        **options: pruner options, as for :func:`prune`.
    """
    progress_hook = hook(progress)
    prune_def = _prune_def(options, progress_hook, "prune_with_agglomerative")
    # Neither cut (n_clusters = 0, no threshold) is the library's choice, the same as no def,
    # but keeps the callback.
    agg_options = {"n_clusters": 0, "distance_threshold": 0.0} if agglomerative is None else dict(agglomerative)
    n_clusters = agg_options.pop("n_clusters", None)
    threshold = agg_options.pop("distance_threshold", None)
    agg_def, _, keep = agglomerative_def(
        agg_options, n_clusters, threshold, None, "prune_with_agglomerative(agglomerative=...)"
    )
    install(agg_def, progress_hook)
    pruned, report = _outputs()
    call(
        lib.pidail_prune_with_agglomerative,
        ptr_of(dataset, Dataset, "dataset"),
        agg_def,
        prune_def,
        pruned,
        report,
        guards=[guard_of(progress_hook)],
    )
    del keep
    return _pair(pruned, report)
