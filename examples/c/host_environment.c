/*
 * host_environment: pidail on a host's own task. The environment and the
 * demonstrator are the host's code, handed to pidail as callbacks; the rest
 * of the pipeline is the library's.
 *
 * The task: a corridor of positions 0 .. 20, starting at 10; action 0 steps
 * left, 1 right; reaching 0 pays 1 and ends the episode, 20 ends it with
 * nothing, 100 steps at most. The host's demonstrator walks left but, right
 * of the middle, is indecisive (ε-random noise makes it step right there too).
 * Pruning with action frequency removes the minority actions of each group
 * of positions; BC learns from all and from the pruned demonstrations.
 */
#include <pidail/pidail.h>
#include <stdio.h>
#include <string.h>

#define CHECK(call)                                                          \
    do {                                                                     \
        pidail_status status_ = (call);                                      \
        if (status_ != PIDAIL_OK) {                                          \
            fprintf(stderr, "%s: %s\n", #call, pidail_last_error_message()); \
            return 1;                                                        \
        }                                                                    \
    } while (0)

typedef struct {
    int position;
} corridor;

static pidail_status corridor_reset(void* user_data, uint64_t seed, float* obs_out) {
    corridor* c = (corridor*)user_data;
    (void)seed; /* the corridor always starts in the middle */
    c->position = 10;
    obs_out[0] = 0.5f;
    return PIDAIL_OK;
}

static pidail_status corridor_step(void* user_data, const float* action, float* obs_out, pidail_step_result* out) {
    corridor* c = (corridor*)user_data;
    c->position += action[0] > 0.5f ? 1 : -1;
    obs_out[0] = (float)c->position / 20.0f;
    out->reward = c->position == 0 ? 1.0 : 0.0;
    out->terminated = c->position == 0 || c->position == 20;
    out->truncated = false;
    return PIDAIL_OK;
}

/* The host's demonstrator: always left. */
static pidail_status walk_left(void* user_data, const float* obs, float* action_out) {
    (void)user_data;
    (void)obs;
    action_out[0] = 0.0f;
    return PIDAIL_OK;
}

static int clone_and_score(const pidail_dataset* demos, pidail_env* env, double* mean_return) {
    pidail_bc_def bc;
    pidail_policy* policy = NULL;
    pidail_eval_result r;
    CHECK(PIDAIL_BC_DEF_INIT(&bc));
    bc.epochs = 5;
    CHECK(pidail_bc_train(demos, &bc, &policy));
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    CHECK(pidail_evaluate(policy, env, 20, 0, &r));
    *mean_return = r.mean_return;
    pidail_policy_free(policy);
    return 0;
}

int main(void) {
    static const float low[1] = {0.0f};
    static const float high[1] = {1.0f};
    corridor state;
    pidail_env_callbacks env_cb;
    pidail_policy_callbacks policy_cb;
    pidail_env* env = NULL;
    pidail_policy* demonstrator = NULL;
    pidail_dataset* demos = NULL;
    pidail_dataset* kept = NULL;
    pidail_prune_report* report = NULL;
    pidail_noise_def noise;
    pidail_kmeans_def km;
    pidail_prune_def pd;
    pidail_prune_quality q;
    double all_return = 0.0;
    double pruned_return = 0.0;

    memset(&env_cb, 0, sizeof env_cb);
    env_cb.struct_size = sizeof env_cb;
    env_cb.observation_space.struct_size = sizeof env_cb.observation_space;
    env_cb.observation_space.kind = PIDAIL_SPACE_BOX;
    env_cb.observation_space.dim = 1;
    env_cb.observation_space.low = low;
    env_cb.observation_space.high = high;
    env_cb.action_space.struct_size = sizeof env_cb.action_space;
    env_cb.action_space.kind = PIDAIL_SPACE_DISCRETE;
    env_cb.action_space.n = 2;
    env_cb.action_space.dim = 1;
    env_cb.max_episode_steps = 100;
    env_cb.reset = corridor_reset;
    env_cb.step = corridor_step;
    env_cb.user_data = &state;
    CHECK(pidail_env_create_custom(&env_cb, &env));

    memset(&policy_cb, 0, sizeof policy_cb);
    policy_cb.struct_size = sizeof policy_cb;
    policy_cb.obs_dim = 1;
    policy_cb.action_space = env_cb.action_space;
    policy_cb.act = walk_left;
    CHECK(pidail_policy_create_custom(&policy_cb, &demonstrator));

    /* An inconsistent demonstrator: 45% random actions. */
    CHECK(PIDAIL_NOISE_DEF_INIT(&noise));
    noise.kind = PIDAIL_NOISE_EPSILON;
    noise.epsilon = 0.45;
    CHECK(pidail_collect(env, demonstrator, &noise, 100, 0, 0, &demos));

    CHECK(PIDAIL_KMEANS_DEF_INIT(&km));
    km.k = 19; /* about one group per position */
    CHECK(PIDAIL_PRUNE_DEF_INIT(&pd));
    pd.method = PIDAIL_PRUNE_ACTION_FREQUENCY;
    pd.keep_percent = 60.0;
    CHECK(pidail_prune_with_kmeans(demos, &km, &pd, &kept, &report));
    q.struct_size = sizeof q;
    CHECK(pidail_prune_report_quality(report, demos, &q));

    if (clone_and_score(demos, env, &all_return) != 0 || clone_and_score(kept, env, &pruned_return) != 0) return 1;
    printf("host corridor, host demonstrator with 45%% random actions: %lld transitions\n",
           (long long)pidail_prune_report_size(report));
    printf("action frequency kept %lld (removed: precision %.2f, recall %.2f)\n",
           (long long)pidail_prune_report_kept(report), q.precision, q.recall);
    printf("BC return over 20 episodes: %.2f from all, %.2f from the pruned demonstrations\n", all_return,
           pruned_return);

    pidail_prune_report_free(report);
    pidail_dataset_free(kept);
    pidail_dataset_free(demos);
    pidail_policy_free(demonstrator);
    pidail_env_free(env);
    return 0;
}
