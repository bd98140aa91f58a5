/**
 * @file learn.h
 * @brief Learners: behavior cloning, tabular learners, DQfD, SQIL, SAC, PPO and GAIL.
 *
 * Each learner takes demonstrations (and, when it interacts, an
 * environment) and hands back a ::pidail_policy (policy.h). Options come in
 * defs built from shared parts: ::pidail_network_def, ::pidail_eval_def, and
 * for the learners that learn from a replay of transitions
 * ::pidail_off_policy_def (network, optimiser, replay, target network,
 * schedule, evaluation), so that every such learner reads its common options
 * from the same place. The nested parts never grow; new options are
 * appended to the outer def.
 */
#ifndef PIDAIL_LEARN_H
#define PIDAIL_LEARN_H

#include "pidail/base.h"
#include "pidail/dataset.h"
#include "pidail/env.h"
#include "pidail/policy.h"

PIDAIL_EXTERN_C_BEGIN

/* The tabular learner's states are a clustering (cluster.h); a pointer to
   one needs only the struct's name. */
struct pidail_clustering;

/** Hidden-layer activation of a network. */
typedef enum pidail_activation {
    PIDAIL_ACTIVATION_TANH = 0, /**< tanh (SB3's and imitation's default) */
    PIDAIL_ACTIVATION_RELU = 1  /**< max(0, x) */
} pidail_activation;

/** A network's hidden layers, embedded in learner defs. */
typedef struct pidail_network_def {
    int32_t n_hidden;             /**< number of hidden layers, 1 .. 8 */
    int32_t hidden[8];            /**< their widths, 1 .. 65536 */
    pidail_activation activation; /**< hidden activation */
} pidail_network_def;

/** Optional evaluation during training. */
typedef struct pidail_eval_def {
    pidail_env* env;  /**< NULL: no evaluation */
    int32_t episodes; /**< episodes per evaluation, >= 1 */
    int64_t every;    /**< evaluate every this many epochs (BC) or environment steps (DQfD, SQIL, SAC), >= 1 */
    uint64_t seed;    /**< episode i of each evaluation starts from reset(seed + i) */
} pidail_eval_def;

/** Adam's step and gradient clipping, embedded in learner defs. */
typedef struct pidail_optimizer_def {
    double learning_rate; /**< Adam's step size, > 0 */
    double max_grad_norm; /**< clip the gradients' global L2 norm to this, >= 0; 0: no clipping */
} pidail_optimizer_def;

/** Options of pidail_bc_train(); fill with pidail_bc_def_init(). Defaults are imitation's. */
typedef struct pidail_bc_def {
    uint32_t struct_size;           /**< set by pidail_bc_def_init() */
    pidail_network_def network;     /**< default 2 x 32 tanh (FeedForward32Policy) */
    int32_t epochs;                 /**< passes over the demonstrations, >= 1; default 10 */
    int32_t batch_size;             /**< >= 1; default 32 */
    pidail_optimizer_def optimizer; /**< Adam: default step 1e-3, no gradient clipping */
    double ent_weight;              /**< weight of the entropy bonus, >= 0; default 1e-3 */
    double l2_weight;               /**< weight of ||theta||^2 / 2, >= 0; default 0 */
    bool normalize_observations;    /**< standardise inputs with the demonstrations' mean and std
                                         (stored with the policy); default true */
    uint64_t seed;                  /**< initial weights and batch order; default 0 */
    pidail_eval_def eval;           /**< default: none */
    pidail_progress_fn progress;    /**< optional; stage "bc", done = epochs, metrics "loss" and, when
                                         evaluating, "eval_return" */
    void* user_data;                /**< passed to progress */
} pidail_bc_def;

/** Fill `def` with the defaults; see pidail_kmeans_def_init() for `size`. */
PIDAIL_API pidail_status pidail_bc_def_init(pidail_bc_def* def, size_t size);
/** pidail_bc_def_init() with the size of the struct `def` points to. */
#define PIDAIL_BC_DEF_INIT(def) pidail_bc_def_init((def), sizeof *(def))

/**
 * Behavior cloning: minimise -mean log pi(a|s) - ent_weight * H(pi) +
 * l2_weight * ||theta||^2 / 2 with Adam. Discrete actions: a categorical
 * policy over the network's logits (acts by argmax); continuous: a Gaussian
 * with a learned state-independent log-std (acts by its mean).
 *
 * @param demos the demonstrations (not empty)
 * @param def   options, or NULL for defaults
 * @param out   receives the trained policy
 * @return ::PIDAIL_EINVAL for a bad option; ::PIDAIL_ENUMERIC if the loss
 *         diverges; ::PIDAIL_ECANCELLED on request
 */
