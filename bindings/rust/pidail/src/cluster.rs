//! Grouping similar observations: k-means and agglomerative clustering.

use crate::defs::{default_from_library, library_defaults, shared_fields};
use crate::error::{check, shape, Result};
use crate::handle::{borrowed_slice, out_handle, to_usize};
use crate::matrix::Matrix;
use crate::progress::ProgressFn;
use pidail_sys as sys;
use std::fmt;
use std::ptr::NonNull;

/// Which k-means iteration runs; all give Lloyd's result.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum KMeansAlgorithm {
    /// Hamerly's bounds where they pay, else Lloyd.
    Auto,
    /// Every distance every iteration, as matrix products.
    Lloyd,
    /// Lloyd with Hamerly's bounds skipping points that cannot move.
    Hamerly,
}

/// Options of [`kmeans`]; `Default` is the library's (k = 8, 10 restarts, ...).
#[derive(Debug)]
pub struct KMeans<'a> {
    /// Clusters, 1 .. rows.
    pub k: i32,
    /// k-means++ restarts; the lowest inertia is kept.
    pub n_init: i32,
    /// Iterations per run, at least 1.
    pub max_iter: i32,
    /// Convergence tolerance, scikit-learn's meaning (relative to the mean feature variance).
    pub tol: f64,
    /// Every random choice comes from it.
    pub seed: u64,
    /// Cluster z-scores of the features; predict applies the same scaling.
    pub standardize: bool,
    /// 0: one per core; results do not depend on it.
    pub threads: i32,
    /// Which iteration runs.
    pub algorithm: KMeansAlgorithm,
    /// Initial centres, `k x cols` row-major in the input's feature space,
    /// instead of k-means++ (one run).
    pub init: Option<&'a [f32]>,
    /// Called once per iteration (stage "kmeans"), and while seeding a large problem (stage "kmeans_seeding").
    pub progress: ProgressFn<'a>,
}

shared_fields!(KMeans<'a>, sys::pidail_kmeans_def,
    |d| {
        algorithm: match d.algorithm {
            sys::PIDAIL_KMEANS_LLOYD => KMeansAlgorithm::Lloyd,
            sys::PIDAIL_KMEANS_HAMERLY => KMeansAlgorithm::Hamerly,
            _ => KMeansAlgorithm::Auto,
        },
        init: None,
        progress: ProgressFn::none(),
    },
    [k, n_init, max_iter, tol, seed, standardize, threads]
);

impl<'a> KMeans<'a> {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<KMeans<'a>> {
        // SAFETY: the def and its own def_init.
        Ok(KMeans::from_def(&unsafe { library_defaults(sys::pidail_kmeans_def_init) }?))
    }

    /// Set the progress closure.
    pub fn with_progress<F: FnMut(&crate::Progress<'_>) -> bool + 'a>(mut self, callback: F) -> KMeans<'a> {
        self.progress = ProgressFn::new(callback);
        self
    }

    /// The C def, without its progress callback; `cols` is the data's width,
    /// which `init` must match.
    pub(crate) fn to_def(&self, cols: usize) -> Result<sys::pidail_kmeans_def> {
        // SAFETY: the def and its own def_init.
        let mut d = unsafe { library_defaults(sys::pidail_kmeans_def_init) }?;
        self.copy_shared(&mut d);
        d.algorithm = match self.algorithm {
            KMeansAlgorithm::Auto => sys::PIDAIL_KMEANS_AUTO,
            KMeansAlgorithm::Lloyd => sys::PIDAIL_KMEANS_LLOYD,
            KMeansAlgorithm::Hamerly => sys::PIDAIL_KMEANS_HAMERLY,
        };
        if let Some(init) = self.init {
            // The library reads k x cols floats from init: check before it does.
            let k = usize::try_from(self.k).unwrap_or(0);
            if k.checked_mul(cols) != Some(init.len()) {
                return Err(shape(format!("init has {} values but k x cols is {} x {}", init.len(), self.k, cols)));
            }
            d.init = init.as_ptr();
        }
        Ok(d)
    }
}

default_from_library!(KMeans<'a>);

/// Distance between two points, for agglomerative clustering.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Metric {
    /// Euclidean distance.
    L2,
    /// Manhattan (cityblock) distance.
    L1,
    /// 1 - cos(angle); points must not be all zero.
    Cosine,
}

/// How the distance between two clusters follows from their points'.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Linkage {
    /// Closest pair of points.
    Single,
    /// Farthest pair of points.
    Complete,
    /// Mean over all pairs (UPGMA).
    Average,
    /// Least increase of within-cluster variance; L2 only.
    Ward,
}

