//! Progress reports of long calls, and the closures that receive them.

use crate::callback;
use crate::error::{Error, Result, Status};
use crate::handle::out_handle;
use crate::policy::Policy;
use pidail_sys as sys;
use std::cell::RefCell;
use std::ffi::CStr;
use std::fmt;
use std::mem::size_of;
use std::os::raw::{c_char, c_void};
use std::panic::{self, AssertUnwindSafe};

/// One report of a long call (k-means iterations, BC epochs, DQfD steps, ...),
/// borrowed for the duration of the callback.
pub struct Progress<'a> {
    raw: &'a sys::pidail_progress,
}

impl<'a> Progress<'a> {
    /// The stage reporting: "kmeans", "kmeans_seeding", "agglomerative", "prune", "bc", "tabular", "dqfd", "sqil",
    /// "sac", "sqil_sac", "ppo", "gail", "experiment".
    pub fn stage(&self) -> &'a str {
        c_text(self.raw.stage)
    }

    /// Units finished: iterations, epochs, steps, runs.
    pub fn done(&self) -> i64 {
        self.raw.done
    }

    /// Units planned; 0 when unknown.
    pub fn total(&self) -> i64 {
        self.raw.total
    }

    /// The report's metrics as (name, value) pairs, e.g. ("loss", 0.31).
    pub fn metrics(&self) -> impl Iterator<Item = (&'a str, f64)> + 'a {
        let raw = self.raw;
        let n = if raw.metric_names.is_null() || raw.metric_values.is_null() {
            0
        } else {
            usize::try_from(raw.n_metrics).unwrap_or(0)
        };
        (0..n).map(move |i| {
            // SAFETY: the library passes n_metrics names and values, valid
            // during the callback, which 'a does not outlive.
            unsafe { (c_text(*raw.metric_names.add(i)), *raw.metric_values.add(i)) }
        })
    }

    /// The value of the metric called `name`, if this report has it.
    pub fn metric(&self, name: &str) -> Option<f64> {
        self.metrics().find(|(n, _)| *n == name).map(|(_, v)| v)
    }

    /// Whether this report lends a policy: a learner's report that carries
    /// "eval_return" does (see [`policy`](Progress::policy)).
    pub fn has_policy(&self) -> bool {
        !self.lent_policy().is_null()
    }

    /// In a learner's report that carries "eval_return": the policy it just
    /// evaluated, as a [`Policy`] of its own (a second handle on the same
    /// immutable policy, `pidail_policy_clone`), so it stays valid after the
    /// callback and the call: act with it, evaluate it, or save it as a
    /// checkpoint of the run. `Ok(None)` in every other report, and from a
    /// library whose reports predate the field. Each call makes a new handle.
    pub fn policy(&self) -> Result<Option<Policy>> {
        let lent = self.lent_policy();
        if lent.is_null() {
            return Ok(None);
        }
        // SAFETY: the library lends a valid handle for the callback, which
        // 'a does not outlive; the clone is ours.
        let raw = out_handle(|out| unsafe { sys::pidail_policy_clone(lent, out) })?;
        Policy::from_raw(raw).map(Some)
    }

    /// The report's `policy`, or NULL when its `struct_size` does not reach
    /// the field (a library older than the field).
    fn lent_policy(&self) -> *const sys::pidail_policy {
        if (self.raw.struct_size as usize) < policy_end() {
            return std::ptr::null();
        }
        self.raw.policy
    }
}

/// The bytes of a `pidail_progress` up to the end of its `policy` field.
fn policy_end() -> usize {
    // Measured on a local value (offset_of! needs a newer Rust than this crate's minimum).
    let probe = sys::pidail_progress::default();
    let start = &probe as *const sys::pidail_progress as usize;
    let field = &probe.policy as *const *const sys::pidail_policy as usize;
    field - start + size_of::<*const sys::pidail_policy>()
}

impl fmt::Debug for Progress<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Progress")
            .field("stage", &self.stage())
            .field("done", &self.done())
            .field("total", &self.total())
            .field("metrics", &self.metrics().collect::<Vec<_>>())
            .field("has_policy", &self.has_policy())
            .finish()
    }
}

