//! Demonstration datasets: episodes of transitions, stored by column.

use crate::error::{check, invalid, shape, Result};
use crate::handle::{borrowed_slice, out_handle, to_usize};
use crate::matrix::Matrix;
use crate::strings::c_path;
use pidail_sys as sys;
use std::fmt;
use std::mem::size_of;
use std::os::raw::c_void;
use std::path::Path;
use std::ptr::{self, NonNull};

/// Whether actions are indices into a finite set or real vectors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ActionKind {
    /// One `i32` index per step.
    Discrete,
    /// `action_dim` floats per step.
    Continuous,
}

impl ActionKind {
    fn raw(self) -> sys::pidail_action_kind {
        match self {
            ActionKind::Discrete => sys::PIDAIL_ACTION_DISCRETE,
            ActionKind::Continuous => sys::PIDAIL_ACTION_CONTINUOUS,
        }
    }
}

/// A column of actions: indices, or `action_dim` floats per step, row-major.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Actions<'a> {
    /// One index per step.
    Discrete(&'a [i32]),
    /// `steps x action_dim` floats.
    Continuous(&'a [f32]),
}

/// One episode to append with [`Dataset::add_episode`]: T steps.
#[derive(Debug, Clone, Copy)]
pub struct Episode<'a> {
    /// T + 1 observations s_0 .. s_T, row-major, `(T + 1) x obs_dim`.
    pub obs: &'a [f32],
    /// T actions, of the dataset's kind.
    pub actions: Actions<'a>,
    /// T rewards; r_t follows a_t. Its length is T.
    pub rewards: &'a [f32],
    /// Whether s_T is terminal; `false` means the episode was cut short (truncated).
    pub terminated: bool,
    /// Who acted, 0 or more.
    pub demonstrator_id: i32,
    /// T flags (0 or 1): whether a_t deviated from the clean expert. A
    /// dataset has them for every episode or for none.
    pub deviated: Option<&'a [u8]>,
}

/// A dataset of demonstrations. Freed on drop; clusterings, reports and
/// datasets made from it do not borrow it.
pub struct Dataset {
    raw: NonNull<sys::pidail_dataset>,
}

// SAFETY: distinct handles may be used from distinct threads, and `_free` may
// run on any thread (base.h); `&self` methods are the reads dataset.h allows
// from several threads at once (view, select, save, observations), while the
// writes (add_episode, append) take `&mut self`.
unsafe impl Send for Dataset {}
unsafe impl Sync for Dataset {}

impl Dataset {
    /// An empty dataset of `obs_dim`-long observations and actions of `kind`:
    /// `action_dim_or_count` is the number of discrete actions or the length
    /// of a continuous action.
    pub fn new(obs_dim: i32, kind: ActionKind, action_dim_or_count: i32) -> Result<Dataset> {
        // SAFETY: out is a valid out-parameter.
        out_handle(|out| unsafe { sys::pidail_dataset_create(out, obs_dim, kind.raw(), action_dim_or_count) })
            .map(Dataset::from_raw)
    }

    /// Load a pidail `.npz`, a Minari HDF5 dataset or a D4RL HDF5 file, with defaults.
    pub fn load(path: impl AsRef<Path>) -> Result<Dataset> {
        let path = c_path(path.as_ref(), "path")?;
        // SAFETY: path is NUL-terminated; a NULL def means the defaults; out is
        // a valid out-parameter.
        out_handle(|out| unsafe { sys::pidail_dataset_load(path.as_ptr(), ptr::null(), out) }).map(Dataset::from_raw)
    }

    /// Load with options (format, memory limit, episode length for D4RL files).
    pub fn load_with(path: impl AsRef<Path>, options: &DatasetLoad) -> Result<Dataset> {
        let path = c_path(path.as_ref(), "path")?;
        let def = options.to_def()?;
        // SAFETY: path is NUL-terminated, def initialised by def_init.
        out_handle(|out| unsafe { sys::pidail_dataset_load(path.as_ptr(), &def, out) }).map(Dataset::from_raw)
    }

