/* Train an expert with SAC or PPO and keep checkpoints along the way: the
 * program that made the built-in experts of the robots (docs/experts.md has
 * each one's command, seed and wall time).
 *
 *   train_expert ENV_ID OUT_PREFIX [--key=value ...]
 *
 * Keys for both: algo (sac, the default, or ppo), steps (default
 * 1,000,000), seed (0), options (the env's, e.g. "continuous=1"),
 * learning_rate (3e-4), batch (SAC 256, PPO 64), width (2 x width hidden
 * units: SAC 256 ReLU, PPO 64 tanh), gamma (0.99), eval_every (steps
 * between evaluations, 25,000), eval_episodes (10), final_episodes (100),
 * minutes (0: no limit; else stop after the first evaluation past that wall
 * time and keep it as the final policy).
 * SAC: learning_starts (10,000, rl-zoo's MuJoCo setting), tau (0.005).
 * PPO (stable-baselines3's defaults): n_steps (2048), n_epochs (10),
 * gae_lambda (0.95), clip_range (0.2), ent_coef (0), vf_coef (0.5),
 * max_grad_norm (0.5), normalize (0; 1: running observation and reward
 * normalisation, rl-zoo's `normalize: true`), linear_lr (0; 1: the learning
 * rate decays linearly to 0 at `steps`, rl-zoo's lin_).
 *
 * Every evaluation's policy is saved as OUT_PREFIX-STEPS.pidail (the
 * progress report lends it: pidail_progress.policy) and its return is
 * logged; the final policy goes to OUT_PREFIX.pidail with its return over
 * final_episodes episodes seeded apart from the evaluations'. Every other
 * setting is stable-baselines3's default (pidail_sac_def_init,
 * pidail_ppo_def_init). */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct run {
    const char* prefix;
    double start;
    double minutes;
    int64_t last_saved_steps;
    int stop_requested;
    int save_failed;
} run;

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static const char* metric(const pidail_progress* p, const char* name, double* value) {
    int32_t i;
    for (i = 0; i < p->n_metrics; ++i) {
        if (strcmp(p->metric_names[i], name) == 0) {
            *value = p->metric_values[i];
            return name;
        }
    }
    return NULL;
}

static int32_t on_progress(const pidail_progress* p, void* user_data) {
    run* r = (run*)user_data;
    double eval_return;
    char path[4096];
    const int has_policy = p->struct_size >= sizeof *p && p->policy != NULL;
    if (!has_policy || metric(p, "eval_return", &eval_return) == NULL) return 0;
    snprintf(path, sizeof path, "%s-%lld.pidail", r->prefix, (long long)p->done);
    if (pidail_policy_save(p->policy, path) != PIDAIL_OK) {
        fprintf(stderr, "saving %s: %s\n", path, pidail_last_error_message());
        r->save_failed = 1;
        return 1;
    }
    r->last_saved_steps = p->done;
    printf("checkpoint\t%lld\t%.2f\t%.1f\t%s\n", (long long)p->done, eval_return, now() - r->start, path);
    fflush(stdout);
    if (r->minutes > 0 && now() - r->start > 60.0 * r->minutes) {
        r->stop_requested = 1;
        return 1;
    }
    return 0;
}

static int parse_value(const char* arg, const char* key, const char** value) {
    const size_t n = strlen(key);
    if (strncmp(arg, "--", 2) != 0 || strncmp(arg + 2, key, n) != 0 || arg[2 + n] != '=') return 0;
    *value = arg + 3 + n;
    return 1;
}

static int parse_number(const char* text, const char* key, double* out) {
    char* end = NULL;
    errno = 0;
    *out = strtod(text, &end);
    if (errno != 0 || end == text || *end != '\0') {
        fprintf(stderr, "--%s=%s: not a number\n", key, text);
        return 0;
    }
    return 1;
}

enum {
    STEPS,
    SEED,
    LEARNING_STARTS,
    LEARNING_RATE,
    TAU,
    BATCH,
    WIDTH,
    EVAL_EVERY,
    EVAL_EPISODES,
    FINAL_EPISODES,
    MINUTES,
    GAMMA,
    N_STEPS,
    N_EPOCHS,
    GAE_LAMBDA,
    CLIP_RANGE,
    ENT_COEF,
    VF_COEF,
    MAX_GRAD_NORM,
    NORMALIZE,
    LINEAR_LR,
    N_KEYS
};

static const char* const keys[N_KEYS] = {
    "steps",      "seed",          "learning_starts", "learning_rate", "tau",           "batch",     "width",
    "eval_every", "eval_episodes", "final_episodes",  "minutes",       "gamma",         "n_steps",   "n_epochs",
    "gae_lambda", "clip_range",    "ent_coef",        "vf_coef",       "max_grad_norm", "normalize", "linear_lr"};

