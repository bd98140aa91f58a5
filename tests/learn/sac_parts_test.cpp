// SAC's parts, each against an independent computation: every hand-written
// gradient (the squashed Gaussian's, the critics' loss, the actor's loss
// through the squash and both critics, the temperature's loss) against
// central finite differences in double; the log-probability against its
// closed form; the soft targets against a direct computation (terminated
// samples bootstrap nothing); the Polyak update against its formula; the
// temperature moving towards the target entropy from either side; the
// replay ring; and the policy's deterministic action.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "core/random.hpp"
#include "learn/sac/continuous_replay.hpp"
#include "learn/sac/sac_agent.hpp"
#include "learn/sac/sac_losses.hpp"
#include "learn/sac/squashed_gaussian.hpp"
#include "learn/sac/twin_critic.hpp"

namespace pidail {
namespace {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

Matrix uniform_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng, double scale = 1.0) {
    Matrix m(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j) {
        for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = scale * (2.0 * rng.uniform01() - 1.0);
    }
    return m;
}

Matrix normal_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
    Matrix m(rows, cols);
    standard_normals(rng, m.data(), m.size());
    return m;
}

// Central difference of f at x with step h.
double numeric(const std::function<double()>& f, double& x, double h = 1e-6) {
    const double keep = x;
    x = keep + h;
    const double up = f();
    x = keep - h;
    const double down = f();
    x = keep;
    return (up - down) / (2 * h);
}

void expect_close(double analytic, double numeric_value, const char* what, size_t i, double tolerance = 1e-6) {
    EXPECT_NEAR(analytic, numeric_value, tolerance * (1.0 + std::fabs(numeric_value))) << what << " " << i;
}

constexpr int32_t kObs = 3;
constexpr int32_t kAct = 2;
constexpr int32_t kBatch = 6;

BasicSacBatch<double> random_batch(Rng& rng) {
    BasicSacBatch<double> b;
    b.obs = uniform_matrix(kObs, kBatch, rng);
    b.next_obs = uniform_matrix(kObs, kBatch, rng);
    b.actions = uniform_matrix(kAct, kBatch, rng, 0.9);
    b.rewards = uniform_matrix(kBatch, 1, rng);
    b.terminated = {0, 1, 0, 0, 1, 0};
    return b;
}

BasicMlp<double> actor(Activation a, Rng& rng) {
    BasicMlp<double> net({kObs, 7, 6, 2 * kAct}, a);
    net.initialise(Init::torch_linear, rng, 1.0);
    return net;
}

BasicTwinCritic<double> critic(Activation a, Rng& rng) {
    BasicTwinCritic<double> c(kObs, kAct, {7, 5}, a);
    c.initialise(rng);
    return c;
}

TEST(SquashedGaussian, GradientsMatchFiniteDifferencesIncludingTheClamp) {
    Rng rng(1, 0);
    Matrix head = uniform_matrix(2 * kAct, kBatch, rng, 1.5);
    head(kAct + 0, 1) = 3.0;    // above kLogStdMax: clamped, no gradient
    head(kAct + 1, 2) = -25.0;  // below kLogStdMin
    head(0, 3) = 12.0;          // a saturated tanh: the stable correction must stay finite
    const Matrix noise = normal_matrix(kAct, kBatch, rng);
    const Matrix w_action = uniform_matrix(kAct, kBatch, rng);
    const Vector w_log_prob = uniform_matrix(kBatch, 1, rng);
    SquashedSample<double> s;
    auto loss = [&] {
        squashed_sample<double>(head, noise, s);
        return (s.action.array() * w_action.array()).sum() + s.log_prob.dot(w_log_prob);
    };
    loss();
    ASSERT_TRUE(s.log_prob.allFinite());
    Matrix d_head;
    squashed_backward<double>(head, noise, s, w_action, w_log_prob, d_head);
    EXPECT_EQ(d_head(kAct + 0, 1), 0.0);
    EXPECT_EQ(d_head(kAct + 1, 2), 0.0);
    for (Eigen::Index i = 0; i < head.size(); ++i) {
        expect_close(d_head(i), numeric(loss, head.data()[i]), "head", static_cast<size_t>(i));
    }
}

