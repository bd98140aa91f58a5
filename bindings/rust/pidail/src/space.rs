//! Observation and action spaces, as Gymnasium describes them.

use crate::error::{check, invalid, Result};
use crate::handle::borrowed_slice;
use pidail_sys as sys;
use std::mem::size_of;

/// An observation or action space. Owned: the bounds are copied out of the
/// library, so a `Space` outlives the handle it came from.
#[derive(Debug, Clone, PartialEq)]
pub enum Space {
    /// Actions `0 .. n - 1`.
    Discrete {
        /// Number of actions.
        n: i32,
    },
    /// `low.len()` float values, each between its bounds (which may be infinite).
    Box {
        /// Lower bounds, one per value.
        low: Vec<f32>,
        /// Upper bounds, one per value.
        high: Vec<f32>,
    },
}

impl Space {
    /// `Discrete(n)`.
    pub fn discrete(n: i32) -> Space {
        Space::Discrete { n }
    }

    /// A box with these bounds (the library checks them when it copies the space).
    pub fn bounded(low: Vec<f32>, high: Vec<f32>) -> Space {
        Space::Box { low, high }
    }

    /// Whether actions are indices.
    pub fn is_discrete(&self) -> bool {
        matches!(self, Space::Discrete { .. })
    }

    /// Floats one value of the space takes: the box's dimension, or 1 (the
    /// index as a float) for a discrete space.
    pub fn size(&self) -> usize {
        match self {
            Space::Discrete { .. } => 1,
            Space::Box { low, .. } => low.len(),
        }
    }

    /// A space the library described.
    ///
    /// # Safety
    /// A box's `low` and `high` must point to `dim` floats.
    pub(crate) unsafe fn from_raw(raw: &sys::pidail_space) -> Space {
        if raw.kind == sys::PIDAIL_SPACE_DISCRETE {
            return Space::Discrete { n: raw.n };
        }
        let dim = usize::try_from(raw.dim).unwrap_or(0);
        Space::Box { low: borrowed_slice(raw.low, dim).to_vec(), high: borrowed_slice(raw.high, dim).to_vec() }
    }

    /// The space a library call describes: `describe` fills the struct it is
    /// given (its struct_size set) and returns the call's status.
    pub(crate) fn described_by(describe: impl FnOnce(&mut sys::pidail_space) -> sys::pidail_status) -> Result<Space> {
        let mut raw = Space::raw_out();
        check(describe(&mut raw))?;
        // SAFETY: on success the library set a box's bounds to `dim` floats,
        // which are copied at once.
        Ok(unsafe { Space::from_raw(&raw) })
    }

    /// An empty struct for the library to fill, with its struct_size set.
    pub(crate) fn raw_out() -> sys::pidail_space {
        sys::pidail_space { struct_size: size_of::<sys::pidail_space>() as u32, ..Default::default() }
    }

    /// This space for the library; the pointers borrow `self`.
    pub(crate) fn to_raw(&self, what: &str) -> Result<sys::pidail_space> {
        let mut raw = Space::raw_out();
        match self {
            Space::Discrete { n } => {
                raw.kind = sys::PIDAIL_SPACE_DISCRETE;
                raw.n = *n;
                raw.dim = 1;
            }
            Space::Box { low, high } => {
                if low.len() != high.len() {
                    return Err(invalid(format!(
                        "{} has {} lower bounds but {} upper bounds",
                        what,
                        low.len(),
                        high.len()
                    )));
                }
                raw.kind = sys::PIDAIL_SPACE_BOX;
                raw.dim = i32::try_from(low.len())
                    .map_err(|_| invalid(format!("{} has {} dimensions, too many", what, low.len())))?;
                raw.low = low.as_ptr();
                raw.high = high.as_ptr();
            }
        }
        Ok(raw)
    }
}
