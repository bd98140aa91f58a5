/*
 * learn_with_demonstrations: DQfD, SQIL or plain DQN on a built-in discrete
 * environment, with demonstrations from its built-in expert.
 *
 *   learn_with_demonstrations ALGO [ENV_ID [DEMO_EPISODES [STEPS [EVAL_EVERY [SEED [CSV_PATH [PRETRAIN]]]]]]]
 *
 * ALGO is dqfd, sqil or dqn (DQfD's core without demonstrations). Collects
 * DEMO_EPISODES (default 10) expert episodes of ENV_ID (default CartPole-v1),
 * trains with the library's defaults for STEPS environment steps (default
 * 100000), evaluating the greedy policy on 10 seeded episodes every
 * EVAL_EVERY steps (default 5000), prints the learning curve, writes it to
 * CSV_PATH when given (columns algo, env, seed, step, mean_return), and
 * scores the final policy over 100 episodes. PRETRAIN overrides DQfD's
 * pretraining updates (default 10000); CSV_PATH "" writes no file. Exits
 * non-zero on any error.
 */
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define CHECK(call)                                                          \
    do {                                                                     \
        pidail_status status_ = (call);                                      \
        if (status_ != PIDAIL_OK) {                                          \
            fprintf(stderr, "%s: %s\n", #call, pidail_last_error_message()); \
            return 1;                                                        \
        }                                                                    \
    } while (0)

typedef struct {
    const char* algo;
    const char* env;
    unsigned long long seed;
    FILE* csv;
    long long offset; /* DQfD's pretraining updates, counted before the environment steps */
    long long last_step;
} curve;

static int32_t on_progress(const pidail_progress* p, void* user_data) {
    curve* c = (curve*)user_data;
    /* DQfD counts its pretraining updates first: the environment step is
       what is left after them, and an evaluation is reported once. */
    const long long step = (long long)p->done - c->offset;
    if (p->n_metrics == 2 && step > 0 && step != c->last_step) {
        printf("  step %8lld  loss %9.4f  eval return %7.1f\n", step, p->metric_values[0], p->metric_values[1]);
        if (c->csv != NULL)
            fprintf(c->csv, "%s,%s,%llu,%lld,%.4f\n", c->algo, c->env, c->seed, step, p->metric_values[1]);
        c->last_step = step;
    }
    return 0;
}

/* What both learners share lives in their defs' off_policy part, so one
   function sets the budget, seed, evaluation and progress of either. */
static void set_run(pidail_off_policy_def* run, long long steps, unsigned long long seed, pidail_env* eval_env,
                    long long eval_every, curve* c) {
    run->schedule.total_steps = steps;
    run->seed = seed;
    run->eval.env = eval_env;
    run->eval.episodes = 10;
    run->eval.every = eval_every;
    run->eval.seed = 10000;
    run->progress = on_progress;
    run->user_data = c;
}

int main(int argc, char** argv) {
    const char* algo = argc > 1 ? argv[1] : "dqfd";
    const char* id = argc > 2 ? argv[2] : "CartPole-v1";
    const int demo_episodes = argc > 3 ? atoi(argv[3]) : 10;
    const long long steps = argc > 4 ? atoll(argv[4]) : 100000;
    const long long eval_every = argc > 5 ? atoll(argv[5]) : 5000;
    const unsigned long long seed = argc > 6 ? strtoull(argv[6], NULL, 10) : 0;
    const char* csv_path = argc > 7 && argv[7][0] != '\0' ? argv[7] : NULL;
    const long long pretrain = argc > 8 ? atoll(argv[8]) : -1;
    pidail_env* env = NULL;
    pidail_env* eval_env = NULL;
    pidail_policy* expert = NULL;
    pidail_policy* learned = NULL;
    pidail_dataset* demos = NULL;
    pidail_eval_result r;
    curve c;
    clock_t start;

    if (strcmp(algo, "dqfd") != 0 && strcmp(algo, "sqil") != 0 && strcmp(algo, "dqn") != 0) {
        fprintf(stderr, "ALGO is '%s'; expected dqfd, sqil or dqn\n", algo);
        return 2;
    }
    CHECK(pidail_env_make(id, NULL, &env));
    CHECK(pidail_env_make(id, NULL, &eval_env));
    CHECK(pidail_expert_make(id, NULL, &expert));
    CHECK(pidail_collect(env, expert, NULL, demo_episodes, 0, 0, &demos));
    c.algo = algo;
    c.env = id;
    c.seed = seed;
    c.csv = NULL;
    c.offset = 0;
    c.last_step = -1;
    if (csv_path != NULL) {
        c.csv = fopen(csv_path, "w");
        if (c.csv == NULL) {
            fprintf(stderr, "cannot write '%s'\n", csv_path);
            return 1;
        }
        fprintf(c.csv, "algo,env,seed,step,mean_return\n");
    }
    printf("%s on %s: %d expert episodes, %lld environment steps, seed %llu\n", algo, id, demo_episodes, steps, seed);
    start = clock();
    if (strcmp(algo, "sqil") == 0) {
        pidail_sqil_def def;
        CHECK(PIDAIL_SQIL_DEF_INIT(&def));
        set_run(&def.off_policy, steps, seed, eval_env, eval_every, &c);
        CHECK(pidail_sqil_train(env, demos, &def, &learned));
    } else {
        pidail_dqfd_def def;
        CHECK(PIDAIL_DQFD_DEF_INIT(&def));
        set_run(&def.off_policy, steps, seed, eval_env, eval_every, &c);
        if (pretrain >= 0) def.pretrain_steps = pretrain;
        c.offset = strcmp(algo, "dqn") == 0 ? 0 : def.pretrain_steps;
        if (strcmp(algo, "dqn") == 0) {
            /* Plain DQN explores from scratch. */
            def.epsilon_start = 1.0;
            def.epsilon_end = 0.05;
            def.epsilon_decay_steps = steps / 10;
        }
        CHECK(pidail_dqfd_train(env, strcmp(algo, "dqn") == 0 ? NULL : demos, &def, &learned));
    }
    printf("training: %.1f s\n", (double)(clock() - start) / CLOCKS_PER_SEC);
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    CHECK(pidail_evaluate(learned, eval_env, 100, 1000, &r));
    printf("final policy over 100 episodes: %.1f +- %.1f (standard error %.1f)\n", r.mean_return, r.std_return,
           r.stderr_return);
    if (c.csv != NULL) fclose(c.csv);
    pidail_policy_free(learned);
    pidail_policy_free(expert);
    pidail_dataset_free(demos);
    pidail_env_free(eval_env);
    pidail_env_free(env);
    return 0;
}
