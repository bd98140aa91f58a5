// GAIL's parts: the discriminator's BCE gradients against finite
// differences in double precision (with and without the input
// normalisation, discrete and continuous features), the features, the
// normalisation's statistics, the reward as softplus of the logit, the
// discriminator separating two clearly different distributions, the loop's
// progress and cancel, bit-for-bit determinism at 1 and 2 threads, the
// presets, and bad options and demonstrations.
#include "learn/gail.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "demo/collect.hpp"
#include "demo/experts.hpp"
#include "env/registry.hpp"
#include "learn/reward_net.hpp"
#include "nn/adam.hpp"

namespace pidail {
namespace {

using NetD = BasicRewardNet<double>;

// A batch of random feature columns and alternating labels.
NetD::Matrix random_batch(int32_t rows, int64_t cols, Rng& rng) {
    NetD::Matrix x(rows, cols);
    for (int64_t j = 0; j < cols; ++j) {
        for (int32_t i = 0; i < rows; ++i) x(i, j) = 2.0 * rng.uniform01() - 1.0 + (j % 2 == 0 ? 0.5 : -0.5);
    }
    return x;
}

void check_gradients(bool normalize, Activation activation) {
    const RewardFeatures f(3, Space::box({-1.0f, -1.0f}, {1.0f, 1.0f}), true, true);
    RewardNetOptions o;
    o.hidden = {5, 4};
    o.activation = activation;
    o.normalize_input = normalize;
    NetD net(f, o);
    Rng rng(7);
    net.initialise(rng);
    const NetD::Matrix x0 = random_batch(f.size(), 6, rng);
    std::vector<float> labels{1, 0, 1, 0, 0, 1};
    NetD::Matrix x = x0;
    net.loss_and_gradients(x, labels);  // updates the statistics once
    // The statistics are buffers, not parameters: with them fixed now, the
    // loss is a function of the weights alone.
    auto loss_at = [&](const std::vector<double>& p) {
        std::vector<double> keep = net.mlp().parameters();
        net.mlp().parameters() = p;
        NetD::Matrix xx = x0;
        const NetD::Matrix z = net.logits(xx);
        NetD::Row row = z;
        NetD::Row g;
        const double l = bce_with_logits(row, labels, g);
        net.mlp().parameters() = keep;
        return l;
    };
    NetD::Matrix xx = x0;
    const NetD::Row z = net.logits(xx);
    NetD::Row g;
    bce_with_logits(z, labels, g);
    net.mlp().backward(g);
    const std::vector<double> analytic = net.mlp().gradients();
    const std::vector<double> p = net.mlp().parameters();
    for (size_t i = 0; i < p.size(); ++i) {
        std::vector<double> hi = p;
        std::vector<double> lo = p;
        hi[i] += 1e-6;
        lo[i] -= 1e-6;
        const double numeric = (loss_at(hi) - loss_at(lo)) / 2e-6;
        EXPECT_NEAR(analytic[i], numeric, 1e-7 + 1e-5 * std::abs(numeric)) << "parameter " << i;
    }
}

TEST(RewardNet, BceGradientsMatchFiniteDifferencesInDouble) {
    check_gradients(false, Activation::tanh);
    check_gradients(true, Activation::tanh);
    // ReLU's kinks are measure zero for random inputs; a step of 1e-6 rarely crosses one.
    check_gradients(true, Activation::relu);
}

TEST(RewardNet, BceWithLogitsIsStableAndCorrect) {
    Eigen::Matrix<double, 1, Eigen::Dynamic> z(1, 4);
    z << 0.0, 2.0, -800.0, 800.0;
    Eigen::Matrix<double, 1, Eigen::Dynamic> g;
    const double l = bce_with_logits(z, {1, 0, 1, 0}, g);
    // -log sigmoid(0), -log(1 - sigmoid(2)), -log sigmoid(-800), -log(1 - sigmoid(800)).
    const double expected = (std::log(2.0) + (2.0 + std::log1p(std::exp(-2.0))) + 800.0 + 800.0) / 4.0;
    EXPECT_NEAR(l, expected, 1e-12);
    EXPECT_NEAR(g(0, 0), (0.5 - 1.0) / 4.0, 1e-15);
    EXPECT_NEAR(g(0, 2), -0.25, 1e-15);
    EXPECT_NEAR(g(0, 3), 0.25, 1e-15);
}

TEST(RewardNet, SoftplusIsMinusLogOneMinusD) {
    for (const double z : {-30.0, -2.0, 0.0, 0.5, 3.0, 30.0}) {
        const double d = 1.0 / (1.0 + std::exp(-z));
        if (z < 20.0) {
            EXPECT_NEAR(softplus(z), -std::log(1.0 - d), 1e-9 * (1.0 + std::abs(z)));
        }
        EXPECT_NEAR(softplus(z), std::log1p(std::exp(z)), 1e-12 * (1.0 + std::abs(z)));
    }
    EXPECT_EQ(softplus(1000.0), 1000.0);
    EXPECT_GE(softplus(-1000.0), 0.0);
}

TEST(RewardNet, FeaturesAreObsOneHotNextObsAndDone) {
    const RewardFeatures f(2, Space::discrete(3), true, true);
    ASSERT_EQ(f.size(), 2 + 3 + 2 + 1);
    const float obs[2] = {0.5f, -1.0f};
    const float next[2] = {2.0f, 3.0f};
    const float action = 2.0f;
    float out[8];
    f.write(obs, &action, next, true, out);
    const float expected[8] = {0.5f, -1.0f, 0.0f, 0.0f, 1.0f, 2.0f, 3.0f, 1.0f};
    for (int i = 0; i < 8; ++i) EXPECT_EQ(out[i], expected[i]) << i;
    const RewardFeatures box(2, Space::box({-1.0f}, {1.0f}), false, false);
    ASSERT_EQ(box.size(), 3);
    const float a = 0.25f;
    box.write(obs, &a, next, false, out);
    EXPECT_EQ(out[2], 0.25f);
}

TEST(RewardNet, NormalisationMatchesRunningNormsMerge) {
    FeatureNorm n(1);
    Eigen::MatrixXd a(1, 2);
    a << 1.0, 3.0;
    n.update(a);  // count 0: the batch's own statistics
    EXPECT_DOUBLE_EQ(n.mean()[0], 2.0);
    EXPECT_DOUBLE_EQ(n.var()[0], 1.0);
    Eigen::MatrixXd b(1, 2);
    b << 5.0, 7.0;
    n.update(b);  // all four: mean 4, population variance 5
    EXPECT_DOUBLE_EQ(n.mean()[0], 4.0);
    EXPECT_DOUBLE_EQ(n.var()[0], 5.0);
    Eigen::MatrixXd x(1, 1);
    x << 4.0 + std::sqrt(5.0 + 1e-5);
    n.apply(x);
    EXPECT_NEAR(x(0, 0), 1.0, 1e-12);
}

TEST(RewardNet, DiscriminatorSeparatesTwoClearlyDifferentDistributions) {
    // "Expert" transitions around obs +1 taking action 0, "generator" ones
    // around obs -1 taking action 1; 300 Adam steps at imitation's 1e-3.
    const RewardFeatures f(2, Space::discrete(2), false, false);
    RewardNetOptions o;
    o.normalize_input = true;
    RewardNet net(f, o);
    Rng rng(3);
    net.initialise(rng);
    Adam adam(net.mlp().parameter_count(), AdamOptions{});
    const int b = 64;
    std::vector<float> labels(2 * b, 0.0f);
    std::fill(labels.begin(), labels.begin() + b, 1.0f);
    auto batch = [&] {
        RewardNet::Matrix x(f.size(), 2 * b);
        for (int j = 0; j < 2 * b; ++j) {
            const bool expert = j < b;
            const float obs[2] = {static_cast<float>((expert ? 1.0 : -1.0) + 0.5 * standard_normal(rng)),
                                  static_cast<float>(0.5 * standard_normal(rng))};
            const float action = expert ? 0.0f : 1.0f;
            f.write(obs, &action, obs, false, x.col(j).data());
        }
        return x;
    };
    double first = 0.0;
    double last = 0.0;
    for (int step = 0; step < 300; ++step) {
        RewardNet::Matrix x = batch();
        last = net.loss_and_gradients(x, labels);
        if (step == 0) first = last;
        adam.step(net.mlp().parameters(), net.mlp().gradients());
    }
    EXPECT_NEAR(first, std::log(2.0), 0.3);
    EXPECT_LT(last, 0.05);
    RewardNet::Matrix x = batch();
    const RewardNet::Matrix z = net.logits(x);
    int right = 0;
    for (int j = 0; j < 2 * b; ++j) right += (j < b) == (z(0, j) >= 0.0f) ? 1 : 0;
    EXPECT_EQ(right, 2 * b);
    // The generator's reward softplus(logit) is high where the expert is.
    EXPECT_GT(softplus(z(0, 0)), 3.0);
    EXPECT_LT(softplus(z(0, b)), 0.05);
}

Dataset cartpole_demos(int episodes) {
    const std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    const std::unique_ptr<Policy> expert = make_expert("CartPole-v1", nullptr);
    return collect(*env, *expert, NoiseOptions{}, episodes, 100, 0);
}

GailOptions tiny_options() {
    GailOptions o;
    o.ppo.n_steps = 32;
    o.ppo.batch_size = 32;
    o.ppo.n_epochs = 2;
    o.ppo.policy_hidden = {16};
    o.ppo.value_hidden = {16};
    o.ppo.total_steps = 320;
    o.demo_batch_size = 64;
    o.n_disc_updates_per_round = 3;
    o.reward_net.normalize_input = true;
    o.reward_net.use_next_obs = true;
    o.reward_net.use_done = true;
    return o;
}

std::vector<float> lunar_lander_weights(const Dataset& demos, int32_t threads, uint64_t seed) {
    std::vector<std::unique_ptr<Env>> envs;
    for (int i = 0; i < 6; ++i) envs.push_back(make_env("LunarLander-v3", "continuous=1"));
    VectorEnv vec(std::move(envs), threads);
    GailOptions o = tiny_options();
    o.ppo.n_steps = 16;
    o.ppo.total_steps = 6 * 16 * 3;
    o.ppo.normalize_observations = true;
    o.ppo.seed = seed;
    o.gen_replay_buffer_capacity = 50;
    const GailResult r = train_gail(vec, demos, o);
    EXPECT_EQ(r.rounds, 3);
    std::vector<float> w = r.policy->network().parameters();
    w.insert(w.end(), r.policy->log_std().begin(), r.policy->log_std().end());
    w.push_back(static_cast<float>(r.disc.loss));
    w.push_back(static_cast<float>(r.gen_reward));
    return w;
}

TEST(GailDeterminism, SameSeedSameWeightsBitForBitAtOneAndTwoThreads) {
    const std::unique_ptr<Env> env = make_env("LunarLander-v3", "continuous=1");
    const std::unique_ptr<Policy> expert = make_expert("LunarLander-v3", "continuous=1");
    const Dataset demos = collect(*env, *expert, NoiseOptions{}, 1, 0, 0);
    const std::vector<float> one = lunar_lander_weights(demos, 1, 4);
    const std::vector<float> two = lunar_lander_weights(demos, 2, 4);
    ASSERT_EQ(one.size(), two.size());
    for (size_t i = 0; i < one.size(); ++i) ASSERT_EQ(std::memcmp(&one[i], &two[i], sizeof(float)), 0) << i;
    EXPECT_NE(lunar_lander_weights(demos, 1, 5), one);
}

TEST(GailProgress, ReportsEveryRoundWithDiscriminatorMetricsAndCancels) {
    const Dataset demos = cartpole_demos(2);
    const std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    const std::unique_ptr<Env> eval = make_env("CartPole-v1", nullptr);
    GailOptions o = tiny_options();
    o.ppo.eval_env = eval.get();
    o.ppo.eval_every = 128;
    o.ppo.eval_episodes = 2;
    int calls = 0;
    int evaluations = 0;
    o.ppo.progress = Progress([&](const ProgressReport& r) {
        ++calls;
        EXPECT_STREQ(r.stage, "gail");
        EXPECT_EQ(r.total, 320);
        EXPECT_EQ(r.done, 32 * calls);
        EXPECT_GE(r.n_metrics, 10);
        EXPECT_STREQ(r.metric_names[0], "disc_loss");
        EXPECT_STREQ(r.metric_names[4], "gen_reward");
        EXPECT_TRUE(std::isfinite(r.metric_values[0]));
        EXPECT_GE(r.metric_values[1], 0.0);
        EXPECT_LE(r.metric_values[1], 1.0);
        EXPECT_GT(r.metric_values[4], 0.0);  // softplus is positive
        if (r.n_metrics == 11) {
            EXPECT_STREQ(r.metric_names[10], "eval_return");
            EXPECT_GE(r.metric_values[10], 8.0);
            ++evaluations;
        }
        return true;
    });
    const GailResult r = train_gail(*env, demos, o);
    EXPECT_EQ(calls, 10);
    EXPECT_EQ(evaluations, 3);  // past 128, 256 and at the end
    EXPECT_EQ(r.curve.steps, (std::vector<int64_t>{128, 256, 320}));
    EXPECT_EQ(r.rounds, 10);
    EXPECT_EQ(r.env_steps, 320);

    int seen = 0;
    o.ppo.progress = Progress([&](const ProgressReport&) { return ++seen < 2; });
    EXPECT_PIDAIL_ERROR(ErrorKind::cancelled, "cancelled GAIL at 64 of 320", train_gail(*env, demos, o));
}

TEST(GailOptions, BadOptionsAreRefusedByName) {
    const Dataset demos = cartpole_demos(1);
    const std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    GailOptions o = tiny_options();
    o.demo_batch_size = 0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.demo_batch_size is 0; expected 1 .. ",
                        train_gail(*env, demos, o));
    o.demo_batch_size = static_cast<int32_t>(demos.size()) + 1;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "(the demonstrations hold", train_gail(*env, demos, o));
    o = tiny_options();
    o.n_disc_updates_per_round = 0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.n_disc_updates_per_round is 0",
                        train_gail(*env, demos, o));
    o = tiny_options();
    o.disc_learning_rate = std::nan("");
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.disc_learning_rate is nan", train_gail(*env, demos, o));
    o = tiny_options();
    o.gen_replay_buffer_capacity = -1;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.gen_replay_buffer_capacity is -1",
                        train_gail(*env, demos, o));
    o = tiny_options();
    o.reward_net.hidden = {32, 0};
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.reward_net.network.hidden[1] is 0",
                        train_gail(*env, demos, o));
    o = tiny_options();
    o.ppo.n_steps = 0;
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "options.ppo.n_steps is 0", train_gail(*env, demos, o));
}

