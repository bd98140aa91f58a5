/* Soft Actor-Critic from C: SB3's defaults through the def, Pendulum-v1
 * learned in a short seeded run (progress, evaluation, a policy that acts
 * on the bounds and saves and loads), a host's own environment, a vector
 * environment, cancellation, and bad options refused by name with nothing
 * written. Public headers only, linked against the shared library. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

typedef struct progress_seen {
    int reports;
    int evaluations;
    int names_ok;
    double last_eval;
    double last_ent_coef;
    int stop_after;                /* 0: never */
    int lent_ok;                   /* reports whose policy is lent exactly when they carry an evaluation */
    const char* checkpoint;        /* where each evaluated policy is saved, or NULL */
    pidail_policy* first;          /* a clone of the first evaluated policy, kept past its callback */
    const pidail_policy* previous; /* the last report's lent handle, spent by now */
    int spent_refused;             /* later callbacks in which using `previous` was PIDAIL_ESTATE */
} progress_seen;

static int32_t watch(const pidail_progress* p, void* user_data) {
    progress_seen* s = (progress_seen*)user_data;
    ++s->reports;
    if (strcmp(p->stage, "sac") == 0 && p->n_metrics >= 3 && strcmp(p->metric_names[0], "loss") == 0 &&
        strcmp(p->metric_names[1], "actor_loss") == 0 && strcmp(p->metric_names[2], "ent_coef") == 0) {
        ++s->names_ok;
        s->last_ent_coef = p->metric_values[2];
    }
    if (p->n_metrics == 4 && strcmp(p->metric_names[3], "eval_return") == 0) {
        ++s->evaluations;
        s->last_eval = p->metric_values[3];
    }
    if (p->struct_size >= sizeof *p && (p->policy != NULL) == (p->n_metrics == 4)) ++s->lent_ok;
    if (p->policy != NULL && s->checkpoint != NULL) {
        /* The lent snapshot acts, saves as a checkpoint, and is not the host's to free. */
        float obs[3] = {1.0f, 0.0f, 0.0f};
        float a[1] = {0.0f};
        CHECK_STATUS(pidail_policy_act(p->policy, obs, 3, a, 1), PIDAIL_OK);
        CHECK_STATUS(pidail_policy_save(p->policy, s->checkpoint), PIDAIL_OK);
        pidail_policy_free((pidail_policy*)p->policy);
        if (s->first == NULL) CHECK_STATUS(pidail_policy_clone(p->policy, &s->first), PIDAIL_OK);
        if (s->previous != NULL && pidail_policy_act(s->previous, obs, 3, a, 1) == PIDAIL_ESTATE &&
            strstr(pidail_last_error_message(), "whose callback has returned") != NULL) {
            pidail_policy* copy = NULL;
            if (pidail_policy_clone(s->previous, &copy) == PIDAIL_ESTATE && copy == NULL) ++s->spent_refused;
        }
        s->previous = p->policy;
    }
    return s->stop_after > 0 && s->reports >= s->stop_after;
}

static void test_defaults_are_sb3s(void) {
    pidail_sac_def def;
    REQUIRE_STATUS(PIDAIL_SAC_DEF_INIT(&def), PIDAIL_OK);
    CHECK(def.struct_size == sizeof def);
    CHECK(def.off_policy.network.n_hidden == 2 && def.off_policy.network.hidden[0] == 256 &&
          def.off_policy.network.hidden[1] == 256 && def.off_policy.network.activation == PIDAIL_ACTIVATION_RELU);
    CHECK(def.off_policy.optimizer.learning_rate == 3e-4 && def.off_policy.optimizer.max_grad_norm == 0.0);
    CHECK(def.off_policy.replay.buffer_size == 1000000 && def.off_policy.replay.batch_size == 256);
    CHECK(def.off_policy.target.tau == 0.005 && def.off_policy.target.update_every == 1);
    CHECK(def.off_policy.schedule.train_every == 1 && def.off_policy.gamma == 0.99 && def.off_policy.seed == 0);
    CHECK(def.off_policy.eval.env == NULL && def.off_policy.progress == NULL);
    CHECK(def.learning_starts == 100 && def.gradient_steps == 1);
    CHECK(def.learn_ent_coef && def.ent_coef == 1.0 && def.auto_target_entropy);
}

