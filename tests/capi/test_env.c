/* Environments from C: CartPole through pidail_env_*, its Gymnasium reset,
 * order enforcing and bad inputs; a host-defined environment through
 * callbacks (errors propagate, destroy runs once); vector environments equal
 * to stepping copies one by one, with autoreset. Public headers only. */
#include <math.h>
#include <pidail/pidail.h>
#include <stdint.h>
#include <string.h>

#include "check.h"

static pidail_step_result result_init(void) {
    pidail_step_result r;
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    return r;
}

static void test_cartpole_basics(void) {
    pidail_env* env = NULL;
    pidail_space s;
    float obs[4];
    pidail_step_result r = result_init();
    int steps = 0;
    double total = 0.0;
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &env), PIDAIL_OK);
    memset(&s, 0, sizeof s);
    s.struct_size = sizeof s;
    REQUIRE_STATUS(pidail_env_observation_space(env, &s), PIDAIL_OK);
    CHECK(s.kind == PIDAIL_SPACE_BOX && s.dim == 4 && s.low != NULL && s.high != NULL);
    CHECK(s.high[0] == 4.8f && isinf(s.high[1]) && s.low[2] == -s.high[2]);
    REQUIRE_STATUS(pidail_env_action_space(env, &s), PIDAIL_OK);
    CHECK(s.kind == PIDAIL_SPACE_DISCRETE && s.n == 2 && s.dim == 1 && s.low == NULL);

    CHECK_STATUS(pidail_env_step_discrete(env, 0, obs, 4, &r), PIDAIL_ESTATE);
    CHECK_MESSAGE_HAS("never reset");
    /* Gymnasium's reset(seed=0) observation (the golden recording). */
    REQUIRE_STATUS(pidail_env_reset(env, 0, obs, 4), PIDAIL_OK);
    CHECK(obs[0] == 0.013696168549358845f && obs[1] == -0.023021329194307327f);
    CHECK(obs[2] == -0.04590264707803726f && obs[3] == -0.04834723472595215f);
    while (!r.terminated && !r.truncated) {
        REQUIRE_STATUS(pidail_env_step_discrete(env, steps % 2, obs, 4, &r), PIDAIL_OK);
        total += r.reward;
        ++steps;
    }
    CHECK(steps < 500 && total == (double)steps);
    CHECK_STATUS(pidail_env_step_discrete(env, 0, obs, 4, &r), PIDAIL_ESTATE);
    CHECK_MESSAGE_HAS("reset the environment before stepping");

    REQUIRE_STATUS(pidail_env_reset(env, PIDAIL_SEED_NONE, obs, 4), PIDAIL_OK);
    CHECK_STATUS(pidail_env_step_discrete(env, 2, obs, 4, &r), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("action is 2");
    {
        const float half = 0.5f, one = 1.0f;
        CHECK_STATUS(pidail_env_step(env, &half, 1, obs, 4, &r), PIDAIL_EINVAL);
        CHECK_STATUS(pidail_env_step(env, &one, 1, obs, 4, &r), PIDAIL_OK);
        CHECK_STATUS(pidail_env_step(env, &one, 1, obs, 3, &r), PIDAIL_ESHAPE);
        CHECK_MESSAGE_HAS("capacity is 3");
        CHECK_STATUS(pidail_env_step(env, NULL, 1, obs, 4, &r), PIDAIL_EINVAL);
    }
    r.struct_size = 4;
    CHECK_STATUS(pidail_env_step_discrete(env, 0, obs, 4, &r), PIDAIL_EDEF);
    CHECK_STATUS(pidail_env_reset(env, 0, obs, 2), PIDAIL_ESHAPE);
    pidail_env_free(env);
    pidail_env_free(NULL);
}

static void test_make_errors(void) {
    pidail_env* env = SENTINEL(pidail_env);
    CHECK_STATUS(pidail_env_make("NoSuchEnv-v0", NULL, &env), PIDAIL_ENOTFOUND);
    CHECK_MESSAGE_HAS("CartPole-v1");
    CHECK_STATUS(pidail_env_make("CartPole-v1", "wind=1", &env), PIDAIL_ENOTFOUND);
    CHECK_MESSAGE_HAS("sutton_barto_reward, max_episode_steps");
    CHECK_STATUS(pidail_env_make("CartPole-v1", "max_episode_steps=abc", &env), PIDAIL_EINVAL);
    CHECK_STATUS(pidail_env_make(NULL, NULL, &env), PIDAIL_EINVAL);
    CHECK(env == SENTINEL(pidail_env));
}

