//! `pidail/prune.h`: the four PIDAIL pruners and their reports.

use crate::base::{pidail_progress_fn, pidail_status};
use crate::cluster::{pidail_agglomerative_def, pidail_kmeans_def};
use crate::dataset::pidail_dataset;
use std::os::raw::c_void;

/// `enum pidail_prune_method`.
pub type pidail_prune_method = i32;
pub const PIDAIL_PRUNE_GROUP_DISPERSION: pidail_prune_method = 0;
pub const PIDAIL_PRUNE_OUTCOME_DISPERSION: pidail_prune_method = 1;
pub const PIDAIL_PRUNE_ACTION_VALUE: pidail_prune_method = 2;
pub const PIDAIL_PRUNE_ACTION_FREQUENCY: pidail_prune_method = 3;

/// `enum pidail_dispersion`.
pub type pidail_dispersion = i32;
pub const PIDAIL_DISPERSION_VARIANCE: pidail_dispersion = 0;
pub const PIDAIL_DISPERSION_ENTROPY: pidail_dispersion = 1;

/// `enum pidail_value_source`.
pub type pidail_value_source = i32;
pub const PIDAIL_VALUE_RETURNS: pidail_value_source = 0;
pub const PIDAIL_VALUE_FITTED_Q: pidail_value_source = 1;

/// Options of `pidail_prune`; fill with `pidail_prune_def_init`.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_prune_def {
    pub struct_size: u32,
    pub method: pidail_prune_method,
    pub measure: pidail_dispersion,
    pub percentile: f64,
    pub horizon: i32,
    pub min_group_size: i32,
    pub value_source: pidail_value_source,
    pub gamma: f64,
    pub threads: i32,
    pub progress: pidail_progress_fn,
    pub user_data: *mut c_void,
    pub gate_percentile: f64,
    pub seed: u64,
    pub fitted_q_steps: i64,
}

/// `enum pidail_group_decision`.
pub type pidail_group_decision = i32;
pub const PIDAIL_GROUP_KEPT: pidail_group_decision = 0;
pub const PIDAIL_GROUP_REMOVED: pidail_group_decision = 1;
pub const PIDAIL_GROUP_THINNED: pidail_group_decision = 2;
pub const PIDAIL_GROUP_TOO_SMALL: pidail_group_decision = 3;
pub const PIDAIL_GROUP_EMPTY: pidail_group_decision = 4;

/// One group of a prune report (the caller sets `struct_size`).
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_prune_group {
    pub struct_size: u32,
    pub size: i64,
    pub kept: i64,
    pub score: f64,
    pub pruned: bool,
    pub decision: pidail_group_decision,
    pub cut: f64,
}

/// How well the removals match the ground truth (the caller sets `struct_size`).
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct pidail_prune_quality {
    pub struct_size: u32,
    pub true_pos: i64,
    pub false_pos: i64,
    pub true_neg: i64,
    pub false_neg: i64,
    pub precision: f64,
    pub recall: f64,
    pub f1: f64,
}

crate::opaque_handle!(
    /// Opaque result of `pidail_prune`; release with `pidail_prune_report_free`.
    pidail_prune_report
);

extern "C" {
    pub fn pidail_prune_def_init(def: *mut pidail_prune_def, size: usize) -> pidail_status;
    pub fn pidail_prune(
        ds: *const pidail_dataset,
        labels: *const i32,
        n: usize,
        def: *const pidail_prune_def,
        out: *mut *mut pidail_prune_report,
    ) -> pidail_status;
    pub fn pidail_prune_report_keep(r: *const pidail_prune_report) -> *const u8;
    pub fn pidail_prune_report_size(r: *const pidail_prune_report) -> i64;
    pub fn pidail_prune_report_kept(r: *const pidail_prune_report) -> i64;
    pub fn pidail_prune_report_group_count(r: *const pidail_prune_report) -> i32;
    pub fn pidail_prune_report_threshold(r: *const pidail_prune_report) -> f64;
    pub fn pidail_prune_report_group(
        r: *const pidail_prune_report,
        g: i32,
        out: *mut pidail_prune_group,
    ) -> pidail_status;
    pub fn pidail_prune_report_quality(
        r: *const pidail_prune_report,
        ds: *const pidail_dataset,
        out: *mut pidail_prune_quality,
    ) -> pidail_status;
    pub fn pidail_prune_report_free(r: *mut pidail_prune_report);
    pub fn pidail_prune_with_kmeans(
        ds: *const pidail_dataset,
        kmeans: *const pidail_kmeans_def,
        prune: *const pidail_prune_def,
        pruned_out: *mut *mut pidail_dataset,
        report_out: *mut *mut pidail_prune_report,
    ) -> pidail_status;
    pub fn pidail_prune_with_agglomerative(
        ds: *const pidail_dataset,
        agglomerative: *const pidail_agglomerative_def,
        prune: *const pidail_prune_def,
        pruned_out: *mut *mut pidail_dataset,
        report_out: *mut *mut pidail_prune_report,
    ) -> pidail_status;
}
