// Continuous SQIL: batches are the demonstrations (reward 1, actions mapped
// onto SAC's squashed range) and the agent's own transitions (reward 0);
// the env's rewards never reach the critics, so an env paying other rewards
// trains the very same weights; it imitates a SAC expert on Pendulum-v1;
// and bad demonstrations and options are refused by name.
#include "learn/sac/sqil_sac.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "demo/collect.hpp"
#include "env/registry.hpp"
#include "learn/evaluate.hpp"

extern "C" void openblas_set_num_threads(int) __attribute__((weak));

namespace pidail {
namespace {

void one_blas_thread() {
    if (openblas_set_num_threads != nullptr) openblas_set_num_threads(1);
}

// Pendulum-v1 paying rewards that are neither its own nor an affine map
// with positive slope of them: SQIL must not notice.
class OtherRewards final : public Env {
public:
    OtherRewards() : Env(Space::box({-1, -1, -8}, {1, 1, 8}), Space::box({-2}, {2}), 200) {
        inner_ = make_env("Pendulum-v1", nullptr);
    }
    bool has_state() const override { return false; }

protected:
    void reset_model(uint64_t seed, float* obs) override { inner_->reset(seed, obs); }
    StepResult step_model(const float* a, int32_t, float* obs) override {
        StepResult r = inner_->step(a, 1, obs);
        r.reward = -7.0 * r.reward + 3.0;
        r.truncated = false;  // the outer env's own time limit truncates
        return r;
    }
    size_t model_state_size() const override { return 0; }
    void model_state(double*) const override {}
    void set_model_state(const double*, size_t, int64_t, bool) override {}

private:
    std::unique_ptr<Env> inner_;
};

// A dataset of one episode of Pendulum-shaped transitions.
Dataset one_episode(const std::vector<float>& obs, const std::vector<float>& actions, bool terminated) {
    DatasetShape shape;
    shape.obs_dim = 3;
    shape.kind = ActionKind::continuous;
    shape.action_dim = 1;
    Dataset d(shape);
    if (actions.empty()) return d;
    const std::vector<float> rewards(actions.size(), -1.0f);
    EpisodeInput e;
    e.steps = static_cast<int64_t>(actions.size());
    e.obs = obs.data();
    e.continuous_actions = actions.data();
    e.rewards = rewards.data();
    e.terminated = terminated;
    d.add_episode(e);
    return d;
}

// `episodes` demonstrations of a small SAC expert on Pendulum-v1 (as
// sac_test's learning test), trained once for the whole test program.
Dataset pendulum_demos(int32_t episodes) {
    static const std::unique_ptr<MlpPolicy> expert = [] {
        const std::unique_ptr<Env> env = make_env("Pendulum-v1", nullptr);
        SacOptions o;
        o.hidden = {64, 64};
        o.total_steps = 8000;
        o.learning_rate = 1e-3;
        o.seed = 1;
        return train_sac(*env, o).policy;
    }();
    const std::unique_ptr<Env> env = make_env("Pendulum-v1", nullptr);
    return collect(*env, *expert, NoiseOptions{}, episodes, 500, 0, Progress(), "noise");
}

SqilSacOptions small_options() {
    SqilSacOptions o;
    o.hidden = {64, 64};
    o.total_steps = 8000;
    o.learning_rate = 1e-3;
    o.seed = 2;
    return o;
}

TEST(SqilSac, DemonstrationsAreRewardedOneAndMappedOntoTheSquashedRange) {
    const std::unique_ptr<Env> env = make_env("Pendulum-v1", nullptr);
    const std::vector<float> obs = {1, 0, 0, 0.9f, 0.1f, 0.5f, 0.8f, 0.2f, 1.0f};
    const Dataset demos = one_episode(obs, {-2.0f, 1.0f}, true);
    const ContinuousReplay r = sqil_demo_replay(*env, demos);
    ASSERT_EQ(r.size(), 2);
    EXPECT_FLOAT_EQ(r.action(0)[0], -1.0f);  // the low bound
    EXPECT_FLOAT_EQ(r.action(1)[0], 0.5f);   // 1 on [-2, 2]
    EXPECT_EQ(r.reward(0), 1.0f);
    EXPECT_FALSE(r.terminated(0));
    EXPECT_TRUE(r.terminated(1));
    EXPECT_FLOAT_EQ(r.next_obs(0)[2], 0.5f);

    ContinuousReplay agent(3, 1, 10);
    const float a[1] = {0.25f};
    for (int i = 0; i < 4; ++i) agent.add(obs.data(), a, -5.0f, obs.data() + 3, false);
    SqilBatches batches(r, agent, 0.25);
    Rng rng(7, 0);
    SacBatch b;
    batches.sample(rng, 8, b);
    ASSERT_EQ(b.size(), 8);
    for (int j = 0; j < 8; ++j) {
        // round(8 * 0.25) = 2 from the demonstrations, 6 agent transitions at reward 0.
        EXPECT_EQ(b.rewards(j), j < 2 ? 1.0f : 0.0f) << j;
        if (j >= 2) {
            EXPECT_FLOAT_EQ(b.actions(0, j), 0.25f);
        }
    }
    // Extreme shares still take one sample from each side.
    SqilBatches almost_all(r, agent, 0.999);
    almost_all.sample(rng, 4, b);
    EXPECT_EQ(b.rewards(3), 0.0f);
    EXPECT_EQ(b.rewards(2), 1.0f);
}

TEST(SqilSac, TheEnvsRewardsNeverReachTheCritics) {
    one_blas_thread();
    const Dataset demos = pendulum_demos(2);
    SqilSacOptions o = small_options();
    o.total_steps = 600;
    o.learning_starts = 200;
    const std::unique_ptr<Env> own = make_env("Pendulum-v1", nullptr);
    OtherRewards other;
    const SacResult a = train_sqil_sac(*own, demos, o);
    const SacResult b = train_sqil_sac(other, demos, o);
    EXPECT_GT(a.updates, 0);
    EXPECT_EQ(a.policy->network().parameters(), b.policy->network().parameters());
    // And the demonstrations do: without them the weights differ.
    std::vector<uint8_t> keep(static_cast<size_t>(demos.size()), 0);
    for (size_t i = 0; i < 10; ++i) keep[i] = 1;
    const Dataset fewer = demos.select(keep.data(), keep.size());
    const SacResult c = train_sqil_sac(*own, fewer, o);
    EXPECT_NE(a.policy->network().parameters(), c.policy->network().parameters());
}

TEST(SqilSac, ImitatesASacExpertOnPendulum) {
    one_blas_thread();
    const Dataset demos = pendulum_demos(10);
    const std::unique_ptr<Env> env = make_env("Pendulum-v1", nullptr);
    const std::unique_ptr<Env> eval = make_env("Pendulum-v1", nullptr);
    const SacResult r = train_sqil_sac(*env, demos, small_options());
    const EvalResult e = evaluate(*r.policy, *eval, 20, 1000);
    std::printf("continuous SQIL on Pendulum-v1 from 10 SAC episodes, 8,000 steps: %.1f +- %.1f (random about -1200)\n",
                e.mean_return, e.stderr_return);
    EXPECT_GT(e.mean_return, -600.0);
}

TEST(SqilSac, BadDemonstrationsAndOptionsAreRefusedByName) {
    const std::unique_ptr<Env> env = make_env("Pendulum-v1", nullptr);
    const std::vector<float> obs = {1, 0, 0, 0.9f, 0.1f, 0.5f};
    const Dataset outside = one_episode(obs, {2.5f}, false);
    SqilSacOptions o = small_options();
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "demos action [0][0] is 2.5, outside the env's bounds [-2, 2]",
                        train_sqil_sac(*env, outside, o));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "demos is empty",
                        train_sqil_sac(*env, one_episode(obs, {}, false), o));
    const Dataset fine = one_episode(obs, {0.5f}, false);
    const std::unique_ptr<Env> cartpole = make_env("CartPole-v1", nullptr);
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "the env's actions are Discrete(2); SQIL with SAC needs box actions",
                        train_sqil_sac(*cartpole, fine, o));
    const std::unique_ptr<Env> lander = make_env("LunarLander-v3", "continuous=1");
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "do not match the env's (8, Box(2))", train_sqil_sac(*lander, fine, o));
    o.demo_fraction = 1.0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def.demo_fraction is 1; expected strictly between 0 and 1",
                        train_sqil_sac(*env, fine, o, "def"));
    o.demo_fraction = 0.5;
    o.batch_size = 1;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "def.sac.off_policy.replay.batch_size is 1",
                        train_sqil_sac(*env, fine, o, "def"));
}

}  // namespace
}  // namespace pidail
