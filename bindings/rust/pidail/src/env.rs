//! Environments with Gymnasium's semantics: built-in and vectorised.
//! (Host-defined environments: `host_env.rs`.)

use crate::error::{check, invalid, shape, Result};
use crate::handle::out_handle;
use crate::space::Space;
use crate::strings::{c_string, c_string_opt, ptr_or_null};
use pidail_sys as sys;
use std::ffi::CStr;
use std::fmt;
use std::mem::size_of;
use std::os::raw::c_char;
use std::ptr::{self, NonNull};
use std::sync::Arc;

/// The largest width or height [`Env::render`] draws (env.h: 1 .. 8192).
pub const MAX_RENDER_SIZE: u32 = 8192;

/// Reward and end flags of one step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepResult {
    /// The step's reward.
    pub reward: f64,
    /// A terminal state was reached: no future reward.
    pub terminated: bool,
    /// The time limit cut the episode off (the state is not terminal).
    pub truncated: bool,
}

impl StepResult {
    /// Whether the episode is over (terminated or truncated).
    pub fn done(&self) -> bool {
        self.terminated || self.truncated
    }

    pub(crate) fn raw_out() -> sys::pidail_step_result {
        sys::pidail_step_result { struct_size: size_of::<sys::pidail_step_result>() as u32, ..Default::default() }
    }
}

/// One step's observation with its reward and flags.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// The next observation.
    pub obs: Vec<f32>,
    /// The step's reward.
    pub reward: f64,
    /// A terminal state was reached.
    pub terminated: bool,
    /// The time limit cut the episode off.
    pub truncated: bool,
}

impl Step {
    /// Whether the episode is over (terminated or truncated).
    pub fn done(&self) -> bool {
        self.terminated || self.truncated
    }
}

/// What an environment reports beside its reward after a reset or step:
/// Gymnasium's info dict as named numbers, in the library's order.
///
/// The legged robots report their reward terms (`reward_forward`,
/// `reward_ctrl`, `reward_survive`, the Ant's `reward_contact`; a step's
/// reward is their sum) and positions and velocities (`x_position`,
/// `x_velocity`, ...); after a reset the step-only values are 0. CartPole,
/// LunarLander and host environments report nothing (an empty `Info`).
///
/// ```no_run
/// # fn main() -> pidail::Result<()> {
/// let mut env = pidail::Env::make("HalfCheetahODE-v0", None)?;
/// env.reset(Some(0))?;
/// let step = env.step(&[0.5; 6])?;
/// let info = env.info()?;
/// let terms: f64 = info.iter().filter(|(name, _)| name.starts_with("reward_")).map(|(_, v)| v).sum();
/// assert!((step.reward - terms).abs() < 1e-9);
/// println!("x = {:?}", info.get("x_position"));
/// # Ok(())
/// # }
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Info {
    names: Arc<[String]>,
    values: Vec<f64>,
}

// By hand: `Arc<[T]>` implements Default only from Rust 1.80 on.
impl Default for Info {
    fn default() -> Info {
        Info { names: Arc::from(Vec::new()), values: Vec::new() }
    }
}

impl Info {
    /// The value named `name`, if the environment reports one.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.names.iter().position(|n| n == name).map(|i| self.values[i])
    }

    /// The names, in the library's order (the same slice as [`Env::info_names`]).
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The values, in the order of [`names`](Info::names).
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// `(name, value)` pairs in the library's order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, f64)> + '_ {
        self.names.iter().map(String::as_str).zip(self.values.iter().copied())
    }

    /// The number of values.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// Whether the environment reports nothing beside its reward.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
}

