// PPO's parts: the loss's hand-written gradients against finite
// differences in double precision (actor, log-std, critic; discrete and
// continuous), GAE against hand-computed values with a truncation and a
// termination, the schedules, the running normalisation, the rollout's
// truncation bootstraps, bit-for-bit determinism at 1 and 2 threads, the
// staged trainer, and bad options.
#include "learn/ppo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "env/registry.hpp"
#include "learn/ppo_model.hpp"
#include "learn/ppo_rollout.hpp"
#include "learn/ppo_trainer.hpp"
#include "learn/running_norm.hpp"

namespace pidail {
namespace {

using MatrixD = BasicMlp<double>::Matrix;

double uniform(Rng& rng, double lo, double hi) {
    return lo + (hi - lo) * rng.uniform01();
}

// A minibatch whose ratios and value steps lie well inside or well outside
// the clip ranges (log-ratio offsets of +-0.05 and +-0.6 against a clip
// range of 0.2; value steps of +-0.1 and +-1 against 0.3), so a
// finite-difference step never crosses a kink.
PpoMinibatch<double> make_batch(ActorCritic<double>& m, int64_t b, Rng& rng) {
    PpoMinibatch<double> batch;
    const int32_t obs_dim = m.actor().inputs();
    batch.obs.resize(obs_dim, b);
    for (int64_t j = 0; j < b; ++j) {
        for (int32_t i = 0; i < obs_dim; ++i) batch.obs(i, j) = uniform(rng, -1.5, 1.5);
    }
    const MatrixD out = m.actor().forward(batch.obs);
    const MatrixD values = m.critic().forward(batch.obs);
    const int32_t k = m.outputs();
    batch.actions.resize(m.discrete() ? 1 : k, b);
    const double offsets[4] = {-0.6, -0.05, 0.05, 0.6};
    const double value_steps[4] = {-1.0, -0.1, 0.1, 1.0};
    for (int64_t j = 0; j < b; ++j) {
        double lp = 0.0;
        std::vector<double> z(static_cast<size_t>(k));
        for (int32_t i = 0; i < k; ++i) z[static_cast<size_t>(i)] = out(i, j);
        if (m.discrete()) {
            const auto a = static_cast<int32_t>(rng.below(static_cast<uint64_t>(k)));
            batch.actions(0, j) = a;
            lp = categorical_log_prob(z.data(), k, a);
        } else {
            std::vector<double> a(static_cast<size_t>(k));
            std::vector<double> ls(static_cast<size_t>(k));
            for (int32_t i = 0; i < k; ++i) {
                a[static_cast<size_t>(i)] = z[static_cast<size_t>(i)] + uniform(rng, -1.0, 1.0);
                batch.actions(i, j) = a[static_cast<size_t>(i)];
                ls[static_cast<size_t>(i)] = m.log_std()(i);
            }
            lp = gaussian_log_prob(z.data(), ls.data(), a.data(), k);
        }
        batch.old_log_prob.push_back(lp - offsets[j % 4]);
        batch.old_values.push_back(values(0, j) - value_steps[(j / 4) % 4]);
        batch.advantages.push_back(uniform(rng, -2.0, 2.0));
        batch.returns.push_back(uniform(rng, -1.0, 1.0));
    }
    return batch;
}

// Every parameter's analytic derivative against a central difference.
void check_gradients(ActorCritic<double>& m, const PpoMinibatch<double>& batch, const PpoLossSettings& s) {
    ppo_loss(m, batch, s);
    const std::vector<double> ga = m.actor().gradients();
    const std::vector<double> gc = m.critic().gradients();
    const Eigen::VectorXd gl = m.log_std_gradient();
    const double h = 1e-6;
    auto loss = [&] { return ppo_loss(m, batch, s).total; };
    auto central = [&](double& p) {
        const double saved = p;
        p = saved + h;
        const double up = loss();
        p = saved - h;
        const double down = loss();
        p = saved;
        return (up - down) / (2 * h);
    };
    auto expect_close = [](double analytic, double numeric, const char* what, size_t i) {
        EXPECT_NEAR(analytic, numeric, 1e-7 + 1e-5 * std::abs(numeric)) << what << "[" << i << "]";
    };
    double biggest = 0.0;
    for (size_t i = 0; i < ga.size(); ++i) {
        expect_close(ga[i], central(m.actor().parameters()[i]), "actor", i);
        biggest = std::max(biggest, std::abs(ga[i]));
    }
    for (size_t i = 0; i < gc.size(); ++i) expect_close(gc[i], central(m.critic().parameters()[i]), "critic", i);
    for (Eigen::Index i = 0; i < gl.size(); ++i) {
        expect_close(gl(i), central(m.log_std()(i)), "log_std", static_cast<size_t>(i));
    }
    EXPECT_GT(biggest, 1e-4);  // the check saw real gradients
}

PpoLossSettings every_term() {
    PpoLossSettings s;
    s.clip_range = 0.2;
    s.clip_range_vf = 0.3;
    s.ent_coef = 0.05;
    s.vf_coef = 0.7;
    s.normalize_advantage = true;
    return s;
}

TEST(PpoLoss, GradientsMatchFiniteDifferencesForDiscreteActions) {
    Rng rng(3);
    ActorCritic<double> m(3, Space::discrete(4), {6, 5}, Activation::tanh, {5, 4}, Activation::tanh, 0.0);
    m.initialise(rng);
    // Larger output weights than SB3's 0.01 gain, so the logits differ.
    for (double& p : m.actor().parameters()) p *= 3.0;
    const PpoMinibatch<double> batch = make_batch(m, 16, rng);
    check_gradients(m, batch, every_term());
    PpoLossSettings plain = every_term();
    plain.clip_range_vf = 0.0;
    plain.normalize_advantage = false;
    check_gradients(m, batch, plain);
}

TEST(PpoLoss, GradientsMatchFiniteDifferencesForGaussianActions) {
    Rng rng(4);
    ActorCritic<double> m(4, Space::box({-1, -1}, {1, 1}), {5, 5}, Activation::tanh, {6}, Activation::tanh, -0.3);
    m.initialise(rng);
    for (double& p : m.actor().parameters()) p *= 3.0;
    m.log_std()(1) = 0.2;
    const PpoMinibatch<double> batch = make_batch(m, 16, rng);
    check_gradients(m, batch, every_term());
}

TEST(PpoLoss, ClippedSamplesAreCountedAndTheLossAddsUp) {
    Rng rng(5);
    ActorCritic<double> m(3, Space::discrete(2), {4}, Activation::tanh, {4}, Activation::tanh, 0.0);
    m.initialise(rng);
    const PpoMinibatch<double> batch = make_batch(m, 16, rng);
    const PpoLossSettings s = every_term();
    const PpoLossTerms t = ppo_loss(m, batch, s);
    EXPECT_DOUBLE_EQ(t.clip_fraction, 0.5);  // the +-0.6 log-ratios
    EXPECT_NEAR(t.total, t.policy + s.ent_coef * t.entropy + s.vf_coef * t.value, 1e-12);
    EXPECT_LT(t.entropy, 0.0);  // -H of a near-uniform categorical
    EXPECT_GT(t.approx_kl, 0.0);
}

// A rollout of one copy and five steps by hand: step 1 is cut off by the
// time limit (its reward carries gamma * V(next) = 0.9 * 2), step 3 ends in a
// terminal state.
TEST(PpoGae, MatchesHandComputedAdvantagesAcrossATruncationAndATermination) {
    Rollout r;
    r.resize(5, 1, 1, 1);
    r.values = {0.5, 0.6, 0.7, 0.8, 0.9};
    r.last_values = {1.0};
    r.valid.assign(5, 1);
    r.truncated[1] = 1;
    r.terminated[3] = 1;
    std::vector<double> rewards = {1, 2 + 0.9 * 2.0, 3, 4, 5};
    std::vector<double> adv, ret;
    compute_gae(r, rewards, 0.9, 0.8, adv, ret);
    // delta_4 = 5 + 0.9 * 1 - 0.9; delta_3 = 4 - 0.8 (terminal); delta_2 = 3 + 0.9 * 0.8 - 0.7;
    // delta_1 = 3.8 - 0.6 (the chain stops); delta_0 = 1 + 0.9 * 0.6 - 0.5.
    const std::vector<double> want = {1.04 + 0.72 * 3.2, 3.2, 3.02 + 0.72 * 3.2, 3.2, 5.0};
    for (size_t i = 0; i < 5; ++i) {
        EXPECT_NEAR(adv[i], want[i], 1e-12) << i;
        EXPECT_NEAR(ret[i], want[i] + r.values[i], 1e-12) << i;
    }
}

// Two copies; copy 1's episode terminates at step 0, so step 1 is its
// vector env's reset step: no transition, and no link across it.
TEST(PpoGae, SkipsAVectorEnvsResetSteps) {
    Rollout r;
    r.resize(3, 2, 1, 1);
    r.values = {1.0, 2.0, 1.0, 0.0, 1.0, 3.0};  // slot = step * 2 + copy
    r.last_values = {1.0, 4.0};
    r.valid = {1, 1, 1, 0, 1, 1};
    r.terminated[1] = 1;
    const std::vector<double> rewards = {1, 1, 1, 99, 1, 1};
    std::vector<double> adv, ret;
    compute_gae(r, rewards, 0.5, 1.0, adv, ret);
    // Copy 0: deltas 0.5, 0.5, 0.5 -> A = 0.5 + 0.5 (0.5 + 0.5 * 0.5), ...
    EXPECT_NEAR(adv[4], 0.5, 1e-12);
    EXPECT_NEAR(adv[2], 0.75, 1e-12);
    EXPECT_NEAR(adv[0], 0.875, 1e-12);
    // Copy 1: step 2 bootstraps from the last value (1 + 2 - 3 = 0); step 1 is empty; step 0 is terminal.
    EXPECT_NEAR(adv[5], 0.0, 1e-12);
    EXPECT_EQ(adv[3], 0.0);
    EXPECT_NEAR(adv[1], -1.0, 1e-12);
}

TEST(PpoSchedule, LinearFallsToZeroAndStopsThere) {
    EXPECT_DOUBLE_EQ(scheduled(1e-3, ScheduleShape::constant, 0.25), 1e-3);
    EXPECT_DOUBLE_EQ(scheduled(1e-3, ScheduleShape::linear, 1.0), 1e-3);
    EXPECT_DOUBLE_EQ(scheduled(1e-3, ScheduleShape::linear, 0.25), 2.5e-4);
    EXPECT_DOUBLE_EQ(scheduled(0.2, ScheduleShape::linear, -0.01), 0.0);
}

TEST(PpoNormalisation, RunningStatisticsEqualTheWholeSampleWithThePrior) {
    RunningMeanStd rms(2);
    const std::vector<float> a = {1, 10, 2, 20, 3, 30};
    const std::vector<float> b = {-4, 5, 6, -7};
    rms.update(a.data(), 3);
    rms.update(b.data(), 2);
    // All five rows at once, with the prior's count 1e-4 at mean 0, variance 1.
    for (int j = 0; j < 2; ++j) {
        std::vector<double> x;
        for (int i = 0; i < 3; ++i) x.push_back(a[static_cast<size_t>(2 * i + j)]);
        for (int i = 0; i < 2; ++i) x.push_back(b[static_cast<size_t>(2 * i + j)]);
        const double n = 1e-4 + 5;
        double mean = 0;
        for (const double v : x) mean += v;
        mean /= n;
        double m2 = 1e-4 * (1.0 + mean * mean);
        for (const double v : x) m2 += (v - mean) * (v - mean);
        EXPECT_NEAR(rms.mean()[static_cast<size_t>(j)], mean, 1e-10);
        EXPECT_NEAR(rms.var()[static_cast<size_t>(j)], m2 / n, 1e-9);
    }
    EXPECT_NEAR(rms.count(), 5.0001, 1e-12);
}

TEST(PpoNormalisation, ObservationsAreStandardisedAndClipped) {
    ObservationNormalizer norm(1, 10.0);
    const std::vector<float> x = {1, 3, 1, 3};
    norm.update(x.data(), 4);  // mean ~2, variance ~1
    float z = 0;
    const float three = 3;
    norm.normalize(&three, &z);
    EXPECT_NEAR(z, 1.0, 1e-3);
    const float far = 1000;
    norm.normalize(&far, &z);
    EXPECT_EQ(z, 10.0f);
    EXPECT_NEAR(norm.std()[0], 1.0, 1e-3);
}

TEST(PpoNormalisation, RewardsAreScaledByTheDiscountedReturnsSpread) {
    RewardNormalizer norm(1, 0.5, 1e6);  // no clipping here: the first scales are tiny
    RunningMeanStd returns(1);
    const uint8_t on = 1;
    const double seq[4] = {1, 1, 1, 1};
    const uint8_t ends[4] = {0, 1, 0, 0};
    double ret = 0;
    for (int t = 0; t < 4; ++t) {
        ret = ret * 0.5 + seq[t];
        returns.update(&ret, 1);
        double r = seq[t];
        norm.step(&r, &on, &ends[t]);
        EXPECT_NEAR(r, seq[t] / std::sqrt(returns.var()[0] + 1e-8), 1e-12) << t;
        if (ends[t] != 0) ret = 0;
    }
    RewardNormalizer clipped(1, 0.0, 0.5);
    double big = 1000;
    clipped.step(&big, &on, &on);
    EXPECT_EQ(big, 0.5);
}

// A host-like env: obs is the step count, reward 1 per step, cut off by
// the time limit after `limit` steps, terminating when the action is 1
// and terminate_on_one.
class CountingEnv final : public Env {
public:
    CountingEnv(int32_t limit, bool terminate_on_one)
        : Env(Space::box({-100}, {100}), Space::discrete(2), limit), terminate_(terminate_on_one) {}

protected:
    void reset_model(uint64_t, float* obs) override {
        t_ = 0;
        obs[0] = 0;
    }
    StepResult step_model(const float*, int32_t a, float* obs) override {
        obs[0] = static_cast<float>(++t_);
        StepResult r;
        r.reward = 1.0;
        r.terminated = terminate_ && a == 1;
        return r;
    }
    size_t model_state_size() const override { return 0; }
    void model_state(double*) const override {}
    void set_model_state(const double*, size_t, int64_t, bool) override {}

private:
    bool terminate_;
    int t_ = 0;
};

PpoOptions tiny_options() {
    PpoOptions o;
    o.policy_hidden = {8};
    o.value_hidden = {8};
    o.n_steps = 12;
    o.batch_size = 6;
    o.n_epochs = 2;
    o.total_steps = 24;
    o.seed = 9;
    return o;
}

TEST(PpoRollout, BootstrapsCutOffEpisodesWithTheirNextValueAndNotTerminalOnes) {
    CountingEnv env(3, false);
    PpoOptions o = tiny_options();
    o.gamma = 0.9;
    PpoTrainer trainer(env, o);
    trainer.collect();
    const Rollout& r = trainer.rollout();
    EXPECT_EQ(r.valid_count(), 12);
    for (int64_t s = 0; s < r.slots(); ++s) {
        const auto i = static_cast<size_t>(s);
        EXPECT_EQ(r.raw_obs[i], static_cast<float>(s % 3));
        EXPECT_EQ(r.raw_next_obs[i], static_cast<float>(s % 3 + 1));
        EXPECT_EQ(r.truncated[i], s % 3 == 2 ? 1 : 0);
        if (s % 3 != 2) {
            EXPECT_EQ(r.truncation_bootstrap[i], 0.0);
            continue;
        }
        // gamma * V(3), with the critic of now (unchanged since collecting).
        Eigen::MatrixXf x(1, 1);
        x(0, 0) = 3.0f;
        const double v = static_cast<double>(trainer.model().critic().forward(x)(0, 0));
        EXPECT_NEAR(r.truncation_bootstrap[i], 0.9 * v, 1e-9);
        EXPECT_NE(v, 0.0);
    }
    CountingEnv ends(100, true);
    PpoTrainer other(ends, o);
    other.collect();
    for (int64_t s = 0; s < other.rollout().slots(); ++s) {
        EXPECT_EQ(other.rollout().truncation_bootstrap[static_cast<size_t>(s)], 0.0);
        EXPECT_EQ(other.rollout().truncated[static_cast<size_t>(s)], 0);
    }
}

// GAIL's loop: collect, relabel from the transitions, update.
TEST(PpoTrainer, RunsInStagesWithARewardFunctionOfTheTransitions) {
    CountingEnv env(4, false);
    PpoTrainer trainer(env, tiny_options());
    int rounds = 0;
    while (!trainer.finished()) {
        trainer.collect();
        EXPECT_PIDAIL_ERROR(ErrorKind::state, "collect() again", trainer.collect());
        trainer.relabel([](const Rollout& r, std::vector<double>& rewards) {
            for (int64_t s = 0; s < r.slots(); ++s) {
                const auto i = static_cast<size_t>(s);
                rewards[i] = static_cast<double>(r.raw_next_obs[i] - r.raw_obs[i] + r.actions[i]) +
                             (r.truncated[i] != 0 ? 10.0 : 0.0);
            }
        });
        EXPECT_EQ(trainer.rollout().rewards[3], 11.0 + static_cast<double>(trainer.rollout().actions[3]));
        EXPECT_EQ(trainer.rollout().env_rewards[3], 1.0);
        trainer.update();
        ++rounds;
    }
    EXPECT_EQ(rounds, 2);
    EXPECT_PIDAIL_ERROR(ErrorKind::state, "update() needs a rollout", trainer.update());
    const PpoResult r = trainer.finish();
    EXPECT_EQ(r.env_steps, 24);
    EXPECT_EQ(r.updates, 2 * 2 * 2);  // rollouts x epochs x minibatches
}

std::vector<float> lunar_lander_weights(int32_t threads, uint64_t seed, bool normalise) {
    std::vector<std::unique_ptr<Env>> envs;
    for (int i = 0; i < 10; ++i) envs.push_back(make_env("LunarLander-v3", nullptr));
    VectorEnv vec(std::move(envs), threads);
    EXPECT_EQ(vec.threads(), threads);
    PpoOptions o;
    o.policy_hidden = {16, 16};
    o.value_hidden = {16};
    o.n_steps = 16;
    o.batch_size = 32;
    o.n_epochs = 2;
    o.total_steps = 480;
    o.normalize_observations = normalise;
    o.normalize_rewards = normalise;
    o.seed = seed;
    const PpoResult r = train_ppo(vec, o);
    std::vector<float> w = r.policy->network().parameters();
    w.insert(w.end(), r.policy->obs_mean().begin(), r.policy->obs_mean().end());
    w.insert(w.end(), r.policy->obs_std().begin(), r.policy->obs_std().end());
    return w;
}

TEST(PpoDeterminism, SameSeedSameWeightsBitForBitAtOneAndTwoThreads) {
    const std::vector<float> one = lunar_lander_weights(1, 4, true);
    const std::vector<float> two = lunar_lander_weights(2, 4, true);
    ASSERT_EQ(one.size(), two.size());
    for (size_t i = 0; i < one.size(); ++i) ASSERT_EQ(std::memcmp(&one[i], &two[i], sizeof(float)), 0) << i;
    EXPECT_NE(lunar_lander_weights(1, 5, true), one);
    EXPECT_EQ(lunar_lander_weights(1, 4, false), lunar_lander_weights(2, 4, false));
}

TEST(PpoDeterminism, ContinuousActionsOnOneEnvRepeatBitForBit) {
    auto run = [] {
        std::unique_ptr<Env> env = make_env("Pendulum-v1", nullptr);
        PpoOptions o = tiny_options();
        o.n_steps = 64;
        o.batch_size = 16;
        o.total_steps = 256;
        o.normalize_observations = true;
        const PpoResult r = train_ppo(*env, o);
        std::vector<float> w = r.policy->network().parameters();
        w.insert(w.end(), r.policy->log_std().begin(), r.policy->log_std().end());
        EXPECT_NE(r.policy->log_std()[0], 0.0f);  // log-std learnt
        return w;
    };
    EXPECT_EQ(run(), run());
}

TEST(PpoProgress, ReportsEveryRolloutAndCancels) {
    std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    std::unique_ptr<Env> eval = make_env("CartPole-v1", nullptr);
    PpoOptions o = tiny_options();
    o.total_steps = 60;
    o.eval_env = eval.get();
    o.eval_every = 24;
    o.eval_episodes = 2;
    std::vector<int64_t> done;
    std::vector<int32_t> metrics;
    o.progress = Progress([&](const ProgressReport& r) {
        done.push_back(r.done);
        metrics.push_back(r.n_metrics);
        EXPECT_STREQ(r.stage, "ppo");
        EXPECT_STREQ(r.metric_names[6], "train_return");
        return true;
    });
    const PpoResult r = train_ppo(*env, o);
    EXPECT_EQ(done, (std::vector<int64_t>{12, 24, 36, 48, 60}));
    EXPECT_EQ(metrics, (std::vector<int32_t>{7, 8, 7, 8, 8}));
    EXPECT_EQ(r.curve.steps, (std::vector<int64_t>{24, 48, 60}));
    o.progress = Progress([](const ProgressReport& p) { return p.done < 24; });
    EXPECT_PIDAIL_ERROR(ErrorKind::cancelled, "cancelled PPO at 24", train_ppo(*env, o));
}

TEST(PpoOptions, BadValuesAreRefusedByName) {
    std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    std::unique_ptr<Env> other = make_env("Pendulum-v1", nullptr);
    struct Case {
        std::function<void(PpoOptions&)> change;
        const char* message;
    };
    const std::vector<Case> cases = {
        {[](PpoOptions& o) { o.policy_hidden = {}; }, "def.policy_network.n_hidden is 0"},
        {[](PpoOptions& o) {
             o.value_hidden = {64, 0};
         },
         "def.value_network.hidden[1] is 0"},
        {[](PpoOptions& o) { o.total_steps = -1; }, "def.total_steps is -1"},
        {[](PpoOptions& o) { o.n_steps = 0; }, "def.n_steps is 0"},
        {[](PpoOptions& o) { o.n_steps = 1; }, "normalize_advantage needs rollouts of 2"},
        {[](PpoOptions& o) { o.batch_size = 1; }, "def.batch_size is 1"},
        {[](PpoOptions& o) { o.n_epochs = 0; }, "def.n_epochs is 0"},
        {[](PpoOptions& o) { o.learning_rate = 0; }, "def.optimizer.learning_rate is 0"},
        {[](PpoOptions& o) { o.learning_rate = NAN; }, "def.optimizer.learning_rate is nan"},
        {[](PpoOptions& o) { o.max_grad_norm = -1; }, "def.optimizer.max_grad_norm is -1"},
        {[](PpoOptions& o) { o.gamma = 1.5; }, "def.gamma is 1.5"},
        {[](PpoOptions& o) { o.gae_lambda = -0.1; }, "def.gae_lambda is -0.1"},
        {[](PpoOptions& o) { o.clip_range = 0; }, "def.clip_range is 0"},
        {[](PpoOptions& o) { o.clip_range_vf = -0.2; }, "def.clip_range_vf is -0.2"},
        {[](PpoOptions& o) { o.ent_coef = INFINITY; }, "def.ent_coef is inf"},
        {[](PpoOptions& o) { o.vf_coef = -1; }, "def.vf_coef is -1"},
        {[](PpoOptions& o) { o.target_kl = -1; }, "def.target_kl is -1"},
        {[](PpoOptions& o) { o.log_std_init = 50; }, "def.log_std_init is 50"},
        {[](PpoOptions& o) { o.clip_observations = 0; }, "def.clip_observations is 0"},
        {[](PpoOptions& o) { o.clip_rewards = NAN; }, "def.clip_rewards is nan"},
        {[&](PpoOptions& o) { o.eval_env = env.get(); }, "def.eval.env is the training env"},
        {[&](PpoOptions& o) {
             o.eval_env = other.get();
             o.eval_episodes = 0;
         },
         "def.eval.episodes is 0"},
    };
    for (const Case& c : cases) {
        PpoOptions o;
        c.change(o);
        EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, c.message, train_ppo(*env, o, "def"));
    }
    PpoOptions o;
    o.eval_env = other.get();
    EXPECT_PIDAIL_ERROR(ErrorKind::shape, "does not match the training env", train_ppo(*env, o, "def"));
}

}  // namespace
}  // namespace pidail