PIDAIL_API pidail_status pidail_bc_train(const pidail_dataset* demos, const pidail_bc_def* def, pidail_policy** out);

/** Options of pidail_tabular_train(); fill with pidail_tabular_def_init(). */
typedef struct pidail_tabular_def {
    uint32_t struct_size;        /**< set by pidail_tabular_def_init() */
    int32_t grid_bins;           /**< > 0: a uniform grid of this many bins per feature over the
                                      demonstrations' range (at most 2^24 cells); 0 (default): the states
                                      are the clusters of the clustering passed */
    double learning_rate;        /**< Q-learning's step, (0, 1]; default 0.1 */
    double gamma;                /**< Q-learning's discount, 0 .. 1; default 0.99 */
    double epsilon;              /**< Q-learning's exploration, 0 .. 1; default 0.1 */
    int64_t q_steps;             /**< 0 (default): tabular BC; > 0: Q-learning with this many env steps */
    uint64_t seed;               /**< exploration and the first reset; default 0 */
    pidail_progress_fn progress; /**< optional; stage "tabular", done = Q-learning steps */
    void* user_data;             /**< passed to progress */
} pidail_tabular_def;

/** Fill `def` with the defaults; see pidail_kmeans_def_init() for `size`. */
PIDAIL_API pidail_status pidail_tabular_def_init(pidail_tabular_def* def, size_t size);
/** pidail_tabular_def_init() with the size of the struct `def` points to. */
#define PIDAIL_TABULAR_DEF_INIT(def) pidail_tabular_def_init((def), sizeof *(def))

/**
 * Tabular learners over a discretisation of the observations: the clusters
 * of `states` (new observations labelled by pidail_clustering_predict()) or a
 * uniform grid. With q_steps = 0, tabular BC: each state's majority action
 * (discrete; ties to the lowest index) or mean action (continuous); states
 * no demonstration visits take the overall majority or mean. With q_steps >
 * 0 (discrete actions), Q-learning: one pass over the demonstrations'
 * transitions, then epsilon-greedy interaction with `env`; states it never
 * updates keep the demonstrators' majority action.
 *
 * @param demos  the demonstrations (not empty)
 * @param states a clustering fitted to observations like the demonstrations'
 *               (copied into the policy: it may be freed afterwards), or NULL with grid_bins > 0
 * @param def    options, or NULL for defaults
 * @param env    for Q-learning, and for continuous actions the action bounds; may be NULL for BC
 * @param out    receives the policy
 */
PIDAIL_API pidail_status pidail_tabular_train(const pidail_dataset* demos, const struct pidail_clustering* states,
                                              const pidail_tabular_def* def, pidail_env* env, pidail_policy** out);

/** A replay of transitions and the batches drawn from it, embedded in learner defs. */
typedef struct pidail_replay_def {
    int64_t buffer_size; /**< the agent's transitions kept (demonstrations are kept apart), 1 .. 2^32 */
    int32_t batch_size;  /**< transitions per gradient step, 2 .. 65536 */
} pidail_replay_def;

/** A target network that trails the online one, embedded in learner defs. */
typedef struct pidail_target_def {
    int64_t update_every; /**< gradient steps between target updates, >= 1 */
    double tau;           /**< target <- tau online + (1 - tau) target, (0, 1]; 1: a copy */
} pidail_target_def;

/** How long a learner interacts and how often it learns, embedded in learner defs. */
typedef struct pidail_schedule_def {
    int64_t total_steps; /**< environment steps, >= 0 */
    int32_t train_every; /**< environment steps per gradient step, >= 1 */
} pidail_schedule_def;

/**
 * What every learner that learns from a replay of transitions (DQfD, SQIL,
 * SAC; continuous SQIL to come) shares, embedded as `off_policy` in its def.
 */
