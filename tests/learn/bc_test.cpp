// Behavior cloning reaches the expert on CartPole from a small, fixed-seed
// budget; the Gaussian policy learns continuous actions; training is
// reproducible; evaluation's figures; bad options are clear errors.
#include "learn/bc.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "demo/collect.hpp"
#include "demo/experts.hpp"
#include "env/registry.hpp"
#include "learn/evaluate.hpp"

namespace pidail {
namespace {

TEST(Evaluate, TheCartPoleExpertScoresTheLimit) {
    const std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    const std::unique_ptr<Policy> expert = make_expert("CartPole-v1", nullptr);
    const EvalResult r = evaluate(*expert, *env, 20, 100);
    EXPECT_EQ(r.episodes, 20);
    EXPECT_EQ(r.mean_return, 500.0);
    EXPECT_EQ(r.std_return, 0.0);
    EXPECT_EQ(r.stderr_return, 0.0);
    EXPECT_EQ(r.mean_length, 500.0);
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "episodes is 0", evaluate(*expert, *env, 0, 0));
}

TEST(BehaviorCloning, ClonesTheCartPoleExpert) {
    const std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    const std::unique_ptr<Policy> expert = make_expert("CartPole-v1", nullptr);
    const Dataset demos = collect(*env, *expert, NoiseOptions{}, 10, 0, 0);
    BcOptions o;
    o.epochs = 8;
    o.seed = 3;
    std::vector<double> losses;
    o.progress = Progress([&](const ProgressReport& p) {
        EXPECT_STREQ(p.stage, "bc");
        losses.push_back(p.metric_values[0]);
        return true;
    });
    const std::unique_ptr<MlpPolicy> policy = train_bc(demos, o);
    ASSERT_EQ(losses.size(), 8u);
    EXPECT_LT(losses.back(), losses.front());
    const EvalResult r = evaluate(*policy, *env, 20, 1000);
    std::printf("BC on 10 expert episodes, 8 epochs: %.1f +- %.1f over 20 episodes\n", r.mean_return, r.std_return);
    EXPECT_GE(r.mean_return, 475.0);
    // The same seed trains the same network.
    const std::unique_ptr<MlpPolicy> again = train_bc(demos, o);
    EXPECT_EQ(again->network().parameters(), policy->network().parameters());
}

TEST(BehaviorCloning, GaussianPolicyLearnsContinuousActions) {
    const std::unique_ptr<Env> env = make_env("LunarLander-v3", "continuous=1");
    const std::unique_ptr<Policy> expert = make_expert("LunarLander-v3", "continuous=1");
    const Dataset demos = collect(*env, *expert, NoiseOptions{}, 5, 0, 0);
    BcOptions o;
    o.epochs = 5;
    o.eval_env = env.get();
    o.eval_episodes = 3;
    std::vector<double> evals;
    o.progress = Progress([&](const ProgressReport& p) {
        EXPECT_EQ(p.n_metrics, 2);
        evals.push_back(p.metric_values[1]);
        return true;
    });
    const std::unique_ptr<MlpPolicy> policy = train_bc(demos, o);
    EXPECT_EQ(evals.size(), 5u);
    ASSERT_EQ(policy->log_std().size(), 2u);
    // Clearer actions than the initial unit Gaussian: the log-std fell.
    EXPECT_LT(policy->log_std()[0], 0.0f);
    EXPECT_EQ(policy->action_space().kind, SpaceKind::box);
}

TEST(BehaviorCloning, BadOptionsAreClearErrors) {
    const std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    const std::unique_ptr<Policy> expert = make_expert("CartPole-v1", nullptr);
    const Dataset demos = collect(*env, *expert, NoiseOptions{}, 1, 0, 0);
    BcOptions o;
    o.epochs = 0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.epochs is 0", train_bc(demos, o));
    o = BcOptions{};
    o.learning_rate = -1;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.optimizer.learning_rate is -1", train_bc(demos, o));
    o = BcOptions{};
    o.hidden = {};
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.hidden has 0 layers", train_bc(demos, o));
    const Dataset empty(demos.shape());
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "the demonstrations are empty", train_bc(empty, BcOptions{}));
    o = BcOptions{};
    o.progress = Progress([](const ProgressReport&) { return false; });
    EXPECT_PIDAIL_ERROR(ErrorKind::cancelled, "cancelled behavior cloning", train_bc(demos, o));
}

}  // namespace
}  // namespace pidail
