#include "learn/sac/sac_options.hpp"

#include <cmath>

#include "core/error.hpp"

namespace pidail {

SacOptions::SacOptions() {
    // stable_baselines3/sac/sac.py's defaults (v2.x), and its MlpPolicy's net_arch [256, 256].
    hidden = {256, 256};
    activation = Activation::relu;
    learning_rate = 3e-4;
    buffer_size = 1000000;
    batch_size = 256;
    target_tau = 0.005;
    target_update = 1;
    gamma = 0.99;
    train_every = 1;
    max_grad_norm = 0.0;  // SB3's SAC does not clip
    total_steps = 100000;
}

void check_sac_options(const SacOptions& o, const char* name) {
    if (o.learning_starts < 0) {
        fail(ErrorKind::invalid_argument, name, ".learning_starts is ", o.learning_starts, "; expected >= 0");
    }
    if (o.gradient_steps < 1 || o.gradient_steps > 10000) {
        fail(ErrorKind::invalid_argument, name, ".gradient_steps is ", o.gradient_steps, "; expected 1 .. 10000");
    }
    if (!(o.ent_coef > 0.0 && o.ent_coef <= 1e6)) {
        fail(ErrorKind::invalid_argument, name, ".ent_coef is ", o.ent_coef, "; expected > 0 and <= 1e6");
    }
    if (!(std::isfinite(o.target_entropy) && std::abs(o.target_entropy) <= 1e6)) {
        fail(ErrorKind::invalid_argument, name, ".target_entropy is ", o.target_entropy,
             "; expected a finite value within +-1e6");
    }
}

}  // namespace pidail