typedef struct pidail_off_policy_def {
    pidail_network_def network;     /**< the hidden layers: of the Q network (DQfD, SQIL), of the actor and of
                                         each critic (SAC) */
    pidail_optimizer_def optimizer; /**< Adam */
    pidail_replay_def replay;       /**< the agent's buffer and the batch size */
    pidail_target_def target;       /**< the target network */
    pidail_schedule_def schedule;   /**< interaction budget and training frequency */
    double gamma;                   /**< discount, 0 .. 1 */
    uint64_t seed;                  /**< weights, sampling, exploration and the first reset */
    pidail_eval_def eval;           /**< optional evaluation of the deterministic (greedy) policy every
                                         eval.every environment steps and at the end (eval.env must not be
                                         the training env) */
    pidail_progress_fn progress;    /**< optional; done counts environment steps (DQfD: pretraining
                                         updates first); metrics "loss" (SAC: then "actor_loss" and
                                         "ent_coef") and, in the report after an evaluation, "eval_return" */
    void* user_data;                /**< passed to progress */
} pidail_off_policy_def;

/**
 * Options of pidail_dqfd_train(); fill with pidail_dqfd_def_init(). The
 * defaults are DQfD's (Hester et al.: lambdas 1, 1, 1e-5, margin 0.8, n = 10,
 * demonstration priority bonus 1) on rl-baselines3-zoo's DQN network for
 * CartPole and LunarLander (2 x 256 ReLU).
 */
typedef struct pidail_dqfd_def {
    uint32_t struct_size;             /**< set by pidail_dqfd_def_init() */
    pidail_off_policy_def off_policy; /**< defaults: 2 x 256 ReLU; Adam 5e-4, gradients clipped to 10;
                                          buffer 100,000, batch 64; target copied every 500 steps;
                                          100,000 environment steps, one gradient step each; gamma
                                          0.99; seed 0; no evaluation; stage "dqfd" */
    bool dueling;                     /**< a dueling head, Q = V + A - mean(A); default true */
    int64_t pretrain_steps;           /**< gradient steps on the demonstrations alone first, >= 0; default 10,000 */
    int32_t n_step;                   /**< n of the n-step return, 1 .. 1000; default 10 */
    double margin;                    /**< large-margin loss's margin, >= 0; default 0.8 */
    double lambda_n;                  /**< weight of the n-step loss, >= 0; default 1 */
    double lambda_e;                  /**< weight of the large-margin loss, >= 0; default 1 */
    double lambda_l2;                 /**< L2 on the weights (Adam's weight decay), 0 .. 1; default 1e-5 */
    double per_alpha;                 /**< priority exponent, 0 .. 1 (0: uniform replay); default 0.4 */
    double per_beta0;                 /**< importance-weight exponent at the start, annealed to 1; default 0.6 */
    double per_eps;                   /**< priority floor, > 0; default 1e-3 */
    double demo_bonus;                /**< priority bonus of demonstrations, >= 0; default 1 */
    double epsilon_start;             /**< epsilon-greedy exploration at the first step, 0 .. 1; default 0.1 */
    double epsilon_end;               /**< ... and after epsilon_decay_steps (linear); default 0.01 */
    int64_t epsilon_decay_steps;      /**< >= 0; default 10,000 */
} pidail_dqfd_def;

/** Fill `def` with the defaults; see pidail_kmeans_def_init() for `size`. */
PIDAIL_API pidail_status pidail_dqfd_def_init(pidail_dqfd_def* def, size_t size);
/** pidail_dqfd_def_init() with the size of the struct `def` points to. */
#define PIDAIL_DQFD_DEF_INIT(def) pidail_dqfd_def_init((def), sizeof *(def))

/**
 * Deep Q-learning from demonstrations (discrete actions): the loss
 * J = J_DQ + lambda_n J_n + lambda_e J_E + lambda_l2 ||theta||^2 — double-DQN
 * 1-step and n-step Huber TD losses and the large-margin loss
 * max_a [Q(s, a) + margin [a != a_E]] - Q(s, a_E) on demonstration samples —
 * over prioritised batches; pretrain_steps updates on the demonstrations
 * alone, then epsilon-greedy interaction with `env`, whose transitions may be
 * overwritten when the buffer is full but the demonstrations never. n-step
 * windows stop at episode ends and at gaps pruning left. With `demos` NULL
 * or empty this is double DQN (with the same replay, n-step and dueling
 * options).
 *
 * @param env   the training environment, discrete actions (built-in or a host's)
 * @param demos demonstrations with the env's spaces, or NULL
 * @param def   options, or NULL for defaults
 * @param out   receives the greedy policy (a network policy: save, load, evaluate)
 * @return ::PIDAIL_EINVAL for a bad option; ::PIDAIL_ESHAPE for mismatched
 *         spaces; ::PIDAIL_ECANCELLED on request
 */