// log pi(a|s) = log N(u; mean, std) - log(1 - tanh(u)^2), computed here
// directly where 1 - tanh^2 is representable, and the density of a
// integrating to 1 over (-1, 1).
TEST(SquashedGaussian, LogProbabilityMatchesTheClosedForm) {
    const double pi = 3.14159265358979323846;
    for (const double mean : {-1.3, 0.0, 0.4, 2.5}) {
        for (const double log_std : {-2.0, -0.5, 0.3}) {
            Matrix head(2, 1);
            head << mean, log_std;
            const double sd = std::exp(log_std);
            for (const double e : {-2.0, -0.3, 0.0, 1.1}) {
                Matrix noise(1, 1);
                noise << e;
                SquashedSample<double> s;
                squashed_sample<double>(head, noise, s);
                const double u = mean + sd * e;
                const double a = std::tanh(u);
                const double gauss = -0.5 * std::pow((u - mean) / sd, 2) - std::log(sd) - 0.5 * std::log(2 * pi);
                EXPECT_NEAR(s.log_prob(0), gauss - std::log(1.0 - a * a), 1e-12);
                EXPECT_NEAR(s.action(0, 0), a, 1e-15);
            }
            // The density of a, p(a) = exp(log pi), integrated over a in (-1, 1) as u runs
            // over the line (da = (1 - a^2) du): the squash correction keeps it a density.
            double integral = 0.0;
            const double step = 1e-3;
            for (double u = mean - 12 * sd; u <= mean + 12 * sd; u += step * sd) {
                Matrix noise(1, 1);
                noise << (u - mean) / sd;
                SquashedSample<double> s;
                squashed_sample<double>(head, noise, s);
                const double a = s.action(0, 0);
                integral += std::exp(s.log_prob(0)) * (1.0 - a * a) * step * sd;
            }
            EXPECT_NEAR(integral, 1.0, 1e-6) << mean << " " << log_std;
        }
    }
    // Far out, 1 - tanh(u)^2 rounds to 0 but its log is -2|u| + 2 log 2 + O(e^-2|u|).
    for (const double u : {-40.0, 25.0, 400.0}) {
        EXPECT_NEAR(log_one_minus_tanh_squared(u), -2.0 * std::fabs(u) + 2.0 * std::log(2.0), 1e-12);
        EXPECT_TRUE(std::isfinite(log_one_minus_tanh_squared(static_cast<float>(u))));
    }
    EXPECT_NEAR(log_one_minus_tanh_squared(0.7), std::log(1.0 - std::pow(std::tanh(0.7), 2)), 1e-15);
}

class SacGradients : public ::testing::TestWithParam<Activation> {};

TEST_P(SacGradients, CriticLossMatchesFiniteDifferences) {
    Rng rng(2, 0);
    BasicTwinCritic<double> q = critic(GetParam(), rng);
    const BasicSacBatch<double> batch = random_batch(rng);
    std::vector<double> targets(kBatch);
    for (double& y : targets) y = 2.0 * rng.uniform01() - 1.0;
    BasicSacLosses<double> losses;
    auto loss = [&] { return losses.critic_loss(q, batch, targets); };
    // Against the definition: 1/2 sum_k mean_j (Q_k - y)^2.
    const double value = loss();
    double direct = 0.0;
    for (int k = 0; k < 2; ++k) {
        for (Eigen::Index j = 0; j < kBatch; ++j)
            direct += std::pow(q.value(k)(0, j) - targets[static_cast<size_t>(j)], 2);
    }
    EXPECT_NEAR(value, 0.5 * direct / kBatch, 1e-14);
    for (int k = 0; k < 2; ++k) {
        loss();
        const std::vector<double> analytic = q.q(k).gradients();
        std::vector<double>& p = q.q(k).parameters();
        for (size_t i = 0; i < p.size(); ++i) expect_close(analytic[i], numeric(loss, p[i]), "critic parameter", i);
    }
}

