/* Behavior cloning and evaluation from C: clone the CartPole expert from
 * its demonstrations, follow training through the progress callback, score
 * the policy, and bad inputs. Public headers only. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

typedef struct seen {
    int calls;
    int with_eval;
    double last_loss;
    double last_eval;
} seen;

static int watch(const pidail_progress* p, void* user_data) {
    seen* s = (seen*)user_data;
    ++s->calls;
    if (strcmp(p->stage, "bc") != 0 || p->n_metrics < 1 || strcmp(p->metric_names[0], "loss") != 0) return 1;
    s->last_loss = p->metric_values[0];
    if (p->n_metrics == 2 && strcmp(p->metric_names[1], "eval_return") == 0) {
        ++s->with_eval;
        s->last_eval = p->metric_values[1];
    }
    return 0;
}

static void test_clone_cartpole(void) {
    pidail_env* env = NULL;
    pidail_env* lander = NULL;
    pidail_policy* expert = NULL;
    pidail_policy* clone = NULL;
    pidail_dataset* demos = NULL;
    pidail_bc_def def;
    pidail_eval_result r;
    seen s = {0, 0, 0.0, 0.0};
    int32_t action = -1;
    float obs[4] = {0.0f, 0.0f, 0.05f, 0.0f};
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_expert_make("CartPole-v1", NULL, &expert), PIDAIL_OK);
    REQUIRE_STATUS(pidail_collect(env, expert, NULL, 10, 0, 0, &demos), PIDAIL_OK);

    REQUIRE_STATUS(PIDAIL_BC_DEF_INIT(&def), PIDAIL_OK);
    CHECK(def.network.n_hidden == 2 && def.network.hidden[0] == 32 && def.network.hidden[1] == 32);
    CHECK(def.network.activation == PIDAIL_ACTIVATION_TANH);
    CHECK(def.batch_size == 32 && def.optimizer.learning_rate == 1e-3 && def.ent_weight == 1e-3 &&
          def.l2_weight == 0.0);
    CHECK(def.epochs == 10 && def.normalize_observations && def.eval.env == NULL);
    def.epochs = 6;
    def.seed = 5;
    def.eval.env = env;
    def.eval.episodes = 3;
    def.eval.every = 3;
    def.progress = watch;
    def.user_data = &s;
    REQUIRE_STATUS(pidail_bc_train(demos, &def, &clone), PIDAIL_OK);
    CHECK(s.calls == 6 && s.with_eval == 2);
    CHECK(s.last_loss < 0.7 && s.last_eval > 400.0);

    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    REQUIRE_STATUS(pidail_evaluate(clone, env, 20, 1000, &r), PIDAIL_OK);
    CHECK(r.episodes == 20 && r.mean_return >= 475.0);
    CHECK(fabs(r.stderr_return - r.std_return / sqrt(20.0)) < 1e-12);
    CHECK(pidail_policy_observation_dim(clone) == 4);
    REQUIRE_STATUS(pidail_policy_act_discrete(clone, obs, 4, &action), PIDAIL_OK);
    CHECK(action == 1); /* the pole leans right: push right */

    /* A CartPole policy cannot play LunarLander. */
    REQUIRE_STATUS(pidail_env_make("LunarLander-v3", NULL, &lander), PIDAIL_OK);
    CHECK_STATUS(pidail_evaluate(clone, lander, 1, 0, &r), PIDAIL_ESHAPE);
    CHECK_MESSAGE_HAS("observations of 4 values");
    CHECK_STATUS(pidail_evaluate(clone, env, 0, 0, &r), PIDAIL_EINVAL);
    r.struct_size = 3;
    CHECK_STATUS(pidail_evaluate(clone, env, 1, 0, &r), PIDAIL_EDEF);

    pidail_policy_free(clone);
    pidail_policy_free(expert);
    pidail_dataset_free(demos);
    pidail_env_free(lander);
    pidail_env_free(env);
}

