//! Policies: whatever acts in an environment (experts, trained networks and
//! tables, a host's code).

use crate::callback;
use crate::error::{check, Result};
use crate::handle::out_handle;
use crate::matrix::Matrix;
use crate::space::Space;
use crate::strings::c_path;
use pidail_sys as sys;
use std::fmt;
use std::mem::size_of;
use std::os::raw::c_void;
use std::path::Path;
use std::ptr::NonNull;

/// A policy: maps an observation to an action. Never changes once made, so
/// it may act from several threads at once.
pub struct Policy {
    raw: NonNull<sys::pidail_policy>,
    obs_dim: usize,
    action_size: usize,
}

// SAFETY: a policy never changes once made (policy.h), so it may act from
// several threads at once; host policies are required to be Send + Sync.
unsafe impl Send for Policy {}
unsafe impl Sync for Policy {}

impl Policy {
    /// Takes ownership of a handle and caches its sizes.
    pub(crate) fn from_raw(raw: NonNull<sys::pidail_policy>) -> Result<Policy> {
        // SAFETY: a valid handle.
        let obs_dim = usize::try_from(unsafe { sys::pidail_policy_observation_dim(raw.as_ptr()) }).unwrap_or(0);
        let mut policy = Policy { raw, obs_dim, action_size: 0 };
        policy.action_size = policy.action_space()?.size();
        Ok(policy)
    }

    pub(crate) fn as_ptr(&self) -> *const sys::pidail_policy {
        self.raw.as_ptr()
    }

    /// Load a policy saved with [`save`](Policy::save).
    pub fn load(path: impl AsRef<Path>) -> Result<Policy> {
        let path = c_path(path.as_ref(), "path")?;
        // SAFETY: NUL-terminated path, valid out-parameter.
        let raw = out_handle(|out| unsafe { sys::pidail_policy_load(path.as_ptr(), out) })?;
        Policy::from_raw(raw)
    }

    /// Save a trained network or table as `.npz`, atomically. Built-in experts
    /// and host policies cannot be saved ([`Status::Unsupported`](crate::Status::Unsupported)).
    pub fn save(&self, path: impl AsRef<Path>) -> Result<()> {
        let path = c_path(path.as_ref(), "path")?;
        // SAFETY: NUL-terminated path.
        check(unsafe { sys::pidail_policy_save(self.as_ptr(), path.as_ptr()) })
    }

    /// Floats per observation the policy takes.
    pub fn observation_dim(&self) -> usize {
        self.obs_dim
    }

    /// The action space.
    pub fn action_space(&self) -> Result<Space> {
        // SAFETY: a valid handle and an output struct with its size set.
        Space::described_by(|raw| unsafe { sys::pidail_policy_action_space(self.as_ptr(), raw) })
    }

    /// The action for `obs`, as floats (a discrete action's index as one float).
    pub fn act(&self, obs: &[f32]) -> Result<Vec<f32>> {
        let mut action = vec![0.0; self.action_size];
        self.act_into(obs, &mut action)?;
        Ok(action)
    }

    /// [`act`](Policy::act) into a caller's buffer.
    pub fn act_into(&self, obs: &[f32], action: &mut [f32]) -> Result<()> {
        // SAFETY: obs holds obs_len floats, action the capacity passed.
        check(unsafe {
            sys::pidail_policy_act(self.as_ptr(), obs.as_ptr(), obs.len(), action.as_mut_ptr(), action.len())
        })
    }

    /// The action index for `obs` (discrete action spaces only).
    pub fn act_discrete(&self, obs: &[f32]) -> Result<i32> {
        let mut action = 0i32;
        // SAFETY: obs holds obs_len floats.
        check(unsafe { sys::pidail_policy_act_discrete(self.as_ptr(), obs.as_ptr(), obs.len(), &mut action) })?;
        Ok(action)
    }

    /// Actions for every row of `obs`, one after another.
    pub fn act_batch(&self, obs: &Matrix<'_>) -> Result<Vec<f32>> {
        let mut actions = vec![0.0f32; obs.rows() * self.action_size];
        let mut empty = [0.0f32; 1];
        let data = if actions.is_empty() { empty.as_mut_ptr() } else { actions.as_mut_ptr() };
        let view = obs.raw();
        // SAFETY: the view was checked by Matrix; data holds the capacity passed.
        check(unsafe { sys::pidail_policy_act_batch(self.as_ptr(), &view, data, actions.len()) })?;
        Ok(actions)
    }

