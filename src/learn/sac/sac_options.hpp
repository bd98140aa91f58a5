// SAC's options: the off-policy part every such learner shares, with
// stable-baselines3's SAC defaults (2 x 256 ReLU for the actor and each
// critic, Adam 3e-4 for all three parts, buffer 10^6, batch 256, Polyak
// tau 0.005 after every gradient step, gamma 0.99, one gradient step per
// environment step after 100 random ones, the temperature learned from 1
// towards the target entropy -dim(A)), and SAC's own fields.
#pragma once

#include <cstdint>

#include "learn/off_policy.hpp"

namespace pidail {

struct SacOptions : OffPolicyOptions {
    SacOptions();

    // Uniformly random actions, and no training, for this many
    // environment steps first (SB3's learning_starts).
    int64_t learning_starts = 100;
    // Gradient steps each time training is due (every train_every steps).
    int32_t gradient_steps = 1;
    // Learn the entropy temperature alpha (SB3's ent_coef = "auto"), from
    // ent_coef; else alpha stays ent_coef.
    bool learn_ent_coef = true;
    double ent_coef = 1.0;
    // The entropy the learned temperature steers towards: -dim(A) when
    // auto_target_entropy (SB3's "auto"), else target_entropy.
    bool auto_target_entropy = true;
    double target_entropy = 0.0;
};

// Error(invalid_argument) naming `name`'s field for SAC's own options out of
// range (the off-policy part: check_off_policy_options).
void check_sac_options(const SacOptions& o, const char* name);

}  // namespace pidail