    pub(crate) fn from_raw(raw: NonNull<sys::pidail_dataset>) -> Dataset {
        Dataset { raw }
    }

    pub(crate) fn as_ptr(&self) -> *mut sys::pidail_dataset {
        self.raw.as_ptr()
    }

    /// Append one episode. The slices' lengths are checked here against each
    /// other and the dataset's shape; the library then checks every value
    /// (finite, actions in range, flags 0 or 1) and leaves the dataset
    /// unchanged on any error.
    pub fn add_episode(&mut self, episode: &Episode<'_>) -> Result<()> {
        let view = self.view()?;
        let steps = episode.rewards.len();
        let expect = |what: &str, got: usize, want: Option<usize>| match want {
            Some(want) if want == got => Ok(()),
            _ => Err(shape(format!(
                "episode.{} has {} values; {} steps (episode.rewards) with obs_dim {} and action_dim {} need {}",
                what,
                got,
                steps,
                view.obs_dim,
                view.action_dim,
                want.map_or_else(|| "too many".to_string(), |w| w.to_string())
            ))),
        };
        expect("obs", episode.obs.len(), (steps + 1).checked_mul(view.obs_dim))?;
        let actions: *const c_void = match (episode.actions, view.kind) {
            (Actions::Discrete(a), ActionKind::Discrete) => {
                expect("actions", a.len(), Some(steps))?;
                a.as_ptr() as *const c_void
            }
            (Actions::Continuous(a), ActionKind::Continuous) => {
                expect("actions", a.len(), steps.checked_mul(view.action_dim))?;
                a.as_ptr() as *const c_void
            }
            (_, kind) => return Err(invalid(format!("episode.actions are not of the dataset's kind ({:?})", kind))),
        };
        let deviated = match episode.deviated {
            Some(flags) => {
                expect("deviated", flags.len(), Some(steps))?;
                flags.as_ptr()
            }
            None => ptr::null(),
        };
        // SAFETY: every array holds the number of elements the library reads
        // for `steps` steps, checked above.
        check(unsafe {
            sys::pidail_dataset_add_episode(
                self.as_ptr(),
                steps as i64,
                episode.obs.as_ptr(),
                actions,
                episode.rewards.as_ptr(),
                episode.terminated,
                episode.demonstrator_id,
                deviated,
            )
        })
    }

    /// Borrowed, read-only columns; valid while the dataset is borrowed.
    pub fn view(&self) -> Result<DatasetView<'_>> {
        let mut raw = raw_view();
        // SAFETY: raw has its struct_size set.
        check(unsafe { sys::pidail_dataset_view_get(self.as_ptr(), &mut raw) })?;
        // SAFETY: the library's pointers cover `size` transitions and stay
        // valid until the dataset changes, which needs `&mut self`.
        Ok(unsafe { DatasetView::from_raw(&raw) })
    }

    /// Number of transitions.
    pub fn len(&self) -> usize {
        self.view().map_or(0, |v| v.size)
    }

    /// Whether the dataset has no transitions.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// A new dataset of the transitions whose `keep` flag is non-zero (one flag
    /// per transition, e.g. [`PruneReport::keep`](crate::PruneReport::keep)),
    /// with their episode ids and steps unchanged.
    pub fn select(&self, keep: &[u8]) -> Result<Dataset> {
        // SAFETY: keep holds keep.len() flags, passed as n.
        out_handle(|out| unsafe { sys::pidail_dataset_select(self.as_ptr(), keep.as_ptr(), keep.len(), out) })
            .map(Dataset::from_raw)
    }

    /// Append every transition of `src` (same shapes, both or neither with
    /// deviated flags); its episode ids are shifted past this dataset's.
    pub fn append(&mut self, src: &Dataset) -> Result<()> {
        // SAFETY: two valid handles; `&mut self` and `&Dataset` cannot be the same one.
        check(unsafe { sys::pidail_dataset_append(self.as_ptr(), src.as_ptr()) })
    }

    /// Save as `.npz` (numpy reads it), atomically.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<()> {
        let path = c_path(path.as_ref(), "path")?;
        // SAFETY: path is NUL-terminated.
        check(unsafe { sys::pidail_dataset_save(self.as_ptr(), path.as_ptr()) })
    }

    /// The observations s_t as a borrowed `len() x obs_dim` row-major matrix,
    /// ready for [`kmeans`](crate::kmeans) or [`agglomerative`](crate::agglomerative).
    pub fn observations(&self) -> Result<Matrix<'_>> {
        let mut raw = sys::pidail_matrix_view::default();
        // SAFETY: raw is a valid out-parameter.
        check(unsafe { sys::pidail_dataset_observations(self.as_ptr(), &mut raw) })?;
        // SAFETY: the view borrows the dataset, which `&self` keeps unchanged.
        Ok(unsafe { Matrix::from_raw(&raw) })
    }
}

