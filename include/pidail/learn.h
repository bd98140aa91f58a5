/**
 * @file learn.h
 * @brief Policies: whatever acts in an environment.
 *
 * A ::pidail_policy maps an observation to an action. Today's policies are
 * the built-in experts (pidail_expert_make() in demo.h); the learners add
 * trained networks and tables. A policy never changes once made, so one may
 * act from several threads at once.
 */
#ifndef PIDAIL_LEARN_H
#define PIDAIL_LEARN_H

#include "pidail/base.h"
#include "pidail/cluster.h"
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
 * @param obs        the observation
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

/** Release a policy; NULL is a no-op. */
PIDAIL_API void pidail_policy_free(pidail_policy* p);

PIDAIL_EXTERN_C_END

#endif /* PIDAIL_LEARN_H */
