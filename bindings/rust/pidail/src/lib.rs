//! Safe Rust bindings of pidail: prune inconsistent demonstrations before
//! imitation learning.
//!
//! pidail is a C++ library behind a C API; this crate wraps every function of
//! that API (through `pidail-sys`) in Rust types:
//!
//! - handles that free themselves on drop: [`Dataset`], [`Clustering`],
//!   [`PruneReport`], [`Env`], [`VecEnv`], [`Policy`];
//! - errors as [`Error`] values carrying the library's [`Status`] and its
//!   message, which names the argument and the value that was wrong;
//! - slices in and out: datasets are built from slices, read through borrowed
//!   views ([`DatasetView`]) and matrices ([`Matrix`], row-major, column-major
//!   or strided) whose lifetimes the compiler checks;
//! - option structs ([`KMeans`], [`Agglomerative`], [`Prune`], [`Noise`],
//!   [`Bc`], [`Tabular`], [`Dqfd`], [`Sqil`], [`Sac`], [`SqilSac`],
//!   [`DatasetLoad`]) whose `Default` comes from the library's own
//!   `pidail_<x>_def_init`, so the defaults live in one place; the off-policy
//!   learners (DQfD, SQIL, SAC) share one [`OffPolicy`] part (network,
//!   [`Optimizer`], [`Replay`], [`TargetNetwork`], [`Schedule`], evaluation,
//!   progress), as their C defs share `pidail_off_policy_def`, and continuous
//!   SQIL ([`SqilSac`]) holds a whole [`Sac`] as its `sac` part;
//! - progress callbacks as closures ([`ProgressFn`]), host environments as a
//!   trait ([`HostEnv`]) and host policies as closures or a trait
//!   ([`HostPolicy`]); a panic in any of them never unwinds through C: it is
//!   caught, the library is told to stop, and the panic resumes once the
//!   library call has returned.
//!
//! The [`experiment`] module (the JSON-configured experiment runner) is the C
//! API's experimental tier: its functions and the configuration's fields may
//! change in any minor release, and the ABI version does not cover them.
//!
//! Threads: distinct handles may be used on distinct threads, so every handle
//! is `Send`. Datasets, clusterings, prune reports and policies are also
//! `Sync`, because their `&self` operations are read-only in the C API; an
//! environment is not.
//!
//! ```no_run
//! use pidail::{Bc, Env, KMeans, Noise, NoiseKind, Policy, Prune};
//!
//! # fn main() -> pidail::Result<()> {
//! let mut env = Env::make("CartPole-v1", None)?;
//! let expert = Policy::expert("CartPole-v1", None)?;
//! let noise = Noise { kind: NoiseKind::Indecisive, epsilon: 0.8, ..Default::default() };
//! let demos = pidail::collect(&mut env, &expert, &noise, 20, 0, 0)?;
//! let km = KMeans { k: 50, standardize: true, ..Default::default() };
//! let (kept, report) = pidail::prune_with_kmeans(&demos, Some(&km), Some(&Prune::default()))?;
//! let policy = pidail::bc_train(&kept, &Bc::default())?;
//! let score = pidail::evaluate(&policy, &mut env, 50, 1000)?;
//! println!("kept {} of {}: return {:.1}", report.kept(), report.len(), score.mean_return);
//! # Ok(())
//! # }
//! ```

mod callback;
mod cluster;
mod dataset;
mod defs;
mod demo;
mod env;
mod error;
/// Experimental: may change in any minor release (see the module's docs).
pub mod experiment;
mod handle;
mod host_env;
mod learn;
mod matrix;
mod policy;
mod progress;
mod prune;
mod space;
mod strings;
mod version;

pub use cluster::{agglomerative, kmeans, Agglomerative, Clustering, Cut, KMeans, KMeansAlgorithm, Linkage, Metric};
pub use dataset::{ActionKind, Actions, Dataset, DatasetLoad, DatasetView, Episode, FileFormat};
pub use demo::{collect, Noise, NoiseKind};
pub use env::{Env, Info, Step, StepResult, VecEnv, VecStep, MAX_RENDER_SIZE};
pub use error::{clear_error, last_error_message, Error, Result, Status};
pub use host_env::HostEnv;
pub use learn::{
    bc_train, dqfd_train, dqfd_train_vec, evaluate, sac_train, sac_train_vec, sqil_sac_train, sqil_sac_train_vec,
    sqil_train, sqil_train_vec, tabular_train, Activation, Bc, Dqfd, EvalResult, Evaluation, Network, OffPolicy,
    Optimizer, Replay, Sac, Schedule, Sqil, SqilSac, Tabular, TargetNetwork,
};
pub use learn::{gail_train, gail_train_vec, Gail, RewardNet};
pub use learn::{ppo_train, ppo_train_vec, Ppo, ScheduleShape};
pub use matrix::Matrix;
pub use policy::{HostPolicy, Policy};
pub use progress::{Progress, ProgressFn};
pub use prune::{
    prune, prune_with_agglomerative, prune_with_kmeans, Dispersion, GroupDecision, Prune, PruneGroup, PruneMethod,
    PruneQuality, PruneReport, Threshold, ValueSource,
};
pub use space::Space;
pub use version::{abi_version, version_number, version_string, ABI_VERSION, VERSION_NUMBER, VERSION_STRING};

/// The raw C declarations this crate is built on.
pub use pidail_sys as sys;
