#include "demo/cartpole_expert.hpp"

namespace pidail {

namespace {

// Gains on (x, x_dot, theta, theta_dot): push right when u > 0. Returning
// the cart to the centre (x, x_dot) keeps it inside +-2.4 for the whole
// episode; theta and theta_dot keep the pole up.
constexpr double kGains[4] = {1.0, 1.6, 18.0, 3.0};

}  // namespace

CartPoleExpert::CartPoleExpert() : Policy(4, Space::discrete(2)) {}

int32_t CartPoleExpert::act_discrete(const float* obs) const {
    double u = 0.0;
    for (int i = 0; i < 4; ++i) u += kGains[i] * static_cast<double>(obs[i]);
    return u > 0.0 ? 1 : 0;
}

void CartPoleExpert::act(const float* obs, float* action) const {
    action[0] = static_cast<float>(act_discrete(obs));
}

}  // namespace pidail