static void test_bad_defs(void) {
    pidail_env* env = NULL;
    pidail_policy* expert = NULL;
    pidail_dataset* demos = NULL;
    pidail_policy* out = SENTINEL(pidail_policy);
    pidail_bc_def def;
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", "max_episode_steps=20", &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_expert_make("CartPole-v1", NULL, &expert), PIDAIL_OK);
    REQUIRE_STATUS(pidail_collect(env, expert, NULL, 2, 0, 0, &demos), PIDAIL_OK);
    PIDAIL_BC_DEF_INIT(&def);
    def.network.n_hidden = 9;
    CHECK_STATUS(pidail_bc_train(demos, &def, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def->network.n_hidden is 9");
    PIDAIL_BC_DEF_INIT(&def);
    def.network.activation = (pidail_activation)4;
    CHECK_STATUS(pidail_bc_train(demos, &def, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def->network.activation is 4");
    PIDAIL_BC_DEF_INIT(&def);
    def.batch_size = 0;
    CHECK_STATUS(pidail_bc_train(demos, &def, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.batch_size is 0");
    PIDAIL_BC_DEF_INIT(&def);
    def.network.hidden[0] = 0;
    CHECK_STATUS(pidail_bc_train(demos, &def, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def->network.hidden[0] is 0");
    def.struct_size = 1;
    CHECK_STATUS(pidail_bc_train(demos, &def, &out), PIDAIL_EDEF);
    CHECK_STATUS(pidail_bc_train(NULL, NULL, &out), PIDAIL_EINVAL);
    CHECK(out == SENTINEL(pidail_policy));
    REQUIRE_STATUS(pidail_bc_train(demos, NULL, &out), PIDAIL_OK);
    pidail_policy_free(out);
    pidail_policy_free(expert);
    pidail_dataset_free(demos);
    pidail_env_free(env);
}

static void write_bytes(const char* path, const void* data, size_t n) {
    FILE* f = fopen(path, "wb");
    REQUIRE(f != NULL);
    REQUIRE(fwrite(data, 1, n, f) == n);
    fclose(f);
}

static void test_policy_files(void) {
    char dir[] = "/tmp/pidail-test-policy-XXXXXX";
    char path[256], copy[256], dataset[256];
    pidail_env* env = NULL;
    pidail_policy* expert = NULL;
    pidail_policy* clone = NULL;
    pidail_policy* loaded = NULL;
    pidail_policy* out = SENTINEL(pidail_policy);
    pidail_dataset* demos = NULL;
    pidail_bc_def def;
    float obs[4 * 16];
    float a1[16], a2[16];
    pidail_matrix_view batch = {obs, 16, 4, 4, 1};
    int i;
    FILE* f;
    long size;
    unsigned char* bytes;
    REQUIRE(mkdtemp(dir) != NULL);
    snprintf(path, sizeof path, "%s/clone.npz", dir);
    snprintf(copy, sizeof copy, "%s/damaged.npz", dir);
    snprintf(dataset, sizeof dataset, "%s/demos.npz", dir);
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", "max_episode_steps=100", &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_expert_make("CartPole-v1", NULL, &expert), PIDAIL_OK);
    REQUIRE_STATUS(pidail_collect(env, expert, NULL, 3, 0, 0, &demos), PIDAIL_OK);
    PIDAIL_BC_DEF_INIT(&def);
    def.epochs = 2;
    REQUIRE_STATUS(pidail_bc_train(demos, &def, &clone), PIDAIL_OK);
    REQUIRE_STATUS(pidail_policy_save(clone, path), PIDAIL_OK);
    REQUIRE_STATUS(pidail_policy_load(path, &loaded), PIDAIL_OK);
    for (i = 0; i < 64; ++i) obs[i] = (float)((i * 37) % 11 - 5) * 0.03f;
    REQUIRE_STATUS(pidail_policy_act_batch(clone, &batch, a1, 16), PIDAIL_OK);
    REQUIRE_STATUS(pidail_policy_act_batch(loaded, &batch, a2, 16), PIDAIL_OK);
    CHECK(memcmp(a1, a2, sizeof a1) == 0);
    pidail_policy_free(loaded);

    CHECK_STATUS(pidail_policy_save(expert, path), PIDAIL_EUNSUPPORTED);
    CHECK_MESSAGE_HAS("pidail_expert_make");
    CHECK_STATUS(pidail_policy_load("/tmp/pidail-no-such-policy.npz", &out), PIDAIL_ENOTFOUND);
    CHECK_STATUS(pidail_policy_load("", &out), PIDAIL_EINVAL);
    /* A dataset file is an .npz too, but not a policy. */
    REQUIRE_STATUS(pidail_dataset_save(demos, dataset), PIDAIL_OK);
    CHECK_STATUS(pidail_policy_load(dataset, &out), PIDAIL_EFORMAT);
    CHECK_MESSAGE_HAS("not a pidail policy file");
    /* Truncated and bit-flipped copies are format errors, never crashes. */
    f = fopen(path, "rb");
    REQUIRE(f != NULL);
    fseek(f, 0, SEEK_END);
    size = ftell(f);
    fseek(f, 0, SEEK_SET);
    bytes = (unsigned char*)malloc((size_t)size);
    REQUIRE(bytes != NULL && fread(bytes, 1, (size_t)size, f) == (size_t)size);
    fclose(f);
    write_bytes(copy, bytes, (size_t)size / 2);
    CHECK_STATUS(pidail_policy_load(copy, &out), PIDAIL_EFORMAT);
    for (i = 0; i < 40; ++i) {
        const size_t at = (size_t)(((long)i * 7919) % size);
        pidail_status s;
        bytes[at] ^= 0x5a;
        write_bytes(copy, bytes, (size_t)size);
        s = pidail_policy_load(copy, &out);
        CHECK(s == PIDAIL_EFORMAT || s == PIDAIL_OK);
        if (s == PIDAIL_OK) pidail_policy_free(out); /* a flip in padding can be harmless */
        out = SENTINEL(pidail_policy);
        bytes[at] ^= 0x5a;
    }
    free(bytes);
    CHECK(out == SENTINEL(pidail_policy));
    remove(copy);
    remove(path);
    remove(dataset);
    remove(dir);
    pidail_policy_free(clone);
    pidail_policy_free(expert);
    pidail_dataset_free(demos);
    pidail_env_free(env);
}

static void test_tabular(void) {
    pidail_env* env = NULL;
    pidail_policy* expert = NULL;
    pidail_policy* table = NULL;
    pidail_dataset* demos = NULL;
    pidail_clustering* clusters = NULL;
    pidail_matrix_view x;
    pidail_kmeans_def km;
    pidail_tabular_def def;
    pidail_eval_result r;
    pidail_policy* loaded = NULL;
    const char* tabular_path = "/tmp/pidail-test-tabular.npz";
    int i;
    int differ = 0;
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_expert_make("CartPole-v1", NULL, &expert), PIDAIL_OK);
    REQUIRE_STATUS(pidail_collect(env, expert, NULL, 20, 0, 0, &demos), PIDAIL_OK);
    REQUIRE_STATUS(pidail_dataset_observations(demos, &x), PIDAIL_OK);
    PIDAIL_KMEANS_DEF_INIT(&km);
    km.k = 200;
    km.n_init = 1;
    km.standardize = true;
    REQUIRE_STATUS(pidail_kmeans_fit(&x, &km, &clusters), PIDAIL_OK);
    REQUIRE_STATUS(PIDAIL_TABULAR_DEF_INIT(&def), PIDAIL_OK);
    CHECK(def.grid_bins == 0 && def.q_steps == 0 && def.learning_rate == 0.1 && def.gamma == 0.99);
    REQUIRE_STATUS(pidail_tabular_train(demos, clusters, &def, NULL, &table), PIDAIL_OK);
    pidail_clustering_free(clusters); /* the policy keeps its own copy */
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    REQUIRE_STATUS(pidail_evaluate(table, env, 10, 1000, &r), PIDAIL_OK);
    CHECK(r.mean_return > 100.0);
    /* Saved and loaded, the table acts the same on the demonstrations. */
    REQUIRE_STATUS(pidail_policy_save(table, tabular_path), PIDAIL_OK);
    REQUIRE_STATUS(pidail_policy_load(tabular_path, &loaded), PIDAIL_OK);
    for (i = 0; i < 200; ++i) {
        int32_t a1 = -1;
        int32_t a2 = -2;
        REQUIRE_STATUS(pidail_policy_act_discrete(table, x.data + i * x.row_stride, 4, &a1), PIDAIL_OK);
        REQUIRE_STATUS(pidail_policy_act_discrete(loaded, x.data + i * x.row_stride, 4, &a2), PIDAIL_OK);
        if (a1 != a2) ++differ;
    }
    CHECK(differ == 0);
    REQUIRE_STATUS(pidail_evaluate(loaded, env, 10, 1000, &r), PIDAIL_OK);
    CHECK(r.mean_return > 100.0);
    pidail_policy_free(loaded);
    remove(tabular_path);
    pidail_policy_free(table);

    /* Q-learning over a grid, from the demonstrations and 20k steps. */
    def.grid_bins = 6;
    def.q_steps = 20000;
    def.seed = 2;
    REQUIRE_STATUS(pidail_tabular_train(demos, NULL, &def, env, &table), PIDAIL_OK);
    REQUIRE_STATUS(pidail_evaluate(table, env, 10, 1000, &r), PIDAIL_OK);
    CHECK(r.mean_return > 40.0);
    pidail_policy_free(table);

    table = SENTINEL(pidail_policy);
    def.grid_bins = 0;
    CHECK_STATUS(pidail_tabular_train(demos, NULL, &def, env, &table), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("a clustering of the observations is needed");
    def.grid_bins = 4;
    def.epsilon = 2.0;
    CHECK_STATUS(pidail_tabular_train(demos, NULL, &def, env, &table), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.epsilon is 2");
    CHECK(table == SENTINEL(pidail_policy));
    pidail_policy_free(expert);
    pidail_dataset_free(demos);
    pidail_env_free(env);
}

/* A progress callback that keeps the last evaluation. */
typedef struct {
    int reports;
    double last_eval;
    int saw_eval;
} value_progress;

static int32_t record_eval(const pidail_progress* progress, void* user_data) {
    value_progress* p = (value_progress*)user_data;
    ++p->reports;
    if (progress->n_metrics == 2 && strcmp(progress->metric_names[1], "eval_return") == 0) {
        p->last_eval = progress->metric_values[1];
        p->saw_eval = 1;
    }
    return 0;
}

static void test_value_learners(void) {
    pidail_env* env = NULL;
    pidail_env* eval_env = NULL;
    pidail_policy* expert = NULL;
    pidail_policy* q = SENTINEL(pidail_policy);
    pidail_dataset* demos = NULL;
    pidail_dqfd_def dqfd;
    pidail_sqil_def sqil;
    pidail_eval_result r;
    value_progress seen;
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &eval_env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_expert_make("CartPole-v1", NULL, &expert), PIDAIL_OK);
    REQUIRE_STATUS(pidail_collect(env, expert, NULL, 5, 100, 0, &demos), PIDAIL_OK);

    REQUIRE_STATUS(PIDAIL_DQFD_DEF_INIT(&dqfd), PIDAIL_OK);
    CHECK(dqfd.n_step == 10 && dqfd.margin == 0.8 && dqfd.lambda_n == 1.0 && dqfd.lambda_e == 1.0);
    CHECK(dqfd.lambda_l2 == 1e-5 && dqfd.dueling && dqfd.demo_bonus == 1.0 && dqfd.off_policy.network.n_hidden == 2);
    CHECK(dqfd.off_policy.network.hidden[0] == 256 && dqfd.off_policy.network.activation == PIDAIL_ACTIVATION_RELU);
    dqfd.off_policy.network.hidden[0] = 64;
    dqfd.off_policy.network.hidden[1] = 64;
    dqfd.off_policy.schedule.total_steps = 3000;
    dqfd.pretrain_steps = 2000;
    dqfd.off_policy.seed = 1;
    dqfd.off_policy.eval.env = eval_env;
    dqfd.off_policy.eval.episodes = 3;
    dqfd.off_policy.eval.every = 1000;
    dqfd.off_policy.progress = record_eval;
    memset(&seen, 0, sizeof seen);
    dqfd.off_policy.user_data = &seen;
    REQUIRE_STATUS(pidail_dqfd_train(env, demos, &dqfd, &q), PIDAIL_OK);
    CHECK(seen.reports > 10 && seen.saw_eval);
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    REQUIRE_STATUS(pidail_evaluate(q, eval_env, 10, 1000, &r), PIDAIL_OK);
    CHECK(r.mean_return >= 200.0);
    pidail_policy_free(q);

    /* Without demonstrations: double DQN, a short run that must only work. */
    dqfd.off_policy.schedule.total_steps = 500;
    dqfd.off_policy.eval.env = NULL;
    REQUIRE_STATUS(pidail_dqfd_train(env, NULL, &dqfd, &q), PIDAIL_OK);
    pidail_policy_free(q);

    REQUIRE_STATUS(PIDAIL_SQIL_DEF_INIT(&sqil), PIDAIL_OK);
    CHECK(sqil.temperature == 1.0 && sqil.off_policy.replay.batch_size == 64 && sqil.off_policy.gamma == 0.99);
    sqil.off_policy.network.hidden[0] = 64;
    sqil.off_policy.network.hidden[1] = 64;
    sqil.off_policy.schedule.total_steps = 10000;
    sqil.off_policy.seed = 2;
    REQUIRE_STATUS(pidail_sqil_train(env, demos, &sqil, &q), PIDAIL_OK);
    REQUIRE_STATUS(pidail_evaluate(q, eval_env, 10, 1000, &r), PIDAIL_OK);
    CHECK(r.mean_return >= 100.0); /* random play: about 22 */
    pidail_policy_free(q);

    /* Bad options change nothing. */
    q = SENTINEL(pidail_policy);
    dqfd.n_step = 0;
    CHECK_STATUS(pidail_dqfd_train(env, demos, &dqfd, &q), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.n_step is 0");
    dqfd.n_step = 3;
    dqfd.off_policy.eval.env = env;
    CHECK_STATUS(pidail_dqfd_train(env, demos, &dqfd, &q), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.off_policy.eval.env is the training env");
    dqfd.off_policy.eval.env = NULL;
    dqfd.per_alpha = 1.5;
    CHECK_STATUS(pidail_dqfd_train(env, demos, &dqfd, &q), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.per_alpha is 1.5");
    sqil.temperature = 0.0;
    CHECK_STATUS(pidail_sqil_train(env, demos, &sqil, &q), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.temperature is 0");
    CHECK_STATUS(pidail_sqil_train(env, NULL, &sqil, &q), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("demos");
    CHECK(q == SENTINEL(pidail_policy));
    pidail_env_free(env);
    /* A continuous env is a shape error. */
    REQUIRE_STATUS(pidail_env_make("LunarLander-v3", "continuous=1", &env), PIDAIL_OK);
    CHECK_STATUS(pidail_dqfd_train(env, NULL, NULL, &q), PIDAIL_ESHAPE);
    CHECK_MESSAGE_HAS("need discrete actions");
    CHECK(q == SENTINEL(pidail_policy));
    pidail_env_free(env);
    pidail_env_free(eval_env);
    pidail_policy_free(expert);
    pidail_dataset_free(demos);
}

/* A host's environment: a corridor of positions 0 .. 6 starting at 3;
   action 1 steps right, 0 left; reaching 6 ends with reward 1, reaching 0
   ends with nothing. The observation is the position / 6. */
typedef struct {
    int position;
} corridor;

static pidail_status corridor_reset(void* user_data, uint64_t seed, float* obs_out) {
    corridor* c = (corridor*)user_data;
    (void)seed;
    c->position = 3;
    obs_out[0] = 0.5f;
    return PIDAIL_OK;
}

static pidail_status corridor_step(void* user_data, const float* action, float* obs_out, pidail_step_result* out) {
    corridor* c = (corridor*)user_data;
    c->position += action[0] > 0.5f ? 1 : -1;
    obs_out[0] = (float)c->position / 6.0f;
    out->reward = c->position == 6 ? 1.0 : 0.0;
    out->terminated = c->position == 6 || c->position == 0;
    out->truncated = false;
    return PIDAIL_OK;
}

static void test_value_learners_elsewhere(void) {
    static const float low[1] = {0.0f};
    static const float high[1] = {1.0f};
    corridor state;
    pidail_env_callbacks cb;
    pidail_env* host = NULL;
    pidail_env* eval_env = NULL;
    pidail_vec_env* vec = NULL;
    pidail_policy* q = NULL;
    pidail_policy* expert = NULL;
    pidail_dataset* demos = NULL;
    pidail_dqfd_def def;
    pidail_eval_result r;
    int32_t a = -1;
    float obs[1];

    /* Double DQN (no demonstrations) on the host's corridor learns to walk right. */
    memset(&cb, 0, sizeof cb);
    cb.struct_size = sizeof cb;
    cb.observation_space.struct_size = sizeof cb.observation_space;
    cb.observation_space.kind = PIDAIL_SPACE_BOX;
    cb.observation_space.dim = 1;
    cb.observation_space.low = low;
    cb.observation_space.high = high;
    cb.action_space.struct_size = sizeof cb.action_space;
    cb.action_space.kind = PIDAIL_SPACE_DISCRETE;
    cb.action_space.n = 2;
    cb.action_space.dim = 1;
    cb.max_episode_steps = 50;
    cb.reset = corridor_reset;
    cb.step = corridor_step;
    cb.user_data = &state;
    REQUIRE_STATUS(pidail_env_create_custom(&cb, &host), PIDAIL_OK);
    REQUIRE_STATUS(PIDAIL_DQFD_DEF_INIT(&def), PIDAIL_OK);
    def.off_policy.network.n_hidden = 1;
    def.off_policy.network.hidden[0] = 16;
    def.off_policy.schedule.total_steps = 3000;
    def.epsilon_start = 1.0;
    def.epsilon_end = 0.05;
    def.epsilon_decay_steps = 1000;
    def.n_step = 3;
    def.off_policy.target.update_every = 100;
    def.off_policy.seed = 5;
    REQUIRE_STATUS(pidail_dqfd_train(host, NULL, &def, &q), PIDAIL_OK);
    for (int p = 1; p <= 5; ++p) {
        obs[0] = (float)p / 6.0f;
        REQUIRE_STATUS(pidail_policy_act_discrete(q, obs, 1, &a), PIDAIL_OK);
        CHECK(a == 1);
    }
    pidail_policy_free(q);
    pidail_env_free(host);

    /* DQfD acting in 4 CartPole copies at once. */
    REQUIRE_STATUS(pidail_vec_env_make("CartPole-v1", NULL, 4, 1, &vec), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &eval_env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_expert_make("CartPole-v1", NULL, &expert), PIDAIL_OK);
    REQUIRE_STATUS(pidail_collect(eval_env, expert, NULL, 5, 100, 0, &demos), PIDAIL_OK);
    REQUIRE_STATUS(PIDAIL_DQFD_DEF_INIT(&def), PIDAIL_OK);
    def.off_policy.network.hidden[0] = 64;
    def.off_policy.network.hidden[1] = 64;
    def.off_policy.schedule.total_steps = 4000;
    def.pretrain_steps = 2000;
    def.off_policy.seed = 1;
    REQUIRE_STATUS(pidail_dqfd_train_vec(vec, demos, &def, &q), PIDAIL_OK);
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    REQUIRE_STATUS(pidail_evaluate(q, eval_env, 10, 1000, &r), PIDAIL_OK);
    CHECK(r.mean_return >= 200.0);
    pidail_policy_free(q);
    def.off_policy.replay.buffer_size = 4;
    q = SENTINEL(pidail_policy);
    CHECK_STATUS(pidail_dqfd_train_vec(vec, demos, &def, &q), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.off_policy.replay.buffer_size is 4 for 4 copies");
    CHECK(q == SENTINEL(pidail_policy));
    /* A buffer no machine here holds is refused by its size, not by the allocation. */
    def.off_policy.replay.buffer_size = (int64_t)1 << 32;
    CHECK_STATUS(pidail_dqfd_train_vec(vec, demos, &def, &q), PIDAIL_ENOMEM);
    CHECK_MESSAGE_HAS("def.off_policy.replay.buffer_size is 4294967296: ");
    CHECK_MESSAGE_HAS("(half the physical memory)");
    CHECK(q == SENTINEL(pidail_policy));
    pidail_vec_env_free(vec);
    pidail_env_free(eval_env);
    pidail_policy_free(expert);
    pidail_dataset_free(demos);
}

/* A learning rate of 1e30 diverges at once: every learner says so with
 * PIDAIL_ENUMERIC instead of returning a policy of NaNs (which saved, and
 * then failed to load). DQfD without prioritised replay too. */
static void test_divergence_is_numeric(void) {
    pidail_env* env = NULL;
    pidail_policy* expert = NULL;
    pidail_dataset* demos = NULL;
    pidail_policy* out = SENTINEL(pidail_policy);
    pidail_sqil_def sqil;
    pidail_dqfd_def dqfd;
    pidail_bc_def bc;
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_expert_make("CartPole-v1", NULL, &expert), PIDAIL_OK);
    REQUIRE_STATUS(pidail_collect(env, expert, NULL, 3, 0, 0, &demos), PIDAIL_OK);

    REQUIRE_STATUS(PIDAIL_SQIL_DEF_INIT(&sqil), PIDAIL_OK);
    sqil.off_policy.schedule.total_steps = 2000;
    sqil.off_policy.optimizer.learning_rate = 1e30;
    CHECK_STATUS(pidail_sqil_train(env, demos, &sqil, &out), PIDAIL_ENUMERIC);
    CHECK_MESSAGE_HAS("the loss became");
    CHECK(out == SENTINEL(pidail_policy));

    REQUIRE_STATUS(PIDAIL_DQFD_DEF_INIT(&dqfd), PIDAIL_OK);
    dqfd.off_policy.schedule.total_steps = 2000;
    dqfd.pretrain_steps = 200;
    dqfd.off_policy.optimizer.learning_rate = 1e30;
    CHECK_STATUS(pidail_dqfd_train(env, demos, &dqfd, &out), PIDAIL_ENUMERIC);
    dqfd.per_alpha = 0.0;
    CHECK_STATUS(pidail_dqfd_train(env, demos, &dqfd, &out), PIDAIL_ENUMERIC);
    CHECK_MESSAGE_HAS("diverged");
    CHECK(out == SENTINEL(pidail_policy));

    REQUIRE_STATUS(PIDAIL_BC_DEF_INIT(&bc), PIDAIL_OK);
    bc.epochs = 3;
    bc.optimizer.learning_rate = 3e38; /* weights overflow to inf after two steps */
    CHECK_STATUS(pidail_bc_train(demos, &bc, &out), PIDAIL_ENUMERIC);
    CHECK(out == SENTINEL(pidail_policy));

    pidail_dataset_free(demos);
    pidail_policy_free(expert);
    pidail_env_free(env);
}

int main(void) {
    RUN(test_clone_cartpole);
    RUN(test_divergence_is_numeric);
    RUN(test_bad_defs);
    RUN(test_policy_files);
    RUN(test_tabular);
    RUN(test_value_learners);
    RUN(test_value_learners_elsewhere);
    return check_summary();
}
