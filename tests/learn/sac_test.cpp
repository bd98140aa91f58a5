// SAC end to end: it learns Pendulum-v1 within a small seeded budget; the
// same seed trains the same weights bit for bit, whatever the vector env's
// thread count; environments that end episodes both ways store terminated
// transitions as such and truncated ones as bootstrapping; a plugged batch
// source feeds every update; progress, evaluation and cancel; and bad
// options and spaces are clear errors naming the field and the value.
#include "learn/sac/sac.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "env/registry.hpp"
#include "learn/evaluate.hpp"

// OpenBLAS's thread count, when the BLAS is OpenBLAS (weak: absent otherwise).
extern "C" void openblas_set_num_threads(int) __attribute__((weak));
extern "C" int openblas_get_num_threads() __attribute__((weak));

namespace pidail {
namespace {

// One BLAS thread per test process: ctest runs tests side by side, and on
// this project's 2-core machines OpenBLAS's second thread makes the small
// products of these networks slower, not faster.
void one_blas_thread() {
    if (openblas_set_num_threads != nullptr) openblas_set_num_threads(1);
}

// The budget of the learning test: 2 x 64 networks, 8,000 steps, rl-zoo's
// Pendulum learning rate (1e-3), SB3's defaults otherwise; a random policy
// scores about -1200. About 6 s on one core of a 2-vCPU EPYC VM.
SacOptions pendulum_options() {
    SacOptions o;
    o.hidden = {64, 64};
    o.total_steps = 8000;
    o.learning_rate = 1e-3;
    o.seed = 1;
    return o;
}

TEST(Sac, LearnsPendulumInASmallBudget) {
    one_blas_thread();
    const std::unique_ptr<Env> env = make_env("Pendulum-v1", nullptr);
    const std::unique_ptr<Env> eval = make_env("Pendulum-v1", nullptr);
    const auto start = std::chrono::steady_clock::now();
    const SacResult r = train_sac(*env, pendulum_options());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const EvalResult e = evaluate(*r.policy, *eval, 10, 1000);
    std::printf(
        "SAC on Pendulum-v1, 2 x 64, 8,000 steps: %.1f +- %.1f over 10 episodes (%.1f s, %lld updates, "
        "alpha %.3f; random play about -1200)\n",
        e.mean_return, e.stderr_return, seconds, static_cast<long long>(r.updates), r.final_loss.alpha);
    EXPECT_EQ(r.updates, 8000 - 100);  // one per step after the 100 random ones
    EXPECT_GT(e.mean_return, -400.0);
    EXPECT_LT(r.final_loss.alpha, 0.5);  // the temperature fell from 1 as the policy sharpened
    EXPECT_EQ(r.policy->squash(), ActionSquash::tanh);
}

SacOptions tiny_options() {
    SacOptions o;
    o.hidden = {16, 16};
    o.total_steps = 400;
    o.learning_starts = 50;
    o.batch_size = 32;
    o.seed = 3;
    return o;
}

TEST(Sac, TheSameSeedGivesTheSameWeightsBitForBit) {
    one_blas_thread();
    const std::unique_ptr<Env> env = make_env("Pendulum-v1", nullptr);
    const SacOptions o = tiny_options();
    const SacResult a = train_sac(*env, o);
    const SacResult b = train_sac(*env, o);
    EXPECT_EQ(a.policy->network().parameters(), b.policy->network().parameters());
    EXPECT_EQ(a.final_loss.critic, b.final_loss.critic);
    SacOptions other = o;
    other.seed = 4;
    EXPECT_NE(train_sac(*env, other).policy->network().parameters(), a.policy->network().parameters());
}

std::unique_ptr<VectorEnv> landers(int32_t threads) {
    std::vector<std::unique_ptr<Env>> copies;
    for (int i = 0; i < 3; ++i) copies.push_back(make_env("LunarLander-v3", "continuous=1"));
    return std::make_unique<VectorEnv>(std::move(copies), threads);
}

// The vector env's threads step the copies; nothing the learner draws or
// computes depends on them. (OpenBLAS's own thread count does change the last
// bits of large products, so both runs use the same one: docs/learning.md.)
TEST(Sac, VectorEnvsTrainTheSameWeightsOnOneThreadOrTwo) {
    one_blas_thread();
    SacOptions o = tiny_options();
    o.total_steps = 600;
    const std::unique_ptr<VectorEnv> one = landers(1);
    const std::unique_ptr<VectorEnv> two = landers(2);
    const SacResult a = train_sac(*one, o);
    const SacResult b = train_sac(*two, o);
    EXPECT_EQ(a.policy->network().parameters(), b.policy->network().parameters());
    EXPECT_EQ(a.updates, 600 - 50);
    EXPECT_EQ(a.policy->action_space().dim, 2);
    o.buffer_size = 3;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.off_policy.replay.buffer_size is 3 for 3 copies",
                        train_sac(*one, o));
}

// A corridor on [0, 1]: x moves by a quarter of the action; reaching 1
// terminates (reward 1), 8 steps truncate. The observation is (x, t / 8),
// so a stored transition says how its episode ended.
class Corridor final : public Env {
public:
    explicit Corridor(float bound = 1.0f)
        : Env(Space::box({0.0f, 0.0f}, {1.0f, 1.0f}), Space::box({-bound}, {bound}), 8) {}
    bool has_state() const override { return false; }

protected:
    void reset_model(uint64_t, float* obs) override {
        x_ = 0.5f;
        t_ = 0;
        obs[0] = x_;
        obs[1] = 0.0f;
    }
    StepResult step_model(const float* a, int32_t, float* obs) override {
        x_ = std::min(1.0f, std::max(0.0f, x_ + 0.25f * a[0]));
        ++t_;
        obs[0] = x_;
        obs[1] = static_cast<float>(t_) / 8.0f;
        StepResult r;
        r.terminated = x_ >= 1.0f;
        r.reward = r.terminated ? 1.0 : 0.0;
        return r;
    }
    size_t model_state_size() const override { return 0; }
    void model_state(double*) const override {}
    void set_model_state(const double*, size_t, int64_t, bool) override {}

private:
    float x_ = 0.5f;
    int32_t t_ = 0;
};

TEST(Sac, TerminatedTransitionsStopTheBootstrapAndTruncatedOnesKeepIt) {
    Corridor env;
    SacOptions o = tiny_options();
    o.total_steps = 300;
    o.learning_starts = 300;  // random actions throughout: both endings happen
    ContinuousReplay replay(2, 1, 300);
    UniformReplaySource batches(replay);
    const SacResult r = train_sac_with(&env, nullptr, o, replay, batches, "sac", "options");
    EXPECT_EQ(r.updates, 0);
    ASSERT_EQ(replay.size(), 300);
    int terminated = 0;
    int truncated = 0;
    for (int64_t s = 0; s < replay.size(); ++s) {
        const bool reached = replay.next_obs(s)[0] >= 1.0f;
        EXPECT_EQ(replay.terminated(s), reached) << s;
        EXPECT_EQ(replay.reward(s), reached ? 1.0f : 0.0f);
        EXPECT_GE(replay.action(s)[0], -1.0f);  // stored squashed
        EXPECT_LE(replay.action(s)[0], 1.0f);
        terminated += reached ? 1 : 0;
        truncated += !reached && replay.next_obs(s)[1] == 1.0f ? 1 : 0;
    }
    EXPECT_GT(terminated, 3);
    EXPECT_GT(truncated, 3);  // cut by the time limit: stored as not terminated, so they bootstrap
}

// Actions in the replay are in [-1, 1] whatever the bounds; the env sees
// them on its own bounds.
TEST(Sac, ActionsReachTheEnvOnItsBounds) {
    Corridor wide(4.0f);
    SacOptions o = tiny_options();
    o.total_steps = 100;
    o.learning_starts = 100;
    ContinuousReplay replay(2, 1, 100);
    UniformReplaySource batches(replay);
    train_sac_with(&wide, nullptr, o, replay, batches, "sac", "options");
    bool beyond_one = false;
    for (int64_t s = 0; s < replay.size(); ++s) {
        const float moved = (replay.next_obs(s)[0] - replay.obs(s)[0]) / 0.25f;
        const float unclamped = 4.0f * replay.action(s)[0];
        if (replay.next_obs(s)[0] > 0.0f && replay.next_obs(s)[0] < 1.0f) {
            EXPECT_NEAR(moved, unclamped, 1e-4f);
        }
        beyond_one = beyond_one || std::fabs(unclamped) > 1.0f;
    }
    EXPECT_TRUE(beyond_one);
}

// A source of its own (what continuous SQIL will plug in): consulted before
// every update, asked for every batch.
class CountingSource final : public BatchSource {
public:
    explicit CountingSource(const ContinuousReplay& replay) : replay_(replay), uniform_(replay) {}
    bool ready(int32_t) const override { return replay_.size() >= 150; }
    void sample(Rng& rng, int32_t size, SacBatch& out) override {
        ++calls;
        sizes_seen += size == 32 ? 0 : 1;
        uniform_.sample(rng, size, out);
        out.rewards.setConstant(1.0f);  // the source decides the rewards
    }
    int64_t calls = 0;
    int64_t sizes_seen = 0;

private:
    const ContinuousReplay& replay_;
    UniformReplaySource uniform_;
};

TEST(Sac, APluggedBatchSourceFeedsEveryUpdate) {
    const std::unique_ptr<Env> env = make_env("Pendulum-v1", nullptr);
    SacOptions o = tiny_options();
    o.gradient_steps = 2;
    ContinuousReplay replay(3, 1, 1000);
    CountingSource source(replay);
    const SacResult r = train_sac_with(env.get(), nullptr, o, replay, source, "sqil", "options");
    EXPECT_EQ(r.updates, 2 * (400 - 149));  // from step 150, when the source is ready, two per step
    EXPECT_EQ(source.calls, r.updates);
    EXPECT_EQ(source.sizes_seen, 0);
}

TEST(Sac, ReportsProgressEvaluatesOnScheduleAndCancels) {
    const std::unique_ptr<Env> env = make_env("Pendulum-v1", nullptr);
    const std::unique_ptr<Env> eval = make_env("Pendulum-v1", nullptr);
    SacOptions o = tiny_options();
    o.total_steps = 1000;
    o.eval_env = eval.get();
    o.eval_every = 400;
    o.eval_episodes = 2;
    int reports = 0;
    int evaluations = 0;
    o.progress = Progress([&](const ProgressReport& p) {
        EXPECT_STREQ(p.stage, "sac");
        EXPECT_EQ(p.total, 1000);
        EXPECT_GE(p.n_metrics, 3);
        EXPECT_STREQ(p.metric_names[0], "loss");
        EXPECT_STREQ(p.metric_names[1], "actor_loss");
        EXPECT_STREQ(p.metric_names[2], "ent_coef");
        EXPECT_GT(p.metric_values[2], 0.0);
        if (p.n_metrics == 4) {
            EXPECT_STREQ(p.metric_names[3], "eval_return");
            ++evaluations;
        }
        ++reports;
        return true;
    });
    const SacResult r = train_sac(*env, o);
    EXPECT_EQ(evaluations, 3);
    EXPECT_GE(reports, 100);
    EXPECT_EQ(r.curve.steps, (std::vector<int64_t>{400, 800, 1000}));
    for (const double v : r.curve.mean_returns) EXPECT_LT(v, 0.0);  // Pendulum's rewards are costs
    reports = 0;
    o.progress = Progress([&](const ProgressReport&) { return ++reports < 5; });
    EXPECT_PIDAIL_ERROR(ErrorKind::cancelled, "cancelled sac at 50 of 1000", train_sac(*env, o));
}

TEST(Sac, BadOptionsAndSpacesAreClearErrors) {
    const std::unique_ptr<Env> env = make_env("Pendulum-v1", nullptr);
    const std::vector<std::pair<std::function<void(SacOptions&)>, std::string>> cases = {
        {[](SacOptions& o) { o.learning_starts = -1; }, "options.learning_starts is -1; expected >= 0"},
        {[](SacOptions& o) { o.gradient_steps = 0; }, "options.gradient_steps is 0; expected 1 .. 10000"},
        {[](SacOptions& o) { o.ent_coef = 0.0; }, "options.ent_coef is 0; expected > 0"},
        {[](SacOptions& o) { o.ent_coef = std::numeric_limits<double>::quiet_NaN(); }, "options.ent_coef is nan"},
        {[](SacOptions& o) { o.target_entropy = std::numeric_limits<double>::infinity(); },
         "options.target_entropy is inf"},
        {[](SacOptions& o) { o.batch_size = 1; }, "options.off_policy.replay.batch_size is 1"},
        {[](SacOptions& o) { o.target_tau = 0.0; }, "options.off_policy.target.tau is 0"},
        {[](SacOptions& o) { o.learning_rate = -3e-4; }, "options.off_policy.optimizer.learning_rate is -0.0003"},
        {[](SacOptions& o) { o.gamma = 1.5; }, "options.off_policy.gamma is 1.5"},
        {[](SacOptions& o) { o.hidden = {}; }, "options.off_policy.network has 0 hidden layers"},
        {[&](SacOptions& o) { o.eval_env = env.get(); }, "options.off_policy.eval.env is the training env"},
    };
    for (const auto& [change, message] : cases) {
        SacOptions o = tiny_options();
        change(o);
        EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, message, train_sac(*env, o));
    }
    const std::unique_ptr<Env> cartpole = make_env("CartPole-v1", nullptr);
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "the env's actions are Discrete(2); SAC needs box actions",
                        train_sac(*cartpole, tiny_options()));
    Corridor unbounded(std::numeric_limits<float>::infinity());
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "the env's action bounds [0] are [-inf, inf]",
                        train_sac(unbounded, tiny_options()));
    const std::unique_ptr<Env> lander = make_env("LunarLander-v3", "continuous=1");
    SacOptions o = tiny_options();
    o.eval_env = lander.get();
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "does not match the training env", train_sac(*env, o));
}

}  // namespace
}  // namespace pidail