fn c_text<'a>(text: *const c_char) -> &'a str {
    if text.is_null() {
        return "";
    }
    // SAFETY: the library's strings are NUL-terminated and outlive the callback.
    unsafe { CStr::from_ptr(text) }.to_str().unwrap_or("")
}

/// The closure type a progress callback is: return `true` to go on, `false`
/// to cancel the call (which then fails with [`Status::Cancelled`]).
type Callback<'a> = dyn FnMut(&Progress<'_>) -> bool + 'a;

/// An optional progress closure, for the `progress` field of the option
/// structs. `ProgressFn::default()` is none.
///
/// ```
/// # use pidail::{KMeans, ProgressFn};
/// let mut iterations = 0;
/// let km = KMeans {
///     k: 3,
///     progress: ProgressFn::new(|p| {
///         iterations = p.done();
///         true
///     }),
///     ..Default::default()
/// };
/// # drop(km);
/// ```
///
/// A panic inside the closure stops the library call and resumes once the
/// call has returned, so it propagates as if the library were Rust.
#[derive(Default)]
pub struct ProgressFn<'a> {
    callback: Option<RefCell<Box<Callback<'a>>>>,
}

impl<'a> ProgressFn<'a> {
    /// Report progress to `callback`.
    pub fn new<F: FnMut(&Progress<'_>) -> bool + 'a>(callback: F) -> ProgressFn<'a> {
        ProgressFn { callback: Some(RefCell::new(Box::new(callback))) }
    }

    /// No callback.
    pub fn none() -> ProgressFn<'a> {
        ProgressFn { callback: None }
    }

    /// Whether a closure is set.
    pub fn is_set(&self) -> bool {
        self.callback.is_some()
    }

    /// [`with_raw`](ProgressFn::with_raw) for an optional def: no callback without one.
    pub(crate) fn with_raw_opt<R>(
        progress: Option<&ProgressFn<'_>>,
        body: impl FnOnce(sys::pidail_progress_fn, *mut c_void) -> R,
    ) -> Result<R> {
        match progress {
            Some(p) => p.with_raw(body),
            None => Ok(body(None, std::ptr::null_mut())),
        }
    }

    /// Runs `body` with the callback and user data to put into a C def. The
    /// closure stays borrowed for the whole call, so an option struct reused
    /// from inside its own callback is refused instead of aliased.
    pub(crate) fn with_raw<R>(&self, body: impl FnOnce(sys::pidail_progress_fn, *mut c_void) -> R) -> Result<R> {
        let cell = match &self.callback {
            None => return Ok(body(None, std::ptr::null_mut())),
            Some(cell) => cell,
        };
        let mut guard = cell.try_borrow_mut().map_err(|_| {
            Error::new(
                Status::State,
                "this progress callback is already running (options reused inside their own callback)",
            )
        })?;
        Ok(with_callback(&mut **guard, body))
    }
}

impl fmt::Debug for ProgressFn<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(if self.is_set() { "ProgressFn(set)" } else { "ProgressFn(none)" })
    }
}

/// Runs `body` with `callback` as a C progress function and its user data.
pub(crate) fn with_callback<R>(
    callback: &mut Callback<'_>,
    body: impl FnOnce(sys::pidail_progress_fn, *mut c_void) -> R,
) -> R {
    // The user data is a pointer to the fat `&mut dyn FnMut` on this stack
    // frame, which outlives the call made in `body`.
    let mut callback: &mut Callback<'_> = callback;
    let user_data = &mut callback as *mut &mut Callback<'_> as *mut c_void;
    body(Some(trampoline), user_data)
}

unsafe extern "C" fn trampoline(progress: *const sys::pidail_progress, user_data: *mut c_void) -> sys::pidail_status {
    // SAFETY: user_data is the pointer with_callback made, alive during the
    // call; the library passes a valid report, alive during this callback.
    let callback = &mut *(user_data as *mut &mut Callback<'_>);
    let report = Progress { raw: &*progress };
    match panic::catch_unwind(AssertUnwindSafe(|| callback(&report))) {
        Ok(true) => 0,
        Ok(false) => 1,
        Err(payload) => {
            callback::store_panic(payload);
            1
        }
    }
}
