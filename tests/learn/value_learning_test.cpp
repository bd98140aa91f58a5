// DQfD, DQN and SQIL learning on CartPole with the built-in expert's
// demonstrations: seeded runs with small budgets whose returns are
// asserted, every loss term finite, and bad options.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "demo/collect.hpp"
#include "demo/experts.hpp"
#include "env/registry.hpp"
#include "learn/evaluate.hpp"
#include "learn/value_learners.hpp"

namespace pidail {
namespace {

struct CartPole {
    std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    std::unique_ptr<Env> eval = make_env("CartPole-v1", nullptr);
    std::unique_ptr<Policy> expert = make_expert("CartPole-v1", nullptr);
};

TEST(Dqfd, LearnsCartPoleFromExpertDemonstrationsInASmallBudget) {
    CartPole t;
    const Dataset demos = collect(*t.env, *t.expert, NoiseOptions{}, 5, 100, 0);
    DqfdOptions o;
    o.hidden = {64, 64};
    o.total_steps = 5000;
    o.pretrain_steps = 2000;
    o.seed = 1;
    const QTrainingResult r = train_dqfd(*t.env, &demos, o);
    const EvalResult e = evaluate(*r.policy, *t.eval, 20, 1000);
    std::printf("DQfD on CartPole, 5 demo episodes, 2k pretraining + 5k steps: %.1f (loss %.4f)\n", e.mean_return,
                r.final_loss.total);
    EXPECT_GE(e.mean_return, 200.0);
}

TEST(Sqil, BeatsRandomPlayOnCartPole) {
    CartPole t;
    const Dataset demos = collect(*t.env, *t.expert, NoiseOptions{}, 5, 100, 0);
    SqilOptions o;
    o.hidden = {64, 64};
    o.total_steps = 10000;
    o.seed = 2;
    const QTrainingResult r = train_sqil(*t.env, demos, o);
    const EvalResult e = evaluate(*r.policy, *t.eval, 20, 1000);
    std::printf("SQIL on CartPole, 5 demo episodes, 10k steps: %.1f (random play about 22)\n", e.mean_return);
    EXPECT_GE(e.mean_return, 100.0);
}

// The reference code's failure: with every demonstration transition its
// own episode, its n-step loss divided 0 by 0. Here one-step episodes give
// one-step windows, and every term stays finite; the TD and n-step terms
// and (early in pretraining) the margin term are positive.
TEST(Dqfd, EveryLossTermIsFiniteEvenWhenEachDemonstrationIsItsOwnEpisode) {
    CartPole t;
    const Dataset whole = collect(*t.env, *t.expert, NoiseOptions{}, 2, 7, 0);
    Dataset singles(whole.shape());
    const DatasetColumns& c = whole.columns();
    for (int64_t i = 0; i < whole.size(); ++i) {
        float obs[8];
        std::copy(&c.obs[static_cast<size_t>(i) * 4], &c.obs[static_cast<size_t>(i) * 4] + 4, obs);
        std::copy(&c.next_obs[static_cast<size_t>(i) * 4], &c.next_obs[static_cast<size_t>(i) * 4] + 4, obs + 4);
        EpisodeInput e;
        e.steps = 1;
        e.obs = obs;
        e.discrete_actions = &c.discrete_actions[static_cast<size_t>(i)];
        e.rewards = &c.rewards[static_cast<size_t>(i)];
        e.terminated = c.terminated[static_cast<size_t>(i)] != 0;
        singles.add_episode(e);
    }
    for (const Dataset* demos : {&whole, static_cast<const Dataset*>(&singles)}) {
        DqfdOptions o;
        o.hidden = {32};
        o.total_steps = 0;
        o.pretrain_steps = 50;
        o.seed = 3;
        const QTrainingResult r = train_dqfd(*t.env, demos, o);
        EXPECT_EQ(r.updates, 50);
        for (const double v : {r.final_loss.total, r.final_loss.td, r.final_loss.n_step, r.final_loss.margin}) {
            EXPECT_TRUE(std::isfinite(v));
            EXPECT_GT(v, 0.0);
        }
        EXPECT_NEAR(r.final_loss.total, r.final_loss.td + r.final_loss.n_step + r.final_loss.margin, 1e-9);
    }
}

TEST(Dqfd, TheSameSeedGivesTheSameNetworkBitForBit) {
    CartPole t;
    const Dataset demos = collect(*t.env, *t.expert, NoiseOptions{}, 2, 5, 0);
    DqfdOptions o;
    o.hidden = {16, 16};
    o.total_steps = 600;
    o.pretrain_steps = 100;
    o.seed = 9;
    const QTrainingResult a = train_dqfd(*t.env, &demos, o);
    const QTrainingResult b = train_dqfd(*t.env, &demos, o);
    EXPECT_EQ(a.policy->network().parameters(), b.policy->network().parameters());
    o.seed = 10;
    const QTrainingResult c = train_dqfd(*t.env, &demos, o);
    EXPECT_NE(a.policy->network().parameters(), c.policy->network().parameters());
    SqilOptions s;
    s.hidden = {16};
    s.total_steps = 400;
    const QTrainingResult d = train_sqil(*t.env, demos, s);
    const QTrainingResult e = train_sqil(*t.env, demos, s);
    EXPECT_EQ(d.policy->network().parameters(), e.policy->network().parameters());
}

TEST(Sqil, ActsInEveryCopyOfAVectorEnv) {
    CartPole t;
    const Dataset demos = collect(*t.env, *t.expert, NoiseOptions{}, 5, 100, 0);
    std::vector<std::unique_ptr<Env>> copies;
    for (int i = 0; i < 4; ++i) copies.push_back(make_env("CartPole-v1", nullptr));
    VectorEnv vec(std::move(copies), 1);
    SqilOptions o;
    o.hidden = {64, 64};
    o.total_steps = 10000;
    o.seed = 2;
    int64_t last_done = 0;
    o.progress = Progress([&](const ProgressReport& p) {
        last_done = p.done;
        return true;
    });
    const QTrainingResult r = train_sqil(vec, demos, o);
    EXPECT_EQ(last_done, 10000);
    const EvalResult e = evaluate(*r.policy, *t.eval, 20, 1000);
    std::printf("SQIL on 4 CartPole copies, 10k transitions: %.1f\n", e.mean_return);
    EXPECT_GE(e.mean_return, 100.0);
}

TEST(Dqn, WithoutDemonstrationsLearnsFromInteractionAlone) {
    CartPole t;
    DqfdOptions o;
    o.hidden = {64, 64};
    o.total_steps = 20000;
    o.epsilon_start = 1.0;
    o.epsilon_end = 0.05;
    o.epsilon_decay_steps = 5000;
    o.learning_rate = 1e-3;
    o.seed = 4;
    const QTrainingResult r = train_dqfd(*t.env, nullptr, o);
    const EvalResult e = evaluate(*r.policy, *t.eval, 20, 1000);
    std::printf("double DQN on CartPole, 20k steps: %.1f (random play about 22)\n", e.mean_return);
    EXPECT_GE(e.mean_return, 100.0);
}

TEST(ValueLearners, BadOptionsAndSpacesAreClearErrors) {
    CartPole t;
    const Dataset demos = collect(*t.env, *t.expert, NoiseOptions{}, 1, 0, 0);
    DqfdOptions o;
    o.batch_size = 1;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.off_policy.replay.batch_size is 1",
                        train_dqfd(*t.env, &demos, o));
    o = DqfdOptions{};
    o.gamma = 1.5;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.off_policy.gamma is 1.5", train_dqfd(*t.env, &demos, o));
    o = DqfdOptions{};
    o.target_tau = 0.0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.off_policy.target.tau is 0",
                        train_dqfd(*t.env, &demos, o));
    o = DqfdOptions{};
    o.hidden = {};
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "0 hidden layers", train_dqfd(*t.env, &demos, o));
    o = DqfdOptions{};
    o.eval_env = t.env.get();
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "the training env", train_dqfd(*t.env, &demos, o));
    const std::unique_ptr<Env> lander = make_env("LunarLander-v3", nullptr);
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "do not match the env's", train_dqfd(*lander, &demos, DqfdOptions{}));
    o = DqfdOptions{};
    o.eval_env = lander.get();
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "does not match the training env", train_dqfd(*t.env, &demos, o));
    SqilOptions s;
    s.temperature = -1.0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.temperature is -1", train_sqil(*t.env, demos, s));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "SQIL needs demonstrations",
                        train_sqil(*t.env, Dataset(demos.shape()), SqilOptions{}));
}

