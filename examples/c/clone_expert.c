/*
 * clone_expert: behavior cloning from a built-in expert's demonstrations.
 *
 *   clone_expert [ENV_ID [OPTIONS [EPISODES [EPOCHS [SAVE_PATH]]]]]
 *
 * Collects EPISODES demonstrations (default 20) of ENV_ID's expert (default
 * CartPole-v1; OPTIONS such as "continuous=1", or "" for none), trains a BC
 * policy with imitation's defaults (2 x 32 tanh, batch 32, Adam 1e-3) for
 * EPOCHS epochs (default 10), printing the loss and a 5-episode evaluation
 * after each epoch, then scores the expert and the clone over 100 seeded
 * episodes, and saves the clone to SAVE_PATH when given (an .npz numpy reads).
 * Exits non-zero on any error, printing pidail's message.
 */
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CHECK(call)                                                          \
    do {                                                                     \
        pidail_status status_ = (call);                                      \
        if (status_ != PIDAIL_OK) {                                          \
            fprintf(stderr, "%s: %s\n", #call, pidail_last_error_message()); \
            return 1;                                                        \
        }                                                                    \
    } while (0)

static int report(const pidail_progress* p, void* user_data) {
    (void)user_data;
    printf("  epoch %3lld/%lld  loss %8.4f", (long long)p->done, (long long)p->total, p->metric_values[0]);
    if (p->n_metrics > 1) printf("  eval return %7.1f", p->metric_values[1]);
    printf("\n");
    return 0;
}

int main(int argc, char** argv) {
    const char* id = argc > 1 ? argv[1] : "CartPole-v1";
    const char* options = argc > 2 && argv[2][0] != '\0' ? argv[2] : NULL;
    const int episodes = argc > 3 ? atoi(argv[3]) : 20;
    const int epochs = argc > 4 ? atoi(argv[4]) : 10;
    pidail_env* env = NULL;
    pidail_policy* expert = NULL;
    pidail_policy* clone = NULL;
    pidail_dataset* demos = NULL;
    pidail_bc_def def;
    pidail_eval_result a, b;
    pidail_dataset_view v;

    CHECK(pidail_env_make(id, options, &env));
    CHECK(pidail_expert_make(id, options, &expert));
    CHECK(pidail_collect(env, expert, NULL, episodes, 0, 0, &demos));
    memset(&v, 0, sizeof v);
    v.struct_size = sizeof v;
    CHECK(pidail_dataset_view_get(demos, &v));
    printf("%s%s%s: %d expert episodes, %lld transitions\n", id, options ? " " : "", options ? options : "", episodes,
           (long long)v.size);

    CHECK(PIDAIL_BC_DEF_INIT(&def));
    def.epochs = epochs;
    def.eval.env = env;
    def.eval.episodes = 5;
    def.eval.every = 1;
    def.eval.seed = 500;
    def.progress = report;
    CHECK(pidail_bc_train(demos, &def, &clone));

    memset(&a, 0, sizeof a);
    a.struct_size = sizeof a;
    b = a;
    CHECK(pidail_evaluate(expert, env, 100, 1000, &a));
    CHECK(pidail_evaluate(clone, env, 100, 1000, &b));
    printf("over 100 episodes from reset(1000 + i):\n");
    printf("  expert %7.1f +- %5.1f (standard error %4.1f)\n", a.mean_return, a.std_return, a.stderr_return);
    printf("  clone  %7.1f +- %5.1f (standard error %4.1f)\n", b.mean_return, b.std_return, b.stderr_return);
    if (argc > 5) {
        CHECK(pidail_policy_save(clone, argv[5]));
        printf("saved the clone to %s\n", argv[5]);
    }
    pidail_policy_free(clone);
    pidail_policy_free(expert);
    pidail_dataset_free(demos);
    pidail_env_free(env);
    return 0;
}
