#include "learn/interaction.hpp"

#include "core/error.hpp"

namespace pidail {

Interaction::Interaction(Env* env, VectorEnv* vec, uint64_t seed) : env_(env), vec_(vec) {
    if ((env == nullptr) == (vec == nullptr)) fail(ErrorKind::internal, "Interaction: one env or one vector env");
    const Env& first = env != nullptr ? *env : vec->env(0);
    copies_ = vec != nullptr ? vec->size() : 1;
    obs_dim_ = static_cast<size_t>(first.obs_dim());
    action_size_ = static_cast<size_t>(first.action_space().size());
    discrete_ = first.action_space().kind == SpaceKind::discrete;
    const auto n = static_cast<size_t>(copies_);
    obs_.resize(n * obs_dim_);
    next_.resize(n * obs_dim_);
    actions_.resize(n * action_size_);
    rewards_.resize(n);
    terminated_.resize(n);
    truncated_.resize(n);
    resetting_.assign(n, 0);
    if (env_ != nullptr) env_->reset(seed, obs_.data());
    if (vec_ != nullptr) vec_->reset(seed, obs_.data());
}

void Interaction::step_all() {
    if (vec_ != nullptr) {
        vec_->step(actions_.data(), next_.data(), rewards_.data(), terminated_.data(), truncated_.data());
        return;
    }
    // A discrete action's index skips the float checks of step().
    const StepResult r = discrete_ ? env_->step_discrete(static_cast<int32_t>(actions_[0]), next_.data())
                                   : env_->step(actions_.data(), action_size_, next_.data());
    rewards_[0] = r.reward;
    terminated_[0] = r.terminated ? 1 : 0;
    truncated_[0] = r.truncated ? 1 : 0;
}

}  // namespace pidail