/// A copy of a C string ("" for NULL); `p` must be NULL or NUL-terminated.
unsafe fn owned_string(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

fn seed_of(seed: Option<u64>) -> u64 {
    seed.unwrap_or(sys::PIDAIL_SEED_NONE)
}

/// An environment: a built-in one ([`Env::make`]) or a host's ([`Env::custom`]).
/// Stepping before the first reset or after an episode ended is
/// [`Status::State`](crate::Status::State).
pub struct Env {
    raw: NonNull<sys::pidail_env>,
    obs_dim: usize,
    action_size: usize,
    info_names: Arc<[String]>,
}

// SAFETY: distinct handles may be used from distinct threads and freed on
// any; a host-defined environment's Rust state is required to be Send. Env
// is not Sync: reset and step change it, and even its `&self` reads must not
// race with them.
unsafe impl Send for Env {}

impl Env {
    /// Make a built-in environment, e.g. `Env::make("LunarLander-v3", Some("continuous=1"))`
    /// or `Env::make("HopperODE-v0", Some("terminate_when_unhealthy=0"))`: "CartPole-v1",
    /// "LunarLander-v3", and the legged robots on ODE "HopperODE-v0", "Walker2dODE-v0",
    /// "HalfCheetahODE-v0", "AntODE-v0". An unknown id or option key is
    /// [`Status::NotFound`](crate::Status::NotFound), its message naming it.
    pub fn make(id: &str, options: Option<&str>) -> Result<Env> {
        let id = c_string(id, "id")?;
        let options = c_string_opt(options, "options")?;
        // SAFETY: NUL-terminated strings (options may be NULL), valid out-parameter.
        let raw = out_handle(|out| unsafe { sys::pidail_env_make(id.as_ptr(), ptr_or_null(&options), out) })?;
        Env::from_raw(raw)
    }

    /// Takes ownership of a handle and caches its space sizes.
    pub(crate) fn from_raw(raw: NonNull<sys::pidail_env>) -> Result<Env> {
        let mut env = Env { raw, obs_dim: 0, action_size: 0, info_names: Arc::from(Vec::new()) };
        env.obs_dim = env.observation_space()?.size();
        env.action_size = env.action_space()?.size();
        env.info_names = env.read_info_names()?;
        Ok(env)
    }

    /// The info names, read once: the library's strings live as long as the handle.
    fn read_info_names(&self) -> Result<Arc<[String]>> {
        let mut count = 0usize;
        // SAFETY: NULL names_out asks for the count only.
        check(unsafe { sys::pidail_env_info_names(self.as_ptr(), ptr::null_mut(), 0, &mut count) })?;
        let mut names: Vec<*const c_char> = vec![ptr::null(); count];
        if count > 0 {
            // SAFETY: names holds the capacity passed.
            check(unsafe { sys::pidail_env_info_names(self.as_ptr(), names.as_mut_ptr(), names.len(), &mut count) })?;
        }
        names.truncate(count);
        // SAFETY: on success each pointer is NULL or a NUL-terminated string the environment owns.
        let names: Vec<String> = names.iter().map(|&p| unsafe { owned_string(p) }).collect();
        Ok(Arc::from(names))
    }

    pub(crate) fn as_ptr(&self) -> *mut sys::pidail_env {
        self.raw.as_ptr()
    }

    /// The observation space (a box).
    pub fn observation_space(&self) -> Result<Space> {
        // SAFETY: a valid handle and an output struct with its size set.
        Space::described_by(|raw| unsafe { sys::pidail_env_observation_space(self.as_ptr(), raw) })
    }

    /// The action space.
    pub fn action_space(&self) -> Result<Space> {
        // SAFETY: a valid handle and an output struct with its size set.
        Space::described_by(|raw| unsafe { sys::pidail_env_action_space(self.as_ptr(), raw) })
    }

    /// Floats per observation.
    pub fn observation_dim(&self) -> usize {
        self.obs_dim
    }

    /// Start an episode: `Some(seed)` gives Gymnasium's initial state for that
    /// seed, `None` continues the random stream. Returns the first observation.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<Vec<f32>> {
        let mut obs = vec![0.0; self.obs_dim];
        self.reset_into(seed, &mut obs)?;
        Ok(obs)
    }

    /// [`reset`](Env::reset) into a caller's buffer of at least `observation_dim()` floats.
    pub fn reset_into(&mut self, seed: Option<u64>, obs: &mut [f32]) -> Result<()> {
        // SAFETY: obs holds the capacity passed.
        check(unsafe { sys::pidail_env_reset(self.as_ptr(), seed_of(seed), obs.as_mut_ptr(), obs.len()) })
    }

    /// One step with an action as floats: a box action's values, or one float
    /// holding a discrete action's index.
    pub fn step(&mut self, action: &[f32]) -> Result<Step> {
        let mut obs = vec![0.0; self.obs_dim];
        let r = self.step_into(action, &mut obs)?;
        Ok(Step { obs, reward: r.reward, terminated: r.terminated, truncated: r.truncated })
    }

    /// [`step`](Env::step) into a caller's observation buffer.
    pub fn step_into(&mut self, action: &[f32], obs: &mut [f32]) -> Result<StepResult> {
        let mut out = StepResult::raw_out();
        // SAFETY: action holds action_len floats, obs the capacity passed.
        check(unsafe {
            sys::pidail_env_step(self.as_ptr(), action.as_ptr(), action.len(), obs.as_mut_ptr(), obs.len(), &mut out)
        })?;
        Ok(StepResult { reward: out.reward, terminated: out.terminated, truncated: out.truncated })
    }

    /// One step with a discrete action's index.
    pub fn step_discrete(&mut self, action: i32) -> Result<Step> {
        let mut obs = vec![0.0; self.obs_dim];
        let r = self.step_discrete_into(action, &mut obs)?;
        Ok(Step { obs, reward: r.reward, terminated: r.terminated, truncated: r.truncated })
    }

    /// [`step_discrete`](Env::step_discrete) into a caller's observation buffer.
    pub fn step_discrete_into(&mut self, action: i32, obs: &mut [f32]) -> Result<StepResult> {
        let mut out = StepResult::raw_out();
        // SAFETY: obs holds the capacity passed.
        check(unsafe { sys::pidail_env_step_discrete(self.as_ptr(), action, obs.as_mut_ptr(), obs.len(), &mut out) })?;
        Ok(StepResult { reward: out.reward, terminated: out.terminated, truncated: out.truncated })
    }

    /// The whole dynamic state, for [`set_state`](Env::set_state) on an
    /// environment of the same id and options. Host-defined environments keep
    /// their state themselves ([`Status::Unsupported`](crate::Status::Unsupported)).
    pub fn state(&self) -> Result<Vec<f64>> {
        let mut len = 0usize;
        // SAFETY: NULL state_out asks for the length only.
        check(unsafe { sys::pidail_env_get_state(self.as_ptr(), ptr::null_mut(), 0, &mut len) })?;
        let mut state = vec![0.0f64; len];
        // SAFETY: state holds the capacity passed.
        check(unsafe { sys::pidail_env_get_state(self.as_ptr(), state.as_mut_ptr(), state.len(), &mut len) })?;
        state.truncate(len);
        Ok(state)
    }

    /// Restore a state taken with [`state`](Env::state); checked first, and on error nothing changes.
    pub fn set_state(&mut self, state: &[f64]) -> Result<()> {
        // SAFETY: state holds len doubles.
        check(unsafe { sys::pidail_env_set_state(self.as_ptr(), state.as_ptr(), state.len()) })
    }

    /// Draw the current state as Gymnasium's rgb_array: `width * height * 3`
    /// bytes of packed RGB, rows top to bottom. Sizes are 1 .. [`MAX_RENDER_SIZE`].
    pub fn render(&self, width: u32, height: u32) -> Result<Vec<u8>> {
        // The buffer is allocated before the library sees the size, so the
        // documented limit is enforced here rather than after a huge allocation.
        if width > MAX_RENDER_SIZE || height > MAX_RENDER_SIZE {
            return Err(invalid(format!(
                "width x height is {} x {}; each must be 1 .. {}",
                width, height, MAX_RENDER_SIZE
            )));
        }
        let mut rgb = vec![0u8; width as usize * height as usize * 3];
        let mut empty = [0u8; 1];
        let data = if rgb.is_empty() { empty.as_mut_ptr() } else { rgb.as_mut_ptr() };
        // SAFETY: data holds the capacity passed; both sizes fit in i32.
        check(unsafe { sys::pidail_env_render(self.as_ptr(), data, rgb.len(), width as i32, height as i32) })?;
        Ok(rgb)
    }

    /// Floats per action as [`step`](Env::step) takes them.
    pub fn action_size(&self) -> usize {
        self.action_size
    }

    /// The names [`info`](Env::info) reports, in the library's order; empty
    /// for environments that report nothing beside the reward.
    pub fn info_names(&self) -> &[String] {
        &self.info_names
    }

    /// What the last reset or step reported beside the reward, as Gymnasium's
    /// info dict has it (see [`Info`]).
    pub fn info(&self) -> Result<Info> {
        let mut values = vec![0.0f64; self.info_names.len()];
        self.info_into(&mut values)?;
        Ok(Info { names: Arc::clone(&self.info_names), values })
    }

    /// [`info`](Env::info)'s values into a caller's buffer of at least
    /// `info_names().len()` doubles, in the order of
    /// [`info_names`](Env::info_names); returns how many were written.
    pub fn info_into(&self, values: &mut [f64]) -> Result<usize> {
        let mut count = 0usize;
        let mut empty = [0.0f64; 1];
        let data = if values.is_empty() { empty.as_mut_ptr() } else { values.as_mut_ptr() };
        // SAFETY: data holds the capacity passed (a one-element scratch when values is empty).
        check(unsafe { sys::pidail_env_info(self.as_ptr(), data, values.len(), &mut count) })?;
        Ok(count)
    }
}

