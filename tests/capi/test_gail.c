/* GAIL from C: the def's defaults and presets, CartPole learnt on a vector
 * env from the built-in expert's demonstrations (a short budget) with the
 * progress metrics, a host-defined env with continuous actions and
 * hand-made demonstrations, cancel, and bad options and demonstrations.
 * Public headers only. */
#include <math.h>
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

typedef struct seen {
    int calls;
    int with_eval;
    int64_t last_done;
    double last_disc_loss, last_gen_reward;
    int cancel_at_call; /* 0: never */
} seen;

static int watch(const pidail_progress* p, void* user_data) {
    seen* s = (seen*)user_data;
    ++s->calls;
    s->last_done = p->done;
    if (strcmp(p->stage, "gail") != 0 || p->n_metrics < 10 || strcmp(p->metric_names[0], "disc_loss") != 0 ||
        strcmp(p->metric_names[4], "gen_reward") != 0) {
        return 1;
    }
    s->last_disc_loss = p->metric_values[0];
    s->last_gen_reward = p->metric_values[4];
    if (p->n_metrics == 11 && strcmp(p->metric_names[10], "eval_return") == 0) ++s->with_eval;
    return s->cancel_at_call != 0 && s->calls >= s->cancel_at_call;
}

static void test_defaults_and_presets(void) {
    pidail_gail_def def;
    REQUIRE_STATUS(PIDAIL_GAIL_DEF_INIT(&def), PIDAIL_OK);
    CHECK(def.struct_size == sizeof def && def.ppo.struct_size == sizeof def.ppo);
    CHECK(def.ppo.n_steps == 2048 && def.ppo.batch_size == 64 && def.ppo.optimizer.learning_rate == 3e-4);
    CHECK(def.reward_net.network.n_hidden == 2 && def.reward_net.network.hidden[0] == 32 &&
          def.reward_net.network.activation == PIDAIL_ACTIVATION_RELU);
    CHECK(!def.reward_net.use_next_obs && !def.reward_net.use_done && !def.reward_net.normalize_input);
    CHECK(def.disc_learning_rate == 1e-3 && def.disc_max_grad_norm == 0.0);
    CHECK(def.demo_batch_size == 1024 && def.n_disc_updates_per_round == 2 && def.gen_replay_buffer_capacity == 0);
    CHECK(def.ppo.eval.env == NULL && def.ppo.progress == NULL);

    REQUIRE_STATUS(PIDAIL_GAIL_DEF_PRESET(&def, "docs_cartpole"), PIDAIL_OK);
    CHECK(def.ppo.batch_size == 64 && def.ppo.ent_coef == 0.0 && def.ppo.optimizer.learning_rate == 4e-4);
    CHECK(def.ppo.gamma == 0.95 && def.ppo.n_epochs == 5 && def.ppo.n_steps == 2048);
    CHECK(def.reward_net.normalize_input && def.demo_batch_size == 1024);
    CHECK(def.gen_replay_buffer_capacity == 512 && def.n_disc_updates_per_round == 8);
    REQUIRE_STATUS(PIDAIL_GAIL_DEF_PRESET(&def, "hopper"), PIDAIL_OK);
    CHECK(def.demo_batch_size == 128 && def.gen_replay_buffer_capacity == 4096 && def.ppo.n_steps == 512);
    CHECK(def.ppo.policy_network.activation == PIDAIL_ACTIVATION_RELU && def.ppo.normalize_observations);
    CHECK(def.ppo.total_steps == 10000000);
    CHECK_STATUS(PIDAIL_GAIL_DEF_PRESET(&def, "humanoid"), PIDAIL_ENOTFOUND);
    CHECK_MESSAGE_HAS("default, docs_cartpole, hopper, walker2d, halfcheetah, ant");
    CHECK_STATUS(pidail_gail_def_preset(&def, 3, "ant"), PIDAIL_EDEF);
    CHECK_STATUS(pidail_gail_def_preset(&def, sizeof def, NULL), PIDAIL_EINVAL);
    CHECK_STATUS(pidail_gail_def_init(&def, 3), PIDAIL_EDEF);
}

static pidail_dataset* cartpole_demos(int32_t episodes) {
    pidail_env* env = NULL;
    pidail_policy* expert = NULL;
    pidail_dataset* demos = NULL;
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_expert_make("CartPole-v1", NULL, &expert), PIDAIL_OK);
    REQUIRE_STATUS(pidail_collect(env, expert, NULL, episodes, 500, 0, &demos), PIDAIL_OK);
    pidail_policy_free(expert);
    pidail_env_free(env);
    return demos;
}