static void test_state_round_trip(void) {
    pidail_env* env = NULL;
    float obs[4], again[4];
    double state[16];
    size_t len = 0;
    pidail_step_result r = result_init();
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_reset(env, 9, obs, 4), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_get_state(env, NULL, 0, &len), PIDAIL_OK);
    CHECK(len == 6);
    CHECK_STATUS(pidail_env_get_state(env, state, 3, &len), PIDAIL_ESHAPE);
    REQUIRE_STATUS(pidail_env_get_state(env, state, 16, &len), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_step_discrete(env, 1, obs, 4, &r), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_set_state(env, state, len), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_step_discrete(env, 1, again, 4, &r), PIDAIL_OK);
    CHECK(memcmp(obs, again, sizeof obs) == 0);
    state[3] = NAN;
    CHECK_STATUS(pidail_env_set_state(env, state, len), PIDAIL_EINVAL);
    CHECK_STATUS(pidail_env_set_state(env, state, 5), PIDAIL_ESHAPE);
    pidail_env_free(env);
}

/* A host-defined environment: a walker on a line, actions 0 (left) and 1
   (right), reward -|x|, terminated at |x| >= 3, and a failure on demand. */
typedef struct walker {
    float x;
    int fail_next_step;
    int destroyed;
    uint64_t last_seed;
} walker;

static pidail_status walker_reset(void* user_data, uint64_t seed, float* obs_out) {
    walker* w = (walker*)user_data;
    w->last_seed = seed;
    w->x = 0.0f;
    obs_out[0] = w->x;
    return PIDAIL_OK;
}

static pidail_status walker_step(void* user_data, const float* action, float* obs_out, pidail_step_result* out) {
    walker* w = (walker*)user_data;
    if (w->fail_next_step != 0) return (pidail_status)w->fail_next_step; /* the status to fail with */
    w->x += action[0] == 1.0f ? 1.0f : -1.0f;
    obs_out[0] = w->x;
    out->reward = -fabs((double)w->x);
    out->terminated = fabsf(w->x) >= 3.0f;
    out->truncated = false;
    return PIDAIL_OK;
}

static void walker_destroy(void* user_data) {
    ((walker*)user_data)->destroyed += 1;
}