TEST_P(SacGradients, ActorLossMatchesFiniteDifferencesThroughTheSquashAndBothCritics) {
    Rng rng(3, 0);
    BasicMlp<double> pi = actor(GetParam(), rng);
    BasicTwinCritic<double> q = critic(GetParam(), rng);
    const BasicSacBatch<double> batch = random_batch(rng);
    const Matrix noise = normal_matrix(kAct, kBatch, rng);
    const double alpha = 0.3;
    BasicSacLosses<double> losses;
    {
        // Q_2's output bias moved by the median of Q_1 - Q_2 on the sampled actions, so that each
        // critic is the smaller one for about half of the batch.
        const SquashedSample<double>& s = losses.sample_policy(pi, batch.obs, noise);
        q.forward(batch.obs, s.action);
        std::vector<double> gaps;
        for (Eigen::Index j = 0; j < kBatch; ++j) gaps.push_back(q.value(0)(0, j) - q.value(1)(0, j));
        std::sort(gaps.begin(), gaps.end());
        q.q(1).biases(q.q(1).layers() - 1)(0) += 0.5 * (gaps[kBatch / 2 - 1] + gaps[kBatch / 2]);
    }
    auto loss = [&] {
        losses.sample_policy(pi, batch.obs, noise);
        return losses.actor_loss(pi, q, batch.obs, alpha);
    };
    // The critics' gradients must stay as they were: the actor's loss reads them, it does not train them.
    std::vector<double> sentinel(q.q(0).gradients().size(), 7.0);
    q.q(0).gradients() = sentinel;
    q.q(1).gradients() = std::vector<double>(q.q(1).gradients().size(), 7.0);
    const double value = loss();
    EXPECT_EQ(q.q(0).gradients(), sentinel);
    EXPECT_EQ(q.q(1).gradients()[0], 7.0);
    // Against the definition, with the minimum taken by both critics on the sampled actions.
    const SquashedSample<double>& s = losses.sample_policy(pi, batch.obs, noise);
    q.forward(batch.obs, s.action);
    int first_smaller = 0;
    double direct = 0.0;
    for (Eigen::Index j = 0; j < kBatch; ++j) {
        direct += alpha * s.log_prob(j) - std::min(q.value(0)(0, j), q.value(1)(0, j));
        first_smaller += q.value(0)(0, j) <= q.value(1)(0, j) ? 1 : 0;
    }
    EXPECT_NEAR(value, direct / kBatch, 1e-14);
    EXPECT_GT(first_smaller, 0);  // both critics carry some of the gradient
    EXPECT_LT(first_smaller, kBatch);
    loss();
    const std::vector<double> analytic = pi.gradients();
    std::vector<double>& p = pi.parameters();
    for (size_t i = 0; i < p.size(); ++i) expect_close(analytic[i], numeric(loss, p[i]), "actor parameter", i);
}

TEST_P(SacGradients, CriticsActionGradientMatchesFiniteDifferences) {
    Rng rng(4, 0);
    BasicTwinCritic<double> q = critic(GetParam(), rng);
    const Matrix obs = uniform_matrix(kObs, kBatch, rng);
    Matrix actions = uniform_matrix(kAct, kBatch, rng);
    const Matrix w1 = uniform_matrix(1, kBatch, rng);
    const Matrix w2 = uniform_matrix(1, kBatch, rng);
    auto loss = [&] {
        q.forward(obs, actions);
        return (q.value(0).array() * w1.array()).sum() + (q.value(1).array() * w2.array()).sum();
    };
    loss();
    Matrix d_actions;
    q.action_gradient(w1, w2, d_actions);
    for (Eigen::Index i = 0; i < actions.size(); ++i) {
        expect_close(d_actions(i), numeric(loss, actions.data()[i]), "action", static_cast<size_t>(i));
    }
}

INSTANTIATE_TEST_SUITE_P(Activations, SacGradients, ::testing::Values(Activation::tanh, Activation::relu));

TEST(SacLosses, TemperatureLossAndItsGradient) {
    Rng rng(5, 0);
    const Vector log_prob = uniform_matrix(kBatch, 1, rng, 3.0);
    double log_alpha = -0.7;
    double grad = 0.0;
    auto loss = [&] { return BasicSacLosses<double>::temperature_loss(log_alpha, log_prob, -2.0, &grad); };
    EXPECT_NEAR(loss(), -log_alpha * (log_prob.mean() - 2.0), 1e-15);
    const double analytic = grad;
    expect_close(analytic, numeric(loss, log_alpha), "log_alpha", 0);
}

