/**
 * @file env.h
 * @brief Environments with Gymnasium's semantics: built-in, host-defined, vectorised.
 *
 * Environments produce demonstrations and evaluate learned policies. The
 * built-in ones behave exactly like Gymnasium's (same dynamics, rewards,
 * time limits, and — through numpy's PCG64 stream — the same initial state
 * for the same seed), so results carry over. `reset` starts an episode;
 * `step` returns the reward and whether the episode `terminated` (a terminal
 * state) or was `truncated` (cut off by the time limit). Stepping before the
 * first reset or after an episode ended is ::PIDAIL_ESTATE.
 *
 * Built-in ids: `"CartPole-v1"` (options `sutton_barto_reward=0|1`,
 * `max_episode_steps=N`, default 500) and `"LunarLander-v3"` (options
 * `continuous=0|1`, `gravity=G` (-12 < G < 0, default -10), `enable_wind=0|1`,
 * `wind_power=P` (0 .. 20, default 15), `turbulence_power=T` (0 .. 2,
 * default 1.5), `max_episode_steps=N`, default 1000), `"Pendulum-v1"` (options
 * `g=G` (default 10), `max_episode_steps=N`, default 200), and the v5 locomotion
 * robots on ODE, `"HopperODE-v0"`, `"Walker2dODE-v0"`, `"HalfCheetahODE-v0"`
 * and `"AntODE-v0"` (options: every v5 reward weight and health range,
 * `reset_noise_scale`, `frame_skip`, `physics_steps`, `max_episode_steps`,
 * Ant's `include_cfrc_ext_in_observation`; their reward terms through
 * pidail_env_info()). docs/environments.md describes each.
 */
#ifndef PIDAIL_ENV_H
#define PIDAIL_ENV_H

#include "pidail/base.h"

PIDAIL_EXTERN_C_BEGIN

/** reset() without reseeding: continue the environment's random stream. */
#define PIDAIL_SEED_NONE UINT64_MAX

/** Opaque environment; release with pidail_env_free(). */
typedef struct pidail_env pidail_env;

/** The kind of a space. */
typedef enum pidail_space_kind {
    PIDAIL_SPACE_DISCRETE = 0, /**< actions 0 .. n - 1 */
    PIDAIL_SPACE_BOX = 1       /**< dim float32 values between low and high */
} pidail_space_kind;

/** An observation or action space, as Gymnasium describes it. */
typedef struct pidail_space {
    uint32_t struct_size;   /**< sizeof(pidail_space), set by the caller */
    pidail_space_kind kind; /**< discrete or box */
    int32_t n;              /**< discrete: number of actions; box: 0 */
    int32_t dim;            /**< box: number of values; discrete: 1 */
    const float* low;       /**< box: dim lower bounds (may be -inf); NULL for discrete */
    const float* high;      /**< box: dim upper bounds (may be +inf); NULL for discrete */
} pidail_space;

/** What one step returned besides the observation. */
typedef struct pidail_step_result {
    uint32_t struct_size; /**< sizeof(pidail_step_result), set by the caller */
    double reward;        /**< the step's reward */
    bool terminated;      /**< a terminal state was reached: no future reward */
    bool truncated;       /**< the time limit cut the episode off (the state is not terminal) */
} pidail_step_result;

/**
 * Make a built-in environment.
 *
 * @param id      e.g. "CartPole-v1"
 * @param options "key=value" pairs separated by spaces or commas, or NULL
 * @param out     receives the environment on success
 * @return ::PIDAIL_ENOTFOUND for an unknown id or option key (the message lists
 *         the valid ones); ::PIDAIL_EINVAL for a value that does not parse or is
 *         out of range
 */
PIDAIL_API pidail_status pidail_env_make(const char* id, const char* options, pidail_env** out);

/**
 * Describe the observation space. The bounds are borrowed from `env`.
 *
 * @param env the environment
 * @param out receives the space; set out->struct_size first
 */
PIDAIL_API pidail_status pidail_env_observation_space(const pidail_env* env, pidail_space* out);

/**
 * Describe the action space. The bounds are borrowed from `env`.
 *
 * @param env the environment
 * @param out receives the space; set out->struct_size first
 */
PIDAIL_API pidail_status pidail_env_action_space(const pidail_env* env, pidail_space* out);

/**
 * Start an episode. A seed gives Gymnasium's initial state for that seed;
 * ::PIDAIL_SEED_NONE continues the random stream (an environment never seeded
 * starts from seed 0). If a host-defined environment's reset callback fails,
 * an episode in progress is over (reset again).
 *
 * @param env      the environment
 * @param seed     the seed, or ::PIDAIL_SEED_NONE
 * @param obs_out  receives the first observation
 * @param capacity floats `obs_out` can hold (at least the observation's dim)
 */
PIDAIL_API pidail_status pidail_env_reset(pidail_env* env, uint64_t seed, float* obs_out, size_t capacity);

