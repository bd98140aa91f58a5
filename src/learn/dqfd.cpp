// DQfD: J = J_DQ + lambda_n J_n + lambda_e J_E + lambda_l2 ||theta||^2 over
// prioritised batches, pre-trained on the demonstrations alone, then with
// epsilon-greedy interaction. Without demonstrations it is double DQN with
// the same replay, n-step and dueling options.
#include <algorithm>
#include <cmath>

#include "core/blas_threads.hpp"
#include "core/denormals.hpp"
#include "core/error.hpp"
#include "learn/q_learner.hpp"
#include "learn/q_losses.hpp"
#include "learn/sum_tree.hpp"
#include "learn/value_learners.hpp"

namespace pidail {

namespace {

void check_dqfd(const DqfdOptions& o, const char* name) {
    auto in_range = [&](const char* field, double v, double lo, double hi) {
        if (!(v >= lo && v <= hi))
            fail(ErrorKind::invalid_argument, name, ".", field, " is ", v, "; expected ", lo, " .. ", hi);
    };
    if (o.pretrain_steps < 0) {
        fail(ErrorKind::invalid_argument, name, ".pretrain_steps is ", o.pretrain_steps, "; expected >= 0");
    }
    if (o.n_step < 1 || o.n_step > 1000) {
        fail(ErrorKind::invalid_argument, name, ".n_step is ", o.n_step, "; expected 1 .. 1000");
    }
    in_range("margin", o.margin, 0.0, 1e6);
    in_range("lambda_n", o.lambda_n, 0.0, 1e6);
    in_range("lambda_e", o.lambda_e, 0.0, 1e6);
    in_range("lambda_l2", o.lambda_l2, 0.0, 1.0);
    in_range("per_alpha", o.per_alpha, 0.0, 1.0);
    in_range("per_beta0", o.per_beta0, 0.0, 1.0);
    if (!(o.per_eps > 0.0 && o.per_eps <= 1e6)) {
        fail(ErrorKind::invalid_argument, name, ".per_eps is ", o.per_eps, "; expected > 0");
    }
    in_range("demo_bonus", o.demo_bonus, 0.0, 1e6);
    in_range("epsilon_start", o.epsilon_start, 0.0, 1.0);
    in_range("epsilon_end", o.epsilon_end, 0.0, 1.0);
    if (o.epsilon_decay_steps < 0) {
        fail(ErrorKind::invalid_argument, name, ".epsilon_decay_steps is ", o.epsilon_decay_steps, "; expected >= 0");
    }
}

class Dqfd {
public:
    // env null: learning from the demonstrations alone (pretraining only).
    Dqfd(Env* env, VectorEnv* vec, int32_t obs_dim, int32_t actions, const Dataset* demos, const DqfdOptions& o,
         const char* stage)
        : o_(o),
          learner_(env, vec, obs_dim, actions, o, o.dueling, o.lambda_l2, stage),
          buffer_(demos, obs_dim, o.buffer_size),
          tree_(buffer_.capacity()) {
        for (int64_t i = 0; i < buffer_.demo_count(); ++i) tree_.set(i, std::pow(max_priority_, o.per_alpha));
        const int64_t acting_updates = o.total_steps / o.train_every;
        total_updates_ = std::max<int64_t>(1, (buffer_.demo_count() > 0 ? o.pretrain_steps : 0) + acting_updates);
    }