/// Options of [`agglomerative`]; `Default` is the library's (Ward, 2 clusters).
#[derive(Debug)]
pub struct Agglomerative<'a> {
    /// Point distance.
    pub metric: Metric,
    /// Cluster distance.
    pub linkage: Linkage,
    /// Cut where linkage distances reach this (> 0, with `n_clusters` 0), or 0 to cut by `n_clusters`.
    pub distance_threshold: f64,
    /// Clusters to cut into, or 0 when cutting by `distance_threshold`.
    pub n_clusters: i32,
    /// Cluster z-scores of the features.
    pub standardize: bool,
    /// 0: one per core; results do not depend on it.
    pub threads: i32,
    /// Most bytes the complete/average linkage distance matrix may take; 0: half the memory.
    pub memory_limit: u64,
    /// Called as merges progress (stage "agglomerative").
    pub progress: ProgressFn<'a>,
}

shared_fields!(Agglomerative<'a>, sys::pidail_agglomerative_def,
    |d| {
        metric: match d.metric {
            sys::PIDAIL_METRIC_L1 => Metric::L1,
            sys::PIDAIL_METRIC_COSINE => Metric::Cosine,
            _ => Metric::L2,
        },
        linkage: match d.linkage {
            sys::PIDAIL_LINKAGE_SINGLE => Linkage::Single,
            sys::PIDAIL_LINKAGE_COMPLETE => Linkage::Complete,
            sys::PIDAIL_LINKAGE_AVERAGE => Linkage::Average,
            _ => Linkage::Ward,
        },
        progress: ProgressFn::none(),
    },
    [distance_threshold, n_clusters, standardize, threads, memory_limit]
);

impl<'a> Agglomerative<'a> {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<Agglomerative<'a>> {
        // SAFETY: the def and its own def_init.
        Ok(Agglomerative::from_def(&unsafe { library_defaults(sys::pidail_agglomerative_def_init) }?))
    }

    /// Set the progress closure.
    pub fn with_progress<F: FnMut(&crate::Progress<'_>) -> bool + 'a>(mut self, callback: F) -> Agglomerative<'a> {
        self.progress = ProgressFn::new(callback);
        self
    }

    /// The C def, without its progress callback.
    pub(crate) fn to_def(&self) -> Result<sys::pidail_agglomerative_def> {
        // SAFETY: the def and its own def_init.
        let mut d = unsafe { library_defaults(sys::pidail_agglomerative_def_init) }?;
        self.copy_shared(&mut d);
        d.metric = match self.metric {
            Metric::L2 => sys::PIDAIL_METRIC_L2,
            Metric::L1 => sys::PIDAIL_METRIC_L1,
            Metric::Cosine => sys::PIDAIL_METRIC_COSINE,
        };
        d.linkage = match self.linkage {
            Linkage::Single => sys::PIDAIL_LINKAGE_SINGLE,
            Linkage::Complete => sys::PIDAIL_LINKAGE_COMPLETE,
            Linkage::Average => sys::PIDAIL_LINKAGE_AVERAGE,
            Linkage::Ward => sys::PIDAIL_LINKAGE_WARD,
        };
        Ok(d)
    }
}

default_from_library!(Agglomerative<'a>);

/// k-means with k-means++ seeding, as scikit-learn's `KMeans`.
pub fn kmeans(x: &Matrix<'_>, options: &KMeans<'_>) -> Result<Clustering> {
    let mut def = options.to_def(x.cols())?;
    let view = x.raw();
    let raw = options.progress.with_raw(|progress, user_data| {
        def.progress = progress;
        def.user_data = user_data;
        // SAFETY: the view was checked by Matrix, the def is complete.
        out_handle(|out| unsafe { sys::pidail_kmeans_fit(&view, &def, out) })
    })??;
    Ok(Clustering::from_raw(raw))
}

/// Agglomerative clustering: the whole dendrogram, cut by threshold or count.
pub fn agglomerative(x: &Matrix<'_>, options: &Agglomerative<'_>) -> Result<Clustering> {
    let mut def = options.to_def()?;
    let view = x.raw();
    let raw = options.progress.with_raw(|progress, user_data| {
        def.progress = progress;
        def.user_data = user_data;
        // SAFETY: the view was checked by Matrix, the def is complete.
        out_handle(|out| unsafe { sys::pidail_agglomerative_fit(&view, &def, out) })
    })??;
    Ok(Clustering::from_raw(raw))
}

/// How [`Clustering::cut`] cuts the dendrogram again.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Cut {
    /// Undo the merges at or above this linkage distance (> 0).
    Distance(f64),
    /// Cut into this many clusters (1 .. rows).
    Clusters(i32),
}

/// The result of a clustering: one label per point, centres, and for
/// agglomerative clusterings the dendrogram. It owns copies of everything it
/// needs, so the data it was fitted on may be dropped first.
pub struct Clustering {
    raw: NonNull<sys::pidail_clustering>,
}

