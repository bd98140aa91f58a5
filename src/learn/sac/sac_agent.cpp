#include "learn/sac/sac_agent.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "learn/off_policy.hpp"
#include "learn/sac/squashed_gaussian.hpp"

namespace pidail {

namespace {

std::vector<int32_t> actor_sizes(int32_t obs_dim, int32_t action_dim, const std::vector<int32_t>& hidden) {
    std::vector<int32_t> sizes{obs_dim};
    sizes.insert(sizes.end(), hidden.begin(), hidden.end());
    sizes.push_back(2 * action_dim);  // the means, then the log-stds
    return sizes;
}

// Clipping is applied by hand (to the critics' gradients jointly, as one
// torch optimiser over both networks clips them), so Adam itself never clips.
AdamOptions adam_options(double learning_rate) {
    AdamOptions a;
    a.learning_rate = learning_rate;
    return a;
}

// clip_grad_norm_ over several parameter sets at once.
void clip_global_norm(std::initializer_list<std::vector<float>*> grads, double max_norm) {
    if (max_norm <= 0.0) return;
    double sum = 0.0;
    for (const std::vector<float>* g : grads) {
        for (const float v : *g) sum += static_cast<double>(v) * static_cast<double>(v);
    }
    const double coef = max_norm / (std::sqrt(sum) + 1e-6);
    if (coef >= 1.0) return;
    for (std::vector<float>* g : grads) {
        for (float& v : *g) v = static_cast<float>(static_cast<double>(v) * coef);
    }
}

void require_finite(double value, const char* what, int64_t update) {
    if (!std::isfinite(value)) {
        fail(ErrorKind::numeric, "SAC diverged: the ", what, " is ", value, " at gradient step ", update + 1,
             " (try a smaller learning rate, or rewards of a smaller scale)");
    }
}

}  // namespace

SacAgent::SacAgent(int32_t obs_dim, int32_t action_dim, const SacOptions& o, double target_entropy, Rng& rng)
    : obs_dim_(obs_dim),
      action_dim_(action_dim),
      o_(o),
      target_entropy_(target_entropy),
      actor_(actor_sizes(obs_dim, action_dim, o.hidden), o.activation),
      critic_(obs_dim, action_dim, o.hidden, o.activation),
      target_(obs_dim, action_dim, o.hidden, o.activation),
      actor_adam_(actor_.parameter_count(), adam_options(o.learning_rate)),
      q1_adam_(critic_.q(0).parameter_count(), adam_options(o.learning_rate)),
      q2_adam_(critic_.q(1).parameter_count(), adam_options(o.learning_rate)),
      alpha_adam_(1, adam_options(o.learning_rate)),
      log_alpha_{std::log(o.ent_coef)},
      alpha_grad_{0.0} {
    actor_.initialise(Init::torch_linear, rng, 1.0f);
    critic_.initialise(rng);
    target_.copy_parameters_from(critic_);
    scratch_.resize(static_cast<size_t>(actor_.scratch_size()));
    head_.resize(static_cast<size_t>(2 * action_dim));
    eps_.resize(static_cast<size_t>(action_dim));
}

double SacAgent::alpha() const {
    return o_.learn_ent_coef ? std::exp(log_alpha_[0]) : o_.ent_coef;
}

SacLossTerms SacAgent::update(const SacBatch& batch, Rng& rng) {
    const Eigen::Index b = batch.size();
    noise_.resize(action_dim_, b);
    next_noise_.resize(action_dim_, b);
    standard_normals(rng, noise_.data(), noise_.size());
    standard_normals(rng, next_noise_.data(), next_noise_.size());
    SacLossTerms terms;
    // The temperature this update uses is the one before its own step, as SB3's.
    terms.alpha = alpha();
    losses_.soft_targets(actor_, target_, batch, next_noise_, o_.gamma, terms.alpha, targets_);
    const SquashedSample<float>& sample = losses_.sample_policy(actor_, batch.obs, noise_);
    if (o_.learn_ent_coef) {
        terms.temperature =
            SacLosses::temperature_loss(log_alpha_[0], sample.log_prob, target_entropy_, &alpha_grad_[0]);
        alpha_adam_.step(log_alpha_, alpha_grad_);
    }
    terms.critic = losses_.critic_loss(critic_, batch, targets_);
    require_finite(terms.critic, "critics' loss", updates_);
    step_critics();
    terms.actor = losses_.actor_loss(actor_, critic_, batch.obs, terms.alpha);
    require_finite(terms.actor, "actor's loss", updates_);
    clip_global_norm({&actor_.gradients()}, o_.max_grad_norm);
    actor_adam_.step(actor_.parameters(), actor_.gradients());
    ++updates_;
    if (updates_ % o_.target_update == 0) {
        for (int k = 0; k < 2; ++k) polyak_update(target_.q(k).parameters(), critic_.q(k).parameters(), o_.target_tau);
    }
    return terms;
}

void SacAgent::step_critics() {
    clip_global_norm({&critic_.q(0).gradients(), &critic_.q(1).gradients()}, o_.max_grad_norm);
    q1_adam_.step(critic_.q(0).parameters(), critic_.q(0).gradients());
    q2_adam_.step(critic_.q(1).parameters(), critic_.q(1).gradients());
}

void SacAgent::explore(const float* obs, Rng& rng, float* action) {
    actor_.forward_one(obs, head_.data(), scratch_.data());
    standard_normals(rng, eps_.data(), action_dim_);
    for (int32_t i = 0; i < action_dim_; ++i) {
        const float log_std = std::clamp(head_[static_cast<size_t>(action_dim_ + i)], static_cast<float>(kLogStdMin),
                                         static_cast<float>(kLogStdMax));
        action[i] = std::tanh(head_[static_cast<size_t>(i)] + std::exp(log_std) * eps_[static_cast<size_t>(i)]);
    }
}

std::unique_ptr<MlpPolicy> SacAgent::to_policy(const Space& actions) const {
    // The same network without the log-std rows of its output layer.
    std::vector<int32_t> sizes = actor_.sizes();
    sizes.back() = action_dim_;
    Mlp mean(sizes, actor_.activation());
    const int last = actor_.layers() - 1;
    for (int l = 0; l < last; ++l) {
        mean.weights(l) = actor_.weights(l);
        mean.biases(l) = actor_.biases(l);
    }
    mean.weights(last) = actor_.weights(last).topRows(action_dim_);
    mean.biases(last) = actor_.biases(last).head(action_dim_);
    return std::make_unique<MlpPolicy>(std::move(mean), actions, std::vector<float>{}, std::vector<float>{},
                                       std::vector<float>{}, ActionSquash::tanh);
}

}  // namespace pidail
