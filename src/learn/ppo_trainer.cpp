#include "learn/ppo_trainer.hpp"

#include <algorithm>
#include <cmath>

#include "core/denormals.hpp"
#include "core/error.hpp"
#include "learn/evaluate.hpp"

namespace pidail {

namespace {

constexpr size_t kReturnWindow = 100;  // SB3's ep_info_buffer

// The options are checked before anything is built from them.
Env* checked(Env& env, const PpoOptions& o, const char* name) {
    check_ppo_options(o, env, 1, name);
    return &env;
}

VectorEnv* checked(VectorEnv& vec, const PpoOptions& o, const char* name) {
    check_ppo_options(o, vec.env(0), vec.size(), name);
    return &vec;
}

}  // namespace

PpoTrainer::PpoTrainer(Env& env, const PpoOptions& options, const char* name)
    : PpoTrainer(checked(env, options, name), nullptr, options) {}

PpoTrainer::PpoTrainer(VectorEnv& vec, const PpoOptions& options, const char* name)
    : PpoTrainer(nullptr, checked(vec, options, name), options) {}

PpoTrainer::PpoTrainer(Env* env, VectorEnv* vec, const PpoOptions& options)
    : env_(env),
      vec_(vec),
      shape_(env != nullptr ? *env : vec->env(0)),
      o_(options),
      copies_(vec != nullptr ? vec->size() : 1),
      obs_dim_(shape_.obs_dim()),
      action_size_(shape_.action_space().size()),
      model_(obs_dim_, shape_.action_space(), o_.policy_hidden, o_.policy_activation, o_.value_hidden,
             o_.value_activation, o_.log_std_init),
      rng_(o_.seed, 11),
      optimizer_(model_),
      obs_norm_(obs_dim_, o_.clip_observations),
      reward_norm_(copies_, o_.gamma, o_.clip_rewards) {
    model_.initialise(rng_);
    rollout_.resize(o_.n_steps, copies_, obs_dim_, action_size_);
    const auto n = static_cast<size_t>(copies_);
    obs_.resize(n * static_cast<size_t>(obs_dim_));
    next_.resize(obs_.size());
    norm_obs_.resize(obs_.size());
    env_actions_.assign(n * static_cast<size_t>(action_size_), 0.0f);
    step_rewards_.assign(n, 0.0);
    episode_returns_.assign(n, 0.0);
    terminated_.assign(n, 0);
    truncated_.assign(n, 0);
    resetting_.assign(n, 0);
    if (env_ != nullptr) env_->reset(o_.seed, obs_.data());
    if (vec_ != nullptr) vec_->reset(o_.seed, obs_.data());
    if (o_.normalize_observations) obs_norm_.update(obs_.data(), copies_);
}

void PpoTrainer::normalise(const float* raw, float* out) const {
    if (o_.normalize_observations) {
        obs_norm_.normalize(raw, out);
    } else {
        std::copy(raw, raw + obs_dim_, out);
    }
}

// Draws an action from the actor's outputs for one observation: the stored
// action (an index as a float, or the Gaussian's unclipped sample), what the
// env gets (clipped to finite bounds, as SB3 clips), and its log-probability.
void PpoTrainer::sample(const float* out, float* action, float* env_action, double* log_prob) {
    const int32_t k = model_.outputs();
    sample_scratch_.resize(static_cast<size_t>(k));
    double* v = sample_scratch_.data();
    for (int32_t j = 0; j < k; ++j) {
        v[j] = static_cast<double>(out[j]);
        // A NaN here would reach the env as an action and be refused there as
        // the caller's bad input; it is the policy that diverged.
        if (!std::isfinite(v[j])) {
            fail(ErrorKind::numeric, "PPO: the policy's output ", j, " became ", v[j], " after ", steps_,
                 " steps (training diverged; a smaller optimizer.learning_rate or max_grad_norm usually helps)");
        }
    }
    if (model_.discrete()) {
        const double top = *std::max_element(v, v + k);
        double sum = 0.0;
        for (int32_t j = 0; j < k; ++j) sum += std::exp(v[j] - top);
        double u = rng_.uniform01() * sum;
        int32_t a = k - 1;
        for (int32_t j = 0; j + 1 < k; ++j) {
            u -= std::exp(v[j] - top);
            if (u < 0.0) {
                a = j;
                break;
            }
        }
        action[0] = static_cast<float>(a);
        env_action[0] = action[0];
        *log_prob = categorical_log_prob(v, k, a);
        return;
    }
    const Space& space = shape_.action_space();
    double lp = 0.0;
    for (int32_t j = 0; j < k; ++j) {
        const double log_std = static_cast<double>(model_.log_std()(j));
        const double eps = standard_normal(rng_);
        const auto a = static_cast<float>(v[j] + std::exp(log_std) * eps);
        if (!std::isfinite(a)) {
            fail(ErrorKind::numeric, "PPO: a sampled action became ", a, " after ", steps_, " steps (log-std ", log_std,
                 "; training diverged)");
        }
        action[j] = a;
        env_action[j] = std::clamp(a, space.low[static_cast<size_t>(j)], space.high[static_cast<size_t>(j)]);
        // The log-probability of the stored float action, as the update will recompute it.
        const double e = (static_cast<double>(a) - v[j]) * std::exp(-log_std);
        lp += -0.5 * e * e - log_std - 0.91893853320467274178;
    }
    *log_prob = lp;
}

void PpoTrainer::step_env() {
    if (vec_ != nullptr) {
        vec_->step(env_actions_.data(), next_.data(), step_rewards_.data(), terminated_.data(), truncated_.data());
        return;
    }
    const StepResult r = env_->step(env_actions_.data(), static_cast<size_t>(action_size_), next_.data());
    step_rewards_[0] = r.reward;
    terminated_[0] = r.terminated ? 1 : 0;
    truncated_[0] = r.truncated ? 1 : 0;
}

void PpoTrainer::collect() {
    if (fresh_) fail(ErrorKind::state, "PPO: collect() again before update() used the last rollout");
    const FlushDenormals fast_tiny_values;
    Rollout& r = rollout_;
    const auto d = static_cast<size_t>(obs_dim_);
    const auto na = static_cast<size_t>(action_size_);
    x_.resize(obs_dim_, copies_);
    for (int32_t t = 0; t < o_.n_steps; ++t) {
        const size_t base = static_cast<size_t>(t) * static_cast<size_t>(copies_);
        for (int32_t i = 0; i < copies_; ++i) {
            const auto c = static_cast<size_t>(i);
            normalise(&obs_[c * d], x_.col(i).data());
        }
        const Eigen::MatrixXf& out = model_.actor().forward(x_);
        const Eigen::MatrixXf& values = model_.critic().forward(x_);
        for (int32_t i = 0; i < copies_; ++i) {
            const auto c = static_cast<size_t>(i);
            const size_t s = base + c;
            r.valid[s] = resetting_[c] != 0 ? 0 : 1;
            r.terminated[s] = 0;
            r.truncated[s] = 0;
            r.truncation_bootstrap[s] = 0.0;
            if (r.valid[s] == 0) {
                // The vector env resets this copy on this step; the action is ignored.
                std::fill(&env_actions_[c * na], &env_actions_[c * na] + na, 0.0f);
                continue;
            }
            std::copy(&obs_[c * d], &obs_[c * d] + d, &r.raw_obs[s * d]);
            std::copy(x_.col(i).data(), x_.col(i).data() + d, &r.obs[s * d]);
            sample(out.col(i).data(), &r.actions[s * na], &env_actions_[c * na], &r.log_probs[s]);
            r.values[s] = static_cast<double>(values(0, i));
        }
        step_env();
        after_step(t);
        steps_ += copies_;
    }
    for (int32_t i = 0; i < copies_; ++i) normalise(&obs_[static_cast<size_t>(i) * d], x_.col(i).data());
    const Eigen::MatrixXf& last = model_.critic().forward(x_);
    for (int32_t i = 0; i < copies_; ++i) r.last_values[static_cast<size_t>(i)] = static_cast<double>(last(0, i));
    r.rewards = r.env_rewards;
    fresh_ = true;
}

// The bookkeeping after one step of every copy: the transitions stored,
// episodes ended (a single env reset at once), the observation statistics
// updated with what the policy acts on next, and the bootstrap values of
// episodes cut off by the time limit.
void PpoTrainer::after_step(int32_t t) {
    Rollout& r = rollout_;
    const auto d = static_cast<size_t>(obs_dim_);
    const size_t base = static_cast<size_t>(t) * static_cast<size_t>(copies_);
    std::vector<size_t> cut_off;
    for (int32_t i = 0; i < copies_; ++i) {
        const auto c = static_cast<size_t>(i);
        const size_t s = base + c;
        if (r.valid[s] == 0) {
            resetting_[c] = 0;
            r.env_rewards[s] = 0.0;
            continue;
        }
        r.env_rewards[s] = step_rewards_[c];
        r.terminated[s] = terminated_[c];
        r.truncated[s] = truncated_[c];
        std::copy(&next_[c * d], &next_[c * d] + d, &r.raw_next_obs[s * d]);
        episode_returns_[c] += step_rewards_[c];
        if (terminated_[c] == 0 && truncated_[c] == 0) continue;
        if (finished_returns_.size() < kReturnWindow) {
            finished_returns_.push_back(episode_returns_[c]);
        } else {
            finished_returns_[next_finished_] = episode_returns_[c];
        }
        next_finished_ = (next_finished_ + 1) % kReturnWindow;
        episode_returns_[c] = 0.0;
        if (truncated_[c] != 0 && terminated_[c] == 0) cut_off.push_back(s);
        if (vec_ != nullptr) {
            resetting_[c] = 1;
        } else {
            env_->reset(kSeedNone, &next_[c * d]);
        }
    }
    if (o_.normalize_observations) {
        // Resets count, terminal observations do not (VecNormalize's rule).
        std::vector<float> acting;
        for (int32_t i = 0; i < copies_; ++i) {
            const auto c = static_cast<size_t>(i);
            if (resetting_[c] != 0) continue;
            acting.insert(acting.end(), &next_[c * d], &next_[c * d] + d);
        }
        obs_norm_.update(acting.data(), static_cast<int64_t>(acting.size() / d));
    }
    if (!cut_off.empty()) {
        Eigen::MatrixXf x(obs_dim_, static_cast<Eigen::Index>(cut_off.size()));
        for (size_t j = 0; j < cut_off.size(); ++j) {
            normalise(&r.raw_next_obs[cut_off[j] * d], x.col(static_cast<Eigen::Index>(j)).data());
        }
        const Eigen::MatrixXf& v = model_.critic().forward(x);
        for (size_t j = 0; j < cut_off.size(); ++j) {
            r.truncation_bootstrap[cut_off[j]] = o_.gamma * static_cast<double>(v(0, static_cast<Eigen::Index>(j)));
        }
    }
    obs_.swap(next_);
}

void PpoTrainer::relabel(const RewardFunction& reward) {
    if (!fresh_) fail(ErrorKind::state, "PPO: relabel() needs a rollout from collect()");
    std::vector<double> rewards(rollout_.rewards.size(), 0.0);
    reward(rollout_, rewards);
    for (size_t s = 0; s < rewards.size(); ++s) {
        if (rollout_.valid[s] == 0) continue;
        if (!std::isfinite(rewards[s])) {
            fail(ErrorKind::numeric, "PPO: the reward function gave ", rewards[s], " for rollout slot ", s);
        }
        rollout_.rewards[s] = rewards[s];
    }
}

void PpoTrainer::update() {
    if (!fresh_) fail(ErrorKind::state, "PPO: update() needs a rollout from collect()");
    const FlushDenormals fast_tiny_values;
    fresh_ = false;
    Rollout& r = rollout_;
    const double remaining =
        o_.total_steps > 0 ? 1.0 - static_cast<double>(steps_) / static_cast<double>(o_.total_steps) : 0.0;
    const double learning_rate = scheduled(o_.learning_rate, o_.learning_rate_schedule, remaining);
    PpoLossSettings settings;
    settings.clip_range = scheduled(o_.clip_range, o_.clip_range_schedule, remaining);
    settings.clip_range_vf = o_.clip_range_vf;
    settings.ent_coef = o_.ent_coef;
    settings.vf_coef = o_.vf_coef;
    settings.normalize_advantage = o_.normalize_advantage;

    // The rewards learnt from: scaled step by step in the order they came
    // (VecNormalize's running return), then the truncation bootstraps.
    rewards_ = r.rewards;
    ended_.resize(rewards_.size());
    for (size_t s = 0; s < ended_.size(); ++s) ended_[s] = r.ended(static_cast<int64_t>(s)) ? 1 : 0;
    if (o_.normalize_rewards) {
        for (int32_t t = 0; t < r.steps; ++t) {
            const size_t base = static_cast<size_t>(t) * static_cast<size_t>(copies_);
            reward_norm_.step(&rewards_[base], &r.valid[base], &ended_[base]);
        }
    }
    for (size_t s = 0; s < rewards_.size(); ++s) rewards_[s] += r.truncation_bootstrap[s];
    compute_gae(r, rewards_, o_.gamma, o_.gae_lambda, r.advantages, r.returns);

    std::vector<int64_t> order;
    for (int64_t s = 0; s < r.slots(); ++s) {
        if (r.valid[static_cast<size_t>(s)] != 0) order.push_back(s);
    }
    PpoLossTerms sum;
    int64_t batches = 0;
    bool go_on = true;
    for (int32_t epoch = 0; epoch < o_.n_epochs && go_on; ++epoch) {
        // Fisher-Yates from the seed's stream: the same seed, the same minibatches.
        for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng_.below(i)]);
        for (size_t begin = 0; begin < order.size(); begin += static_cast<size_t>(o_.batch_size)) {
            const size_t end = std::min(order.size(), begin + static_cast<size_t>(o_.batch_size));
            minibatch(order, begin, end);
            const PpoLossTerms t = ppo_loss(model_, batch_, settings);
            if (!std::isfinite(t.total)) {
                fail(ErrorKind::numeric, "the PPO loss became ", t.total, " after ", steps_,
                     " steps (try a smaller learning_rate or normalize_observations)");
            }
            sum.total += t.total;
            sum.policy += t.policy;
            sum.value += t.value;
            sum.entropy += t.entropy;
            sum.approx_kl += t.approx_kl;
            sum.clip_fraction += t.clip_fraction;
            ++batches;
            // SB3's early stop: this minibatch's step is not taken either.
            if (o_.target_kl > 0.0 && t.approx_kl > 1.5 * o_.target_kl) {
                go_on = false;
                break;
            }
            optimizer_.step(model_, learning_rate, o_.max_grad_norm);
            ++updates_;
        }
    }
    if (batches > 0) {
        const auto n = static_cast<double>(batches);
        last_loss_ = PpoLossTerms{sum.total / n,   sum.policy / n,    sum.value / n,
                                  sum.entropy / n, sum.approx_kl / n, sum.clip_fraction / n};
    }
    evaluate_and_report(steps_ - r.slots());
}