static void test_pendulum(void) {
    char dir[] = "/tmp/pidail-test-sac-XXXXXX";
    char path[256];
    pidail_env* env = NULL;
    pidail_env* eval_env = NULL;
    pidail_policy* policy = NULL;
    pidail_policy* loaded = NULL;
    pidail_sac_def def;
    pidail_eval_result r;
    pidail_space space;
    progress_seen seen;
    pidail_policy* checkpoint = NULL;
    char checkpoint_path[256];
    float obs[3] = {1.0f, 0.0f, 0.0f};
    float a[2] = {0.0f, 0.0f};
    float b[2] = {0.0f, 0.0f};
    float c[2] = {0.0f, 0.0f};
    int i;
    REQUIRE(mkdtemp(dir) != NULL);
    snprintf(path, sizeof path, "%s/sac.npz", dir);
    snprintf(checkpoint_path, sizeof checkpoint_path, "%s/checkpoint.pidail", dir);
    REQUIRE_STATUS(pidail_env_make("Pendulum-v1", NULL, &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_make("Pendulum-v1", NULL, &eval_env), PIDAIL_OK);
    REQUIRE_STATUS(PIDAIL_SAC_DEF_INIT(&def), PIDAIL_OK);
    def.off_policy.network.hidden[0] = 64;
    def.off_policy.network.hidden[1] = 64;
    def.off_policy.optimizer.learning_rate = 1e-3;
    def.off_policy.schedule.total_steps = 6000;
    def.off_policy.seed = 2;
    def.off_policy.eval.env = eval_env;
    def.off_policy.eval.episodes = 3;
    def.off_policy.eval.every = 2000;
    def.off_policy.progress = watch;
    memset(&seen, 0, sizeof seen);
    seen.checkpoint = checkpoint_path;
    def.off_policy.user_data = &seen;
    REQUIRE_STATUS(pidail_sac_train(env, &def, &policy), PIDAIL_OK);
    CHECK(seen.reports >= 100 && seen.names_ok == seen.reports && seen.evaluations == 3);
    CHECK(seen.lent_ok == seen.reports);
    CHECK(seen.spent_refused == 2); /* evaluations 2 and 3 found the previous one's handle spent */
    /* The last evaluation was of the final policy: its checkpoint acts as the policy handed back. */
    REQUIRE_STATUS(pidail_policy_load(checkpoint_path, &checkpoint), PIDAIL_OK);
    CHECK(seen.last_ent_coef > 0.0 && seen.last_ent_coef < 1.0);
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    REQUIRE_STATUS(pidail_evaluate(policy, eval_env, 10, 1000, &r), PIDAIL_OK);
    printf("SAC on Pendulum-v1 from C, 2 x 64, 6,000 steps: %.1f over 10 episodes (random about -1200)\n",
           r.mean_return);
    CHECK(r.mean_return > -400.0);

    /* The deterministic action lies in the bounds, and survives a save and load exactly. */
    memset(&space, 0, sizeof space);
    space.struct_size = sizeof space;
    REQUIRE_STATUS(pidail_policy_action_space(policy, &space), PIDAIL_OK);
    CHECK(space.kind == PIDAIL_SPACE_BOX && space.dim == 1 && space.low[0] == -2.0f && space.high[0] == 2.0f);
    REQUIRE_STATUS(pidail_policy_save(policy, path), PIDAIL_OK);
    REQUIRE_STATUS(pidail_policy_load(path, &loaded), PIDAIL_OK);
    for (i = 0; i < 20; ++i) {
        obs[0] = cosf(0.3f * (float)i);
        obs[1] = sinf(0.3f * (float)i);
        obs[2] = (float)(i - 10) * 0.8f;
        REQUIRE_STATUS(pidail_policy_act(policy, obs, 3, a, 2), PIDAIL_OK);
        REQUIRE_STATUS(pidail_policy_act(loaded, obs, 3, b, 2), PIDAIL_OK);
        REQUIRE_STATUS(pidail_policy_act(checkpoint, obs, 3, c, 2), PIDAIL_OK);
        CHECK(a[0] == b[0] && a[0] == c[0] && a[0] >= -2.0f && a[0] <= 2.0f);
    }
    /* The clone outlived its callback and the run: it still acts, in the bounds. */
    REQUIRE(seen.first != NULL);
    REQUIRE_STATUS(pidail_policy_act(seen.first, obs, 3, c, 2), PIDAIL_OK);
    CHECK(c[0] >= -2.0f && c[0] <= 2.0f);
    CHECK_STATUS(pidail_policy_clone(NULL, &checkpoint), PIDAIL_EINVAL);
    CHECK_STATUS(pidail_policy_clone(seen.first, NULL), PIDAIL_EINVAL);
    pidail_policy_free(seen.first);
    pidail_policy_free(checkpoint);
    remove(checkpoint_path);
    pidail_policy_free(loaded);
    pidail_policy_free(policy);
    remove(path);
    remove(dir);
    pidail_env_free(eval_env);
    pidail_env_free(env);
}

/* A host's task: a point on [-1, 1] starting at -0.5 moves by the action
   (a box of [-0.5, 0.5]); the reward is minus its distance to 0.5 after the
   move. Episodes only end by the 10-step time limit, so every transition
   must bootstrap. */
typedef struct {
    float x;
} reach;

static pidail_status reach_reset(void* user_data, uint64_t seed, float* obs_out) {
    reach* r = (reach*)user_data;
    r->x = -0.5f + 0.01f * (float)(seed % 10);
    obs_out[0] = r->x;
    return PIDAIL_OK;
}

static pidail_status reach_step(void* user_data, const float* action, float* obs_out, pidail_step_result* out) {
    reach* r = (reach*)user_data;
    r->x += action[0];
    if (r->x > 1.0f) r->x = 1.0f;
    if (r->x < -1.0f) r->x = -1.0f;
    obs_out[0] = r->x;
    out->reward = -fabs((double)r->x - 0.5);
    out->terminated = false;
    out->truncated = false;
    return PIDAIL_OK;
}

static void test_host_environment(void) {
    static const float obs_low[1] = {-1.0f};
    static const float obs_high[1] = {1.0f};
    static const float act_low[1] = {-0.5f};
    static const float act_high[1] = {0.5f};
    reach state;
    pidail_env_callbacks cb;
    pidail_env* host = NULL;
    pidail_policy* policy = NULL;
    pidail_sac_def def;
    float obs[1];
    float action[1];
    memset(&cb, 0, sizeof cb);
    cb.struct_size = sizeof cb;
    cb.observation_space.struct_size = sizeof cb.observation_space;
    cb.observation_space.kind = PIDAIL_SPACE_BOX;
    cb.observation_space.dim = 1;
    cb.observation_space.low = obs_low;
    cb.observation_space.high = obs_high;
    cb.action_space.struct_size = sizeof cb.action_space;
    cb.action_space.kind = PIDAIL_SPACE_BOX;
    cb.action_space.dim = 1;
    cb.action_space.low = act_low;
    cb.action_space.high = act_high;
    cb.max_episode_steps = 10;
    cb.reset = reach_reset;
    cb.step = reach_step;
    cb.user_data = &state;
    REQUIRE_STATUS(pidail_env_create_custom(&cb, &host), PIDAIL_OK);
    REQUIRE_STATUS(PIDAIL_SAC_DEF_INIT(&def), PIDAIL_OK);
    def.off_policy.network.hidden[0] = 32;
    def.off_policy.network.hidden[1] = 32;
    def.off_policy.optimizer.learning_rate = 1e-3;
    def.off_policy.schedule.total_steps = 2000;
    def.off_policy.replay.batch_size = 64;
    def.off_policy.seed = 7;
    REQUIRE_STATUS(pidail_sac_train(host, &def, &policy), PIDAIL_OK);
    /* Left of the goal: move right; right of it: move left; the moves stay in the host's bounds. */
    obs[0] = -0.6f;
    REQUIRE_STATUS(pidail_policy_act(policy, obs, 1, action, 1), PIDAIL_OK);
    CHECK(action[0] > 0.25f && action[0] <= 0.5f);
    obs[0] = 0.95f;
    REQUIRE_STATUS(pidail_policy_act(policy, obs, 1, action, 1), PIDAIL_OK);
    CHECK(action[0] < -0.2f && action[0] >= -0.5f);
    obs[0] = 0.5f;
    REQUIRE_STATUS(pidail_policy_act(policy, obs, 1, action, 1), PIDAIL_OK);
    CHECK(fabsf(action[0]) < 0.15f);
    pidail_policy_free(policy);
    pidail_env_free(host);
}

static void test_vector_environment(void) {
    pidail_vec_env* vec = NULL;
    pidail_policy* policy = SENTINEL(pidail_policy);
    pidail_sac_def def;
    REQUIRE_STATUS(pidail_vec_env_make("LunarLander-v3", "continuous=1", 3, 2, &vec), PIDAIL_OK);
    REQUIRE_STATUS(PIDAIL_SAC_DEF_INIT(&def), PIDAIL_OK);
    def.off_policy.network.n_hidden = 1;
    def.off_policy.network.hidden[0] = 16;
    def.off_policy.schedule.total_steps = 300;
    def.off_policy.replay.batch_size = 32;
    REQUIRE_STATUS(pidail_sac_train_vec(vec, &def, &policy), PIDAIL_OK);
    CHECK(pidail_policy_observation_dim(policy) == 8);
    pidail_policy_free(policy);
    policy = SENTINEL(pidail_policy);
    def.off_policy.replay.buffer_size = 3;
    CHECK_STATUS(pidail_sac_train_vec(vec, &def, &policy), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.off_policy.replay.buffer_size is 3 for 3 copies");
    CHECK_STATUS(pidail_sac_train_vec(NULL, &def, &policy), PIDAIL_EINVAL);
    CHECK(policy == SENTINEL(pidail_policy));
    pidail_vec_env_free(vec);
}

static void test_cancel_and_bad_options(void) {
    pidail_env* env = NULL;
    pidail_env* cartpole = NULL;
    pidail_policy* out = SENTINEL(pidail_policy);
    pidail_sac_def def;
    progress_seen seen;
    REQUIRE_STATUS(pidail_env_make("Pendulum-v1", NULL, &env), PIDAIL_OK);
    REQUIRE_STATUS(PIDAIL_SAC_DEF_INIT(&def), PIDAIL_OK);
    def.off_policy.network.n_hidden = 1;
    def.off_policy.network.hidden[0] = 8;
    def.off_policy.schedule.total_steps = 1000;
    def.off_policy.progress = watch;
    memset(&seen, 0, sizeof seen);
    seen.stop_after = 3;
    def.off_policy.user_data = &seen;
    CHECK_STATUS(pidail_sac_train(env, &def, &out), PIDAIL_ECANCELLED);
    CHECK_MESSAGE_HAS("cancelled sac at 30 of 1000");
    CHECK(seen.reports == 3);
    def.off_policy.progress = NULL;

    def.learning_starts = -1;
    CHECK_STATUS(pidail_sac_train(env, &def, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.learning_starts is -1");
    def.learning_starts = 100;
    def.gradient_steps = 0;
    CHECK_STATUS(pidail_sac_train(env, &def, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.gradient_steps is 0");
    def.gradient_steps = 1;
    def.ent_coef = 0.0;
    CHECK_STATUS(pidail_sac_train(env, &def, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.ent_coef is 0");
    def.ent_coef = 1.0;
    def.auto_target_entropy = false;
    def.target_entropy = NAN;
    CHECK_STATUS(pidail_sac_train(env, &def, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.target_entropy is nan");
    def.target_entropy = -1.0;
    def.off_policy.replay.batch_size = 1;
    CHECK_STATUS(pidail_sac_train(env, &def, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.off_policy.replay.batch_size is 1");
    def.off_policy.replay.batch_size = 256;
    def.off_policy.target.tau = 2.0;
    CHECK_STATUS(pidail_sac_train(env, &def, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.off_policy.target.tau is 2");
    def.off_policy.target.tau = 0.005;
    def.off_policy.network.activation = (pidail_activation)7;
    CHECK_STATUS(pidail_sac_train(env, &def, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def->off_policy.network.activation is 7");
    def.off_policy.network.activation = PIDAIL_ACTIVATION_RELU;
    def.off_policy.eval.env = env;
    CHECK_STATUS(pidail_sac_train(env, &def, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.off_policy.eval.env is the training env");
    def.off_policy.eval.env = NULL;
    def.struct_size = 5;
    CHECK_STATUS(pidail_sac_train(env, &def, &out), PIDAIL_EDEF);
    PIDAIL_SAC_DEF_INIT(&def);
    CHECK_STATUS(pidail_sac_train(NULL, &def, &out), PIDAIL_EINVAL);
    CHECK_STATUS(pidail_sac_train(env, &def, NULL), PIDAIL_EINVAL);
    CHECK_STATUS(pidail_sac_def_init(NULL, sizeof def), PIDAIL_EINVAL);
    CHECK_STATUS(pidail_sac_def_init(&def, 3), PIDAIL_EDEF);
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &cartpole), PIDAIL_OK);
    CHECK_STATUS(pidail_sac_train(cartpole, NULL, &out), PIDAIL_ESHAPE);
    CHECK_MESSAGE_HAS("SAC needs box actions");
    CHECK(out == SENTINEL(pidail_policy));
    pidail_env_free(cartpole);
    pidail_env_free(env);
}

int main(void) {
    RUN(test_defaults_are_sb3s);
    RUN(test_pendulum);
    RUN(test_host_environment);
    RUN(test_vector_environment);
    RUN(test_cancel_and_bad_options);
    return check_summary();
}