// y = r + gamma (1 - terminated) (min_k Q'_k(s', a') - alpha log pi(a'|s')):
// terminated samples are their reward alone; the others bootstrap.
TEST(SacLosses, SoftTargetsBootstrapUnlessTerminated) {
    Rng rng(6, 0);
    BasicMlp<double> pi = actor(Activation::relu, rng);
    BasicTwinCritic<double> target = critic(Activation::relu, rng);
    const BasicSacBatch<double> batch = random_batch(rng);
    const Matrix noise = normal_matrix(kAct, kBatch, rng);
    BasicSacLosses<double> losses;
    std::vector<double> y;
    losses.soft_targets(pi, target, batch, noise, 0.9, 0.2, y);
    SquashedSample<double> s;
    squashed_sample<double>(pi.forward(batch.next_obs), noise, s);
    target.forward(batch.next_obs, s.action);
    for (Eigen::Index j = 0; j < kBatch; ++j) {
        const double soft = std::min(target.value(0)(0, j), target.value(1)(0, j)) - 0.2 * s.log_prob(j);
        const double expected = batch.rewards(j) + (batch.terminated[static_cast<size_t>(j)] ? 0.0 : 0.9 * soft);
        EXPECT_NEAR(y[static_cast<size_t>(j)], expected, 1e-14) << j;
    }
    EXPECT_EQ(y[1], batch.rewards(1));
}

SacBatch float_batch(Rng& rng, int32_t obs_dim, int32_t act_dim, int32_t size) {
    SacBatch b;
    b.obs = uniform_matrix(obs_dim, size, rng).cast<float>();
    b.next_obs = uniform_matrix(obs_dim, size, rng).cast<float>();
    b.actions = uniform_matrix(act_dim, size, rng, 0.9).cast<float>();
    b.rewards = uniform_matrix(size, 1, rng).cast<float>();
    b.terminated.assign(static_cast<size_t>(size), 0);
    b.terminated[0] = 1;
    return b;
}

SacOptions small_options() {
    SacOptions o;
    o.hidden = {16, 16};
    return o;
}

TEST(SacAgent, PolyakAveragesTheTargetsWhenDue) {
    SacOptions o = small_options();
    o.target_tau = 0.05;
    o.target_update = 3;
    Rng rng(7, 0);
    SacAgent agent(4, 2, o, -2.0, rng);
    EXPECT_EQ(agent.target().q(0).parameters(), agent.critic().q(0).parameters());  // copied at the start
    const SacBatch batch = float_batch(rng, 4, 2, 32);
    const std::vector<float> start0 = agent.target().q(0).parameters();
    const std::vector<float> start1 = agent.target().q(1).parameters();
    agent.update(batch, rng);
    agent.update(batch, rng);
    EXPECT_EQ(agent.target().q(0).parameters(), start0);  // not yet due
    EXPECT_EQ(agent.target().q(1).parameters(), start1);
    agent.update(batch, rng);
    for (int k = 0; k < 2; ++k) {
        const std::vector<float>& start = k == 0 ? start0 : start1;
        const std::vector<float>& online = agent.critic().q(k).parameters();
        const std::vector<float>& target = agent.target().q(k).parameters();
        for (size_t i = 0; i < target.size(); ++i) {
            const double expected = 0.05 * static_cast<double>(online[i]) + 0.95 * static_cast<double>(start[i]);
            ASSERT_NEAR(target[i], expected, 1e-6 * (1.0 + std::fabs(expected))) << k << " " << i;
        }
    }
    EXPECT_NE(agent.target().q(1).parameters(), agent.critic().q(1).parameters());
}

