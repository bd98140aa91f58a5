// A CartPole-v1 expert: a linear state-feedback controller (bang-bang on
// u = k . s, the gains of a linear-quadratic regulator for the linearised
// cart-pole, rounded). It balances to the 500-step limit from every seed
// tested (10,000 seeds in tests/demo).
#pragma once

#include "env/policy.hpp"

namespace pidail {

class CartPoleExpert final : public Policy {
public:
    CartPoleExpert();
    void act(const float* obs, float* action) const override;
    int32_t act_discrete(const float* obs) const override;
};

}  // namespace pidail