PIDAIL_API pidail_status pidail_dqfd_train(pidail_env* env, const pidail_dataset* demos, const pidail_dqfd_def* def,
                                           pidail_policy** out);

/** Options of pidail_sqil_train(); fill with pidail_sqil_def_init(). */
typedef struct pidail_sqil_def {
    uint32_t struct_size;             /**< set by pidail_sqil_def_init() */
    pidail_off_policy_def off_policy; /**< defaults as DQfD's (the batch is half demonstrations, half
                                          agent transitions); stage "sqil" */
    double temperature;               /**< alpha of the soft value alpha log sum exp(Q / alpha) and of the
                                           Boltzmann exploration, > 0 and at most 1e6; default 1 */
} pidail_sqil_def;

/** Fill `def` with the defaults; see pidail_kmeans_def_init() for `size`. */
PIDAIL_API pidail_status pidail_sqil_def_init(pidail_sqil_def* def, size_t size);
/** pidail_sqil_def_init() with the size of the struct `def` points to. */
#define PIDAIL_SQIL_DEF_INIT(def) pidail_sqil_def_init((def), sizeof *(def))

/**
 * SQIL (discrete actions) as real soft Q-learning: reward 1 for every
 * demonstrated transition and 0 for the agent's, each batch half of each,
 * targets r + gamma alpha log sum_a' exp(Q_target(s', a') / alpha) with the
 * squared soft Bellman error, and Boltzmann exploration
 * pi(a|s) ~ exp(Q(s, a) / alpha). (The `imitation` library's SQIL is a
 * hard-max DQN with these rewards.) The policy handed back acts greedily.
 *
 * @param env   the training environment, discrete actions
 * @param demos demonstrations with the env's spaces (not empty)
 * @param def   options, or NULL for defaults
 * @param out   receives the greedy policy
 */
PIDAIL_API pidail_status pidail_sqil_train(pidail_env* env, const pidail_dataset* demos, const pidail_sqil_def* def,
                                           pidail_policy** out);

/**
 * pidail_dqfd_train() acting in every copy of a vector environment each
 * step: each copy's episodes are transition streams of their own (n-step
 * windows never mix copies), a copy's self-reset step stores nothing, and
 * total_steps counts the stored transitions of all copies. The first
 * reset gives copy i the seed def->seed + i; buffer_size must exceed the
 * copy count. Evaluation uses def->eval.env as usual.
 */
PIDAIL_API pidail_status pidail_dqfd_train_vec(pidail_vec_env* env, const pidail_dataset* demos,
                                               const pidail_dqfd_def* def, pidail_policy** out);

/** pidail_sqil_train() acting in every copy of a vector environment; see pidail_dqfd_train_vec(). */
PIDAIL_API pidail_status pidail_sqil_train_vec(pidail_vec_env* env, const pidail_dataset* demos,
                                               const pidail_sqil_def* def, pidail_policy** out);

/** How a PPO option changes over training. */
typedef enum pidail_schedule_shape {
    PIDAIL_SCHEDULE_CONSTANT = 0, /**< the value throughout */
    PIDAIL_SCHEDULE_LINEAR = 1    /**< from the value at the start to 0 at total_steps (rl-baselines3-zoo's lin_) */
} pidail_schedule_shape;

/**
 * Options of pidail_ppo_train(); fill with pidail_ppo_def_init(). The
 * defaults are stable-baselines3's PPO (2 x 64 tanh actor and critic, lr
 * 3e-4, n_steps 2048, batch 64, 10 epochs, gamma 0.99, GAE lambda 0.95,
 * clip 0.2, advantages normalised, ent_coef 0, vf_coef 0.5, gradients
 * clipped to 0.5); rl-baselines3-zoo's tuned settings map onto the fields
 * one to one (docs/learning.md).
 */
