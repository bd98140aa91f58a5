/* Soft Actor-Critic from C: train on a built-in environment with box
 * actions (Pendulum-v1 by default), follow training through the progress
 * callback (losses, the temperature and periodic evaluations), then score
 * the deterministic policy over 100 episodes and optionally save it.
 *
 *   train_sac [env_id [total_steps [learning_rate [width [seed [save_path [options]]]]]]]
 *
 * Defaults: Pendulum-v1, 20,000 steps, SB3's learning rate 3e-4, 2 x 256
 * networks, seed 0. rl-baselines3-zoo trains Pendulum with
 * learning_rate 1e-3 over 20,000 steps. Every other option is SB3's SAC
 * default (pidail_sac_def_init). */
#define _POSIX_C_SOURCE 200809L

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
    /* Every tenth of the run, and each report that carries an evaluation. */
    if (p->n_metrics < 4 && p->done % (p->total / 10 > 0 ? p->total / 10 : 1) != 0) return 0;
    printf("%7lld / %lld steps  %6.1f s", (long long)p->done, (long long)p->total, now() - *start);
    for (i = 0; i < p->n_metrics; ++i) printf("  %s %.4g", p->metric_names[i], p->metric_values[i]);
    printf("\n");
    fflush(stdout);
    return 0;
}

static int fail(const char* what) {
    fprintf(stderr, "%s: %s\n", what, pidail_last_error_message());
    return 1;
}

int main(int argc, char** argv) {
    const char* id = argc > 1 ? argv[1] : "Pendulum-v1";
    const char* save = argc > 6 && argv[6][0] != '\0' ? argv[6] : NULL;
    const char* options = argc > 7 ? argv[7] : NULL;
    pidail_env* env = NULL;
    pidail_env* eval_env = NULL;
    pidail_policy* policy = NULL;
    pidail_sac_def def;
    pidail_eval_result r;
    double start;
    int status = 0;

    if (pidail_env_make(id, options, &env) != PIDAIL_OK) return fail("pidail_env_make");
    if (pidail_env_make(id, options, &eval_env) != PIDAIL_OK) return fail("pidail_env_make");
    PIDAIL_SAC_DEF_INIT(&def);
    def.off_policy.schedule.total_steps = argc > 2 ? atoll(argv[2]) : 20000;
    if (argc > 3) def.off_policy.optimizer.learning_rate = atof(argv[3]);
    if (argc > 4) def.off_policy.network.hidden[0] = def.off_policy.network.hidden[1] = atoi(argv[4]);
    if (argc > 5) def.off_policy.seed = strtoull(argv[5], NULL, 10);
    def.off_policy.eval.env = eval_env;
    def.off_policy.eval.episodes = 10;
    def.off_policy.eval.every = def.off_policy.schedule.total_steps >= 4 ? def.off_policy.schedule.total_steps / 4 : 1;
    def.off_policy.eval.seed = 100000;
    def.off_policy.progress = report;
    start = now();
    def.off_policy.user_data = &start;
    printf("SAC on %s: %lld steps, learning rate %g, 2 x %d ReLU, seed %llu\n", id,
           (long long)def.off_policy.schedule.total_steps, def.off_policy.optimizer.learning_rate,
           def.off_policy.network.hidden[0], (unsigned long long)def.off_policy.seed);
    if (pidail_sac_train(env, &def, &policy) != PIDAIL_OK) {
        status = fail("pidail_sac_train");
        goto done;
    }
    printf("trained in %.1f s\n", now() - start);
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    if (pidail_evaluate(policy, eval_env, 100, 1000, &r) != PIDAIL_OK) {
        status = fail("pidail_evaluate");
        goto done;
    }
    printf("final policy over 100 episodes: %.1f +- %.1f (std %.1f)\n", r.mean_return, r.stderr_return, r.std_return);
    if (save != NULL) {
        if (pidail_policy_save(policy, save) != PIDAIL_OK) {
            status = fail("pidail_policy_save");
            goto done;
        }
        printf("saved to %s\n", save);
    }
done:
    pidail_policy_free(policy);
    pidail_env_free(eval_env);
    pidail_env_free(env);
    return status;
}