void PpoTrainer::minibatch(const std::vector<int64_t>& order, size_t begin, size_t end) {
    const Rollout& r = rollout_;
    const auto b = static_cast<Eigen::Index>(end - begin);
    const auto d = static_cast<size_t>(obs_dim_);
    const auto na = static_cast<size_t>(action_size_);
    batch_.obs.resize(obs_dim_, b);
    batch_.actions.resize(action_size_, b);
    batch_.old_log_prob.resize(static_cast<size_t>(b));
    batch_.old_values.resize(static_cast<size_t>(b));
    batch_.advantages.resize(static_cast<size_t>(b));
    batch_.returns.resize(static_cast<size_t>(b));
    for (Eigen::Index j = 0; j < b; ++j) {
        const auto s = static_cast<size_t>(order[begin + static_cast<size_t>(j)]);
        const auto k = static_cast<size_t>(j);
        std::copy(&r.obs[s * d], &r.obs[s * d] + d, batch_.obs.col(j).data());
        std::copy(&r.actions[s * na], &r.actions[s * na] + na, batch_.actions.col(j).data());
        batch_.old_log_prob[k] = r.log_probs[s];
        batch_.old_values[k] = r.values[s];
        batch_.advantages[k] = r.advantages[s];
        batch_.returns[k] = r.returns[s];
    }
}