typedef struct pidail_ppo_def {
    uint32_t struct_size;                         /**< set by pidail_ppo_def_init() */
    pidail_network_def policy_network;            /**< the actor's hidden layers; default 2 x 64 tanh */
    pidail_network_def value_network;             /**< the critic's (a separate network); default 2 x 64 tanh */
    pidail_optimizer_def optimizer;               /**< Adam (eps 1e-5): default step 3e-4, the global
                                                       gradient norm clipped to 0.5 */
    pidail_schedule_shape learning_rate_schedule; /**< default constant */
    int64_t total_steps;                          /**< environment steps of all copies, >= 0; rollouts
                                                       are taken until it is reached; default 100,000 */
    int32_t n_steps;                              /**< steps per copy per rollout, >= 1; default 2048 */
    int32_t batch_size;                           /**< minibatch size, >= 2 (>= 1 without
                                                       normalize_advantage); default 64 */
    int32_t n_epochs;                             /**< passes over each rollout, >= 1; default 10 */
    double gamma;                                 /**< discount, 0 .. 1; default 0.99 */
    double gae_lambda;                            /**< GAE's lambda, 0 .. 1; default 0.95 */
    double clip_range;                            /**< the surrogate's clip range, > 0; default 0.2 */
    pidail_schedule_shape clip_range_schedule;    /**< default constant */
    double clip_range_vf;                         /**< clip the value's change around the rollout's value
                                                       to this, >= 0; default 0: no clipping */
    bool normalize_advantage;                     /**< standardise advantages per minibatch; default true */
    double ent_coef;                              /**< weight of the entropy bonus, >= 0; default 0 */
    double vf_coef;                               /**< weight of the value loss, >= 0; default 0.5 */
    double target_kl;                             /**< > 0: stop a rollout's epochs when the approximate
                                                       KL passes 1.5 target_kl; default 0: never */
    double log_std_init;                          /**< continuous actions: the Gaussian's initial log-std,
                                                       -20 .. 20; default 0 */
    bool normalize_observations;                  /**< running observation normalisation (VecNormalize),
                                                       its mean and std stored in the policy; default false */
    bool normalize_rewards;                       /**< scale rewards by the std of the discounted return;
                                                       default false */
    double clip_observations;                     /**< normalised observations clipped to +-this during
                                                       training, > 0; default 10 */
    double clip_rewards;                          /**< scaled rewards clipped to +-this, > 0; default 10 */
    uint64_t seed;                                /**< weights, sampling, minibatches and the first reset
                                                       (copy i: seed + i); default 0 */
    pidail_eval_def eval;                         /**< optional deterministic evaluation each time the steps
                                                       pass a multiple of eval.every, and at the end */
    pidail_progress_fn progress;                  /**< optional; stage "ppo", after each rollout's update,
                                                       done = environment steps; see pidail_ppo_train() */
    void* user_data;                              /**< passed to progress */
} pidail_ppo_def;

/** Fill `def` with the defaults; see pidail_kmeans_def_init() for `size`. */
PIDAIL_API pidail_status pidail_ppo_def_init(pidail_ppo_def* def, size_t size);
/** pidail_ppo_def_init() with the size of the struct `def` points to. */
#define PIDAIL_PPO_DEF_INIT(def) pidail_ppo_def_init((def), sizeof *(def))

/**
 * Proximal policy optimisation with stable-baselines3's semantics: rollouts
 * of n_steps, GAE(lambda) with the value bootstrapped where the time limit
 * cut an episode off, n_epochs over shuffled minibatches of the clipped
 * surrogate plus vf_coef times the (optionally clipped) value loss minus
 * ent_coef times the entropy, one global gradient-norm clip, Adam. Discrete
 * actions: a categorical policy (acts by argmax); continuous: a diagonal
 * Gaussian with a state-independent log-std whose samples are clipped to
 * the bounds when acting (the policy acts by its mean). Progress metrics:
 * "loss", "policy_loss", "value_loss", "entropy_loss", "approx_kl",
 * "clip_fraction", "train_return" (mean of the last 100 training episodes,
 * NaN before the first ends), and "eval_return" right after an evaluation.
 * The policy keeps the observation normalisation's mean and std but not its
 * clip: it sees (obs - mean) / std unclipped.
 *
 * @param env the training environment (built-in or a host's), reset from def->seed
 * @param def options, or NULL for defaults
 * @param out receives the policy (a network policy: save, load, evaluate)
 * @return ::PIDAIL_EINVAL for a bad option; ::PIDAIL_ESHAPE for an evaluation
 *         env that does not match; ::PIDAIL_ENUMERIC if the loss diverges;
 *         ::PIDAIL_ECANCELLED on request
 */
PIDAIL_API pidail_status pidail_ppo_train(pidail_env* env, const pidail_ppo_def* def, pidail_policy** out);

/**
 * pidail_ppo_train() acting in every copy of a vector environment each
 * step (n_steps per copy per rollout); copy i starts from reset(def->seed +
 * i). A copy's self-reset step after its episode ended is no transition: it
 * is left out of the rollout's advantages and minibatches, though it counts
 * towards total_steps. The result does not depend on the vector env's
 * thread count.
 */
