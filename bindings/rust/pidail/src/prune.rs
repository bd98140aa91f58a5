//! Pruning inconsistent demonstrations: the four PIDAIL pruners and their reports.

use crate::cluster::{Agglomerative, KMeans};
use crate::dataset::Dataset;
use crate::defs::{default_from_library, library_defaults, shared_fields};
use crate::error::{check, Result};
use crate::handle::{borrowed_slice, out_handle, to_usize};
use crate::progress::ProgressFn;
use pidail_sys as sys;
use std::fmt;
use std::mem::size_of;
use std::ptr::{self, NonNull};

/// Which pruner runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PruneMethod {
    /// Remove groups whose actions disperse most.
    GroupDispersion,
    /// Remove groups whose observations `horizon` steps later disperse most.
    OutcomeDispersion,
    /// Keep each group's highest-value actions.
    ActionValue,
    /// Keep each group's most common actions.
    ActionFrequency,
}

/// How a group's spread is measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dispersion {
    /// Discrete: Gini impurity; vectors: mean per-dimension variance.
    Variance,
    /// Discrete: Shannon entropy; vectors: Gaussian entropy.
    Entropy,
}

/// Where the action value pruner's Q comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ValueSource {
    /// The discounted return-to-go along each recorded episode.
    Returns,
    /// A Q function fitted to the dataset alone (docs/pruning.md).
    FittedQ,
}

/// How a pruner chooses its cut ([`Prune::threshold`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Threshold {
    /// A fixed share: [`Prune::remove_above_percentile`] for group and
    /// outcome dispersion, [`Prune::keep_percent`] for action frequency and
    /// continuous action value.
    Percentile,
    /// Automatic: Otsu's split of what the pruner compares (group scores; a
    /// group's action counts, Q values or distances to its mean action),
    /// needing no share.
    Otsu,
}

/// Options of [`prune`]; `Default` is the library's (group dispersion by
/// variance, removing the groups above the 80th percentile of the scores).
///
/// Which pruner reads which field (prune.h has the same table):
///
/// | field                     | group disp. | outcome disp. | action value    | action frequency |
/// |---------------------------|-------------|---------------|-----------------|------------------|
/// | `measure`                 | yes         | yes           | gate only       | gate only        |
/// | `threshold`               | yes         | yes           | continuous only | yes              |
/// | `remove_above_percentile` | yes         | yes           | -               | -                |
/// | `keep_percent`            | -           | -             | continuous only | yes              |
/// | `gate_percentile`         | -           | -             | yes             | yes              |
/// | `horizon`                 | -           | yes           | -               | -                |
/// | `value_source`, `gamma`   | -           | -             | yes             | -                |
/// | `seed`, `fitted_q_steps`  | -           | -             | fitted Q only   | -                |
///
/// Every pruner reads `min_group_size`, `threads` and `progress`; discrete
/// action value keeps each group's best action and reads no share. The
/// library checks every field whichever pruner runs.
#[derive(Debug)]
pub struct Prune<'a> {
    /// The pruner.
    pub method: PruneMethod,
    /// The spread measure.
    pub measure: Dispersion,
    /// A fixed share (the next two fields) or Otsu's automatic split.
    pub threshold: Threshold,
    /// Group and outcome dispersion with [`Threshold::Percentile`]: remove the
    /// groups scoring above this percentile of the scored groups' scores,
    /// 0 .. 100.
    pub remove_above_percentile: f64,
    /// Action frequency, and continuous action value, with
    /// [`Threshold::Percentile`]: keep about this percent of each thinned group
    /// (its most common actions, highest Q values, actions nearest the mean),
    /// 0 .. 100; 0 keeps only the best.
    pub keep_percent: f64,
    /// Action value and frequency: thin only the groups whose action
    /// dispersion is above this percentile of the scored groups', 0 .. 100;
    /// 0 thins every group.
    pub gate_percentile: f64,
    /// Outcome dispersion: steps ahead, >= 1.
    pub horizon: i32,
    /// Smaller groups are kept whole and not scored; >= 1.
    pub min_group_size: i32,
    /// Action value: where Q comes from.
    pub value_source: ValueSource,
    /// Action value: discount of the returns or of the fitted Q, 0 .. 1.
    pub gamma: f64,
    /// Fitted Q: the fit's weights and batches.
    pub seed: u64,
    /// Fitted Q: gradient steps of the fit, >= 1.
    pub fitted_q_steps: i64,
    /// 0: one per core; results do not depend on it.
    pub threads: i32,
    /// Called as groups are scored (stage "prune").
    pub progress: ProgressFn<'a>,
}