// The temperature rises while the policy's entropy is below the target and
// falls while it is above; a fixed one stays.
TEST(SacAgent, TheTemperatureMovesTowardsTheTargetEntropy) {
    Rng rng(8, 0);
    const SacBatch batch = float_batch(rng, 3, 2, 64);
    for (const double target : {-50.0, 50.0}) {
        SacOptions o = small_options();
        o.learning_rate = 1e-2;
        Rng r(9, 0);
        SacAgent agent(3, 2, o, target, r);
        EXPECT_EQ(agent.alpha(), 1.0);
        for (int i = 0; i < 20; ++i) agent.update(batch, r);
        if (target > 0) {
            EXPECT_GT(agent.alpha(), 1.1) << "entropy below the target: alpha must rise";
        } else {
            EXPECT_LT(agent.alpha(), 0.9) << "entropy above the target: alpha must fall";
        }
    }
    SacOptions fixed = small_options();
    fixed.learn_ent_coef = false;
    fixed.ent_coef = 0.2;
    Rng r(10, 0);
    SacAgent agent(3, 2, fixed, 50.0, r);
    for (int i = 0; i < 5; ++i) EXPECT_EQ(agent.update(batch, r).alpha, 0.2);
    EXPECT_EQ(agent.alpha(), 0.2);
}

TEST(SacAgent, ExploresInsideTheSquashAndActsByTheMean) {
    SacOptions o = small_options();
    Rng rng(11, 0);
    SacAgent agent(3, 2, o, -2.0, rng);
    const float obs[3] = {0.2f, -0.4f, 0.9f};
    float a[2];
    float b[2];
    agent.explore(obs, rng, a);
    agent.explore(obs, rng, b);
    EXPECT_NE(a[0], b[0]);  // a sample, not the mean
    for (const float v : {a[0], a[1], b[0], b[1]}) EXPECT_TRUE(v >= -1.0f && v <= 1.0f);
    // The policy: tanh of the actor's mean outputs onto the bounds.
    const Space box = Space::box({-2.0f, 0.0f}, {2.0f, 1.0f});
    const std::unique_ptr<MlpPolicy> policy = agent.to_policy(box);
    EXPECT_EQ(policy->network().outputs(), 2);
    std::vector<float> scratch(static_cast<size_t>(agent.actor().scratch_size()));
    float head[4];
    agent.actor().forward_one(obs, head, scratch.data());
    float action[2];
    policy->act(obs, action);
    EXPECT_NEAR(action[0], -2.0f + (std::tanh(head[0]) + 1.0f) * 2.0f, 1e-5f);
    EXPECT_NEAR(action[1], (std::tanh(head[1]) + 1.0f) * 0.5f, 1e-5f);
}

TEST(ContinuousReplay, KeepsTheNewestTransitionsAndSamplesThemUniformly) {
    ContinuousReplay replay(2, 1, 4);
    for (int i = 0; i < 6; ++i) {
        const float obs[2] = {static_cast<float>(i), 0.0f};
        const float next[2] = {static_cast<float>(i + 1), 0.0f};
        const float action = 0.1f * static_cast<float>(i);
        EXPECT_EQ(replay.add(obs, &action, static_cast<float>(10 * i), next, i == 5), i % 4);
    }
    EXPECT_EQ(replay.size(), 4);
    EXPECT_EQ(replay.obs(0)[0], 4.0f);  // slots 0 and 1 overwritten by transitions 4 and 5
    EXPECT_TRUE(replay.terminated(1));
    EXPECT_FALSE(replay.terminated(2));
    UniformReplaySource source(replay);
    EXPECT_TRUE(source.ready(256));
    Rng rng(12, 0);
    SacBatch b;
    source.sample(rng, 4000, b);
    std::vector<int> seen(6, 0);
    for (Eigen::Index j = 0; j < b.size(); ++j) {
        const int i = static_cast<int>(b.obs(0, j));
        ++seen[static_cast<size_t>(i)];
        EXPECT_EQ(b.next_obs(0, j), static_cast<float>(i + 1));
        EXPECT_EQ(b.rewards(j), static_cast<float>(10 * i));
        EXPECT_FLOAT_EQ(b.actions(0, j), 0.1f * static_cast<float>(i));
        EXPECT_EQ(b.terminated[static_cast<size_t>(j)], i == 5 ? 1 : 0);
    }
    EXPECT_EQ(seen[0] + seen[1], 0);
    for (int i = 2; i < 6; ++i) EXPECT_NEAR(seen[static_cast<size_t>(i)], 1000, 120) << i;
    ContinuousReplay empty(2, 1, 4);
    EXPECT_FALSE(UniformReplaySource(empty).ready(1));
}

}  // namespace
}  // namespace pidail