TEST(GailOptions, DemonstrationsMustMatchTheEnvsSpaces) {
    const Dataset cartpole = cartpole_demos(1);
    const std::unique_ptr<Env> lander = make_env("LunarLander-v3", nullptr);
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "the demonstrations (4 observation values, Discrete(2) actions)",
                        train_gail(*lander, cartpole, tiny_options()));
    const std::unique_ptr<Env> pendulum = make_env("Pendulum-v1", nullptr);
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "do not match the env's (3, Box(1))",
                        train_gail(*pendulum, cartpole, tiny_options()));
    const Dataset empty(cartpole.shape());
    const std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "demos is empty", train_gail(*env, empty, tiny_options()));
    // A demonstrated action outside the bounds: the generator can never take it, so the
    // discriminator would tell the two apart by it alone.
    DatasetShape box;
    box.obs_dim = 3;
    box.kind = ActionKind::continuous;
    box.action_dim = 1;
    Dataset outside(box);
    const std::vector<float> obs = {1, 0, 0, 0.9f, 0.1f, 0.5f, 0.8f, 0.2f, 1.0f};
    const std::vector<float> actions = {1.5f, -2.25f};
    const std::vector<float> rewards = {-1.0f, -1.0f};
    EpisodeInput e;
    e.steps = 2;
    e.obs = obs.data();
    e.continuous_actions = actions.data();
    e.rewards = rewards.data();
    outside.add_episode(e);
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "demos action [1][0] is -2.25, outside the env's bounds [-2, 2]",
                        train_gail(*pendulum, outside, tiny_options()));
}

