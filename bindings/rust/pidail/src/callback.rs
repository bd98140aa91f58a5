//! What crosses back from Rust code the library calls (progress closures,
//! host environments and policies, destructors): panics and host errors.
//!
//! A panic must not unwind into C. Every callback runs under `catch_unwind`;
//! a caught panic is parked in a thread-local slot, the callback tells the
//! library to stop (a non-zero status), and the wrapper of the library call
//! resumes the panic once C has returned (`error::check`). The library runs
//! host callbacks on the thread that made the call, so the slot is that
//! thread's. A host callback's [`Error`] goes back to C as its status code;
//! its message waits in a second slot and is appended to the library's
//! message of the failed call.

use crate::error::Error;
use pidail_sys as sys;
use std::any::Any;
use std::cell::RefCell;
use std::panic::{self, AssertUnwindSafe};

thread_local! {
    static PENDING_PANIC: RefCell<Option<Box<dyn Any + Send>>> = const { RefCell::new(None) };
    static HOST_MESSAGE: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Parks a caught panic; the first one wins if several happen in one call.
pub(crate) fn store_panic(payload: Box<dyn Any + Send>) {
    // try_with: a destructor may run while the thread's locals are torn down;
    // the panic is then dropped rather than aborting the process.
    let _ = PENDING_PANIC.try_with(|slot| {
        let mut slot = slot.borrow_mut();
        if slot.is_none() {
            *slot = Some(payload);
        }
    });
}

/// Resumes a panic parked by a callback during the call that just returned.
pub(crate) fn resume_pending_panic() {
    let payload = PENDING_PANIC.try_with(|slot| slot.borrow_mut().take()).ok().flatten();
    if let Some(payload) = payload {
        panic::resume_unwind(payload);
    }
}

/// Resumes a parked panic unless the thread is already unwinding (a second
/// panic would abort); for `Drop` impls, whose destroy callbacks may panic.
pub(crate) fn resume_pending_panic_in_drop() {
    if !std::thread::panicking() {
        resume_pending_panic();
    }
}

pub(crate) fn take_host_message() -> Option<String> {
    HOST_MESSAGE.try_with(|slot| slot.borrow_mut().take()).ok().flatten()
}

fn store_host_message(message: String) {
    let _ = HOST_MESSAGE.try_with(|slot| *slot.borrow_mut() = Some(message));
}

/// Runs a host callback body and gives C its status: `PIDAIL_OK`, the code of
/// the host's error, or `PIDAIL_ECANCELLED` after a panic.
pub(crate) fn status_of<F: FnOnce() -> crate::Result<()>>(body: F) -> sys::pidail_status {
    match panic::catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => sys::PIDAIL_OK,
        Ok(Err(error)) => host_error_code(error),
        Err(payload) => {
            store_panic(payload);
            sys::PIDAIL_ECANCELLED
        }
    }
}

/// Runs a destructor body, parking its panic for the handle's `Drop`.
pub(crate) fn guard_destroy<F: FnOnce()>(body: F) {
    if let Err(payload) = panic::catch_unwind(AssertUnwindSafe(body)) {
        store_panic(payload);
    }
}

fn host_error_code(error: Error) -> sys::pidail_status {
    let code = error.status.code();
    if !error.message.is_empty() {
        store_host_message(error.message);
    }
    // A host error must read as a failure to C, whatever status it was built with.
    if code < 0 {
        code
    } else {
        sys::PIDAIL_ERROR
    }
}