PIDAIL_API pidail_status pidail_ppo_train_vec(pidail_vec_env* env, const pidail_ppo_def* def, pidail_policy** out);

/** GAIL's discriminator (imitation's BasicRewardNet), embedded in ::pidail_gail_def. */
typedef struct pidail_reward_net_def {
    pidail_network_def network; /**< hidden layers; default 2 x 32 ReLU (imitation's build_mlp) */
    bool use_next_obs;          /**< the next observation among the inputs; default false */
    bool use_done;              /**< the episode-end flag (terminated or truncated) among the inputs; default false */
    bool normalize_input;       /**< a running normalisation of the inputs (imitation's RunningNorm: mean 0,
                                     variance 1, updated by each discriminator batch); default false */
} pidail_reward_net_def;

/**
 * Options of pidail_gail_train(); fill with pidail_gail_def_init() (the
 * `imitation` library's defaults) or pidail_gail_def_preset() (its docs
 * example and tuned settings by name). The embedded PPO def is the
 * generator's; its total_steps, seed, eval and progress are the whole
 * run's. Embedded by value, it fixes pidail_ppo_def's layout as the nested
 * parts' are fixed: PPO options to come are appended to both defs as a new
 * part, never inside pidail_ppo_def.
 */
typedef struct pidail_gail_def {
    uint32_t struct_size;               /**< set by pidail_gail_def_init() */
    pidail_ppo_def ppo;                 /**< the generator: stable-baselines3's PPO defaults; its progress
                                             callback hears stage "gail" once a round (see pidail_gail_train()) */
    pidail_reward_net_def reward_net;   /**< the discriminator */
    double disc_learning_rate;          /**< the discriminator's Adam step, > 0; default 1e-3 */
    double disc_max_grad_norm;          /**< clip the discriminator's gradient norm to this, >= 0; default 0: no
                                             clipping */
    int32_t demo_batch_size;            /**< demonstrated transitions per discriminator update (as many generator
                                             transitions join them), 1 .. the demonstrations' size; default 1024
                                             (imitation requires it; 1024 is its scripts' default) */
    int32_t n_disc_updates_per_round;   /**< discriminator updates after each rollout, >= 1; default 2 */
    int64_t gen_replay_buffer_capacity; /**< the newest generator transitions the discriminator samples from,
                                             0 .. 2^26; default 0: one rollout (n_steps x copies) */
} pidail_gail_def;

/** Fill `def` with the defaults; see pidail_kmeans_def_init() for `size`. */
PIDAIL_API pidail_status pidail_gail_def_init(pidail_gail_def* def, size_t size);
/** pidail_gail_def_init() with the size of the struct `def` points to. */
#define PIDAIL_GAIL_DEF_INIT(def) pidail_gail_def_init((def), sizeof *(def))

/**
 * Fill `def` (of `size` bytes, as for pidail_gail_def_init()) with a named
 * setting from the `imitation` library (docs/learning.md gives each
 * number's source): "default" (as pidail_gail_def_init()),
 * "docs_cartpole" (its documentation's CartPole example: PPO batch 64,
 * ent_coef 0, lr 4e-4, gamma 0.95, 5 epochs; RunningNorm inputs;
 * demo_batch_size 1024, replay 512, 8 updates; 800,000 steps; for an
 * 8-copy vector env), and its tuned seals settings "hopper", "walker2d",
 * "halfcheetah", "ant" (for an 8-copy vector env: n_steps is an eighth of
 * their rollout; 10^7 steps).
 *
 * @return ::PIDAIL_ENOTFOUND listing the names for any other name;
 *         ::PIDAIL_EDEF for a bad size
 */
PIDAIL_API pidail_status pidail_gail_def_preset(pidail_gail_def* def, size_t size, const char* name);
/** pidail_gail_def_preset() with the size of the struct `def` points to. */
#define PIDAIL_GAIL_DEF_PRESET(def, name) pidail_gail_def_preset((def), sizeof *(def), (name))

