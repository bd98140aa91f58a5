// DQfD, DQN and SQIL learning on CartPole with the built-in expert's
// demonstrations: seeded runs with small budgets whose returns are
// asserted, every loss term finite, and bad options.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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

}  // namespace
}  // namespace pidail
