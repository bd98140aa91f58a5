/* Policies and demonstrations from C: the CartPole expert through the policy
 * API, pidail_collect with and without epsilon noise, and a mismatch between
 * policy and environment. Public headers only. */
#include <math.h>
#include <pidail/pidail.h>
#include <stdint.h>
#include <string.h>

#include "check.h"

static void test_expert_policy(void) {
    pidail_policy* p = NULL;
    pidail_space s;
    float obs[8] = {0.0f, 0.0f, 0.05f, 0.0f, 0.0f, 0.0f, -0.05f, 0.0f};
    float action[2];
    int32_t index = -1;
    pidail_matrix_view batch = {obs, 2, 4, 4, 1};
    REQUIRE_STATUS(pidail_expert_make("CartPole-v1", NULL, &p), PIDAIL_OK);
    CHECK(pidail_policy_observation_dim(p) == 4);
    memset(&s, 0, sizeof s);
    s.struct_size = sizeof s;
    REQUIRE_STATUS(pidail_policy_action_space(p, &s), PIDAIL_OK);
    CHECK(s.kind == PIDAIL_SPACE_DISCRETE && s.n == 2);
    /* The pole leans right: push right (1); leans left: push left (0). */
    REQUIRE_STATUS(pidail_policy_act_discrete(p, obs, 4, &index), PIDAIL_OK);
    CHECK(index == 1);
    REQUIRE_STATUS(pidail_policy_act(p, obs + 4, 4, action, 1), PIDAIL_OK);
    CHECK(action[0] == 0.0f);
    REQUIRE_STATUS(pidail_policy_act_batch(p, &batch, action, 2), PIDAIL_OK);
    CHECK(action[0] == 1.0f && action[1] == 0.0f);
    CHECK_STATUS(pidail_policy_act_batch(p, &batch, action, 1), PIDAIL_ESHAPE);
    CHECK_STATUS(pidail_policy_act(p, obs, 3, action, 1), PIDAIL_ESHAPE);
    CHECK_MESSAGE_HAS("obs_len is 3");
    CHECK_STATUS(pidail_policy_act(p, obs, 4, action, 0), PIDAIL_ESHAPE);
    obs[1] = NAN;
    CHECK_STATUS(pidail_policy_act(p, obs, 4, action, 1), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("obs[1] is nan");
    obs[1] = 0.0f;
    CHECK_STATUS(pidail_expert_make("Hopper-v9", NULL, &p), PIDAIL_ENOTFOUND);
    pidail_policy_free(p);
    pidail_policy_free(NULL);
    CHECK(pidail_policy_observation_dim(NULL) == 0);
}

static void test_collect_and_prune(void) {
    pidail_env* env = NULL;
    pidail_policy* expert = NULL;
    pidail_dataset* ds = NULL;
    pidail_dataset* pruned = NULL;
    pidail_prune_report* report = NULL;
    pidail_noise_def noise;
    pidail_prune_def prune;
    pidail_prune_quality q;
    pidail_dataset_view v;
    int64_t i, deviated = 0;
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", "max_episode_steps=200", &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_expert_make("CartPole-v1", NULL, &expert), PIDAIL_OK);
    REQUIRE_STATUS(PIDAIL_NOISE_DEF_INIT(&noise), PIDAIL_OK);
    CHECK(noise.kind == PIDAIL_NOISE_NONE && noise.epsilon == 0.1);
    noise.kind = PIDAIL_NOISE_EPSILON;
    noise.epsilon = 0.4;
    noise.seed = 3;
    REQUIRE_STATUS(pidail_collect(env, expert, &noise, 10, 100, 2, &ds), PIDAIL_OK);
    memset(&v, 0, sizeof v);
    v.struct_size = sizeof v;
    REQUIRE_STATUS(pidail_dataset_view_get(ds, &v), PIDAIL_OK);
    CHECK(v.episode_count == 10 && v.size > 0 && v.deviated != NULL && v.demonstrator[0] == 2);
    for (i = 0; i < v.size; ++i) deviated += v.deviated[i];
    CHECK(deviated > v.size / 10 && deviated < v.size / 3);

    /* The whole method: cluster, prune by action frequency, score. */
    PIDAIL_PRUNE_DEF_INIT(&prune);
    prune.method = PIDAIL_PRUNE_ACTION_FREQUENCY;
    prune.keep_percent = 0.0;
    REQUIRE_STATUS(pidail_prune_with_kmeans(ds, NULL, &prune, &pruned, &report), PIDAIL_OK);
    memset(&q, 0, sizeof q);
    q.struct_size = sizeof q;
    REQUIRE_STATUS(pidail_prune_report_quality(report, ds, &q), PIDAIL_OK);
    CHECK(q.true_pos > 0);
    CHECK(q.precision > (double)deviated / (double)v.size); /* better than removing at random */
    pidail_prune_report_free(report);
    pidail_dataset_free(pruned);
    pidail_dataset_free(ds);

    noise.kind = (pidail_noise_kind)7;
    ds = SENTINEL(pidail_dataset);
    CHECK_STATUS(pidail_collect(env, expert, &noise, 1, 0, 0, &ds), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("noise->kind is 7");
    CHECK(ds == SENTINEL(pidail_dataset));
    CHECK_STATUS(pidail_collect(env, NULL, NULL, 1, 0, 0, &ds), PIDAIL_EINVAL);
    CHECK_STATUS(pidail_collect(env, expert, NULL, -1, 0, 0, &ds), PIDAIL_EINVAL);
    REQUIRE_STATUS(pidail_collect(env, expert, NULL, 2, 0, 0, &ds), PIDAIL_OK);
    REQUIRE_STATUS(pidail_dataset_view_get(ds, &v), PIDAIL_OK);
    CHECK(v.size == 400); /* the expert balances to the limit of 200 */
    pidail_dataset_free(ds);
    pidail_policy_free(expert);
    pidail_env_free(env);
}

static pidail_status line_reset(void* user_data, uint64_t seed, float* obs_out) {
    (void)user_data;
    (void)seed;
    obs_out[0] = 0.0f;
    return PIDAIL_OK;
}

static pidail_status line_step(void* user_data, const float* action, float* obs_out, pidail_step_result* out) {
    (void)user_data;
    obs_out[0] = action[0];
    out->reward = 0.0;
    out->terminated = false;
    out->truncated = false;
    return PIDAIL_OK;
}

static void test_mismatched_policy(void) {
    static const float low[1] = {-1.0f}, high[1] = {1.0f};
    pidail_env_callbacks cb;
    pidail_env* env = NULL;
    pidail_policy* expert = NULL;
    pidail_dataset* ds = SENTINEL(pidail_dataset);
    memset(&cb, 0, sizeof cb);
    cb.struct_size = sizeof cb;
    cb.observation_space.kind = PIDAIL_SPACE_BOX;
    cb.observation_space.dim = 1;
    cb.observation_space.low = low;
    cb.observation_space.high = high;
    cb.action_space.kind = PIDAIL_SPACE_DISCRETE;
    cb.action_space.n = 2;
    cb.max_episode_steps = 5;
    cb.reset = line_reset;
    cb.step = line_step;
    REQUIRE_STATUS(pidail_env_create_custom(&cb, &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_expert_make("CartPole-v1", NULL, &expert), PIDAIL_OK);
    CHECK_STATUS(pidail_collect(env, expert, NULL, 1, 0, 0, &ds), PIDAIL_ESHAPE);
    CHECK_MESSAGE_HAS("observations of 4 values but the environment's have 1");
    CHECK(ds == SENTINEL(pidail_dataset));
    pidail_policy_free(expert);
    pidail_env_free(env);
}

/* The Gaussian and indecisive models through the C API. */
static void test_noise_models(void) {
    pidail_env* lander = NULL;
    pidail_env* cartpole = NULL;
    pidail_policy* pilot = NULL;
    pidail_policy* expert = NULL;
    pidail_dataset* ds = NULL;
    pidail_dataset_view v;
    pidail_noise_def noise;
    int64_t i;
    int64_t off = 0;
    REQUIRE_STATUS(PIDAIL_NOISE_DEF_INIT(&noise), PIDAIL_OK);
    CHECK(noise.sigma == 0.1 && noise.regions == 20 && noise.region_fraction == 0.5 && noise.region_episodes == 10);
    CHECK(noise.deviation_norm == 0.0);
    REQUIRE_STATUS(pidail_env_make("LunarLander-v3", "continuous=1", &lander), PIDAIL_OK);
    REQUIRE_STATUS(pidail_expert_make("LunarLander-v3", "continuous=1", &pilot), PIDAIL_OK);
    noise.kind = PIDAIL_NOISE_GAUSSIAN;
    noise.sigma = 0.3;
    REQUIRE_STATUS(pidail_collect(lander, pilot, &noise, 2, 0, 1, &ds), PIDAIL_OK);
    memset(&v, 0, sizeof v);
    v.struct_size = sizeof v;
    REQUIRE_STATUS(pidail_dataset_view_get(ds, &v), PIDAIL_OK);
    for (i = 0; i < v.size; ++i) off += v.deviated[i];
    CHECK(off > 0 && off < v.size);
    pidail_dataset_free(ds);

    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &cartpole), PIDAIL_OK);
    REQUIRE_STATUS(pidail_expert_make("CartPole-v1", NULL, &expert), PIDAIL_OK);
    ds = SENTINEL(pidail_dataset);
    CHECK_STATUS(pidail_collect(cartpole, expert, &noise, 1, 0, 0, &ds), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("needs continuous actions");
    CHECK(ds == SENTINEL(pidail_dataset));
    noise.kind = PIDAIL_NOISE_INDECISIVE;
    noise.epsilon = 0.5;
    REQUIRE_STATUS(pidail_collect(cartpole, expert, &noise, 5, 0, 0, &ds), PIDAIL_OK);
    REQUIRE_STATUS(pidail_dataset_view_get(ds, &v), PIDAIL_OK);
    off = 0;
    for (i = 0; i < v.size; ++i) off += v.deviated[i];
    CHECK(off > 0 && off < v.size / 4); /* half the regions, a random action half the time, equal half of that */
    pidail_dataset_free(ds);
    noise.regions = -1;
    ds = SENTINEL(pidail_dataset);
    CHECK_STATUS(pidail_collect(cartpole, expert, &noise, 1, 0, 0, &ds), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("noise.regions is -1");
    CHECK(ds == SENTINEL(pidail_dataset));
    pidail_policy_free(expert);
    pidail_policy_free(pilot);
    pidail_env_free(cartpole);
    pidail_env_free(lander);
}

/* A host's CartPole policy: push toward the side the pole falls to. Counts
   its calls and its destroy. */
typedef struct {
    int calls;
    int destroyed;
    int misbehave; /* 1: an error status, 2: an action out of range */
} host_policy;

static pidail_status host_act(void* user_data, const float* obs, float* action_out) {
    host_policy* h = (host_policy*)user_data;
    ++h->calls;
    if (h->misbehave == 1) return PIDAIL_EINVAL;
    action_out[0] = h->misbehave == 2 ? 2.0f : (obs[2] + 0.5f * obs[3] > 0.0f ? 1.0f : 0.0f);
    return PIDAIL_OK;
}

static void host_destroy(void* user_data) {
    ((host_policy*)user_data)->destroyed += 1;
}

static void test_host_policy(void) {
    host_policy h;
    pidail_policy_callbacks cb;
    pidail_policy* p = NULL;
    pidail_env* env = NULL;
    pidail_dataset* ds = NULL;
    pidail_eval_result r;
    pidail_noise_def noise;
    memset(&h, 0, sizeof h);
    memset(&cb, 0, sizeof cb);
    cb.struct_size = sizeof cb;
    cb.obs_dim = 4;
    cb.action_space.struct_size = sizeof cb.action_space;
    cb.action_space.kind = PIDAIL_SPACE_DISCRETE;
    cb.action_space.n = 2;
    cb.action_space.dim = 1;
    cb.act = host_act;
    cb.destroy = host_destroy;
    cb.user_data = &h;
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_policy_create_custom(&cb, &p), PIDAIL_OK);
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    REQUIRE_STATUS(pidail_evaluate(p, env, 5, 0, &r), PIDAIL_OK);
    CHECK(r.mean_return > 100.0); /* the rule balances for a while; random play lasts about 22 steps */
    REQUIRE_STATUS(PIDAIL_NOISE_DEF_INIT(&noise), PIDAIL_OK);
    noise.kind = PIDAIL_NOISE_EPSILON;
    noise.epsilon = 0.2;
    REQUIRE_STATUS(pidail_collect(env, p, &noise, 3, 0, 7, &ds), PIDAIL_OK);
    CHECK(h.calls > 300);
    CHECK_STATUS(pidail_policy_save(p, "/tmp/pidail-host-policy.npz"), PIDAIL_EUNSUPPORTED);
    CHECK_MESSAGE_HAS("a host's policy lives in the host");
    h.misbehave = 1;
    CHECK_STATUS(pidail_evaluate(p, env, 1, 0, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("the policy's act callback returned");
    h.misbehave = 2;
    CHECK_STATUS(pidail_evaluate(p, env, 1, 0, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("wrote action 2; expected an index 0 .. 1");
    pidail_policy_free(p);
    CHECK(h.destroyed == 1);

    cb.act = NULL;
    p = SENTINEL(pidail_policy);
    CHECK_STATUS(pidail_policy_create_custom(&cb, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("callbacks->act is NULL");
    cb.act = host_act;
    cb.struct_size = 8;
    CHECK_STATUS(pidail_policy_create_custom(&cb, &p), PIDAIL_EDEF);
    CHECK(p == SENTINEL(pidail_policy));
    CHECK(h.destroyed == 1); /* failed creations never call destroy */
    pidail_dataset_free(ds);
    pidail_env_free(env);
}

int main(void) {
    RUN(test_expert_policy);
    RUN(test_collect_and_prune);
    RUN(test_mismatched_policy);
    RUN(test_noise_models);
    RUN(test_host_policy);
    return check_summary();
}