/* Reads --key=value arguments over the defaults; 0 on a bad one (said on stderr). */
static int parse_args(int argc, char** argv, double* values, const char** options, const char** algo) {
    int i, k;
    for (i = 3; i < argc; ++i) {
        const char* v = NULL;
        int known = parse_value(argv[i], "options", options) || parse_value(argv[i], "algo", algo);
        for (k = 0; !known && k < N_KEYS; ++k) {
            if (parse_value(argv[i], keys[k], &v)) {
                if (!parse_number(v, keys[k], &values[k])) return 0;
                known = 1;
            }
        }
        if (!known) {
            fprintf(stderr, "%s: unknown argument (keys: algo, options", argv[i]);
            for (k = 0; k < N_KEYS; ++k) fprintf(stderr, ", %s", keys[k]);
            fprintf(stderr, ")\n");
            return 0;
        }
    }
    if (strcmp(*algo, "sac") != 0 && strcmp(*algo, "ppo") != 0) {
        fprintf(stderr, "--algo=%s: expected sac or ppo\n", *algo);
        return 0;
    }
    /* NAN: the algorithm's own default. */
    if (isnan(values[BATCH])) values[BATCH] = strcmp(*algo, "sac") == 0 ? 256 : 64;
    if (isnan(values[WIDTH])) values[WIDTH] = strcmp(*algo, "sac") == 0 ? 256 : 64;
    return 1;
}

static void sac_def(const double* v, pidail_env* eval_env, run* r, pidail_sac_def* def) {
    PIDAIL_SAC_DEF_INIT(def);
    def->off_policy.schedule.total_steps = (int64_t)v[STEPS];
    def->off_policy.seed = (uint64_t)v[SEED];
    def->learning_starts = (int64_t)v[LEARNING_STARTS];
    def->off_policy.optimizer.learning_rate = v[LEARNING_RATE];
    def->off_policy.target.tau = v[TAU];
    def->off_policy.replay.batch_size = (int32_t)v[BATCH];
    def->off_policy.network.hidden[0] = def->off_policy.network.hidden[1] = (int32_t)v[WIDTH];
    def->off_policy.gamma = v[GAMMA];
    def->off_policy.eval.env = eval_env;
    def->off_policy.eval.every = (int64_t)v[EVAL_EVERY];
    def->off_policy.eval.episodes = (int32_t)v[EVAL_EPISODES];
    def->off_policy.eval.seed = 100000;
    def->off_policy.progress = on_progress;
    def->off_policy.user_data = r;
    printf("# SAC: %lld steps, seed %llu, learning_starts %lld, lr %g, tau %g, batch %d, 2 x %d, gamma %g\n",
           (long long)def->off_policy.schedule.total_steps, (unsigned long long)def->off_policy.seed,
           (long long)def->learning_starts, def->off_policy.optimizer.learning_rate, def->off_policy.target.tau,
           def->off_policy.replay.batch_size, def->off_policy.network.hidden[0], def->off_policy.gamma);
}

static void ppo_def(const double* v, pidail_env* eval_env, run* r, pidail_ppo_def* def) {
    PIDAIL_PPO_DEF_INIT(def);
    def->total_steps = (int64_t)v[STEPS];
    def->seed = (uint64_t)v[SEED];
    def->optimizer.learning_rate = v[LEARNING_RATE];
    def->optimizer.max_grad_norm = v[MAX_GRAD_NORM];
    def->batch_size = (int32_t)v[BATCH];
    def->policy_network.hidden[0] = def->policy_network.hidden[1] = (int32_t)v[WIDTH];
    def->value_network.hidden[0] = def->value_network.hidden[1] = (int32_t)v[WIDTH];
    def->gamma = v[GAMMA];
    def->n_steps = (int32_t)v[N_STEPS];
    def->n_epochs = (int32_t)v[N_EPOCHS];
    def->gae_lambda = v[GAE_LAMBDA];
    def->clip_range = v[CLIP_RANGE];
    def->ent_coef = v[ENT_COEF];
    def->vf_coef = v[VF_COEF];
    def->normalize_observations = def->normalize_rewards = v[NORMALIZE] != 0.0;
    def->learning_rate_schedule = v[LINEAR_LR] != 0.0 ? PIDAIL_SCHEDULE_LINEAR : PIDAIL_SCHEDULE_CONSTANT;
    def->eval.env = eval_env;
    def->eval.every = (int64_t)v[EVAL_EVERY];
    def->eval.episodes = (int32_t)v[EVAL_EPISODES];
    def->eval.seed = 100000;
    def->progress = on_progress;
    def->user_data = r;
    printf(
        "# PPO: %lld steps, seed %llu, lr %g, n_steps %d, batch %d, n_epochs %d, gamma %g, gae_lambda %g, "
        "clip %g, ent_coef %g, vf_coef %g, max_grad_norm %g, 2 x %d tanh, normalize %d, linear_lr %d\n",
        (long long)def->total_steps, (unsigned long long)def->seed, def->optimizer.learning_rate, def->n_steps,
        def->batch_size, def->n_epochs, def->gamma, def->gae_lambda, def->clip_range, def->ent_coef, def->vf_coef,
        def->optimizer.max_grad_norm, def->policy_network.hidden[0], (int)def->normalize_observations,
        (int)(def->learning_rate_schedule == PIDAIL_SCHEDULE_LINEAR));
}

