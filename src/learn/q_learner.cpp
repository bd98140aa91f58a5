#include "learn/q_learner.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "core/system_memory.hpp"
#include "learn/evaluate.hpp"

namespace pidail {

namespace {

AdamOptions adam_options(const QLearnerOptions& o, double weight_decay) {
    AdamOptions a;
    a.learning_rate = o.learning_rate;
    a.weight_decay = weight_decay;
    a.max_grad_norm = o.max_grad_norm;
    return a;
}

// The replay buffer allocates its whole capacity up front: a capacity the
// machine cannot hold is refused by its size, before the allocation (which
// would fail without saying why, or be killed by the OS).
void check_replay_memory(const QLearnerOptions& o, int32_t obs_dim, const Dataset* demos, const char* name) {
    // Per slot: obs and next_obs, reward, action, termination flag, successor
    // link, and the priority tree's two doubles.
    const double per_slot = 8.0 * obs_dim + 4 + 4 + 1 + 8 + 16;
    const double slots =
        static_cast<double>(o.buffer_size) + (demos != nullptr ? static_cast<double>(demos->size()) : 0);
    const double bytes = per_slot * slots;
    const auto limit = static_cast<double>(default_memory_limit());
    if (bytes > limit) {
        fail(ErrorKind::out_of_memory, name, ".off_policy.replay.buffer_size is ", o.buffer_size, ": ", bytes / 1e9,
             " GB for ", obs_dim, " observation values per step, above the limit of ", limit / 1e9,
             " GB (half the physical memory)");
    }
}

}  // namespace

void RunningMean::add(double v) {
    if (values_.size() < window_) {
        values_.push_back(v);
    } else {
        values_[next_] = v;
    }
    next_ = (next_ + 1) % window_;
}

double RunningMean::mean() const {
    if (values_.empty()) return 0.0;
    return std::accumulate(values_.begin(), values_.end(), 0.0) / static_cast<double>(values_.size());
}

void check_q_options(const QLearnerOptions& o, const char* name) {
    if (o.hidden.empty() || o.hidden.size() > 8) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.network has ", o.hidden.size(),
             " hidden layers; expected 1 .. 8");
    }
    for (size_t i = 0; i < o.hidden.size(); ++i) {
        if (o.hidden[i] < 1 || o.hidden[i] > (1 << 16)) {
            fail(ErrorKind::invalid_argument, name, ".off_policy.network.hidden[", i, "] is ", o.hidden[i],
                 "; expected 1 .. 65536");
        }
    }
    if (o.total_steps < 0)
        fail(ErrorKind::invalid_argument, name, ".off_policy.schedule.total_steps is ", o.total_steps,
             "; expected >= 0");
    if (o.batch_size < 2 || o.batch_size > (1 << 16)) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.replay.batch_size is ", o.batch_size,
             "; expected 2 .. 65536");
    }
    if (!(o.learning_rate > 0.0 && std::isfinite(o.learning_rate))) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.optimizer.learning_rate is ", o.learning_rate,
             "; expected > 0");
    }
    if (!(o.gamma >= 0.0 && o.gamma <= 1.0)) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.gamma is ", o.gamma, "; expected 0 .. 1");
    }
    if (o.target_update < 1) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.target.update_every is ", o.target_update,
             "; expected >= 1");
    }
    if (!(o.target_tau > 0.0 && o.target_tau <= 1.0)) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.target.tau is ", o.target_tau, "; expected (0, 1]");
    }
    if (o.buffer_size < 1 || o.buffer_size > (int64_t{1} << 32)) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.replay.buffer_size is ", o.buffer_size,
             "; expected 1 .. 2^32");
    }
    if (o.train_every < 1) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.schedule.train_every is ", o.train_every,
             "; expected >= 1");
    }
    if (!(o.max_grad_norm >= 0.0)) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.optimizer.max_grad_norm is ", o.max_grad_norm,
             "; expected >= 0");
    }
}