impl Drop for Dataset {
    fn drop(&mut self) {
        // SAFETY: the handle is owned and freed once.
        unsafe { sys::pidail_dataset_free(self.as_ptr()) }
    }
}

impl fmt::Debug for Dataset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.view() {
            Ok(v) => f
                .debug_struct("Dataset")
                .field("size", &v.size)
                .field("episodes", &v.episode_count)
                .field("obs_dim", &v.obs_dim)
                .field("kind", &v.kind)
                .field("action_dim", &v.action_dim)
                .field("action_count", &v.action_count)
                .finish(),
            Err(_) => f.write_str("Dataset(?)"),
        }
    }
}

fn raw_view() -> sys::pidail_dataset_view {
    sys::pidail_dataset_view { struct_size: size_of::<sys::pidail_dataset_view>() as u32, ..Default::default() }
}

/// A dataset's columns, borrowed: arrays are indexed by transition
/// `0 .. size`, matrices row-major. Flags are `u8` 0 or 1, as the library
/// stores them.
#[derive(Debug, Clone, Copy)]
pub struct DatasetView<'a> {
    /// Number of transitions.
    pub size: usize,
    /// Observation length.
    pub obs_dim: usize,
    /// 1 for discrete actions, else the action vector's length.
    pub action_dim: usize,
    /// Number of discrete actions; 0 for continuous ones.
    pub action_count: usize,
    /// Discrete or continuous.
    pub kind: ActionKind,
    /// `size x obs_dim`: s_t.
    pub obs: &'a [f32],
    /// `size x obs_dim`: s_{t+1}.
    pub next_obs: &'a [f32],
    /// `size` indices, or `size x action_dim` floats.
    pub actions: Actions<'a>,
    /// `size` rewards.
    pub rewards: &'a [f32],
    /// 1 where s_{t+1} is terminal.
    pub terminated: &'a [u8],
    /// 1 where the episode was cut after this step.
    pub truncated: &'a [u8],
    /// Episode id of each transition.
    pub episode: &'a [i64],
    /// The time step t within its episode.
    pub step: &'a [i64],
    /// Demonstrator id of each transition.
    pub demonstrator: &'a [i32],
    /// Ground-truth deviation flags, when the dataset has them.
    pub deviated: Option<&'a [u8]>,
    /// Number of distinct episodes.
    pub episode_count: usize,
}

