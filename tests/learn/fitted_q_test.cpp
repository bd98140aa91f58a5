// Fitted action values against MDPs whose Q is known: a two-state chain
// with discrete actions (a one-step reward and a discounted bootstrap),
// and a one-step continuous task with Q(s, a) = -a^2; then the action-value
// pruner fed with them.
#include "learn/fitted_q.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "core/random.hpp"
#include "prune/prune.hpp"

namespace pidail {
namespace {

// s0 = (1, 0), s1 = (0, 1). From s0, action 0 leads to s1 with reward 0,
// action 1 ends with reward 0; from s1, action 1 ends with reward 1,
// action 0 ends with reward 0. So Q(s1, 1) = 1, Q(s1, 0) = 0,
// Q(s0, 0) = gamma, Q(s0, 1) = 0.
Dataset chain() {
    Dataset ds(DatasetShape{2, ActionKind::discrete, 1, 2});
    const float s0[2] = {1, 0};
    const float s1[2] = {0, 1};
    const float end[2] = {0, 0};
    for (int k = 0; k < 40; ++k) {
        const int32_t next_action = k % 2 == 0 ? 1 : 0;
        const float obs[6] = {s0[0], s0[1], s1[0], s1[1], end[0], end[1]};
        const int32_t actions[2] = {0, next_action};
        const float rewards[2] = {0.0f, next_action == 1 ? 1.0f : 0.0f};
        EpisodeInput e;
        e.steps = 2;
        e.obs = obs;
        e.discrete_actions = actions;
        e.rewards = rewards;
        e.terminated = true;
        ds.add_episode(e);
        const float stop[4] = {s0[0], s0[1], end[0], end[1]};
        const int32_t one[1] = {1};
        const float zero[1] = {0.0f};
        EpisodeInput f;
        f.steps = 1;
        f.obs = stop;
        f.discrete_actions = one;
        f.rewards = zero;
        f.terminated = true;
        ds.add_episode(f);
    }
    return ds;
}

TEST(FittedQ, DiscreteValuesMatchTheChainsQ) {
    const Dataset ds = chain();
    FittedQOptions o;
    o.steps = 3000;
    o.gamma = 0.9;
    const std::vector<double> v = fitted_q_values(ds, o);
    ASSERT_EQ(v.size(), static_cast<size_t>(ds.size()));
    const DatasetColumns& c = ds.columns();
    for (int64_t i = 0; i < ds.size(); ++i) {
        const auto k = static_cast<size_t>(i);
        const bool at_s0 = c.obs[2 * k] == 1.0f;
        const int32_t a = c.discrete_actions[k];
        const double want = at_s0 ? (a == 0 ? 0.9 : 0.0) : (a == 1 ? 1.0 : 0.0);
        EXPECT_NEAR(v[k], want, 0.05) << "transition " << i << (at_s0 ? " at s0" : " at s1") << ", action " << a;
    }
}

TEST(FittedQ, ContinuousValuesMatchMinusTheSquaredAction) {
    Dataset ds(DatasetShape{1, ActionKind::continuous, 1, 0});
    Rng rng(2, 0);
    for (int k = 0; k < 400; ++k) {
        const float a = static_cast<float>(2.0 * rng.uniform01() - 1.0);
        const float obs[2] = {0.5f, 0.0f};
        const float reward = -a * a;
        EpisodeInput e;
        e.steps = 1;
        e.obs = obs;
        e.continuous_actions = &a;
        e.rewards = &reward;
        e.terminated = true;
        ds.add_episode(e);
    }
    FittedQOptions o;
    o.steps = 3000;
    const std::vector<double> v = fitted_q_values(ds, o);
    double worst = 0.0;
    for (int64_t i = 0; i < ds.size(); ++i) {
        const double a = static_cast<double>(ds.columns().continuous_actions[static_cast<size_t>(i)]);
        worst = std::max(worst, std::fabs(v[static_cast<size_t>(i)] + a * a));
    }
    EXPECT_LT(worst, 0.05);
}

// A value source that answers with the wrong number of values.
class WrongCount final : public ActionValues {
public:
    void check(const char*) const override {}
    std::vector<double> values(const Dataset&, double, const char*) const override { return std::vector<double>(3); }
};

TEST(FittedQ, TheValuePrunerKeepsTheBestActionByFittedQ) {
    // One group (all of s0 and s1 labelled alike would mix states; label by
    // state): at s1 the fitted Q prefers action 1, so pruning at 0 % keeps
    // only action-1 transitions there.
    const Dataset ds = chain();
    FittedQOptions fo;
    fo.steps = 3000;
    fo.gamma = 0.9;
    std::vector<int32_t> labels(static_cast<size_t>(ds.size()));
    for (size_t i = 0; i < labels.size(); ++i) labels[i] = ds.columns().obs[2 * i] == 1.0f ? 0 : 1;
    PruneOptions o;
    o.method = PruneMethod::action_value;
    o.gamma = fo.gamma;
    o.values = fitted_q_action_values(fo.steps, fo.seed);
    const PruneReport r = prune(ds, labels.data(), labels.size(), o);
    for (size_t i = 0; i < labels.size(); ++i) {
        const int32_t a = ds.columns().discrete_actions[i];
        const bool best = labels[i] == 0 ? a == 0 : a == 1;
        EXPECT_EQ(r.keep[i] != 0, best) << "transition " << i;
    }
    o.values = std::make_shared<WrongCount>();
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "the action values are 3 for 120 transitions",
                        prune(ds, labels.data(), labels.size(), o));
    FittedQOptions bad;
    bad.steps = 0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.fitted_q_steps is 0", fitted_q_values(ds, bad));
    // Through the pruner, a bad fit option is refused before any work.
    o.values = fitted_q_action_values(0, 1);
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.fitted_q_steps is 0",
                        prune(ds, labels.data(), labels.size(), o));
}

}  // namespace
}  // namespace pidail