shared_fields!(Prune<'a>, sys::pidail_prune_def,
    |d| {
        method: match d.method {
            sys::PIDAIL_PRUNE_OUTCOME_DISPERSION => PruneMethod::OutcomeDispersion,
            sys::PIDAIL_PRUNE_ACTION_VALUE => PruneMethod::ActionValue,
            sys::PIDAIL_PRUNE_ACTION_FREQUENCY => PruneMethod::ActionFrequency,
            _ => PruneMethod::GroupDispersion,
        },
        measure: if d.measure == sys::PIDAIL_DISPERSION_ENTROPY { Dispersion::Entropy } else { Dispersion::Variance },
        threshold: if d.threshold == sys::PIDAIL_THRESHOLD_OTSU { Threshold::Otsu } else { Threshold::Percentile },
        value_source: if d.value_source == sys::PIDAIL_VALUE_FITTED_Q {
            ValueSource::FittedQ
        } else {
            ValueSource::Returns
        },
        progress: ProgressFn::none(),
    },
    [
        remove_above_percentile, keep_percent, gate_percentile, horizon, min_group_size, gamma, seed, fitted_q_steps,
        threads,
    ]
);

impl<'a> Prune<'a> {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<Prune<'a>> {
        // SAFETY: the def and its own def_init.
        Ok(Prune::from_def(&unsafe { library_defaults(sys::pidail_prune_def_init) }?))
    }

    /// Set the progress closure.
    pub fn with_progress<F: FnMut(&crate::Progress<'_>) -> bool + 'a>(mut self, callback: F) -> Prune<'a> {
        self.progress = ProgressFn::new(callback);
        self
    }

    fn to_def(&self) -> Result<sys::pidail_prune_def> {
        // SAFETY: the def and its own def_init.
        let mut d = unsafe { library_defaults(sys::pidail_prune_def_init) }?;
        self.copy_shared(&mut d);
        d.method = match self.method {
            PruneMethod::GroupDispersion => sys::PIDAIL_PRUNE_GROUP_DISPERSION,
            PruneMethod::OutcomeDispersion => sys::PIDAIL_PRUNE_OUTCOME_DISPERSION,
            PruneMethod::ActionValue => sys::PIDAIL_PRUNE_ACTION_VALUE,
            PruneMethod::ActionFrequency => sys::PIDAIL_PRUNE_ACTION_FREQUENCY,
        };
        d.measure = match self.measure {
            Dispersion::Variance => sys::PIDAIL_DISPERSION_VARIANCE,
            Dispersion::Entropy => sys::PIDAIL_DISPERSION_ENTROPY,
        };
        d.threshold = match self.threshold {
            Threshold::Percentile => sys::PIDAIL_THRESHOLD_PERCENTILE,
            Threshold::Otsu => sys::PIDAIL_THRESHOLD_OTSU,
        };
        d.value_source = match self.value_source {
            ValueSource::Returns => sys::PIDAIL_VALUE_RETURNS,
            ValueSource::FittedQ => sys::PIDAIL_VALUE_FITTED_Q,
        };
        Ok(d)
    }
}