static void test_cartpole_vec(void) {
    pidail_dataset* demos = cartpole_demos(10);
    pidail_vec_env* vec = NULL;
    pidail_env* eval_env = NULL;
    pidail_policy* p = NULL;
    pidail_gail_def def;
    pidail_eval_result r;
    seen s;

    REQUIRE_STATUS(pidail_vec_env_make("CartPole-v1", NULL, 8, 2, &vec), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &eval_env), PIDAIL_OK);
    REQUIRE_STATUS(PIDAIL_GAIL_DEF_INIT(&def), PIDAIL_OK);
    /* rl-baselines3-zoo's PPO settings for CartPole as the generator. */
    def.ppo.total_steps = 40000;
    def.ppo.n_steps = 32;
    def.ppo.batch_size = 256;
    def.ppo.gae_lambda = 0.8;
    def.ppo.gamma = 0.98;
    def.ppo.n_epochs = 20;
    def.ppo.optimizer.learning_rate = 1e-3;
    def.ppo.learning_rate_schedule = PIDAIL_SCHEDULE_LINEAR;
    def.ppo.clip_range_schedule = PIDAIL_SCHEDULE_LINEAR;
    def.ppo.seed = 2;
    def.ppo.eval.env = eval_env;
    def.ppo.eval.episodes = 3;
    def.ppo.eval.every = 10000;
    def.reward_net.normalize_input = true;
    def.demo_batch_size = 256;
    memset(&s, 0, sizeof s);
    def.ppo.progress = watch;
    def.ppo.user_data = &s;
    REQUIRE_STATUS(pidail_gail_train_vec(vec, demos, &def, &p), PIDAIL_OK);
    CHECK(s.calls == 40000 / 256 + 1 && s.with_eval == 4 && s.last_done == 40000);
    CHECK(isfinite(s.last_disc_loss) && s.last_disc_loss > 0.0 && s.last_gen_reward > 0.0);
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    REQUIRE_STATUS(pidail_evaluate(p, eval_env, 10, 1000, &r), PIDAIL_OK);
    printf("GAIL on CartPole-v1 from C, 10 expert episodes, 8 envs, 40k steps: %.1f\n", r.mean_return);
    CHECK(r.mean_return >= 150.0); /* random play: about 22 */

    /* Cancelled from the callback: no policy. */
    pidail_policy_free(p);
    p = SENTINEL(pidail_policy);
    memset(&s, 0, sizeof s);
    s.cancel_at_call = 2;
    def.ppo.eval.env = NULL;
    CHECK_STATUS(pidail_gail_train_vec(vec, demos, &def, &p), PIDAIL_ECANCELLED);
    CHECK(s.calls == 2 && p == SENTINEL(pidail_policy));

    pidail_vec_env_free(vec);
    pidail_env_free(eval_env);
    pidail_dataset_free(demos);
}

/* A host's one-dimensional target: the action is a push in [-1, 1] and
 * the expert pushes -x; the env's own reward is 0, so only the
 * discriminator's reward can teach the generator. */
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
    (void)action;
    out->reward = 0.0;
    out->terminated = false;
    out->truncated = false;
    t->x = next_x(t);
    obs_out[0] = t->x;
    return PIDAIL_OK;
}

static void test_host_continuous(void) {
    static const float low[1] = {-1.0f};
    static const float high[1] = {1.0f};
    enum { kEpisodes = 50, kSteps = 20 };
    target state;
    pidail_env_callbacks cb;
    pidail_env* host = NULL;
    pidail_dataset* demos = NULL;
    pidail_policy* p = NULL;
    pidail_gail_def def;
    float obs[kSteps + 1];
    float actions[kSteps];
    float rewards[kSteps];
    float act[1];
    double error = 0.0;

    memset(&cb, 0, sizeof cb);
    cb.struct_size = sizeof cb;
    cb.observation_space.struct_size = sizeof cb.observation_space;
    cb.observation_space.kind = PIDAIL_SPACE_BOX;
    cb.observation_space.dim = 1;
    cb.observation_space.low = low;
    cb.observation_space.high = high;
    cb.action_space = cb.observation_space;
    cb.max_episode_steps = kSteps;
    cb.reset = target_reset;
    cb.step = target_step;
    cb.user_data = &state;
    REQUIRE_STATUS(pidail_env_create_custom(&cb, &host), PIDAIL_OK);

    /* The expert's episodes, made by hand: a = -x. */
    REQUIRE_STATUS(pidail_dataset_create(&demos, 1, PIDAIL_ACTION_CONTINUOUS, 1), PIDAIL_OK);
    state.state = 99;
    for (int e = 0; e < kEpisodes; ++e) {
        for (int t = 0; t <= kSteps; ++t) obs[t] = next_x(&state);
        for (int t = 0; t < kSteps; ++t) {
            actions[t] = -obs[t];
            rewards[t] = 0.0f;
        }
        REQUIRE_STATUS(pidail_dataset_add_episode(demos, kSteps, obs, actions, rewards, false, 0, NULL), PIDAIL_OK);
    }

    REQUIRE_STATUS(PIDAIL_GAIL_DEF_INIT(&def), PIDAIL_OK);
    def.ppo.total_steps = 30720;
    def.ppo.n_steps = 512;
    def.ppo.gamma = 0.0;
    def.ppo.optimizer.learning_rate = 3e-3;
    def.ppo.seed = 3;
    def.demo_batch_size = 256;
    def.n_disc_updates_per_round = 4;
    REQUIRE_STATUS(pidail_gail_train(host, demos, &def, &p), PIDAIL_OK);
    for (int i = -2; i <= 2; ++i) {
        obs[0] = 0.4f * (float)i;
        REQUIRE_STATUS(pidail_policy_act(p, obs, 1, act, 1), PIDAIL_OK);
        error += fabs(act[0] + obs[0]);
    }
    printf("GAIL on a host's target from C: mean |a + x| = %.3f (the expert's 0; a = 0 gives 0.48)\n", error / 5.0);
    CHECK(error / 5.0 < 0.25);
    pidail_policy_free(p);
    pidail_dataset_free(demos);
    pidail_env_free(host);
}