    QTrainingResult run() {
        const bool pretrain = buffer_.demo_count() > 0;
        const int64_t pre = pretrain ? o_.pretrain_steps : 0;
        const int64_t total = pre + o_.total_steps;
        for (int64_t u = 0; u < pre; ++u) {
            update();
            learner_.after_step(u + 1, total, 0, false);
        }
        std::vector<float> q(static_cast<size_t>(learner_.actions()));
        std::vector<int64_t> slots;
        int64_t t = 0;  // transitions stored, the environment steps counted
        auto choose = [&](const float* obs) {
            if (learner_.rng().uniform01() < epsilon(t)) {
                return static_cast<int32_t>(learner_.rng().below(static_cast<uint64_t>(learner_.actions())));
            }
            learner_.q_values(obs, q.data());
            return static_cast<int32_t>(std::max_element(q.begin(), q.end()) - q.begin());
        };
        while (t < o_.total_steps) {
            learner_.act_and_store(choose, buffer_, slots);
            for (const int64_t slot : slots) {
                if (t == o_.total_steps) break;
                tree_.set(slot, std::pow(max_priority_, o_.per_alpha));  // new data: the largest priority seen
                ++t;
                if (t % o_.train_every == 0 && buffer_.size() >= o_.batch_size) update();
                learner_.after_step(pre + t, total, t, t == o_.total_steps);
            }
        }
        return learner_.finish();
    }

private:
    // Linear from epsilon_start to epsilon_end over epsilon_decay_steps.
    double epsilon(int64_t t) const {
        if (o_.epsilon_decay_steps == 0 || t >= o_.epsilon_decay_steps) return o_.epsilon_end;
        const double f = static_cast<double>(t) / static_cast<double>(o_.epsilon_decay_steps);
        return o_.epsilon_start + f * (o_.epsilon_end - o_.epsilon_start);
    }

    // Proportional prioritised sampling, stratified over B equal segments
    // of the priority mass, with importance weights normalised by the
    // largest possible one.
    void sample() {
        const int32_t b = o_.batch_size;
        slots_.resize(static_cast<size_t>(b));
        weights_.resize(static_cast<size_t>(b));
        const double total = tree_.total();
        const double segment = total / b;
        const double progress =
            std::min(1.0, static_cast<double>(learner_.updates()) / static_cast<double>(total_updates_));
        const double beta = o_.per_beta0 + (1.0 - o_.per_beta0) * progress;
        const auto n = static_cast<double>(buffer_.size());
        const double max_weight = std::pow(n * tree_.min() / total, -beta);
        for (int32_t j = 0; j < b; ++j) {
            const double u = (j + learner_.rng().uniform01()) * segment;
            const int64_t slot = tree_.find(std::min(u, std::nextafter(total, 0.0)));
            slots_[static_cast<size_t>(j)] = slot;
            weights_[static_cast<size_t>(j)] =
                static_cast<float>(std::pow(n * tree_.get(slot) / total, -beta) / max_weight);
        }
    }

    void update() {
        sample();
        const int32_t b = o_.batch_size;
        const int32_t a = learner_.actions();
        // Next observations for the 1-step targets (columns 0 .. B-1) and
        // the n-step ones (B .. 2B-1), through both networks at once.
        windows_.resize(static_cast<size_t>(b));
        last_.resize(static_cast<size_t>(b));
        for (int32_t j = 0; j < b; ++j) {
            windows_[static_cast<size_t>(j)] = buffer_.window(slots_[static_cast<size_t>(j)], o_.n_step, o_.gamma);
            last_[static_cast<size_t>(j)] = windows_[static_cast<size_t>(j)].last;
        }
        learner_.gather_next(buffer_, slots_, next1_);
        learner_.gather_next(buffer_, last_, next_n_);
        next_.resize(next1_.rows(), 2 * static_cast<Eigen::Index>(b));
        next_ << next1_, next_n_;
        q_online_next_ = learner_.online().forward(next_);  // kept: the online network is forwarded again below
        const QLearner::Matrix& q_target_next = learner_.target().forward(next_);
        actions_.resize(static_cast<size_t>(b));
        demo_.resize(static_cast<size_t>(b));
        y1_.resize(static_cast<size_t>(b));
        yn_.resize(static_cast<size_t>(b));
        for (int32_t j = 0; j < b; ++j) {
            const int64_t s = slots_[static_cast<size_t>(j)];
            actions_[static_cast<size_t>(j)] = buffer_.action(s);
            demo_[static_cast<size_t>(j)] = buffer_.is_demo(s) ? 1 : 0;
            const double boot1 = buffer_.terminated(s)
                                     ? 0.0
                                     : double_q_value(q_online_next_.col(j).data(), q_target_next.col(j).data(), a);
            y1_[static_cast<size_t>(j)] = static_cast<double>(buffer_.reward(s)) + o_.gamma * boot1;
            const NStepWindow& w = windows_[static_cast<size_t>(j)];
            const double boot_n =
                w.terminal ? 0.0 : double_q_value(q_online_next_.col(b + j).data(), q_target_next.col(b + j).data(), a);
            yn_[static_cast<size_t>(j)] = w.reward_sum + std::pow(o_.gamma, w.steps) * boot_n;
        }
        learner_.gather_obs(buffer_, slots_, obs_);
        const QLearner::Matrix& q = learner_.online().forward(obs_);
        d_q_.setZero(q.rows(), q.cols());
        abs_td_.resize(static_cast<size_t>(b));
        QLossTerms loss;
        loss.td = huber_td_loss(q, actions_.data(), y1_.data(), weights_.data(), 1.0, d_q_, abs_td_.data());
        if (o_.lambda_n > 0.0) {
            loss.n_step = huber_td_loss(q, actions_.data(), yn_.data(), weights_.data(), o_.lambda_n, d_q_, nullptr);
        }
        if (o_.lambda_e > 0.0 && buffer_.demo_count() > 0) {
            loss.margin = margin_loss(q, actions_.data(), demo_.data(), weights_.data(), o_.margin, o_.lambda_e, d_q_);
        }
        loss.total = loss.td + o_.lambda_n * loss.n_step + o_.lambda_e * loss.margin;
        learner_.online().backward(d_q_);
        learner_.apply_gradients(loss);
        for (int32_t j = 0; j < b; ++j) {
            const double raw = abs_td_[static_cast<size_t>(j)] + o_.per_eps +
                               (demo_[static_cast<size_t>(j)] != 0 ? o_.demo_bonus : 0.0);
            max_priority_ = std::max(max_priority_, raw);
            tree_.set(slots_[static_cast<size_t>(j)], std::pow(raw, o_.per_alpha));
        }
    }