default_from_library!(Prune<'a>);

/// Run a pruner over `ds` grouped by `labels` (one group id per transition,
/// e.g. [`Clustering::labels`](crate::Clustering::labels)).
pub fn prune(ds: &Dataset, labels: &[i32], options: &Prune<'_>) -> Result<PruneReport> {
    let mut def = options.to_def()?;
    let raw = options.progress.with_raw(|progress, user_data| {
        def.progress = progress;
        def.user_data = user_data;
        // SAFETY: labels holds the n passed; the def is complete.
        out_handle(|out| unsafe { sys::pidail_prune(ds.as_ptr(), labels.as_ptr(), labels.len(), &def, out) })
    })??;
    Ok(PruneReport { raw })
}

/// Cluster `ds`'s observations with k-means, prune, and select what is kept:
/// the whole method in one call. `None` for `kmeans` means the library's
/// choice for this call (k = 100, or one cluster per transition below 100),
/// not [`KMeans::default`]; options with `k: 0` ask for the same k while
/// setting the rest (a seed, a progress closure). `None` for `prune` means
/// the pruner's defaults.
pub fn prune_with_kmeans(
    ds: &Dataset,
    kmeans: Option<&KMeans<'_>>,
    prune: Option<&Prune<'_>>,
) -> Result<(Dataset, PruneReport)> {
    let obs_dim = ds.view()?.obs_dim;
    let mut km = kmeans.map(|k| k.to_def(obs_dim)).transpose()?;
    let mut pd = prune.map(Prune::to_def).transpose()?;
    ProgressFn::with_raw_opt(kmeans.map(|k| &k.progress), |km_fn, km_data| {
        ProgressFn::with_raw_opt(prune.map(|p| &p.progress), |pd_fn, pd_data| {
            if let Some(d) = km.as_mut() {
                d.progress = km_fn;
                d.user_data = km_data;
            }
            if let Some(d) = pd.as_mut() {
                d.progress = pd_fn;
                d.user_data = pd_data;
            }
            let (km_ptr, pd_ptr) = (def_ptr(&km), def_ptr(&pd));
            two_outputs(|kept, report| unsafe {
                // SAFETY: complete defs or NULL; valid out-parameters.
                sys::pidail_prune_with_kmeans(ds.as_ptr(), km_ptr, pd_ptr, kept, report)
            })
        })
    })??
}

/// [`prune_with_kmeans`] with agglomerative clustering; `None` for
/// `agglomerative` is Ward linkage cut into 100 clusters (fewer below 100
/// transitions), as are options with `n_clusters: 0` and `distance_threshold: 0.0`.
pub fn prune_with_agglomerative(
    ds: &Dataset,
    agglomerative: Option<&Agglomerative<'_>>,
    prune: Option<&Prune<'_>>,
) -> Result<(Dataset, PruneReport)> {
    let mut ag = agglomerative.map(Agglomerative::to_def).transpose()?;
    let mut pd = prune.map(Prune::to_def).transpose()?;
    ProgressFn::with_raw_opt(agglomerative.map(|a| &a.progress), |ag_fn, ag_data| {
        ProgressFn::with_raw_opt(prune.map(|p| &p.progress), |pd_fn, pd_data| {
            if let Some(d) = ag.as_mut() {
                d.progress = ag_fn;
                d.user_data = ag_data;
            }
            if let Some(d) = pd.as_mut() {
                d.progress = pd_fn;
                d.user_data = pd_data;
            }
            let (ag_ptr, pd_ptr) = (def_ptr(&ag), def_ptr(&pd));
            two_outputs(|kept, report| unsafe {
                // SAFETY: complete defs or NULL; valid out-parameters.
                sys::pidail_prune_with_agglomerative(ds.as_ptr(), ag_ptr, pd_ptr, kept, report)
            })
        })
    })??
}

fn def_ptr<T>(def: &Option<T>) -> *const T {
    def.as_ref().map_or(ptr::null(), |d| d as *const T)
}

/// A call that sets a dataset and a report, both or neither.
fn two_outputs(
    call: impl FnOnce(*mut *mut sys::pidail_dataset, *mut *mut sys::pidail_prune_report) -> i32,
) -> Result<(Dataset, PruneReport)> {
    let mut kept: *mut sys::pidail_dataset = ptr::null_mut();
    let mut report: *mut sys::pidail_prune_report = ptr::null_mut();
    check(call(&mut kept, &mut report))?;
    match (NonNull::new(kept), NonNull::new(report)) {
        (Some(kept), Some(report)) => Ok((Dataset::from_raw(kept), PruneReport { raw: report })),
        (kept, report) => {
            // Free whichever came back before reporting the impossible.
            drop(kept.map(Dataset::from_raw));
            drop(report.map(|raw| PruneReport { raw }));
            Err(crate::Error::new(crate::Status::Internal, "the library reported success but returned no result"))
        }
    }
}

/// What happened to one group.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum GroupDecision {
    /// Scored and kept whole.
    Kept,
    /// Removed whole (group and outcome dispersion).
    Removed,
    /// Some of its transitions removed (action value and frequency).
    Thinned,
    /// Fewer than `min_group_size` transitions: kept whole, not scored.
    TooSmall,
    /// A label value no transition has.
    Empty,
}

/// One group's line of a [`PruneReport`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PruneGroup {
    /// Transitions with this label.
    pub size: i64,
    /// Of them kept.
    pub kept: i64,
    /// The dispersion judged (dispersion pruners) or the group's action dispersion; 0 when not scored.
    pub score: f64,
    /// Whether any of its transitions were removed.
    pub pruned: bool,
    /// What happened, and why.
    pub decision: GroupDecision,
    /// What its transitions were compared with (docs/pruning.md); `None` when nothing was.
    pub cut: Option<f64>,
}

/// How well the removals match the ground truth; "positive" means removed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PruneQuality {
    /// Removed and deviated.
    pub true_pos: i64,
    /// Removed, did not deviate.
    pub false_pos: i64,
    /// Kept, did not deviate.
    pub true_neg: i64,
    /// Kept and deviated.
    pub false_neg: i64,
    /// true_pos / removed; 0 when nothing was removed.
    pub precision: f64,
    /// true_pos / deviated; 0 when nothing deviated.
    pub recall: f64,
    /// Harmonic mean of precision and recall.
    pub f1: f64,
}