impl Drop for Env {
    fn drop(&mut self) {
        // SAFETY: owned, freed once. A host environment's destroy callback
        // runs here and may park a panic.
        unsafe { sys::pidail_env_free(self.raw.as_ptr()) }
        crate::callback::resume_pending_panic_in_drop();
    }
}

impl fmt::Debug for Env {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Env").field("obs_dim", &self.obs_dim).field("action_size", &self.action_size).finish()
    }
}

/// n copies of a built-in environment stepped together. A copy whose episode
/// ended on the previous step resets itself instead (Gymnasium's "next step"
/// autoreset): it returns its first observation with reward 0 and both flags
/// false, and ignores its action.
pub struct VecEnv {
    raw: NonNull<sys::pidail_vec_env>,
    n: usize,
    observation_space: Space,
    action_space: Space,
}

// SAFETY: distinct handles may be used from distinct threads and freed on any.
unsafe impl Send for VecEnv {}

/// What [`VecEnv::step`] returns for all copies, one after another.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VecStep {
    /// n observations of `obs_dim` floats.
    pub obs: Vec<f32>,
    /// n rewards.
    pub rewards: Vec<f64>,
    /// n flags, 1 where the copy's episode terminated.
    pub terminated: Vec<u8>,
    /// n flags, 1 where the copy's episode was truncated.
    pub truncated: Vec<u8>,
}

