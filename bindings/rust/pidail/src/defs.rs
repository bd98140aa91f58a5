//! Filling the library's def structs with the library's own defaults, and
//! moving the fields an option struct shares with its def.

use crate::error::{check, Result};
use std::mem::size_of;

/// Runs `pidail_<x>_def_init` on a fresh def of this crate's size.
///
/// # Safety
/// `init` must be the def_init function of the def struct `T`.
pub(crate) unsafe fn library_defaults<T: Default>(init: unsafe extern "C" fn(*mut T, usize) -> i32) -> Result<T> {
    // pidail-sys's Default is all zeroes, which def_init overwrites.
    let mut def = T::default();
    check(init(&mut def, size_of::<T>()))?;
    Ok(def)
}

/// The fields an option struct shares with its C def (same name, same
/// type), listed once: `from_def` builds the option struct from a def, those
/// fields copied and the others given as `|d| { field: expression, ... }`;
/// `copy_shared` writes those fields into a def. A leading visibility
/// (`pub(super) Name`) gives both functions that visibility, for an option
/// part that other modules' option structs embed.
macro_rules! shared_fields {
    (
        $vis:vis $name:ident $(<$lt:lifetime>)?, $def:ty,
        |$d:ident| { $($other:ident: $value:expr),* $(,)? },
        [$($field:ident),* $(,)?]
    ) => {
        impl$(<$lt>)? $name$(<$lt>)? {
            $vis fn from_def($d: &$def) -> Self {
                $name { $($field: $d.$field,)* $($other: $value,)* }
            }

            $vis fn copy_shared(&self, def: &mut $def) {
                $(def.$field = self.$field;)*
            }
        }
    };
}
pub(crate) use shared_fields;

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