void check_q_learner(const Env& env, const Dataset* demos, const QLearnerOptions& o, const char* name) {
    check_q_options(o, name);
    check_replay_memory(o, env.obs_dim(), demos, name);
    if (env.action_space().kind != SpaceKind::discrete) {
        fail(ErrorKind::shape, "the env's actions are ", env.action_space().describe(),
             "; the value learners need discrete actions");
    }
    if (demos != nullptr && demos->size() > 0) {
        const DatasetShape& s = demos->shape();
        if (s.kind != ActionKind::discrete || s.obs_dim != env.obs_dim() || s.action_count != env.action_space().n) {
            fail(ErrorKind::shape, "the demonstrations (", s.obs_dim, " observation values, ",
                 s.kind == ActionKind::discrete ? "Discrete(" + std::to_string(s.action_count) + ")" : "Box",
                 " actions) do not match the env's (", env.obs_dim(), ", ", env.action_space().describe(), ")");
        }
    }
    if (o.eval_env != nullptr) {
        if (o.eval_env == &env) {
            fail(ErrorKind::invalid_argument, name,
                 ".off_policy.eval.env is the training env; evaluation needs an env of its own (it resets it)");
        }
        if (o.eval_episodes < 1 || o.eval_every < 1) {
            fail(ErrorKind::invalid_argument, name, ".off_policy.eval episodes and every are ", o.eval_episodes,
                 " and ", o.eval_every, "; expected >= 1");
        }
        if (o.eval_env->obs_dim() != env.obs_dim() ||
            o.eval_env->action_space().describe() != env.action_space().describe()) {
            fail(ErrorKind::shape, name, ".off_policy.eval.env (", o.eval_env->obs_dim(), " observation values, ",
                 o.eval_env->action_space().describe(), ") does not match the training env");
        }
        check_seed_range(o.eval_seed, static_cast<uint64_t>(o.eval_episodes), "episodes");
    }
}

void check_q_learner(const VectorEnv& vec, const Dataset* demos, const QLearnerOptions& o, const char* name) {
    check_q_learner(vec.env(0), demos, o, name);
    if (o.buffer_size <= vec.size()) {
        fail(ErrorKind::invalid_argument, name, ".off_policy.replay.buffer_size is ", o.buffer_size, " for ",
             vec.size(), " copies; expected more than the copies");
    }
    check_seed_range(o.seed, static_cast<uint64_t>(vec.size()), "copies");
}

QLearner::QLearner(Env* env, VectorEnv* vec, int32_t obs_dim, int32_t actions, const QLearnerOptions& o, bool dueling,
                   double weight_decay, const char* stage)
    : env_(env),
      vec_(vec),
      copies_(vec != nullptr ? vec->size() : 1),
      dim_(static_cast<size_t>(obs_dim)),
      o_(o),
      stage_(stage),
      actions_(actions),
      online_(obs_dim, o.hidden, o.activation, actions_, dueling),
      target_(obs_dim, o.hidden, o.activation, actions_, dueling),
      adam_(online_.network().parameter_count(), adam_options(o, weight_decay)),
      rng_(o.seed, 7) {
    online_.initialise(rng_);
    target_.network().parameters() = online_.network().parameters();
    const auto n = static_cast<size_t>(copies_);
    obs_.resize(n * dim_);
    next_.resize(n * dim_);
    chosen_.resize(n);
    rewards_.resize(n);
    terminated_.resize(n);
    truncated_.resize(n);
    ended_.assign(n, 0);
    previous_.assign(n, ReplayBuffer::kNone);
    scratch_.resize(static_cast<size_t>(online_.scratch_size()));
    if (env_ != nullptr) env_->reset(o.seed, obs_.data());
    if (vec_ != nullptr) vec_->reset(o.seed, obs_.data());
}

void QLearner::gather_obs(const ReplayBuffer& b, const std::vector<int64_t>& slots, Matrix& out) const {
    out.resize(b.obs_dim(), static_cast<Eigen::Index>(slots.size()));
    for (size_t j = 0; j < slots.size(); ++j) {
        std::copy(b.obs(slots[j]), b.obs(slots[j]) + b.obs_dim(), out.col(static_cast<Eigen::Index>(j)).data());
    }
}

void QLearner::gather_next(const ReplayBuffer& b, const std::vector<int64_t>& slots, Matrix& out) const {
    out.resize(b.obs_dim(), static_cast<Eigen::Index>(slots.size()));
    for (size_t j = 0; j < slots.size(); ++j) {
        std::copy(b.next_obs(slots[j]), b.next_obs(slots[j]) + b.obs_dim(),
                  out.col(static_cast<Eigen::Index>(j)).data());
    }
}