/**
 * Generative adversarial imitation learning as `imitation` runs it: rounds
 * of one PPO rollout (see pidail_ppo_train()) whose rewards are replaced by
 * the discriminator's softplus(logit) = -log(1 - D(s, a)), then
 * n_disc_updates_per_round Adam steps of the discriminator's binary
 * cross-entropy on demo_batch_size demonstrated transitions (label 1;
 * epochs over the demonstrations in shuffled order) against as many drawn
 * from the generator replay (label 0), then PPO's update of the rollout;
 * until ppo.total_steps is reached. Discrete actions enter the
 * discriminator one-hot, continuous ones as the values the env received.
 * Progress (after each round, stage "gail", done = environment steps):
 * "disc_loss", "disc_acc", "disc_acc_expert", "disc_acc_gen" (means over
 * the round's updates; a logit >= 0 predicts expert), "gen_reward" (the
 * rollout's mean learned reward), "policy_loss", "value_loss",
 * "entropy_loss", "approx_kl", "train_return" (the env's true return of
 * the last 100 training episodes, NaN before one ends), and "eval_return"
 * right after an evaluation (ppo.eval, on the env's true reward).
 *
 * @param env   the training environment (built-in or a host's), discrete or continuous actions
 * @param demos demonstrations with the env's spaces (not empty)
 * @param def   options, or NULL for defaults
 * @param out   receives the generator's deterministic policy (a network policy: save, load, evaluate)
 * @return ::PIDAIL_EINVAL for a bad option; ::PIDAIL_ESHAPE for
 *         demonstrations or an evaluation env whose spaces differ from the
 *         env's; ::PIDAIL_ENUMERIC if a loss diverges; ::PIDAIL_ECANCELLED on request
 */
PIDAIL_API pidail_status pidail_gail_train(pidail_env* env, const pidail_dataset* demos, const pidail_gail_def* def,
                                           pidail_policy** out);

/**
 * pidail_gail_train() acting in every copy of a vector environment each
 * step, with pidail_ppo_train_vec()'s semantics (copy i starts from
 * reset(def->ppo.seed + i); self-reset steps are no transitions). The
 * result does not depend on the vector env's thread count.
 */
PIDAIL_API pidail_status pidail_gail_train_vec(pidail_vec_env* env, const pidail_dataset* demos,
                                               const pidail_gail_def* def, pidail_policy** out);

/**
 * Options of pidail_sac_train(); fill with pidail_sac_def_init(). The
 * defaults are stable-baselines3's SAC (v2.x).
 */
typedef struct pidail_sac_def {
    uint32_t struct_size;             /**< set by pidail_sac_def_init() */
    pidail_off_policy_def off_policy; /**< defaults: 2 x 256 ReLU for the actor and each critic; Adam 3e-4 for
                                          the actor, the critics and the temperature, no gradient clipping;
                                          buffer 1,000,000, batch 256; targets Polyak-averaged with tau 0.005
                                          after every gradient step (target.update_every 1); 100,000
                                          environment steps, train_every 1; gamma 0.99; seed 0; no evaluation;
                                          stage "sac" */
    int64_t learning_starts;          /**< uniformly random actions and no training for this many environment
                                           steps first, >= 0; default 100 */
    int32_t gradient_steps;           /**< gradient steps each time training is due (every train_every steps),
                                           1 .. 10000; default 1 */
    bool learn_ent_coef;              /**< learn the entropy temperature alpha (SB3's ent_coef "auto"), starting
                                           from ent_coef; false: alpha stays ent_coef; default true */
    double ent_coef;                  /**< the temperature alpha: its start when learned, else its value,
                                           (0, 1e6]; default 1 */
    bool auto_target_entropy;         /**< the learned temperature steers the policy's entropy towards
                                           -dim(A) (SB3's "auto"); false: towards target_entropy; default true */
    double target_entropy;            /**< the target entropy when auto_target_entropy is false, finite; default 0 */
} pidail_sac_def;

/** Fill `def` with the defaults; see pidail_kmeans_def_init() for `size`. */
PIDAIL_API pidail_status pidail_sac_def_init(pidail_sac_def* def, size_t size);
/** pidail_sac_def_init() with the size of the struct `def` points to. */
#define PIDAIL_SAC_DEF_INIT(def) pidail_sac_def_init((def), sizeof *(def))

