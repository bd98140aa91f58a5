//! `pidail/cluster.h`: k-means and agglomerative clustering.

use crate::base::{pidail_progress_fn, pidail_status};
use crate::dataset::pidail_dataset;
use std::os::raw::c_void;

/// A borrowed read-only float matrix: element (i, j) is `data[i * row_stride + j * col_stride]`.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_matrix_view {
    pub data: *const f32,
    pub rows: i64,
    pub cols: i64,
    pub row_stride: i64,
    pub col_stride: i64,
}

/// `enum pidail_metric`.
pub type pidail_metric = i32;
pub const PIDAIL_METRIC_L2: pidail_metric = 0;
pub const PIDAIL_METRIC_L1: pidail_metric = 1;
pub const PIDAIL_METRIC_COSINE: pidail_metric = 2;

/// `enum pidail_linkage`.
pub type pidail_linkage = i32;
pub const PIDAIL_LINKAGE_SINGLE: pidail_linkage = 0;
pub const PIDAIL_LINKAGE_COMPLETE: pidail_linkage = 1;
pub const PIDAIL_LINKAGE_AVERAGE: pidail_linkage = 2;
pub const PIDAIL_LINKAGE_WARD: pidail_linkage = 3;

/// `enum pidail_kmeans_algorithm`.
pub type pidail_kmeans_algorithm = i32;
pub const PIDAIL_KMEANS_AUTO: pidail_kmeans_algorithm = 0;
pub const PIDAIL_KMEANS_LLOYD: pidail_kmeans_algorithm = 1;
pub const PIDAIL_KMEANS_HAMERLY: pidail_kmeans_algorithm = 2;

/// Options of `pidail_kmeans_fit`; fill with `pidail_kmeans_def_init`.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_kmeans_def {
    pub struct_size: u32,
    pub k: i32,
    pub n_init: i32,
    pub max_iter: i32,
    pub tol: f64,
    pub seed: u64,
    pub standardize: bool,
    pub threads: i32,
    pub progress: pidail_progress_fn,
    pub user_data: *mut c_void,
    pub algorithm: pidail_kmeans_algorithm,
    pub init: *const f32,
}

/// Options of `pidail_agglomerative_fit`; fill with `pidail_agglomerative_def_init`.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_agglomerative_def {
    pub struct_size: u32,
    pub metric: pidail_metric,
    pub linkage: pidail_linkage,
    pub distance_threshold: f64,
    pub n_clusters: i32,
    pub standardize: bool,
    pub threads: i32,
    pub progress: pidail_progress_fn,
    pub user_data: *mut c_void,
    pub memory_limit: u64,
}

crate::opaque_handle!(
    /// Opaque result of a clustering; release with `pidail_clustering_free`.
    pidail_clustering
);

extern "C" {
    pub fn pidail_kmeans_def_init(def: *mut pidail_kmeans_def, size: usize) -> pidail_status;
    pub fn pidail_agglomerative_def_init(def: *mut pidail_agglomerative_def, size: usize) -> pidail_status;
    pub fn pidail_kmeans_fit(
        x: *const pidail_matrix_view,
        def: *const pidail_kmeans_def,
        out: *mut *mut pidail_clustering,
    ) -> pidail_status;
    pub fn pidail_agglomerative_fit(
        x: *const pidail_matrix_view,
        def: *const pidail_agglomerative_def,
        out: *mut *mut pidail_clustering,
    ) -> pidail_status;
    pub fn pidail_clustering_size(c: *const pidail_clustering) -> i64;
    pub fn pidail_clustering_dim(c: *const pidail_clustering) -> i32;
    pub fn pidail_clustering_count(c: *const pidail_clustering) -> i32;
    pub fn pidail_clustering_labels(c: *const pidail_clustering) -> *const i32;
    pub fn pidail_clustering_inertia(c: *const pidail_clustering) -> f64;
    pub fn pidail_clustering_centers(c: *const pidail_clustering, out: *mut f32, capacity: usize) -> pidail_status;
    pub fn pidail_clustering_dendrogram(c: *const pidail_clustering, z_out: *mut f64, capacity: usize)
        -> pidail_status;
    pub fn pidail_clustering_cut(
        c: *const pidail_clustering,
        distance_threshold: f64,
        n_clusters: i32,
        out: *mut *mut pidail_clustering,
    ) -> pidail_status;
    pub fn pidail_clustering_predict(
        c: *const pidail_clustering,
        x: *const pidail_matrix_view,
        labels_out: *mut i32,
        capacity: usize,
    ) -> pidail_status;
    pub fn pidail_clustering_free(c: *mut pidail_clustering);
    pub fn pidail_dataset_observations(ds: *const pidail_dataset, out: *mut pidail_matrix_view) -> pidail_status;
}