impl VecEnv {
    /// `n` copies of the built-in environment `id` with `options`, stepped by
    /// `threads` threads (0: one per core; results do not depend on it).
    pub fn make(id: &str, options: Option<&str>, n: i32, threads: i32) -> Result<VecEnv> {
        let c_id = c_string(id, "id")?;
        let c_options = c_string_opt(options, "options")?;
        // SAFETY: NUL-terminated strings (options may be NULL), valid out-parameter.
        let raw = out_handle(|out| unsafe {
            sys::pidail_vec_env_make(c_id.as_ptr(), ptr_or_null(&c_options), n, threads, out)
        })?;
        // SAFETY: a valid handle.
        let n = usize::try_from(unsafe { sys::pidail_vec_env_size(raw.as_ptr()) }).unwrap_or(0);
        // Free the handle if describing its spaces fails.
        // SAFETY: a valid handle and output structs with their size set.
        let spaces = Space::described_by(|out| unsafe { sys::pidail_vec_env_observation_space(raw.as_ptr(), out) })
            .and_then(|obs| {
                let act = Space::described_by(|out| unsafe { sys::pidail_vec_env_action_space(raw.as_ptr(), out) })?;
                Ok((obs, act))
            });
        let (observation_space, action_space) = match spaces {
            Ok(spaces) => spaces,
            Err(e) => {
                // SAFETY: owned, freed once.
                unsafe { sys::pidail_vec_env_free(raw.as_ptr()) };
                return Err(e);
            }
        };
        Ok(VecEnv { raw, n, observation_space, action_space })
    }