int main(int argc, char** argv) {
    double values[N_KEYS] = {1e6,  0,    1e4, 3e-4, 0.005, NAN, NAN, 25000, 10, 100, 0,
                             0.99, 2048, 10,  0.95, 0.2,   0.0, 0.5, 0.5,   0,  0};
    const char* options = NULL;
    const char* algo = "sac";
    pidail_env* env = NULL;
    pidail_env* eval_env = NULL;
    pidail_env* final_env = NULL;
    pidail_policy* policy = NULL;
    pidail_sac_def sac;
    pidail_ppo_def ppo;
    pidail_eval_result result;
    run r;
    char path[4096];
    pidail_status status;
    int rc = 1;

    if (argc < 3) {
        fprintf(stderr, "usage: train_expert ENV_ID OUT_PREFIX [--key=value ...]\n");
        return 2;
    }
    if (!parse_args(argc, argv, values, &options, &algo)) return 2;
    if (pidail_env_make(argv[1], options, &env) != PIDAIL_OK ||
        pidail_env_make(argv[1], options, &eval_env) != PIDAIL_OK ||
        pidail_env_make(argv[1], options, &final_env) != PIDAIL_OK) {
        fprintf(stderr, "pidail_env_make: %s\n", pidail_last_error_message());
        goto done;
    }
    memset(&r, 0, sizeof r);
    r.prefix = argv[2];
    r.minutes = values[MINUTES];
    printf("# %s (options %s)\n", argv[1], options != NULL ? options : "none");
    if (strcmp(algo, "sac") == 0) {
        sac_def(values, eval_env, &r, &sac);
    } else {
        ppo_def(values, eval_env, &r, &ppo);
    }
    printf("# kind\tsteps\teval_return\twall_s\tpath\n");
    fflush(stdout);
    r.start = now();
    status = strcmp(algo, "sac") == 0 ? pidail_sac_train(env, &sac, &policy) : pidail_ppo_train(env, &ppo, &policy);
    if (status == PIDAIL_ECANCELLED && r.stop_requested && !r.save_failed) {
        /* Out of time: the last checkpoint is the final policy. */
        snprintf(path, sizeof path, "%s-%lld.pidail", r.prefix, (long long)r.last_saved_steps);
        if (pidail_policy_load(path, &policy) != PIDAIL_OK) {
            fprintf(stderr, "pidail_policy_load %s: %s\n", path, pidail_last_error_message());
            goto done;
        }
        printf("# stopped after %.1f minutes at %lld steps\n", (now() - r.start) / 60.0, (long long)r.last_saved_steps);
    } else if (status != PIDAIL_OK) {
        fprintf(stderr, "%s\n", pidail_last_error_message());
        goto done;
    }
    printf("# trained in %.1f s\n", now() - r.start);
    memset(&result, 0, sizeof result);
    result.struct_size = sizeof result;
    if (pidail_evaluate(policy, final_env, (int32_t)values[FINAL_EPISODES], 1000000, &result) != PIDAIL_OK) {
        fprintf(stderr, "pidail_evaluate: %s\n", pidail_last_error_message());
        goto done;
    }
    snprintf(path, sizeof path, "%s.pidail", r.prefix);
    if (pidail_policy_save(policy, path) != PIDAIL_OK) {
        fprintf(stderr, "pidail_policy_save %s: %s\n", path, pidail_last_error_message());
        goto done;
    }
    printf("final\t%d episodes\t%.2f +- %.2f (std %.2f, mean length %.1f)\t%s\n", result.episodes, result.mean_return,
           result.stderr_return, result.std_return, result.mean_length, path);
    rc = 0;
done:
    pidail_policy_free(policy);
    pidail_env_free(final_env);
    pidail_env_free(eval_env);
    pidail_env_free(env);
    return rc;
}