TEST(ValueLearners, ProgressReportsAndCancels) {
    CartPole t;
    const Dataset demos = collect(*t.env, *t.expert, NoiseOptions{}, 1, 0, 0);
    DqfdOptions o;
    o.hidden = {16};
    o.total_steps = 1000;
    o.pretrain_steps = 200;
    o.eval_env = t.eval.get();
    o.eval_every = 500;
    o.eval_episodes = 2;
    int reports = 0;
    int evaluations = 0;
    o.progress = Progress([&](const ProgressReport& p) {
        EXPECT_STREQ(p.stage, "dqfd");
        EXPECT_EQ(p.total, 1200);
        if (p.n_metrics == 2) ++evaluations;
        ++reports;
        return true;
    });
    const QTrainingResult r = train_dqfd(*t.env, &demos, o);
    EXPECT_EQ(evaluations, 2);
    EXPECT_EQ(r.curve.steps, (std::vector<int64_t>{500, 1000}));
    EXPECT_EQ(r.curve.mean_returns.size(), 2u);
    reports = 0;
    o.progress = Progress([&](const ProgressReport&) { return ++reports < 5; });
    EXPECT_PIDAIL_ERROR(ErrorKind::cancelled, "cancelled dqfd", train_dqfd(*t.env, &demos, o));
}

}  // namespace
}  // namespace pidail
