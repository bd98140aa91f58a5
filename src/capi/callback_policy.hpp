// A host's policy behind pidail's Policy interface: the callbacks of
// pidail_policy_create_custom(), with every action the host writes checked.
#pragma once

#include "env/policy.hpp"
#include "pidail/learn.h"

namespace pidail::capi {

class CallbackPolicy final : public Policy {
public:
    explicit CallbackPolicy(const pidail_policy_callbacks& callbacks);
    ~CallbackPolicy() override;
    CallbackPolicy(const CallbackPolicy&) = delete;
    CallbackPolicy& operator=(const CallbackPolicy&) = delete;

    void act(const float* obs, float* action) const override;

private:
    pidail_policy_callbacks callbacks_;
};

}  // namespace pidail::capi