    pub(crate) fn as_ptr(&self) -> *mut sys::pidail_vec_env {
        self.raw.as_ptr()
    }

    /// Number of copies.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether there are no copies (never, for a made vector environment).
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Each copy's observation space.
    pub fn observation_space(&self) -> &Space {
        &self.observation_space
    }

    /// Each copy's action space.
    pub fn action_space(&self) -> &Space {
        &self.action_space
    }

    /// Reset every copy: copy i with `seed + i`, or all continuing their
    /// streams with `None`. Returns the n first observations, one after another.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<Vec<f32>> {
        let mut obs = vec![0.0; self.n * self.observation_space.size()];
        self.reset_into(seed, &mut obs)?;
        Ok(obs)
    }

    /// [`reset`](VecEnv::reset) into a caller's buffer.
    pub fn reset_into(&mut self, seed: Option<u64>, obs: &mut [f32]) -> Result<()> {
        // SAFETY: obs holds the capacity passed.
        check(unsafe { sys::pidail_vec_env_reset(self.as_ptr(), seed_of(seed), obs.as_mut_ptr(), obs.len()) })
    }

    /// Step every copy with `actions`: n actions of the action space's size
    /// each (a discrete action as its index in one float).
    pub fn step(&mut self, actions: &[f32]) -> Result<VecStep> {
        let mut out = VecStep::default();
        self.step_into(actions, &mut out)?;
        Ok(out)
    }

    /// [`step`](VecEnv::step) into reused buffers (resized to fit).
    pub fn step_into(&mut self, actions: &[f32], out: &mut VecStep) -> Result<()> {
        let n = self.n;
        out.obs.resize(n * self.observation_space.size(), 0.0);
        out.rewards.resize(n, 0.0);
        out.terminated.resize(n, 0);
        out.truncated.resize(n, 0);
        if n == 0 {
            return Err(shape("the vector environment has no copies"));
        }
        // SAFETY: every buffer holds the capacity or n passed.
        check(unsafe {
            sys::pidail_vec_env_step(
                self.as_ptr(),
                actions.as_ptr(),
                actions.len(),
                out.obs.as_mut_ptr(),
                out.obs.len(),
                out.rewards.as_mut_ptr(),
                out.terminated.as_mut_ptr(),
                out.truncated.as_mut_ptr(),
                n,
            )
        })
    }
}

impl Drop for VecEnv {
    fn drop(&mut self) {
        // SAFETY: owned, freed once.
        unsafe { sys::pidail_vec_env_free(self.raw.as_ptr()) }
    }
}

impl fmt::Debug for VecEnv {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("VecEnv")
            .field("copies", &self.n)
            .field("observation_space", &self.observation_space)
            .field("action_space", &self.action_space)
            .finish()
    }
}
