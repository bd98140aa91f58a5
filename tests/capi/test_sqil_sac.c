/* Continuous SQIL from C: the def's defaults (SAC's, then imitation's
 * half-and-half batches), a short seeded run from a SAC expert's
 * demonstrations that trains the same weights twice, and bad demonstrations,
 * options and defs refused by name with *out untouched. Public headers
 * only, linked against the shared library. */
#include <pidail/pidail.h>
#include <stdio.h>
#include <string.h>

#include "check.h"

static void test_defaults(void) {
    pidail_sqil_sac_def def;
    REQUIRE_STATUS(PIDAIL_SQIL_SAC_DEF_INIT(&def), PIDAIL_OK);
    CHECK(def.struct_size == sizeof def && def.sac.struct_size == sizeof def.sac);
    CHECK(def.demo_fraction == 0.5);
    CHECK(def.sac.off_policy.network.hidden[0] == 256 && def.sac.off_policy.replay.batch_size == 256);
    CHECK(def.sac.learning_starts == 100 && def.sac.learn_ent_coef);
}

/* A quick SAC policy on Pendulum-v1 and `episodes` of its play. */
static pidail_dataset* demonstrations(pidail_env* env, int32_t episodes) {
    pidail_sac_def def;
    pidail_policy* expert = NULL;
    pidail_dataset* demos = NULL;
    REQUIRE_STATUS(PIDAIL_SAC_DEF_INIT(&def), PIDAIL_OK);
    def.off_policy.network.hidden[0] = def.off_policy.network.hidden[1] = 32;
    def.off_policy.schedule.total_steps = 1000;
    REQUIRE_STATUS(pidail_sac_train(env, &def, &expert), PIDAIL_OK);
    REQUIRE_STATUS(pidail_collect(env, expert, NULL, episodes, 7, 0, &demos), PIDAIL_OK);
    pidail_policy_free(expert);
    return demos;
}

static void small(pidail_sqil_sac_def* def) {
    REQUIRE_STATUS(PIDAIL_SQIL_SAC_DEF_INIT(def), PIDAIL_OK);
    def->sac.off_policy.network.hidden[0] = def->sac.off_policy.network.hidden[1] = 32;
    def->sac.off_policy.schedule.total_steps = 800;
    def->sac.learning_starts = 200;
    def->sac.off_policy.seed = 4;
}

static void test_same_seed_same_policy(pidail_env* env, const pidail_dataset* demos) {
    pidail_sqil_sac_def def;
    pidail_policy* a = NULL;
    pidail_policy* b = NULL;
    float obs[3] = {0.6f, 0.8f, -1.5f};
    float x[1] = {0.0f};
    float y[1] = {1.0f};
    small(&def);
    REQUIRE_STATUS(pidail_sqil_sac_train(env, demos, &def, &a), PIDAIL_OK);
    REQUIRE_STATUS(pidail_sqil_sac_train(env, demos, &def, &b), PIDAIL_OK);
    REQUIRE_STATUS(pidail_policy_act(a, obs, 3, x, 1), PIDAIL_OK);
    REQUIRE_STATUS(pidail_policy_act(b, obs, 3, y, 1), PIDAIL_OK);
    CHECK(x[0] == y[0] && x[0] >= -2.0f && x[0] <= 2.0f);
    pidail_policy_free(a);
    pidail_policy_free(b);
}

static void test_refusals(pidail_env* env, const pidail_dataset* demos) {
    pidail_sqil_sac_def def;
    pidail_policy* untouched = (pidail_policy*)&def;
    pidail_policy* out = untouched;
    pidail_env* cartpole = NULL;
    small(&def);
    def.demo_fraction = 0.0;
    CHECK_STATUS(pidail_sqil_sac_train(env, demos, &def, &out), PIDAIL_EINVAL);
    CHECK(strstr(pidail_last_error_message(), "def.demo_fraction is 0") != NULL);
    small(&def);
    def.sac.off_policy.replay.batch_size = 1;
    CHECK_STATUS(pidail_sqil_sac_train(env, demos, &def, &out), PIDAIL_EINVAL);
    CHECK(strstr(pidail_last_error_message(), "def.sac.off_policy.replay.batch_size is 1") != NULL);
    small(&def);
    def.sac.off_policy.network.n_hidden = 0;
    CHECK_STATUS(pidail_sqil_sac_train(env, demos, &def, &out), PIDAIL_EINVAL);
    CHECK(strstr(pidail_last_error_message(), "def.sac.off_policy.network.n_hidden is 0") != NULL);
    small(&def);
    def.sac.struct_size = 8;
    CHECK_STATUS(pidail_sqil_sac_train(env, demos, &def, &out), PIDAIL_EDEF);
    CHECK(strstr(pidail_last_error_message(), "def->sac.struct_size is 8") != NULL);
    small(&def);
    CHECK_STATUS(pidail_sqil_sac_train(env, NULL, &def, &out), PIDAIL_EINVAL);
    CHECK(strstr(pidail_last_error_message(), "demos") != NULL);
    REQUIRE_STATUS(pidail_env_make("CartPole-v1", NULL, &cartpole), PIDAIL_OK);
    CHECK_STATUS(pidail_sqil_sac_train(cartpole, demos, &def, &out), PIDAIL_ESHAPE);
    pidail_env_free(cartpole);
    CHECK(out == untouched);
}

static void test_pendulum(void) {
    pidail_env* env = NULL;
    pidail_dataset* demos = NULL;
    REQUIRE_STATUS(pidail_env_make("Pendulum-v1", NULL, &env), PIDAIL_OK);
    demos = demonstrations(env, 3);
    test_same_seed_same_policy(env, demos);
    test_refusals(env, demos);
    pidail_dataset_free(demos);
    pidail_env_free(env);
}

int main(void) {
    RUN(test_defaults);
    RUN(test_pendulum);
    return check_summary();
}
