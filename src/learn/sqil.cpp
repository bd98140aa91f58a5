// SQIL as soft Q-learning: reward 1 for every demonstrated transition and
// 0 for the agent's own, half of every batch from each, targets
// r + gamma * alpha log sum_a' exp(Q_target(s', a') / alpha), squared soft
// Bellman error, and Boltzmann exploration pi(a|s) ~ exp(Q(s, a) / alpha).
// (The `imitation` library's SQIL is a hard-max DQN with these rewards.)
#include <algorithm>
#include <cmath>

#include "core/blas_threads.hpp"
#include "core/denormals.hpp"
#include "core/error.hpp"
#include "learn/q_learner.hpp"
#include "learn/q_losses.hpp"
#include "learn/value_learners.hpp"

namespace pidail {

namespace {

class Sqil {
public:
    Sqil(Env* env, VectorEnv* vec, const Dataset& demos, const SqilOptions& o)
        : o_(o),
          learner_(env, vec, demos.shape().obs_dim, demos.shape().action_count, o, false, 0.0, "sqil"),
          buffer_(&demos, demos.shape().obs_dim, o.buffer_size) {}

    QTrainingResult run() {
        std::vector<float> q(static_cast<size_t>(learner_.actions()));
        const int32_t agent_half = o_.batch_size - o_.batch_size / 2;
        std::vector<int64_t> slots;
        auto choose = [&](const float* obs) {
            learner_.q_values(obs, q.data());
            return boltzmann(q);
        };
        int64_t t = 0;
        while (t < o_.total_steps) {
            learner_.act_and_store(choose, buffer_, slots);
            for (size_t i = 0; i < slots.size() && t < o_.total_steps; ++i) {
                ++t;
                if (t % o_.train_every == 0 && buffer_.agent_count() >= agent_half) update();
                learner_.after_step(t, o_.total_steps, t, t == o_.total_steps);
            }
        }
        return learner_.finish();
    }

private:
    int32_t boltzmann(const std::vector<float>& q) {
        const double top = *std::max_element(q.begin(), q.end());
        double sum = 0.0;
        probabilities_.resize(q.size());
        for (size_t a = 0; a < q.size(); ++a) {
            probabilities_[a] = std::exp((static_cast<double>(q[a]) - top) / o_.temperature);
            sum += probabilities_[a];
        }
        double u = learner_.rng().uniform01() * sum;
        for (size_t a = 0; a + 1 < q.size(); ++a) {
            u -= probabilities_[a];
            if (u < 0.0) return static_cast<int32_t>(a);
        }
        return static_cast<int32_t>(q.size()) - 1;
    }

    void update() {
        const int32_t b = o_.batch_size;
        const int32_t demo_half = b / 2;
        slots_.resize(static_cast<size_t>(b));
        for (int32_t j = 0; j < b; ++j) {
            slots_[static_cast<size_t>(j)] =
                j < demo_half
                    ? static_cast<int64_t>(learner_.rng().below(static_cast<uint64_t>(buffer_.demo_count())))
                    : buffer_.demo_count() +
                          static_cast<int64_t>(learner_.rng().below(static_cast<uint64_t>(buffer_.agent_count())));
        }
        learner_.gather_next(buffer_, slots_, next_);
        const QLearner::Matrix& q_target_next = learner_.target().forward(next_);
        actions_.resize(static_cast<size_t>(b));
        targets_.resize(static_cast<size_t>(b));
        for (int32_t j = 0; j < b; ++j) {
            const int64_t s = slots_[static_cast<size_t>(j)];
            actions_[static_cast<size_t>(j)] = buffer_.action(s);
            const double reward = buffer_.is_demo(s) ? 1.0 : 0.0;
            const double value = buffer_.terminated(s)
                                     ? 0.0
                                     : soft_value(q_target_next.col(j).data(), learner_.actions(), o_.temperature);
            targets_[static_cast<size_t>(j)] = reward + o_.gamma * value;
        }
        learner_.gather_obs(buffer_, slots_, obs_);
        const QLearner::Matrix& q = learner_.online().forward(obs_);
        d_q_.setZero(q.rows(), q.cols());
        QLossTerms loss;
        loss.td = squared_td_loss(q, actions_.data(), targets_.data(), 1.0, d_q_);
        loss.total = loss.td;
        learner_.online().backward(d_q_);
        learner_.apply_gradients(loss);
    }

    const SqilOptions& o_;
    QLearner learner_;
    ReplayBuffer buffer_;
    std::vector<int64_t> slots_;
    std::vector<int32_t> actions_;
    std::vector<double> targets_, probabilities_;
    QLearner::Matrix obs_, next_, d_q_;
};

}  // namespace

namespace {

void check_sqil(const Dataset& demos, const SqilOptions& options, const char* name) {
    if (demos.size() == 0) fail(ErrorKind::invalid_argument, "SQIL needs demonstrations; the dataset is empty");
    if (!(options.temperature > 0.0 && options.temperature <= 1e6)) {
        fail(ErrorKind::invalid_argument, name, ".temperature is ", options.temperature,
             "; expected > 0 and at most 1e6");
    }
}

}  // namespace

QTrainingResult train_sqil(Env& env, const Dataset& demos, const SqilOptions& options, const char* name) {
    const SingleThreadedBlas one_blas_thread;  // held for the whole run, not toggled per product
    check_q_learner(env, &demos, options, name);
    check_sqil(demos, options, name);
    const FlushDenormals fast_tiny_values;
    Sqil run(&env, nullptr, demos, options);
    return run.run();
}

QTrainingResult train_sqil(VectorEnv& vec, const Dataset& demos, const SqilOptions& options, const char* name) {
    const SingleThreadedBlas one_blas_thread;  // held for the whole run, not toggled per product
    check_q_learner(vec, &demos, options, name);
    check_sqil(demos, options, name);
    const FlushDenormals fast_tiny_values;
    Sqil run(nullptr, &vec, demos, options);
    return run.run();
}

}  // namespace pidail