    /// Wrap a host's policy so that [`collect`](crate::collect),
    /// [`evaluate`](crate::evaluate) and the rest can use it. `obs_dim` is the
    /// observation length it reads, `action_space` its actions. It is dropped
    /// with the returned [`Policy`].
    pub fn custom<P: HostPolicy + 'static>(obs_dim: i32, action_space: &Space, policy: P) -> Result<Policy> {
        let state = Box::new(HostPolicyState {
            policy: Box::new(policy),
            obs_dim: usize::try_from(obs_dim).unwrap_or(0),
            action_size: action_space.size(),
        });
        let callbacks_space = action_space.to_raw("action_space")?;
        let user_data = Box::into_raw(state);
        let callbacks = sys::pidail_policy_callbacks {
            struct_size: size_of::<sys::pidail_policy_callbacks>() as u32,
            obs_dim,
            action_space: callbacks_space,
            act: Some(act_trampoline),
            destroy: Some(destroy_trampoline),
            user_data: user_data as *mut c_void,
        };
        // SAFETY: complete callbacks; the space's bounds live until the call returns.
        match out_handle(|out| unsafe { sys::pidail_policy_create_custom(&callbacks, out) }) {
            Ok(raw) => Policy::from_raw(raw),
            Err(e) => {
                // On failure the library does not call destroy: the state is still ours.
                // SAFETY: user_data came from Box::into_raw above and was not taken.
                drop(unsafe { Box::from_raw(user_data) });
                Err(e)
            }
        }
    }
}

impl Drop for Policy {
    fn drop(&mut self) {
        // SAFETY: owned, freed once. A host policy's destroy callback runs
        // here and may park a panic.
        unsafe { sys::pidail_policy_free(self.raw.as_ptr()) }
        callback::resume_pending_panic_in_drop();
    }
}

impl fmt::Debug for Policy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Policy")
            .field("obs_dim", &self.obs_dim)
            .field("action_space", &self.action_space().ok())
            .finish()
    }
}

/// A host's policy: writes the action for an observation. Implemented by
/// every `Fn(&[f32], &mut [f32]) -> pidail::Result<()>` closure that is
/// `Send + Sync`.
///
/// `Send + Sync` because a [`Policy`] may act from several threads at once.
/// An `Err` fails the library call that ran it with that error's status (its
/// message is appended to the library's); a panic does the same and resumes
/// when the library call returns.
pub trait HostPolicy: Send + Sync {
    /// Write the action for `obs` (obs_dim floats) into `action` (the action
    /// space's size; a discrete action as its index in one float).
    fn act(&self, obs: &[f32], action: &mut [f32]) -> Result<()>;
}

impl<F> HostPolicy for F
where
    F: Fn(&[f32], &mut [f32]) -> Result<()> + Send + Sync,
{
    fn act(&self, obs: &[f32], action: &mut [f32]) -> Result<()> {
        self(obs, action)
    }
}

struct HostPolicyState {
    policy: Box<dyn HostPolicy>,
    obs_dim: usize,
    action_size: usize,
}

unsafe extern "C" fn act_trampoline(
    user_data: *mut c_void,
    obs: *const f32,
    action_out: *mut f32,
) -> sys::pidail_status {
    // SAFETY: user_data is this policy's state, only read here (the policy is
    // Sync); the library passes obs_dim floats and room for the action.
    let state = &*(user_data as *const HostPolicyState);
    let obs = std::slice::from_raw_parts(obs, state.obs_dim);
    let action = std::slice::from_raw_parts_mut(action_out, state.action_size);
    callback::status_of(|| state.policy.act(obs, action))
}

unsafe extern "C" fn destroy_trampoline(user_data: *mut c_void) {
    // SAFETY: called once, by pidail_policy_free, with the pointer from Box::into_raw.
    let state = Box::from_raw(user_data as *mut HostPolicyState);
    callback::guard_destroy(move || drop(state));
}
