/* Imitate a built-in expert from its demonstrations and say how close the
 * imitation gets: the commands behind docs/results.md's imitation targets
 * (GAIL on HopperODE and Walker2dODE, continuous SQIL on HalfCheetahODE, BC
 * on AntODE).
 *
 *   imitate_expert ENV_ID LEARNER [--key=value ...]
 *
 * LEARNER is gail, sqil_sac or bc. Keys: episodes (demonstrated episodes,
 * 25), seed (the learner's, 0; the demonstrations come from reset seeds
 * 500000 + ..., the same for every learner seed), steps (environment steps
 * of GAIL and SQIL; BC: epochs), preset (GAIL's, "default"; the tuned ones
 * are for 8 copies), copies (GAIL's env copies, 8), expert_options (e.g.
 * checkpoint=100000), final_episodes (100), require_percent (0: none; else
 * exit with status 3 when the imitation scores below that share of the
 * expert's return, for the short target tests). The expert and the imitation
 * are scored on the same 100 seeded episodes (reset seeds 1000000 + i).
 * Every other option is the learner's default (docs/learning.md). */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int32_t report(const pidail_progress* p, void* user_data) {
    const double* start = (const double*)user_data;
    int32_t i;
    for (i = 0; i < p->n_metrics; ++i) {
        if (strcmp(p->metric_names[i], "eval_return") == 0) {
            printf("  %s %lld / %lld: eval_return %.1f (%.0f s)\n", p->stage, (long long)p->done, (long long)p->total,
                   p->metric_values[i], now() - *start);
            fflush(stdout);
        }
    }
    return 0;
}

static int value_of(const char* arg, const char* key, const char** value) {
    const size_t n = strlen(key);
    if (strncmp(arg, "--", 2) != 0 || strncmp(arg + 2, key, n) != 0 || arg[2 + n] != '=') return 0;
    *value = arg + 3 + n;
    return 1;
}

static int count_of(const char* text, const char* key, long long lo, long long hi, long long* out) {
    char* end = NULL;
    errno = 0;
    *out = strtoll(text, &end, 10);
    if (errno != 0 || end == text || *end != '\0' || *out < lo || *out > hi) {
        fprintf(stderr, "--%s=%s: expected an integer %lld .. %lld\n", key, text, lo, hi);
        return 0;
    }
    return 1;
}

static int fail(const char* what) {
    fprintf(stderr, "%s: %s\n", what, pidail_last_error_message());
    return 1;
}