void QLearner::apply_gradients(const QLossTerms& loss) {
    // A NaN loss would turn every weight to NaN and training would still
    // "succeed": stop at the first one instead.
    if (!std::isfinite(loss.total)) {
        fail(ErrorKind::numeric, stage_, ": the loss became ", loss.total, " at update ", updates_ + 1,
             " (training diverged; a smaller off_policy.optimizer.learning_rate or max_grad_norm usually helps)");
    }
    adam_.step(online_.network().parameters(), online_.network().gradients());
    ++updates_;
    if (updates_ % o_.target_update == 0) {
        std::vector<float>& t = target_.network().parameters();
        const std::vector<float>& p = online_.network().parameters();
        if (o_.target_tau == 1.0) {
            t = p;
        } else {
            const auto tau = static_cast<float>(o_.target_tau);
            for (size_t i = 0; i < t.size(); ++i) t[i] = tau * p[i] + (1.0f - tau) * t[i];
        }
    }
    total_.add(loss.total);
    td_.add(loss.td);
    n_step_.add(loss.n_step);
    margin_.add(loss.margin);
}

void QLearner::q_values(const float* obs, float* q) {
    online_.q_one(obs, q, scratch_.data());
}

void QLearner::step_all() {
    if (vec_ != nullptr) {
        vec_->step(chosen_.data(), next_.data(), rewards_.data(), terminated_.data(), truncated_.data());
        return;
    }
    const StepResult r = env_->step_discrete(static_cast<int32_t>(chosen_[0]), next_.data());
    rewards_[0] = r.reward;
    terminated_[0] = r.terminated ? 1 : 0;
    truncated_[0] = r.truncated ? 1 : 0;
}

void QLearner::store_all(ReplayBuffer& b, std::vector<int64_t>& slots) {
    slots.clear();
    for (int32_t i = 0; i < copies_; ++i) {
        const auto k = static_cast<size_t>(i);
        if (ended_[k] != 0) {
            // A vector env's copy reset itself this step: no transition.
            ended_[k] = 0;
            previous_[k] = ReplayBuffer::kNone;
            continue;
        }
        const int64_t slot = b.add(&obs_[k * dim_], static_cast<int32_t>(chosen_[k]), static_cast<float>(rewards_[k]),
                                   &next_[k * dim_], terminated_[k] != 0, previous_[k]);
        slots.push_back(slot);
        const bool ended = terminated_[k] != 0 || truncated_[k] != 0;
        previous_[k] = ended ? ReplayBuffer::kNone : slot;
        if (ended && vec_ != nullptr) ended_[k] = 1;
    }
    if (env_ != nullptr && (terminated_[0] != 0 || truncated_[0] != 0)) {
        env_->reset(kSeedNone, next_.data());
    }
    obs_.swap(next_);
}

void QLearner::after_step(int64_t done, int64_t total, int64_t env_steps, bool last) {
    const bool eval_due =
        o_.eval_env != nullptr && env_steps > 0 && (env_steps % o_.eval_every == 0 || (last && env_steps > 0));
    const bool evaluated_now = eval_due && (curve_.steps.empty() || curve_.steps.back() != env_steps);
    if (evaluated_now) {
        const std::unique_ptr<MlpPolicy> greedy = online_.to_policy();
        last_eval_ = evaluate(*greedy, *o_.eval_env, o_.eval_episodes, o_.eval_seed).mean_return;
        curve_.steps.push_back(env_steps);
        curve_.mean_returns.push_back(last_eval_);
    }
    const int64_t every = std::max<int64_t>(1, total / 100);
    if (!o_.progress.enabled() || (done % every != 0 && !last && !evaluated_now)) return;
    const char* names[2] = {"loss", "eval_return"};
    const double metrics[2] = {total_.mean(), last_eval_};
    // eval_return only in the report right after an evaluation.
    o_.progress.report(ProgressReport{stage_, done, total, evaluated_now ? 2 : 1, names, metrics}, stage_);
}

QTrainingResult QLearner::finish() {
    check_finite_parameters(online_.network().parameters(), (std::string(stage_) + "'s Q-network").c_str());
    QTrainingResult r;
    r.policy = online_.to_policy();
    r.curve = curve_;
    r.final_loss = QLossTerms{total_.mean(), td_.mean(), n_step_.mean(), margin_.mean()};
    r.updates = updates_;
    return r;
}

}  // namespace pidail