/**
 * One step with an action as floats: the action's dim values for a box space,
 * or one float holding the action's index (0.0, 1.0, ...) for a discrete one.
 *
 * @param env        the environment
 * @param action     the action
 * @param action_len floats in `action`
 * @param obs_out    receives the next observation
 * @param capacity   floats `obs_out` can hold
 * @param out        receives reward and flags; set out->struct_size first
 * @return ::PIDAIL_ESTATE before the first reset or after the episode ended;
 *         ::PIDAIL_EINVAL for an action outside the action space. On error
 *         nothing changed, except that a failure inside a host-defined
 *         environment's callback ends the episode.
 */
PIDAIL_API pidail_status pidail_env_step(pidail_env* env, const float* action, size_t action_len, float* obs_out,
                                         size_t capacity, pidail_step_result* out);

/**
 * One step of an environment with a discrete action space.
 *
 * @param env      the environment
 * @param action   0 .. n - 1
 * @param obs_out  receives the next observation
 * @param capacity floats `obs_out` can hold
 * @param out      receives reward and flags; set out->struct_size first
 */
PIDAIL_API pidail_status pidail_env_step_discrete(pidail_env* env, int32_t action, float* obs_out, size_t capacity,
                                                  pidail_step_result* out);

/**
 * Copy the environment's whole dynamic state: the steps of the episode so far,
 * whether it ended, then the model's values — CartPole's four physics values;
 * for LunarLander how the episode came about (the random stream before its
 * reset and every action since, because Box2D's solver caches cannot be
 * written back), so its length grows with the episode; for the legged robots
 * MuJoCo's qpos and qvel, then ODE's own body states (13 per simulated body,
 * and the root's unwrapped angle), which restore the world bit for bit. With
 * `state_out` NULL only the length is reported.
 *
 * @param env       the environment
 * @param state_out receives the values, or NULL
 * @param capacity  doubles `state_out` can hold
 * @param len_out   receives the number of values
 */
PIDAIL_API pidail_status pidail_env_get_state(const pidail_env* env, double* state_out, size_t capacity,
                                              size_t* len_out);

/**
 * Restore a state taken with pidail_env_get_state() from an environment of the
 * same id and options (LunarLander replays the episode into a fresh world,
 * which gives the same world bit for bit). The legged robots also take just
 * the step count, the phase, qpos and qvel (2 + nq + nv values): the bodies
 * are then placed by forward kinematics, as MuJoCo's set_state does, and
 * ODE's body states in a full state are used instead of qpos and qvel when
 * given. Values are checked first; on error nothing changes. A state whose
 * phase says running must be one the episode could still be running at: a
 * CartPole past |x| = 2.4 or |theta| = 12 degrees is ::PIDAIL_EINVAL (give
 * phase 2, ended, instead). A host-defined environment's state lives in the host:
 * ::PIDAIL_EUNSUPPORTED, as for pidail_env_get_state().
 *
 * @param env   the environment
 * @param state the values
 * @param len   their number (::PIDAIL_ESHAPE when it is not this env's)
 */
PIDAIL_API pidail_status pidail_env_set_state(pidail_env* env, const double* state, size_t len);

/**
 * Draw the current state as Gymnasium's rgb_array rendering shows it, into
 * packed RGB24: width * height * 3 bytes, rows top to bottom, no padding.
 * Drawn with Cairo at any size (the picture is Gymnasium's 600 x 400 scaled).
 *
 * @param env      a built-in environment that has been reset (else ::PIDAIL_ESTATE)
 * @param rgb_out  receives the pixels
 * @param capacity bytes `rgb_out` can hold (at least width * height * 3)
 * @param width    pixels, 1 .. 8192
 * @param height   pixels, 1 .. 8192
 * @return ::PIDAIL_EUNSUPPORTED for a host-defined environment
 */
PIDAIL_API pidail_status pidail_env_render(const pidail_env* env, uint8_t* rgb_out, size_t capacity, int32_t width,
                                           int32_t height);

/**
 * The names of the values an environment reports beside its reward, as
 * Gymnasium's info dict has them: for the legged robots the reward terms
 * ("reward_forward", "reward_ctrl", "reward_survive", Ant's "reward_contact")
 * and positions and velocities ("x_position", "x_velocity", ...); CartPole,
 * LunarLander and host-defined environments have none (count 0). The strings
 * belong to the environment and live as long as it does. With `names_out`
 * NULL only the count is reported.
 *
 * @param env       the environment
 * @param names_out receives `count` string pointers, or NULL
 * @param capacity  pointers `names_out` can hold
 * @param count_out receives the number of names
 */
PIDAIL_API pidail_status pidail_env_info_names(const pidail_env* env, const char** names_out, size_t capacity,
                                               size_t* count_out);

/**
 * The values named by pidail_env_info_names() after the last reset or step, in
 * that order. A reset reports the positions and 0 for the step-only values
 * (velocities, reward terms). With `values_out` NULL only the count is reported.
 *
 * @param env        the environment
 * @param values_out receives the values, or NULL
 * @param capacity   doubles `values_out` can hold
 * @param count_out  receives the number of values
 */
PIDAIL_API pidail_status pidail_env_info(const pidail_env* env, double* values_out, size_t capacity, size_t* count_out);