int main(int argc, char** argv) {
    const char *id, *learner, *preset = "default", *expert_options = NULL, *v = NULL;
    long long episodes = 25, seed = 0, steps = -1, copies = 8, final_episodes = 100, require_percent = 0;
    pidail_env *env = NULL, *eval_env = NULL;
    pidail_vec_env* vec = NULL;
    pidail_policy *expert = NULL, *policy = NULL;
    pidail_dataset* demos = NULL;
    pidail_eval_result e, r;
    pidail_dataset_view view;
    pidail_status s = PIDAIL_OK;
    double start;
    int i, rc = 1;

    if (argc < 3) {
        fprintf(stderr, "usage: imitate_expert ENV_ID gail|sqil_sac|bc [--key=value ...]\n");
        return 2;
    }
    id = argv[1];
    learner = argv[2];
    if (strcmp(learner, "gail") != 0 && strcmp(learner, "sqil_sac") != 0 && strcmp(learner, "bc") != 0) {
        fprintf(stderr, "LEARNER is '%s'; expected gail, sqil_sac or bc\n", learner);
        return 2;
    }
    for (i = 3; i < argc; ++i) {
        int ok = 1;
        if (value_of(argv[i], "episodes", &v)) {
            ok = count_of(v, "episodes", 1, 100000, &episodes);
        } else if (value_of(argv[i], "seed", &v)) {
            ok = count_of(v, "seed", 0, 1000000, &seed);
        } else if (value_of(argv[i], "steps", &v)) {
            ok = count_of(v, "steps", 1, 1LL << 40, &steps);
        } else if (value_of(argv[i], "copies", &v)) {
            ok = count_of(v, "copies", 1, 256, &copies);
        } else if (value_of(argv[i], "final_episodes", &v)) {
            ok = count_of(v, "final_episodes", 1, 100000, &final_episodes);
        } else if (value_of(argv[i], "require_percent", &v)) {
            ok = count_of(v, "require_percent", 0, 1000, &require_percent);
        } else if (value_of(argv[i], "preset", &v)) {
            preset = v;
        } else if (value_of(argv[i], "expert_options", &v)) {
            expert_options = v;
        } else {
            fprintf(stderr,
                    "%s: unknown argument (keys: episodes, seed, steps, preset, copies, expert_options, "
                    "final_episodes, require_percent)\n",
                    argv[i]);
            return 2;
        }
        if (!ok) return 2;
    }
    if (pidail_env_make(id, NULL, &env) != PIDAIL_OK || pidail_env_make(id, NULL, &eval_env) != PIDAIL_OK) {
        rc = fail("pidail_env_make");
        goto done;
    }
    if (pidail_expert_make(id, expert_options, &expert) != PIDAIL_OK) {
        rc = fail("pidail_expert_make");
        goto done;
    }
    if (pidail_collect(env, expert, NULL, (int32_t)episodes, 500000, 0, &demos) != PIDAIL_OK) {
        rc = fail("pidail_collect");
        goto done;
    }
    memset(&view, 0, sizeof view);
    view.struct_size = sizeof view;
    if (pidail_dataset_view_get(demos, &view) != PIDAIL_OK) {
        rc = fail("pidail_dataset_view_get");
        goto done;
    }
    memset(&e, 0, sizeof e);
    e.struct_size = sizeof e;
    if (pidail_evaluate(expert, eval_env, (int32_t)final_episodes, 1000000, &e) != PIDAIL_OK) {
        rc = fail("pidail_evaluate");
        goto done;
    }
    printf("%s expert%s%s: %.1f +- %.1f over %lld episodes; %lld demonstrated episodes, %lld transitions\n", id,
           expert_options != NULL ? " " : "", expert_options != NULL ? expert_options : "", e.mean_return,
           e.stderr_return, final_episodes, episodes, (long long)view.size);
    fflush(stdout);
    start = now();
    if (strcmp(learner, "gail") == 0) {
        pidail_gail_def d;
        if (pidail_gail_def_preset(&d, sizeof d, preset) != PIDAIL_OK) {
            rc = fail("pidail_gail_def_preset");
            goto done;
        }
        if (steps > 0) d.ppo.total_steps = steps;
        d.ppo.seed = (uint64_t)seed;
        d.ppo.eval.env = eval_env;
        d.ppo.eval.episodes = 10;
        d.ppo.eval.every = d.ppo.total_steps / 20 > 0 ? d.ppo.total_steps / 20 : 1;
        d.ppo.eval.seed = 100000;
        d.ppo.progress = report;
        d.ppo.user_data = &start;
        printf("GAIL, preset %s, %lld copies, %lld steps, seed %lld\n", preset, copies, (long long)d.ppo.total_steps,
               seed);
        if (copies > 1) {
            if (pidail_vec_env_make(id, NULL, (int32_t)copies, 1, &vec) != PIDAIL_OK) {
                rc = fail("pidail_vec_env_make");
                goto done;
            }
            s = pidail_gail_train_vec(vec, demos, &d, &policy);
        } else {
            s = pidail_gail_train(env, demos, &d, &policy);
        }
    } else if (strcmp(learner, "sqil_sac") == 0) {
        pidail_sqil_sac_def d;
        PIDAIL_SQIL_SAC_DEF_INIT(&d);
        d.sac.off_policy.schedule.total_steps = steps > 0 ? steps : 300000;
        d.sac.learning_starts = 10000;
        d.sac.off_policy.seed = (uint64_t)seed;
        d.sac.off_policy.eval.env = eval_env;
        d.sac.off_policy.eval.episodes = 10;
        d.sac.off_policy.eval.every =
            d.sac.off_policy.schedule.total_steps / 20 > 0 ? d.sac.off_policy.schedule.total_steps / 20 : 1;
        d.sac.off_policy.eval.seed = 100000;
        d.sac.off_policy.progress = report;
        d.sac.off_policy.user_data = &start;
        printf("continuous SQIL, %lld steps (learning_starts 10000), seed %lld\n",
               (long long)d.sac.off_policy.schedule.total_steps, seed);
        s = pidail_sqil_sac_train(env, demos, &d, &policy);
    } else {
        pidail_bc_def d;
        PIDAIL_BC_DEF_INIT(&d);
        if (steps > 0) d.epochs = (int32_t)(steps < 1000000 ? steps : 1000000);
        d.seed = (uint64_t)seed;
        d.eval.env = eval_env;
        d.eval.episodes = 10;
        d.eval.every = d.epochs / 10 > 0 ? d.epochs / 10 : 1;
        d.eval.seed = 100000;
        d.progress = report;
        d.user_data = &start;
        printf("BC, %d epochs, seed %lld\n", d.epochs, seed);
        s = pidail_bc_train(demos, &d, &policy);
    }
    if (s != PIDAIL_OK) {
        rc = fail(learner);
        goto done;
    }
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    if (pidail_evaluate(policy, eval_env, (int32_t)final_episodes, 1000000, &r) != PIDAIL_OK) {
        rc = fail("pidail_evaluate");
        goto done;
    }
    printf(
        "%s seed %lld: %.1f +- %.1f over %lld episodes (mean length %.1f), %.1f %% of the expert, trained in "
        "%.0f s\n",
        learner, seed, r.mean_return, r.stderr_return, final_episodes, r.mean_length,
        100.0 * r.mean_return / e.mean_return, now() - start);
    rc = 0;
    if (require_percent > 0 && !(100.0 * r.mean_return >= (double)require_percent * e.mean_return)) {
        fprintf(stderr, "below the required %lld %% of the expert's return\n", require_percent);
        rc = 3;
    }
done:
    pidail_policy_free(policy);
    pidail_dataset_free(demos);
    pidail_policy_free(expert);
    pidail_vec_env_free(vec);
    pidail_env_free(eval_env);
    pidail_env_free(env);
    return rc;
}
