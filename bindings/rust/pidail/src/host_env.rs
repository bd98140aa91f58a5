//! Host-defined environments: a game, robot or simulator written in Rust,
//! wrapped so every part of pidail (collect, learners, evaluation) can use it.

use crate::callback;
use crate::env::{Env, StepResult};
use crate::error::Result;
use crate::handle::out_handle;
use crate::space::Space;
use pidail_sys as sys;
use std::mem::size_of;
use std::os::raw::c_void;

/// An environment the host implements. Its spaces are read once, when
/// [`Env::custom`] wraps it; the library then enforces the call order (reset
/// before step, no step after the end), checks actions against the action
/// space, checks observations and rewards for NaN and infinity, and applies
/// the time limit.
///
/// `Send` because the [`Env`] wrapping it may move to another thread (and is
/// dropped wherever it is). An `Err` from a method fails the library call that
/// ran it with that error's status, and ends the episode; its message is
/// appended to the library's. A panic does the same, then resumes when the
/// library call returns.
pub trait HostEnv: Send {
    /// The observation space: must be a box.
    fn observation_space(&self) -> Space;

    /// The action space.
    fn action_space(&self) -> Space;

    /// The time limit in steps; 0 (the default) for none. Collecting
    /// demonstrations and evaluating need one.
    fn max_episode_steps(&self) -> i32 {
        0
    }

    /// Start an episode and write its first observation into `obs`
    /// (`observation_space().size()` floats). `seed` is `None` when the
    /// caller asked to continue the random stream.
    fn reset(&mut self, seed: Option<u64>, obs: &mut [f32]) -> Result<()>;

    /// Take `action` (the action space's size in floats; a discrete action's
    /// index as a float), write the next observation into `obs`, and return
    /// the reward and whether the episode terminated or was truncated.
    fn step(&mut self, action: &[f32], obs: &mut [f32]) -> Result<StepResult>;
}

/// What the library's user data points to.
struct HostEnvState {
    env: Box<dyn HostEnv>,
    obs_dim: usize,
    action_size: usize,
}

impl Env {
    /// Wrap a host-defined environment. The environment is dropped when the
    /// returned [`Env`] is (through the library's destroy callback).
    pub fn custom<E: HostEnv + 'static>(env: E) -> Result<Env> {
        let observation_space = env.observation_space();
        let action_space = env.action_space();
        let mut callbacks = sys::pidail_env_callbacks {
            struct_size: size_of::<sys::pidail_env_callbacks>() as u32,
            observation_space: observation_space.to_raw("observation_space")?,
            action_space: action_space.to_raw("action_space")?,
            max_episode_steps: env.max_episode_steps(),
            reset: Some(reset_trampoline),
            step: Some(step_trampoline),
            destroy: Some(destroy_trampoline),
            user_data: std::ptr::null_mut(),
        };
        let state = Box::new(HostEnvState {
            env: Box::new(env),
            obs_dim: observation_space.size(),
            action_size: action_space.size(),
        });
        let user_data = Box::into_raw(state);
        callbacks.user_data = user_data as *mut c_void;
        // SAFETY: the callbacks struct is complete; the spaces' bounds live
        // until the call returns (the library copies them).
        match out_handle(|out| unsafe { sys::pidail_env_create_custom(&callbacks, out) }) {
            Ok(raw) => Env::from_raw(raw),
            Err(e) => {
                // On failure the library does not call destroy: the state is still ours.
                // SAFETY: user_data came from Box::into_raw above and was not taken.
                drop(unsafe { Box::from_raw(user_data) });
                Err(e)
            }
        }
    }
}

unsafe extern "C" fn reset_trampoline(user_data: *mut c_void, seed: u64, obs_out: *mut f32) -> sys::pidail_status {
    // SAFETY: user_data is the HostEnvState this env owns; the library calls
    // one callback at a time per env and passes obs_dim floats to write.
    let state = &mut *(user_data as *mut HostEnvState);
    let obs = std::slice::from_raw_parts_mut(obs_out, state.obs_dim);
    let seed = if seed == sys::PIDAIL_SEED_NONE { None } else { Some(seed) };
    callback::status_of(|| state.env.reset(seed, obs))
}

unsafe extern "C" fn step_trampoline(
    user_data: *mut c_void,
    action: *const f32,
    obs_out: *mut f32,
    out: *mut sys::pidail_step_result,
) -> sys::pidail_status {
    // SAFETY: as for reset; the action holds the action space's size in floats.
    let state = &mut *(user_data as *mut HostEnvState);
    let action = std::slice::from_raw_parts(action, state.action_size);
    let obs = std::slice::from_raw_parts_mut(obs_out, state.obs_dim);
    let out = &mut *out;
    callback::status_of(|| {
        let r = state.env.step(action, obs)?;
        out.reward = r.reward;
        out.terminated = r.terminated;
        out.truncated = r.truncated;
        Ok(())
    })
}

unsafe extern "C" fn destroy_trampoline(user_data: *mut c_void) {
    // SAFETY: called once, by pidail_env_free, with the pointer from Box::into_raw.
    let state = Box::from_raw(user_data as *mut HostEnvState);
    callback::guard_destroy(move || drop(state));
}