/** Release an environment (and a host-defined one's user data through its destroy callback); NULL is a no-op. */
PIDAIL_API void pidail_env_free(pidail_env* env);

/** A host-defined environment (a game, a robot, a simulator): its spaces and callbacks. */
typedef struct pidail_env_callbacks {
    uint32_t struct_size;           /**< sizeof(pidail_env_callbacks), set by the caller */
    pidail_space observation_space; /**< copied at creation, bounds included (a box of dim values) */
    pidail_space action_space;      /**< copied at creation */
    int32_t max_episode_steps;      /**< the time limit; 0: none */
    /** Start an episode: write the first observation (obs dim floats); return ::PIDAIL_OK or an error status. */
    pidail_status (*reset)(void* user_data, uint64_t seed, float* obs_out);
    /** One step: `action` as in pidail_env_step(); write the observation and set out->reward, terminated, truncated. */
    pidail_status (*step)(void* user_data, const float* action, float* obs_out, pidail_step_result* out);
    void (*destroy)(void* user_data); /**< called by pidail_env_free(); may be NULL */
    void* user_data;                  /**< passed to every callback */
} pidail_env_callbacks;

/**
 * Wrap a host-defined environment so that every part of pidail can use it
 * like a built-in one. A callback's error status comes back from the call
 * that ran it (with a message naming the callback); non-finite observations
 * or rewards are ::PIDAIL_EINVAL.
 *
 * @param callbacks spaces and callbacks; reset and step are required
 * @param out       receives the environment on success (on failure destroy is not called)
 */
PIDAIL_API pidail_status pidail_env_create_custom(const pidail_env_callbacks* callbacks, pidail_env** out);

/** n copies of a built-in environment stepped in parallel, resetting themselves. */
typedef struct pidail_vec_env pidail_vec_env;

/**
 * Make a vector environment: `n` copies of a built-in environment.
 *
 * @param id      a built-in id
 * @param options as for pidail_env_make()
 * @param n       copies, 1 .. 65536
 * @param threads 0: one per core; results do not depend on it
 * @param out     receives the vector environment
 */
PIDAIL_API pidail_status pidail_vec_env_make(const char* id, const char* options, int32_t n, int32_t threads,
                                             pidail_vec_env** out);

/** Number of copies; 0 for NULL. */
PIDAIL_API int32_t pidail_vec_env_size(const pidail_vec_env* v);

/**
 * Describe the copies' observation space (the same for every copy; bounds
 * borrowed from `v`).
 *
 * @param v   the vector environment
 * @param out receives the space; set out->struct_size first
 */
PIDAIL_API pidail_status pidail_vec_env_observation_space(const pidail_vec_env* v, pidail_space* out);
/**
 * Describe the copies' action space (bounds borrowed from `v`).
 *
 * @param v   the vector environment
 * @param out receives the space; set out->struct_size first
 */
PIDAIL_API pidail_status pidail_vec_env_action_space(const pidail_vec_env* v, pidail_space* out);
/**
 * Reset every copy: copy i with `seed + i` (Gymnasium's vector seeding), or
 * all with ::PIDAIL_SEED_NONE. The last copy's seed must stay below
 * ::PIDAIL_SEED_NONE (else ::PIDAIL_EINVAL).
 *
 * @param v        the vector environment
 * @param seed     the first copy's seed, or ::PIDAIL_SEED_NONE
 * @param obs_out  receives n observations, one after another
 * @param capacity floats `obs_out` can hold
 */
PIDAIL_API pidail_status pidail_vec_env_reset(pidail_vec_env* v, uint64_t seed, float* obs_out, size_t capacity);

/**
 * Step every copy. A copy whose episode ended on the previous call is reset
 * instead (continuing its random stream): it returns its first observation
 * with reward 0 and both flags false, and ignores its action — Gymnasium's
 * "next step" autoreset. The results equal stepping the copies one by one.
 * A bad action changes nothing. When copies fail while stepping (a robot's
 * simulation diverging: ::PIDAIL_ENUMERIC), every other copy still steps and
 * all outputs are written: the failed copies read as truncated with reward 0
 * (their observation slots left as they were) and reset on the next call, and
 * the status and message are the first failed copy's, naming its index.
 *
 * @param v            the vector environment
 * @param actions      n actions of the action space's size each, as in pidail_env_step()
 * @param actions_len  floats in `actions`
 * @param obs_out      receives n observations
 * @param obs_capacity floats `obs_out` can hold
 * @param rewards      receives n rewards
 * @param terminated   receives n flags
 * @param truncated    receives n flags
 * @param n            length of rewards, terminated and truncated (the number of copies)
 */
PIDAIL_API pidail_status pidail_vec_env_step(pidail_vec_env* v, const float* actions, size_t actions_len,
                                             float* obs_out, size_t obs_capacity, double* rewards, uint8_t* terminated,
                                             uint8_t* truncated, size_t n);

/** Release a vector environment; NULL is a no-op. */
PIDAIL_API void pidail_vec_env_free(pidail_vec_env* v);

PIDAIL_EXTERN_C_END

#endif /* PIDAIL_ENV_H */