/// A pruner's decisions: the keep mask and every group's line. Independent of
/// the dataset it was computed from, which may be dropped first.
pub struct PruneReport {
    raw: NonNull<sys::pidail_prune_report>,
}

// SAFETY: handles may move between threads and be freed on any; a report is
// immutable and every method reads it.
unsafe impl Send for PruneReport {}
unsafe impl Sync for PruneReport {}

impl PruneReport {
    fn as_ptr(&self) -> *const sys::pidail_prune_report {
        self.raw.as_ptr()
    }

    /// One flag per transition, 1 = keep; feeds [`Dataset::select`].
    pub fn keep(&self) -> &[u8] {
        // SAFETY: len() flags, valid until the report is freed.
        unsafe { borrowed_slice(sys::pidail_prune_report_keep(self.as_ptr()), self.len()) }
    }

    /// Number of transitions pruned over (the dataset's size).
    pub fn len(&self) -> usize {
        // SAFETY: a valid handle.
        to_usize(unsafe { sys::pidail_prune_report_size(self.as_ptr()) })
    }

    /// Whether the pruned dataset was empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Number of transitions kept.
    pub fn kept(&self) -> usize {
        // SAFETY: a valid handle.
        to_usize(unsafe { sys::pidail_prune_report_kept(self.as_ptr()) })
    }

    /// Number of groups: the largest label + 1.
    pub fn group_count(&self) -> usize {
        // SAFETY: a valid handle.
        usize::try_from(unsafe { sys::pidail_prune_report_group_count(self.as_ptr()) }).unwrap_or(0)
    }

    /// The threshold across groups (the removal threshold, or the gate);
    /// `None` when there was none.
    pub fn threshold(&self) -> Option<f64> {
        // SAFETY: a valid handle.
        let t = unsafe { sys::pidail_prune_report_threshold(self.as_ptr()) };
        if t.is_nan() {
            None
        } else {
            Some(t)
        }
    }

    /// Group `g`'s line, `0 <= g < group_count()`.
    pub fn group(&self, g: usize) -> Result<PruneGroup> {
        let g = i32::try_from(g).unwrap_or(i32::MAX);
        let mut raw =
            sys::pidail_prune_group { struct_size: size_of::<sys::pidail_prune_group>() as u32, ..Default::default() };
        // SAFETY: raw has its struct_size set.
        check(unsafe { sys::pidail_prune_report_group(self.as_ptr(), g, &mut raw) })?;
        Ok(PruneGroup {
            size: raw.size,
            kept: raw.kept,
            score: raw.score,
            pruned: raw.pruned,
            decision: match raw.decision {
                sys::PIDAIL_GROUP_REMOVED => GroupDecision::Removed,
                sys::PIDAIL_GROUP_THINNED => GroupDecision::Thinned,
                sys::PIDAIL_GROUP_TOO_SMALL => GroupDecision::TooSmall,
                sys::PIDAIL_GROUP_EMPTY => GroupDecision::Empty,
                _ => GroupDecision::Kept,
            },
            cut: if raw.cut.is_nan() { None } else { Some(raw.cut) },
        })
    }

    /// Every group's line, in group order.
    pub fn groups(&self) -> Result<Vec<PruneGroup>> {
        (0..self.group_count()).map(|g| self.group(g)).collect()
    }

    /// Score the removals against `ds`'s deviated flags (`ds` is the dataset
    /// that was pruned; [`Status::Unsupported`](crate::Status::Unsupported) when it has no flags).
    pub fn quality(&self, ds: &Dataset) -> Result<PruneQuality> {
        let mut raw = sys::pidail_prune_quality {
            struct_size: size_of::<sys::pidail_prune_quality>() as u32,
            ..Default::default()
        };
        // SAFETY: raw has its struct_size set.
        check(unsafe { sys::pidail_prune_report_quality(self.as_ptr(), ds.as_ptr(), &mut raw) })?;
        Ok(PruneQuality {
            true_pos: raw.true_pos,
            false_pos: raw.false_pos,
            true_neg: raw.true_neg,
            false_neg: raw.false_neg,
            precision: raw.precision,
            recall: raw.recall,
            f1: raw.f1,
        })
    }
}

impl Drop for PruneReport {
    fn drop(&mut self) {
        // SAFETY: owned, freed once.
        unsafe { sys::pidail_prune_report_free(self.raw.as_ptr()) }
    }
}

impl fmt::Debug for PruneReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("PruneReport")
            .field("size", &self.len())
            .field("kept", &self.kept())
            .field("groups", &self.group_count())
            .field("threshold", &self.threshold())
            .finish()
    }
}
