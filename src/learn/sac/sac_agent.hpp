// SAC's learning state and its gradient step: the actor (an MLP from
// observations to the squashed Gaussian's 2A parameters), the twin critics
// and their Polyak-averaged targets, one Adam each for the actor, the
// critics and log(alpha), and the update that takes one batch through the
// temperature, critic and actor losses in SB3's order (sac_losses.hpp).
// Every random draw comes from the Rng the caller passes.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/random.hpp"
#include "learn/mlp_policy.hpp"
#include "learn/sac/sac_batch.hpp"
#include "learn/sac/sac_losses.hpp"
#include "learn/sac/sac_options.hpp"
#include "learn/sac/twin_critic.hpp"
#include "nn/adam.hpp"
#include "nn/mlp.hpp"

namespace pidail {

// One update's figures.
struct SacLossTerms {
    double critic = 0.0;       // 1/2 sum of the critics' mean squared errors
    double actor = 0.0;        // mean of alpha log pi - min Q
    double temperature = 0.0;  // the temperature's loss (0 when alpha is fixed)
    double alpha = 0.0;        // the temperature the update used
};

class SacAgent {
public:
    // Networks initialised from `rng` as torch.nn.Linear initialises them
    // (SB3's), targets copied from the critics, log(alpha) = log(ent_coef).
    SacAgent(int32_t obs_dim, int32_t action_dim, const SacOptions& o, double target_entropy, Rng& rng);

    int32_t obs_dim() const { return obs_dim_; }
    int32_t action_dim() const { return action_dim_; }
    Mlp& actor() { return actor_; }
    const Mlp& actor() const { return actor_; }
    TwinCritic& critic() { return critic_; }
    TwinCritic& target() { return target_; }
    double log_alpha() const { return log_alpha_[0]; }
    double alpha() const;
    double target_entropy() const { return target_entropy_; }
    int64_t updates() const { return updates_; }

    // One gradient step on `batch`, its noise from `rng`: the temperature
    // (when learned), the critics towards the soft targets, the actor
    // through the updated critics, then the targets when due. Error(numeric)
    // when a loss is not finite.
    SacLossTerms update(const SacBatch& batch, Rng& rng);

    // An exploratory action for one observation: a sample of the policy in
    // [-1, 1]^A (action_dim values).
    void explore(const float* obs, Rng& rng, float* action);

    // The deterministic policy tanh(mean) onto `actions`' bounds, as a
    // network policy (the actor without its log-std outputs).
    std::unique_ptr<MlpPolicy> to_policy(const Space& actions) const;

private:
    void step_critics();

    int32_t obs_dim_;
    int32_t action_dim_;
    const SacOptions& o_;
    double target_entropy_;
    Mlp actor_;
    TwinCritic critic_;
    TwinCritic target_;
    Adam actor_adam_;
    Adam q1_adam_;
    Adam q2_adam_;
    BasicAdam<double> alpha_adam_;
    std::vector<double> log_alpha_, alpha_grad_;
    int64_t updates_ = 0;
    SacLosses losses_;
    std::vector<double> targets_;
    Mlp::Matrix noise_, next_noise_;
    std::vector<float> scratch_, head_, eps_;
};

}  // namespace pidail
