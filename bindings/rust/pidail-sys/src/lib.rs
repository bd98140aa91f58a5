//! Raw declarations of the pidail C API (`include/pidail/*.h`), one module per
//! header, all re-exported here under their C names.
//!
//! Everything follows the headers exactly: every struct is `#[repr(C)]` with
//! the C field order and types (C `bool` is Rust `bool`, a C enum is an `i32`
//! type alias with `pub const` values, function pointers are
//! `Option<unsafe extern "C" fn(...)>`), and every exported function is
//! declared. `tests/layout.rs` checks the structs against the C compiler's
//! layout and the declarations against the headers.
//!
//! Nothing here is safe to call without reading the header's contract; the
//! `pidail` crate is the safe interface. The conventions of the whole API
//! (status codes, def structs, ownership, threads) are in `base.h`.
#![allow(non_camel_case_types)]

mod base;
mod cluster;
mod dataset;
mod demo;
mod env;
mod errors;
mod experiment;
mod learn;
mod prune;
mod version;

pub use base::*;
pub use cluster::*;
pub use dataset::*;
pub use demo::*;
pub use env::*;
pub use errors::*;
pub use experiment::*;
pub use learn::*;
pub use prune::*;
pub use version::*;

/// Declares an opaque C handle type: zero-sized, not constructible, and
/// neither `Send`, `Sync` nor `Unpin` (only ever used behind raw pointers).
macro_rules! opaque_handle {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[repr(C)]
        pub struct $name {
            _private: [u8; 0],
            _marker: std::marker::PhantomData<(*mut u8, std::marker::PhantomPinned)>,
        }
    };
}
pub(crate) use opaque_handle;
