/*
 * quickstart: the whole method from C, in one page.
 *
 *   quickstart [SEED]
 *
 * Collects CartPole demonstrations from an indecisive demonstrator (the
 * built-in expert, acting at random 80% of the time in half of its state
 * space's regions), prunes them (k-means groups, group dispersion), trains
 * behavior cloning on all of them and on what pruning kept, from the same
 * seed, and prints both policies' scores over 50 episodes.
 */
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>

#define CHECK(call)                                                          \
    do {                                                                     \
        pidail_status status_ = (call);                                      \
        if (status_ != PIDAIL_OK) {                                          \
            fprintf(stderr, "%s: %s\n", #call, pidail_last_error_message()); \
            return 1;                                                        \
        }                                                                    \
    } while (0)

static int train_and_score(const pidail_dataset* demos, pidail_env* env, unsigned long long seed,
                           pidail_eval_result* r) {
    pidail_bc_def bc;
    pidail_policy* policy = NULL;
    CHECK(PIDAIL_BC_DEF_INIT(&bc));
    bc.seed = seed;
    CHECK(pidail_bc_train(demos, &bc, &policy));
    r->struct_size = sizeof *r;
    CHECK(pidail_evaluate(policy, env, 50, 1000, r));
    pidail_policy_free(policy);
    return 0;
}

int main(int argc, char** argv) {
    const unsigned long long seed = argc > 1 ? strtoull(argv[1], NULL, 10) : 0;
    pidail_env* env = NULL;
    pidail_policy* expert = NULL;
    pidail_dataset* demos = NULL;
    pidail_dataset* kept = NULL;
    pidail_prune_report* report = NULL;
    pidail_noise_def noise;
    pidail_kmeans_def km;
    pidail_prune_def pd;
    pidail_prune_quality q;
    pidail_eval_result all, pruned;
    pidail_dataset_view v = {0};

    /* 1. Demonstrations from an indecisive demonstrator. */
    CHECK(pidail_env_make("CartPole-v1", NULL, &env));
    CHECK(pidail_expert_make("CartPole-v1", NULL, &expert));
    CHECK(PIDAIL_NOISE_DEF_INIT(&noise));
    noise.kind = PIDAIL_NOISE_INDECISIVE;
    noise.epsilon = 0.8;
    noise.seed = seed;
    CHECK(pidail_collect(env, expert, &noise, 20, seed * 1000, 0, &demos));

    /* 2. Group similar states and prune the most dispersed groups. */
    CHECK(PIDAIL_KMEANS_DEF_INIT(&km));
    km.k = 50;
    km.seed = seed;
    km.standardize = true;
    CHECK(PIDAIL_PRUNE_DEF_INIT(&pd));
    pd.method = PIDAIL_PRUNE_GROUP_DISPERSION;
    pd.remove_above_percentile = 80.0;
    CHECK(pidail_prune_with_kmeans(demos, &km, &pd, &kept, &report));
    q.struct_size = sizeof q;
    CHECK(pidail_prune_report_quality(report, demos, &q));

    /* 3. Behavior cloning on both, from the same seed; 4. score both. */
    if (train_and_score(demos, env, seed, &all) != 0 || train_and_score(kept, env, seed, &pruned) != 0) return 1;

    v.struct_size = sizeof v;
    CHECK(pidail_dataset_view_get(demos, &v));
    printf("CartPole-v1, indecisive demonstrator, seed %llu\n", seed);
    printf("  %-10s %12s %22s\n", "data", "transitions", "BC return (50 episodes)");
    printf("  %-10s %12lld %14.1f +- %5.1f\n", "all", (long long)v.size, all.mean_return, all.stderr_return);
    printf("  %-10s %12lld %14.1f +- %5.1f\n", "pruned", (long long)pidail_prune_report_kept(report),
           pruned.mean_return, pruned.stderr_return);
    printf("pruning removed %lld transitions: precision %.2f, recall %.2f against the deviated steps\n",
           (long long)(v.size - pidail_prune_report_kept(report)), q.precision, q.recall);

    pidail_prune_report_free(report);
    pidail_dataset_free(kept);
    pidail_dataset_free(demos);
    pidail_policy_free(expert);
    pidail_env_free(env);
    return 0;
}