// SAFETY: handles may move between threads and be freed on any; every
// `&self` method is a read of an immutable result.
unsafe impl Send for Clustering {}
unsafe impl Sync for Clustering {}

impl Clustering {
    fn from_raw(raw: NonNull<sys::pidail_clustering>) -> Clustering {
        Clustering { raw }
    }

    pub(crate) fn as_ptr(&self) -> *const sys::pidail_clustering {
        self.raw.as_ptr()
    }

    /// Number of points clustered.
    pub fn len(&self) -> usize {
        // SAFETY: a valid handle.
        to_usize(unsafe { sys::pidail_clustering_size(self.as_ptr()) })
    }

    /// Whether no points were clustered (never, for a successful fit).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Number of clusters.
    pub fn count(&self) -> usize {
        // SAFETY: a valid handle.
        usize::try_from(unsafe { sys::pidail_clustering_count(self.as_ptr()) }).unwrap_or(0)
    }

    /// Features per point of the data it was fitted on (and of the points
    /// `predict` takes).
    pub fn cols(&self) -> usize {
        // SAFETY: a valid handle.
        usize::try_from(unsafe { sys::pidail_clustering_dim(self.as_ptr()) }).unwrap_or(0)
    }

    /// One label per point, in `0 .. count()`.
    pub fn labels(&self) -> &[i32] {
        // SAFETY: len() labels, valid until the handle is freed.
        unsafe { borrowed_slice(sys::pidail_clustering_labels(self.as_ptr()), self.len()) }
    }

    /// Sum of squared distances from each point to its cluster's centre, in
    /// the space clustered (z-scores when standardized).
    pub fn inertia(&self) -> f64 {
        // SAFETY: a valid handle.
        unsafe { sys::pidail_clustering_inertia(self.as_ptr()) }
    }

    /// The `count() x cols()` centres (k-means) or cluster means
    /// (agglomerative), row-major, in the input's feature space.
    pub fn centers(&self) -> Result<Vec<f32>> {
        let mut out = vec![0.0f32; self.count() * self.cols()];
        // SAFETY: out holds the capacity passed.
        check(unsafe { sys::pidail_clustering_centers(self.as_ptr(), out.as_mut_ptr(), out.len()) })?;
        Ok(out)
    }

    /// The full dendrogram as scipy's linkage matrix: `len() - 1` rows of
    /// (cluster a, cluster b, distance, points in the merge). K-means
    /// clusterings have none ([`Status::Unsupported`](crate::Status::Unsupported)).
    pub fn dendrogram(&self) -> Result<Vec<[f64; 4]>> {
        let rows = self.len().saturating_sub(1);
        let mut flat = vec![0.0f64; 4 * rows];
        // A valid pointer even when there are no merges.
        let mut empty = [0.0f64; 4];
        let data = if flat.is_empty() { empty.as_mut_ptr() } else { flat.as_mut_ptr() };
        // SAFETY: data holds the capacity passed.
        check(unsafe { sys::pidail_clustering_dendrogram(self.as_ptr(), data, flat.len()) })?;
        Ok(flat.chunks_exact(4).map(|m| [m[0], m[1], m[2], m[3]]).collect())
    }

    /// A new clustering from the same dendrogram cut again (agglomerative only).
    pub fn cut(&self, cut: Cut) -> Result<Clustering> {
        let (threshold, n) = match cut {
            Cut::Distance(d) => (d, 0),
            Cut::Clusters(n) => (0.0, n),
        };
        // SAFETY: a valid handle and out-parameter.
        let raw = out_handle(|out| unsafe { sys::pidail_clustering_cut(self.as_ptr(), threshold, n, out) })?;
        Ok(Clustering::from_raw(raw))
    }

    /// The label of each row of `x`: the nearest centre (k-means) or cluster
    /// mean (agglomerative), after the fit's scaling.
    pub fn predict(&self, x: &Matrix<'_>) -> Result<Vec<i32>> {
        let view = x.raw();
        let mut labels = vec![0i32; x.rows()];
        let mut empty = [0i32; 1];
        let data = if labels.is_empty() { empty.as_mut_ptr() } else { labels.as_mut_ptr() };
        // SAFETY: the view was checked by Matrix; data holds the capacity passed.
        check(unsafe { sys::pidail_clustering_predict(self.as_ptr(), &view, data, labels.len()) })?;
        Ok(labels)
    }
}

impl Drop for Clustering {
    fn drop(&mut self) {
        // SAFETY: owned, freed once.
        unsafe { sys::pidail_clustering_free(self.raw.as_ptr()) }
    }
}

impl fmt::Debug for Clustering {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Clustering")
            .field("points", &self.len())
            .field("clusters", &self.count())
            .field("cols", &self.cols())
            .field("inertia", &self.inertia())
            .finish()
    }
}
