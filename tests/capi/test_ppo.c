/* PPO from C: the def's defaults, CartPole learnt on a vector env with
 * rl-baselines3-zoo's settings (a short budget), a host-defined env with
 * continuous actions, the progress callback and its cancel, saving and
 * loading the normalised policy, and bad options. Public headers only. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"

typedef struct seen {
    int calls;
    int with_eval;
    int64_t last_done;
    double last_eval;
    int cancel_at_call; /* 0: never */
} seen;

static int watch(const pidail_progress* p, void* user_data) {
    seen* s = (seen*)user_data;
    ++s->calls;
    s->last_done = p->done;
    if (strcmp(p->stage, "ppo") != 0 || p->n_metrics < 7 || strcmp(p->metric_names[0], "loss") != 0) return 1;
    if (p->n_metrics == 8 && strcmp(p->metric_names[7], "eval_return") == 0) {
        ++s->with_eval;
        s->last_eval = p->metric_values[7];
    }
    return s->cancel_at_call != 0 && s->calls >= s->cancel_at_call;
}

static void test_defaults(void) {
    pidail_ppo_def def;
    REQUIRE_STATUS(PIDAIL_PPO_DEF_INIT(&def), PIDAIL_OK);
    CHECK(def.struct_size == sizeof def);
    CHECK(def.policy_network.n_hidden == 2 && def.policy_network.hidden[0] == 64 &&
          def.policy_network.activation == PIDAIL_ACTIVATION_TANH);
    CHECK(def.value_network.n_hidden == 2 && def.value_network.hidden[1] == 64);
    CHECK(def.optimizer.learning_rate == 3e-4 && def.optimizer.max_grad_norm == 0.5);
    CHECK(def.n_steps == 2048 && def.batch_size == 64 && def.n_epochs == 10);
    CHECK(def.gamma == 0.99 && def.gae_lambda == 0.95 && def.clip_range == 0.2 && def.clip_range_vf == 0.0);
    CHECK(def.normalize_advantage && def.ent_coef == 0.0 && def.vf_coef == 0.5);
    CHECK(def.learning_rate_schedule == PIDAIL_SCHEDULE_CONSTANT &&
          def.clip_range_schedule == PIDAIL_SCHEDULE_CONSTANT);
    CHECK(!def.normalize_observations && !def.normalize_rewards && def.clip_observations == 10.0);
    CHECK(def.eval.env == NULL && def.progress == NULL);
    CHECK_STATUS(pidail_ppo_def_init(&def, 3), PIDAIL_EDEF);
}