static void test_custom_env(void) {
    static const float low[1] = {-10.0f}, high[1] = {10.0f};
    walker w = {0.0f, 0, 0, 0};
    pidail_env_callbacks cb;
    pidail_env* env = SENTINEL(pidail_env);
    pidail_step_result r = result_init();
    float obs[1];
    size_t len = 0;
    int t;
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
    cb.max_episode_steps = 4;
    cb.reset = walker_reset;
    cb.step = walker_step;
    cb.destroy = walker_destroy;
    cb.user_data = &w;

    cb.step = NULL;
    CHECK_STATUS(pidail_env_create_custom(&cb, &env), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("callbacks->step is NULL");
    cb.step = walker_step;
    cb.observation_space.dim = 0;
    CHECK_STATUS(pidail_env_create_custom(&cb, &env), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("callbacks->observation_space.dim is 0");
    cb.observation_space.dim = 1;
    CHECK(env == SENTINEL(pidail_env) && w.destroyed == 0);

    REQUIRE_STATUS(pidail_env_create_custom(&cb, &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_reset(env, 77, obs, 1), PIDAIL_OK);
    CHECK(w.last_seed == 77 && obs[0] == 0.0f);
    /* Right three times: x = 3 terminates at the third step, within the limit of 4. */
    for (t = 0; t < 3; ++t) REQUIRE_STATUS(pidail_env_step_discrete(env, 1, obs, 1, &r), PIDAIL_OK);
    CHECK(r.terminated && !r.truncated && obs[0] == 3.0f && r.reward == -3.0);
    /* Alternating never terminates: the limit truncates at step 4. */
    REQUIRE_STATUS(pidail_env_reset(env, PIDAIL_SEED_NONE, obs, 1), PIDAIL_OK);
    for (t = 0; t < 4; ++t) REQUIRE_STATUS(pidail_env_step_discrete(env, t % 2, obs, 1, &r), PIDAIL_OK);
    CHECK(r.truncated && !r.terminated);
    /* A callback's error comes back with its status and ends the episode. */
    REQUIRE_STATUS(pidail_env_reset(env, 1, obs, 1), PIDAIL_OK);
    w.fail_next_step = PIDAIL_EIO;
    CHECK_STATUS(pidail_env_step_discrete(env, 0, obs, 1, &r), PIDAIL_EIO);
    CHECK_MESSAGE_HAS("step callback returned -7");
    w.fail_next_step = 0;
    CHECK_STATUS(pidail_env_step_discrete(env, 0, obs, 1, &r), PIDAIL_ESTATE);
    /* A generic or foreign failure is the host's own PIDAIL_ERROR, not a pidail bug (EINTERNAL). */
    REQUIRE_STATUS(pidail_env_reset(env, 1, obs, 1), PIDAIL_OK);
    w.fail_next_step = PIDAIL_ERROR;
    CHECK_STATUS(pidail_env_step_discrete(env, 0, obs, 1, &r), PIDAIL_ERROR);
    REQUIRE_STATUS(pidail_env_reset(env, 1, obs, 1), PIDAIL_OK);
    w.fail_next_step = 42;
    CHECK_STATUS(pidail_env_step_discrete(env, 0, obs, 1, &r), PIDAIL_ERROR);
    CHECK_MESSAGE_HAS("step callback returned 42");
    w.fail_next_step = 0;
    CHECK_STATUS(pidail_env_get_state(env, NULL, 0, &len), PIDAIL_EUNSUPPORTED);
    {
        uint8_t rgb[12];
        REQUIRE_STATUS(pidail_env_reset(env, 1, obs, 1), PIDAIL_OK);
        CHECK_STATUS(pidail_env_render(env, rgb, sizeof rgb, 2, 2), PIDAIL_EUNSUPPORTED);
    }
    pidail_env_free(env);
    CHECK(w.destroyed == 1);
}

static void test_vector_env_matches_single_envs(void) {
    enum { N = 5, STEPS = 120 };
    pidail_vec_env* v = NULL;
    pidail_env* single[N];
    float vobs[N * 4], sobs[N][4], actions[N];
    double rewards[N];
    uint8_t term[N], trunc[N], ended[N];
    int i, t, mismatches = 0, resets = 0;
    REQUIRE_STATUS(pidail_vec_env_make("CartPole-v1", NULL, N, 2, &v), PIDAIL_OK);
    CHECK(pidail_vec_env_size(v) == N);
    {
        /* The copies' spaces, as a single CartPole's. */
        pidail_space s;
        s.struct_size = sizeof s;
        REQUIRE_STATUS(pidail_vec_env_observation_space(v, &s), PIDAIL_OK);
        CHECK(s.kind == PIDAIL_SPACE_BOX && s.dim == 4 && s.low != NULL && s.high[0] == 4.8f);
        REQUIRE_STATUS(pidail_vec_env_action_space(v, &s), PIDAIL_OK);
        CHECK(s.kind == PIDAIL_SPACE_DISCRETE && s.n == 2 && s.low == NULL);
        CHECK_STATUS(pidail_vec_env_action_space(NULL, &s), PIDAIL_EINVAL);
        CHECK_MESSAGE_HAS("v is NULL");
        s.struct_size = 3;
        CHECK_STATUS(pidail_vec_env_observation_space(v, &s), PIDAIL_EDEF);
    }
    CHECK_STATUS(pidail_vec_env_step(v, actions, N, vobs, N * 4, rewards, term, trunc, N), PIDAIL_ESTATE);
    REQUIRE_STATUS(pidail_vec_env_reset(v, 100, vobs, N * 4), PIDAIL_OK);
    for (i = 0; i < N; ++i) {
        REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &single[i]), PIDAIL_OK);
        REQUIRE_STATUS(pidail_env_reset(single[i], 100 + (uint64_t)i, sobs[i], 4), PIDAIL_OK);
        mismatches += memcmp(sobs[i], vobs + 4 * i, sizeof sobs[i]) != 0;
        ended[i] = 0;
    }
    for (t = 0; t < STEPS; ++t) {
        for (i = 0; i < N; ++i) actions[i] = (float)((t * 3 + i) % 2);
        REQUIRE_STATUS(pidail_vec_env_step(v, actions, N, vobs, N * 4, rewards, term, trunc, N), PIDAIL_OK);
        for (i = 0; i < N; ++i) {
            if (ended[i]) { /* next-step autoreset */
                REQUIRE_STATUS(pidail_env_reset(single[i], PIDAIL_SEED_NONE, sobs[i], 4), PIDAIL_OK);
                mismatches += rewards[i] != 0.0 || term[i] || trunc[i];
                ended[i] = 0;
                ++resets;
            } else {
                pidail_step_result r = result_init();
                REQUIRE_STATUS(pidail_env_step(single[i], &actions[i], 1, sobs[i], 4, &r), PIDAIL_OK);
                mismatches +=
                    r.reward != rewards[i] || r.terminated != (term[i] != 0) || r.truncated != (trunc[i] != 0);
                ended[i] = (uint8_t)(r.terminated || r.truncated);
            }
            mismatches += memcmp(sobs[i], vobs + 4 * i, sizeof sobs[i]) != 0;
        }
    }
    CHECK(mismatches == 0);
    CHECK(resets > 0);
    /* A bad action anywhere changes nothing. */
    actions[3] = 7.0f;
    CHECK_STATUS(pidail_vec_env_step(v, actions, N, vobs, N * 4, rewards, term, trunc, N), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("actions[3 ..]");
    CHECK_STATUS(pidail_vec_env_step(v, actions, N - 1, vobs, N * 4, rewards, term, trunc, N), PIDAIL_ESHAPE);
    CHECK_STATUS(pidail_vec_env_step(v, actions, N, vobs, N * 4 - 1, rewards, term, trunc, N), PIDAIL_ESHAPE);
    CHECK_STATUS(pidail_vec_env_step(v, actions, N, vobs, N * 4, rewards, term, trunc, N + 1), PIDAIL_ESHAPE);
    for (i = 0; i < N; ++i) pidail_env_free(single[i]);
    pidail_vec_env_free(v);
    /* Copy seeds seed + i must not wrap into PIDAIL_SEED_NONE. */
    REQUIRE_STATUS(pidail_vec_env_make("CartPole-v1", NULL, N, 1, &v), PIDAIL_OK);
    CHECK_STATUS(pidail_vec_env_reset(v, UINT64_MAX - 2, vobs, N * 4), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("must stay below PIDAIL_SEED_NONE");
    CHECK_STATUS(pidail_vec_env_reset(v, PIDAIL_SEED_NONE, vobs, N * 4), PIDAIL_OK);
    pidail_vec_env_free(v);
    CHECK_STATUS(pidail_vec_env_make("CartPole-v1", NULL, 0, 1, &v), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("n is 0");
    pidail_vec_env_free(NULL);
}

static void test_render(void) {
    static uint8_t rgb[600 * 400 * 3];
    pidail_env* env = NULL;
    float obs[8];
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &env), PIDAIL_OK);
    CHECK_STATUS(pidail_env_render(env, rgb, sizeof rgb, 600, 400), PIDAIL_ESTATE);
    REQUIRE_STATUS(pidail_env_reset(env, 0, obs, 4), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_render(env, rgb, sizeof rgb, 600, 400), PIDAIL_OK);
    /* White background; the black cart, its top 100 px above the bottom edge. */
    CHECK(rgb[0] == 255 && rgb[1] == 255 && rgb[2] == 255);
    {
        const size_t at = ((size_t)305 * 600 + 280) * 3;
        CHECK(rgb[at] == 0 && rgb[at + 1] == 0 && rgb[at + 2] == 0);
    }
    CHECK_STATUS(pidail_env_render(env, rgb, 600 * 400 * 3 - 1, 600, 400), PIDAIL_ESHAPE);
    CHECK_MESSAGE_HAS("capacity is 719999");
    CHECK_STATUS(pidail_env_render(env, rgb, sizeof rgb, 0, 400), PIDAIL_EINVAL);
    CHECK_STATUS(pidail_env_render(env, rgb, sizeof rgb, 9000, 10), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("each must be 1 .. 8192");
    /* A refused size is refused as such, before the buffer is judged. */
    CHECK_STATUS(pidail_env_render(env, rgb, 3, 9000, 9000), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("each must be 1 .. 8192");
    REQUIRE_STATUS(pidail_env_render(env, rgb, sizeof rgb, 60, 40), PIDAIL_OK);
    pidail_env_free(env);

    REQUIRE_STATUS(pidail_env_make("LunarLander-v3", NULL, &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_reset(env, 1, obs, 8), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_render(env, rgb, sizeof rgb, 600, 400), PIDAIL_OK);
    /* Black sky at the top, white ground at the bottom. */
    CHECK(rgb[(5 * 600 + 5) * 3] == 0 && rgb[(5 * 600 + 5) * 3 + 1] == 0);
    CHECK(rgb[(395 * 600 + 5) * 3] == 255 && rgb[(395 * 600 + 5) * 3 + 2] == 255);
    pidail_env_free(env);
}

int main(void) {
    RUN(test_cartpole_basics);
    RUN(test_make_errors);
    RUN(test_state_round_trip);
    RUN(test_custom_env);
    RUN(test_vector_env_matches_single_envs);
    RUN(test_render);
    return check_summary();
}
