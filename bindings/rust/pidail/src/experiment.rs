//! The with/without-pruning experiment, configured in JSON (docs/experiments.md).
//!
//! **Experimental.** This is the C API's experimental tier
//! (`pidail/experiment.h`, which C code includes only with
//! `PIDAIL_EXPERIMENTAL` defined; docs/design.md, "Stability"): these
//! functions and the configuration's fields may change in any minor release,
//! and [`ABI_VERSION`](crate::ABI_VERSION) does not cover them.
//!
//! ```no_run
//! # fn main() -> pidail::Result<()> {
//! let config = r#"{"seeds": 2, "learner": {"kind": "bc", "epochs": 3}}"#;
//! pidail::experiment::check(config, Some("quick.json"))?;
//! pidail::experiment::run_with_progress(config, Some("quick.json"), "results", |p| {
//!     eprintln!("{} of {} runs", p.done(), p.total());
//!     true
//! })?;
//! # Ok(())
//! # }
//! ```

use crate::error::{check as check_status, Result};
use crate::progress::{self, Progress};
use crate::strings::{c_path, c_string, c_string_opt, ptr_or_null};
use pidail_sys as sys;
use std::path::Path;

/// Check a configuration without running it; an invalid field is
/// [`Status::InvalidArgument`](crate::Status::InvalidArgument) naming its path.
/// `source` names the configuration in messages (a file name, say).
///
/// Experimental, like the whole module.
pub fn check(config_json: &str, source: Option<&str>) -> Result<()> {
    let config = c_string(config_json, "config_json")?;
    let source = c_string_opt(source, "source")?;
    // SAFETY: NUL-terminated strings, source may be NULL.
    check_status(unsafe { sys::pidail_experiment_check(config.as_ptr(), ptr_or_null(&source)) })
}

/// Run an experiment and write its results folder (config.json, runs.csv,
/// curves.csv, results.json, summary.md) into `output_dir`.
///
/// Experimental, like the whole module.
pub fn run(config_json: &str, source: Option<&str>, output_dir: impl AsRef<Path>) -> Result<()> {
    let config = c_string(config_json, "config_json")?;
    let source = c_string_opt(source, "source")?;
    let dir = c_path(output_dir.as_ref(), "output_dir")?;
    // SAFETY: NUL-terminated strings, source may be NULL, no callback.
    check_status(unsafe {
        sys::pidail_experiment_run(config.as_ptr(), ptr_or_null(&source), dir.as_ptr(), None, std::ptr::null_mut())
    })
}

/// [`run`] reporting to `progress` (stage "experiment": runs done of runs
/// planned, also during each run). Returning `false` stops the experiment:
/// the runs finished so far are written and the call fails with
/// [`Status::Cancelled`](crate::Status::Cancelled).
///
/// Experimental, like the whole module.
pub fn run_with_progress<F: FnMut(&Progress<'_>) -> bool>(
    config_json: &str,
    source: Option<&str>,
    output_dir: impl AsRef<Path>,
    mut progress: F,
) -> Result<()> {
    let config = c_string(config_json, "config_json")?;
    let source = c_string_opt(source, "source")?;
    let dir = c_path(output_dir.as_ref(), "output_dir")?;
    progress::with_callback(&mut progress, |function, user_data| {
        // SAFETY: NUL-terminated strings, source may be NULL; the callback
        // and its data live for the call.
        check_status(unsafe {
            sys::pidail_experiment_run(config.as_ptr(), ptr_or_null(&source), dir.as_ptr(), function, user_data)
        })
    })
}