TEST(GailPresets, CarryImitationsNumbers) {
    const GailOptions d = gail_preset("default");
    EXPECT_EQ(d.n_disc_updates_per_round, 2);
    EXPECT_EQ(d.disc_learning_rate, 1e-3);
    EXPECT_EQ(d.reward_net.hidden, (std::vector<int32_t>{32, 32}));
    EXPECT_EQ(d.ppo.n_steps, 2048);
    const GailOptions c = gail_preset("docs_cartpole");
    EXPECT_EQ(c.ppo.batch_size, 64);
    EXPECT_EQ(c.ppo.learning_rate, 4e-4);
    EXPECT_EQ(c.ppo.gamma, 0.95);
    EXPECT_EQ(c.ppo.n_epochs, 5);
    EXPECT_TRUE(c.reward_net.normalize_input);
    EXPECT_EQ(c.demo_batch_size, 1024);
    EXPECT_EQ(c.gen_replay_buffer_capacity, 512);
    EXPECT_EQ(c.n_disc_updates_per_round, 8);
    const GailOptions h = gail_preset("hopper");
    EXPECT_EQ(h.demo_batch_size, 128);
    EXPECT_EQ(h.ppo.n_steps * 8, 4096);
    EXPECT_EQ(h.ppo.batch_size, 512);
    EXPECT_EQ(h.ppo.policy_activation, Activation::relu);
    EXPECT_EQ(gail_preset("walker2d").n_disc_updates_per_round, 16);
    EXPECT_EQ(gail_preset("halfcheetah").demo_batch_size, 8192);
    EXPECT_EQ(gail_preset("ant").ppo.batch_size, 16);
    EXPECT_PIDAIL_ERROR(ErrorKind::not_found, "the presets are default, docs_cartpole", gail_preset("humanoid"));
}

}  // namespace
}  // namespace pidail