void PpoTrainer::evaluate_and_report(int64_t previous_steps) {
    evaluated_now_ = false;
    if (o_.eval_env != nullptr) {
        const bool due = steps_ / o_.eval_every > previous_steps / o_.eval_every || finished();
        if (due) {
            evaluated_ = policy();
            last_eval_ = evaluate(*evaluated_, *o_.eval_env, o_.eval_episodes, o_.eval_seed).mean_return;
            curve_.steps.push_back(steps_);
            curve_.mean_returns.push_back(last_eval_);
            evaluated_now_ = true;
        }
    }
    if (!o_.progress.enabled()) return;
    static const char* const names[8] = {"loss",      "policy_loss",   "value_loss",   "entropy_loss",
                                         "approx_kl", "clip_fraction", "train_return", "eval_return"};
    const double train_return = this->train_return();
    const double metrics[8] = {last_loss_.total,     last_loss_.policy,        last_loss_.value, last_loss_.entropy,
                               last_loss_.approx_kl, last_loss_.clip_fraction, train_return,     last_eval_};
    const int64_t done = std::min(steps_, o_.total_steps);
    o_.progress.report(
        ProgressReport{"ppo", done, o_.total_steps, evaluated_now_ ? 8 : 7, names, metrics, evaluated_policy()}, "PPO");
}

std::unique_ptr<MlpPolicy> PpoTrainer::policy() const {
    std::vector<float> mean;
    std::vector<float> sd;
    if (o_.normalize_observations) {
        mean = obs_norm_.mean();
        sd = obs_norm_.std();
    }
    std::vector<float> log_std(model_.log_std().data(), model_.log_std().data() + model_.log_std().size());
    check_finite_parameters(model_.actor().parameters(), "PPO's policy network");
    check_finite_parameters(log_std, "PPO's log standard deviation");
    return std::make_unique<MlpPolicy>(model_.actor(), shape_.action_space(), std::move(mean), std::move(sd),
                                       std::move(log_std));
}

PpoResult PpoTrainer::finish() {
    PpoResult out;
    out.policy = policy();
    out.curve = curve_;
    out.final_loss = last_loss_;
    out.env_steps = steps_;
    out.updates = updates_;
    out.train_return = train_return();
    return out;
}

double PpoTrainer::train_return() const {
    if (finished_returns_.empty()) return std::nan("");
    double sum = 0.0;
    for (const double v : finished_returns_) sum += v;
    return sum / static_cast<double>(finished_returns_.size());
}

}  // namespace pidail