static void test_bad_options(void) {
    pidail_dataset* demos = cartpole_demos(1);
    pidail_env* env = NULL;
    pidail_env* lander = NULL;
    pidail_policy* p = SENTINEL(pidail_policy);
    pidail_gail_def def;
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &env), PIDAIL_OK);
    REQUIRE_STATUS(pidail_env_make("LunarLander-v3", NULL, &lander), PIDAIL_OK);
    REQUIRE_STATUS(PIDAIL_GAIL_DEF_INIT(&def), PIDAIL_OK);
    def.ppo.n_steps = 64;
    def.demo_batch_size = 0;
    CHECK_STATUS(pidail_gail_train(env, demos, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.demo_batch_size is 0; expected 1 .. ");
    def.demo_batch_size = 100000;
    CHECK_STATUS(pidail_gail_train(env, demos, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("(the demonstrations hold");
    def.demo_batch_size = 64;
    def.n_disc_updates_per_round = -1;
    CHECK_STATUS(pidail_gail_train(env, demos, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.n_disc_updates_per_round is -1");
    def.n_disc_updates_per_round = 2;
    def.disc_learning_rate = 0.0;
    CHECK_STATUS(pidail_gail_train(env, demos, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.disc_learning_rate is 0");
    def.disc_learning_rate = 1e-3;
    def.reward_net.network.n_hidden = 0;
    CHECK_STATUS(pidail_gail_train(env, demos, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def->reward_net.network.n_hidden is 0");
    def.reward_net.network.n_hidden = 2;
    def.reward_net.network.activation = (pidail_activation)5;
    CHECK_STATUS(pidail_gail_train(env, demos, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def->reward_net.network.activation is 5");
    def.reward_net.network.activation = PIDAIL_ACTIVATION_RELU;
    def.gen_replay_buffer_capacity = -3;
    CHECK_STATUS(pidail_gail_train(env, demos, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.gen_replay_buffer_capacity is -3");
    def.gen_replay_buffer_capacity = 0;
    def.ppo.batch_size = 0;
    CHECK_STATUS(pidail_gail_train(env, demos, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.ppo.batch_size is 0");
    def.ppo.batch_size = 64;
    def.ppo.clip_range_schedule = (pidail_schedule_shape)7;
    CHECK_STATUS(pidail_gail_train(env, demos, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def->ppo.clip_range_schedule is 7");
    def.ppo.clip_range_schedule = PIDAIL_SCHEDULE_CONSTANT;
    def.ppo.eval.env = env;
    CHECK_STATUS(pidail_gail_train(env, demos, &def, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def.ppo.eval.env is the training env");
    def.ppo.eval.env = NULL;
    def.ppo.struct_size = 8;
    CHECK_STATUS(pidail_gail_train(env, demos, &def, &p), PIDAIL_EDEF);
    CHECK_MESSAGE_HAS("def->ppo.struct_size is 8");
    def.ppo.struct_size = sizeof def.ppo;
    /* Demonstrations of another env's spaces. */
    CHECK_STATUS(pidail_gail_train(lander, demos, &def, &p), PIDAIL_ESHAPE);
    CHECK_MESSAGE_HAS("the demonstrations (4 observation values, Discrete(2) actions) do not match");
    def.struct_size = 0;
    CHECK_STATUS(pidail_gail_train(env, demos, &def, &p), PIDAIL_EDEF);
    CHECK_STATUS(pidail_gail_train(env, NULL, NULL, &p), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("demos");
    CHECK_STATUS(pidail_gail_train(NULL, demos, NULL, &p), PIDAIL_EINVAL);
    CHECK_STATUS(pidail_gail_train_vec(NULL, demos, NULL, &p), PIDAIL_EINVAL);
    CHECK_STATUS(pidail_gail_train(env, demos, NULL, NULL), PIDAIL_EINVAL);
    CHECK(p == SENTINEL(pidail_policy));
    pidail_env_free(lander);
    pidail_env_free(env);
    pidail_dataset_free(demos);
}

int main(void) {
    RUN(test_defaults_and_presets);
    RUN(test_cartpole_vec);
    RUN(test_host_continuous);
    RUN(test_bad_options);
    return check_summary();
}