static void test_cartpole_vec(void) {
    pidail_vec_env* vec = NULL;
    pidail_env* eval_env = NULL;
    pidail_policy* p = NULL;
    pidail_policy* loaded = NULL;
    pidail_ppo_def def;
    pidail_eval_result r;
    seen s;
    char dir[] = "/tmp/pidail_ppo_XXXXXX";
    char path[64];

    REQUIRE_STATUS(pidail_vec_env_make("CartPole-v1", NULL, 8, 1, &vec), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &eval_env), PIDAIL_OK);
    REQUIRE_STATUS(PIDAIL_PPO_DEF_INIT(&def), PIDAIL_OK);
    def.total_steps = 40000;
    def.n_steps = 32;
    def.batch_size = 256;
    def.gae_lambda = 0.8;
    def.gamma = 0.98;
    def.n_epochs = 20;
    def.optimizer.learning_rate = 1e-3;
    def.learning_rate_schedule = PIDAIL_SCHEDULE_LINEAR;
    def.clip_range_schedule = PIDAIL_SCHEDULE_LINEAR;
    def.normalize_observations = true;
    def.seed = 1;
    def.eval.env = eval_env;
    def.eval.episodes = 3;
    def.eval.every = 10000;
    memset(&s, 0, sizeof s);
    def.progress = watch;
    def.user_data = &s;
    REQUIRE_STATUS(pidail_ppo_train_vec(vec, &def, &p), PIDAIL_OK);
    CHECK(s.calls == 40000 / 256 + 1 && s.with_eval == 4 && s.last_done == 40000);
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    REQUIRE_STATUS(pidail_evaluate(p, eval_env, 10, 1000, &r), PIDAIL_OK);
    printf("PPO on CartPole-v1 from C, 8 envs, 40k steps: %.1f\n", r.mean_return);
    CHECK(r.mean_return >= 200.0); /* random play: about 22 */

    /* The observation normalisation goes into the file and back. */
    REQUIRE(mkdtemp(dir) != NULL);
    snprintf(path, sizeof path, "%s/ppo.npz", dir);
    REQUIRE_STATUS(pidail_policy_save(p, path), PIDAIL_OK);
    REQUIRE_STATUS(pidail_policy_load(path, &loaded), PIDAIL_OK);
    {
        pidail_eval_result again;
        memset(&again, 0, sizeof again);
        again.struct_size = sizeof again;
        REQUIRE_STATUS(pidail_evaluate(loaded, eval_env, 10, 1000, &again), PIDAIL_OK);
        CHECK(again.mean_return == r.mean_return);
    }
    remove(path);
    rmdir(dir);

    /* Cancelled from the callback: no policy. */
    pidail_policy_free(p);
    p = SENTINEL(pidail_policy);
    memset(&s, 0, sizeof s);
    s.cancel_at_call = 2;
    def.eval.env = NULL;
    CHECK_STATUS(pidail_ppo_train_vec(vec, &def, &p), PIDAIL_ECANCELLED);
    CHECK(s.calls == 2 && p == SENTINEL(pidail_policy));

    /* The copies' seeds seed + 0 .. seed + 7 must not reach PIDAIL_SEED_NONE: refused naming the field. */
    def.seed = PIDAIL_SEED_NONE - 3;
    CHECK_STATUS(pidail_ppo_train_vec(vec, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.seed is 18446744073709551612; the 8 copies' seeds def.seed + 0 .. def.seed + 7");
    CHECK(p == SENTINEL(pidail_policy));

    pidail_policy_free(loaded);
    pidail_vec_env_free(vec);
    pidail_env_free(eval_env);
}

/* A host's one-dimensional target: the action is a push in [-1, 1], the
 * reward -(x + push)^2 for a random x; the best push is -x. */
typedef struct target {
    uint64_t state;
    float x;
} target;

static float next_x(target* t) {
    t->state = t->state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (float)((double)(t->state >> 11) / 9007199254740992.0 * 2.0 - 1.0);
}

static pidail_status target_reset(void* user_data, uint64_t seed, float* obs_out) {
    target* t = (target*)user_data;
    if (seed != PIDAIL_SEED_NONE) t->state = seed;
    t->x = next_x(t);
    obs_out[0] = t->x;
    return PIDAIL_OK;
}

static pidail_status target_step(void* user_data, const float* action, float* obs_out, pidail_step_result* out) {
    target* t = (target*)user_data;
    const double e = (double)t->x + (double)action[0];
    out->reward = -e * e;
    out->terminated = false;
    out->truncated = false;
    t->x = next_x(t);
    obs_out[0] = t->x;
    return PIDAIL_OK;
}

static void test_host_continuous(void) {
    static const float low[1] = {-1.0f};
    static const float high[1] = {1.0f};
    target state;
    pidail_env_callbacks cb;
    pidail_env* host = NULL;
    pidail_policy* p = NULL;
    pidail_ppo_def def;
    float obs[1];
    float act[1];

    memset(&cb, 0, sizeof cb);
    cb.struct_size = sizeof cb;
    cb.observation_space.struct_size = sizeof cb.observation_space;
    cb.observation_space.kind = PIDAIL_SPACE_BOX;
    cb.observation_space.dim = 1;
    cb.observation_space.low = low;
    cb.observation_space.high = high;
    cb.action_space = cb.observation_space;
    cb.max_episode_steps = 20;
    cb.reset = target_reset;
    cb.step = target_step;
    cb.user_data = &state;
    REQUIRE_STATUS(pidail_env_create_custom(&cb, &host), PIDAIL_OK);
    REQUIRE_STATUS(PIDAIL_PPO_DEF_INIT(&def), PIDAIL_OK);
    def.total_steps = 8192;
    def.n_steps = 256;
    def.gamma = 0.0;
    def.optimizer.learning_rate = 3e-3;
    def.seed = 3;
    REQUIRE_STATUS(pidail_ppo_train(host, &def, &p), PIDAIL_OK);
    for (int i = -2; i <= 2; ++i) {
        obs[0] = 0.4f * (float)i;
        REQUIRE_STATUS(pidail_policy_act(p, obs, 1, act, 1), PIDAIL_OK);
        CHECK(fabs(act[0] + obs[0]) < 0.2);
    }
    pidail_policy_free(p);
    pidail_env_free(host);
}

static void test_bad_options(void) {
    pidail_env* env = NULL;
    pidail_policy* p = SENTINEL(pidail_policy);
    pidail_ppo_def def;
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &env), PIDAIL_OK);
    REQUIRE_STATUS(PIDAIL_PPO_DEF_INIT(&def), PIDAIL_OK);
    def.n_steps = 0;
    CHECK_STATUS(pidail_ppo_train(env, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.n_steps is 0");
    def.n_steps = 64;
    def.clip_range = -0.1;
    CHECK_STATUS(pidail_ppo_train(env, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.clip_range is -0.1");
    def.clip_range = 0.2;
    def.clip_range_schedule = (pidail_schedule_shape)7;
    CHECK_STATUS(pidail_ppo_train(env, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def->clip_range_schedule is 7");
    def.clip_range_schedule = PIDAIL_SCHEDULE_LINEAR;
    def.value_network.n_hidden = 9;
    CHECK_STATUS(pidail_ppo_train(env, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def->value_network.n_hidden is 9");
    def.value_network.n_hidden = 2;
    def.policy_network.hidden[1] = 0;
    CHECK_STATUS(pidail_ppo_train(env, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def->policy_network.hidden[1] is 0");
    def.policy_network.hidden[1] = 64;
    def.eval.env = env;
    CHECK_STATUS(pidail_ppo_train(env, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.eval.env is the training env");
    {
        /* An eval env without a time limit is refused before any step. */
        pidail_env* endless = NULL;
        REQUIRE_STATUS(pidail_env_make("CartPole-v1", "max_episode_steps=0", &endless), PIDAIL_OK);
        def.eval.env = endless;
        CHECK_STATUS(pidail_ppo_train(env, &def, &p), PIDAIL_EINVAL);
        CHECK_MESSAGE_HAS("def.eval.env has no time limit");
        pidail_env_free(endless);
    }
    def.eval.env = NULL;
    def.struct_size = 0;
    CHECK_STATUS(pidail_ppo_train(env, &def, &p), PIDAIL_EDEF);
    CHECK_STATUS(pidail_ppo_train(NULL, NULL, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("env");
    CHECK_STATUS(pidail_ppo_train_vec(NULL, NULL, &p), PIDAIL_EINVAL);
    CHECK_STATUS(pidail_ppo_train(env, NULL, NULL), PIDAIL_EINVAL);
    CHECK(p == SENTINEL(pidail_policy));
    pidail_env_free(env);
}

/* A policy that diverges on a single env with box actions: its NaN output
 * is PIDAIL_ENUMERIC, not the env refusing a NaN action as bad input. */
static void test_divergence_is_numeric(void) {
    pidail_env* env = NULL;
    pidail_policy* p = SENTINEL(pidail_policy);
    pidail_ppo_def def;
    REQUIRE_STATUS(pidail_env_make("Pendulum-v1", NULL, &env), PIDAIL_OK);
    REQUIRE_STATUS(PIDAIL_PPO_DEF_INIT(&def), PIDAIL_OK);
    def.policy_network.n_hidden = 1;
    def.policy_network.hidden[0] = 8;
    def.value_network.n_hidden = 1;
    def.value_network.hidden[0] = 8;
    def.n_steps = 64;
    def.batch_size = 32;
    def.n_epochs = 1;
    def.total_steps = 1024;
    def.optimizer.learning_rate = 100.0;
    def.optimizer.max_grad_norm = 0.0;
    CHECK_STATUS(pidail_ppo_train(env, &def, &p), PIDAIL_ENUMERIC);
    CHECK_MESSAGE_HAS("diverged");
    CHECK(p == SENTINEL(pidail_policy));
    pidail_env_free(env);
}

int main(void) {
    RUN(test_defaults);
    RUN(test_divergence_is_numeric);
    RUN(test_cartpole_vec);
    RUN(test_host_continuous);
    RUN(test_bad_options);
    return check_summary();
}
