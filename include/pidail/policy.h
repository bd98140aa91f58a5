/**
 * @file policy.h
 * @brief Policies: whatever acts in an environment, and scoring one.
 *
 * A ::pidail_policy maps an observation to an action. It comes from a
 * built-in expert (pidail_expert_make() in demo.h), a learner (learn.h), a
 * file (pidail_policy_load()) or a host program's own code
 * (pidail_policy_create_custom()). A policy never changes once made, so one
 * may act from several threads at once. pidail_evaluate() scores a policy
 * over seeded episodes.
 */
#ifndef PIDAIL_POLICY_H
#define PIDAIL_POLICY_H

#include "pidail/base.h"
#include "pidail/env.h"

PIDAIL_EXTERN_C_BEGIN

/** Opaque policy; release with pidail_policy_free(). */
typedef struct pidail_policy pidail_policy;

/** Values per observation the policy takes; 0 for NULL. */
PIDAIL_API int32_t pidail_policy_observation_dim(const pidail_policy* p);

/**
 * Describe the policy's action space (bounds borrowed from `p`).
 *
 * @param p   the policy
 * @param out receives the space; set out->struct_size first
 */
PIDAIL_API pidail_status pidail_policy_action_space(const pidail_policy* p, pidail_space* out);

/**
 * The action for one observation, as floats: a box action's dim values, or a
 * discrete action's index as one float.
 *
 * @param p          the policy
 * @param obs        the observation (finite values, else ::PIDAIL_EINVAL)
 * @param obs_len    floats in `obs` (must be the policy's observation dim)
 * @param action_out receives the action
 * @param capacity   floats `action_out` can hold
 */
PIDAIL_API pidail_status pidail_policy_act(const pidail_policy* p, const float* obs, size_t obs_len, float* action_out,
                                           size_t capacity);

/**
 * The action index for one observation, for discrete action spaces
 * (::PIDAIL_EUNSUPPORTED for a box).
 *
 * @param p          the policy
 * @param obs        the observation
 * @param obs_len    floats in `obs`
 * @param action_out receives the index
 */
PIDAIL_API pidail_status pidail_policy_act_discrete(const pidail_policy* p, const float* obs, size_t obs_len,
                                                    int32_t* action_out);

/**
 * Actions for many observations: row i of `obs` gives actions_out's i-th
 * action (its size floats, discrete: the index as a float).
 *
 * @param p           the policy
 * @param obs         rows x (the policy's observation dim), any strides
 * @param actions_out receives rows actions, one after another
 * @param capacity    floats `actions_out` can hold
 */
PIDAIL_API pidail_status pidail_policy_act_batch(const pidail_policy* p, const pidail_matrix_view* obs,
                                                 float* actions_out, size_t capacity);

/**
 * Save a trained policy as an .npz that numpy reads (docs/formats.md has the
 * layout), atomically: the file is replaced whole or not at all.
 *
 * @param p    a trained policy: a network (pidail_bc_train()) or a table
 *             (pidail_tabular_train(), saved with its discretisation: the
 *             grid, or the cluster centres, scaling and metric), the robots'
 *             and the trained lander's built-in experts (networks too); the
 *             CartPole and heuristic lander experts are ::PIDAIL_EUNSUPPORTED
 *             (make them again by name)
 * @param path where to write
 */
PIDAIL_API pidail_status pidail_policy_save(const pidail_policy* p, const char* path);

/**
 * Load a policy saved with pidail_policy_save().
 *
 * @param path the file
 * @param out  receives the policy
 * @return ::PIDAIL_ENOTFOUND for a missing file; ::PIDAIL_EFORMAT for a damaged,
 *         foreign or inconsistent one (the message names the member)
 */
PIDAIL_API pidail_status pidail_policy_load(const char* path, pidail_policy** out);

/**
 * A second handle on the same policy, to free on its own. Policies never
 * change once made, so the two share one copy of the weights (a host
 * policy's destroy callback runs when the last handle is freed). The way to
 * keep a policy a progress report lends (pidail_progress.policy) past the
 * callback.
 *
 * @return ::PIDAIL_EINVAL for a NULL p or out
 */
PIDAIL_API pidail_status pidail_policy_clone(const pidail_policy* p, pidail_policy** out);

/** Release a policy; NULL is a no-op, and so is a handle a progress report lends. */
PIDAIL_API void pidail_policy_free(pidail_policy* p);

/** A host's policy: what pidail_policy_create_custom() needs. */
typedef struct pidail_policy_callbacks {
    uint32_t struct_size;      /**< sizeof(pidail_policy_callbacks), set by the caller */
    int32_t obs_dim;           /**< observation values the policy reads, 1 .. 2^20 */
    pidail_space action_space; /**< copied at creation, bounds included */
    /** Write the action for `obs` (obs_dim floats) into action_out (the space's size floats; discrete:
        the index as a float); return ::PIDAIL_OK or an error status. May be called from several
        threads at once only if the host's code allows it. */
    pidail_status (*act)(void* user_data, const float* obs, float* action_out);
    void (*destroy)(void* user_data); /**< called by pidail_policy_free(); may be NULL */
    void* user_data;                  /**< passed to every callback */
} pidail_policy_callbacks;

/**
 * Wrap a host's policy (a human interface, a game's AI, another library's
 * agent) so that pidail_collect(), pidail_evaluate() and the rest can use it
 * like a built-in one. A callback's error status comes back from the call
 * that ran it, with a message naming the callback; a discrete action that is
 * not an index of the space, or a non-finite box action, is ::PIDAIL_EINVAL.
 * It cannot be saved (::PIDAIL_EUNSUPPORTED): it lives in the host.
 *
 * @param callbacks the spaces and callbacks; act is required
 * @param out       receives the policy on success (on failure destroy is not called)
 */
PIDAIL_API pidail_status pidail_policy_create_custom(const pidail_policy_callbacks* callbacks, pidail_policy** out);

/** What pidail_evaluate() measured. */
typedef struct pidail_eval_result {
    uint32_t struct_size; /**< sizeof(pidail_eval_result), set by the caller */
    int32_t episodes;     /**< episodes played */
    double mean_return;   /**< mean undiscounted return */
    double std_return;    /**< population standard deviation of the returns */
    double stderr_return; /**< std_return / sqrt(episodes) */
    double mean_length;   /**< mean episode length in steps */
} pidail_eval_result;

/**
 * Play `episodes` episodes, episode i from pidail_env_reset(env, seed + i),
 * acting deterministically (seed + episodes - 1 must stay below
 * ::PIDAIL_SEED_NONE).
 *
 * @param p        the policy (its spaces must match the env's, else ::PIDAIL_ESHAPE)
 * @param env      an environment with a time limit
 * @param episodes >= 1
 * @param seed     the first episode's seed
 * @param out      receives the result; set out->struct_size first
 */
PIDAIL_API pidail_status pidail_evaluate(const pidail_policy* p, pidail_env* env, int32_t episodes, uint64_t seed,
                                         pidail_eval_result* out);

PIDAIL_EXTERN_C_END

#endif /* PIDAIL_POLICY_H */
