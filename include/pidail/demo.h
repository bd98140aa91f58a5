/**
 * @file demo.h
 * @brief Demonstrators: built-in experts, noise, and collecting demonstrations.
 *
 * pidail_collect() rolls any demonstrator policy out in an environment and
 * records a dataset, with optional noise, marking every step whose action
 * deviated from what the clean demonstrator would have done — the ground
 * truth that pidail_prune_report_quality() scores pruning against.
 */
#ifndef PIDAIL_DEMO_H
#define PIDAIL_DEMO_H

#include "pidail/base.h"
#include "pidail/dataset.h"
#include "pidail/env.h"
#include "pidail/policy.h"

PIDAIL_EXTERN_C_BEGIN

/**
 * A built-in expert for an environment: "CartPole-v1" (a state-feedback
 * controller that balances to the 500-step limit), "LunarLander-v3"
 * (Gymnasium's heuristic lander; option `continuous=1` for the continuous
 * action space, which must match the environment's; with `trained=1` as
 * well, a SAC policy trained by pidail instead, and `checkpoint=N` its
 * checkpoints), or one of the robots
 * ("HopperODE-v0", "Walker2dODE-v0", "HalfCheetahODE-v0", "AntODE-v0"): a
 * network policy trained by pidail (SAC for the Hopper and the HalfCheetah,
 * PPO for the Walker2d and the Ant) and compiled into the library. A robot's
 * option `checkpoint=N` gives instead the policy saved after N environment
 * steps of that training, a demonstrator "not trained to convergence" of
 * known quality (docs/experts.md lists the checkpoints, their returns and
 * the commands that made them); the default 0 is the final policy. The
 * policies are ordinary network policies: save, evaluate and act with them
 * like a trained one.
 *
 * @param env_id  the environment's id
 * @param options expert options ("key=value" as for pidail_env_make()), or NULL
 * @param out     receives the policy
 * @return ::PIDAIL_ENOTFOUND for an id without an expert (the message lists
 *         those with one), an unknown option, or a checkpoint that was not
 *         kept (the message lists those that were)
 */
PIDAIL_API pidail_status pidail_expert_make(const char* env_id, const char* options, pidail_policy** out);

/** Which noise makes the demonstrator inconsistent (docs/demonstrators.md). */
typedef enum pidail_noise_kind {
    PIDAIL_NOISE_NONE = 0,      /**< the demonstrator's own actions */
    PIDAIL_NOISE_EPSILON = 1,   /**< with probability epsilon, a uniformly random action */
    PIDAIL_NOISE_GAUSSIAN = 2,  /**< continuous actions: a = clip(a* + N(0, sigma^2)) per dimension */
    PIDAIL_NOISE_INDECISIVE = 3 /**< the paper's indecisive demonstrator: random actions with probability
                                     epsilon, but only in a fraction of the state space's regions */
} pidail_noise_kind;

/** Options of pidail_collect()'s noise; fill with pidail_noise_def_init(). */
typedef struct pidail_noise_def {
    uint32_t struct_size;    /**< set by pidail_noise_def_init() */
    pidail_noise_kind kind;  /**< default ::PIDAIL_NOISE_NONE */
    double epsilon;          /**< EPSILON, INDECISIVE: probability of a random action, 0 .. 1; default 0.1 */
    double sigma;            /**< GAUSSIAN: the noise's standard deviation, > 0; default 0.1 */
    double region_fraction;  /**< INDECISIVE: share of the regions where the demonstrator is unsure
                                  (round(region_fraction * regions) of them, drawn by the seed), 0 .. 1;
                                  default 0.5 */
    int32_t regions;         /**< INDECISIVE: k-means regions over the clean demonstrator's own states,
                                  1 .. 65536; default 20 */
    uint64_t seed;           /**< the noise's random streams (one per episode) and regions; default 0 */
    double deviation_norm;   /**< GAUSSIAN: a step counts as deviated when ||a - a*|| exceeds this, >= 0;
                                  0 (default): sigma * sqrt(action dim) */
    int32_t region_episodes; /**< INDECISIVE: clean episodes whose states define the regions (reset seeds
                                  seed, seed + 1, ...), 1 .. 100000; default 10 */
} pidail_noise_def;

/** Fill `def` with the defaults; see pidail_kmeans_def_init() for `size`. */
PIDAIL_API pidail_status pidail_noise_def_init(pidail_noise_def* def, size_t size);
/** pidail_noise_def_init() with the size of the struct `def` points to. */
#define PIDAIL_NOISE_DEF_INIT(def) pidail_noise_def_init((def), sizeof *(def))

/**
 * Roll `demonstrator` out for `episodes` episodes, episode e starting from
 * pidail_env_reset(env, seed + e), into a new dataset with the deviated flags
 * set. The env must have a time limit (built-ins do), and seed + episodes - 1
 * must stay below ::PIDAIL_SEED_NONE.
 *
 * @param env             the environment (it is reset and stepped)
 * @param demonstrator    a policy whose spaces match the env's (else ::PIDAIL_ESHAPE)
 * @param noise           noise options, or NULL for none
 * @param episodes        number of episodes, >= 0
 * @param seed            the first episode's reset seed
 * @param demonstrator_id recorded with every transition, >= 0
 * @param out             receives the dataset
 */
PIDAIL_API pidail_status pidail_collect(pidail_env* env, const pidail_policy* demonstrator,
                                        const pidail_noise_def* noise, int32_t episodes, uint64_t seed,
                                        int32_t demonstrator_id, pidail_dataset** out);

PIDAIL_EXTERN_C_END

#endif /* PIDAIL_DEMO_H */
