// The value learners' parts against hand computations: the sum tree's
// sums, minimum and sampling proportions; replay windows at episode ends,
// at gaps pruning left, across the agent ring's wrap and between
// interleaved streams; the TD, margin and soft-value losses; the dueling
// head's gradient and its folding into a plain network.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/random.hpp"
#include "learn/q_losses.hpp"
#include "learn/q_network.hpp"
#include "learn/replay_buffer.hpp"
#include "learn/sum_tree.hpp"

namespace pidail {
namespace {

TEST(SumTree, SumsMinimumAndPrefixSearch) {
    SumTree t(6);  // 8 leaves inside
    const double p[6] = {1.0, 2.0, 3.0, 4.0, 0.0, 10.0};
    for (int i = 0; i < 6; ++i) t.set(i, p[i]);
    EXPECT_DOUBLE_EQ(t.total(), 20.0);
    EXPECT_DOUBLE_EQ(t.min(), 0.0);
    EXPECT_EQ(t.find(0.0), 0);
    EXPECT_EQ(t.find(0.999), 0);
    EXPECT_EQ(t.find(1.0), 1);
    EXPECT_EQ(t.find(5.5), 2);
    EXPECT_EQ(t.find(9.99), 3);
    EXPECT_EQ(t.find(10.0), 5);  // leaf 4 has nothing: skipped
    EXPECT_EQ(t.find(19.999), 5);
    EXPECT_EQ(t.find(20.0), 5);  // at the total: the last positive leaf
    t.set(5, 0.5);
    EXPECT_DOUBLE_EQ(t.total(), 10.5);
    t.set(4, 7.0);
    EXPECT_DOUBLE_EQ(t.min(), 0.5);
}

TEST(SumTree, SamplesInProportionToPriority) {
    SumTree t(5);
    const double p[5] = {1.0, 0.0, 3.0, 6.0, 10.0};
    for (int i = 0; i < 5; ++i) t.set(i, p[i]);
    Rng rng(3, 0);
    std::vector<int64_t> hits(5, 0);
    const int draws = 200000;
    for (int k = 0; k < draws; ++k) ++hits[static_cast<size_t>(t.find(rng.uniform01() * t.total()))];
    EXPECT_EQ(hits[1], 0);
    for (int i = 0; i < 5; ++i) {
        const double want = p[i] / 20.0;
        const double sd = std::sqrt(want * (1.0 - want) / draws);
        EXPECT_NEAR(static_cast<double>(hits[static_cast<size_t>(i)]) / draws, want, 5.0 * sd + 1e-12) << "leaf " << i;
    }
}

// Two demonstration episodes: the first (steps 0..4, terminated) loses
// step 2 to pruning; the second (steps 0..2) is truncated.
Dataset demos_with_a_gap() {
    Dataset all(DatasetShape{1, ActionKind::discrete, 1, 2});
    const float obs_a[6] = {0, 1, 2, 3, 4, 5};
    const int32_t act_a[5] = {0, 1, 0, 1, 0};
    const float rew_a[5] = {1, 2, 4, 8, 16};
    EpisodeInput a;
    a.steps = 5;
    a.obs = obs_a;
    a.discrete_actions = act_a;
    a.rewards = rew_a;
    a.terminated = true;
    all.add_episode(a);
    const float obs_b[4] = {10, 11, 12, 13};
    const int32_t act_b[3] = {1, 1, 1};
    const float rew_b[3] = {1, 1, 1};
    EpisodeInput b;
    b.steps = 3;
    b.obs = obs_b;
    b.discrete_actions = act_b;
    b.rewards = rew_b;
    b.terminated = false;
    all.add_episode(b);
    const uint8_t keep[8] = {1, 1, 0, 1, 1, 1, 1, 1};
    return all.select(keep, 8);
}

TEST(ReplayBuffer, WindowsStopAtEpisodeEndsAndPruningGaps) {
    const Dataset ds = demos_with_a_gap();  // rows: a0 a1 a3 a4 | b0 b1 b2
    const ReplayBuffer b(&ds, 1, 4);
    ASSERT_EQ(b.demo_count(), 7);
    const double g = 0.5;
    // a0 -> a1, then the gap (a2 is gone): 1 + 0.5 * 2, bootstrapped from a1.
    NStepWindow w = b.window(0, 3, g);
    EXPECT_EQ(w.steps, 2);
    EXPECT_FALSE(w.terminal);
    EXPECT_EQ(w.last, 1);
    EXPECT_DOUBLE_EQ(w.reward_sum, 1.0 + 0.5 * 2.0);
    // a3 -> a4, which terminated: no bootstrap.
    w = b.window(2, 10, g);
    EXPECT_EQ(w.steps, 2);
    EXPECT_TRUE(w.terminal);
    EXPECT_DOUBLE_EQ(w.reward_sum, 8.0 + 0.5 * 16.0);
    // n = 1 is one step.
    w = b.window(2, 1, g);
    EXPECT_EQ(w.steps, 1);
    EXPECT_FALSE(w.terminal);
    EXPECT_EQ(w.last, 2);
    // b0 .. b2 then truncation: bootstrapped from b2, never into the next data.
    w = b.window(4, 10, g);
    EXPECT_EQ(w.steps, 3);
    EXPECT_FALSE(w.terminal);
    EXPECT_EQ(w.last, 6);
    EXPECT_DOUBLE_EQ(w.reward_sum, 1.0 + 0.5 + 0.25);
    EXPECT_EQ(b.successor(3), ReplayBuffer::kNone);  // a4 ends its episode
}

TEST(ReplayBuffer, TheAgentRingNeverLinksIntoNewerData) {
    ReplayBuffer b(nullptr, 1, 3);
    float o[1] = {0};
    float n[1] = {0};
    // Episode A: a1 a2 a3 fill slots 0 1 2; a4 wraps to slot 0 and terminates.
    int64_t prev = ReplayBuffer::kNone;
    for (int i = 1; i <= 4; ++i) {
        o[0] = static_cast<float>(i);
        prev = b.add(o, 0, 1.0f, n, i == 4, prev);
    }
    EXPECT_EQ(prev, 0);
    // Episode B starts in slot 1 (over a2).
    o[0] = 100;
    const int64_t b1 = b.add(o, 0, 5.0f, n, false, ReplayBuffer::kNone);
    EXPECT_EQ(b1, 1);
    // a3 (slot 2) -> a4 (slot 0, terminal): never on into b1.
    const NStepWindow w = b.window(2, 5, 1.0);
    EXPECT_EQ(w.steps, 2);
    EXPECT_TRUE(w.terminal);
    EXPECT_DOUBLE_EQ(w.reward_sum, 2.0);
    EXPECT_EQ(b.successor(0), ReplayBuffer::kNone);
    EXPECT_EQ(b.agent_count(), 3);
}

TEST(ReplayBuffer, InterleavedStreamsKeepTheirOwnLinks) {
    ReplayBuffer b(nullptr, 1, 5);
    float o[1] = {0};
    const float n[1] = {0};
    int64_t x = ReplayBuffer::kNone;
    int64_t y = ReplayBuffer::kNone;
    std::vector<int64_t> xs, ys;
    for (int i = 0; i < 6; ++i) {
        o[0] = static_cast<float>(i);
        x = b.add(o, 0, 1.0f, n, false, x);
        xs.push_back(x);
        o[0] = static_cast<float>(100 + i);
        y = b.add(o, 1, 10.0f, n, false, y);
        ys.push_back(y);
    }
    // Every window stays within its stream (rewards 1 for x, 10 for y) and
    // only reaches transitions still stored.
    for (int64_t s = 0; s < 5; ++s) {
        const NStepWindow w = b.window(s, 10, 1.0);
        const float per_step = b.action(s) == 0 ? 1.0f : 10.0f;
        EXPECT_DOUBLE_EQ(w.reward_sum, per_step * w.steps) << "slot " << s;
        for (int64_t at = s; at != ReplayBuffer::kNone; at = b.successor(at)) {
            EXPECT_EQ(b.action(at), b.action(s)) << "slot " << s;
            EXPECT_GT(b.obs(at)[0], b.obs(s)[0] - 1e-3f);  // forward in time
        }
    }
}

TEST(QLosses, HuberMarginSquaredAndTargetsByHand) {
    QMatrix q(3, 2);
    q << 1.0f, 3.0f,  //
        1.5f, 1.0f,   //
        0.2f, 1.0f;
    const int32_t actions[2] = {0, 2};
    const double targets[2] = {0.5, 4.0};  // deltas 0.5 (quadratic) and -3 (linear)
    const float weights[2] = {1.0f, 0.5f};
    QMatrix d = QMatrix::Zero(3, 2);
    double abs_td[2];
    const double h = huber_td_loss(q, actions, targets, weights, 2.0, d, abs_td);
    EXPECT_DOUBLE_EQ(h, (1.0 * 0.125 + 0.5 * 2.5) / 2.0);
    EXPECT_FLOAT_EQ(d(0, 0), 2.0f * 1.0f * 0.5f / 2.0f);
    EXPECT_FLOAT_EQ(d(2, 1), 2.0f * 0.5f * -1.0f / 2.0f);
    EXPECT_FLOAT_EQ(d(1, 0), 0.0f);
    EXPECT_DOUBLE_EQ(abs_td[0], 0.5);
    EXPECT_DOUBLE_EQ(abs_td[1], 3.0);

    // Margin: column 0's expert action 0 loses to 1 (1.5 + 0.8 > 1.0);
    // column 1's expert action 0... is not a demonstration.
    const int32_t experts[2] = {0, 0};
    const uint8_t demo[2] = {1, 0};
    d.setZero();
    const double m = margin_loss(q, experts, demo, nullptr, 0.8, 1.0, d);
    EXPECT_NEAR(m, (1.5 + 0.8 - 1.0) / 2.0, 1e-6);
    EXPECT_FLOAT_EQ(d(1, 0), 0.5f);
    EXPECT_FLOAT_EQ(d(0, 0), -0.5f);
    EXPECT_EQ(d.col(1).cwiseAbs().sum(), 0.0f);
    // An expert action ahead by more than the margin costs nothing.
    const uint8_t both[2] = {1, 1};
    const int32_t clear[2] = {1, 0};
    d.setZero();
    EXPECT_DOUBLE_EQ(margin_loss(q, clear, both, nullptr, 0.4, 1.0, d), 0.0);  // 1.5 > 1.4, 0.6; 3 > 1.4
    EXPECT_EQ(d.cwiseAbs().sum(), 0.0f);
    // A margin of 2.5 binds in both: column 0's max is action 0 (3.5 vs the
    // expert's 1.5), column 1's action 1 (3.5, the first of two, vs 3).
    EXPECT_NEAR(margin_loss(q, clear, both, nullptr, 2.5, 1.0, d), (2.0 + 0.5) / 2.0, 1e-6);
    EXPECT_FLOAT_EQ(d(0, 0), 0.5f);
    EXPECT_FLOAT_EQ(d(1, 0), -0.5f);
    EXPECT_FLOAT_EQ(d(1, 1), 0.5f);
    EXPECT_FLOAT_EQ(d(0, 1), -0.5f);
    EXPECT_FLOAT_EQ(d(2, 1), 0.0f);

    d.setZero();
    EXPECT_DOUBLE_EQ(squared_td_loss(q, actions, targets, 1.0, d), (0.125 + 4.5) / 2.0);
    EXPECT_FLOAT_EQ(d(2, 1), -1.5f);

    const float online[3] = {0.1f, 0.9f, 0.9f};  // argmax 1 (the first of equals)
    const float target[3] = {5.0f, 7.0f, 9.0f};
    EXPECT_DOUBLE_EQ(double_q_value(online, target, 3), 7.0);
    const float two[2] = {1.0f, 2.0f};
    EXPECT_NEAR(soft_value(two, 2, 0.5), 0.5 * std::log(std::exp(2.0) + std::exp(4.0)), 1e-12);
    EXPECT_NEAR(soft_value(two, 2, 1e-3), 2.0, 1e-6);  // a small temperature: the max
    const float big[2] = {1000.0f, 1000.0f};
    EXPECT_NEAR(soft_value(big, 2, 1.0), 1000.0 + std::log(2.0), 1e-9);  // no overflow
}

TEST(QNetwork, DuelingGradientMatchesFiniteDifferencesAndFoldsIntoAPlainNetwork) {
    QNetwork qn(3, {8}, Activation::tanh, 4, true);
    Rng rng(5, 0);
    qn.initialise(rng);
    for (float& p : qn.network().parameters()) p += static_cast<float>(0.3 * (rng.uniform01() - 0.5));
    Eigen::MatrixXf x = Eigen::MatrixXf::Random(3, 5);
    const Eigen::MatrixXf dq = Eigen::MatrixXf::Random(4, 5);
    qn.forward(x);
    qn.backward(dq);
    const std::vector<float> grad = qn.network().gradients();
    // L = sum(dq .* Q): dL/dtheta by central differences, in float.
    auto loss = [&] { return static_cast<double>((qn.forward(x).array() * dq.array()).sum()); };
    std::vector<float>& p = qn.network().parameters();
    double worst = 0.0;
    for (size_t i = 0; i < p.size(); ++i) {
        const float keep = p[i];
        p[i] = keep + 1e-2f;
        const double up = loss();
        p[i] = keep - 1e-2f;
        const double down = loss();
        p[i] = keep;
        worst = std::max(worst, std::fabs((up - down) / 2e-2 - static_cast<double>(grad[i])));
    }
    EXPECT_LT(worst, 2e-3);

    const std::unique_ptr<MlpPolicy> plain = qn.to_policy();
    ASSERT_EQ(plain->network().outputs(), 4);
    std::vector<float> scratch(static_cast<size_t>(qn.scratch_size()));
    std::vector<float> plain_scratch(static_cast<size_t>(plain->network().scratch_size()));
    for (int j = 0; j < 5; ++j) {
        float q1[4];
        float q2[4];
        qn.q_one(x.col(j).data(), q1, scratch.data());
        plain->network().forward_one(x.col(j).data(), q2, plain_scratch.data());
        for (int a = 0; a < 4; ++a) EXPECT_NEAR(q1[a], q2[a], 1e-5) << "sample " << j << ", action " << a;
    }
}

}  // namespace
}  // namespace pidail