impl<'a> DatasetView<'a> {
    /// # Safety
    /// `raw` must come from a successful `pidail_dataset_view_get` on a
    /// dataset that stays unchanged for `'a`.
    unsafe fn from_raw(raw: &sys::pidail_dataset_view) -> DatasetView<'a> {
        let size = to_usize(raw.size);
        let obs_dim = usize::try_from(raw.obs_dim).unwrap_or(0);
        let action_dim = usize::try_from(raw.action_dim).unwrap_or(0);
        let kind =
            if raw.kind == sys::PIDAIL_ACTION_CONTINUOUS { ActionKind::Continuous } else { ActionKind::Discrete };
        let actions = match kind {
            ActionKind::Discrete => Actions::Discrete(borrowed_slice(raw.discrete_actions, size)),
            ActionKind::Continuous => Actions::Continuous(borrowed_slice(raw.continuous_actions, size * action_dim)),
        };
        DatasetView {
            size,
            obs_dim,
            action_dim,
            action_count: usize::try_from(raw.action_count).unwrap_or(0),
            kind,
            obs: borrowed_slice(raw.obs, size * obs_dim),
            next_obs: borrowed_slice(raw.next_obs, size * obs_dim),
            actions,
            rewards: borrowed_slice(raw.rewards, size),
            terminated: borrowed_slice(raw.terminated, size),
            truncated: borrowed_slice(raw.truncated, size),
            episode: borrowed_slice(raw.episode, size),
            step: borrowed_slice(raw.step, size),
            demonstrator: borrowed_slice(raw.demonstrator, size),
            deviated: if raw.deviated.is_null() { None } else { Some(borrowed_slice(raw.deviated, size)) },
            episode_count: to_usize(raw.episode_count),
        }
    }

    /// Number of transitions.
    pub fn len(&self) -> usize {
        self.size
    }

    /// Whether there are no transitions.
    pub fn is_empty(&self) -> bool {
        self.size == 0
    }

    /// Observation s_t of transition `t`.
    ///
    /// # Panics
    /// If `t >= size`.
    pub fn observation(&self, t: usize) -> &'a [f32] {
        &self.obs[t * self.obs_dim..(t + 1) * self.obs_dim]
    }

    /// The discrete actions, or `None` for a continuous dataset.
    pub fn discrete_actions(&self) -> Option<&'a [i32]> {
        match self.actions {
            Actions::Discrete(a) => Some(a),
            Actions::Continuous(_) => None,
        }
    }

    /// The continuous actions (`size x action_dim`), or `None` for a discrete dataset.
    pub fn continuous_actions(&self) -> Option<&'a [f32]> {
        match self.actions {
            Actions::Continuous(a) => Some(a),
            Actions::Discrete(_) => None,
        }
    }
}

/// File formats [`Dataset::load_with`] reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FileFormat {
    /// Decide from the file's first bytes and structure.
    Auto,
    /// pidail's `.npz` layout (docs/formats.md).
    Npz,
    /// A Minari HDF5 dataset: main_data.hdf5 or its dataset folder.
    Minari,
    /// A flat D4RL HDF5 file.
    D4rl,
}

/// Options of [`Dataset::load_with`]; `Default` is the library's.
#[derive(Debug, Clone, PartialEq)]
pub struct DatasetLoad {
    /// Which reader; default [`FileFormat::Auto`].
    pub format: FileFormat,
    /// Most bytes the loaded arrays may take; 0: half of physical memory.
    pub memory_limit: u64,
    /// D4RL files without `timeouts`: also end an episode after this many steps; 0: only at terminals.
    pub max_episode_steps: i64,
}

impl DatasetLoad {
    /// The library's defaults, or its error if it refuses this crate's struct.
    pub fn try_default() -> Result<DatasetLoad> {
        let def = init_def()?;
        Ok(DatasetLoad {
            format: match def.format {
                sys::PIDAIL_FORMAT_NPZ => FileFormat::Npz,
                sys::PIDAIL_FORMAT_MINARI => FileFormat::Minari,
                sys::PIDAIL_FORMAT_D4RL => FileFormat::D4rl,
                _ => FileFormat::Auto,
            },
            memory_limit: def.memory_limit,
            max_episode_steps: def.max_episode_steps,
        })
    }

    fn to_def(&self) -> Result<sys::pidail_dataset_load_def> {
        let mut def = init_def()?;
        def.format = match self.format {
            FileFormat::Auto => sys::PIDAIL_FORMAT_AUTO,
            FileFormat::Npz => sys::PIDAIL_FORMAT_NPZ,
            FileFormat::Minari => sys::PIDAIL_FORMAT_MINARI,
            FileFormat::D4rl => sys::PIDAIL_FORMAT_D4RL,
        };
        def.memory_limit = self.memory_limit;
        def.max_episode_steps = self.max_episode_steps;
        Ok(def)
    }
}

crate::defs::default_from_library!(DatasetLoad);

fn init_def() -> Result<sys::pidail_dataset_load_def> {
    // SAFETY: a plain C def struct and its def_init.
    unsafe { crate::defs::library_defaults(sys::pidail_dataset_load_def_init) }
}
