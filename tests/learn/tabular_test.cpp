// Tabular BC over clusters and over a grid, tabular Q-learning on CartPole,
// continuous means, and bad options.
#include "learn/tabular.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "demo/collect.hpp"
#include "demo/experts.hpp"
#include "env/registry.hpp"
#include "learn/evaluate.hpp"

namespace pidail {
namespace {

struct CartPoleDemos {
    std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    std::unique_ptr<Policy> expert = make_expert("CartPole-v1", nullptr);
    Dataset demos = collect(*env, *expert, NoiseOptions{}, 20, 0, 0);
};

std::shared_ptr<const Clustering> kmeans_of(const Dataset& ds, int32_t k) {
    const StridedPoints obs{ds.columns().obs.data(), ds.size(), ds.shape().obs_dim, ds.shape().obs_dim, 1};
    KMeansOptions o;
    o.k = k;
    o.n_init = 1;
    o.seed = 1;
    return std::make_shared<Clustering>(Clustering::fit_kmeans(obs, o, true));
}

TEST(TabularBc, MajorityActionPerClusterAndPerGridCell) {
    const CartPoleDemos t;
    TabularOptions o;
    const std::unique_ptr<TabularPolicy> clusters = train_tabular(t.demos, kmeans_of(t.demos, 200), o, nullptr);
    const EvalResult rc = evaluate(*clusters, *t.env, 20, 1000);
    o.grid_bins = 8;
    const std::unique_ptr<TabularPolicy> grid = train_tabular(t.demos, nullptr, o, nullptr);
    const EvalResult rg = evaluate(*grid, *t.env, 20, 1000);
    std::printf("tabular BC on 20 expert episodes: 200 clusters %.1f, 8-bin grid %.1f (random about 22)\n",
                rc.mean_return, rg.mean_return);
    EXPECT_GT(rc.mean_return, 100.0);
    EXPECT_GT(rg.mean_return, 25.0);  // a coarse grid over a narrow expert: better than random only
    // Every table entry is an action the demonstrators took, by construction.
    for (const float a : grid->table()) EXPECT_TRUE(a == 0.0f || a == 1.0f);
}

TEST(TabularQLearning, ImprovesOnRandomPlayFromDemonstrationsAndInteraction) {
    const CartPoleDemos t;
    TabularOptions o;
    o.grid_bins = 6;
    o.q_steps = 30000;
    o.seed = 4;
    int reports = 0;
    o.progress = Progress([&](const ProgressReport& p) {
        EXPECT_STREQ(p.stage, "tabular");
        ++reports;
        return true;
    });
    const std::unique_ptr<Env> train_env = make_env("CartPole-v1", nullptr);
    const std::unique_ptr<TabularPolicy> q = train_tabular(t.demos, nullptr, o, train_env.get());
    EXPECT_EQ(reports, 3);
    const EvalResult r = evaluate(*q, *t.env, 20, 1000);
    std::printf("tabular Q-learning, 6-bin grid, 30k steps: %.1f\n", r.mean_return);
    EXPECT_GT(r.mean_return, 60.0);
}

TEST(TabularBc, ContinuousActionsAreTheStatesMeans) {
    const std::unique_ptr<Env> env = make_env("LunarLander-v3", "continuous=1");
    const std::unique_ptr<Policy> expert = make_expert("LunarLander-v3", "continuous=1");
    const Dataset demos = collect(*env, *expert, NoiseOptions{}, 3, 0, 0);
    TabularOptions o;
    const std::unique_ptr<TabularPolicy> p = train_tabular(demos, kmeans_of(demos, 20), o, env.get());
    ASSERT_EQ(p->table().size(), 40u);
    const std::unique_ptr<Env> discrete = make_env("LunarLander-v3", nullptr);
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "do not match the demonstrations'",
                        train_tabular(demos, kmeans_of(demos, 20), o, discrete.get()));
    EXPECT_EQ(p->action_space().kind, SpaceKind::box);
    float a[2];
    p->act(demos.columns().obs.data(), a);
    EXPECT_GE(a[0], -1.0f);
    EXPECT_LE(a[0], 1.0f);
}

TEST(TabularBc, BadOptionsAreClearErrors) {
    const CartPoleDemos t;
    TabularOptions o;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "a clustering of the observations is needed",
                        train_tabular(t.demos, nullptr, o, nullptr));
    o.grid_bins = 65;  // 65^4 states: above 2^24
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "at most 2^24", train_tabular(t.demos, nullptr, o, nullptr));
    o.grid_bins = 4;
    o.q_steps = 10;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "no env was given", train_tabular(t.demos, nullptr, o, nullptr));
    o.q_steps = 0;
    o.learning_rate = 0.0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.learning_rate is 0",
                        train_tabular(t.demos, nullptr, o, nullptr));
}

}  // namespace
}  // namespace pidail
