#include "learn/q_learner.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/system_memory.hpp"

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

void check_q_learner(const Env& env, const Dataset* demos, const QLearnerOptions& o, const char* name) {
    check_off_policy_options(o, name);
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
    check_eval_env(env, o, name);
}

void check_q_learner(const VectorEnv& vec, const Dataset* demos, const QLearnerOptions& o, const char* name) {
    check_q_learner(vec.env(0), demos, o, name);
    check_vector_env(vec, o, name);
}

QLearner::QLearner(Env* env, VectorEnv* vec, int32_t obs_dim, int32_t actions, const QLearnerOptions& o, bool dueling,
                   double weight_decay, const char* stage)
    : o_(o),
      actions_(actions),
      online_(obs_dim, o.hidden, o.activation, actions_, dueling),
      target_(obs_dim, o.hidden, o.activation, actions_, dueling),
      adam_(online_.network().parameter_count(), adam_options(o, weight_decay)),
      rng_(o.seed, 7),
      monitor_(o, stage, {"loss"}),
      stage_(stage) {
    online_.initialise(rng_);
    target_.network().parameters() = online_.network().parameters();
    scratch_.resize(static_cast<size_t>(online_.scratch_size()));
    if (env != nullptr || vec != nullptr) {
        interaction_ = std::make_unique<Interaction>(env, vec, o.seed);
        previous_.assign(static_cast<size_t>(interaction_->copies()), ReplayBuffer::kNone);
    }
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
        polyak_update(target_.network().parameters(), online_.network().parameters(), o_.target_tau);
    }
    total_.add(loss.total);
    td_.add(loss.td);
    n_step_.add(loss.n_step);
    margin_.add(loss.margin);
}

void QLearner::q_values(const float* obs, float* q) {
    online_.q_one(obs, q, scratch_.data());
}

void QLearner::after_step(int64_t done, int64_t total, int64_t env_steps, bool last) {
    monitor_.after_step(
        done, total, env_steps, last, [&] { return online_.to_policy(); },
        [&](double* metrics) { metrics[0] = total_.mean(); });
}

QTrainingResult QLearner::finish() {
    check_finite_parameters(online_.network().parameters(), (std::string(stage_) + "'s Q-network").c_str());
    QTrainingResult r;
    r.policy = online_.to_policy();
    r.curve = monitor_.curve();
    r.final_loss = QLossTerms{total_.mean(), td_.mean(), n_step_.mean(), margin_.mean()};
    r.updates = updates_;
    return r;
}

}  // namespace pidail