/**
 * Soft Actor-Critic (Haarnoja et al. 2018) for box actions, as
 * stable-baselines3 runs it. The actor is a diagonal Gaussian whose mean and
 * log-std (clamped to [-20, 2]) are one network's outputs, its samples
 * squashed by tanh and mapped linearly onto the env's bounds, with the
 * log-probability corrected for the squash; two critics Q(s, a) learn the
 * soft Bellman targets r + gamma (min_k Q'_k(s', a') - alpha log pi(a'|s'))
 * from Polyak-averaged target copies (no bootstrap after a terminated step;
 * a truncated one bootstraps); the actor minimises
 * mean(alpha log pi - min_k Q_k); alpha is learned towards the target
 * entropy or fixed. The first learning_starts steps act uniformly at random;
 * then every train_every steps, gradient_steps updates on batches drawn
 * uniformly from the replay. The policy handed back acts deterministically:
 * tanh of the mean on the bounds (a network policy: save, load, evaluate).
 *
 * @param env the training environment (built-in or a host's), box actions with finite bounds
 * @param def options, or NULL for defaults
 * @param out receives the policy
 * @return ::PIDAIL_EINVAL for a bad option (the message names the field and
 *         its value) or infinite action bounds; ::PIDAIL_ESHAPE for discrete
 *         actions or a mismatched eval.env; ::PIDAIL_ENUMERIC if a loss
 *         diverges; ::PIDAIL_ECANCELLED on request
 */
PIDAIL_API pidail_status pidail_sac_train(pidail_env* env, const pidail_sac_def* def, pidail_policy** out);

/**
 * pidail_sac_train() acting in every copy of a vector environment each
 * step: total_steps, learning_starts and train_every count the stored
 * transitions of all copies, a copy's self-reset step stores nothing, and
 * the first reset gives copy i the seed def->off_policy.seed + i;
 * buffer_size must exceed the copy count. The copies' threads do not change
 * the weights trained.
 */
PIDAIL_API pidail_status pidail_sac_train_vec(pidail_vec_env* env, const pidail_sac_def* def, pidail_policy** out);

/**
 * Options of pidail_sqil_sac_train(), SQIL for box actions; fill with
 * pidail_sqil_sac_def_init().
 */
typedef struct pidail_sqil_sac_def {
    uint32_t struct_size; /**< set by pidail_sqil_sac_def_init() */
    pidail_sac_def sac;   /**< the SAC underneath, with SAC's defaults (pidail_sac_def_init()); its progress
                               callback hears stage "sqil_sac". Filled by this def's _init: leave its
                               struct_size alone */
    double demo_fraction; /**< the share of every batch drawn from the demonstrations, strictly between 0 and 1
                               (at least one sample from each side); default 0.5, imitation's */
} pidail_sqil_sac_def;

/** Fill `def` with the defaults; see pidail_kmeans_def_init() for `size`. */
PIDAIL_API pidail_status pidail_sqil_sac_def_init(pidail_sqil_sac_def* def, size_t size);
/** pidail_sqil_sac_def_init() with the size of the struct `def` points to. */
#define PIDAIL_SQIL_SAC_DEF_INIT(def) pidail_sqil_sac_def_init((def), sizeof *(def))

/**
 * SQIL (Reddy et al. 2020) for box actions, as the `imitation` library runs
 * it with SAC: pidail_sac_train() except that every batch is
 * demo_fraction demonstrated transitions, rewarded 1, and the rest the
 * agent's own, rewarded 0 whatever the env paid (the env's reward is never
 * learned from). Demonstrated actions are mapped from the env's bounds onto
 * the squashed range as the agent's are; a demonstrated terminal step
 * bootstraps nothing. The policy handed back acts deterministically.
 *
 * @param env   the training environment (built-in or a host's), box actions with finite bounds
 * @param demos demonstrations with the env's spaces, continuous actions inside its bounds (not empty)
 * @param def   options, or NULL for defaults
 * @param out   receives the policy
 * @return ::PIDAIL_EINVAL for a bad option (named), no demonstrations, or a
 *         demonstrated action outside the bounds (its row and value named);
 *         ::PIDAIL_ESHAPE for demonstrations or an eval.env of other spaces,
 *         or discrete actions; ::PIDAIL_ENUMERIC if a loss diverges;
 *         ::PIDAIL_ECANCELLED on request
 */
PIDAIL_API pidail_status pidail_sqil_sac_train(pidail_env* env, const pidail_dataset* demos,
                                               const pidail_sqil_sac_def* def, pidail_policy** out);

/** pidail_sqil_sac_train() acting in every copy of a vector environment; see pidail_sac_train_vec(). */
PIDAIL_API pidail_status pidail_sqil_sac_train_vec(pidail_vec_env* env, const pidail_dataset* demos,
                                                   const pidail_sqil_sac_def* def, pidail_policy** out);

PIDAIL_EXTERN_C_END

#endif /* PIDAIL_LEARN_H */