    const DqfdOptions& o_;
    QLearner learner_;
    ReplayBuffer buffer_;
    SumTree tree_;
    double max_priority_ = 1.0;
    int64_t total_updates_ = 1;
    std::vector<int64_t> slots_, last_;
    std::vector<float> weights_;
    std::vector<NStepWindow> windows_;
    std::vector<int32_t> actions_;
    std::vector<uint8_t> demo_;
    std::vector<double> y1_, yn_, abs_td_;
    QLearner::Matrix obs_, next1_, next_n_, next_, d_q_, q_online_next_;
};

}  // namespace

QTrainingResult train_dqfd(Env& env, const Dataset* demos, const DqfdOptions& options, const char* name) {
    const SingleThreadedBlas one_blas_thread;  // held for the whole run, not toggled per product
    check_q_learner(env, demos, options, name);
    check_dqfd(options, name);
    const Dataset* stored = demos != nullptr && demos->size() > 0 ? demos : nullptr;
    const FlushDenormals fast_tiny_values;
    Dqfd run(&env, nullptr, env.obs_dim(), env.action_space().n, stored, options, "dqfd");
    return run.run();
}

QTrainingResult train_dqfd(VectorEnv& vec, const Dataset* demos, const DqfdOptions& options, const char* name) {
    const SingleThreadedBlas one_blas_thread;  // held for the whole run, not toggled per product
    check_q_learner(vec, demos, options, name);
    check_dqfd(options, name);
    const Dataset* stored = demos != nullptr && demos->size() > 0 ? demos : nullptr;
    const FlushDenormals fast_tiny_values;
    Dqfd run(nullptr, &vec, vec.env(0).obs_dim(), vec.env(0).action_space().n, stored, options, "dqfd");
    return run.run();
}

QTrainingResult fit_q_offline(const Dataset& demos, const DqfdOptions& options, const char* name) {
    check_off_policy_options(options, name);
    check_dqfd(options, name);
    if (demos.size() == 0) fail(ErrorKind::invalid_argument, "fitting Q needs transitions; the dataset is empty");
    if (demos.shape().kind != ActionKind::discrete) {
        fail(ErrorKind::internal, "fit_q_offline: continuous actions");
    }
    DqfdOptions o = options;
    o.total_steps = 0;
    o.eval_env = nullptr;
    const FlushDenormals fast_tiny_values;
    Dqfd run(nullptr, nullptr, demos.shape().obs_dim, demos.shape().action_count, &demos, o, "fitted_q");
    return run.run();
}

}  // namespace pidail
