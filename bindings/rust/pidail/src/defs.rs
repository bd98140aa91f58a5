//! Filling the library's def structs with the library's own defaults.

use crate::error::{check, Result};
use std::mem::{size_of, MaybeUninit};

/// Runs `pidail_<x>_def_init` on a fresh def of this crate's size.
///
/// # Safety
/// `T` must be a C def struct of pidail-sys for which all-zero bytes are a
/// valid value (integers, floats, `bool`s, raw pointers and optional function
/// pointers only), and `init` its def_init function.
pub(crate) unsafe fn library_defaults<T>(init: unsafe extern "C" fn(*mut T, usize) -> i32) -> Result<T> {
    let mut def = MaybeUninit::<T>::zeroed();
    check(init(def.as_mut_ptr(), size_of::<T>()))?;
    Ok(def.assume_init())
}

/// `Default` for an option struct: its `try_default`, or a panic with the
/// library's message (which happens only with a library older than the
/// headers this crate was written for).
macro_rules! default_from_library {
    ($name:ident $(<$lt:lifetime>)?) => {
        impl$(<$lt>)? Default for $name $(<$lt>)? {
            /// The library's defaults (`try_default`).
            ///
            /// # Panics
            /// If the library refuses this crate's def struct: a library
            /// older than the headers these bindings follow.
            fn default() -> Self {
                Self::try_default().unwrap_or_else(|e| panic!("{}", e))
            }
        }
    };
}
pub(crate) use default_from_library;
